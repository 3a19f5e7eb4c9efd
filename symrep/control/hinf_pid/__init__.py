"""The inverse-optimal H-infinity PID of Choi and Chung as used by Hong (2007), for n joints.

* :mod:`.symbolic` -- the generic Lagrange system, the error model (22)-(24), P (28), R (32),
  Q (33), the Riccati form (31) of the HJI (26), the optimal control (27)/(35), the cost
  factorisation (45)-(46), all in SymPy for any number of joints n.
* :mod:`.conditions` -- exact positive-definiteness conditions on the gains for P and Q.
* :mod:`.bound` -- the composite-error bound (36)-(40).
* :mod:`.law` -- the PID law (35) in numbers (the reference the generated C is checked against).

The tuning predictions of the paper's Tables 1-2 are :mod:`symrep.apps.hinf_pid.tuning`.
"""
