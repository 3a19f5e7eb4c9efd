"""Panda, UR5, PUMA 560 and a tilted test chain: generated C = CasADi = pinocchio at random states.

The four robots are derived and emitted once per session into a temporary tree (emitting them
into the committed generated/ would add ~10 MB of C); ~40 s CPU to emit, ~1 min to compile.
"""

import subprocess
import warnings
from pathlib import Path

import numpy as np
import pytest

from symrep.codegen.emit import render_tree
from symrep.codegen.files import write_tree
from symrep.runtime.native import NativeFunction, manifest
from symrep.codegen.units.serial_robot import build_unit
from symrep.models import load_model
from symrep.oracles.serial_robot_cross_check import QUANTITIES, cross_check_serial_robot

pytestmark = pytest.mark.slow   # minutes: scheduled first (tests/conftest.py)

HERE = Path(__file__).resolve().parent
ROBOTS = ("panda", "ur5", "puma560", str(HERE / "data" / "tilted_arm.toml"))
# Norm-relative, generated vs pinocchio (scales for C(q, v) and d tau/dq: see the oracle module).
TOLERANCE = 1e-12
SAMPLES = 1000


@pytest.fixture(scope="session")
def robots_tree(tmp_path_factory):
    out = tmp_path_factory.mktemp("serial_robots")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")        # the PUMA's published inertias warn (triangle inequality)
        units = [build_unit(ref) for ref in ROBOTS]
    write_tree(render_tree(units), out)
    subprocess.run(["make", "-s", "-j2", "-C", str(out)], check=True)
    return out


def _model(ref):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return load_model(ref)


@pytest.mark.parametrize("ref", ROBOTS, ids=lambda r: Path(r).stem)
def test_thousand_random_states_agree_with_pinocchio_to_1e_12(robots_tree, ref):
    model = _model(ref)
    report = cross_check_serial_robot(model, robots_tree, samples=SAMPLES, seed=11)
    assert set(report) == set(QUANTITIES)
    for quantity, pairs in report.items():
        for pair, error in pairs.items():
            assert error <= TOLERANCE, f"{model.name} {quantity} {pair}: {error:.2e}"


@pytest.mark.parametrize("ref", ROBOTS, ids=lambda r: Path(r).stem)
def test_forward_dynamics_inverts_inverse_dynamics(robots_tree, ref):
    model = _model(ref)
    inverse = NativeFunction(f"{model.name}_inverse_dynamics", robots_tree)
    forward = NativeFunction(f"{model.name}_forward_dynamics", robots_tree)
    rng = np.random.default_rng(5)
    for _ in range(200):
        q, v, a = rng.uniform(-3, 3, model.nq), rng.uniform(-4, 4, model.nq), rng.uniform(-20, 20, model.nq)
        (tau,), status = inverse(q, v, a)
        (back,), status_back = forward(q, v, tau)
        assert status == status_back == "SYMREP_OK"
        np.testing.assert_allclose(back.ravel(), a, rtol=0, atol=1e-10 * np.max(np.abs(a)))


def test_non_finite_input_is_a_status_and_outputs_are_untouched(robots_tree):
    for name, args in (("panda_forward_dynamics", ([0.0] * 7, [0.0] * 7, [np.nan] + [0.0] * 6)),
                       ("ur5_inverse_dynamics_derivatives", ([np.inf] + [0.0] * 5, [0.0] * 6, [0.0] * 6)),
                       ("puma560_tip_jacobian", ([0.0] * 5 + [np.nan],))):
        outputs, status = NativeFunction(name, robots_tree)(*args)
        assert status == "SYMREP_ERR_NONFINITE_INPUT"
        assert all(np.isnan(o).all() for o in outputs)


def test_operation_counts_meet_the_published_customised_newton_euler(robots_tree):
    """Counted from the emitted C as the manifest counts them (issue 11 targets)."""
    functions = {f["name"]: f for f in manifest(robots_tree)["functions"]}
    limits = {"puma560_inverse_dynamics": 700, "panda_inverse_dynamics": 1100, "ur5_inverse_dynamics": 550}
    for name, limit in limits.items():
        entry = functions[name]
        assert entry["op_count"] <= limit, (name, entry["op_count"])
        assert sum(entry["op_split"].values()) == entry["op_count"]
