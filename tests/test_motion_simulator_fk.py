"""FK by Newton inverts the derived IK over the workspace; the Jacobians and singularity distances."""

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from symrep.errors import DomainError
from symrep.runtime.motion_simulator_fk import forward_kinematics
from symrep.runtime.native import NativeFunction
from symrep.kinematics.motion_simulator_ik import inverse_kinematics, leg_failures
from symrep.kinematics.workspace import singularity_distance, workspace_map
from symrep.models import load_model

MODEL = load_model("motion_simulator")
ANGLE = st.floats(-0.349, 0.349)


@settings(max_examples=60, deadline=None)
@given(ANGLE, ANGLE)
def test_fk_of_ik_is_the_pose(roll, pitch):
    theta = inverse_kinematics(MODEL, roll, pitch).theta1
    pose = forward_kinematics(MODEL, theta)
    assert np.max(np.abs(pose - [roll, pitch])) < 1e-12


WIDE = st.floats(-0.9, 0.9)   # +-51 deg: about a third of it is reachable


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.filter_too_much])
@given(WIDE, WIDE)
def test_fk_of_ik_is_the_pose_over_the_whole_reachable_workspace_in_python_and_c(roll, pitch):
    assume(not leg_failures(MODEL, roll, pitch))
    theta = inverse_kinematics(MODEL, roll, pitch).theta1
    assert np.max(np.abs(forward_kinematics(MODEL, theta) - [roll, pitch])) < 1e-12
    (pose,), status = NativeFunction("motion_simulator_forward_kinematics")(theta, [0.0, 0.0])
    assert status == "SYMREP_OK" and np.max(np.abs(pose.ravel() - [roll, pitch])) < 1e-12


def test_fk_rejects_the_other_assembly_mode_and_bad_input():
    theta = inverse_kinematics(MODEL, 0.1, 0.1).theta1
    with pytest.raises(DomainError, match="finite"):
        forward_kinematics(MODEL, [np.nan, theta[1]])
    with pytest.raises(DomainError):
        forward_kinematics(MODEL, [theta[0] + 3.0, theta[1] + 3.0])


def test_jacobians_match_finite_differences_of_the_ik():
    from symrep.codegen.casadi_backend import casadi_function
    from symrep.codegen.units.motion_simulator import kinematics_functions

    jac = casadi_function(kinematics_functions(MODEL)["motion_simulator_jacobians"])
    pose = np.array([0.12, -0.07])
    theta = inverse_kinematics(MODEL, *pose).theta1
    J_fk, J_ik, det, distance = (np.array(x) for x in jac(pose, theta))
    h = 1e-6
    numeric = np.column_stack([(inverse_kinematics(MODEL, *(pose + h * e)).theta1
                                - inverse_kinematics(MODEL, *(pose - h * e)).theta1) / (2 * h)
                               for e in np.eye(2)])
    assert np.allclose(J_ik, numeric, rtol=1e-8, atol=0)     # central difference, h = 1e-6
    assert np.allclose(J_fk @ J_ik, np.eye(2), rtol=0, atol=1e-12)
    assert np.all((distance > 0) & (distance <= 1))
    d = singularity_distance(MODEL, *pose)
    assert np.isclose(d["parallel"], distance[0, 0], rtol=1e-12)


def test_design_workspace_is_reachable_and_away_from_singularities():
    result = workspace_map(MODEL, points=9)
    assert result.reachable.all() and np.nanmin(result.distance) > 0.2
    printed = workspace_map(load_model("motion_simulator_printed_c2"), points=5)
    assert not printed.reachable.any()
    assert set(printed.failures) == {"leg 2 (leg2): |p_2y / n| <= 1 (eq. (6): the rod reaches the height of C_2)"}
