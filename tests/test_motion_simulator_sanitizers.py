"""The generated C IK, FK and forward dynamics take any double without crashing: NaN, +-Inf, huge,
tiny, subnormal and random inputs under AddressSanitizer + UndefinedBehaviorSanitizer; every call
returns a known status, finite outputs on success, outputs untouched otherwise."""

import subprocess
from pathlib import Path

import pytest

from symrep.runtime.native import GENERATED

DRIVER = Path(__file__).with_name("c") / "motion_simulator_fuzz.c"
SOURCES = [GENERATED / "c" / f"motion_simulator{s}.c" for s in ("", "_dynamics", "_solve")]


@pytest.mark.parametrize("compiler", ["gcc", "clang"])
def test_fuzzed_calls_return_a_status_under_asan_and_ubsan(tmp_path, compiler):
    binary = tmp_path / f"fuzz-{compiler}"
    subprocess.run([compiler, "-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic", "-O1", "-g",
                    "-fsanitize=address,undefined", "-fno-sanitize-recover=all", "-fno-omit-frame-pointer",
                    f"-I{GENERATED / 'c'}", str(DRIVER), *map(str, SOURCES), "-lm", "-o", str(binary)],
                   check=True, capture_output=True, text=True)
    run = subprocess.run([str(binary)], capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stdout + run.stderr
    assert "runtime error" not in run.stderr and "AddressSanitizer" not in run.stderr
    counts = {line.split()[0]: list(map(int, line.split()[1:])) for line in run.stdout.splitlines()}
    calls = 17 * 17 + 20000
    for name in ("ik", "fk", "fd"):
        assert sum(counts[name]) == calls
        assert counts[name][0] > 0 and counts[name][1] > 0   # some succeed, NaN/Inf are rejected
    assert counts["ik"][2] > 0                             # unreachable poses: SYMREP_ERR_DOMAIN
    assert counts["fk"][5] > 0                             # SYMREP_ERR_NOT_CONVERGED
