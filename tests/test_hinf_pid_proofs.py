"""Hong (2007) proof obligations: every claim decided exactly, and the checks can refute."""

import pytest
import sympy as sp

from symrep.control.hinf_pid import bound, conditions, symbolic as hs
from symrep.apps.hinf_pid import obligations as hinf_pid
from symrep.cli.check import all_obligations
from symrep.proofs.exact import zero_residual
from symrep.proofs.obligation import PROVED, REFUTED_AS_EXPECTED, discharge

pytestmark = pytest.mark.slow   # minutes: scheduled first (tests/conftest.py)

ERRATA = {"hinf_pid_bound_40_printed", "hinf_pid_tuning_rules_42_printed",
          "hinf_pid_always_stable_printed",
          *(f"hinf_pid_cost_factorisation_46_printed_n{n}" for n in hinf_pid.JOINT_COUNTS)}


@pytest.fixture(scope="module")
def results():
    return {o.name: discharge(o) for o in hinf_pid.obligations()}


def test_every_obligation_is_decided_as_stated(results):
    assert len(results) == 16 * len(hinf_pid.JOINT_COUNTS) + 7
    for name, result in results.items():
        expected = REFUTED_AS_EXPECTED if name in ERRATA else PROVED
        assert result.status == expected, (name, result.residual, result.detail)


def test_provider_is_registered_in_the_catalog():
    names = {o.name for o in all_obligations()}
    assert "hinf_pid_hji_26_n2" in names and "hinf_pid_bound_39_40" in names


def test_conditions_are_reported_against_the_paper(results):
    assert "sufficient, not necessary" in results["hinf_pid_P_condition_28_n2"].detail
    assert "necessary and sufficient" in results["hinf_pid_Q_condition_33_n2"].detail


def _hji(n, Q):
    gains, state, _, fp = hinf_pid._symbolic(n)
    _, V, ss = hinf_pid._function_setup(n)
    return hs.hji(V, state.x, fp.t, ss, hs.control_weight_inverse(gains), Q, gains.gamma)


def test_hji_check_refutes_a_wrong_state_weight():
    gains = hinf_pid._symbolic(2)[0]
    K, KP, KI = gains.K, gains.KP, gains.KI
    wrong = sp.diag(KI**2 * K, (KP**2 - KI) * K, K)          # K_P^2 - K_I instead of - 2 K_I
    assert not zero_residual(_hji(2, wrong)).holds
    assert zero_residual(_hji(2, hs.state_weight(gains))).holds


def test_hji_check_refutes_a_constrained_c_that_breaks_the_lagrange_property():
    n = 1
    gains, state, _, fp = hinf_pid._symbolic(n)
    P = hs.lyapunov_matrix(fp.M, gains)
    V = hs.value_function(P, state.x)
    ss = hs.factored_state_space(fp.M, 2 * fp.C, gains)      # C + C^T = 2 Mdot, not Mdot
    H = hs.hji(V, state.x, fp.t, ss, hs.control_weight_inverse(gains), hs.state_weight(gains),
               gains.gamma)
    assert not zero_residual(H).holds


def test_derived_q_depends_on_r():
    """With R = K^-1 (no 1/gamma^2) the Riccati equation needs a different Q."""
    n = 1
    gains, _, plant, _ = hinf_pid._symbolic(n)
    P = hs.lyapunov_matrix(plant.M, gains)
    ss = hs.factored_state_space(plant.M, plant.C, gains)
    ric = hs.riccati(P, hs.time_derivative(P, plant.rates()), ss, gains.K, hs.state_weight(gains),
                     gains.gamma)
    assert not zero_residual(ric).holds


def test_condition_comparison_detects_each_direction():
    a, b = sp.symbols("a b", positive=True)
    assert conditions.compare(a**2 - b, a**2 - 2 * b).verdict == "sufficient, not necessary"
    assert conditions.compare(a**2 - 2 * b, a**2 - b).verdict == "necessary, not sufficient"
    assert conditions.compare(a - b, a - b).verdict == "necessary and sufficient"


def test_counterexample_really_solves_the_closed_loop_and_exceeds_the_printed_bound():
    example = bound.counterexample()
    assert all(zero_residual(r).holds for r in bound.ode_residuals(example))
    lower, printed, upper = bound.counterexample_margin(example)
    # independent float evaluation of the closed form at the end point
    s1 = float(example.s1.subs(example.tau, example.T2))
    s2 = float(example.s2.subs(example.tau, example.T2))
    assert float(lower) <= s1**2 + s2**2 <= float(upper)
    assert s1**2 + s2**2 > float(printed) * 1.5


def test_exact_checks_fail_on_a_wrong_bound_step():
    k, gamma = sp.symbols("k gamma", positive=True)
    assert not zero_residual(gamma**4 / (2 * k * gamma**2 + 1) - gamma**4 / (k * gamma**2 + 1)).holds
