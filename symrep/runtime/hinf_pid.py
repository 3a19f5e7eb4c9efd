"""The generated C controller ``hinf_pid_init/step/reset`` called from Python (ctypes).

Used in the closed-loop simulation (software in the loop) and by the cross-check against
:class:`symrep.control.hinf_pid.law.HinfPid`. The state struct is mirrored from the manifest's description
(declared once in :func:`symrep.apps.hinf_pid.units.state_struct`), its size checked on load.
"""

import ctypes

import numpy as np

from symrep.codegen.status import raise_for_status
from symrep.errors import SymrepError
from symrep.runtime.native import GENERATED
from symrep.runtime.native_controller import DOUBLE_P, NativeController, pointer


class NativeHinfPid(NativeController):
    """The generated controller with the interface of :class:`~symrep.control.hinf_pid.law.HinfPid`.

    ``step`` raises :class:`SymrepError` with the C status name on a non-zero status (the C state is
    then untouched, which :attr:`z` shows). ``call_step`` returns ``(tau, status_name)`` instead.
    """

    def __init__(self, gains, generated_dir=GENERATED):
        super().__init__("hinf_pid", generated_dir)
        self.joints = self.entry["joints"]
        if gains.n != self.joints:
            raise SymrepError(f"gains: the generated controller has {self.joints} joints "
                              f"(got {gains.n})")
        void, double = ctypes.c_void_p, ctypes.c_double
        self._init = self.function("hinf_pid_init", [void, DOUBLE_P, DOUBLE_P, DOUBLE_P, double, DOUBLE_P])
        self._step = self.function("hinf_pid_step", [void, DOUBLE_P, DOUBLE_P, double, DOUBLE_P])
        self._reset = self.function("hinf_pid_reset", [void])
        arrays = [np.ascontiguousarray(a, dtype=float) for a in (gains.k, gains.kp, gains.ki)]
        limit = None if gains.tau_max is None else np.ascontiguousarray(gains.tau_max, dtype=float)
        status = self._init(ctypes.byref(self.state), *map(pointer, arrays), float(gains.gamma),
                            None if limit is None else pointer(limit))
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
        status = self._step(ctypes.byref(self.state), pointer(e), pointer(ed), float(dt),
                            pointer(tau))
        return tau, self.status(status)

    def step(self, e, ed, dt):
        """One sample through the C controller; raises on a non-zero status."""
        tau, status = self.call_step(e, ed, dt)
        if status != "SYMREP_OK":
            raise SymrepError(f"hinf_pid_step: {status}")
        return tau
