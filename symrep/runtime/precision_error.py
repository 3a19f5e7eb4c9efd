"""Error of the single-precision (float) functions against the double ones, measured on the
emulated Cortex-M4F: the same recorded inputs (drawn from the double tree over each model's
documented ranges, see :mod:`symrep.runtime.target_test_data`) go to the double library on the
host and to the float library on the target.

The figure per function is the largest *normwise relative error* of a call,
``max_k ||y_single(k) - y_double(k)||_inf / ||y_double(k)||_inf`` over the samples k: elementwise
relative errors are meaningless for outputs that are zero by cancellation (a loop-closure residual
at its root). For runs along a trajectory (a controller over 10 s) the call's own norm passes
through zero, so ``error_relative_to_range`` = ``max_k |dy(k)| / max_k |y(k)|`` is given too. A
sample where the statuses differ (e.g. the float Newton iteration not converging) is counted, not
folded into the error.

``bench/bench_cortex_m4.py --write-precision`` stores the result with
:func:`symrep.codegen.precision.write`; the manifest quotes it for each function.
"""

from dataclasses import replace
from pathlib import Path

import numpy as np

from symrep.runtime import cortex_m4_run as target
from symrep.runtime import target_test_data as data
from symrep.runtime.native import function_entries, manifest

# Integral accumulator check: the H-infinity PID's z over 10 s at 1 kHz along a smooth error.
ACCUMULATOR_STEPS = 10000


def single_functions(single_dir):
    """Names of the single-precision functions and controllers of a generated tree."""
    names = {n for n, e in function_entries(single_dir).items() if e.get("precision") == "single"}
    for unit in manifest(single_dir)["units"].values():
        controller = unit.get("controller")
        if controller and controller.get("precision") == "single":
            names.add(controller["functions"][0].rsplit("_init", 1)[0] + "_step")
    return names


def accumulator_case(double_dir):
    """hinf_pid_step over ACCUMULATOR_STEPS samples of e = 0.05 sin(2 pi t / 2 s), e' its
    derivative: the integral z grows and shrinks over 5 periods."""
    base = next(c for c in data.controller_cases(1, np.random.default_rng(0), double_dir)
                if c.kind == "hinf_pid")
    t = np.arange(ACCUMULATOR_STEPS) * data.HINF_PID_RUN["dt"]
    e = 0.05 * np.sin(np.pi * t)
    ed = 0.05 * np.pi * np.cos(np.pi * t)
    return replace(base, name=f"{base.name}_long", inputs=np.column_stack([e, 1.2 * e, ed, 1.2 * ed]))


def normwise_errors(reference, single):
    """Per-sample ||single - reference||_inf / ||reference||_inf (0 where the reference is 0)."""
    scale = np.max(np.abs(reference), axis=1)
    error = np.max(np.abs(single - reference), axis=1)
    return np.where(scale > 0, error / np.where(scale > 0, scale, 1.0), np.where(error > 0, np.inf, 0.0))


def measure(double_dir, single_dir, build_dir, steps=200, seed=7):
    """``{function: {"max_relative_error", "median_relative_error", "samples", "status_mismatches"}}``."""
    build_dir = Path(build_dir)
    build_dir.mkdir(parents=True, exist_ok=True)
    names = single_functions(single_dir)
    cases = [c for c in data.default_cases(double_dir, steps=steps, seed=seed) if c.name in names]
    if "hinf_pid_step" in names:
        cases.append(accumulator_case(double_dir))
    (build_dir / "double.c").write_text(data.render_data(cases))
    status, text = target.run_host(double_dir, build_dir / "double.c", build_dir / "host")
    if status != 0:
        raise RuntimeError(text[-2000:])
    reference, _, _ = data.parse_output(text)
    singles = [replace(c, single=1) for c in cases]
    (build_dir / "single.c").write_text(data.render_data(singles))
    image = target.build_image(single_dir, build_dir / "single.c", build_dir / "target")
    status, text = target.run_qemu(image, timeout=600)
    if status != 0:
        raise RuntimeError(text[-2000:])
    measured, _, _ = data.parse_output(text)
    result = {}
    for case in cases:
        ref_status, ref = reference[case.name]
        got_status, got = measured[case.name]
        same = np.array(ref_status) == np.array(got_status)
        ok = same & (np.array(ref_status) == 0)
        errors = normwise_errors(ref[ok], got[ok]) if ok.any() else np.array([np.nan])
        trajectory = (float(np.max(np.abs(got[ok] - ref[ok])) / np.max(np.abs(ref[ok])))
                      if ok.any() and np.max(np.abs(ref[ok])) > 0 else 0.0)
        result[case.name] = {"max_relative_error": float(np.max(errors)),
                             "median_relative_error": float(np.median(errors)),
                             "error_relative_to_range": trajectory,
                             "samples": int(case.steps), "status_mismatches": int((~same).sum())}
    return result
