"""The generated C on an emulated Cortex-M4F (qemu-system-arm mps2-an386, semihosting): recorded
inputs of every manifest function, controller and the fuzzy repetitive closed loop, run by the same
harness on the host and on the target; the outputs are compared bit for bit.

Bounds: functions that call no libm function (only + - * /, sqrt, fabs: IEEE 754 correctly rounded
on both, soft-float double on the M4F) must be bit-identical. Functions calling sin, cos, asin,
atan2, pow, ... may differ because glibc's and newlib's libm round differently (both within 1 ulp,
newlib's fdlibm is not always correctly rounded); there |target - host| <= 1e-14 times the call's
largest output magnitude (about 45 ulps of it: a 1-ulp libm difference amplified by the function's
arithmetic, e.g. the cancellation in the loop-closure residual f = |C - B|^2 - n^2 ~ 0).
"""

import shutil

import numpy as np
import pytest

from symrep.runtime import cortex_m4_run as target
from symrep.runtime import target_test_data as data
from symrep.runtime.native import GENERATED, build_library

pytestmark = pytest.mark.slow   # minutes: scheduled first (tests/conftest.py)

LIBM_BOUND = 1e-14


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    """Host and target outputs of the default cases."""
    target.require_tools()   # a declared dependency: fail (with the package to install), never skip
    build = tmp_path_factory.mktemp("cortex-m4-test")
    build_library(GENERATED)
    cases = data.default_cases(GENERATED)
    (build / "record.c").write_text(data.render_data(cases))
    status, host_text = target.run_host(GENERATED, build / "record.c", build)
    assert status == 0, host_text
    host, _, _ = data.parse_output(host_text)
    (build / "cases.c").write_text(data.render_data(cases, host))
    image = target.build_image(GENERATED, build / "cases.c", build)
    status, text = target.run_qemu(image, timeout=300)
    results, summaries, failed = data.parse_output(text)
    return {"cases": cases, "host": host, "target": results, "summaries": summaries,
            "failed": failed, "status": status, "text": text, "build": build}


def test_tools_are_installed():
    for tool in (target.QEMU, target.CROSS):
        assert shutil.which(tool), f"{tool} missing: apt-get install {target.PACKAGES[tool]}"


def test_image_runs_every_case_to_the_end(runs):
    assert runs["failed"] == 0 and runs["status"] == 0, runs["text"][-2000:]
    names = {c.name for c in runs["cases"]}
    assert set(runs["summaries"]) == names
    for case in runs["cases"]:
        statuses, outputs = runs["target"][case.name]
        assert len(statuses) == case.steps and outputs.shape == (case.steps, case.outputs_per_step)
    # The manifest's headline functions are all among them.
    for name in ("scara_dynamics", "motion_simulator_inverse_kinematics",
                 "motion_simulator_forward_dynamics", "hinf_pid_step", "fuzzy_repetitive_step",
                 "fuzzy_repetitive_simulation_run", "pendulum_controller_step"):
        assert name in names


def test_statuses_match_the_host(runs):
    for case in runs["cases"]:
        assert runs["target"][case.name][0] == runs["host"][case.name][0], case.name


def test_libm_free_code_is_bit_identical_on_the_target(runs):
    checked = 0
    for case in runs["cases"]:
        if case.uses_libm:
            continue
        host, target_out = runs["host"][case.name][1], runs["target"][case.name][1]
        differing = np.flatnonzero(host.view(np.int64) != target_out.view(np.int64))
        assert differing.size == 0, f"{case.name}: {differing.size} outputs differ from the host"
        checked += 1
    assert checked >= 5   # friction, the H-infinity PID law and controller, ...


def test_libm_code_agrees_within_the_bound(runs):
    for case in runs["cases"]:
        if not case.uses_libm:
            continue
        host, target_out = runs["host"][case.name][1], runs["target"][case.name][1]
        scale = np.max(np.abs(host), axis=1, keepdims=True)
        error = np.abs(target_out - host)
        assert np.all(error <= LIBM_BOUND * scale), \
            f"{case.name}: max |target - host| / scale = {np.max(error / np.where(scale > 0, scale, 1)):.3g}"


def test_a_one_ulp_difference_fails_the_image(runs):
    """The on-target comparison detects a single-ulp change of one recorded host output."""
    case = next(c for c in runs["cases"] if c.name == "hinf_pid_step")
    host = {k: (s, o.copy()) for k, (s, o) in runs["host"].items()}
    host[case.name][1][2, 1] = np.nextafter(host[case.name][1][2, 1], np.inf)
    build = runs["build"]
    (build / "tampered.c").write_text(data.render_data(runs["cases"], host))
    image = target.build_image(GENERATED, build / "tampered.c", build)
    status, text = target.run_qemu(image, timeout=300)
    _, summaries, failed = data.parse_output(text)
    assert status == 1 and failed == 1
    assert summaries[case.name]["verdict"] == "FAIL" and summaries[case.name]["max_ulp"] == 1
