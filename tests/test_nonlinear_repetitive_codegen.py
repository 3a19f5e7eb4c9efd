"""Generated C for Seo & Lee: strict C99 on host and Cortex-M4F, the controller (7) in the loop
matches the Python controller to 1e-9, bad input leaves the state untouched, and the stateless
plant functions agree with SymPy and CasADi."""

import subprocess

import numpy as np
import pytest
import sympy as sp

from symrep.codegen.casadi_backend import casadi_function
from symrep.kinds import emission_units
from symrep.codegen.emit import render_tree
from symrep.codegen.files import write_tree
from symrep.runtime.native import NativeFunction
from symrep.codegen.units.nonlinear_class import build_unit, plant_functions
from symrep.control.nonlinear_repetitive.controller import NonlinearRepetitiveController
from symrep.runtime.nonlinear_repetitive import NativeNonlinearRepetitive
from symrep.models import load_model
from symrep.models.loading import resolve_model_path
from symrep.simulation.nonlinear_class_loop import run_closed_loop

SIL_TOLERANCE = 1e-9   # issue 6: closed loop with the generated controller vs Python


@pytest.fixture(scope="module")
def generated(tmp_path_factory):
    out = tmp_path_factory.mktemp("nonlinear-repetitive-gen")
    write_tree(render_tree(emission_units("pendulum")), out)
    return out


@pytest.fixture(scope="module")
def model():
    return load_model("pendulum")


def test_generated_c_builds_strict_for_host_and_cortex_m4(generated):
    for target in ([], ["cortex-m4"]):
        result = subprocess.run(["make", "-s", "-C", str(generated), *target], capture_output=True, text=True)
        assert result.returncode == 0, result.stderr
    source = (generated / "c" / "pendulum_controller.c").read_text()
    assert "malloc" not in source and "static double" not in source
    assert "#define PENDULUM_CONTROLLER_BUFFER 2000" in (
        generated / "c" / "pendulum_controller.h").read_text()


def test_closed_loop_with_generated_controller_matches_python(generated, model):
    python = run_closed_loop(model, NonlinearRepetitiveController(model), periods=3)
    native = run_closed_loop(model, NativeNonlinearRepetitive(model.name, generated), periods=3)
    assert (~python.learning).sum() > 10 and python.learning.sum() > 5000   # both modes exercised
    assert np.max(np.abs(python.u - native.u)) <= SIL_TOLERANCE * np.max(np.abs(python.u))
    assert np.max(np.abs(python.x - native.x)) <= SIL_TOLERANCE


def test_memory_and_phase_follow_the_python_controller(generated, model):
    python, native = NonlinearRepetitiveController(model), NativeNonlinearRepetitive(model.name, generated)
    rng = np.random.default_rng(2)
    for _ in range(2500):
        x, xd = rng.normal(0, 0.2, 2), rng.normal(0, 0.2, 2)
        u_py, _ = python.step(x, xd)
        u_c, _ = native.step(x, xd)
        assert u_c == pytest.approx(u_py, rel=1e-12, abs=1e-12)
    memory, head = native.memory()
    assert head == python.head == 500
    np.testing.assert_allclose(memory, python.buffer, rtol=1e-12, atol=1e-12)
    native.reset()
    assert native.memory()[1] == 0 and not native.memory()[0].any()


@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
def test_nonfinite_input_is_an_error_and_leaves_the_state_untouched(generated, model, bad):
    native = NativeNonlinearRepetitive(model.name, generated)
    for _ in range(7):
        native.step([0.3, 0.1], [0.0, 0.0])
    before = native.memory()
    for x, xd in (([bad, 0.0], [0.0, 0.0]), ([0.0, 0.0], [0.0, bad])):
        status, u, z = native.raw_step(x, xd)
        assert status == "SYMREP_ERR_NONFINITE_INPUT" and np.isnan(u) and np.isnan(z)
        after = native.memory()
        assert after[1] == before[1] and np.array_equal(after[0], before[0])


def test_corrupted_head_and_null_state_are_argument_errors(generated, model):
    native = NativeNonlinearRepetitive(model.name, generated)
    native._state.head = 2000
    assert native.raw_step([0.0, 0.0], [0.0, 0.0])[0] == "SYMREP_ERR_ARGUMENT"
    assert native._init(None) == 6 and native._step(None, None, None, None, None) == 6


def test_stateless_plant_functions_match_sympy_and_casadi(generated, model):
    specs = {s.name: s for s in plant_functions(model)}
    forward = NativeFunction("pendulum_plant_forward", generated)
    rng = np.random.default_rng(0)
    accel = sp.lambdify(list(model.state) + [sp.Symbol("u", real=True)], (sp.Symbol("u") - model.f) / model.g)
    cas = casadi_function(specs["pendulum_plant_forward"])
    for _ in range(50):
        x, u = rng.uniform(-2, 2, 2), rng.uniform(-10, 10)
        (out,), status = forward(x, [u])
        expected = (u - (2 * np.sin(x[0]) + 0.5 * x[1])) / (1.5 + 0.5 * np.cos(x[0]))
        assert status == "SYMREP_OK"
        assert out[0] == pytest.approx(expected, rel=1e-12)
        assert float(cas(x, u)) == pytest.approx(expected, rel=1e-12)
        assert accel(*x, u) == pytest.approx(expected, rel=1e-12)


def test_forward_map_refuses_g_not_positive(tmp_path):
    text = resolve_model_path("pendulum").read_text().replace(
        'g = "1.5 + 0.5*cos(x1)"', 'g = "1 + x1"').replace('name = "pendulum"', 'name = "sing"')
    path = tmp_path / "sing.toml"
    path.write_text(text)
    out = tmp_path / "gen"
    write_tree(render_tree([build_unit(str(path))]), out)
    forward = NativeFunction("sing_plant_forward", out)
    assert forward([-1.0, 0.0], [1.0])[1] == "SYMREP_ERR_SINGULAR"
    assert forward([-1.5, 0.0], [1.0])[1] == "SYMREP_ERR_SINGULAR"
    (value,), status = forward([1.0, 0.0], [3.0])
    assert status == "SYMREP_OK" and value[0] == pytest.approx((3.0 - 2 * np.sin(1.0)) / 2.0, rel=1e-12)
