"""Symbolic loop closure of the motion simulator, eqs. (1)-(5).

Everything is a SymPy expression with the geometry as symbols (a
:class:`~symrep.mechanics.parameters.ParameterTable`), so derivations and proofs hold for any leg
layout; numbers enter only at emission.
"""

from dataclasses import dataclass
from functools import lru_cache

import sympy as sp

from symrep.kinematics.closure_jacobians import ClosureJacobians
from symrep.mechanics.parameters import ParameterTable
from symrep.mechanics.rotations import rotation_x, rotation_y, axis_angle

E_X, E_Y = sp.Matrix([1, 0, 0]), sp.Matrix([0, 1, 0])


def platform_rotation(roll, pitch):
    """alpha_R_beta = R(psi, x) R(phi, y), eq. (1): roll psi about x, pitch phi about y (fixed axes)."""
    return rotation_x(roll) * rotation_y(pitch)


def printed_rotation(roll, pitch):
    """The matrix (1) as printed in the paper (for the obligation that (1) is this product)."""
    cs, ss, cp, sp_ = sp.cos(roll), sp.sin(roll), sp.cos(pitch), sp.sin(pitch)
    return sp.Matrix([[cp, 0, sp_], [ss * sp_, cs, -ss * cp], [-cs * sp_, ss, cs * cp]])


def crank_direction(theta1):
    """Unit vector A_iB_i / m: angle theta_1i from x_i towards z_i about the motor axis y_i (Fig. 3)."""
    return axis_angle((0, -1, 0), theta1) * E_X


def leg_vector(m, n, theta1, theta2, theta3):
    """A_iB_i + B_iC_i in the joint angles of Fig. 3, the left side of (4).

    The rod B_iC_i makes angle theta_3i with y_i; its projection on the x_i z_i plane makes angle
    theta_2i with the extension of A_iB_i, i.e. azimuth theta_1i + theta_2i.
    """
    rod = axis_angle((0, -1, 0), theta1 + theta2) * axis_angle((0, 0, -1), theta3) * E_Y
    return m * crank_direction(theta1) + n * rod


def printed_leg_vector(m, n, theta1, theta2, theta3):
    """The left side of (4) as printed."""
    c, s = sp.cos, sp.sin
    return sp.Matrix([m * c(theta1) + n * s(theta3) * c(theta1 + theta2), n * c(theta3),
                      m * s(theta1) + n * s(theta3) * s(theta1 + theta2)])


@dataclass
class SymbolicLeg:
    """One leg with symbolic geometry: ``c`` (beta), ``a`` (alpha), its crank angle and branch."""

    index: int
    c: sp.Matrix
    a: sp.Matrix
    branch: int
    theta1: sp.Symbol
    p: sp.Matrix           # p_i = R c_i - a_i, eq. (5)
    closure: sp.Expr       # f_i = |p_i - m u(theta_1i)|^2 - n^2 = 0: rod length, from (3)


@dataclass
class SymbolicMotionSimulator(ClosureJacobians):
    """Pose (psi, phi), actuated angles (theta_11, theta_12), geometry symbols and loop closure."""

    name: str
    pose: sp.Matrix         # (psi, phi) = (roll, pitch)
    q: sp.Matrix            # (theta_11, theta_12), the motor angles
    m: sp.Symbol
    n: sp.Symbol
    R: sp.Matrix
    legs: list
    parameters: ParameterTable


def pose_symbols():
    """(psi, phi): roll about x and pitch about y, radians."""
    return sp.Matrix(sp.symbols("psi phi", real=True))


def actuated_symbols():
    """(theta_11, theta_12): motor angles, radians."""
    return sp.Matrix(sp.symbols("theta11 theta12", real=True))


@lru_cache(maxsize=None)
def symbolic_motion_simulator(model):
    """The symbolic loop closure of a :class:`~symrep.models.motion_simulator.MotionSimulator`."""
    params = ParameterTable()
    pose, q = pose_symbols(), actuated_symbols()
    m, n = params.symbol("m", model.m), params.symbol("n", model.n)
    R = platform_rotation(pose[0], pose[1])
    legs = []
    for i, leg in enumerate(model.legs, start=1):
        c = sp.Matrix([_signed(params, f"c_{i}{axis}", x) for axis, x in zip("uvw", leg.c)])
        a = sp.Matrix([_signed(params, f"a_{i}{axis}", x) for axis, x in zip("xyz", leg.a)])
        p = R * c - a
        rod = p - m * crank_direction(q[i - 1])
        legs.append(SymbolicLeg(i, c, a, leg.branch, q[i - 1], p, rod.dot(rod) - n**2))
    return SymbolicMotionSimulator(model.name, pose, q, m, n, R, legs, params)


def _signed(params, name, value):
    # Geometry coordinates may have either sign; ParameterTable records it as an assumption.
    return params.symbol(name, value)
