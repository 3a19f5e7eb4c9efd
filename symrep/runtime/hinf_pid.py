"""The generated C controller ``hinf_pid_init/step/reset`` called from Python (ctypes).

Used in the closed-loop simulation (software in the loop) and by the cross-check against
:class:`symrep.control.hinf_pid.law.HinfPid`. The struct below mirrors ``hinf_pid_state`` of
``generated/c/hinf_pid_controller.h`` (layout also recorded in ``manifest.json``).
"""

import ctypes

import numpy as np

from symrep.runtime.native import GENERATED, load_library, manifest
from symrep.codegen.status import raise_for_status, status_name
from symrep.errors import SymrepError

_DOUBLE_P = ctypes.POINTER(ctypes.c_double)


def state_type(joints):
    """ctypes.Structure with the field order and types of ``hinf_pid_state``."""
    array = ctypes.c_double * joints

    class HinfPidState(ctypes.Structure):
        _fields_ = [("k", array), ("kp", array), ("ki", array), ("gamma", ctypes.c_double),
                    ("tau_max", array), ("saturate", ctypes.c_int), ("z", array)]

    return HinfPidState


def _pointer(array):
    return array.ctypes.data_as(_DOUBLE_P)


class NativeHinfPid:
    """The generated controller with the interface of :class:`~symrep.control.hinf_pid.law.HinfPid`.

    ``step`` raises :class:`SymrepError` with the C status name on a non-zero status (the C state is
    then untouched, which :attr:`z` shows). ``call_step`` returns ``(tau, status_name)`` instead.
    """

    def __init__(self, gains, generated_dir=GENERATED):
        entry = manifest(generated_dir)["units"]["hinf_pid"]["controller"]
        self.joints = entry["joints"]
        if gains.n != self.joints:
            raise SymrepError(f"gains: the generated controller has {self.joints} joints "
                              f"(got {gains.n})")
        library = load_library(generated_dir)
        self._init, self._step, self._reset = (getattr(library, f"hinf_pid_{f}")
                                               for f in ("init", "step", "reset"))
        self._state_type = state_type(self.joints)
        pointer = ctypes.POINTER(self._state_type)
        self._init.argtypes = [pointer, _DOUBLE_P, _DOUBLE_P, _DOUBLE_P, ctypes.c_double, _DOUBLE_P]
        self._step.argtypes = [pointer, _DOUBLE_P, _DOUBLE_P, ctypes.c_double, _DOUBLE_P]
        self._reset.argtypes = [pointer]
        for f in (self._init, self._step, self._reset):
            f.restype = ctypes.c_int
        self.state = self._state_type()
        arrays = [np.ascontiguousarray(a, dtype=float) for a in (gains.k, gains.kp, gains.ki)]
        limit = None if gains.tau_max is None else np.ascontiguousarray(gains.tau_max, dtype=float)
        status = self._init(ctypes.byref(self.state), *map(_pointer, arrays), float(gains.gamma),
                            None if limit is None else _pointer(limit))
        raise_for_status(status, "hinf_pid_init")

    @property
    def z(self):
        """The integral of e held in the C state."""
        return np.array(self.state.z[:])

    def reset(self):
        """hinf_pid_reset."""
        self._reset(ctypes.byref(self.state))

    def call_step(self, e, ed, dt, tau=None):
        """``(tau, status name)``; ``tau`` (default NaN-filled) is the output buffer, left as it
        was on error."""
        e = np.ascontiguousarray(np.asarray(e, dtype=float).reshape(self.joints))
        ed = np.ascontiguousarray(np.asarray(ed, dtype=float).reshape(self.joints))
        tau = np.full(self.joints, np.nan) if tau is None else np.ascontiguousarray(tau, dtype=float)
        status = self._step(ctypes.byref(self.state), _pointer(e), _pointer(ed), float(dt),
                            _pointer(tau))
        return tau, status_name(status)

    def step(self, e, ed, dt):
        """One sample through the C controller; raises on a non-zero status."""
        tau, status = self.call_step(e, ed, dt)
        if status != "SYMREP_OK":
            raise SymrepError(f"hinf_pid_step: {status}")
        return tau
