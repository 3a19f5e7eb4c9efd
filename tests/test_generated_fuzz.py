"""Fuzz every function of the generated C tree from its manifest description alone (issue 9, item 9).

The driver (``templates/c/fuzz_driver.c.jinja``, rendered by :mod:`symrep.codegen.fuzz_driver`)
is compiled with gcc and with clang under AddressSanitizer + UndefinedBehaviorSanitizer
(``-fno-sanitize-recover=all``). Per callable and iteration it makes one ordinary call, one call per
input element and special value (NaN, +-Inf, two subnormals, +-1e308, -0.0, a random magnitude)
and one call per NULL pointer, and checks: a known status; SYMREP_ERR_ARGUMENT for a NULL
non-optional pointer; finite outputs on SYMREP_OK; on any error, outputs bytewise untouched (sentinel
bytes) and the caller-owned state bytewise unchanged. A longer run: ``bench/fuzz_generated.py``.
"""

import shutil

import pytest

from symrep.codegen import fuzz_driver
from symrep.codegen.status import BY_NAME
from symrep.runtime.native import GENERATED, manifest

pytestmark = pytest.mark.slow   # minutes: scheduled first (tests/conftest.py)

ITERATIONS = 4
SPECIAL_VALUES = 9
OK, NONFINITE_INPUT, ARGUMENT = (BY_NAME[n].value for n in
                                 ("SYMREP_OK", "SYMREP_ERR_NONFINITE_INPUT", "SYMREP_ERR_ARGUMENT"))


def listed_functions(document):
    """Every C function name the manifest lists (port-described or by name)."""
    names = {f["c_symbol"] for f in document["functions"]}
    for unit in document["units"].values():
        for group in unit.values():
            if isinstance(group, dict):
                names |= {f["c_symbol"] if isinstance(f, dict) else f for f in group.get("functions", [])}
    return names


# Functions the argument-level description cannot drive, and why (each is exercised by its own tests).
NOT_DESCRIBED = {
    "fuzzy_repetitive_simulation_run": "takes a controller callback (tests/test_fuzzy_repetitive_simulation.py)",
    "fuzzy_repetitive_simulation_rc_controller": "void *context of two controller states "
                                                 "(tests/test_fuzzy_repetitive_simulation.py)",
}


def test_the_driver_covers_every_listed_function_but_the_documented_exceptions():
    document = manifest()
    driven = {c["c_symbol"] for c in fuzz_driver.callables(document)[1]}
    assert listed_functions(document) - driven == set(NOT_DESCRIBED)
    assert driven <= listed_functions(document)


@pytest.mark.parametrize("compiler", ["gcc", "clang"])
def test_every_function_survives_the_fuzzer_under_asan_and_ubsan(tmp_path, compiler):
    assert shutil.which(compiler), f"{compiler} is required"
    binary = fuzz_driver.build(GENERATED, compiler, tmp_path)
    code, counts, out, err = fuzz_driver.run(binary, ITERATIONS, seed=7, timeout=300)
    assert code == 0, out[-4000:] + err[-4000:]
    assert "runtime error" not in err and "AddressSanitizer" not in err, err[-4000:]
    assert "failures 0" in out
    for c in fuzz_driver.callables(manifest())[1]:
        slots = sum(a["size"] for a in c["args"] if a["role"] == "in")
        pointers = [a for a in c["args"] if not (a["role"] == "in" and a["by_value"])]
        calls = counts[c["c_symbol"]]
        assert sum(calls) == ITERATIONS * (1 + slots * SPECIAL_VALUES + len(pointers)), c["c_symbol"]
        assert calls[OK] > 0, f"{c['c_symbol']} never succeeded: {calls}"
        if any(not a["nullable"] for a in pointers):
            assert calls[ARGUMENT] > 0, c["c_symbol"]
        if slots:
            assert calls[NONFINITE_INPUT] > 0, f"{c['c_symbol']} never refused NaN/Inf: {calls}"
