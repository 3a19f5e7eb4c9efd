"""The optional ``transmission`` table of an actuated joint, shared by the model kinds.

```toml
[legs.transmission]          # or [joints.transmission]
ratio = 50.0                 # N: motor angle = N * joint coordinate (rad/rad, or rad/m for a screw)
rotor_inertia = 2.0e-4       # J_m, kg m^2 about the motor axis (motor side)
efficiency = 0.9             # eta in (0, 1], optional (default 1)
torque_limit = 12.0          # |tau_m| <= this, N m at the motor, optional
```
The validated data is :class:`Transmission`; the dynamics it implies (reflected inertia in the
mass matrix, motor-side dynamics) are in :mod:`symrep.mechanics.transmission`.
"""

from dataclasses import dataclass

import numpy as np

from symrep.errors import ModelError
from symrep.models import fields

KEYS = ("ratio", "rotor_inertia", "efficiency", "torque_limit")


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


def refuse_unknown(table, allowed, path, source=None, vocabulary=()):
    """Raise one :class:`ModelError` listing every key of ``table`` not in ``allowed`` (the
    message and suggestion of :meth:`symrep.models.fields.Problems.keys`)."""
    problems = fields.Problems(source)
    problems.keys(table, allowed, path, vocabulary)
    problems.raise_if_any()


def parse_transmission(table, path, source=None):
    """Validate a transmission table; ``None`` when ``table`` is ``None`` (direct drive).

    Parameters
    ----------
    table : dict or None
    path : str
        Dotted field name for messages, e.g. ``legs[0].transmission``.
    source : str, optional
        The model file.

    Returns
    -------
    Transmission or None
    """
    if table is None:
        return None
    if not isinstance(table, dict):
        raise ModelError(path, "must be a table (ratio, rotor_inertia, efficiency, torque_limit)", table, source)
    refuse_unknown(table, KEYS, path, source)

    def number(key, **bounds):
        return fields.number(fields.require(table, key, f"{path}.{key}", source), f"{path}.{key}",
                             source=source, **bounds)

    ratio = number("ratio", minimum=0.0, strict=True)
    if ratio > 1e5:
        raise ModelError(f"{path}.ratio", "must be a finite number in (0, 1e5]", ratio, source)
    rotor = number("rotor_inertia", minimum=0.0)
    efficiency = number("efficiency", minimum=0.0, strict=True) if "efficiency" in table else 1.0
    if efficiency > 1.0:
        raise ModelError(f"{path}.efficiency", "must be a finite number in (0, 1]", efficiency, source)
    limit = number("torque_limit", minimum=0.0, strict=True) if "torque_limit" in table else None
    return Transmission(ratio=ratio, rotor_inertia=rotor, efficiency=efficiency, torque_limit=limit)
