"""Platform mechanisms: generated C == SymPy (30 digits) at 1e-12 relative for the IK, loop closure
and inverse Jacobian; FK(IK(pose)) = pose (C and Python, warm and cold starts); status codes and
untouched outputs on bad input; Jacobians consistent; Hong's file reproduces the motion_simulator
kind's IK; workspace PNG."""

import numpy as np
import pytest
import sympy as sp

from symrep.codegen.emit import render_tree
from symrep.codegen.files import write_tree
from symrep.runtime.native import NativeFunction, load_library
from symrep.codegen.units.platform_mechanism import (NEWTON_ITERATIONS, build_unit, forward_kinematics_casadi,
                                                    platform_functions)
from symrep.errors import DomainError
from symrep.kinematics.motion_simulator_ik import inverse_kinematics as old_inverse_kinematics
from symrep.kinematics.platform_closure import symbolic_platform
from symrep.runtime.platform_fk import fk, forward_kinematics, home_pose, loop_closure_function
from symrep.kinematics.platform_ik import ik, inverse_kinematics
from symrep.runtime.platform_jacobians import jacobians
from symrep.runtime.platform_workspace import plot_slice, slice_map
from symrep.models import load_model

MODELS = ("hong_simulator", "stewart_6ups", "rotary_hexapod_6rss")
RTOL = 1e-12        # generated vs symbolic, relative to max(1, largest element) of each output
ROUND_TRIP = 1e-12  # m or rad


@pytest.fixture(scope="module")
def generated(tmp_path_factory):
    out = tmp_path_factory.mktemp("platform-gen")
    write_tree(render_tree([build_unit(name) for name in MODELS]), out)
    return out


def random_poses(model, count, seed):
    rng = np.random.default_rng(seed)
    return [np.array([rng.uniform(*model.range_of(c)) for c in model.free]) for _ in range(count)]


def close(value, reference, tol=RTOL):
    value, reference = np.asarray(value, float).ravel(), np.asarray(reference, float).ravel()
    return np.max(np.abs(value - reference)) <= tol * max(1.0, np.max(np.abs(reference)))


def evalf(expr, point):
    return np.array(sp.Matrix(expr).xreplace(point).evalf(30), dtype=float)


@pytest.mark.parametrize("name", MODELS)
def test_generated_c_matches_sympy_at_30_digits(generated, name):
    model = load_model(name)
    sim = symbolic_platform(model)
    specs = platform_functions(model)
    for pose in random_poses(model, 4, 1):
        point = {s: sp.Float(v, 30) for s, v in zip(sim.pose, pose)}
        (q,), status = NativeFunction(f"{name}_inverse_kinematics", generated)(pose)
        assert status == "SYMREP_OK"
        assert close(q, evalf(specs[f"{name}_inverse_kinematics"].outputs[0].value, point))
        point.update({s: sp.Float(v, 30) for s, v in zip(sim.q, q.ravel())})
        (f, A, B), status = NativeFunction(f"{name}_loop_closure", generated)(pose, q)
        assert status == "SYMREP_OK"
        for value, port in zip((f, A, B), specs[f"{name}_loop_closure"].outputs):
            assert close(value, evalf(port.value, point)), port.name
        assert np.max(np.abs(f)) < 1e-12           # IK on the closure
        (J_ik, measure), status = NativeFunction(f"{name}_inverse_jacobian", generated)(pose, q)
        assert status == "SYMREP_OK"
        for value, port in zip((J_ik, measure), specs[f"{name}_inverse_jacobian"].outputs):
            assert close(value, evalf(port.value, point)), port.name


@pytest.mark.parametrize("name", MODELS)
def test_fk_of_ik_round_trips_in_c_and_python(generated, name):
    model = load_model(name)
    c_ik = NativeFunction(f"{name}_inverse_kinematics", generated)
    c_fk = NativeFunction(f"{name}_forward_kinematics", generated)
    c_fj = NativeFunction(f"{name}_forward_jacobian", generated)
    rng = np.random.default_rng(3)
    for pose in random_poses(model, 25, 2):
        (q,), _ = c_ik(pose)
        near = pose + rng.uniform(-0.01, 0.01, pose.size)            # warm start
        for guess in (near, home_pose(model)):
            (x, info), status = c_fk(q, guess)
            assert status == "SYMREP_OK"
            assert np.max(np.abs(x.ravel() - pose)) <= ROUND_TRIP
            assert 1 <= info[0, 0] <= NEWTON_ITERATIONS and info[1, 0] <= 1e-12
        result = fk(model, q.ravel(), near)
        assert result.converged and result.residual <= 1e-12
        assert np.max(np.abs(np.array([result.pose[c] for c in model.free]) - pose)) <= ROUND_TRIP
        (J_fk, measure), status = c_fj(pose, q)
        assert status == "SYMREP_OK" and 0 < measure[0, 0] <= 1
        m = jacobians(model, pose, q.ravel())
        assert np.allclose(J_fk @ m["J_ik"], np.eye(model.dof), atol=1e-9)
        assert abs(measure[0, 0] - m["parallel"]) <= 1e-12


def test_casadi_fk_is_the_same_newton():
    model = load_model("stewart_6ups")
    fn = forward_kinematics_casadi(loop_closure_function(model), model, "fk")
    for pose in random_poses(model, 5, 4):
        q = inverse_kinematics(model, pose)
        x, residual = fn(q, home_pose(model))
        assert np.max(np.abs(np.array(x).ravel() - pose)) <= ROUND_TRIP and float(residual) <= 1e-12


def test_inverse_jacobian_is_the_derivative_of_the_ik():
    model = load_model("rotary_hexapod_6rss")
    pose = random_poses(model, 1, 5)[0]
    q = inverse_kinematics(model, pose)
    J = jacobians(model, pose, q)["J_ik"]
    h = 1e-6
    for j in range(model.dof):
        step = np.zeros(model.dof)
        step[j] = h
        numeric = (inverse_kinematics(model, pose + step) - inverse_kinematics(model, pose - step)) / (2 * h)
        assert np.allclose(J[:, j], numeric, atol=1e-7)


def test_hong_platform_file_reproduces_the_motion_simulator_ik():
    new, old = load_model("hong_simulator"), load_model("motion_simulator")
    for pose in random_poses(new, 30, 6):
        assert np.max(np.abs(inverse_kinematics(new, pose) - old_old(old, pose))) <= 1e-12


def old_old(model, pose):
    return old_inverse_kinematics(model, *pose).theta1


def test_unreachable_pose_names_leg_condition_and_margin(generated):
    model = load_model("stewart_6ups")
    far = {"x": 0.0, "y": 0.0, "z": 1.45, "roll": 0.0, "pitch": 0.0, "yaw": 0.0}
    result = ik(model, far)
    assert not result.reachable
    for leg in result.legs:
        assert not leg.reachable and leg.margin < 0 and "stroke" in leg.condition and np.isnan(leg.value)
    with pytest.raises(DomainError, match=r"leg leg1: .*stroke.*fails \(margin -0\.166"):
        inverse_kinematics(model, far)
    c_ik = NativeFunction("stewart_6ups_inverse_kinematics", generated)
    (q,), status = c_ik(np.array([far[c] for c in model.free]))
    assert status == "SYMREP_ERR_DOMAIN" and np.all(np.isnan(q))          # untouched (NaN-filled)
    (q,), status = c_ik(np.array([0, 0, np.nan, 0, 0, 0.0]))
    assert status == "SYMREP_ERR_NONFINITE_INPUT" and np.all(np.isnan(q))
    rss = load_model("rotary_hexapod_6rss")
    low = ik(rss, {"z": 0.05})
    assert not low.reachable and "a^2 + b^2 >= c^2" in low.legs[0].condition


def test_fk_statuses(generated):
    model = load_model("stewart_6ups")
    c_fk = NativeFunction("stewart_6ups_forward_kinematics", generated)
    home = home_pose(model)
    (x, info), status = c_fk(np.full(6, 1.5), home)                       # outside the stroke
    assert status == "SYMREP_ERR_DOMAIN" and np.all(np.isnan(x)) and np.all(np.isnan(info))
    with pytest.raises(DomainError, match="outside its stroke"):
        fk(model, np.full(6, 1.5))
    (x, _), status = c_fk(np.array([0.86, 1.34, 0.86, 1.34, 0.86, 1.34]), home)   # no assembly
    assert status in ("SYMREP_ERR_NOT_CONVERGED", "SYMREP_ERR_SINGULAR") and np.all(np.isnan(x))
    assert not fk(model, [0.86, 1.34, 0.86, 1.34, 0.86, 1.34]).converged
    with pytest.raises(DomainError):
        forward_kinematics(model, [0.86, 1.34, 0.86, 1.34, 0.86, 1.34])
    lib = load_library(generated)
    assert lib.stewart_6ups_forward_kinematics(None, None, None, None) == 6   # SYMREP_ERR_ARGUMENT


def test_fk_json_fields_are_si():
    model = load_model("hong_simulator")
    q = inverse_kinematics(model, {"roll": 0.1, "pitch": -0.05})
    record = fk(model, q).as_json()
    assert set(record["pose"]) == {"x", "y", "z", "roll", "pitch", "yaw"}
    assert abs(record["pose"]["roll"] - 0.1) <= 1e-12 and record["pose"]["z"] == 0.0
    assert record["converged"] and record["iterations"] >= 1 and record["residual"] <= 1e-12
    legs = ik(model, {"roll": 0.1, "pitch": -0.05}).legs
    assert [leg.as_json()["name"] for leg in legs] == ["leg1", "leg2"] and legs[0].unit == "rad"


def test_workspace_slice_png(tmp_path):
    model = load_model("stewart_6ups")
    result = slice_map(model, ("x", "z"), ranges=((-0.3, 0.3), (0.8, 1.5)), points=9)
    assert 0 < result.fraction < 1 and result.failures
    assert np.nanmin(result.measure) > 0
    path = plot_slice(result, tmp_path / "ws.png")
    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    with pytest.raises(DomainError):
        slice_map(model, ("x", "x"))
