"""A serial chain re-expressed in z-aligned link frames with numeric constants (Khalil's frames).

Each joint's frame is turned by a constant rotation ``A_i`` with ``A_i e_z = axis_i``, so that every
joint moves about / along its own z axis: the joint rotation is ``Rz(q)`` whose entries are just
``cos q``, ``sin q``, 0 and 1, however tilted the axis is in the file. Link data are carried into
the turned frame (``c' = A^T c``, ``I' = A^T I A``), placements become ``A_{i-1}^T R_i A_i`` and
``A_{i-1}^T p_i``, and frames fixed to a body are re-expressed likewise. Axes along +-x, +-y, +-z
get a signed permutation for ``A`` (exact); other axes the rotation about ``e_z x axis`` (Rodrigues).

The symbolic helpers rotate vectors across one joint inside a :class:`~symrep.mechanics.
straight_line.Program`, sharing ``sin q_i`` and ``cos q_i`` per joint.
"""

from dataclasses import dataclass

import numpy as np
import sympy as sp

from symrep.mechanics.straight_line import constant
from symrep.models.placements import snapped


@dataclass(frozen=True)
class LinkFrame:
    """One joint in z-aligned form: placement ``(R, p)`` in the parent's z-aligned frame."""

    name: str
    prismatic: bool
    R: np.ndarray            # placement rotation (parent frame <- this frame at q = 0)
    p: np.ndarray            # joint origin in the parent frame (m)
    mass: float
    first_moment: np.ndarray  # m c (kg m), this frame
    inertia_origin: np.ndarray  # inertia about the joint origin (kg m^2), this frame
    armature: float
    coulomb_positive: float
    coulomb_negative: float
    viscous: float
    A: np.ndarray            # original joint frame <- z-aligned frame
    com: np.ndarray = None   # c (m), this frame
    inertia_com: np.ndarray = None  # inertia about the CoM (kg m^2), this frame


@dataclass(frozen=True)
class Robot:
    """A chain in z-aligned link frames, plus its gravity and its tip in the last frames."""

    name: str
    links: tuple
    gravity: np.ndarray
    tip_joint: int
    tip_R: np.ndarray
    tip_p: np.ndarray

    @property
    def n(self):
        return len(self.links)


def aligning_rotation(axis):
    """A rotation ``A`` with ``A e_z = axis`` (signed permutation for coordinate axes)."""
    a = np.asarray(axis, float)
    k = int(np.argmax(np.abs(a)))
    if abs(abs(a[k]) - 1.0) < 1e-15:
        sign = float(np.sign(a[k]))
        if k == 2:
            return np.diag([1.0, sign, sign])      # Rx(0) or Rx(pi)
        # z -> +-x: (x, y, z) -> (-sign z-part..): columns are the images of e_x, e_y, e_z
        cols = {0: ([0, 0, -sign], [0, 1, 0], [sign, 0, 0]), 1: ([1, 0, 0], [0, 0, -sign], [0, sign, 0])}[k]
        return np.array(cols, float).T
    z = np.array([0.0, 0.0, 1.0])
    w = np.cross(z, a)
    s, c = np.linalg.norm(w), float(z @ a)
    K = np.array([[0, -w[2], w[1]], [w[2], 0, -w[0]], [-w[1], w[0], 0]]) / s
    return snapped(np.eye(3) + s * K + (1 - c) * K @ K)


def robot_from_chain(chain):
    """:class:`Robot` of a :class:`~symrep.models.serial_chain.SerialChain`."""
    links, previous_A = [], np.eye(3)
    aligned = []
    for joint in chain.joints:
        A = aligning_rotation(joint.axis)
        R = snapped(previous_A.T @ np.array(joint.origin_rotation) @ A)
        p = previous_A.T @ np.array(joint.origin_xyz)
        link = joint.link
        c = A.T @ np.array(link.com)
        Ic = A.T @ np.array(link.inertia) @ A
        Ic = (Ic + Ic.T) / 2      # exactly symmetric (rounding of the product is not)
        J = Ic + link.mass * (float(c @ c) * np.eye(3) - np.outer(c, c))
        friction = joint.friction
        links.append(LinkFrame(joint.name, joint.prismatic, R, p, link.mass, link.mass * c, J,
                               joint.armature, friction.coulomb, friction.coulomb_negative,
                               friction.viscous, A, c, Ic))
        aligned.append(A)
        previous_A = A
    tip = chain.tip
    A = aligned[tip.joint]
    return Robot(chain.name, tuple(links), np.array(chain.gravity, float), tip.joint,
                 snapped(A.T @ np.array(tip.origin_rotation)), A.T @ np.array(tip.origin_xyz))


def const_matvec(program, matrix, vector):
    """``matrix @ vector`` for a numeric matrix, zero and unit entries pruned."""
    return program.lets([sum((constant(matrix[r, c]) * vector[c] for c in range(3)), sp.Integer(0))
                         for r in range(3)])


class JointTrig:
    """``sin q_i`` and ``cos q_i`` of each joint, defined once in a program."""

    def __init__(self, program, q):
        self.program, self.q = program, q
        self._cache = {}

    def __call__(self, i):
        if i not in self._cache:
            self._cache[i] = (self.program.let(sp.cos(self.q[i])), self.program.let(sp.sin(self.q[i])))
        return self._cache[i]


def to_child(program, robot, trig, i, vector):
    """Vector in joint i's parent frame -> joint i's frame: ``Rz(q_i)^T R_i^T x``."""
    x = const_matvec(program, robot.links[i].R.T, vector)
    if robot.links[i].prismatic:
        return x
    c, s = trig(i)
    return program.lets([c * x[0] + s * x[1], c * x[1] - s * x[0], x[2]])


def to_parent(program, robot, trig, i, vector):
    """Vector in joint i's frame -> its parent's frame: ``R_i Rz(q_i) x``."""
    x = vector
    if not robot.links[i].prismatic:
        c, s = trig(i)
        x = program.lets([c * x[0] - s * x[1], s * x[0] + c * x[1], x[2]])
    return const_matvec(program, robot.links[i].R, x)


def origin_in_parent(program, robot, q, i):
    """Origin of joint i's frame in its parent's frame: ``p_i``, plus ``q_i R_i e_z`` when the
    joint is prismatic (the joint's own frame slides along its z axis)."""
    link = robot.links[i]
    if link.prismatic:
        return program.lets([constant(link.p[r]) + constant(link.R[r, 2]) * q[i] for r in range(3)])
    return [constant(x) for x in link.p]


def cross(program, a, b):
    """``a x b`` for 3-vectors of expressions."""
    return program.lets([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]])
