"""Benchmark of Kim, Kim & Ahn's generated code (run: .venv/bin/python bench/bench_fuzzy_repetitive_step.py).

1. ns per ``fuzzy_repetitive_step`` (one axis, one sample) for the four built-in configurations, timed in
   C by ``bench/fuzzy_repetitive_step_harness.c`` linked against ``generated/build/libsymrep.a``, next to the
   named baseline measured in the same process: the bare recurrence u(k) = u(k-N) + k_r e(k-N+N2).
   Target: <= 100 ns per axis per sample.
2. Wall time of the four-case closed-loop simulation (25 periods each) in generated C, against the
   plain NumPy loop of the same simulation measured in the same run (speed-up); the NumPy loop
   runs the first 2 periods of each case and is scaled linearly (its cost per step is constant).
"""

import subprocess
import sys
import tempfile
import time
from pathlib import Path

from rich.console import Console
from rich.table import Table

from symrep.runtime.native import GENERATED, build_library
from symrep.apps.fuzzy_repetitive.reproduction import CASES, DEFAULTS, run_native
from symrep.apps.fuzzy_repetitive.numpy_loop import run_numpy

HERE = Path(__file__).resolve().parent


def step_timings():
    """``{name: ns per step}`` from the C harness."""
    build_library(GENERATED)
    with tempfile.TemporaryDirectory() as scratch:
        exe = Path(scratch) / "harness"
        subprocess.run(["cc", "-std=c99", "-O2", "-Wall", "-Wextra", "-Werror", "-pedantic",
                        f"-I{GENERATED / 'c'}", str(HERE / "fuzzy_repetitive_step_harness.c"),
                        str(GENERATED / "build" / "libsymrep.a"), "-lm", "-o", str(exe)], check=True)
        lines = subprocess.run([str(exe)], check=True, capture_output=True, text=True).stdout
    return {name: float(value) for name, value in (line.split() for line in lines.splitlines())}


def simulation_timings(periods=25, substeps=DEFAULTS["substeps"], numpy_periods=2):
    """Wall seconds of the four cases in C, and of the same four in NumPy, the latter run for
    ``numpy_periods`` periods and scaled linearly to ``periods`` (constant cost per step)."""
    start = time.perf_counter()
    for gf, tuning in CASES:
        run_native(gf, tuning, periods, substeps)
    c_seconds = time.perf_counter() - start
    start = time.perf_counter()
    for gf, tuning in CASES:
        run_numpy(gf, tuning, numpy_periods, substeps)
    numpy_seconds = (time.perf_counter() - start) * periods / numpy_periods
    return c_seconds, numpy_seconds


def main():
    console = Console()
    steps = step_timings()
    base = steps.pop("baseline_bare_recurrence")
    table = Table("configuration", "ns / step", "x baseline", title="fuzzy_repetitive_step (one axis)")
    table.add_row("baseline: bare recurrence (7)", f"{base:.2f}", "1.00")
    for name, ns in steps.items():
        table.add_row(name, f"{ns:.2f}", f"{ns / base:.2f}")
    console.print(table)
    numpy_periods = 1 if "--quick" in sys.argv else 2
    c_seconds, numpy_seconds = simulation_timings(numpy_periods=numpy_periods)
    sim = Table("loop", "four cases, 25 periods (s)", "speed-up", title="closed-loop simulation")
    sim.add_row(f"plain NumPy loop (baseline; {numpy_periods} periods run, scaled)",
                f"{numpy_seconds:.2f}", "1")
    sim.add_row("generated C (fuzzy_repetitive_simulation_run)", f"{c_seconds:.3f}", f"{numpy_seconds / c_seconds:.0f}")
    console.print(sim)


if __name__ == "__main__":
    main()
