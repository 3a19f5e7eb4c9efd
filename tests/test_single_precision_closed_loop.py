"""The closed-loop effect of the float controllers on the reproductions, on the host: the same double
loop (plant, integrator, and for the SCARA the computed torque) driven by the double controller and
by the float one (``--precision single``), compared sample by sample.

Bounds, relative to the largest tracking error the double loop leaves in its last period:

* fuzzy repetitive, fixed k_r: 1e-3. With double accumulators (the period rings and the G_f history,
  ACCUMULATOR) the float controller rounds e, its coefficients, k_r and its output at float's unit
  roundoff u = 6e-8. The learned u_r cancels the repeated part of the error, so its relative
  rounding shows up against the much smaller error left over: the bound allows 1.7e4 u (measured
  1.2e-4 = 2000 u; with float rings it was 4.9e-3, docs/cortex_m4.md).
* fuzzy repetitive, fuzzy k_r: 5e-2. Once per period the tuner turns max|e| into a gain factor
  through a float centroid over 1001 points and powf: k_r itself differs (measured 6e-5 relative),
  and each period's gain steers the next; the figure (measured 1.4e-2) stays far below the
  differences the reproduction reports (convergence times to 1 s, gains to 3 digits).
* pendulum (Seo & Lee (7)): 1e-3 (measured 1.4e-5): float rounding of u (|u| <= 120, 7e-6 absolute)
  on a plant with a strictly stable error dynamics (5); the float learning memory does not drift.

The recorded figures (symrep/codegen/data/single_precision.json, quoted in manifest.json) must be
the ones measured here.
"""

import json

import pytest

from symrep.apps.fuzzy_repetitive import single_precision as fuzzy_repetitive
from symrep.apps.fuzzy_repetitive.units import build_unit as fuzzy_repetitive_unit
from symrep.apps.nonlinear_repetitive import single_precision as nonlinear_repetitive
from symrep.codegen import precision
from symrep.codegen.emit import render_tree
from symrep.codegen.files import write_tree
from symrep.kinds import emission_units
from symrep.runtime.native import GENERATED, build_library

pytestmark = pytest.mark.slow   # minutes: scheduled first (tests/conftest.py)

BOUNDS = {"fuzzy_repetitive_perturbed_fixed": 1e-3, "fuzzy_repetitive_perturbed_fuzzy": 5e-2, "pendulum": 1e-3}


@pytest.fixture(scope="module")
def single_tree(tmp_path_factory):
    """The pendulum and the fuzzy repetitive unit emitted in single precision, built."""
    out = tmp_path_factory.mktemp("single-loops")
    write_tree(render_tree(emission_units("pendulum", "single") + [fuzzy_repetitive_unit("scara", "single")]), out)
    build_library(GENERATED)
    build_library(out)
    return out


@pytest.fixture(scope="module")
def measured(single_tree):
    result = {f"fuzzy_repetitive_{case}": fuzzy_repetitive.closed_loop_effect(single_tree, case)
              for case in fuzzy_repetitive.CASES}
    result[nonlinear_repetitive.MODEL] = nonlinear_repetitive.closed_loop_effect(single_tree)
    return result


@pytest.mark.parametrize("loop", sorted(BOUNDS))
def test_float_controller_changes_the_tracking_error_within_the_bound(measured, loop):
    figures = measured[loop]
    for axis, (relative, difference) in enumerate(zip(figures["difference_over_last_max"],
                                                       figures["max_abs_difference"])):
        assert 0 < difference and relative < BOUNDS[loop], (loop, axis, figures)
    if "final_gain" in figures:
        for double, single in zip(figures["final_gain"]["double"], figures["final_gain"]["single"]):
            assert single == pytest.approx(double, rel=1e-4)


def test_recorded_figures_are_the_measured_ones(measured):
    recorded = precision.recorded_closed_loop()
    assert set(recorded) == set(measured), "run bench/bench_cortex_m4.py --write-precision"
    for loop, figures in measured.items():
        assert recorded[loop]["case"] == figures["case"]
        for key in ("max_abs_difference", "difference_over_last_max"):
            assert recorded[loop][key] == pytest.approx(figures[key], rel=1e-2), (loop, key)
    quoted = json.loads((GENERATED / "manifest.json").read_text())["single_precision_error"]["closed_loop"]
    assert quoted == recorded, "re-emit generated/ after the measurement (symrep emit --all)"
