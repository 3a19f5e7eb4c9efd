"""``symrep ik`` / ``fk`` / ``workspace`` on every parallel model (issue 13, item 6): the JSON
documents, FK(IK(pose)) = pose through the command line, per-leg reasons of an unreachable pose
(JSON on stdout, exit 3), and one-line usage errors (exit 2) for a coordinate that is not free and a
wrong number of actuator values.

Most runs call the console script's ``main`` in this process (the same entry, caches shared);
one runs the installed module as a process to check stdout, stderr and the exit status together.
"""

import json
import math
import shutil
import subprocess
import sys

import numpy as np
import pytest

from symrep.cli.main import EXIT_DOMAIN, EXIT_OK, EXIT_USAGE, main
from symrep.kinematics.motion_simulator_ik import inverse_kinematics as motion_simulator_ik
from symrep.kinematics.platform_ik import ik
from symrep.models import load_model
from symrep.models.loading import resolve_model_path

# A pose inside each model's declared range, given as CLI options (degrees for the angles).
POSES = {
    "stewart_6ups": {"x": 0.02, "y": -0.01, "z": 1.03, "roll": 3.0, "pitch": -2.0, "yaw": 4.0},
    "rotary_hexapod_6rss": {"x": 0.005, "y": -0.004, "z": 0.355, "roll": 2.0, "pitch": -1.5, "yaw": 3.0},
    "hong_simulator": {"roll": 10.0, "pitch": -5.0},
}
ROUND_TRIP = 1e-12     # m and rad: Newton stops after a step <= 1e-8, its error then ~1e-16


def one_line(err):
    lines = [line for line in err.splitlines() if line.strip()]
    assert "Traceback" not in err and len(lines) == 1, err
    return lines[0]


def run(capsys, *argv):
    code = main([str(a) for a in argv])
    captured = capsys.readouterr()
    return code, captured.out, captured.err


def options(pose):
    return [item for name, value in pose.items() for item in (f"--{name}", repr(value))]


def si(pose):
    return {c: math.radians(v) if c in ("roll", "pitch", "yaw") else v for c, v in pose.items()}


@pytest.fixture(params=[*POSES, "toml_path"])
def model_ref(request, tmp_path):
    if request.param != "toml_path":
        return request.param, request.param
    path = tmp_path / "my_hexapod.toml"      # a user's file of the kind (a copy of the Stewart platform)
    shutil.copy(resolve_model_path("stewart_6ups"), path)
    return str(path), "stewart_6ups"


def test_ik_then_fk_round_trip_through_the_cli(capsys, model_ref):
    ref, shipped = model_ref
    pose = POSES[shipped]
    code, out, err = run(capsys, "ik", ref, *options(pose), "--degrees", "--json")
    assert code == EXIT_OK, err
    doc = json.loads(out)
    model = load_model(ref)
    expected = ik(model, si(pose))
    assert doc["reachable"] is True and "unreachable" not in doc
    assert [leg["name"] for leg in doc["legs"]] == [leg.name for leg in model.legs]
    assert [leg["value"] for leg in doc["legs"]] == expected.values.tolist()
    assert [leg["unit"] for leg in doc["legs"]] == ["rad" if leg.type == "RSS" else "m" for leg in model.legs]
    assert all(leg["margin"] > 0 for leg in doc["legs"])
    values = [leg["value"] for leg in doc["legs"]]
    code, out, err = run(capsys, "fk", ref, "--actuators", *map(repr, values), "--json")
    assert code == EXIT_OK, err
    doc = json.loads(out)
    assert set(doc["pose"]) == {"x", "y", "z", "roll", "pitch", "yaw"}
    assert doc["converged"] is True and 1 <= doc["iterations"] <= 30 and doc["residual"] <= 1e-12
    full = {c: model.home_of(c) for c in doc["pose"]} | si(pose)
    for c, value in full.items():
        assert abs(doc["pose"][c] - value) <= ROUND_TRIP, (c, doc["pose"][c], value)


def test_ik_text_output_names_every_leg(capsys):
    code, out, err = run(capsys, "ik", "rotary_hexapod_6rss", "--yaw", "2", "--degrees")
    assert code == EXIT_OK, err
    assert [line.split()[0] for line in out.splitlines()] == [f"leg{i}" for i in range(1, 7)]
    assert all(" deg (margin " in line for line in out.splitlines())


def test_unreachable_pose_prints_json_and_exits_3():
    # A separate process: stdout holds the JSON document, stderr the one-line reason, status 3.
    run = subprocess.run([sys.executable, "-m", "symrep.cli.main", "ik", "stewart_6ups", "--z", "1.5", "--x",
                          "0.01", "--json"], capture_output=True, text=True)
    assert run.returncode == EXIT_DOMAIN
    doc = json.loads(run.stdout)
    expected = ik(load_model("stewart_6ups"), {"z": 1.5, "x": 0.01})
    assert doc["reachable"] is False
    failed = [leg for leg in expected.legs if not leg.reachable]
    assert failed and [u["leg"] for u in doc["unreachable"]] == [leg.name for leg in failed]
    assert [u["margin"] for u in doc["unreachable"]] == [leg.margin for leg in failed]
    assert all(u["margin"] < 0 and "stroke" in u["condition"] for u in doc["unreachable"])
    assert all(leg["value"] is None for leg in doc["legs"] if not leg["reachable"])
    line = one_line(run.stderr)
    assert "unreachable" in line and f"leg {failed[0].name}:" in line and "1.35 m" in line


def test_rss_unreachable_names_the_crank_condition(capsys):
    code, out, err = run(capsys, "ik", "hong_simulator", "--roll", "60", "--pitch", "0", "--degrees", "--json")
    assert code == EXIT_DOMAIN
    doc = json.loads(out)
    assert doc["unreachable"] and all("a^2 + b^2 >= c^2" in u["condition"] and u["margin"] <= 0
                                      for u in doc["unreachable"])
    assert "a^2 + b^2 >= c^2" in one_line(err)


def test_default_model_keeps_its_fields_and_adds_legs(capsys):
    code, out, err = run(capsys, "ik", "--roll", "10", "--pitch", "-5", "--degrees", "--json")
    assert code == EXIT_OK, err
    doc = json.loads(out)
    assert {"theta1", "theta2", "theta3", "geometry", "legs"} <= set(doc)
    theta1 = motion_simulator_ik(load_model("motion_simulator"), math.radians(10), math.radians(-5)).theta1
    assert [leg["value"] for leg in doc["legs"]] == doc["theta1"] == theta1.tolist()
    assert all(leg["reachable"] and all(c["holds"] for c in leg["conditions"]) for leg in doc["legs"])
    # the same mechanism in the platform kind gives the same crank angles
    platform = ik(load_model("hong_simulator"), {"roll": math.radians(10), "pitch": math.radians(-5)})
    assert np.allclose(platform.values, theta1, rtol=0, atol=1e-12)


def test_default_model_unreachable_prints_json_and_exits_3(capsys):
    code, out, err = run(capsys, "ik", "motion_simulator_printed_c2", "--roll", "0", "--pitch", "0", "--json")
    assert code == EXIT_DOMAIN
    doc = json.loads(out)
    assert doc["reachable"] is False and doc["unreachable"][0]["leg"] == "leg2"
    assert "|p_2y / n| <= 1" in doc["unreachable"][0]["condition"] and doc["unreachable"][0]["margin"] < 0
    assert "leg 2 (leg2): |p_2y / n| <= 1" in one_line(err)


@pytest.mark.parametrize("argv, option, free", [
    (["ik", "hong_simulator", "--roll", "1", "--x", "0.1"], "--x", "roll, pitch"),
    (["ik", "--yaw", "0.1"], "--yaw", "roll, pitch"),
    (["ik", "hong_simulator", "--z", "0"], "--z", "roll, pitch"),
])
def test_a_coordinate_that_is_not_free_is_a_usage_error(capsys, argv, option, free):
    code, out, err = run(capsys, *argv)
    line = one_line(err)
    assert code == EXIT_USAGE and out == ""
    assert line.startswith(f"symrep: error: {option}: not a free coordinate of") and f"(free: {free};" in line


@pytest.mark.parametrize("argv, expected", [
    (["fk", "stewart_6ups", "--actuators", "1.1", "1.1"], "stewart_6ups expects 6 values"),
    (["fk", "hong_simulator", "--actuators", "0.1", "3.1", "0.2"], "hong_simulator expects 2 values"),
    (["fk", "rotary_hexapod_6rss"], "rotary_hexapod_6rss expects 6 values"),
    (["fk", "--actuators", "0.1"], "motion_simulator expects 2 values"),
])
def test_wrong_number_of_actuators_is_a_usage_error(capsys, argv, expected):
    code, out, err = run(capsys, *argv)
    line = one_line(err)
    assert code == EXIT_USAGE and out == "" and expected in line and line.startswith("symrep: error: --actuators:")


def test_fk_of_lengths_outside_the_stroke_is_a_domain_error(capsys):
    code, _, err = run(capsys, "fk", "stewart_6ups", "--actuators", *["2.0"] * 6)
    assert code == EXIT_DOMAIN and "outside its stroke [0.85, 1.35] m" in one_line(err)


def test_fk_default_model_reports_pose_and_residual(capsys):
    theta = motion_simulator_ik(load_model("motion_simulator"), 0.2, -0.1).theta1
    code, out, err = run(capsys, "fk", "--actuators", *map(repr, theta.tolist()), "--json")
    assert code == EXIT_OK, err
    doc = json.loads(out)
    assert abs(doc["pose"]["roll"] - 0.2) <= ROUND_TRIP and abs(doc["pose"]["pitch"] + 0.1) <= ROUND_TRIP
    assert doc["roll"] == doc["pose"]["roll"] and doc["residual"] <= 1e-12
    assert doc["iterations"] is None          # CasADi's rootfinder does not report it


@pytest.mark.parametrize("ref, axes", [("stewart_6ups", None), ("rotary_hexapod_6rss", ("x", "z")),
                                       ("hong_simulator", None)])
def test_workspace_writes_a_png_for_every_platform_model(capsys, tmp_path, ref, axes):
    extra = ["--axes", *axes] if axes else []
    code, out, err = run(capsys, "workspace", ref, "--points", "3", "--out", tmp_path, "--json", *extra)
    assert code == EXIT_OK, err
    doc = json.loads(out)
    assert doc["axes"] == list(axes or ("roll", "pitch")) and doc["reachable_fraction"] == 1.0
    assert 0 < doc["min_singularity_measure"] <= 1
    model = load_model(ref)
    assert doc["ranges"] == [list(model.range_of(a)) for a in doc["axes"]]
    (name,) = doc["files"]
    assert open(name, "rb").read(8) == b"\x89PNG\r\n\x1a\n"


def test_workspace_axes_must_be_free(capsys, tmp_path):
    code, _, err = run(capsys, "workspace", "hong_simulator", "--axes", "roll", "x", "--out", tmp_path)
    assert code == EXIT_USAGE and "--axes: must be two distinct free coordinates" in one_line(err)
    assert not list(tmp_path.iterdir())


def test_a_model_of_another_kind_is_refused(capsys):
    code, _, err = run(capsys, "ik", "scara", "--roll", "0")
    assert code == EXIT_USAGE and "must be a parallel model" in one_line(err)
