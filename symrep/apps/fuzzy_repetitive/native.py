"""ctypes view of the generated fuzzy repetitive controller and simulation loop
(``c/fuzzy_repetitive_controller.h``, ``c/fuzzy_repetitive_simulation.h``). The structures are
built from the manifest's description of the structs the unit declared once
(:func:`symrep.apps.fuzzy_repetitive.units.controller_structs`); their sizes are checked against
the library's own ``sizeof`` on load (:class:`symrep.runtime.native_controller.NativeController`)."""

import ctypes
from functools import lru_cache

import numpy as np

from symrep.codegen.status import raise_for_status
from symrep.runtime.native import GENERATED
from symrep.runtime.native_controller import DOUBLE_P, NativeController, pointer

UNIT = "fuzzy_repetitive"
CONTROLLER = ctypes.CFUNCTYPE(ctypes.c_int, ctypes.c_void_p, ctypes.c_int, ctypes.c_double, DOUBLE_P)

__all__ = ["CONTROLLER", "NativeFuzzyRepetitive", "builtin_config", "check", "library", "pointer",
           "structures"]


@lru_cache(maxsize=None)
def _loaded(generated_dir=GENERATED):
    """One checked view of the unit per tree (types, library with the prototypes declared)."""
    view = NativeController(UNIT, generated_dir)
    void, real = ctypes.c_void_p, view.real   # float in a tree emitted with --precision single
    view.function(f"{UNIT}_init", [void, void])
    view.function(f"{UNIT}_reset", [void])
    view.function(f"{UNIT}_step", [void, real, ctypes.POINTER(real)])
    view.function(f"{UNIT}_gain", [void, ctypes.POINTER(real)])
    if real is ctypes.c_double:   # single precision emits no simulation loop
        view.function(f"{UNIT}_simulation_run", [void, void, void, DOUBLE_P, DOUBLE_P, DOUBLE_P])
    return view


def structures(generated_dir=GENERATED):
    """``(Config, State, Context, SimConfig)`` ctypes structures of the tree (sizes checked);
    Context and SimConfig are None in a single-precision tree (no simulation loop)."""
    types = _loaded(generated_dir).types
    return (types[f"{UNIT}_config"], types[f"{UNIT}_state"], types.get(f"{UNIT}_simulation_rc_context"),
            types.get(f"{UNIT}_simulation_config"))


def library(generated_dir=GENERATED):
    """The built ``libsymrep.so`` with the controller's and the loop's prototypes declared."""
    return _loaded(generated_dir).library


def builtin_config(name, generated_dir=GENERATED):
    """The const configuration ``fuzzy_repetitive_<name>`` compiled into the library."""
    Config = structures(generated_dir)[0]
    return Config.in_dll(library(generated_dir), f"{UNIT}_{name}")


class NativeFuzzyRepetitive(NativeController):
    """One axis of the generated controller, stepped from Python (for tests, benchmarks and the
    single-precision closed loop); in a float tree e is rounded to float on the way in."""

    def __init__(self, config, generated_dir=GENERATED):
        super().__init__(UNIT, generated_dir)
        self._lib = library(generated_dir)
        self._out = self.real(np.nan)
        check(self._lib.fuzzy_repetitive_init(ctypes.byref(self.state), ctypes.byref(config)), "init")

    def step(self, e):
        """``(u_r, status name)``; the state is unchanged unless the status is SYMREP_OK."""
        status = self._lib.fuzzy_repetitive_step(ctypes.byref(self.state), float(e), ctypes.byref(self._out))
        return self._out.value, self.status(status)

    def reset(self):
        """Back to k = 0."""
        check(self._lib.fuzzy_repetitive_reset(ctypes.byref(self.state)), "reset")

    @property
    def gain(self):
        """k_r in use."""
        gain = self.real(np.nan)
        check(self._lib.fuzzy_repetitive_gain(ctypes.byref(self.state), ctypes.byref(gain)), "gain")
        return gain.value


def check(status, what):
    """Raise unless ``status`` is SYMREP_OK."""
    raise_for_status(status, f"fuzzy repetitive controller {what}")
