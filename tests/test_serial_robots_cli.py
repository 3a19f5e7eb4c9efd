"""The README's five commands for your own robot, on a small URDF: import, derive, check, emit, build."""

import json
import subprocess
from pathlib import Path

import numpy as np

from symrep.cli.main import main
from symrep.runtime.native import NativeFunction
from symrep.models import load_model
from symrep.oracles.pinocchio_serial_chain import PinocchioDynamics


def test_five_commands_from_urdf_to_a_built_library(tmp_path, capsys):
    urdf = Path(__file__).resolve().parent / "data" / "tilted_arm.urdf"
    toml = tmp_path / "arm.toml"
    assert main(["import", str(urdf), "-o", str(toml)]) == 0
    assert main(["derive", str(toml), "--json"]) == 0
    derived = json.loads(capsys.readouterr().out)
    operations = derived["quantities"]["operations (function, mul, add, other)"]["expressions"]
    assert "inverse-dynamics" in [row[0] for row in operations]
    assert main(["check", "--model", str(toml), "--json"]) == 1          # undecided ones exit 1
    statuses = {r["name"]: r["status"] for r in json.loads(capsys.readouterr().out)["results"]}
    assert statuses["M_symmetric"] == statuses["Mdot_minus_2C_skew"] == "proved"
    assert statuses["lagrangian_equals_newton_euler"] == "undecided"
    assert "refuted" not in statuses.values()
    out = tmp_path / "gen"
    assert main(["emit", str(toml), "--out", str(out)]) == 0
    subprocess.run(["make", "-s", "-C", str(out)], check=True)
    model = load_model(toml)
    q, v, a = np.array([0.3, 0.1, -0.5]), np.array([0.2, -0.4, 1.0]), np.array([1.0, 2.0, -3.0])
    (tau,), status = NativeFunction(f"{model.name}_inverse_dynamics", out)(q, v, a)
    expected = PinocchioDynamics(model).inverse_dynamics(q, v, a)
    assert status == "SYMREP_OK" and np.max(np.abs(tau.ravel() - expected)) <= 1e-12 * np.max(np.abs(expected))


def test_a_urdf_path_is_a_model_and_a_broken_one_is_one_line(capsys, tmp_path):
    urdf = Path(__file__).resolve().parent / "data" / "tilted_arm.urdf"
    assert main(["derive", str(urdf), "--json"]) == 0
    derived = json.loads(capsys.readouterr().out)
    operations = derived["quantities"]["operations (function, mul, add, other)"]["expressions"]
    assert "inverse-dynamics" in [row[0] for row in operations]
    broken = tmp_path / "broken.urdf"
    broken.write_text("<robot name='x'><link name='a'/>")
    assert main(["derive", str(broken)]) == 2
    err = capsys.readouterr().err
    assert err.startswith("symrep: error: ") and "urdf" in err and len(err.strip().splitlines()) == 1
