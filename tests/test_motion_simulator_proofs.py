"""Hong (2007) obligations are proved exactly; the checks refute what is false."""

import sympy as sp

from symrep.kinematics.leg_ik import derive_generic_leg_ik
from symrep.kinematics.loop_closure import leg_vector
from symrep.mechanics.lagrangian import LagrangianDynamics
from symrep.cli.check import all_obligations
from symrep.proofs.motion_simulator import _derived, check_skew
from symrep.proofs.obligation import PROVED, REFUTED_AS_EXPECTED, discharge
from symrep.proofs.radicals import zero_with_radicals

EXPECTED = {
    "rotation_eq1": PROVED, "loop_closure_eq4": PROVED, "ik_into_loop_closure_leg1": PROVED,
    "ik_into_loop_closure_leg2": PROVED, "ik_matches_printed_6_to_10": PROVED,
    "M_structured_equals_lagrangian": PROVED, "Cv_structured_equals_christoffel": PROVED,
    "Mdot_minus_2C_skew": PROVED, "M_positive_definite": PROVED, "M_symmetric": PROVED,
    "printed_c2_symmetric_legs": REFUTED_AS_EXPECTED, "mirrored_c2_symmetric_legs": PROVED,
    "theta3_text_definition": REFUTED_AS_EXPECTED,
}


def test_every_motion_simulator_obligation_has_its_expected_status():
    results = {r.name: r for r in map(discharge, all_obligations(["motion_simulator"]))}
    assert {k: r.status for k, r in results.items()} == EXPECTED, {
        k: (r.status, r.detail, r.residual) for k, r in results.items() if r.status != EXPECTED.get(k)}


def test_radical_check_refutes_a_wrong_ik():
    g = derive_generic_leg_ik(1)
    t1, t2, t3 = sp.symbols("t1 t2 t3", real=True)
    lhs = sp.expand_trig(leg_vector(g.m, g.n, t1, t2, t3))
    wrong_branch = lhs.xreplace({t1: g.theta1, t2: -g.theta2, t3: g.theta3}) - g.p
    assert not zero_with_radicals(wrong_branch).holds
    right = lhs.xreplace({t1: g.theta1, t2: g.theta2, t3: g.theta3}) - g.p
    assert zero_with_radicals(right).holds


def test_skew_check_refutes_a_wrong_coriolis_matrix():
    derived = _derived("motion_simulator")
    s = derived.structured

    class Wrong:  # the same derived object with C replaced by 2C
        def __getattr__(self, name):
            return getattr(derived, name)
    wrong = Wrong()
    wrong.structured = LagrangianDynamics(s.q, s.v, s.M, 2 * s.C, s.g)
    assert not check_skew(wrong).holds
