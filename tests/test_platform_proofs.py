"""Obligations of platform mechanisms: the per-leg-type IK into the loop closure is exactly zero
(and a wrong branch is not); Hong's platform file has the motion_simulator kind's closure; the
interval certificates prove reachability and regularity on declared boxes and say undecided (not
refuted) when they cannot."""

import pytest
import sympy as sp

from symrep.kinematics.leg_types import rotary_leg
from symrep.kinematics.platform_closure import symbolic_platform
from symrep.models import load_model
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


def test_rotary_hexapod_regularity_is_reported_undecided_by_symrep_check(monkeypatch, capsys):
    # The declared box needs more than the 6000-box limit (docs/parallel_mechanisms.md); a small
    # limit reaches the same outcome in seconds: status undecided (exit 1), never error or refuted.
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
