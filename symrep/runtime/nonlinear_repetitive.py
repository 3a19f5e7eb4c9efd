"""The generated C controller (7) of a Seo & Lee model, called from Python through ctypes, with the
same ``step(x, xd) -> (u, info)`` interface as
:class:`~symrep.control.nonlinear_repetitive.controller.NonlinearRepetitiveController` (software in the
loop). The caller-owned state struct is allocated here, as a C caller would, from the manifest's
description of it (declared once in :func:`symrep.codegen.units.nonlinear_class.state_struct`).
"""

import ctypes

import numpy as np

from symrep.errors import SymrepError
from symrep.runtime.native import GENERATED
from symrep.runtime.native_controller import NativeController


class NativeNonlinearRepetitive(NativeController):
    """``<model>_controller_{init,step,reset}`` of a generated tree.

    Parameters
    ----------
    model_name : str
        Model whose unit was emitted (e.g. ``pendulum``).
    generated_dir : path, optional
        Generated tree (default ``generated/``); built with its Makefile when needed.
    """

    def __init__(self, model_name, generated_dir=GENERATED):
        super().__init__(model_name, generated_dir)
        self.buffer_length, self.n = self.entry["buffer_length"], self.entry["order"]
        prefix = f"{model_name}_controller"
        void = ctypes.c_void_p
        self._init = self.function(f"{prefix}_init", [void])
        self._reset = self.function(f"{prefix}_reset", [void])
        real_p = ctypes.POINTER(self.real)   # float in a tree emitted with --precision single
        self._step = self.function(f"{prefix}_step", [void, real_p, real_p, real_p, real_p])
        self._array = np.float32 if self.real is ctypes.c_float else np.float64
        self._state = self.state
        self._check(self._init(ctypes.byref(self._state)), "init")

    def _check(self, status, what):
        self.check(status, f"controller {what}")

    def reset(self):
        """``<model>_controller_reset``."""
        self._check(self._reset(ctypes.byref(self._state)), "reset")

    def raw_step(self, x, xd):
        """Call ``step`` once; returns ``(status name, u, z)`` without raising."""
        x = np.ascontiguousarray(x, dtype=self._array)
        xd = np.ascontiguousarray(xd, dtype=self._array)
        u, z = self.real(np.nan), self.real(np.nan)
        real_p = ctypes.POINTER(self.real)
        status = self._step(ctypes.byref(self._state), x.ctypes.data_as(real_p),
                            xd.ctypes.data_as(real_p), ctypes.byref(u), ctypes.byref(z))
        return self.status(status), u.value, z.value

    def step(self, x, xd):
        """One sample: ``(u, None)``; raises :class:`SymrepError` on a non-zero status."""
        status, u, _ = self.raw_step(x, xd)
        if status != "SYMREP_OK":
            raise SymrepError(f"controller step: {status}")
        return u, None

    def memory(self):
        """Copy of the learning memory and the head index."""
        return np.array(self._state.memory[:]), int(self._state.head)
