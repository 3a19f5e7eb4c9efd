"""Inverse kinematics of the motion simulator: (roll, pitch) -> joint angles of both legs.

The per-leg IK of :mod:`symrep.kinematics.leg_ik` (derived from (4)) is instantiated with each
leg's p_i(psi, phi) of (5); its existence conditions become per-leg checks (Python) and domain
conditions of the generated C function.
"""

from dataclasses import dataclass
from functools import lru_cache

import numpy as np
import sympy as sp

from symrep.errors import DomainError
from symrep.kinematics.leg_ik import centered_atan2, derive_generic_leg_ik
from symrep.kinematics.loop_closure import symbolic_motion_simulator


@dataclass(frozen=True)
class LegIK:
    """Joint angles of leg ``index`` as expressions in (psi, phi) and the geometry symbols."""

    index: int
    name: str
    theta1: sp.Expr
    theta2: sp.Expr
    theta3: sp.Expr
    conditions: tuple     # ((expr, status, strict, message), ...), checked in this order


@dataclass(frozen=True)
class IKSolution:
    """Joint angles (rad) of both legs: ``theta1[i]`` is the motor angle theta_1(i+1)."""

    theta1: np.ndarray
    theta2: np.ndarray
    theta3: np.ndarray


@lru_cache(maxsize=None)
def motion_simulator_leg_ik(model):
    """:class:`LegIK` of both legs of ``model`` (symbolic in the pose and the geometry)."""
    sim = symbolic_motion_simulator(model)
    result = []
    for leg, data in zip(sim.legs, model.legs):
        generic = derive_generic_leg_ik(leg.branch)
        binding = {generic.m: sim.m, generic.n: sim.n,
                   **{generic.p[k]: leg.p[k] for k in range(3)}}
        bind = lambda e: e.xreplace(binding)  # noqa: E731
        conditions = tuple(
            (bind(c.expr), c.status, c.strict,
             c.message.replace("p_y", f"p_{leg.index}y").replace(" C ", f" C_{leg.index} ")
             .replace("of C)", f"of C_{leg.index})").replace("C not", f"C_{leg.index} not"))
            for c in generic.conditions)
        center = sp.pi * sp.nsimplify(data.theta1_center_deg, rational=True) / 180
        theta1 = centered_atan2(bind(generic.sin_theta1), bind(generic.cos_theta1), center)
        result.append(LegIK(leg.index, data.name, theta1, bind(generic.theta2),
                            bind(generic.theta3), conditions))
    return tuple(result)


@lru_cache(maxsize=None)
def _numeric(model):
    sim = symbolic_motion_simulator(model)
    psi, phi = sim.pose
    legs = []
    for leg in motion_simulator_leg_ik(model):
        num = sim.parameters.substitute
        outputs = sp.lambdify((psi, phi), [num(leg.theta1), num(leg.theta2), num(leg.theta3)], "numpy")
        checks = [(sp.lambdify((psi, phi), num(expr), "numpy"), strict, message)
                  for expr, _, strict, message in leg.conditions]
        legs.append((leg, outputs, checks))
    return legs


def leg_margins(model, roll, pitch):
    """Every existence condition of each leg at (roll, pitch), in checking order:
    ``[(leg index, leg name, [(message, value, holds), ...]), ...]``; ``value`` is the condition's
    margin expression (>= 0 or > 0 when strict; NaN past a failed condition)."""
    result = []
    with np.errstate(all="ignore"):
        for leg, _, checks in _numeric(model):
            rows = []
            for fn, strict, message in checks:
                value = float(fn(float(roll), float(pitch)))
                holds = value > 0 if strict else value >= 0       # NaN fails as well
                rows.append((f"leg {leg.index} ({leg.name}): {message}", value, bool(holds)))
            result.append((leg.index, leg.name, rows))
    return result


def leg_failures(model, roll, pitch):
    """Per-leg reasons why (roll, pitch) has no IK: ``[(leg index, message, value)]`` (empty: ok).

    Only the first failing condition of each leg is reported (the later ones are meaningless then).
    """
    failures = []
    for index, _, rows in leg_margins(model, roll, pitch):
        failed = [(message, value) for message, value, holds in rows if not holds]
        if failed:
            failures.append((index, *failed[0]))
    return failures


def inverse_kinematics(model, roll, pitch):
    """Joint angles for the platform pose (roll psi, pitch phi) in radians, eqs. (6), (8), (11).

    Parameters
    ----------
    model : MotionSimulator
    roll, pitch : float
        psi about x and phi about y, radians.

    Returns
    -------
    IKSolution

    Raises
    ------
    DomainError
        When a leg cannot reach the pose: names each failing leg and condition.
    """
    if not (np.isfinite(roll) and np.isfinite(pitch)):
        raise DomainError(f"pose must be finite: roll = {roll!r}, pitch = {pitch!r} (radians)")
    failures = leg_failures(model, roll, pitch)
    if failures:
        # value: the condition's margin expression (e.g. 1 - (p_y/n)^2), which must be >= 0 (> 0 strict)
        reasons = "; ".join(f"{message} fails (margin {value:.6g})" for _, message, value in failures)
        raise DomainError(f"pose roll = {roll:.6g} rad, pitch = {pitch:.6g} rad is unreachable: {reasons}")
    angles = np.array([fn(float(roll), float(pitch)) for _, fn, _ in _numeric(model)], dtype=float)
    return IKSolution(theta1=angles[:, 0].copy(), theta2=angles[:, 1].copy(), theta3=angles[:, 2].copy())


def actuated_angles(model, roll, pitch):
    """(theta_11, theta_12) for the pose, radians (the motor angles; see :func:`inverse_kinematics`)."""
    return inverse_kinematics(model, roll, pitch).theta1
