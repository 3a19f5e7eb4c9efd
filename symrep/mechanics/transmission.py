"""A gear (or screw) transmission between a motor and an actuated joint, and what it implies.

With ratio ``N`` (motor angle = N * joint coordinate), rotor inertia ``J_m`` (motor side) and
efficiency ``eta`` (constant, applied to the motor torque in both power directions: a
simplification; real reducers have a direction-dependent efficiency and backlash, not modelled):

* joint torque (or force) from the motor torque: ``tau = N eta tau_m``;
* reflected rotor inertia at the joint: ``N^2 J_m`` (added to the joint-space mass matrix);
* joint-side torque limit: ``N eta tau_m,max``;
* motor-side dynamics of joint dynamics ``M a + h = tau``: with ``q_m = N q``,
  ``(M / (eta N^2) + J_m) a_m + h / (eta N) = tau_m`` (:func:`motor_side_dynamics`).

Everything works for a diagonal set of transmissions (one per actuated joint), as numpy arrays.
"""

import numpy as np

# The validated data (a model file's transmission table) lives with the model files.
from symrep.models.transmission_field import Transmission, direct_drive  # noqa: F401  (re-exported)


def ratios(transmissions):
    """Vector of N over joints (``None`` entries count as direct drive)."""
    return np.array([(t or direct_drive()).ratio for t in transmissions], dtype=float)


def joint_mass_matrix(M, transmissions):
    """Joint-space mass matrix with the reflected rotor inertias: ``M + diag(N^2 J_m)``."""
    return np.asarray(M, dtype=float) + np.diag([(t or direct_drive()).reflected_inertia for t in transmissions])


def motor_side_dynamics(M, h, transmissions):
    """Motor-side ``(M_m, h_m)`` with ``M_m a_m + h_m = tau_m`` for joint dynamics ``M a + h = tau``.

    ``M_m = (E D)^-1 M D^-1 + diag(J_m)``, ``h_m = (E D)^-1 h`` with ``D = diag(N)``,
    ``E = diag(eta)``: from ``tau = N eta (tau_m - J_m a_m)`` and ``a = a_m / N``. ``M`` excludes
    the rotors. ``M_m`` is symmetric when every eta is equal (the usual case).
    """
    t = [tr or direct_drive() for tr in transmissions]
    N = np.array([x.ratio for x in t])
    eta = np.array([x.efficiency for x in t])
    Jm = np.array([x.rotor_inertia for x in t])
    M_m = np.asarray(M, float) / (N * eta)[:, None] / N[None, :] + np.diag(Jm)
    return M_m, np.asarray(h, float) / (N * eta)
