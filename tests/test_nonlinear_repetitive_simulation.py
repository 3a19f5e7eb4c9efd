"""``symrep simulate nonlinear-repetitive``: the figures Theorem 1 predicts, measured on the example plant."""

import json

import numpy as np
import pytest

from cli_schemas import validate
from symrep.cli.main import main
from symrep.errors import SymrepError
from symrep.apps.nonlinear_repetitive.reproduction import simulate

pytestmark = pytest.mark.slow   # minutes: scheduled first (tests/conftest.py)


@pytest.fixture(scope="module")
def result(tmp_path_factory):
    return simulate(out_dir=tmp_path_factory.mktemp("nonlinear-repetitive"), params={})


def test_z_enters_Rz_under_the_proved_envelope_and_stays(result):
    conv = result["convergence"]["paper_rate"]
    assert conv["eta"] == 5.0 and conv["radius"] == pytest.approx(np.sqrt(0.2), rel=1e-12)
    assert conv["envelope_holds_robust_phase"] and conv["max_ratio_to_envelope_robust_phase"] < 1.0
    assert conv["entry_time"] is not None and conv["entry_time"] < 0.1
    assert conv["stays_after_entry"] and conv["max_abs_z_after_entry"] <= conv["radius"]
    assert all(result["state_in_region"].values())
    for rate in ("paper_rate", "sharp_rate"):   # no slower than the proved rate
        envelope = result["convergence"][rate]
        assert envelope["envelope_holds_robust_phase"]
        assert result["convergence"]["first_learning_time"] <= envelope["envelope_time_to_eps"]


def test_learning_converges_period_by_period(result):
    rows = result["periods"]
    e = [r["max_abs_e"] for r in rows]
    assert all(b < a for a, b in zip(e, e[1:])), e                 # max|e| decreasing every period
    assert e[-1] < 1e-3 * e[0]
    delta = [r["max_abs_delta_u_i"] for r in rows[2:]]
    assert all(b < a for a, b in zip(delta, delta[1:])), delta     # learning term settles
    rms = [r["rms_u_i_minus_u_d"] for r in rows[1:]]
    assert all(b < a for a, b in zip(rms, rms[1:])), rms           # u_i approaches u_d


def test_chattering_is_far_below_constant_magnitude_switching(result):
    paper, classic = result["comparison"]["paper"], result["comparison"]["classic"]
    assert classic["total_variation_u_last_period"] > 100 * paper["total_variation_u_last_period"]
    assert paper["steady_state_max_abs_e"] < classic["steady_state_max_abs_e"]
    assert not classic["max_abs_e_decreasing_every_period"]


def test_plots_are_png_files(result):
    assert len(result["plots"]) == 4
    for path in result["plots"]:
        with open(path, "rb") as handle:
            assert handle.read(8) == b"\x89PNG\r\n\x1a\n"


def test_cli_json_and_parameter_validation(capsys):
    assert main(["simulate", "nonlinear-repetitive", "--json", "--no-plots", "--param", "periods=2"]) == 0
    document = validate("simulate", json.loads(capsys.readouterr().out))
    assert document["periods"][1]["period"] == 1 and "comparison" in document
    with pytest.raises(SymrepError, match="periods"):
        simulate(params={"periods": "1"})
    with pytest.raises(SymrepError, match="unknown --param"):
        simulate(params={"gain": "2"})
