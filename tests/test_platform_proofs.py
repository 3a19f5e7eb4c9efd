"""Obligations of platform mechanisms: the per-leg-type IK into the loop closure is exactly zero
(and a wrong branch is not); Hong's platform file has the motion_simulator kind's closure; the
interval certificates prove reachability and regularity on declared boxes and say undecided (not
refuted) when they cannot."""

from types import SimpleNamespace

import numpy as np
import pytest
import sympy as sp

from symrep.kinematics.leg_types import rotary_leg
from symrep.kinematics.platform_closure import symbolic_platform
from symrep.models import load_model
from symrep.proofs.crank_enclosure import CrankEnclosure
from symrep.proofs.interval_box import certify_positive, certify_regular
from symrep.proofs.obligation import PROVED, UNDECIDED, discharge
from symrep.proofs.platform_mechanism import (check_closure_regular, check_prismatic_ik, check_rotary_ik,
                                              obligations)
from symrep.proofs.radicals import zero_with_radicals


def test_prismatic_ik_solves_the_closure():
    assert check_prismatic_ik().holds


@pytest.mark.parametrize("branch", [1, -1])
def test_rotary_ik_solves_the_closure_on_each_branch(branch):
    assert check_rotary_ik(branch, 0).holds
    assert check_rotary_ik(branch, sp.pi).holds


def test_the_other_branch_is_not_a_solution_of_a_swapped_formula():
    # Mixing the branches (cos of one, sin of the other) must not pass the same check.
    g, h = rotary_leg(1), rotary_leg(-1)
    wrong = sp.atan2(g.sin_theta, h.cos_theta)
    residual = sp.expand_trig(g.closure.xreplace({g.theta: wrong}))
    assert not zero_with_radicals(residual).holds


def test_hong_obligations_are_proved():
    results = {o.name: discharge(o) for o in obligations("hong_simulator")}
    assert set(results) >= {"closure_equals_motion_simulator", "box_reachable", "closure_regular_on_box",
                            "rss_frame_closure_leg1", "rss_frame_closure_leg2"}
    for name, result in results.items():
        assert result.status == PROVED, (name, result.detail)


def test_stewart_reachability_box_is_proved():
    (result,) = [discharge(o) for o in obligations("stewart_6ups") if o.name == "box_reachable"]
    assert result.status == PROVED


def test_regularity_certificate_on_a_sub_box_and_undecided_across_a_singularity():
    model = load_model("stewart_6ups")
    sim = symbolic_platform(model)
    small = [(lo / 8 + model.home_of(c) * 7 / 8, hi / 8 + model.home_of(c) * 7 / 8)
             for c, (lo, hi) in zip(model.free, model.ranges)]
    assert certify_regular(list(sim.pose), sim.A, small, max_boxes=50).proved
    # A 1x1 "matrix" x over [-1, 1] is singular at 0: never proved, reported with the box.
    x = sp.Symbol("x", real=True)
    result = certify_regular([x], sp.Matrix([[x]]), [(-1.0, 1.0)], max_boxes=40)
    assert not result.proved and result.failed_box is not None
    assert certify_positive([x], [x**2 + 1], [(-3.0, 3.0)]).proved
    assert not certify_positive([x], [x - 0.5], [(0.0, 1.0)], max_boxes=30).proved


def test_an_interval_check_that_cannot_decide_is_undecided_with_the_reason(monkeypatch):
    import symrep.proofs.platform_mechanism as module

    monkeypatch.setattr(module, "MAX_BOXES", 1)
    (obligation,) = [o for o in obligations("hong_simulator") if o.name == "closure_regular_on_box"]
    result = discharge(obligation)
    assert result.status == UNDECIDED and result.residual == "?"
    # 1 box examined, not passed: split in two, both still open
    assert "did not certify det A != 0" in result.detail and "2 of 2 boxes still open" in result.detail
    assert "bisection depth 1" in result.detail and "first open box" in result.detail
    verdict = check_closure_regular(load_model("hong_simulator"))
    assert not verdict.decided and not verdict.holds


def test_box_result_counts_open_and_certified_boxes():
    x = sp.Symbol("x", real=True)
    # x > 0 on (0, 1]: every box touching 0 stays open, the ones to its right are certified
    result = certify_positive([x], [x], [(0.0, 1.0)], max_boxes=10)
    assert not result.proved and result.boxes == 11
    assert result.open == 1 and result.certified == 5 and result.depth == 5
    assert result.failed_box == ((0.0, 1 / 32),)
    proved = certify_positive([x], [x + 1], [(0.0, 1.0)])
    assert proved.proved and (proved.open, proved.certified, proved.depth) == (0, 1, 0)


def test_rotary_hexapod_regularity_stopped_by_a_box_limit_is_undecided(monkeypatch, capsys):
    # The declared box needs about 2600 boxes (docs/parallel_mechanisms.md); a limit of 20 stops
    # the search: status undecided (exit 1), never error or refuted.
    import json

    import symrep.proofs.platform_mechanism as module
    from symrep.cli.main import EXIT_NOT_PROVED, main

    monkeypatch.setattr(module, "MAX_BOXES", 20)
    code = main(["check", "--model", "rotary_hexapod_6rss", "--name", "closure_regular_on_box", "--json"])
    (record,) = json.loads(capsys.readouterr().out)["results"]
    assert code == EXIT_NOT_PROVED and record["status"] == UNDECIDED, record
    assert "did not certify det A != 0" in record["detail"] and "bisection depth" in record["detail"]


def test_an_interval_search_stopped_by_its_time_limit_is_undecided():
    x = sp.Symbol("x", real=True)
    # x > 0 fails on every box touching 0, so the search never ends by itself
    result = certify_positive([x], [x], [(0.0, 1.0)], max_boxes=10**9, max_seconds=0.5)
    assert not result.proved and result.stopped_by == "the time limit of 0.5 s"
    assert "stopped at the time limit of 0.5 s" in result.undecided_reason("lower bound > 0")


def test_the_branch_root_has_the_slope_sigma_sqrt_disc():
    # The crank enclosure takes the root whose dphi/dtheta has the branch's sign to be the IK's:
    # at the branch's (cos, sin) the slope 2 r (a sin - b cos) is exactly sigma sqrt(disc).
    for branch in (1, -1):
        g = rotary_leg(branch)
        rho2 = g.a**2 + g.b**2
        slope = sp.diff(g.closure, g.theta).xreplace({sp.cos(g.theta): g.cos_theta / rho2,
                                                     sp.sin(g.theta): g.sin_theta / rho2})
        disc = g.conditions[0].expr
        assert zero_with_radicals(slope - branch * sp.sqrt(disc)).holds
        assert not zero_with_radicals(slope + branch * sp.sqrt(disc)).holds


def _sub_boxes(model, fraction, count, rng):
    box = np.array(model.ranges)
    width = (box[:, 1] - box[:, 0]) * fraction
    for _ in range(count):
        lo = rng.uniform(box[:, 0], box[:, 1] - width)
        yield lo, lo + width


@pytest.mark.parametrize("name, fraction", [("rotary_hexapod_6rss", 1 / 4), ("hong_simulator", 1 / 16)])
def test_crank_enclosure_contains_the_float_ik_at_random_poses(name, fraction):
    model = load_model(name)
    sim = symbolic_platform(model)
    cranks = CrankEnclosure(sim)
    ik = [sp.lambdify(list(sim.pose), leg.ik, "numpy") for leg in cranks.legs]
    rng = np.random.default_rng(7)
    boxes = list(_sub_boxes(model, fraction, 12, rng))
    lo, hi = np.array([b[0] for b in boxes]).T, np.array([b[1] for b in boxes]).T
    ok, t_lo, t_hi, _ = cranks(lo, hi)          # all sub-boxes in one vectorised call
    # the Newton test may fail on a box (the search then bisects it), but not on most of these
    assert ok.sum() >= 9, ok
    for b in np.flatnonzero(ok):
        poses = rng.uniform(lo[:, b, None], hi[:, b, None], (len(lo), 300))
        for k, f in enumerate(ik):
            theta = np.asarray(f(*poses), dtype=float)
            # the IK reports in (centre - pi, centre + pi]; the enclosure is of the angle mod 2 pi
            shift = np.round((theta - (t_lo[k, b] + t_hi[k, b]) / 2) / (2 * np.pi)) * 2 * np.pi
            inside = (theta - shift >= t_lo[k, b]) & (theta - shift <= t_hi[k, b])
            assert inside.all(), (name, k, lo[:, b], hi[:, b])
            # and it is not vacuous: at most three times the range sampled (300 poses in the box)
            assert t_hi[k, b] - t_lo[k, b] <= 3 * np.ptp(theta) + 1e-6


def _one_leg(x_range):
    """A planar RSS leg driving a slider x: d = (x, 1/2, 0), crank 1, rod 1 (branch -1). Its 1x1
    A = dphi/dx = 2 (x - cos theta) vanishes where the rod is parallel to the slider's normal:
    x = sqrt(3)/2 with the crank at -30 deg; |d| <= 2 (reach) up to x = sqrt(15)/2."""
    x = sp.Symbol("x", real=True)
    q = sp.Symbol("q1", real=True)
    g = rotary_leg(-1)
    binding = {g.a: x, g.b: sp.Rational(1, 2), g.h: 0, g.r: 1, g.s: 1}
    leg = SimpleNamespace(type="RSS", q=q, branch=-1, closure=g.closure.xreplace({**binding, g.theta: q}),
                          ik=g.ik(0).xreplace(binding))
    sim = SimpleNamespace(pose=sp.Matrix([x]), legs=[leg])
    A = sp.Matrix([[sp.diff(leg.closure, x)]])
    cranks = CrankEnclosure(sim)
    return cranks, certify_regular([x], A, [x_range], max_boxes=200, implicit=cranks)


def test_a_box_with_a_singular_or_unreachable_pose_is_not_certified():
    cranks, away = _one_leg((0.0, 0.8))
    assert away.proved
    # float witness of the singularity: A = 2 (x - cos theta) changes sign across sqrt(3)/2
    f = sp.lambdify(cranks.pose + cranks.symbols, 2 * (cranks.pose[0] - sp.cos(cranks.symbols[0])))
    ik = sp.lambdify(cranks.pose, cranks.legs[0].ik)
    assert f(0.8, ik(0.8)) * f(0.95, ik(0.95)) < 0
    _, across = _one_leg((0.8, 0.95))
    assert not across.proved and across.failed_box is not None
    # beyond sqrt(15)/2 = 1.936 the leg does not reach: no crank enclosure, never certified
    ok, *_ = cranks(np.array([[1.9]]), np.array([[1.95]]))
    assert not ok[0]
    _, unreachable = _one_leg((1.9, 1.95))
    assert not unreachable.proved


def test_rotary_hexapod_regularity_is_proved():
    (obligation,) = [o for o in obligations("rotary_hexapod_6rss") if o.name == "closure_regular_on_box"]
    result = discharge(obligation)
    assert result.status == PROVED, result.detail
    assert "< 1 on each of" in result.detail
