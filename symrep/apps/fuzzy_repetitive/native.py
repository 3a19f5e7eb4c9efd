"""ctypes view of the generated Kim, Kim & Ahn controller and simulation loop (``c/fuzzy_repetitive_controller.h``,
``c/fuzzy_repetitive_simulation.h``). The structures mirror the headers; their sizes are checked against the
library's own ``sizeof`` on load."""

import ctypes
from functools import lru_cache

import numpy as np

from symrep.runtime.native import GENERATED, load_library, manifest
from symrep.codegen.status import raise_for_status, status_name
from symrep.errors import SymrepError

CONTROLLER = ctypes.CFUNCTYPE(ctypes.c_int, ctypes.c_void_p, ctypes.c_int, ctypes.c_double,
                              ctypes.POINTER(ctypes.c_double))


@lru_cache(maxsize=None)
def structures(generated_dir=GENERATED):
    """``(Config, State, Context, SimConfig)`` ctypes structures for the tree's limits."""
    limits = manifest(generated_dir)["units"]["fuzzy_repetitive"]["controller"]
    gf, nq, period = limits["max_gf"], limits["max_nq"], limits["max_period"]
    ring = period + nq + 1
    d, i = ctypes.c_double, ctypes.c_int

    class Config(ctypes.Structure):
        _fields_ = [("gf_num", d * gf), ("gf_num_len", i), ("gf_den", d * gf), ("gf_den_len", i),
                    ("period", i), ("preview", i), ("nq", i), ("q", d * (2 * nq + 1)),
                    ("kr", d), ("kr_min", d), ("kr_max", d), ("tuning", i),
                    ("e_sets", (d * 3) * 6), ("de_sets", (d * 3) * 5), ("out_sets", (d * 3) * 11),
                    ("rules", (i * 6) * 5), ("universe_lo", d), ("universe_hi", d),
                    ("universe_points", i), ("base", d), ("e_ref", d), ("de_ref", d)]

    class State(ctypes.Structure):
        _fields_ = [("cfg", Config), ("ur_ring", d * ring), ("f_ring", d * ring),
                    ("e_past", d * gf), ("f_past", d * gf), ("length", i), ("pos", i),
                    ("in_period", i), ("periods", ctypes.c_long), ("kr", d), ("e_max", d),
                    ("e_max_previous", d), ("e_first", d)]

    class Context(ctypes.Structure):
        _fields_ = [("axis", State * 2), ("gain_log", ctypes.POINTER(d)),
                    ("count", ctypes.c_long * 2)]

    class SimConfig(ctypes.Structure):
        _fields_ = [("dt", d), ("substeps", i), ("samples", ctypes.c_long), ("mu_hat", d * 4),
                    ("q0", d * 2), ("v0", d * 2)]

    lib = library(generated_dir)
    for struct, fn in ((Config, lib.fuzzy_repetitive_config_size), (State, lib.fuzzy_repetitive_state_size),
                       (Context, lib.fuzzy_repetitive_simulation_rc_context_size)):
        fn.restype = ctypes.c_long
        if ctypes.sizeof(struct) != fn():
            raise SymrepError(f"{struct.__name__}: ctypes layout ({ctypes.sizeof(struct)} bytes) "
                              f"differs from the generated header ({fn()} bytes)")
    return Config, State, Context, SimConfig


@lru_cache(maxsize=None)
def library(generated_dir=GENERATED):
    """The built ``libsymrep.so`` with the Kim, Kim & Ahn prototypes declared."""
    lib = load_library(generated_dir)
    lib.fuzzy_repetitive_init.restype = ctypes.c_int
    lib.fuzzy_repetitive_init.argtypes = [ctypes.c_void_p, ctypes.c_void_p]
    lib.fuzzy_repetitive_reset.restype = ctypes.c_int
    lib.fuzzy_repetitive_reset.argtypes = [ctypes.c_void_p]
    lib.fuzzy_repetitive_step.restype = ctypes.c_int
    lib.fuzzy_repetitive_step.argtypes = [ctypes.c_void_p, ctypes.c_double, ctypes.POINTER(ctypes.c_double)]
    lib.fuzzy_repetitive_gain.restype = ctypes.c_double
    lib.fuzzy_repetitive_gain.argtypes = [ctypes.c_void_p]
    lib.fuzzy_repetitive_simulation_run.restype = ctypes.c_int
    lib.fuzzy_repetitive_simulation_run.argtypes = [ctypes.c_void_p, ctypes.c_void_p, ctypes.c_void_p,
                                    ctypes.POINTER(ctypes.c_double), ctypes.POINTER(ctypes.c_double),
                                    ctypes.POINTER(ctypes.c_double)]
    return lib


def builtin_config(name, generated_dir=GENERATED):
    """The const configuration ``fuzzy_repetitive_<name>`` compiled into the library."""
    Config = structures(generated_dir)[0]
    return Config.in_dll(library(generated_dir), f"fuzzy_repetitive_{name}")


class NativeController:
    """One axis of the generated controller, stepped from Python (for tests and benchmarks)."""

    def __init__(self, config, generated_dir=GENERATED):
        self._lib = library(generated_dir)
        self.state = structures(generated_dir)[1]()
        self._out = ctypes.c_double(np.nan)
        check(self._lib.fuzzy_repetitive_init(ctypes.byref(self.state), ctypes.byref(config)), "init")

    def step(self, e):
        """``(u_r, status name)``; the state is unchanged unless the status is SYMREP_OK."""
        status = self._lib.fuzzy_repetitive_step(ctypes.byref(self.state), float(e), ctypes.byref(self._out))
        return self._out.value, status_name(status)

    def reset(self):
        """Back to k = 0."""
        check(self._lib.fuzzy_repetitive_reset(ctypes.byref(self.state)), "reset")

    @property
    def gain(self):
        """k_r in use."""
        return self._lib.fuzzy_repetitive_gain(ctypes.byref(self.state))


def check(status, what):
    """Raise unless ``status`` is SYMREP_OK."""
    raise_for_status(status, f"fuzzy repetitive controller {what}")


def pointer(array):
    """``double *`` of a contiguous float64 array (or NULL for None)."""
    if array is None:
        return None
    return array.ctypes.data_as(ctypes.POINTER(ctypes.c_double))
