"""Symbolic kinematics of a serial chain of revolute joints (world-frame, exact).

For body ``i`` this computes the joint origin ``o_i``, orientation ``R_i``, joint axis ``z_i`` and
centre of mass ``p_i`` in the world frame, with every physical parameter a symbol
(:class:`~symrep.mechanics.parameters.ParameterTable`).
"""

from dataclasses import dataclass

import sympy as sp

from symrep.errors import ModelError
from symrep.mechanics.parameters import ParameterTable
from symrep.mechanics.rotations import axis_angle

_INERTIA_INDEX = {"xx": (0, 0), "yy": (1, 1), "zz": (2, 2), "xy": (0, 1), "xz": (0, 2), "yz": (1, 2)}


@dataclass
class BodyFrame:
    """World-frame kinematic data of one body, as functions of q."""

    origin: sp.Matrix       # o_i, joint origin (m)
    rotation: sp.Matrix     # R_i, body orientation
    axis: sp.Matrix         # z_i, joint axis in the world frame
    com: sp.Matrix          # p_i, centre of mass (m)
    mass: sp.Expr           # m_i (kg)
    inertia: sp.Matrix      # I_i about the CoM in the body frame (kg m^2)


@dataclass
class SymbolicSerialChain:
    """A serial chain with symbolic q, v and parameters, plus its forward kinematics."""

    name: str
    q: sp.Matrix
    v: sp.Matrix
    gravity: sp.Matrix
    bodies: list
    parameters: ParameterTable
    friction: list          # [(coulomb, viscous)] symbols per joint


def _exact(value):
    return sp.nsimplify(value, rational=True)


# Beyond this many joints the symbolic-parameter Lagrangian (and its proofs) is the wrong method:
# expression swell; such chains are derived with numbers folded (symrep.codegen.units.serial_robot).
SYMBOLIC_MAX_DOF = 3


def symbolic_parameters_supported(model):
    """True when the symbolic-parameter Lagrangian route handles ``model`` (and is cheap)."""
    return model.nq <= SYMBOLIC_MAX_DOF and all(
        j.world_aligned and not j.armature and j.friction.symmetric for j in model.joints)


def symbolic_serial_chain(model):
    """Symbolic forward kinematics of a :class:`~symrep.models.serial_chain.SerialChain`."""
    for i, joint in enumerate(model.joints):
        if not joint.world_aligned or joint.armature or not joint.friction.symmetric:
            raise ModelError(f"joints[{i}]", "the symbolic-parameter Lagrangian derivation needs revolute joints "
                             "with no placement rotation, no armature and symmetric Coulomb friction; "
                             "`symrep emit FILE` derives this model with numbers folded instead",
                             joint.name, model.path)
    params = ParameterTable()
    n = model.nq
    q = sp.Matrix(sp.symbols(f"q1:{n + 1}", real=True))
    v = sp.Matrix(sp.symbols(f"v1:{n + 1}", real=True))
    gravity = sp.Matrix([params.symbol(f"g_{a}", g) for a, g in zip("xyz", model.gravity)])
    rotation, origin = sp.eye(3), sp.zeros(3, 1)
    bodies, friction = [], []
    for i, joint in enumerate(model.joints, start=1):
        offset = sp.Matrix([params.symbol(f"o_{i}{a}", x) for a, x in zip("xyz", joint.origin_xyz)])
        origin = origin + rotation * offset
        axis = sp.Matrix([_exact(a) for a in joint.axis])
        world_axis = rotation * axis
        rotation = rotation * axis_angle(axis, q[i - 1])
        com_local = sp.Matrix([params.symbol(f"c_{i}{a}", x) for a, x in zip("xyz", joint.link.com)])
        inertia = sp.zeros(3, 3)
        for key, (r, c) in _INERTIA_INDEX.items():
            sym = params.symbol(f"I_{i}{key}", joint.link.inertia[r][c])
            inertia[r, c] = inertia[c, r] = sym
        bodies.append(BodyFrame(
            origin=origin, rotation=rotation, axis=world_axis,
            com=origin + rotation * com_local,
            mass=params.symbol(f"m_{i}", joint.link.mass), inertia=inertia,
        ))
        friction.append((params.symbol(f"fc_{i}", joint.friction.coulomb),
                         params.symbol(f"fv_{i}", joint.friction.viscous)))
    return SymbolicSerialChain(model.name, q, v, gravity, bodies, params, friction)


def kinetic_energy(chain):
    """T(q, v) = sum_i 1/2 m_i |p_i'|^2 + 1/2 w_i^T R_i I_i R_i^T w_i."""
    total = sp.Integer(0)
    omega = sp.zeros(3, 1)
    for i, body in enumerate(chain.bodies):
        omega = omega + body.axis * chain.v[i]
        com_velocity = body.com.jacobian(chain.q) * chain.v
        world_inertia = body.rotation * body.inertia * body.rotation.T
        total += (body.mass * com_velocity.dot(com_velocity) + (omega.T * world_inertia * omega)[0]) / 2
    return total


def potential_energy(chain):
    """V(q) = -sum_i m_i g^T p_i (g is the gravity vector of the model)."""
    return -sum((body.mass * chain.gravity.dot(body.com) for body in chain.bodies), sp.Integer(0))
