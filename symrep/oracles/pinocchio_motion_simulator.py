"""An independent numeric model of the motion simulator: pinocchio's closed-loop dynamics.

The platform hangs on a universal joint at O (revolute about x, then about the moving y: the
rotation (1)); each leg is a kinematic tree crank (revolute at A_i, axis -y so that the angle is
theta_1i of Fig. 3) -> rod (spherical joint at B_i), closed at C_i by a ``RigidConstraintModel``
of type CONTACT_3D (the spherical joint C_i). ``constraintDynamics`` solves the constrained
forward dynamics; it shares nothing with the symbolic derivation except the TOML data.
"""

import numpy as np
import pinocchio as pin

from symrep.models.motion_simulator import MotionSimulator
from symrep.oracles.closed_loop import closed_loop, rotation_taking


def _crank_rotation(theta):
    return pin.AngleAxis(theta, np.array([0.0, -1.0, 0.0])).toRotationMatrix()


class PinocchioMotionSimulator:
    """Closed-loop pinocchio model built from a :class:`MotionSimulator` (same TOML)."""

    def __init__(self, model: MotionSimulator):
        self.source = model
        pm = pin.Model()
        pm.name = model.name
        pm.gravity = pin.Motion(np.array(model.gravity), np.zeros(3))
        roll = pm.addJoint(0, pin.JointModelRX(), pin.SE3.Identity(), "roll")
        pitch = pm.addJoint(roll, pin.JointModelRY(), pin.SE3.Identity(), "pitch")
        plat = model.platform
        pm.appendBodyToJoint(pitch, pin.Inertia(plat.mass, np.array(plat.com), np.array(plat.inertia)),
                             pin.SE3.Identity())
        self.cranks, self.rods, constraints = [], [], []
        for i, leg in enumerate(model.legs, start=1):
            crank = pm.addJoint(0, pin.JointModelRevoluteUnaligned(np.array([0.0, -1.0, 0.0])),
                                pin.SE3(np.eye(3), np.array(leg.a)), f"crank{i}")
            # Inertia about the motor axis through A_i is leg.crank.inertia (rotor included).
            about_com = leg.crank.inertia - leg.crank.mass * leg.crank.com**2
            pm.appendBodyToJoint(crank, pin.Inertia(leg.crank.mass, np.array([leg.crank.com, 0.0, 0.0]),
                                                    about_com * np.eye(3)), pin.SE3.Identity())
            rod = pm.addJoint(crank, pin.JointModelSpherical(), pin.SE3(np.eye(3), np.array([model.m, 0.0, 0.0])),
                              f"rod{i}")
            rod_inertia = np.diag([leg.rod.axial_inertia, leg.rod.transverse_inertia, leg.rod.transverse_inertia])
            pm.appendBodyToJoint(rod, pin.Inertia(leg.rod.mass, np.array([leg.rod.com, 0.0, 0.0]), rod_inertia),
                                 pin.SE3.Identity())
            constraints.append(pin.RigidConstraintModel(
                pin.ContactType.CONTACT_3D, pm, rod, pin.SE3(np.eye(3), np.array([model.n, 0.0, 0.0])),
                pitch, pin.SE3(np.eye(3), np.array(leg.c)), pin.ReferenceFrame.LOCAL))
            self.cranks.append(crank)
            self.rods.append(rod)
        self.model = pm
        self.data, self.constraints, self.constraint_datas = closed_loop(pm, constraints)

    def _points(self, pose, theta):
        R = pin.AngleAxis(pose[0], np.array([1.0, 0, 0])).toRotationMatrix() @ \
            pin.AngleAxis(pose[1], np.array([0, 1.0, 0])).toRotationMatrix()
        legs = []
        for leg, th in zip(self.source.legs, theta):
            Rc = _crank_rotation(th)
            B = np.array(leg.a) + Rc @ np.array([self.source.m, 0.0, 0.0])
            C = R @ np.array(leg.c)
            legs.append((Rc, B, C))
        return R, legs

    def configuration(self, pose, theta, pose_rate, theta_rate):
        """pinocchio (q, v) of the closed-loop state with pose, motor angles and their rates.

        The rods get the orientation that points them from B_i to C_i and the angular velocity
        ``d x d'`` (no spin about their axis), so the state satisfies the constraints and their
        derivatives.
        """
        R, legs = self._points(pose, theta)
        q = pin.neutral(self.model)
        v = np.zeros(self.model.nv)
        m = self.model
        q[m.idx_qs[1]], q[m.idx_qs[2]] = pose
        v[m.idx_vs[1]], v[m.idx_vs[2]] = pose_rate
        omega_world = np.array([pose_rate[0], 0, 0]) + \
            pin.AngleAxis(pose[0], np.array([1.0, 0, 0])).toRotationMatrix() @ np.array([0, pose_rate[1], 0])
        for k, ((Rc, B, C), leg) in enumerate(zip(legs, self.source.legs)):
            crank, rod = self.cranks[k], self.rods[k]
            q[m.idx_qs[crank]] = theta[k]
            v[m.idx_vs[crank]] = theta_rate[k]
            d = (C - B) / np.linalg.norm(C - B)
            Rs = rotation_taking(np.array([1.0, 0, 0]), Rc.T @ d)
            q[m.idx_qs[rod]:m.idx_qs[rod] + 4] = pin.Quaternion(Rs).coeffs()
            B_dot = np.cross(np.array([0.0, -theta_rate[k], 0.0]), B - np.array(leg.a))
            C_dot = np.cross(omega_world, C)
            d_dot = (C_dot - B_dot) / self.source.n
            omega_rod = np.cross(d, d_dot)
            omega_rel = omega_rod - np.array([0.0, -theta_rate[k], 0.0])
            v[m.idx_vs[rod]:m.idx_vs[rod] + 3] = (Rc @ Rs).T @ omega_rel
        return q, v

    def motor_accelerations(self, pose, theta, pose_rate, theta_rate, tau):
        """Motor accelerations under motor torques ``tau`` (friction excluded), constraintDynamics."""
        q, v = self.configuration(pose, theta, pose_rate, theta_rate)
        torque = np.zeros(self.model.nv)
        for k, crank in enumerate(self.cranks):
            torque[self.model.idx_vs[crank]] = tau[k]
        settings = pin.ProximalSettings(1e-14, 0.0, 1)
        a = pin.constraintDynamics(self.model, self.data, q, v, torque, self.constraints,
                                   self.constraint_datas, settings)
        return np.array([a[self.model.idx_vs[c]] for c in self.cranks])

    def constraint_residual(self, pose, theta, pose_rate, theta_rate):
        """(position, velocity) errors of the closures at the state: both ~0 for a valid state."""
        q, v = self.configuration(pose, theta, pose_rate, theta_rate)
        pin.forwardKinematics(self.model, self.data, q, v)
        pos, vel = [], []
        for c in self.constraints:
            j1, j2 = c.joint1_id, c.joint2_id
            p1 = self.data.oMi[j1].act(c.joint1_placement).translation
            p2 = self.data.oMi[j2].act(c.joint2_placement).translation
            pos.append(np.linalg.norm(p1 - p2))
            # velocity of each contact point in the world frame: v_O + omega x p (spatial velocity)
            point_velocity = []
            for joint, point in ((j1, p1), (j2, p2)):
                spatial = self.data.oMi[joint].act(self.data.v[joint])
                point_velocity.append(spatial.linear + np.cross(spatial.angular, point))
            vel.append(np.linalg.norm(point_velocity[0] - point_velocity[1]))
        return max(pos), max(vel)
