"""Generated C refuses what it cannot do (issue 9, item 8): config fields whose sums would overflow,
gains whose step would overflow, non-finite forward-dynamics inputs before the forward kinematics,
and the strict warning set of the generated Makefile with gcc and clang."""

import ctypes
import re
import shutil
import subprocess

import numpy as np
import pytest

from symrep.apps.fuzzy_repetitive.native import builtin_config, library, structures
from symrep.codegen.status import BY_NAME, status_name
from symrep.runtime.native import GENERATED, NativeFunction, load_library, manifest

pytestmark = pytest.mark.slow   # minutes: scheduled first (tests/conftest.py)

INT_MAX = 2**31 - 1
ARGUMENT = BY_NAME["SYMREP_ERR_ARGUMENT"].value


def _rc_init(**fields):
    """fuzzy_repetitive_init on a copy of a valid const config with ``fields`` replaced; the state is
    pre-filled with a byte pattern so that "untouched on error" can be checked bytewise."""
    Config, State = structures()[:2]
    config = Config.from_buffer_copy(builtin_config("exact_fixed"))
    for name, value in fields.items():
        if name == "q":
            for k, v in enumerate(value):
                config.q[k] = v
        else:
            setattr(config, name, value)
    state = State.from_buffer_copy(b"\x5a" * ctypes.sizeof(State))
    status = library().fuzzy_repetitive_init(ctypes.byref(state), ctypes.byref(config))
    return status, bytes(state) == b"\x5a" * ctypes.sizeof(State)


def test_valid_config_is_accepted():
    assert _rc_init() == (0, False)


@pytest.mark.parametrize("fields", [
    {"preview": INT_MAX, "nq": 1, "q": [0.25, 0.5, 0.25]},     # preview + nq overflowed: SIGSEGV before
    {"preview": INT_MAX},
    {"preview": -1},
    {"nq": INT_MAX},
    {"nq": -INT_MAX - 1},
    {"period": INT_MAX},
    {"period": -INT_MAX - 1},
    {"gf_num_len": INT_MAX},
    {"gf_den_len": 0},
    {"universe_points": INT_MAX},
    {"rules": None},   # replaced below by an out-of-range rule
    {"kr": float("nan")},
    {"base": 1.0},
    {"tuning": 2},
])
def test_out_of_range_config_is_refused_and_state_untouched(fields):
    if "rules" in fields:
        Config = structures()[0]
        rules = Config.from_buffer_copy(builtin_config("exact_fixed")).rules
        rules[4][5] = 11
        fields = {"rules": rules}
    status, untouched = _rc_init(**fields)
    assert status_name(status) == "SYMREP_ERR_ARGUMENT" and untouched


def test_step_refuses_a_state_that_init_never_filled():
    State = structures()[1]
    pattern = b"\x5a" * ctypes.sizeof(State)
    state = State.from_buffer_copy(pattern)
    ur = ctypes.c_double(0.0)
    assert status_name(library().fuzzy_repetitive_step(ctypes.byref(state), 0.1, ctypes.byref(ur))) \
        == "SYMREP_ERR_ARGUMENT"
    assert bytes(state) == pattern and ur.value == 0.0


def test_preview_at_the_period_limit_is_accepted_exactly_when_it_fits():
    limits = manifest()["units"]["fuzzy_repetitive"]["controller"]
    period = builtin_config("exact_fixed").period
    assert _rc_init(preview=period - 1, nq=1, q=[0.25, 0.5, 0.25])[0] == 0
    assert _rc_init(preview=period, nq=1, q=[0.25, 0.5, 0.25])[0] == ARGUMENT
    assert _rc_init(preview=limits["max_period"] + 1, nq=0)[0] == ARGUMENT


def _hinf():
    lib = load_library()
    n = manifest()["units"]["hinf_pid"]["controller"]["joints"]
    vec = ctypes.c_double * n
    state = (ctypes.c_char * 4096)()
    lib.hinf_pid_init.argtypes = [ctypes.c_void_p] * 4 + [ctypes.c_double, ctypes.c_void_p]
    lib.hinf_pid_step.argtypes = [ctypes.c_void_p] * 3 + [ctypes.c_double, ctypes.c_void_p]
    return lib, n, vec, state


def _hinf_init(k, kp, ki, gamma):
    lib, n, vec, state = _hinf()
    return lib.hinf_pid_init(state, vec(*[k] * n), vec(*[kp] * n), vec(*[ki] * n), gamma, None)


GAIN_MAX, GAMMA_MIN = 1e100, 1e-50


@pytest.mark.parametrize("k, kp, ki, gamma", [
    (1.0, 2.0, 1.0, GAMMA_MIN / 2),          # 1/gamma^2 = 4e100
    (2 * GAIN_MAX, 2.0, 1.0, 1.0),
    (1.0, 1e160, 1e300, 1.0),                # kp^2 overflows to Inf, so kp^2 > 2 ki "held" before
    (1.0, 2 * GAIN_MAX, 1.0, 1.0),
    (1.0, 2.0, 2 * GAIN_MAX, 1.0),
])
def test_hinf_pid_init_refuses_gains_beyond_the_documented_bound(k, kp, ki, gamma):
    assert status_name(_hinf_init(k, kp, ki, gamma)) == "SYMREP_ERR_ARGUMENT"


def test_hinf_pid_bound_keeps_the_step_finite_at_its_extremes():
    # The bound in hinf_pid_controller.h: gains at GAIN_MAX, gamma at GAMMA_MIN, |e|, |ed| at 1e100.
    header = (GENERATED / "c" / "hinf_pid_controller.h").read_text()
    assert "#define HINF_PID_GAIN_MAX 1e100" in header and "#define HINF_PID_GAMMA_MIN 1e-50" in header
    lib, n, vec, state = _hinf()
    assert lib.hinf_pid_init(state, vec(*[GAIN_MAX] * n), vec(*[GAIN_MAX] * n),
                             vec(*[GAIN_MAX / 4] * n), GAMMA_MIN, None) == 0
    tau = vec(*[np.nan] * n)
    for sign in (1.0, -1.0):
        status = lib.hinf_pid_step(state, vec(*[sign * 1e100] * n), vec(*[sign * 1e100] * n), 1e-300, tau)
        assert status == 0 and all(np.isfinite(list(tau))) and abs(tau[0]) > 1e300


def test_forward_dynamics_checks_every_input_before_the_forward_kinematics():
    fd = NativeFunction("motion_simulator_forward_dynamics")
    fk = NativeFunction("motion_simulator_forward_kinematics")
    # a motor-angle pair where the forward kinematics from the neutral pose fails
    failing = next(q for q in ([a, b] for a in np.linspace(-3, 3, 13) for b in np.linspace(-3, 3, 13))
                   if fk(q, [0.0, 0.0])[1] != "SYMREP_OK")
    assert fd(failing, [0.0, 0.0], [0.0, 0.0])[1] not in ("SYMREP_OK", "SYMREP_ERR_NONFINITE_INPUT")
    for v, tau in (([np.nan, 0.0], [0.0, 0.0]), ([0.0, 0.0], [0.0, np.inf])):
        assert fd(failing, v, tau)[1] == "SYMREP_ERR_NONFINITE_INPUT"


def _strict_flags():
    text = (GENERATED / "Makefile").read_text()
    return re.search(r"^CFLAGS_STRICT = (.*)$", text, re.M).group(1).split()


def test_makefile_strict_flags_include_conversion_shadow_and_double_promotion():
    assert {"-Wconversion", "-Wshadow", "-Wdouble-promotion", "-Werror"} <= set(_strict_flags())


@pytest.mark.parametrize("compiler", ["gcc", "clang"])
def test_generated_c_is_clean_under_the_makefile_strict_flags(tmp_path, compiler):
    assert shutil.which(compiler), f"{compiler} is required"
    for source in sorted((GENERATED / "c").glob("*.c")):
        result = subprocess.run([compiler, *_strict_flags(), f"-I{GENERATED / 'c'}", "-c", str(source),
                                 "-o", str(tmp_path / (source.stem + ".o"))], capture_output=True, text=True)
        assert result.returncode == 0, result.stderr


def test_every_header_states_the_null_pointer_policy():
    common = (GENERATED / "c" / "symrep_common.h").read_text()
    assert "A NULL pointer gives SYMREP_ERR_ARGUMENT" in common
    for header in sorted((GENERATED / "c").glob("*.h")):
        assert '#include "symrep_common.h"' in header.read_text() or header.name == "symrep_common.h"
