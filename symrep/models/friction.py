"""Joint or motor friction of a model file: Coulomb plus viscous (the torque is
:func:`symrep.mechanics.friction.friction_torque`; asymmetric Coulomb levels are emitted by the
serial-robot route, :func:`symrep.mechanics.newton_euler_custom.joint_drive_terms`)."""

from dataclasses import dataclass


@dataclass(frozen=True)
class Friction:
    """``tau_f = fc+ [v > 0] - fc- [v < 0] + viscous v`` (N m or N, per rad/s or m/s), all >= 0.

    ``coulomb`` is the level for positive velocity, ``coulomb_negative`` the level for negative
    velocity (equal unless the file gives ``coulomb_positive`` / ``coulomb_negative``); symmetric
    friction is ``coulomb * sign(v) + viscous * v``.
    """

    coulomb: float
    viscous: float
    coulomb_negative: float = None

    def __post_init__(self):
        if self.coulomb_negative is None:
            object.__setattr__(self, "coulomb_negative", self.coulomb)

    @property
    def symmetric(self):
        """True when the Coulomb level is the same in both directions."""
        return self.coulomb == self.coulomb_negative
