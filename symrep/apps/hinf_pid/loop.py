"""Closed loop of Hong (2007): a plant ``a = forward_dynamics(q, v, tau)``, a reference
``(q_d, q_d') = reference.sample(t)`` and the PID (35) sampled every ``dt`` (zero-order hold).

The plant interface is deliberately small so any generated forward dynamics can be used: the
motion simulator (``motion_simulator_forward_dynamics``, Hong (2007)) or, for tests, the SCARA
(``scara_forward_dynamics``). Friction (Coulomb + viscous at the motors, the paper's disturbance)
is part of the generated forward dynamics. The plant is integrated by classical RK4 with
``substeps`` steps per sample; the controller is the generated C (``controller="c"``, software in
the loop) or the Python law (``"python"``).
"""

from dataclasses import dataclass
from typing import Callable

import numpy as np

from symrep.runtime.native import GENERATED, NativeFunction
from symrep.control.hinf_pid.law import HinfPid
from symrep.runtime.hinf_pid import NativeHinfPid
from symrep.errors import SymrepError
from symrep.simulation.integrators import rk4_step


@dataclass(frozen=True)
class Plant:
    """``a = forward_dynamics(q, v, tau)`` for ``joints`` actuated joints (SI units)."""

    name: str
    joints: int
    forward_dynamics: Callable


@dataclass(frozen=True)
class Reference:
    """``q_d, q_d' = sample(t)`` (rad, rad/s; arrays of shape (len(t), joints)) for an array of
    times on ``[0, duration]``; held after the end."""

    name: str
    duration: float
    sample: Callable


@dataclass
class Run:
    """Samples of one closed-loop run (row k at t_k = k dt, before the k-th control update)."""

    t: np.ndarray
    e: np.ndarray        # q_d - q, rad
    ed: np.ndarray       # q_d' - q', rad/s
    z: np.ndarray        # int e, rad s (the controller's integral at t_k)
    tau: np.ndarray      # applied torque on [t_k, t_k + dt), N m

    def x_norm(self, scale=1.0):
        """The paper's ||x|| = sqrt(int (e'^T e' + e^T e + (int e)^T (int e)) dt), rectangle rule.

        ``scale`` converts the angle unit (e.g. 180/pi for degrees).
        """
        dt = self.t[1] - self.t[0]
        integrand = np.sum(self.ed**2 + self.e**2 + self.z**2, axis=1) * scale**2
        return float(np.sqrt(np.sum(integrand) * dt))

    def e_inf(self, scale=1.0):
        """||e||_inf: largest |e_i(t_k)| over joints and samples."""
        return float(np.max(np.abs(self.e)) * scale)


def native_forward_dynamics(function_name, joints, generated_dir=GENERATED):
    """A generated ``int <name>(const double *q, const double *v, const double *tau, double *a)``
    as a plant callable (raises :class:`SymrepError` with the status name on a non-zero status).

    It may be a core-lowered function or one rendered from a unit's own templates (e.g. the motion
    simulator's forward dynamics with its Newton forward kinematics inside): both are in the
    manifest, so :class:`~symrep.runtime.native.NativeFunction` calls either.
    """
    function = NativeFunction(function_name, generated_dir)

    def forward(q, v, tau):
        (a,), status = function(q, v, tau)
        if status != "SYMREP_OK":
            raise SymrepError(f"{function_name}: {status} at q = {np.asarray(q, float).tolist()}, "
                              f"v = {np.asarray(v, float).tolist()}")
        return a.reshape(joints)

    return forward


def joint_quintic(q0, q1, move_time, duration):
    """Quintic rest-to-rest joint reference (zero velocity and acceleration at both ends)."""
    q0, q1 = np.asarray(q0, dtype=float), np.asarray(q1, dtype=float)

    def sample(t):
        u = np.clip(np.asarray(t, dtype=float) / move_time, 0.0, 1.0)[:, None]
        shape = 10 * u**3 - 15 * u**4 + 6 * u**5
        rate = np.where((u > 0) & (u < 1), (30 * u**2 - 60 * u**3 + 30 * u**4) / move_time, 0.0)
        return q0 + (q1 - q0) * shape, (q1 - q0) * rate

    return Reference("joint quintic", float(duration), sample)


def _rk4(plant, q, v, tau, h):
    n = q.size

    def derivative(x):   # x = (q, v), x' = (v, a) with tau held over the step
        return np.concatenate([x[n:], plant.forward_dynamics(x[:n], x[n:], tau)])

    x = rk4_step(derivative, np.concatenate([q, v]), h)
    return x[:n], x[n:]


def make_controller(gains, controller, generated_dir=GENERATED):
    """The generated C controller (``"c"``) or the Python law (``"python"``)."""
    if controller == "c":
        return NativeHinfPid(gains, generated_dir)
    if controller == "python":
        return HinfPid(gains)
    raise SymrepError(f"controller: must be 'c' or 'python' (got {controller!r})")


def closed_loop(plant, reference, controller, dt, substeps=1):
    """Run the loop from rest on the reference (e(0) = e'(0) = 0, so s(0) = 0, as in (40)).

    Returns a :class:`Run` with ``round(duration / dt)`` samples.
    """
    if not (dt > 0 and substeps >= 1):
        raise SymrepError(f"dt must be > 0 and substeps >= 1 (got {dt}, {substeps})")
    steps = int(round(reference.duration / dt))
    n = plant.joints
    t = np.arange(steps) * dt
    q_ref, v_ref = reference.sample(t)
    q, v = q_ref[0].copy(), v_ref[0].copy()
    record = {name: np.empty((steps, n)) for name in ("e", "ed", "z", "tau")}
    h = dt / substeps
    for k in range(steps):
        e, ed = q_ref[k] - q, v_ref[k] - v
        record["z"][k] = controller.z
        tau = controller.step(e, ed, dt)
        record["e"][k], record["ed"][k], record["tau"][k] = e, ed, tau
        try:
            for _ in range(substeps):
                q, v = _rk4(plant, q, v, tau, h)
        except SymrepError as exc:
            raise SymrepError(f"t = {k * dt:.4f} s: {exc}") from None
        if not (np.all(np.isfinite(q)) and np.all(np.isfinite(v))):
            raise SymrepError(f"closed loop diverged at t = {k * dt:.4f} s")
    return Run(t, **record)
