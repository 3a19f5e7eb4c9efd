"""The generated C controller (7) of a Seo & Lee model, called from Python through ctypes, with the
same ``step(x, xd) -> (u, info)`` interface as
:class:`~symrep.control.nonlinear_repetitive.controller.RepetitiveController` (software in the
loop). The caller-owned state struct is allocated here, as a C caller would.
"""

import ctypes

import numpy as np

from symrep.runtime.native import GENERATED, load_library, manifest
from symrep.codegen.status import raise_for_status, status_name
from symrep.errors import SymrepError

_DOUBLE_P = ctypes.POINTER(ctypes.c_double)


def state_struct(buffer_length):
    """ctypes mirror of ``<model>_controller_state`` (``double memory[N]; int head;``)."""
    class ControllerState(ctypes.Structure):
        _fields_ = [("memory", ctypes.c_double * buffer_length), ("head", ctypes.c_int)]
    return ControllerState


class GeneratedController:
    """``<model>_controller_{init,step,reset}`` of a generated tree.

    Parameters
    ----------
    model_name : str
        Model whose unit was emitted (e.g. ``pendulum``).
    generated_dir : path, optional
        Generated tree (default ``generated/``); built with its Makefile when needed.
    """

    def __init__(self, model_name, generated_dir=GENERATED):
        units = manifest(generated_dir)["units"]
        if model_name not in units or "controller" not in units[model_name]:
            raise SymrepError(f"{model_name}: no generated controller in {generated_dir}")
        info = units[model_name]["controller"]
        self.buffer_length, self.n = info["buffer_length"], info["order"]
        library = load_library(generated_dir)
        prefix = f"{model_name}_controller"
        self._state = state_struct(self.buffer_length)()
        state_p = ctypes.POINTER(type(self._state))
        self._init, self._reset, self._step = (getattr(library, f"{prefix}_{s}") for s in ("init", "reset", "step"))
        for fn in (self._init, self._reset):
            fn.restype, fn.argtypes = ctypes.c_int, [state_p]
        self._step.restype = ctypes.c_int
        self._step.argtypes = [state_p, _DOUBLE_P, _DOUBLE_P, _DOUBLE_P, _DOUBLE_P]
        self._check(self._init(ctypes.byref(self._state)), "init")

    @staticmethod
    def _check(status, what):
        raise_for_status(status, f"controller {what}")

    def reset(self):
        """``<model>_controller_reset``."""
        self._check(self._reset(ctypes.byref(self._state)), "reset")

    def raw_step(self, x, xd):
        """Call ``step`` once; returns ``(status name, u, z)`` without raising."""
        x = np.ascontiguousarray(x, dtype=float)
        xd = np.ascontiguousarray(xd, dtype=float)
        u, z = ctypes.c_double(np.nan), ctypes.c_double(np.nan)
        status = self._step(ctypes.byref(self._state), x.ctypes.data_as(_DOUBLE_P),
                            xd.ctypes.data_as(_DOUBLE_P), ctypes.byref(u), ctypes.byref(z))
        return status_name(status), u.value, z.value

    def step(self, x, xd):
        """One sample: ``(u, None)``; raises :class:`SymrepError` on a non-zero status."""
        status, u, _ = self.raw_step(x, xd)
        if status != "SYMREP_OK":
            raise SymrepError(f"controller step: {status}")
        return u, None

    def memory(self):
        """Copy of the learning memory and the head index."""
        return np.array(self._state.memory[:]), int(self._state.head)
