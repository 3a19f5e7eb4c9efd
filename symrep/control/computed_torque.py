"""Computed-torque inner loop (11), (12), (15) with the repetitive input, and the reference (21).

``tau = mu_hat (theta_d'' + Kp (theta_d - theta) + Kd (theta_d' - theta') + u_r) + V_hat + F_hat``;
Kim, Kim & Ahn simulates it with ``mu_hat`` = 1.1 M(theta(0)) (10 % error) and ``V_hat = F_hat = 0``,
which leaves the error dynamics (16) ``e'' + Kd e' + Kp e = d - u_r`` with d from (17).
"""

import sympy as sp


def reference(t, amplitude=1, omega=sp.pi / 2):
    """(21): ``theta_d = amplitude (1 - cos(omega t))`` and its first two derivatives."""
    theta = amplitude * (1 - sp.cos(omega * t))
    return theta, sp.diff(theta, t), sp.diff(theta, t, 2)


def computed_torque(q, v, qd, vd, ad, ur, mu_hat, kp, kd):
    """Torque (11) with (15) and ``V_hat = F_hat = 0``, as a SymPy matrix.

    Parameters
    ----------
    q, v : sympy.Matrix
        Joint angles and velocities.
    qd, vd, ad : sympy.Matrix
        Reference angle, velocity, acceleration per joint.
    ur : sympy.Matrix
        Repetitive input u_r (rad/s^2), held over the controller sample.
    mu_hat : sympy.Matrix
        Inertia estimate (n x n).
    kp, kd : sequence
        Diagonal gains (22).
    """
    n = q.shape[0]
    u = sp.Matrix([ad[i] + kp[i] * (qd[i] - q[i]) + kd[i] * (vd[i] - v[i]) + ur[i] for i in range(n)])
    return mu_hat * u
