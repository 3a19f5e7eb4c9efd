"""Obligations of a platform mechanism (:mod:`symrep.models.platform_mechanism`).

* Per leg type, generically (symbols for the geometry): the closed-form IK substituted into the
  loop closure leaves an exactly-zero residual (UPS/SPS; RSS on each branch and with each leg's
  reporting centre), by :func:`symrep.proofs.radicals.zero_with_radicals`.
* Per RSS leg with an exactly orthonormal motor frame: the motor-frame closure is the geometric
  one ``|C - B(theta)|^2 - s^2`` (exact; a frame given by floats is orthonormal to rounding only,
  and this obligation is then not generated).
* Over the model's declared pose box, by interval arithmetic (:mod:`symrep.proofs.interval_box`):
  every leg's reachability condition holds strictly (``box_reachable``), and the closure is
  regular, det A != 0 with the IK's actuator values (``closure_regular_on_box``; each RSS crank
  angle enclosed per box by an interval Newton step, :mod:`symrep.proofs.crank_enclosure`).
* Hong's simulator: the platform-kind closure equals the closure of the ``motion_simulator`` kind
  row by row, exactly (``closure_equals_motion_simulator``).
* The dynamics (:mod:`symrep.proofs.platform_dynamics`): M_x symmetric PSD and M_x' - 2 C_x skew
  by structure (the latter also exactly at rational points), and the actuator-space skewness for
  every invertible J_ik (exact symbolic identity).
"""

import math
from functools import lru_cache

import sympy as sp

from symrep.kinematics.leg_types import prismatic_leg, rotary_leg
from symrep.kinematics.platform_closure import motor_frame, symbolic_platform
from symrep.models import load_model
from symrep.proofs.crank_enclosure import CrankEnclosure
from symrep.proofs.exact import zero_residual
from symrep.proofs.interval_box import certify_positive, certify_regular
from symrep.proofs.obligation import Obligation, Verdict
from symrep.proofs import platform_dynamics as dynamics
from symrep.proofs.radicals import zero_with_radicals

MAX_BOXES = 6000
# s of wall time per interval search: below symrep check's default budget (600 s), so that a
# search that cannot finish reports how far it got (open and certified boxes) as its reason
MAX_SECONDS = 500.0


def check_prismatic_ik():
    """UPS/SPS: ``l = sqrt(d.d)`` substituted into ``d.d - l^2`` is 0."""
    g = prismatic_leg()
    return zero_with_radicals(g.closure.xreplace({g.l: g.ik}), "for every real d")


def check_rotary_ik(branch, center):
    """RSS: theta of the branch (one atan2, centred) substituted into the closure is 0."""
    g = rotary_leg(branch)
    residual = sp.expand_trig(g.closure.xreplace({g.theta: g.ik(center)}))
    return zero_with_radicals(residual, f"branch {branch:+d}, centre {center}; for every a, b, h, r > 0, s > 0 "
                              "with a^2 + b^2 > c^2 (principal roots)")


def check_rotary_frame(model, index):
    """The motor-frame closure of RSS leg ``index`` equals |C - B(theta)|^2 - s^2 exactly."""
    sim = symbolic_platform(model)
    leg, data = sim.legs[index], model.legs[index]
    u0, v0, _ = motor_frame(data)
    crank = leg.crank * (sp.cos(leg.q) * u0 + sp.sin(leg.q) * v0)
    rod = leg.d - crank
    return zero_residual(leg.closure - (rod.dot(rod) - leg.rod**2), "exact rational frame")


def _box(model):
    """The declared pose box, each bound moved 4 ulp outwards: the model holds the doubles nearest
    the file's decimals (angles through ``math.radians``, two roundings, <= 1.5 ulp), so the widened
    box contains the box as written and a proof over it covers the declared range exactly."""
    return [(_outward(low, -math.inf), _outward(high, math.inf)) for low, high in model.ranges]


def _outward(value, direction, ulps=4):
    for _ in range(ulps):
        value = math.nextafter(value, direction)
    return value


def check_box_reachable(model):
    """Every leg's existence condition holds strictly over the declared box (intervals)."""
    sim = symbolic_platform(model)
    expressions, names = [], []
    for leg in sim.legs:
        for expr, status, strict, message in leg.conditions:
            if status == "SYMREP_ERR_DOMAIN" or strict:
                expressions.append(expr)
                names.append(message)
    result = certify_positive(list(sim.pose), expressions, _box(model), strict=True, max_boxes=MAX_BOXES,
                              max_seconds=MAX_SECONDS)
    if not result.proved:
        # an enclosure that does not pass proves nothing either way: undecided, never refuted
        return Verdict(False, "?", "intervals did not certify every condition: " + result.undecided_reason(
            "interval lower bound of every condition > 0"), decided=False)
    return Verdict(True, "0", f"{len(expressions)} conditions > 0 on {result.boxes} boxes; smallest lower bound "
                   f"{result.worst:.3g}")


@lru_cache(maxsize=None)
def _cranks(model):
    """The compiled crank enclosures of a model (several callers certify the same model)."""
    return CrankEnclosure(symbolic_platform(model))


def check_closure_regular(model):
    """det A(pose, q(pose)) != 0 over the declared box, q the IK's actuator values (intervals,
    strong regularity): each RSS crank angle enters as its own interval, enclosed per box by an
    interval Newton step on its closure (:mod:`symrep.proofs.crank_enclosure`); A does not
    contain a prismatic leg's length."""
    sim = symbolic_platform(model)
    cranks = _cranks(model)
    left = sorted(str(s) for s in sim.A.free_symbols if s in set(sim.q) and s not in set(cranks.symbols))
    if left:
        return Verdict(False, "?", f"A depends on the actuators {left}, which have no enclosure", decided=False)
    result = certify_regular(list(sim.pose), sim.A, _box(model), max_boxes=MAX_BOXES, max_seconds=MAX_SECONDS,
                             implicit=cranks if cranks.legs else None)
    if not result.proved:
        # an enclosure of A that contains singular matrices proves nothing either way: undecided
        return Verdict(False, "?", "intervals did not certify det A != 0: " + result.undecided_reason(
            "strong regularity ||I - C [A]||_inf < 1 (C: inverse of A at the box centre)"), decided=False)
    return Verdict(True, "0", f"||I - C [A]||_inf <= {result.worst:.4f} < 1 on each of {result.boxes} boxes")


def check_equals_motion_simulator(model, reference="motion_simulator"):
    """Each closure row equals the ``motion_simulator`` kind's f_i (its geometry symbols at the
    exact decimals of its file, theta_1i -> q_i, (psi, phi) -> (roll, pitch))."""
    from symrep.kinematics.loop_closure import symbolic_motion_simulator
    from symrep.kinematics.platform_closure import exact

    old = symbolic_motion_simulator(load_model(reference))
    sim = symbolic_platform(model)
    values = {s: exact(v) for s, v in old.parameters.values.items()}
    rename = {old.pose[0]: sim.pose[0], old.pose[1]: sim.pose[1], old.q[0]: sim.q[0], old.q[1]: sim.q[1]}
    old_f = old.closure.xreplace(values).xreplace(rename)
    return zero_residual(sim.closure - old_f, f"the {reference} kind's loop closure (3)-(5)")


@lru_cache(maxsize=None)
def _model(model_ref):
    return load_model(model_ref)


def obligations(model_ref):
    """Obligations of one platform mechanism model (shipped name or TOML path)."""
    model = _model(model_ref)
    name = model.name
    result = []
    types = {leg.type for leg in model.legs}
    if types & {"UPS", "SPS"}:
        result.append(Obligation("prismatic_ik_into_closure", name,
                                 "UPS/SPS leg: l = sqrt(d.d) satisfies the closure d.d - l^2 = 0 exactly",
                                 check_prismatic_ik))
    rotary = sorted({(leg.branch, leg.angle_center_deg) for leg in model.legs if leg.type == "RSS"})
    for branch, center_deg in rotary:
        center = sp.Rational(repr(center_deg)) * sp.pi / 180
        result.append(Obligation(
            f"rss_ik_into_closure_branch{'p' if branch > 0 else 'm'}1_center{center_deg:g}", name,
            f"RSS leg: theta = atan2(b c + sigma a w, a c - sigma b w) (sigma = {branch:+d}, reported around "
            f"{center_deg:g} deg) solves a cos theta + b sin theta = c, i.e. the closure is exactly 0",
            lambda b=branch, c=center: check_rotary_ik(b, c)))
    for i, leg in enumerate(model.legs):
        if leg.type == "RSS":
            u0, v0, k = motor_frame(leg)
            if all(isinstance(e, (sp.Rational, sp.Integer)) or e.is_Rational for e in list(u0) + list(k)):
                result.append(Obligation(f"rss_frame_closure_{leg.name}", name,
                                         f"leg {leg.name}: the motor-frame closure is |C - B(theta)|^2 - s^2",
                                         lambda i=i: check_rotary_frame(model, i)))
    result.append(Obligation("box_reachable", name,
                             "every leg reaches every pose of the declared range, strictly (intervals)",
                             lambda: check_box_reachable(model)))
    result.append(Obligation("closure_regular_on_box", name,
                             "det A != 0 (no parallel singularity) at every pose of the declared range (intervals)",
                             lambda: check_closure_regular(model)))
    result += [
        Obligation("dynamics_M_symmetric_psd", name,
                   "M_x(x) = sum W L^T L is symmetric positive semidefinite at every regular pose (every W "
                   "symmetric PSD; platform rotation: the triangle inequality of the principal moments)",
                   lambda: dynamics.check_mass_matrix(model)),
        Obligation("dynamics_Mdot_minus_2C_skew", name,
                   "M_x'(x, x') - 2 C_x(x, x') is skew-symmetric (structure; independently exact at rational "
                   "points with M_x' differentiated from M_x)", lambda: dynamics.check_skew(model)),
        Obligation("dynamics_actuator_space_skew", name,
                   "M_q = K^T M_x K, C_q = K^T (M_x K' + C_x K) (K = J_ik^-1): M_q' - 2 C_q skew for every "
                   "invertible K, given the pose-space skewness",
                   lambda: dynamics.check_actuator_space_skew(model.dof)),
    ]
    if model.central_joint == "universal" and len(model.legs) == 2 and types == {"RSS"}:
        result.append(Obligation("closure_equals_motion_simulator", name,
                                 "the closure equals the motion_simulator kind's (3)-(5) for the same mechanism",
                                 lambda: check_equals_motion_simulator(model)))
    return result
