"""A robot with exact rational constants, for checks in exact arithmetic.

Every float of the z-aligned robot becomes the rational it exactly is, and the derived constants
(first moments, inertias about the joint origin) are recomputed in rationals, so that two
algorithms on the same exact robot must agree exactly. Placement rotations that are not exactly
orthogonal as binary floats (any angle other than a multiple of pi/2) are replaced by the exactly
orthogonal rational rotation of their Cayley parameters ``K = (R - I)(R + I)^-1`` rounded to
rationals: a robot within ~1e-15 of the file's, on which the identities of the algorithms hold
exactly. :func:`exact_robot` reports which rotations were replaced.
"""

from dataclasses import replace

import sympy as sp


def _rational(value):
    return sp.Rational(float(value))


def _matrix(array):
    return sp.Matrix(3, 3, [_rational(x) for x in array.ravel()])


def rational_rotation(R):
    """``(rotation, replaced)``: the exact rational R if orthogonal, else its Cayley rounding."""
    exact = _matrix(R)
    if exact.T * exact == sp.eye(3):
        return exact, False
    I = sp.eye(3)
    K = (exact - I) * (exact + I).inv()
    K = ((K - K.T) / 2).applyfunc(lambda x: sp.nsimplify(sp.Float(x, 20), rational=True, tolerance=1e-18))
    cayley = (I + K) * (I - K).inv()
    assert cayley.T * cayley == I
    return cayley, True


def exact_robot(robot):
    """``(exact robot, [names of joints whose placement rotation was replaced])``."""
    links, replaced = [], []
    for link in robot.links:
        R, changed = rational_rotation(link.R)
        if changed:
            replaced.append(link.name)
        m = _rational(link.mass)
        c = sp.Matrix([_rational(x) for x in link.com])
        Ic = _matrix(link.inertia_com)
        Ic = (Ic + Ic.T) / 2
        J = Ic + m * ((c.T * c)[0] * sp.eye(3) - c * c.T)
        links.append(replace(link, R=R, p=sp.Matrix([_rational(x) for x in link.p]), mass=m,
                             first_moment=m * c, inertia_origin=J, com=c, inertia_com=Ic,
                             armature=_rational(link.armature), coulomb_positive=_rational(link.coulomb_positive),
                             coulomb_negative=_rational(link.coulomb_negative), viscous=_rational(link.viscous)))
    tip_R, _ = rational_rotation(robot.tip_R)    # the tip enters kinematics only, not the dynamics checks
    exact = replace(robot, links=tuple(links), gravity=sp.Matrix([_rational(g) for g in robot.gravity]),
                    tip_R=tip_R, tip_p=sp.Matrix([_rational(x) for x in robot.tip_p]))
    return exact, replaced
