"""Joint or motor friction of a model file: Coulomb plus viscous (the torque is
:func:`symrep.mechanics.friction.friction_torque`)."""

from dataclasses import dataclass


@dataclass(frozen=True)
class Friction:
    """``tau_f = coulomb * sign(v) + viscous * v`` (N m, N m s/rad), both >= 0."""

    coulomb: float
    viscous: float
