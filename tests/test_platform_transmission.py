"""Transmissions: reflected inertia N^2 J_m, joint torque N eta tau_m, and the motor-side dynamics
agree with the joint-side dynamics they are derived from."""

import numpy as np

from symrep.mechanics.transmission import (Transmission, direct_drive, joint_mass_matrix, motor_side_dynamics,
                                           ratios)
from symrep.models import load_model


def test_geared_hong_file_has_the_documented_transmission():
    model = load_model("hong_simulator_geared")
    t = model.legs[0].transmission
    assert (t.ratio, t.rotor_inertia, t.efficiency, t.torque_limit) == (50.0, 8e-4, 0.9, 28.6)
    assert abs(t.reflected_inertia - 2.0) < 1e-12
    assert abs(t.joint_torque_limit - 50 * 0.9 * 28.6) < 1e-9
    assert load_model("hong_simulator").legs[0].transmission is None


def test_motor_side_dynamics_reproduces_the_joint_equation():
    rng = np.random.default_rng(0)
    X = rng.normal(size=(2, 2))
    M = X @ X.T + np.eye(2)
    h = rng.normal(size=2)
    gears = [Transmission(50.0, 8e-4, 0.9, None), Transmission(30.0, 1e-3, 0.8, None)]
    M_m, h_m = motor_side_dynamics(M, h, gears)
    a_m = rng.normal(size=2)
    tau_m = M_m @ a_m + h_m
    # joint side: tau = N eta (tau_m - J_m a_m), a = a_m / N, and M a + h = tau
    N, eta, Jm = (np.array([g.ratio for g in gears]), np.array([g.efficiency for g in gears]),
                  np.array([g.rotor_inertia for g in gears]))
    assert np.allclose(M @ (a_m / N) + h, N * eta * (tau_m - Jm * a_m), rtol=1e-12, atol=1e-12)
    assert np.allclose(joint_mass_matrix(M, gears), M + np.diag(N**2 * Jm))
    assert np.array_equal(ratios([None, gears[1]]), [1.0, 30.0])
    assert direct_drive().joint_torque(3.0) == 3.0
