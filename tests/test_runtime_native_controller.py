"""The one NativeController base: ctypes mirrors built from the manifest's struct descriptions
(written from each unit's single CStruct declaration), with their sizes checked at load."""

import copy
import ctypes

import pytest

from symrep.codegen.c_struct import CStruct, Dim, Field
from symrep.errors import SymrepError
from symrep.runtime import native_controller
from symrep.runtime.native import GENERATED, manifest
from symrep.runtime.native_controller import NativeController, ctypes_structures


def test_a_struct_description_gives_the_header_layout_and_the_mirror():
    inner = CStruct("inner_t", (Field("a", "double", (Dim("N", 3),), "three"), Field("k", "int")))
    outer = CStruct("outer_t", (Field("x", "inner_t", (2,)), Field("p", "double *"), Field("n", "long")))
    assert inner.layout() == ["double a[3]", "int k"]
    assert outer.layout() == ["inner_t x[2]", "double *p", "long n"]
    types = ctypes_structures([inner.manifest(), outer.manifest()])
    assert ctypes.sizeof(types["inner_t"]) == ctypes.sizeof(ctypes.c_double * 4)   # 3 doubles + int, padded
    assert ctypes.sizeof(types["outer_t"]) == 2 * ctypes.sizeof(types["inner_t"]) + 16


@pytest.mark.parametrize("unit", ["fuzzy_repetitive", "hinf_pid", "pendulum"])
def test_every_generated_controller_mirror_matches_the_library(unit):
    view = NativeController(unit)
    assert view.entry["sizes"] and type(view.state).__name__ == view.entry["state_struct"]


def test_a_mirror_that_differs_from_the_library_is_refused(monkeypatch):
    document = copy.deepcopy(manifest(GENERATED))
    fields = document["units"]["hinf_pid"]["controller"]["structs"][0]["fields"]
    next(f for f in fields if f["name"] == "z")["shape"] = [3]          # one double too many
    monkeypatch.setattr(native_controller, "manifest", lambda generated_dir: document)
    with pytest.raises(SymrepError, match="hinf_pid_state: ctypes mirror has"):
        NativeController("hinf_pid")
