"""``symrep ik`` / ``fk`` / ``workspace``: the JSON of the issue, per-leg errors, PNG files."""

import json
import subprocess
import sys

import numpy as np

from symrep.kinematics.motion_simulator_ik import inverse_kinematics
from symrep.models import load_model


def symrep(*args):
    return subprocess.run([sys.executable, "-m", "symrep.cli.main", *args], capture_output=True, text=True)


def test_ik_json_is_the_documented_document():
    run = symrep("ik", "--roll", "10", "--pitch", "-5", "--degrees", "--json")
    assert run.returncode == 0, run.stderr
    doc = json.loads(run.stdout)
    assert {"theta1", "theta2", "theta3", "geometry", "legs"} <= set(doc)   # issue 13: legs added
    assert doc["geometry"] == {"c": [[0.34, -0.502, 0.107], [-0.34, -0.502, 0.107]],
                               "a": [[0.34, -0.441, -0.615], [-0.34, -0.441, -0.615]], "m": 0.3, "n": 0.7}
    solution = inverse_kinematics(load_model("motion_simulator"), np.radians(10), np.radians(-5))
    assert doc["theta1"] == solution.theta1.tolist() and doc["theta3"] == solution.theta3.tolist()


def test_ik_unreachable_exits_3_with_the_leg_and_condition():
    run = symrep("ik", "--roll", "0", "--pitch", "0", "--config", "motion_simulator_printed_c2")
    assert run.returncode == 3 and "leg 2 (leg2): |p_2y / n| <= 1" in run.stderr


def test_fk_inverts_ik_from_the_command_line():
    theta = inverse_kinematics(load_model("motion_simulator"), 0.2, -0.1).theta1
    run = symrep("fk", "--theta11", repr(float(theta[0])), "--theta12", repr(float(theta[1])), "--json")
    assert run.returncode == 0, run.stderr
    doc = json.loads(run.stdout)
    assert abs(doc["roll"] - 0.2) < 1e-12 and abs(doc["pitch"] + 0.1) < 1e-12


def test_workspace_writes_the_map_and_reference_plots(tmp_path):
    run = symrep("workspace", "--points", "7", "--out", str(tmp_path), "--json")
    assert run.returncode == 0, run.stderr
    doc = json.loads(run.stdout)
    assert doc["reachable_fraction"] == 1.0 and len(doc["files"]) == 3
    for name in doc["files"]:
        assert open(name, "rb").read(8) == b"\x89PNG\r\n\x1a\n"


def test_derive_prints_the_derived_quantities():
    run = symrep("derive", "motion_simulator", "--json")
    assert run.returncode == 0, run.stderr
    doc = json.loads(run.stdout)
    assert doc["kind"] == "motion_simulator" and doc["parameters"]["M_p"] == 750.0
    assert doc["quantities"]["leg IK, branch +1: theta_3 (6)"] == {"expression": "acos(p_y/n)"}
