"""The geared Hong plant (motor coordinates): gravity held by tau_m = g / (eta N) at rest, the
reflected inertia in its response, and a short closed-loop run of the H-infinity PID."""

import numpy as np

from symrep.runtime.native import NativeFunction
from symrep.kinematics.motion_simulator_ik import actuated_angles
from symrep.models import load_model
from symrep.apps.hinf_pid.geared_plant import geared_plant, rows


def test_gravity_is_held_through_the_reducer_and_the_rotor_adds_inertia():
    plant = geared_plant()
    t = load_model("hong_simulator_geared").legs[0].transmission
    theta = actuated_angles(load_model("motion_simulator"), 0.1, -0.05)
    pose = np.array([0.1, -0.05])
    (g,), _ = NativeFunction("motion_simulator_inverse_dynamics")(theta, pose, np.zeros(2), np.zeros(2))
    hold = g.ravel() / (t.ratio * t.efficiency)
    a = plant.forward_dynamics(t.ratio * theta, np.zeros(2), hold)
    assert np.max(np.abs(a)) < 1e-9
    # a motor torque step: the response is that of M / (eta N^2) + J_m, far lighter than at the crank
    (M,), _ = NativeFunction("motion_simulator_mass_matrix")(theta, pose)
    step = np.array([1.0, 0.0])
    a_step = plant.forward_dynamics(t.ratio * theta, np.zeros(2), hold + step)
    removed = np.diag([1.2, 1.2])
    M_m = (M - removed) / (t.efficiency * t.ratio**2) + t.rotor_inertia * np.eye(2)
    assert np.allclose(a_step, np.linalg.solve(M_m, step), rtol=1e-10)


def test_short_closed_loop_rows_run():
    # 100 steps per row: enough to run every row's controller through the geared plant (the
    # figures of the full 2 s runs are in docs/parallel_mechanisms.md; 0.05 s cost ~70 s of CI)
    out = rows(geared_plant(), 50.0, dt=1e-4, duration=0.01)
    assert len(out) == 12
    assert all(r["error"] is None and np.isfinite(r["x_norm"]) for r in out)
