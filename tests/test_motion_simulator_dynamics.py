"""The reduced dynamics agree with pinocchio's closed-loop constraint dynamics (an independent
model built from the same TOML: tree + RigidConstraintModel CONTACT_3D + constraintDynamics)."""

import numpy as np
import pytest

from symrep.kinematics.motion_simulator_ik import inverse_kinematics
from symrep.runtime.motion_simulator_plant import MotionSimulatorPlant
from symrep.models import load_model
from symrep.oracles.pinocchio_motion_simulator import PinocchioMotionSimulator

MODEL = load_model("motion_simulator")


@pytest.fixture(scope="module")
def plant():
    return MotionSimulatorPlant(MODEL, source="derive")


@pytest.fixture(scope="module")
def oracle():
    return PinocchioMotionSimulator(MODEL)


def random_states(count, seed):
    rng = np.random.default_rng(seed)
    for _ in range(count):
        pose = rng.uniform(-0.349, 0.349, 2)
        yield pose, inverse_kinematics(MODEL, *pose).theta1, rng.uniform(-1.5, 1.5, 2), rng.uniform(-800, 800, 2)


def test_forward_dynamics_equals_pinocchio_closed_loop(plant, oracle):
    worst = 0.0
    for pose, q, v, tau in random_states(25, seed=4):
        a = plant.forward_dynamics(q, v, tau)
        jac = np.array(plant.functions["jacobians"](pose, q)[0])
        state_error = oracle.constraint_residual(pose, q, jac @ v, v)
        assert max(state_error) < 1e-14       # the pinocchio state satisfies both closures
        a_pin = oracle.motor_accelerations(pose, q, jac @ v, v, tau - plant.friction(v))
        worst = max(worst, np.max(np.abs(a - a_pin)) / np.max(np.abs(a_pin)))
    # issue asks 1e-8; both sides are exact up to rounding, measured ~1e-14 (KKT solve conditioning)
    assert worst < 1e-11


def test_inverse_dynamics_inverts_forward_dynamics_and_M_is_spd(plant):
    for pose, q, v, tau in random_states(10, seed=5):
        a = plant.forward_dynamics(q, v, tau)
        assert np.allclose(plant.inverse_dynamics(q, v, a), tau, rtol=1e-12, atol=0)
        M = plant.M(q)
        assert np.allclose(M, M.T, rtol=0, atol=1e-12) and np.linalg.eigvalsh(M).min() >= 1.5 - 1e-9


def test_mdot_along_a_trajectory_is_c_plus_ct(plant):
    """M' = C + C^T, with M' taken numerically along the reference through the IK (a check of the
    implicit derivatives dx/dq that the exact obligation treats as symbols)."""
    from symrep.kinematics.trajectories import joint_trajectory

    t = np.array([1.3 - 1e-5, 1.3, 1.3 + 1e-5])
    q, qd, _ = joint_trajectory(MODEL, t)
    Mdot = (plant.M(q[2]) - plant.M(q[0])) / 2e-5
    C = plant.C(q[1], qd[1])
    assert np.allclose(Mdot, C + C.T, rtol=1e-6, atol=1e-6)   # central difference, h = 1e-5 s
