"""Obligations of the Hong (2007) motion simulator: rotation (1), loop closure (4), the IK (6)-(11)
derived from it, the reduced dynamics (21) and the geometry (20)."""

from functools import lru_cache

import sympy as sp

from symrep.kinematics.leg_ik import (centered_atan2, derive_generic_leg_ik, printed_Delta, printed_delta,
                                      printed_squares, printed_theta3)
from symrep.kinematics.loop_closure import (leg_vector, platform_rotation, pose_symbols, printed_leg_vector,
                                            printed_rotation)
from symrep.mechanics.motion_simulator_dynamics import derive_motion_simulator_dynamics
from symrep.models import load_model
from symrep.proofs.exact import equal, normal_form, zero_residual
from symrep.proofs.obligation import Obligation, Verdict
from symrep.proofs.radicals import zero_with_radicals


@lru_cache(maxsize=None)
def _derived(model_ref):
    return derive_motion_simulator_dynamics(load_model(model_ref))


def _angles():
    return sp.symbols("t1 t2 t3", real=True)


def check_rotation():
    """R(psi, x) R(phi, y) equals the matrix printed in (1)."""
    psi, phi = pose_symbols()
    return zero_residual(platform_rotation(psi, phi) - printed_rotation(psi, phi))


def check_leg_vector():
    """The crank + rod vector built from the joint-angle definitions of Fig. 3 is the left side of (4)."""
    m, n = sp.symbols("m n", positive=True)
    return zero_residual(leg_vector(m, n, *_angles()) - printed_leg_vector(m, n, *_angles()))


def check_ik_into_loop_closure(branch, center):
    """Substitute the derived theta_1, theta_2, theta_3 into (4): the residual is exactly zero."""
    g = derive_generic_leg_ik(branch)
    t1, t2, t3 = _angles()
    lhs = sp.expand_trig(leg_vector(g.m, g.n, t1, t2, t3))
    theta1 = centered_atan2(g.sin_theta1, g.cos_theta1, center)
    residual = lhs.xreplace({t1: theta1, t2: g.theta2, t3: g.theta3}) - g.p
    return zero_with_radicals(residual, f"branch {branch:+d}, theta_1 centred at {center}; where "
                              "|p_y/n| < 1, |delta| < 1 and Delta > 0 (principal roots)")


def check_printed_ik(branch):
    """The derived theta_3, (7), delta and Delta agree with the printed (6), (7), (8), (10)."""
    g = derive_generic_leg_ik(branch)
    t2, t3 = sp.symbols("t2 t3", real=True)
    checks = [
        ("(6)", equal(g.theta3, printed_theta3(g.p, g.n))),
        ("(7)", equal(g.sum_of_squares.xreplace({sp.Symbol("theta_2", real=True): t2,
                                                  sp.Symbol("theta_3", real=True): t3}),
                      printed_squares(g.m, g.n, t2, t3))),
        ("(8)", zero_with_radicals(g.delta - printed_delta(g.p, g.m, g.n, g.theta3))),
        ("(10)", zero_with_radicals(g.Delta - printed_Delta(g.m, g.n, g.theta2, g.theta3))),
    ]
    for label, verdict in checks:
        if not verdict.holds:
            return Verdict(False, verdict.residual, f"{label}: {verdict.detail}")
    return Verdict(True, "0", "theta_3 = acos(p_y/n), (7), delta, Delta as printed")


def _zero_matrix(matrix, detail):
    """Like :func:`symrep.proofs.exact.zero_residual` (same normal form), reporting the reduced
    remainder instead of simplifying the large entry."""
    for index, entry in enumerate(matrix):
        remainder = normal_form(entry)
        if remainder != 0:
            text = sp.sstr(remainder)
            return Verdict(False, f"entry {index}: {text[:300]}{'...' if len(text) > 300 else ''}", detail)
    return Verdict(True, "0", detail)


def check_skew(derived):
    """N = M' - 2C of the structured (emitted) M, C; N + N^T = 0 with J, J' independent symbols."""
    N = derived.mass_matrix_derivative() - 2 * derived.structured.C
    return _zero_matrix(N + N.T, "identity in q, v, pose, J, J' (holds a fortiori on the loop closure)")


def check_mass_matrices_agree(derived):
    """Structured M (J^T M_x J + rods + rotors) equals the Lagrangian d^2T/dv^2 exactly."""
    return _zero_matrix(derived.structured.M - derived.lagrangian.M, "J, pose, q independent symbols")


def check_coriolis_agree(derived):
    """C v (structured, emitted) equals the Christoffel C v of lagrangian.py: J' = sum_l dJ/dq_l v_l,
    with dJ_jkl = dJ_jlk (J = dx/dq is a Jacobian: mixed partials commute)."""
    v = derived.v
    Jd = sum((derived.dJ_symbols[l] * v[l] for l in range(2)), sp.zeros(2, 2))
    symmetric = {derived.dJ_symbols[1][j, 0]: derived.dJ_symbols[0][j, 1] for j in range(2)}
    Cs = derived.structured.C.xreplace({derived.Jdot_symbols[a, b]: Jd[a, b] for a in range(2) for b in range(2)})
    difference = ((Cs - derived.lagrangian.C) * v).xreplace(symmetric)
    return _zero_matrix(difference, "dJ_jkl = dJ_jlk, J' = sum_l dJ/dq_l v_l")


def check_positive_definite(derived):
    """M >= diag(J_c) > 0 wherever M is defined (det A != 0).

    M = J^T M_x J + sum_i w_i L_i^T L_i + diag(J_c) by construction, equal to the Lagrangian M
    (obligation ``mass_matrices_agree``); here: M_x = W^T I_O W with W^T W = I_2 exactly, I_O
    positive definite (exact Sylvester on the model's rational values), w_i >= 0, J_c > 0.
    """
    W, I_O, M_x = derived.platform_rate_map, derived.platform_inertia_O, derived.platform_mass_matrix
    Js = derived.J_symbols
    decomposition = (Js.T * M_x * Js + derived.rotor_inertia
                     + sum((w * L.T * L for w, L in derived.rod_maps), sp.zeros(2, 2)))
    steps = [("M = J^T M_x J + sum w L^T L + diag(J_c)", _zero_matrix(derived.structured.M - decomposition, "")),
             ("W^T W = I", zero_residual(W.T * W - sp.eye(2))),
             ("M_x = W^T I_O W", zero_residual(M_x - W.T * I_O * W))]
    for label, verdict in steps:
        if not verdict.holds:
            return Verdict(False, verdict.residual, label)
    exact = {s: sp.nsimplify(v, rational=True) for s, v in derived.parameters.values.items()}
    I_num = I_O.xreplace(exact)
    minors = [I_num[:k, :k].det() for k in (1, 2, 3)]
    if not all(sp.Rational(m) > 0 for m in minors):
        return Verdict(False, str(minors), "I_O leading minors (exact) not all > 0")
    weights = [w.xreplace(exact) for w, _ in derived.rod_maps]
    rotors = [derived.rotor_inertia[k, k].xreplace(exact) for k in range(2)]
    if not (all(w >= 0 for w in weights) and all(r > 0 for r in rotors)):
        return Verdict(False, str((weights, rotors)), "rod weights >= 0 and rotor inertias > 0")
    return Verdict(True, "0", f"I_O minors {[str(m) for m in minors]} > 0, rotor inertias "
                   f"{[str(r) for r in rotors]} > 0; v^T M v >= v^T diag(J_c) v wherever det A != 0")


def check_theta3_as_projection_angle():
    """Erratum check: the text defines theta_3i as the angle between y_i and the projection of
    B_iC_i on the y_i z_i plane; with that angle the y row of (4), n cos theta_3 = (B_iC_i)_y, is
    false. Exact counterexample: rod at polar angle pi/3 from y_i, azimuth pi/6 (the x_i z_i plane)."""
    polar, azimuth = sp.pi / 3, sp.pi / 6
    rod = sp.Matrix([sp.sin(polar) * sp.cos(azimuth), sp.cos(polar), sp.sin(polar) * sp.sin(azimuth)])
    projection_angle = sp.atan2(rod[2], rod[1])          # angle from y_i within the y_i z_i plane
    residual = sp.nsimplify(sp.cos(projection_angle) - rod[1])
    if residual == 0:
        return Verdict(True, "0", "y row holds at the sample")
    return Verdict(False, f"cos(theta_3) - d_y = {residual} = {float(residual):.6f}",
                   "(4) and (6) need theta_3 = angle between the rod itself and y_i")


def _span_at_neutral(c, a):
    """|A_i C_i| squared at the neutral pose, exact (rational geometry of (20))."""
    d = sp.Matrix([sp.nsimplify(x, rational=True) for x in c]) - sp.Matrix([sp.nsimplify(x, rational=True) for x in a])
    return d.dot(d)


PRINTED_C2 = (-0.34, 0.502, 0.107)


def obligations(model_ref):
    """The motion simulator obligations for one model (shipped name or TOML path)."""
    model = load_model(model_ref)
    name = model.name
    legs = [(leg.branch, sp.pi * sp.nsimplify(leg.theta1_center_deg, rational=True) / 180) for leg in model.legs]
    result = [
        Obligation("rotation_eq1", name, "R(psi, x) R(phi, y) is the matrix printed in (1)", check_rotation),
        Obligation("loop_closure_eq4", name, "crank + rod in the joint angles of Fig. 3 is the left side of (4)",
                   check_leg_vector),
    ]
    for i, (branch, center) in enumerate(legs, start=1):
        result.append(Obligation(
            f"ik_into_loop_closure_leg{i}", name,
            f"leg {i}: theta_3 (6), theta_2 = {branch:+d} acos(delta) (8), theta_1 (11) solved from (4) "
            "satisfy (4) exactly (residual 0 for every p, m, n where the roots are real)",
            lambda b=branch, c=center: check_ik_into_loop_closure(b, c)))
    result.append(Obligation("ik_matches_printed_6_to_10", name,
                             "derived theta_3, sum of squares, delta and Delta are (6), (7), (8), (10)",
                             lambda: check_printed_ik(1)))
    result += [
        Obligation("M_structured_equals_lagrangian", name,
                   "M = J^T M_x J + rods + rotors equals d^2T/dv^2 of the Lagrangian (lagrangian.py)",
                   lambda: check_mass_matrices_agree(_derived(model_ref))),
        Obligation("Cv_structured_equals_christoffel", name,
                   "emitted C(q, v) v equals the Christoffel C v of lagrangian.py (same Coriolis torque)",
                   lambda: check_coriolis_agree(_derived(model_ref))),
        Obligation("Mdot_minus_2C_skew", name,
                   "M'(q) - 2 C(q, v) is skew-symmetric, i.e. M' = C + C^T as (21) uses",
                   lambda: check_skew(_derived(model_ref))),
        Obligation("M_positive_definite", name,
                   "M(q) symmetric, M(q) >= diag(J_c1, J_c2) > 0 at every q of the workspace where the "
                   "pose is regular (det A != 0)", lambda: check_positive_definite(_derived(model_ref))),
        Obligation("M_symmetric", name, "M(q) = M(q)^T",
                   lambda: zero_residual(_derived(model_ref).structured.M - _derived(model_ref).structured.M.T)),
    ]
    result.append(Obligation(
        "theta3_text_definition", "motion_simulator",
        "Fig. 3 text: theta_3i is the angle between y_i and the projection of B_iC_i on the y_i z_i plane, "
        "consistent with the y row n cos theta_3 of (4)", check_theta3_as_projection_angle, erratum=True))
    c1, a1, a2 = model.legs[0].c, model.legs[0].a, model.legs[1].a
    result += [
        Obligation("printed_c2_symmetric_legs", "motion_simulator",
                   "(20) as printed: leg 2 spans |A_2C_2| = |A_1C_1| at the neutral pose like leg 1 "
                   "(a2 mirrors a1; the legs are identical)",
                   lambda: _equal_spans(PRINTED_C2, a2, c1, a1), erratum=True),
        Obligation("mirrored_c2_symmetric_legs", "motion_simulator",
                   "with c2 = [-0.34, -0.502, 0.107] (mirror of c1) |A_2C_2| = |A_1C_1| at the neutral pose",
                   lambda: _equal_spans((-c1[0], c1[1], c1[2]), a2, c1, a1)),
    ]
    return result


def _equal_spans(c2, a2, c1, a1):
    s2, s1 = _span_at_neutral(c2, a2), _span_at_neutral(c1, a1)
    if s2 == s1:
        return Verdict(True, "0", f"|A C|^2 = {s1} m^2 for both legs")
    return Verdict(False, f"{s2} - {s1} m^2",
                   f"|A_2C_2| = {float(sp.sqrt(s2)):.4f} m, |A_1C_1| = {float(sp.sqrt(s1)):.4f} m")
