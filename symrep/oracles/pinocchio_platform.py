"""An independent numeric model of a platform mechanism: pinocchio's closed-loop dynamics.

Built from the same :class:`~symrep.models.platform_mechanism.PlatformMechanism` and nothing else
of symrep. The platform is a chain of one-axis joints from the base, one per free pose
coordinate: prismatic x, y, z along the base axes, then revolutes in the order of the model's
angle convention (``xyz``: R_x(roll) R_y(pitch) R_z(yaw); ``zyx``: R_z(yaw) R_y(pitch)
R_x(roll)), the fixed coordinates folded into the placements; so pinocchio's (q, v) of the chain
are the pose and its rates. Each leg is a tree from the base closed at its platform point C by a
``RigidConstraintModel`` of type CONTACT_3D (the platform's spherical joint):

* UPS/SPS: a universal joint at A (revolute about x then y of a frame whose z is the home leg
  direction: gimbal lock only with the leg at 90 deg from home), a prismatic joint along z; the
  cylinder's point mass on the universal's second body, the piston's on the prismatic body.
* RSS: the crank (revolute about the motor axis at A, inertia about the axis ``crank_inertia``
  plus the reflected rotor N^2 J_m), the rod on a spherical joint at B.

The rod's spin about its own axis is a coordinate of this tree but not of the mechanism. With a
rod inertia diag(I_a, I_t, I_t) about its axis and CoM on the axis, the spin is torque-free and
decoupled: started at zero (as :meth:`PinocchioPlatform.state` does) it stays zero whatever I_a,
and I_a does not enter the other equations. The tree needs I_a > 0 (else its mass matrix is
singular), so I_a = I_t is used (isotropic, which makes the decoupling hold even with spin);
this does not change the platform motion.
"""

import numpy as np
import pinocchio as pin

from symrep.models.transmission_field import direct_drive
from symrep.oracles.closed_loop import closed_loop, rotation_taking

_AXES = {"x": 0, "y": 1, "z": 2, "roll": 0, "pitch": 1, "yaw": 2}
_PRISMATIC = (pin.JointModelPX, pin.JointModelPY, pin.JointModelPZ)
_REVOLUTE = (pin.JointModelRX, pin.JointModelRY, pin.JointModelRZ)
_ORDER = {"xyz": ("roll", "pitch", "yaw"), "zyx": ("yaw", "pitch", "roll")}


def _rotation(axis, angle):
    e = np.zeros(3)
    e[axis] = 1.0
    return pin.AngleAxis(angle, e).toRotationMatrix()


def _frame_with_z(direction):
    """A rotation whose z column is the unit ``direction``."""
    z = direction / np.linalg.norm(direction)
    helper = np.array([1.0, 0, 0]) if abs(z[0]) < 0.9 else np.array([0, 1.0, 0])
    x = np.cross(helper, z)
    x /= np.linalg.norm(x)
    return np.column_stack([x, np.cross(z, x), z])


def _unit(v):
    v = np.asarray(v, float)
    return v / np.linalg.norm(v)


class PinocchioPlatform:
    """Closed-loop pinocchio model of a platform mechanism (same TOML)."""

    def __init__(self, model):
        self.source = model
        pm = pin.Model()
        pm.name = model.name
        pm.gravity = pin.Motion(np.array(model.gravity, float), np.zeros(3))
        self.pose_joints = self._platform_chain(pm, model)
        self.actuated, self.legs, self._armature, constraints = [], [], [], []
        home = np.array([model.home_of(c) for c in model.free])
        R0, p0 = self.platform_placement(home)
        for leg in model.legs:
            transmission = leg.transmission or direct_drive()
            A = np.array(leg.base, float)
            C_home = p0 + R0 @ np.array(leg.platform, float)
            if leg.type == "RSS":
                joint, tip, point = self._rotary(pm, leg, A, transmission)
            else:
                joint, tip, point = self._prismatic(pm, leg, A, C_home, transmission)
            constraints.append(pin.RigidConstraintModel(
                pin.ContactType.CONTACT_3D, pm, tip, pin.SE3(np.eye(3), point), self.platform_joint,
                self.platform_frame * pin.SE3(np.eye(3), np.array(leg.platform, float)), pin.ReferenceFrame.LOCAL))
            self.actuated.append(joint)
        armature = np.array(pm.armature, float)
        for joint, value in self._armature:
            armature[pm.idx_vs[joint]] = value
        pm.armature = armature
        self.model = pm
        self.data, self.constraints, self.constraint_datas = closed_loop(pm, constraints)

    def _platform_chain(self, pm, model):
        """One joint per free coordinate; returns their ids in ``model.free`` order."""
        pending, parent, ids = pin.SE3.Identity(), 0, {}
        sequence = [("x", _PRISMATIC), ("y", _PRISMATIC), ("z", _PRISMATIC)]
        sequence += [(c, _REVOLUTE) for c in _ORDER[model.convention]]
        for coordinate, kinds in sequence:
            axis = _AXES[coordinate]
            if coordinate in model.free:
                parent = pm.addJoint(parent, kinds[axis](), pending, coordinate)
                pending, ids[coordinate] = pin.SE3.Identity(), parent
                continue
            value = model.home_of(coordinate)
            if kinds is _PRISMATIC:
                offset = np.zeros(3)
                offset[axis] = value
                pending = pending * pin.SE3(np.eye(3), offset)
            else:
                pending = pending * pin.SE3(_rotation(axis, value), np.zeros(3))
        self.platform_joint, self.platform_frame = parent, pending
        body = model.platform
        pm.appendBodyToJoint(parent, pin.Inertia(body.mass, np.array(body.com, float), np.array(body.inertia, float)),
                             pending)
        return [ids[c] for c in model.free]

    def _rotary(self, pm, leg, A, transmission):
        k, u0 = _unit(leg.motor_axis), _unit(leg.crank_zero)
        frame = np.column_stack([u0, np.cross(k, u0), k])
        crank = pm.addJoint(0, pin.JointModelRZ(), pin.SE3(frame, A), f"{leg.name}_crank")
        about_axis = leg.crank_inertia + transmission.ratio**2 * transmission.rotor_inertia
        about_com = about_axis - leg.crank_mass * leg.crank_com**2
        pm.appendBodyToJoint(crank, pin.Inertia(leg.crank_mass, np.array([leg.crank_com, 0.0, 0.0]),
                                                about_com * np.eye(3)), pin.SE3.Identity())
        rod = pm.addJoint(crank, pin.JointModelSpherical(), pin.SE3(np.eye(3), np.array([leg.crank_length, 0.0, 0.0])),
                          f"{leg.name}_rod")
        inertia = np.diag([leg.rod_inertia, leg.rod_inertia, leg.rod_inertia])   # I_a = I_t (module docstring)
        pm.appendBodyToJoint(rod, pin.Inertia(leg.rod_mass, np.array([leg.rod_com, 0.0, 0.0]), inertia),
                             pin.SE3.Identity())
        self.legs.append({"type": "RSS", "crank": crank, "rod": rod, "frame": frame, "A": A, "k": k})
        return crank, rod, np.array([leg.rod_length, 0.0, 0.0])

    def _prismatic(self, pm, leg, A, C_home, transmission):
        frame = _frame_with_z(C_home - A)
        first = pm.addJoint(0, pin.JointModelRX(), pin.SE3(frame, A), f"{leg.name}_u1")
        second = pm.addJoint(first, pin.JointModelRY(), pin.SE3.Identity(), f"{leg.name}_u2")
        pm.appendBodyToJoint(second, pin.Inertia(leg.lower_mass, np.array([0.0, 0.0, leg.lower_com]), np.zeros((3, 3))),
                             pin.SE3.Identity())
        slider = pm.addJoint(second, pin.JointModelPZ(), pin.SE3.Identity(), f"{leg.name}_slider")
        pm.appendBodyToJoint(slider, pin.Inertia(leg.upper_mass, np.array([0.0, 0.0, -leg.upper_com]),
                                                 np.zeros((3, 3))), pin.SE3.Identity())
        # the reflected rotor of a screw (kg) on the slider coordinate
        self._armature.append((slider, transmission.ratio**2 * transmission.rotor_inertia))
        self.legs.append({"type": "UPS", "joints": (first, second, slider), "frame": frame, "A": A})
        return slider, slider, np.zeros(3)

    def platform_placement(self, pose):
        """(R, p) of the platform for free coordinates ``pose`` (model convention, SI)."""
        values = {c: self.source.home_of(c) for c in ("x", "y", "z", "roll", "pitch", "yaw")}
        values.update(dict(zip(self.source.free, pose)))
        R = np.eye(3)
        for c in _ORDER[self.source.convention]:
            R = R @ _rotation(_AXES[c], values[c])
        return R, np.array([values["x"], values["y"], values["z"]])

    def _platform_velocity(self, pose, rate):
        """(p', omega in the base frame) of the platform."""
        values = {c: self.source.home_of(c) for c in ("x", "y", "z", "roll", "pitch", "yaw")}
        values.update(dict(zip(self.source.free, pose)))
        rates = dict(zip(self.source.free, rate))
        p_dot = np.array([rates.get(c, 0.0) for c in ("x", "y", "z")])
        omega, R = np.zeros(3), np.eye(3)
        for c in _ORDER[self.source.convention]:
            e = np.zeros(3)
            e[_AXES[c]] = 1.0
            omega += R @ e * rates.get(c, 0.0)
            R = R @ _rotation(_AXES[c], values[c])
        return p_dot, omega

    def state(self, pose, pose_rate):
        """pinocchio (q, v) of the closed-loop state with the platform at ``pose``, ``pose_rate``.

        Each leg's joints are solved from its platform point C and velocity C' (UPS: the universal
        angles and the length; RSS: the crank angle on the model's branch, found by the closure of
        the crank circle, and a rod with no spin about its axis)."""
        m = self.model
        q, v = pin.neutral(m), np.zeros(m.nv)
        for joint, value, rate in zip(self.pose_joints, pose, pose_rate):
            q[m.idx_qs[joint]], v[m.idx_vs[joint]] = value, rate
        R, p = self.platform_placement(pose)
        p_dot, omega = self._platform_velocity(pose, pose_rate)
        for leg, data in zip(self.source.legs, self.legs):
            C = p + R @ np.array(leg.platform, float)
            C_dot = p_dot + np.cross(omega, C - p)
            if data["type"] == "UPS":
                self._ups_state(q, v, data, C, C_dot)
            else:
                self._rss_state(q, v, leg, data, C, C_dot)
        return q, v

    def _ups_state(self, q, v, data, C, C_dot):
        m, (first, second, slider) = self.model, data["joints"]
        d = data["frame"].T @ (C - data["A"])
        length = np.linalg.norm(d)
        w = d / length                   # (sin b, -sin a cos b, cos a cos b) of R_x(a) R_y(b) e_z
        beta = np.arcsin(w[0])
        alpha = np.arctan2(-w[1], w[2])
        dw_da = np.array([0.0, -np.cos(alpha) * np.cos(beta), -np.sin(alpha) * np.cos(beta)])
        dw_db = np.array([np.cos(beta), np.sin(alpha) * np.sin(beta), -np.cos(alpha) * np.sin(beta)])
        jac = np.column_stack([length * dw_da, length * dw_db, w])
        rates = np.linalg.solve(jac, data["frame"].T @ C_dot)
        for joint, value, rate in zip((first, second, slider), (alpha, beta, length), rates):
            q[m.idx_qs[joint]], v[m.idx_vs[joint]] = value, rate

    def _rss_state(self, q, v, leg, data, C, C_dot):
        m = self.model
        u0, v0, k = data["frame"].T
        d = C - data["A"]
        a, b, h = d @ u0, d @ v0, d @ k
        r, s = leg.crank_length, leg.rod_length
        c = (a * a + b * b + h * h + r * r - s * s) / (2 * r)
        theta = np.arctan2(b, a) + leg.branch * np.arccos(c / np.hypot(a, b))
        B = data["A"] + r * (np.cos(theta) * u0 + np.sin(theta) * v0)
        rod = (C - B) / s
        # the rod keeps its length: rod.(C' - B') = 0 with B' = theta' k x (B - A)
        tangent = np.cross(k, B - data["A"])
        theta_dot = (rod @ C_dot) / (rod @ tangent)
        B_dot = theta_dot * tangent
        Rc = data["frame"] @ _rotation(2, theta)
        Rs = rotation_taking(np.array([1.0, 0, 0]), Rc.T @ rod)
        omega_rod = np.cross(rod, (C_dot - B_dot) / s)          # no spin about the rod axis
        crank, joint = data["crank"], data["rod"]
        q[m.idx_qs[crank]], v[m.idx_vs[crank]] = theta, theta_dot
        q[m.idx_qs[joint]:m.idx_qs[joint] + 4] = pin.Quaternion(Rs).coeffs()
        v[m.idx_vs[joint]:m.idx_vs[joint] + 3] = (Rc @ Rs).T @ (omega_rod - theta_dot * k)

    def actuator_values(self, q):
        """Crank angles (rad) / leg lengths (m) of a pinocchio configuration."""
        return np.array([q[self.model.idx_qs[j]] for j in self.actuated])

    def pose_accelerations(self, pose, pose_rate, tau):
        """Platform accelerations x'' under actuator forces ``tau`` (crank torques N m / leg forces N,
        joint side, friction excluded), by ``constraintDynamics``."""
        q, v = self.state(pose, pose_rate)
        torque = np.zeros(self.model.nv)
        for k, joint in enumerate(self.actuated):
            torque[self.model.idx_vs[joint]] = tau[k]
        settings = pin.ProximalSettings(1e-14, 0.0, 1)
        a = pin.constraintDynamics(self.model, self.data, q, v, torque, self.constraints, self.constraint_datas,
                                   settings)
        return np.array([a[self.model.idx_vs[j]] for j in self.pose_joints])

    def constraint_residual(self, pose, pose_rate):
        """(position, velocity) closure errors of :meth:`state` (both ~0 for a consistent state)."""
        q, v = self.state(pose, pose_rate)
        pin.forwardKinematics(self.model, self.data, q, v)
        pos, vel = [], []
        for c in self.constraints:
            points, velocities = [], []
            for joint, placement in ((c.joint1_id, c.joint1_placement), (c.joint2_id, c.joint2_placement)):
                point = self.data.oMi[joint].act(placement).translation
                spatial = self.data.oMi[joint].act(self.data.v[joint])
                points.append(point)
                velocities.append(spatial.linear + np.cross(spatial.angular, point))
            pos.append(np.linalg.norm(points[0] - points[1]))
            vel.append(np.linalg.norm(velocities[0] - velocities[1]))
        return max(pos), max(vel)
