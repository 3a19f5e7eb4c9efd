"""The optional ``transmission`` table of an actuated joint, shared by the model kinds.

```toml
[legs.transmission]          # or [joints.transmission]
ratio = 50.0                 # N: motor angle = N * joint coordinate (rad/rad, or rad/m for a screw)
rotor_inertia = 2.0e-4       # J_m, kg m^2 about the motor axis (motor side)
efficiency = 0.9             # eta in (0, 1], optional (default 1)
torque_limit = 12.0          # |tau_m| <= this, N m at the motor, optional
```
The quantities it implies (reflected inertia, joint torque) are in
:mod:`symrep.mechanics.transmission`.
"""

import difflib

from symrep.errors import ModelError
from symrep.mechanics.transmission import Transmission
from symrep.models import fields

KEYS = ("ratio", "rotor_inertia", "efficiency", "torque_limit")


def refuse_unknown(table, allowed, path, source=None):
    """Raise :class:`ModelError` for the first key of ``table`` not in ``allowed`` (with a
    close-match suggestion)."""
    for key in table:
        if key not in allowed:
            near = difflib.get_close_matches(str(key), list(allowed), n=1)
            hint = f"; did you mean {near[0]!r}?" if near else ""
            where = f"{path}.{key}" if path else str(key)
            raise ModelError(where, f"is not a known field (known: {sorted(allowed)}){hint}", None, source)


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
