"""Hong's simulator with a transmission at each crank, as a closed-loop plant in motor coordinates,
and the H-infinity PID rows of Tables 1 and 2 run on it beside the direct drive.

The geared mechanism (``hong_simulator_geared.toml``) is the direct-drive one
(``motion_simulator.toml``) with the crank's own inertia (0.3 kg m^2 instead of the 1.5 kg m^2
"crank + rotor") and a reducer of ratio N, rotor J_m, efficiency eta per crank. Its crank-side
dynamics are the generated direct-drive ones minus ``diag(1.5 - 0.3)``; the motor side follows
from :func:`symrep.mechanics.transmission.motor_side_dynamics`:
``(M / (eta N^2) + J_m) a_m + h / (eta N) = tau_m``, ``q_m = N theta`` (friction stays at the
crank). The controller sees motor angles and commands motor torques; errors are reported at the
crank (e_m / N) so the rows compare with the direct drive.
"""

from functools import lru_cache

import numpy as np

from symrep.runtime.native import GENERATED, NativeFunction
from symrep.apps.hinf_pid import tuning
from symrep.control.hinf_pid.law import HinfPid, PidGains
from symrep.errors import SymrepError
from symrep.mechanics.transmission import motor_side_dynamics, ratios
from symrep.models import load_model
from symrep.apps.hinf_pid.loop import Plant, Reference, closed_loop


@lru_cache(maxsize=None)
def _models(geared_ref):
    geared, direct = load_model(geared_ref), load_model("motion_simulator")
    for new, old in zip(geared.legs, direct.legs):
        if new.base != old.a or new.platform != old.c or new.crank_length != direct.m:
            raise SymrepError(f"{geared_ref}: geometry differs from motion_simulator.toml")
    return geared, direct


def geared_plant(geared_ref="hong_simulator_geared", generated_dir=GENERATED):
    """``Plant`` in motor coordinates (rad, rad/s, N m at the motors) of the geared simulator."""
    geared, direct = _models(geared_ref)
    transmissions = [leg.transmission for leg in geared.legs]
    N = ratios(transmissions)
    removed = np.diag([old.crank.inertia - new.crank_inertia for new, old in zip(geared.legs, direct.legs)])
    fk = NativeFunction("motion_simulator_forward_kinematics", generated_dir)
    mass = NativeFunction("motion_simulator_mass_matrix", generated_dir)
    inverse = NativeFunction("motion_simulator_inverse_dynamics", generated_dir)
    last = {"pose": np.zeros(2)}

    def forward(q_m, v_m, tau_m):
        theta, omega = np.asarray(q_m) / N, np.asarray(v_m) / N
        (pose,), status = fk(theta, last["pose"])          # warm start: the previous call's pose
        if status != "SYMREP_OK":
            (pose,), status = fk(theta, np.zeros(2))       # cold start from neutral
        if status != "SYMREP_OK":
            raise SymrepError(f"forward kinematics: {status} at crank angles {theta.tolist()}")
        last["pose"] = pose.ravel()
        (M,), s1 = mass(theta, pose)
        (h,), s2 = inverse(theta, pose, omega, np.zeros(2))     # C v + g + friction at the crank
        if (s1, s2) != ("SYMREP_OK", "SYMREP_OK"):
            raise SymrepError(f"dynamics: {s1}, {s2}")
        M_m, h_m = motor_side_dynamics(M - removed, h.ravel(), transmissions)
        return np.linalg.solve(M_m, np.asarray(tau_m) - h_m)

    return Plant(geared.name, 2, forward)


def direct_plant(generated_dir=GENERATED):
    """The direct-drive plant of the hinf_pid reproduction (crank = motor coordinates)."""
    from symrep.apps.hinf_pid.loop import native_forward_dynamics

    return Plant("motion_simulator", 2, native_forward_dynamics("motion_simulator_forward_dynamics", 2, generated_dir))


def reference(scale=1.0, duration=None):
    """Fig. 4/5 reference through the IK, multiplied by ``scale`` (N for motor angles)."""
    from symrep.kinematics import trajectories

    model = load_model("motion_simulator")
    total = float(duration or trajectories.reference_profiles(model)[2])
    memo = {}   # every row samples the same grid (the IK costs ~1 ms a sample)

    def sample(t):
        t = np.asarray(t, dtype=float)
        key = (t.size, float(t[0]), float(t[-1]))
        if key not in memo:
            q, qd, _ = trajectories.joint_trajectory(model, t)
            memo[key] = (scale * q, scale * qd)
        return memo[key]

    return Reference(f"Fig. 4 reference x {scale:g}", total, sample)


def rows(plant, scale, dt, duration=None, units=180.0 / np.pi):
    """Table 1 then Table 2 rows on ``plant``: ``[{table, k, gamma, kp, ki, x_norm, e_inf, error}]``
    with x_norm and e_inf at the crank (motor values / ``scale``), degrees by default."""
    cases = [("table1", k, g, tuning.TABLE1_KP, tuning.TABLE1_KI) for k in tuning.TABLE1_K for g in tuning.TABLE1_GAMMA]
    cases += [("table2", tuning.TABLE2_K, tuning.TABLE2_GAMMA, kp, ki) for kp, ki in tuning.TABLE2_GAINS]
    ref = reference(scale, duration)
    result = []
    for table, k, gamma, kp, ki in cases:
        row = {"table": table, "k": k, "gamma": gamma, "kp": kp, "ki": ki, "x_norm": None, "e_inf": None, "error": None}
        try:
            run = closed_loop(plant, ref, HinfPid(PidGains.uniform(2, k, kp, ki, gamma)), dt)
            row["x_norm"], row["e_inf"] = run.x_norm(units / scale), run.e_inf(units / scale)
        except SymrepError as exc:
            row["error"] = str(exc)[:160]
        result.append(row)
    return result
