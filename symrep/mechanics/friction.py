"""Joint friction torque: Coulomb plus viscous, ``tau_f = F_c sign(v) + F_v v`` (Kim, Kim & Ahn's F)."""

import sympy as sp


def friction_torque(v, coefficients):
    """Vector of friction torques for velocities ``v`` and ``[(coulomb, viscous)]`` per joint."""
    return sp.Matrix([fc * sp.sign(vi) + fv * vi for vi, (fc, fv) in zip(v, coefficients)])
