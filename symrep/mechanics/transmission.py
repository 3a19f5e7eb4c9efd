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

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Transmission:
    """Gear ratio N (1 = direct drive), rotor inertia J_m (kg m^2, motor side), efficiency eta in
    (0, 1] and the motor torque limit (N m, ``None`` = unlimited)."""

    ratio: float
    rotor_inertia: float
    efficiency: float = 1.0
    torque_limit: float = None

    @property
    def reflected_inertia(self):
        """N^2 J_m: the rotor inertia seen at the joint (kg m^2, or kg for a screw in rad/m)."""
        return self.ratio**2 * self.rotor_inertia

    def joint_torque(self, motor_torque):
        """tau = N eta tau_m (joint side)."""
        return self.ratio * self.efficiency * np.asarray(motor_torque, dtype=float)

    @property
    def joint_torque_limit(self):
        """N eta tau_m,max, or ``None``."""
        return None if self.torque_limit is None else self.ratio * self.efficiency * self.torque_limit


def direct_drive():
    """The identity transmission (N = 1, no rotor, eta = 1)."""
    return Transmission(1.0, 0.0, 1.0, None)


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
