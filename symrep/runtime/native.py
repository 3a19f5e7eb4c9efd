"""Build the generated C library and call its functions from Python (ctypes).

Used for software-in-the-loop simulation and by the cross-check tests. The library is built by the
generated Makefile, i.e. with exactly the flags a user's build gets.
"""

import ctypes
import fcntl
import json
import subprocess
from contextlib import contextmanager
from functools import lru_cache
from pathlib import Path

import numpy as np

from symrep.codegen.status import status_name
from symrep.errors import SymrepError

GENERATED = Path(__file__).resolve().parents[2] / "generated"


@contextmanager
def build_lock(generated_dir=GENERATED):
    """Hold an exclusive lock on ``generated_dir/build`` while the block runs.

    Two processes running ``make`` on one tree at once (parallel test workers, two simulations
    started together) would write the same object files at the same time; with the lock the
    second waits and then finds everything up to date. The lock file lives in ``build/``, which
    ``make`` creates anyway and the emitted tree does not contain.
    """
    build = Path(generated_dir) / "build"
    build.mkdir(parents=True, exist_ok=True)
    with open(build / ".lock", "w") as handle:
        fcntl.flock(handle, fcntl.LOCK_EX)   # released when the file is closed
        yield


def build_library(generated_dir=GENERATED):
    """Run ``make -C generated_dir`` (under :func:`build_lock`) and return the path of
    ``build/libsymrep.so``."""
    generated_dir = Path(generated_dir)
    with build_lock(generated_dir):
        result = subprocess.run(["make", "-s", "-C", str(generated_dir)], capture_output=True, text=True)
    if result.returncode != 0:
        raise SymrepError(f"building {generated_dir} failed:\n{result.stdout}{result.stderr}")
    return generated_dir / "build" / "libsymrep.so"


@lru_cache(maxsize=None)
def load_library(generated_dir=GENERATED):
    """Build (if needed) and load the shared library; cached per folder."""
    return ctypes.CDLL(str(build_library(generated_dir)))


@lru_cache(maxsize=None)
def manifest(generated_dir=GENERATED):
    """The parsed ``manifest.json`` of a generated tree."""
    return json.loads((Path(generated_dir) / "manifest.json").read_text())


def function_entries(generated_dir=GENERATED):
    """Every callable function of a generated tree by name: the manifest's ``functions`` plus the
    ``functions`` of any unit group (e.g. iterative solvers listed under their unit) that share the
    stateless ABI ``int f(const double *in..., double *out...)``."""
    document = manifest(generated_dir)
    entries = {f["name"]: f for f in document["functions"]}
    for unit in document["units"].values():
        for group in unit.values():
            if isinstance(group, dict) and isinstance(group.get("functions"), list):
                entries.update({f["name"]: f for f in group["functions"] if isinstance(f, dict)})
    return entries


class NativeFunction:
    """A generated C function callable with numpy arrays: ``outputs, status = f(*inputs)``."""

    def __init__(self, name, generated_dir=GENERATED):
        entries = function_entries(generated_dir)
        if name not in entries:
            raise SymrepError(f"{name}: not in the manifest of {generated_dir}; one of {sorted(entries)}")
        self.entry = entries[name]
        self._fn = getattr(load_library(generated_dir), self.entry["c_symbol"])
        self._fn.restype = ctypes.c_int
        # Raw addresses (c_void_p) rather than POINTER(c_double): ctypes' data_as costs ~1 us a port.
        self._fn.argtypes = [ctypes.c_void_p] * (len(self.entry["inputs"]) + len(self.entry["outputs"]))
        self._in_shapes = [tuple(p["shape"]) for p in self.entry["inputs"]]
        self._out_shapes = [tuple(p["shape"]) for p in self.entry["outputs"]]

    def __call__(self, *inputs):
        """Call with one array per input (row-major); returns ``([outputs], status_name)``."""
        if len(inputs) != len(self.entry["inputs"]):
            raise SymrepError(f"{self.entry['name']}: expected {len(self.entry['inputs'])} inputs")
        arrays = [np.ascontiguousarray(value, dtype=float).reshape(shape)
                  for value, shape in zip(inputs, self._in_shapes)]
        outs = [np.full(shape, np.nan) for shape in self._out_shapes]
        status = self._fn(*[a.ctypes.data for a in arrays + outs])
        return outs, status_name(status)
