"""Generated PID (35): C controller = Python law, error handling, strict and Cortex-M4F builds."""

import subprocess

import numpy as np
import pytest
import sympy as sp

from symrep.codegen.casadi_backend import casadi_function
from symrep.codegen.emit import render_tree
from symrep.codegen.files import write_tree
from symrep.apps.hinf_pid import units as unit
from symrep.control.hinf_pid.law import HinfPid, PidGains, pid_torque
from symrep.runtime.hinf_pid import NativeHinfPid
from symrep.errors import SymrepError

# C and Python evaluate (35) in a different order (CSE'd product vs numpy): a few ulps apart.
REL = 1e-12


@pytest.fixture(scope="module")
def generated(tmp_path_factory):
    out = tmp_path_factory.mktemp("hinf-gen")
    write_tree(render_tree([unit.build_unit()]), out)
    return out


def _gains(tau_max=None):
    return PidGains(np.array([2.0, 80.0]), np.array([30.0, 45.0]), np.array([120.0, 180.0]), 0.14,
                    tau_max)


def _sequence(seed, steps=300):
    rng = np.random.default_rng(seed)
    return rng.normal(0, 0.05, (steps, 2)), rng.normal(0, 0.5, (steps, 2))


@pytest.mark.parametrize("tau_max", [None, np.array([40.0, 60.0])])
def test_c_controller_equals_the_python_law(generated, tau_max):
    gains = _gains(tau_max)
    native, python = NativeHinfPid(gains, generated), HinfPid(gains)
    e_seq, ed_seq = _sequence(1)
    saturated = 0
    for e, ed in zip(e_seq, ed_seq):
        tau_c, tau_py = native.step(e, ed, 1e-3), python.step(e, ed, 1e-3)
        np.testing.assert_allclose(tau_c, tau_py, rtol=REL, atol=0)
        np.testing.assert_allclose(native.z, python.z, rtol=REL, atol=1e-300)
        if tau_max is not None:
            saturated += int(np.any(np.abs(tau_c) >= tau_max))
            assert np.all(np.abs(tau_c) <= tau_max)
    if tau_max is not None:
        assert saturated > 10        # the sequence really exercises the limits
    native.reset()
    python.reset()
    assert np.all(native.z == 0)


def test_anti_windup_freezes_the_integral_only_when_pushing_into_the_limit(generated):
    gains = _gains(np.array([1.0, 1.0]))
    native = NativeHinfPid(gains, generated)
    native.step([0.1, -0.1], [0.0, 0.0], 1e-2)          # both joints saturated, e pushes outward
    assert np.all(native.z == 0)
    native.step([0.1, 0.1], [0.0, -100.0], 1e-2)        # joint 2 saturated low but e > 0: integrate
    assert native.z[0] == 0 and native.z[1] == pytest.approx(1e-3, rel=1e-15)


@pytest.mark.parametrize("e, ed, dt, status", [
    ([np.nan, 0.0], [0.0, 0.0], 1e-3, "SYMREP_ERR_NONFINITE_INPUT"),
    ([0.0, 0.0], [0.0, np.inf], 1e-3, "SYMREP_ERR_NONFINITE_INPUT"),
    ([0.0, 0.0], [0.0, 0.0], np.nan, "SYMREP_ERR_NONFINITE_INPUT"),
    ([0.0, 0.0], [0.0, 0.0], 0.0, "SYMREP_ERR_ARGUMENT"),
    ([1e308, 0.0], [1e308, 0.0], 1e-3, "SYMREP_ERR_NONFINITE_OUTPUT"),
])
def test_bad_step_input_returns_a_status_and_touches_nothing(generated, e, ed, dt, status):
    native = NativeHinfPid(_gains(), generated)
    native.step([0.01, 0.02], [0.0, 0.0], 1e-3)
    z_before = native.z.copy()
    sentinel = np.array([7.0, 7.0])
    tau, got = native.call_step(e, ed, dt, tau=sentinel.copy())
    assert got == status
    np.testing.assert_array_equal(tau, sentinel)
    np.testing.assert_array_equal(native.z, z_before)


def test_init_rejects_gains_outside_the_proved_range(generated):
    bad = PidGains.__new__(PidGains)                    # bypass the Python checks on purpose
    for field, value in (("k", np.array([2.0, 2.0])), ("kp", np.array([10.0, 30.0])),
                         ("ki", np.array([120.0, 120.0])), ("gamma", 0.1), ("tau_max", None)):
        object.__setattr__(bad, field, value)
    with pytest.raises(SymrepError, match="SYMREP_ERR_ARGUMENT"):   # 10^2 <= 2 * 120
        NativeHinfPid(bad, generated)
    with pytest.raises(SymrepError, match="kp\\^2 > 2 ki"):
        PidGains(np.array([2.0]), np.array([10.0]), np.array([120.0]), 0.1)
    with pytest.raises(SymrepError, match="gamma"):
        PidGains(np.array([2.0]), np.array([30.0]), np.array([120.0]), -0.1)


def test_casadi_function_equals_the_python_law():
    spec = unit.torque_spec()
    f = casadi_function(spec)
    gains = _gains()
    z, e, ed = np.array([0.1, -0.2]), np.array([0.01, 0.03]), np.array([-0.5, 0.2])
    out = f(gains.k, gains.kp, gains.ki, gains.gamma, z, e, ed)
    np.testing.assert_allclose(np.array(out).reshape(-1), pid_torque(gains, z, e, ed), rtol=REL)


def test_the_generated_law_is_the_derived_one():
    gains, state, tau = unit.derived_torque(2)
    s = state.ed + gains.KP * state.e + gains.KI * state.z
    expected = (gains.K + sp.eye(2) / gains.gamma**2) * s
    assert (tau - expected).applyfunc(sp.simplify) == sp.zeros(2, 1)


def test_generated_tree_builds_for_cortex_m4(generated):
    result = subprocess.run(["make", "-s", "-C", str(generated), "cortex-m4"], capture_output=True,
                            text=True)
    assert result.returncode == 0, result.stderr
    assert (generated / "build" / "cortex-m4" / "libsymrep.a").exists()
