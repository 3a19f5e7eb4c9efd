"""Loop closure and closed-form inverse kinematics of one leg, per leg type, derived generically.

Each leg joins the base point A to the platform point C; ``d = C - A`` (base frame) is what the
pose determines. Derived once per type on symbols, then instantiated per leg:

* prismatic UPS / SPS: closure ``f = d.d - l^2 = 0``; IK ``l = sqrt(d.d)``; stroke conditions.
* rotary RSS, in the motor frame (u0, v0 = k x u0, k) where ``d = a u0 + b v0 + h k``: the crank
  tip is ``B = A + r (cos theta u0 + sin theta v0)`` and the closure ``f = |d - (B - A)|^2 - s^2``
  is ``a^2 + b^2 + h^2 + r^2 - s^2 - 2 r (a cos theta + b sin theta)``, i.e.
  ``a cos theta + b sin theta = c`` with ``c = (a^2 + b^2 + h^2 + r^2 - s^2) / (2 r)``. Its
  solutions are ``theta = atan2(b, a) + sigma acos(c / sqrt(a^2 + b^2))``, sigma = branch = +-1,
  written as one atan2 ``theta = atan2(b c + sigma a w, a c - sigma b w)``, ``w = sqrt(a^2 + b^2 -
  c^2)`` (both arguments are rho^2 times cos/sin of theta, rho^2 = a^2 + b^2 > 0). Reachable iff
  ``a^2 + b^2 >= c^2``; equality is the leg singularity (crank and rod aligned).

The derivation uses SymPy's ``solve`` on the closure (not the formula above typed in): the
closure is linear in (cos theta, sin theta) once the circle relation is added, and the two
solutions are sorted by the sign of their ``w`` term (the branch).
"""

from dataclasses import dataclass
from functools import lru_cache

import sympy as sp


@dataclass(frozen=True)
class LegCondition:
    """``expr >= 0`` (``> 0`` when strict) must hold for the leg's IK to exist; ``status`` is the C
    status when it fails; ``message`` names the condition (the leg's name is prefixed on use)."""

    expr: sp.Expr
    status: str
    strict: bool
    message: str


@dataclass(frozen=True)
class PrismaticLegKinematics:
    """Generic UPS/SPS leg: ``d`` symbols, actuated length ``l``, stroke symbols."""

    d: sp.Matrix
    l: sp.Symbol
    closure: sp.Expr
    ik: sp.Expr
    l_min: sp.Symbol
    l_max: sp.Symbol
    conditions: tuple


@dataclass(frozen=True)
class RotaryLegKinematics:
    """Generic RSS leg in its motor frame: coordinates (a, b, h) of d, crank r, rod s, angle theta."""

    a: sp.Symbol
    b: sp.Symbol
    h: sp.Symbol
    r: sp.Symbol
    s: sp.Symbol
    theta: sp.Symbol
    branch: int
    closure: sp.Expr
    c: sp.Expr                 # right side of a cos theta + b sin theta = c
    cos_theta: sp.Expr         # rho^2 cos theta on the branch (numerator, denominator rho^2 > 0)
    sin_theta: sp.Expr         # rho^2 sin theta
    conditions: tuple

    def ik(self, center=0):
        """theta on this branch, reported in (center - pi, center + pi] (a single atan2)."""
        return centered_atan2(self.sin_theta, self.cos_theta, center)


def centered_atan2(y, x, center):
    """The angle of (x, y) in (center - pi, center + pi]; ``center = 0`` is plain atan2."""
    if center == 0:
        return sp.atan2(y, x)
    c, s = sp.cos(center), sp.sin(center)
    return center + sp.atan2(y * c - x * s, x * c + y * s)


@lru_cache(maxsize=None)
def prismatic_leg():
    """The generic UPS/SPS leg (the spherical/universal distinction does not enter the kinematics)."""
    d = sp.Matrix(sp.symbols("d_x d_y d_z", real=True))
    l, l_min, l_max = sp.symbols("l l_min l_max", positive=True)
    closure = d.dot(d) - l**2
    solutions = [e for e in sp.solve(sp.Eq(closure, 0), l) if e.could_extract_minus_sign() is False]
    if len(solutions) != 1:
        raise RuntimeError(f"expected one positive length, got {solutions}")
    conditions = (
        LegCondition(d.dot(d) - l_min**2, "SYMREP_ERR_DOMAIN", False, "length >= l_min (stroke)"),
        LegCondition(l_max**2 - d.dot(d), "SYMREP_ERR_DOMAIN", False, "length <= l_max (stroke)"),
    )
    return PrismaticLegKinematics(d, l, closure, solutions[0], l_min, l_max, conditions)


@lru_cache(maxsize=None)
def rotary_leg(branch):
    """The generic RSS leg on ``branch`` (+1 or -1: the sign of the acos term / of ``w``)."""
    if branch not in (1, -1):
        raise ValueError(f"branch must be 1 or -1, got {branch!r}")
    a, b, h = sp.symbols("a b h", real=True)
    r, s = sp.symbols("r s", positive=True)
    theta = sp.Symbol("theta", real=True)
    crank = sp.Matrix([r * sp.cos(theta), r * sp.sin(theta), 0])
    rod = sp.Matrix([a, b, h]) - crank
    closure = sp.expand(rod.dot(rod) - s**2)
    # Linear in (cos theta, sin theta) = (C, S); with C^2 + S^2 = 1 SymPy returns two solutions.
    C, S = sp.symbols("C S", real=True)
    linear = closure.subs({sp.cos(theta): C, sp.sin(theta): S})
    solutions = sp.solve([linear, C**2 + S**2 - 1], [C, S], dict=True)
    rho2 = a**2 + b**2
    c = (a**2 + b**2 + h**2 + r**2 - s**2) / (2 * r)
    disc = sp.expand(4 * r**2 * rho2 - (2 * r * c) ** 2)     # 4 r^2 (a^2 + b^2 - c^2)
    W = sp.Symbol("W", nonnegative=True)                       # sqrt(disc) = 2 r w
    chosen = []
    for sol in solutions:
        radicals = {p for p in sp.preorder_traversal(sol[S]) if isinstance(p, sp.Pow) and p.exp == sp.S.Half}
        if len(radicals) != 1:
            raise RuntimeError(f"expected one square root in {sol[S]}")
        root = radicals.pop()
        if sp.expand(root.base - disc) != 0:
            raise RuntimeError(f"radicand {root.base} is not 4 r^2 (a^2 + b^2 - c^2)")
        cos_n, sin_n = (sp.factor(sp.cancel(sp.expand(sol[X].xreplace({root: W}) * rho2))) for X in (C, S))
        # rho^2 sin theta = b c + sigma a w: sigma is the sign of the W coefficient over a.
        sigma = sp.sign(sp.cancel(sp.Poly(sp.expand(sin_n), W).coeff_monomial(W) / a))
        if sigma == branch:
            chosen.append((cos_n.xreplace({W: sp.sqrt(disc)}), sin_n.xreplace({W: sp.sqrt(disc)})))
    if len(chosen) != 1:
        raise RuntimeError(f"branch {branch}: expected exactly one solution, got {len(chosen)} of {solutions}")
    cos_n, sin_n = chosen[0]
    conditions = (
        LegCondition(disc, "SYMREP_ERR_DOMAIN", False,
                     "a^2 + b^2 >= c^2 (a cos theta + b sin theta = c solvable: the rod reaches the crank circle)"),
        LegCondition(disc, "SYMREP_ERR_SINGULAR", True,
                     "a^2 + b^2 > c^2 (else leg singularity: crank and rod aligned)"),
    )
    return RotaryLegKinematics(a, b, h, r, s, theta, branch, closure, c, cos_n, sin_n, conditions)
