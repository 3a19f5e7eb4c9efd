"""Assumption report of Seo & Lee: the example satisfies assumptions 1-4 on its region, the
counter-example's violation is found and named, and the interval enclosures really enclose."""

import json

import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings, strategies as st

from cli_schemas import validate
from symrep.cli.main import main
from symrep.proofs.nonlinear_class_assumptions import check_assumptions, hurwitz, satisfied
from symrep.algebra.interval import enclosure
from symrep.models import load_model


@pytest.fixture(scope="module")
def reports():
    return {name: {c.name: c for c in check_assumptions(load_model(name))}
            for name in ("pendulum", "pendulum_violating")}


def test_example_plant_satisfies_every_checkable_assumption(reports):
    report = reports["pendulum"]
    assert satisfied(list(report.values()))
    assert {c.status for c in report.values()} <= {"verified", "note"}
    assert report["lipschitz_f"].value == pytest.approx(np.sqrt(17) / 2, rel=1e-12)
    assert report["g_lower"].value == pytest.approx(1.5 + 0.5 * np.cos(2.0), rel=1e-12)
    assert report["g_dot_bound"].method.startswith("interval")      # 2-D: rigorous enclosure
    assert report["g_dot_bound"].value == pytest.approx(2.0, abs=1e-6)
    assert report["xd_periodic"].method.startswith("exact")
    assert report["gain_k_l"].value == pytest.approx(2 * 5 + 0.5 * 0.5 * np.pi**2 + 2.1, rel=1e-9)


def test_counter_example_violation_is_reported_with_its_witness(reports):
    report = reports["pendulum_violating"]
    assert not satisfied(list(report.values()))
    bad = [c for c in report.values() if c.status == "violated"]
    assert [c.name for c in bad] == ["g_lower"]
    assert bad[0].value == pytest.approx(1 + 0.9 * np.cos(2.0), rel=1e-12) and "0.8" in bad[0].detail


def test_cli_exit_status_and_json(capsys):
    assert main(["assumptions", "pendulum_violating", "--json"]) == 1
    document = validate("assumptions", json.loads(capsys.readouterr().out))
    assert document["satisfied"] is False
    assert all(c["method"] for c in document["checks"])


def test_hurwitz_is_exact():
    assert hurwitz([3.0, 2.0])[0] and not hurwitz([1.0, -2.0])[0] and not hurwitz([0.0])[0]


x1, x2 = sp.symbols("x1 x2", real=True)
EXPR = sp.Rational(1, 2) * sp.sin(x1) * x2 + sp.cos(x1 * x2) ** 2 - sp.exp(x1 / 3)


@settings(max_examples=40, deadline=None)
@given(st.floats(-3, 3), st.floats(0.0, 1.0), st.floats(-3, 3), st.floats(0.0, 1.0),
       st.floats(0, 1), st.floats(0, 1))
def test_interval_enclosure_contains_every_point_of_the_box(a, wa, b, wb, s, r):
    box = {x1: (a, a + wa), x2: (b, b + wb)}
    value = float(EXPR.subs({x1: a + s * wa, x2: b + r * wb}))
    interval = enclosure(EXPR, box)
    assert float(interval.a) <= value <= float(interval.b)
