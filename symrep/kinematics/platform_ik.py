"""Inverse kinematics of a platform mechanism, numerically: pose -> actuator value per leg, with
each leg's reachability condition and its margin (what ``symrep ik`` reports).

The expressions are the closed forms of :mod:`symrep.kinematics.leg_types` instantiated by
:mod:`symrep.kinematics.platform_closure` (the same ones the generated C evaluates).
"""

from dataclasses import dataclass
from functools import lru_cache

import numpy as np
import sympy as sp

from symrep.errors import DomainError
from symrep.kinematics.leg_types import rotary_leg
from symrep.kinematics.platform_closure import symbolic_platform


@dataclass(frozen=True)
class LegSolution:
    """One leg's IK: ``value`` (crank angle in rad or length in m, NaN when unreachable), the
    condition checked and its ``margin`` (>= 0 reachable; RSS: 1 - c^2 / (a^2 + b^2), 0 at the leg
    singularity; UPS/SPS: the smaller distance to a stroke end, m)."""

    name: str
    type: str
    value: float
    unit: str
    reachable: bool
    condition: str
    margin: float

    def as_json(self):
        """JSON record of ``ik --json``."""
        return {"name": self.name, "type": self.type, "value": self.value, "unit": self.unit,
                "reachable": self.reachable, "condition": self.condition, "margin": self.margin}


@dataclass(frozen=True)
class IKResult:
    """Per-leg solutions; ``reachable`` when every leg is."""

    pose: dict
    legs: tuple

    @property
    def reachable(self):
        return all(leg.reachable for leg in self.legs)

    @property
    def values(self):
        """Actuator values (numpy array, NaN for unreachable legs)."""
        return np.array([leg.value for leg in self.legs])


@lru_cache(maxsize=None)
def _numeric(model):
    sim = symbolic_platform(model)
    args = list(sim.pose)
    legs = []
    for leg, data in zip(sim.legs, model.legs):
        value = sp.lambdify(args, leg.ik, "numpy")
        if leg.type == "RSS":
            g = rotary_leg(leg.branch)
            a, b, h = leg.local
            c = g.c.xreplace({g.a: a, g.b: b, g.h: h, g.r: leg.crank, g.s: leg.rod})
            margin = sp.lambdify(args, 1 - c**2 / (a**2 + b**2), "numpy")
            condition = "a^2 + b^2 >= c^2 (a cos theta + b sin theta = c solvable; margin 1 - c^2/(a^2 + b^2))"
        else:
            length = sp.lambdify(args, leg.ik, "numpy")
            lo, hi = data.stroke

            def margin(*x, f=length, lo=lo, hi=hi):
                return min(f(*x) - lo, hi - f(*x))
            condition = f"{lo:g} m <= length <= {hi:g} m (stroke; margin to the nearer end, m)"
        legs.append((leg, value, margin, condition))
    return legs


def pose_vector(model, pose):
    """The free coordinates of ``pose`` (dict by name, SI, missing ones at home; or a sequence in
    ``model.free`` order) as a numpy vector. Raises DomainError for unknown or non-finite values."""
    if isinstance(pose, dict):
        unknown = sorted(set(pose) - set(model.free))
        fixed = [c for c in unknown if c in ("x", "y", "z", "roll", "pitch", "yaw")
                 and abs(pose[c] - model.home_of(c)) <= 1e-15]
        if sorted(set(unknown) - set(fixed)):
            raise DomainError(f"pose: {sorted(set(unknown) - set(fixed))} not free in {model.name} "
                              f"(free: {list(model.free)}; the others are fixed at home)")
        vector = np.array([float(pose.get(c, model.home_of(c))) for c in model.free])
    else:
        vector = np.asarray(pose, dtype=float).reshape(-1)
        if vector.size != model.dof:
            raise DomainError(f"pose: {model.dof} values expected ({list(model.free)}), got {vector.size}")
    if not np.all(np.isfinite(vector)):
        raise DomainError(f"pose must be finite, got {vector}")
    return vector


def ik(model, pose):
    """Actuator values for a pose, with reachability per leg (never raises for unreachable poses).

    Parameters
    ----------
    model : PlatformMechanism
    pose : dict or sequence
        Free coordinates in SI units (m, rad); see :func:`pose_vector`.

    Returns
    -------
    IKResult
    """
    x = pose_vector(model, pose)
    legs = []
    with np.errstate(all="ignore"):
        for leg, value, margin, condition in _numeric(model):
            m = float(margin(*x))
            ok = m > 0 if leg.type == "RSS" else m >= 0       # RSS: margin 0 is the leg singularity
            v = float(value(*x)) if ok else float("nan")
            legs.append(LegSolution(leg.name, leg.type, v, "rad" if leg.type == "RSS" else "m",
                                    bool(ok and np.isfinite(v)), condition, m))
    return IKResult(dict(zip(model.free, map(float, x))), tuple(legs))


def inverse_kinematics(model, pose):
    """Actuator values (numpy array) for a pose; raises DomainError naming every unreachable leg,
    its condition and margin."""
    result = ik(model, pose)
    failed = [leg for leg in result.legs if not leg.reachable]
    if failed:
        reasons = "; ".join(f"leg {leg.name}: {leg.condition} fails (margin {leg.margin:.6g})" for leg in failed)
        raise DomainError(f"pose {result.pose} is unreachable: {reasons}")
    return result.values
