"""The IK derived from (4) solves the loop closure; unreachable poses are reported per leg."""

import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

from symrep.errors import DomainError
from symrep.kinematics.loop_closure import leg_vector, platform_rotation
from symrep.kinematics.motion_simulator_ik import inverse_kinematics, leg_failures
from symrep.kinematics.trajectories import QuinticProfile, joint_trajectory, quintic, reference_pose
from symrep.models import load_model

MODEL = load_model("motion_simulator")
ANGLE = st.floats(-0.349, 0.349)   # the design workspace, +-20 deg


def closure_residual(model, roll, pitch, solution):
    """|A_iB_i + B_iC_i - (OC_i - OA_i)| of (3) in floating point, per leg."""
    R = np.array(platform_rotation(sp.Float(roll), sp.Float(pitch)), dtype=float)
    out = []
    for i, leg in enumerate(model.legs):
        lhs = np.array(leg_vector(model.m, model.n, solution.theta1[i], solution.theta2[i],
                                  solution.theta3[i]).evalf(), dtype=float).ravel()
        out.append(np.linalg.norm(lhs - (R @ np.array(leg.c) - np.array(leg.a))))
    return max(out)


@settings(max_examples=40, deadline=None)
@given(ANGLE, ANGLE)
def test_ik_solves_the_loop_closure_to_rounding(roll, pitch):
    solution = inverse_kinematics(MODEL, roll, pitch)
    assert closure_residual(MODEL, roll, pitch, solution) < 1e-14
    # branches: theta_2 sign as the model says, theta_3 on acos's principal branch
    assert np.all(np.sign(solution.theta2) == [leg.branch for leg in MODEL.legs])
    assert np.all((solution.theta3 > 0) & (solution.theta3 < np.pi))


def test_motor_angles_are_continuous_around_the_minus_x_crank():
    roll = np.linspace(-0.349, 0.349, 81)
    theta12 = np.array([inverse_kinematics(MODEL, r, 0.2).theta1[1] for r in roll])
    assert np.max(np.abs(np.diff(theta12))) < 0.05 and np.all(theta12 > np.pi / 2)


def test_printed_c2_is_reported_unreachable_for_leg_2_only():
    with pytest.raises(DomainError) as error:
        inverse_kinematics(load_model("motion_simulator_printed_c2"), 0.0, 0.0)
    message = str(error.value)
    assert "leg 2 (leg2): |p_2y / n| <= 1" in message and "leg 1" not in message


def test_a_pose_out_of_reach_names_the_leg_and_condition():
    failures = leg_failures(MODEL, 1.0, 0.9)
    assert failures and failures[0][0] == 1 and "|delta| <= 1" in failures[0][1]
    with pytest.raises(DomainError, match=r"leg 1 \(leg1\): \|delta\| <= 1"):
        inverse_kinematics(MODEL, 1.0, 0.9)
    with pytest.raises(DomainError, match="finite"):
        inverse_kinematics(MODEL, float("nan"), 0.0)


def test_quintic_has_zero_rate_and_acceleration_at_both_ends():
    x, xd, xdd = quintic(0.1, 0.4, 2.0, np.array([0.0, 1.0, 2.0]))
    assert np.allclose(x, [0.1, 0.25, 0.4], rtol=0, atol=1e-15)
    assert xd[0] == xd[2] == 0 and xdd[0] == xdd[2] == 0 and xd[1] > 0
    with pytest.raises(Exception, match="durations must be > 0"):
        QuinticProfile((0.0, 1.0), (0.0,))


def test_joint_trajectory_rates_are_the_derivatives_of_the_angles():
    t = np.linspace(0.0, 8.0, 1601)
    q, qd, qdd = joint_trajectory(MODEL, t)
    x, _, _ = reference_pose(MODEL, t)
    assert np.allclose(q[0], inverse_kinematics(MODEL, *x[0]).theta1, rtol=0, atol=1e-15)
    dt = t[1] - t[0]
    # central differences: error O(dt^2 * third derivative), dt = 5 ms; the jerk of a quintic
    # chain jumps at the segment joints (t = 2, 5, 7 s), so those samples are left out.
    smooth = np.all(np.abs(t[:, None] - np.array([0.0, 2.0, 5.0, 7.0, 8.0])) > 2.5 * dt, axis=1)
    assert np.max(np.abs(np.gradient(q, dt, axis=0) - qd)[smooth]) < 1e-4
    assert np.max(np.abs(np.gradient(qd, dt, axis=0) - qdd)[smooth]) < 1e-4
    assert np.allclose(qd[[0, -1]], 0, atol=1e-15) and np.allclose(qdd[[0, -1]], 0, atol=1e-15)


def test_another_leg_layout_gets_its_own_correct_ik(tmp_path):
    """The IK is derived, not typed in: a different c_i, a_i, m, n, branch still solves (3)."""
    from symrep.models.loading import resolve_model_path

    text = resolve_model_path("motion_simulator").read_text()
    for old, new in (("c = [0.34, -0.502, 0.107]", "c = [0.3, -0.45, 0.15]"),
                     ("a = [-0.34, -0.441, -0.615]", "a = [-0.28, -0.40, -0.58]"),
                     ("crank_length = 0.3", "crank_length = 0.25"), ("rod_length = 0.7", "rod_length = 0.68"),
                     ("branch = 1 ", "branch = -1 "), ("theta1_center_deg = 0.0", "theta1_center_deg = 180.0")):
        assert old in text
        text = text.replace(old, new, 1)
    path = tmp_path / "layout.toml"
    path.write_text(text)
    model = load_model(path)
    for roll, pitch in ((0.0, 0.0), (0.08, -0.05), (-0.06, 0.09)):
        solution = inverse_kinematics(model, roll, pitch)
        assert closure_residual(model, roll, pitch, solution) < 1e-14
        assert np.sign(solution.theta2[0]) == -1
        assert solution.theta1[0] > np.pi / 2      # crank 1 now points along -x
