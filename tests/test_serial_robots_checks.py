"""Serial-robot obligations state their method and never over-claim.

proved only by structure; exact agreement at rational points is 'undecided' (evidence); a
mismatch at a rational point is 'refuted' with the exact point and numbers printed.
"""

import warnings
from dataclasses import replace

import pytest

from symrep.proofs import serial_robot
from symrep.proofs.obligation import PROVED, REFUTED, UNDECIDED, Obligation, Verdict, discharge
from symrep.proofs.serial_chain import check_positive_definite


def _results(ref):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return {r.name: r for r in map(discharge, serial_robot.obligations(ref))}


def test_puma_structure_proofs_and_rational_point_evidence():
    results = _results("puma560")
    assert {n: r.status for n, r in results.items()} == {
        "M_symmetric": PROVED, "M_positive_semidefinite": PROVED,
        "M_positive_definite": PROVED,            # every PUMA joint has armature > 0
        "Mdot_minus_2C_skew": PROVED, "bias_equals_Cv_plus_g": UNDECIDED,
        "lagrangian_equals_newton_euler": UNDECIDED}
    assert "exact by structure" in results["M_positive_definite"].detail
    for name in ("bias_equals_Cv_plus_g", "lagrangian_equals_newton_euler"):
        assert "holds exactly at 4 rational points" in results[name].detail
        assert "evidence not proof" in results[name].detail


def test_panda_without_armature_leaves_positive_definiteness_undecided():
    result = _results("panda")["M_positive_definite"]
    assert result.status == UNDECIDED and "certificate not found" in result.detail


def test_a_mismatch_at_a_rational_point_is_refuted_with_the_point(monkeypatch):
    """Break Newton-Euler by a tiny exact offset: the exact comparison must see it."""
    original = serial_robot.rnea_program

    def broken(program, robot, q, v, a, **kw):
        tau = original(program, robot, q, v, a, **kw)
        return [tau[0] + serial_robot.sp.Rational(1, 10**30)] + tau[1:]

    monkeypatch.setattr(serial_robot, "rnea_program", broken)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        _, _, exact, replaced = serial_robot._robots("ur5")
    result = discharge(Obligation("x", "ur5", "x", lambda: serial_robot.check_lagrangian_equals_newton_euler(
        exact, replaced, points=1)))
    assert result.status == REFUTED
    assert "tan(q1/2)=" in result.detail and "entry 0" in result.residual


def test_an_indefinite_mass_matrix_is_refuted_exactly():
    """A negative mass (not loadable from a file) makes M indefinite: refuted at a printed point."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        model, robot, exact, replaced = serial_robot._robots("ur5")
    links = list(exact.links)
    links[5] = replace(links[5], mass=serial_robot.sp.Integer(-50), first_moment=links[5].first_moment * -50,
                       inertia_origin=-links[5].inertia_origin * 1000)
    verdict = serial_robot.check_mass_matrix_pd(model, robot, replace(exact, links=tuple(links)), replaced, points=2)
    assert verdict.decided and not verdict.holds and "not positive definite at tan(q1/2)=" in verdict.detail


def test_no_certificate_is_undecided_not_refuted():
    """The old false 'refuted': a PD matrix whose minors have no sum-of-positive-terms form."""
    q = serial_robot.sp.Symbol("q", real=True)
    # det = 2 - sin(q)**2 - 0 > 0 for every q, but not as a sum of positive terms
    M = serial_robot.sp.Matrix([[2, serial_robot.sp.sin(q)], [serial_robot.sp.sin(q), 1]])
    verdict = check_positive_definite(M)
    assert not verdict.holds and not verdict.decided and "certificate not found" in verdict.detail
    result = discharge(Obligation("M_positive_definite", "m", "M > 0", lambda: verdict))
    assert result.status == UNDECIDED


@pytest.mark.parametrize("verdict, status", [(Verdict(True), PROVED), (Verdict(False, "1"), REFUTED),
                                             (Verdict(False, "0", "why", decided=False), UNDECIDED)])
def test_status_vocabulary(verdict, status):
    assert discharge(Obligation("o", "m", "s", lambda: verdict)).status == status
