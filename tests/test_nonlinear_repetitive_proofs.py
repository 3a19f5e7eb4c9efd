"""Seo & Lee proof obligations: each exact check proves or refutes what it should, and the
certificate machinery rejects wrong certificates (so a passing obligation means something)."""

import json

import pytest
import sympy as sp

from symrep.cli.main import main
from symrep.apps.nonlinear_repetitive import obligations as theorem
from symrep.proofs.nonnegativity import certified_nonnegative, manifestly_nonnegative, refuted_at
from symrep.proofs.obligation import PROVED, REFUTED_AS_EXPECTED, discharge
from symrep.proofs.nonlinear_class import check_periodic, obligations as model_obligations
from symrep.models import load_model

ERRATA = {"eq6_printed_literal", "eq9_uf_printed", "eq9_cross_term_needs_full_error", "eq11_printed",
          "eq12_printed", "eq13_RV1_printed", "Rz_radius_statement", "Rz_radius_proof",
          "eq7_learning_printed", "eq17_printed", "eq18_printed", "eq19_printed"}


@pytest.fixture(scope="module")
def results():
    return {o.name: discharge(o) for o in theorem.obligations()}


def test_every_step_of_the_proof_is_decided_as_expected(results):
    for name, result in results.items():
        expected = REFUTED_AS_EXPECTED if name in ERRATA else PROVED
        assert result.status == expected, (name, result.residual, result.detail)
    assert ERRATA <= set(results)
    for step in ("eq4_error_equation", "eq6_z_dynamics", "eq9_completing_square", "eq9_bound",
                 "eq10_rate_paper", "eq12_13_corrected", "Rz_radius_corrected", "eq18_V2_derivative",
                 "eq19_L2", "hybrid_robust_branch"):
        assert results[step].status == PROVED


def test_errata_report_their_exact_residual(results):
    assert results["eq11_printed"].residual == "-2*eta*V1(t)*exp(-eta*t)"
    assert results["eq7_learning_printed"].residual == "-u_f_prev + u_i_prev"
    assert results["eq9_uf_printed"].residual.startswith("-2 < 0")
    assert results["eq18_printed"].residual.startswith("-3/4 < 0")
    assert "g_u/(g_l*k_a*k_s)" in results["Rz_radius_statement"].residual


def test_the_rate_is_capped_by_the_proof():
    # 2 k_a / g_u is the sharpest rate (10) gives; anything faster is not certified.
    assert theorem.check_eq10(2 * theorem.k_a / theorem.g_u).holds
    assert not theorem.check_eq10(3 * theorem.k_a / theorem.g_u).holds


def test_hybrid_condition_is_needed():
    mu = sp.Symbol("mu", nonnegative=True)
    c = 1 / (4 * theorem.k_s)
    dV1 = -theorem.k_a * theorem.zeta**2 + c
    # with eps^2 = 1/(4 k_a k_s) - mu, at |z| = eps the bound (9) allows V1' = k_a mu > 0
    too_small = (-dV1).subs(theorem.zeta, sp.sqrt(c / theorem.k_a - mu))
    assert sp.simplify(too_small + theorem.k_a * mu) == 0
    assert not certified_nonnegative(too_small, theorem.k_a * mu, "wrong sign").holds


def test_printed_switching_term_fails_the_cross_term_cancellation_but_corrected_holds():
    assert theorem.check_uf_identity().holds
    assert not theorem.check_uf_printed().holds


def test_certificates_must_be_identical_and_structurally_nonnegative():
    x, y = sp.symbols("x y", real=True)
    a = sp.Symbol("a", nonnegative=True)
    assert certified_nonnegative(x**2 - 2 * x * y + y**2, (x - y)**2, "square").holds
    assert not certified_nonnegative(x**2 + y**2, (x - y)**2, "wrong identity").holds
    assert not certified_nonnegative(x - y, x - y, "not manifest").holds
    assert manifestly_nonnegative(a * (x - y)**2 + sp.exp(x) + 3)
    assert not manifestly_nonnegative(x * a) and not manifestly_nonnegative(-a)
    assert not refuted_at(x - 1, {x: 0}, "").holds and refuted_at(x - 1, {x: 2}, "").holds


def test_model_obligations_hold_and_periodicity_is_really_checked(tmp_path):
    for ref in ("pendulum", "pendulum_violating"):
        assert all(discharge(o).status == PROVED for o in model_obligations(ref))
    text = (load_model("pendulum").path)
    wrong = tmp_path / "wrong_period.toml"
    wrong.write_text(open(text).read().replace("period = 2.0 ", "period = 3.0 ")
                     .replace("rate_hz = 1000.0", "rate_hz = 100.0"))
    model = load_model(wrong)
    assert not check_periodic(model, model.x_d).holds


def test_symrep_check_passes_for_nonlinear_repetitive_including_the_violating_model(capsys):
    assert main(["check", "--model", "pendulum_violating", "--name", "*periodic"]) == 0
    capsys.readouterr()
    assert main(["check", "--name", "eq9_*", "--json"]) == 0    # standalone providers: no --model
    records = [r for r in json.loads(capsys.readouterr().out)["results"] if r["model"] == "nonlinear_repetitive"]
    assert {r["name"]: r["status"] for r in records}["eq9_uf_printed"] == REFUTED_AS_EXPECTED
    assert len(records) == 7
