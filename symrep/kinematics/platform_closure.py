"""Symbolic loop closure of a platform mechanism (:mod:`symrep.models.platform_mechanism`).

The generic leg kinematics of :mod:`symrep.kinematics.leg_types` instantiated per leg with
``d_i = p + R c_i - a_i`` in the free pose symbols: one closure row ``f_i(pose, q_i) = 0`` per leg,
``A = df/dpose`` (parallel singularity: det A = 0) and ``B = df/dq`` (diagonal; leg singularity:
B_ii = 0). Geometry enters as exact rationals (the decimal written in the file); an RSS motor
frame that is not exactly orthonormal in rationals (e.g. axes at 30 deg) enters as 17-digit floats.
"""

from dataclasses import dataclass
from functools import lru_cache

import sympy as sp

from symrep.kinematics.closure_jacobians import ClosureJacobians
from symrep.kinematics.leg_types import centered_atan2, prismatic_leg, rotary_leg
from symrep.mechanics.rotations import axis_angle, rotation_x, rotation_y
from symrep.models.platform_mechanism import ANGLES, POSE_COORDINATES


def rotation(convention, roll, pitch, yaw):
    """Platform orientation in the named convention (see :mod:`symrep.models.platform_mechanism`)."""
    rz = axis_angle((0, 0, 1), yaw)
    if convention == "xyz":
        return rotation_x(roll) * rotation_y(pitch) * rz
    if convention == "zyx":
        return rz * rotation_y(pitch) * rotation_x(roll)
    raise ValueError(f"unknown angle convention {convention!r}")


def exact(value):
    """The decimal ``value`` as an exact rational (0.1 -> 1/10)."""
    return sp.Rational(repr(float(value))) if value != 0 else sp.Integer(0)


def exact_vector(values):
    """A 3-vector of exact rationals."""
    return sp.Matrix([exact(v) for v in values])


def motor_frame(leg):
    """(u0, v0 = k x u0, k) of an RSS leg: exact when orthonormal in rationals, else 17-digit floats."""
    k, u0 = exact_vector(leg.motor_axis), exact_vector(leg.crank_zero)
    if k.dot(k) == 1 and u0.dot(u0) == 1 and k.dot(u0) == 0:
        return u0, k.cross(u0), k
    k = sp.Matrix([sp.Float(v, 17) for v in leg.motor_axis])
    u0 = sp.Matrix([sp.Float(v, 17) for v in leg.crank_zero])
    return u0, k.cross(u0), k


@dataclass
class SymbolicPlatformLeg:
    """One instantiated leg: actuator symbol ``q``, ``d = C - A`` in the pose, closure, IK and the
    existence conditions ``[(expr, status, strict, message)]`` (message prefixed with the leg)."""

    index: int
    name: str
    type: str
    q: sp.Symbol
    d: sp.Matrix
    closure: sp.Expr
    ik: sp.Expr
    conditions: tuple
    branch: int = 0
    local: tuple = ()        # RSS: (a, b, h) coordinates of d in the motor frame
    crank: sp.Expr = None    # RSS: crank and rod lengths
    rod: sp.Expr = None


@dataclass
class SymbolicPlatform(ClosureJacobians):
    """Free pose symbols, actuator symbols, R, p and the instantiated legs of a model."""

    name: str
    pose: sp.Matrix
    q: sp.Matrix
    R: sp.Matrix
    p: sp.Matrix
    legs: list


def pose_symbol(coordinate):
    """The SymPy symbol of a pose coordinate (x, y, z in m; roll, pitch, yaw in rad)."""
    return sp.Symbol(coordinate, real=True)


def _coordinate(model, coordinate):
    if coordinate in model.free:
        return pose_symbol(coordinate)
    value = model.home_of(coordinate)
    if value == 0:
        return sp.Integer(0)
    return exact(value) if coordinate not in ANGLES else sp.Float(value, 17)


def _rotary(index, leg, q, d):
    generic = rotary_leg(leg.branch)
    u0, v0, k = motor_frame(leg)
    local = (d.dot(u0), d.dot(v0), d.dot(k))
    r, s = exact(leg.crank_length), exact(leg.rod_length)
    binding = {generic.a: local[0], generic.b: local[1], generic.h: local[2], generic.r: r, generic.s: s}
    center = exact(leg.angle_center_deg) * sp.pi / 180
    closure = generic.closure.xreplace({**binding, generic.theta: q})
    ik = centered_atan2(generic.sin_theta.xreplace(binding), generic.cos_theta.xreplace(binding), center)
    conditions = tuple((c.expr.xreplace(binding), c.status, c.strict, f"leg {index} ({leg.name}): {c.message}")
                       for c in generic.conditions)
    return SymbolicPlatformLeg(index, leg.name, leg.type, q, d, closure, ik, conditions, leg.branch, local, r, s)


def _prismatic(index, leg, q, d):
    generic = prismatic_leg()
    binding = {**{generic.d[k]: d[k] for k in range(3)}, generic.l_min: exact(leg.stroke[0]),
               generic.l_max: exact(leg.stroke[1])}
    closure = generic.closure.xreplace({**binding, generic.l: q})
    conditions = tuple((c.expr.xreplace(binding), c.status, c.strict,
                        f"leg {index} ({leg.name}): {c.message} [{leg.stroke[0]:g}, {leg.stroke[1]:g}] m")
                       for c in generic.conditions)
    return SymbolicPlatformLeg(index, leg.name, leg.type, q, d, closure, generic.ik.xreplace(binding), conditions)


@lru_cache(maxsize=None)
def symbolic_platform(model):
    """The :class:`SymbolicPlatform` of a :class:`~symrep.models.platform_mechanism.PlatformMechanism`."""
    pose = sp.Matrix([pose_symbol(c) for c in model.free])
    q = sp.Matrix(sp.symbols(f"q1:{len(model.legs) + 1}", real=True))
    values = {c: _coordinate(model, c) for c in POSE_COORDINATES}
    R = rotation(model.convention, values["roll"], values["pitch"], values["yaw"])
    p = sp.Matrix([values["x"], values["y"], values["z"]])
    legs = []
    for i, leg in enumerate(model.legs, start=1):
        d = p + R * exact_vector(leg.platform) - exact_vector(leg.base)
        build = _rotary if leg.type == "RSS" else _prismatic
        legs.append(build(i, leg, q[i - 1], d))
    return SymbolicPlatform(model.name, pose, q, R, p, legs)
