"""Seed-001 closed loop on the SCARA test plant (same interface as the motion simulator), the
Dask sweep (identical results, failures reported) and ``symrep simulate hinf-pid --json``."""

import json

import numpy as np
import pytest

from cli_schemas import validate
from symrep.cli.main import main
from symrep.apps.hinf_pid.units import build_unit as build_hinf_pid_unit
from symrep.kinds import emission_units
from symrep.codegen.emit import render_tree
from symrep.codegen.files import write_tree
from symrep.apps.hinf_pid import tuning
from symrep.errors import SymrepError
from symrep.apps.hinf_pid import reproduction as reproduction
from symrep.simulation.sweep import SERIAL, run_sweep

# SCARA: light arm, so a short sample time keeps the sampled loop close to the continuous one.
DT, DURATION = "1e-4", "0.5"


@pytest.fixture(scope="module")
def generated(tmp_path_factory):
    out = tmp_path_factory.mktemp("hinf-pid-gen")
    write_tree(render_tree(emission_units("scara") + [build_hinf_pid_unit()]), out)
    return str(out)


def _params(generated, **extra):
    base = {"plant": "scara", "dt": DT, "duration": DURATION, "generated_dir": generated,
            "scheduler": SERIAL}
    return {**base, **{k: str(v) for k, v in extra.items()}}


def _task(generated, k, gamma, controller="c", kp=30.0, ki=120.0):
    settings = reproduction.parse_params(_params(generated, controller=controller))
    return {**{key: settings[key] for key in ("plant", "dt", "substeps", "duration", "controller",
                                              "units", "generated_dir")},
            "table": "test", "k": k, "gamma": gamma, "kp": kp, "ki": ki}


def test_generated_controller_in_the_loop_equals_the_python_law(generated):
    c = reproduction.run_case(_task(generated, 2.0, 0.14, "c"))
    py = reproduction.run_case(_task(generated, 2.0, 0.14, "python"))
    # the two laws differ by a few ulps per step; over 5000 steps of a stable loop that stays tiny
    assert c["x_norm"] == pytest.approx(py["x_norm"], rel=1e-9)
    assert c["e_inf"] == pytest.approx(py["e_inf"], rel=1e-9)


def test_square_rule_at_small_k_gamma_squared(generated):
    """k = 2, gamma 0.28 -> 0.14 -> 0.07: k gamma^2 <= 0.16, ratios near 4 (not near 2)."""
    runs = [reproduction.run_case(_task(generated, 2.0, g)) for g in (0.28, 0.14, 0.07)]
    for above, current in zip(runs, runs[1:]):
        for key in ("x_norm", "e_inf"):
            assert 3.3 <= above[key] / current[key] <= 4.5, (key, above[key] / current[key])


def test_large_k_follows_the_quasi_static_gain_not_the_linear_rule(generated):
    """k = 80, gamma 0.28 -> 0.14: (41) predicts 2.21, the quasi-static gain 1.41."""
    above, current = (reproduction.run_case(_task(generated, 80.0, g)) for g in (0.28, 0.14))
    expected = tuning.quasi_static_ratio(80, 0.28, 0.14)
    for key in ("x_norm", "e_inf"):
        assert above[key] / current[key] == pytest.approx(expected, rel=0.05)
        assert above[key] / current[key] < 0.75 * tuning.predicted_ratio_41(80, 0.28, 0.14)


def test_sweep_on_a_local_cluster_is_identical_and_reports_a_failure(generated):
    tasks = [_task(generated, 2.0, 0.28), _task(generated, -1.0, 0.28), _task(generated, 2.0, 0.14)]
    serial = run_sweep(reproduction.run_case, tasks, scheduler=SERIAL)
    local = run_sweep(reproduction.run_case, tasks, scheduler=None, workers=2)
    assert [o.ok for o in local] == [True, False, True]
    assert local[1].task["k"] == -1.0 and "k: every element must be > 0" in local[1].error
    for a, b in zip(serial, local):
        assert a.ok == b.ok and a.result == b.result and a.index == b.index


def test_sweep_on_an_existing_scheduler_address(generated):
    from distributed import LocalCluster

    tasks = [_task(generated, 20.0, 0.28), _task(generated, 20.0, 0.14)]
    with LocalCluster(n_workers=1, threads_per_worker=1, dashboard_address=None) as cluster:
        remote = run_sweep(reproduction.run_case, tasks, scheduler=cluster.scheduler_address)
    serial = run_sweep(reproduction.run_case, tasks, scheduler=SERIAL)
    assert [o.result for o in remote] == [o.result for o in serial]


def test_unreachable_scheduler_is_a_clear_error():
    with pytest.raises(SymrepError, match="--scheduler: cannot reach"):
        run_sweep(reproduction.run_case, [{}], scheduler="tcp://127.0.0.1:9")


def test_unknown_or_bad_params_name_the_key():
    with pytest.raises(SymrepError, match="dt"):
        reproduction.parse_params({"dt": "0"})
    with pytest.raises(SymrepError, match="table1_gamma"):
        reproduction.parse_params({"table1_gamma": "0.1,-2"})
    with pytest.raises(SymrepError, match="unknown --param"):
        reproduction.parse_params({"gain": "1"})


def test_cli_json_document(generated, capsys, tmp_path):
    code = main(["simulate", "hinf-pid", "--json", "--out", str(tmp_path),
                 *[f"--param={k}={v}" for k, v in _params(
                     generated, table1_k="2", table1_gamma="0.28,0.14", table2_gains="3/1.2,6/2.4",
                     table2_k="2", table2_gamma="0.28").items()]])
    assert code == 0
    document = validate("simulate", json.loads(capsys.readouterr().out))
    assert [(r["k"], r["gamma"]) for r in document["table1"]] == [(2.0, 0.28), (2.0, 0.14)]
    row = document["table1"][1]
    assert row["predicted_ratio"] == pytest.approx(tuning.predicted_ratio_41(2, 0.28, 0.14))
    assert row["x_ratio"] == pytest.approx(document["table1"][0]["x_norm"] / row["x_norm"])
    assert {"kp", "ki", "x_norm", "e_inf", "predicted_ratio"} <= set(document["table2"][1])
    assert document["table2"][1]["predicted_ratio"] == pytest.approx(2.0)
    assert document["failures"] == []
    assert all(np.isfinite(r["x_norm"]) for r in document["table1"] + document["table2"])
    assert len(document["plots"]) == 2 and all(p.endswith(".png") for p in document["plots"])


def test_motion_simulator_plant_runs_and_its_routh_margin_explains_the_failures():
    """The paper's plant (committed generated/): Table 2's gains are stable, Table 1's first row
    is not -- the linear margin (k + 1/gamma^2) K_P / (lambda_max K_I) says which."""
    from symrep.runtime.native import GENERATED
    from symrep.apps.hinf_pid.plants import start_inertia

    settings = reproduction.parse_params({"duration": "1.0", "scheduler": SERIAL})
    task = {**{key: settings[key] for key in ("plant", "dt", "substeps", "duration", "controller",
                                              "units", "generated_dir")},
            "table": "test", "k": 80.0, "gamma": 0.07, "kp": 60.0, "ki": 240.0}
    result = reproduction.run_case(task)
    assert np.isfinite(result["x_norm"]) and result["e_inf"] < 1.0          # degrees
    inertia = start_inertia("motion_simulator", str(GENERATED))
    assert 10.0 < inertia[0] <= inertia[1] < 200.0                           # kg m^2, 750 kg payload
    assert reproduction.routh_margin({"k": 80.0, "gamma": 0.07, "kp": 60.0, "ki": 240.0}, inertia[-1]) > 1
    assert reproduction.routh_margin({"k": 2.0, "gamma": 0.28}, inertia[-1]) < 0.1
