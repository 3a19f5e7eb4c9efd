"""The SCARA obligations are proved exactly, and the checks can refute what is false."""

import sympy as sp

from symrep.mechanics.lagrangian import LagrangianDynamics
from symrep.cli.check import all_obligations
from symrep.proofs.exact import equal, positivity_certificate, zero_residual
from symrep.proofs.obligation import (ERROR, PROVED, REFUTED, REFUTED_AS_EXPECTED, Obligation,
                                      Verdict, discharge)
from symrep.proofs.serial_chain import (_derived, check_positive_definite, check_skew_symmetry,
                                        check_symmetric)


def test_every_scara_obligation_is_proved():
    results = {r.name: r for r in map(discharge, all_obligations(["scara"]))}
    assert set(results) == {"M_symmetric", "M_positive_definite", "Mdot_minus_2C_skew",
                            "lagrangian_equals_newton_euler"}
    for result in results.values():
        assert result.status == PROVED, (result.name, result.residual, result.detail)
        assert result.seconds >= 0


def test_skew_symmetry_check_refutes_a_wrong_coriolis_matrix():
    dyn = _derived("scara").dynamics
    wrong = LagrangianDynamics(dyn.q, dyn.v, dyn.M, 2 * dyn.C, dyn.g)   # 2C does not factor M'
    verdict = check_skew_symmetry(wrong)
    assert not verdict.holds and verdict.residual != "0"


def test_symmetry_check_refutes_an_asymmetric_matrix():
    q = sp.Symbol("q", real=True)
    assert not check_symmetric(sp.Matrix([[1, sp.cos(q)], [0, 1]])).holds


def test_positive_definiteness_is_certified_not_sampled():
    a, b = sp.symbols("a b", positive=True)
    q = sp.Symbol("q", real=True)
    assert check_positive_definite(sp.Matrix([[a + b, b * sp.cos(q)], [b * sp.cos(q), b]])).holds
    # indefinite for some q: det = a*b + b**2 - 4*b**2*cos(q)**2 (< 0 at q = 0 when a < 3b)
    assert not check_positive_definite(sp.Matrix([[a + b, 2 * b * sp.cos(q)], [2 * b * sp.cos(q), b]])).holds


def test_positivity_certificate_rejects_sign_indefinite_and_zero_expressions():
    a = sp.Symbol("a", positive=True)
    x = sp.Symbol("x", real=True)
    assert positivity_certificate(a + x**2).holds
    assert positivity_certificate(1 + sp.sin(x)**2 + sp.cos(x)**2).holds
    assert not positivity_certificate(a - x**2).holds
    assert not positivity_certificate(x**2).holds          # >= 0 but not > 0 at x = 0
    assert not positivity_certificate(a + x).holds


def test_zero_residual_uses_the_pythagorean_identity_exactly():
    x, y = sp.symbols("x y", real=True)
    assert zero_residual(sp.sin(x + y) - sp.sin(x) * sp.cos(y) - sp.cos(x) * sp.sin(y)).holds
    assert zero_residual(sp.cos(2 * x) - 1 + 2 * sp.sin(x)**2).holds
    assert equal((x**2 - 1) / (x - 1), x + 1).holds
    refuted = zero_residual(sp.sin(x)**2 - sp.cos(x)**2)
    assert not refuted.holds and refuted.residual != "0"


def test_status_classification_of_errata_and_errors():
    holds = Obligation("a", "m", "true claim", lambda: Verdict(True))
    fails = Obligation("b", "m", "false claim", lambda: Verdict(False, "x"))
    erratum = Obligation("c", "m", "printed, false", lambda: Verdict(False, "x"), erratum=True)
    surprising = Obligation("d", "m", "printed, expected false", lambda: Verdict(True), erratum=True)
    broken = Obligation("e", "m", "raises", lambda: 1 / 0)
    statuses = [discharge(o).status for o in (holds, fails, erratum, surprising, broken)]
    assert statuses == [PROVED, REFUTED, REFUTED_AS_EXPECTED, ERROR, ERROR]
    assert "ZeroDivisionError" in discharge(broken).detail
