"""Assumptions 1-4 and the gain conditions of Seo & Lee's Theorem 1, checked for one model.

Each check says *how* it was decided:

* ``exact``: a symbolic identity or exact rational arithmetic (periodicity of x_d, Hurwitz kbar,
  whether g depends on x^(n-1)).
* ``interval``: rigorous enclosure by outward-rounded interval arithmetic (``mpmath.iv``) over a
  subdivision of the model's region (or of [0, T]); a bound verified this way holds everywhere on
  the region.
* ``sampled``: a grid evaluation; used only to exhibit a *witness* of a violation (or to show how
  tight a verified bound is), never to verify a bound.

Status: ``verified`` (the stated constant is a valid bound), ``violated`` (a witness point breaks
it), ``inconclusive`` (the enclosure is too loose and no witness was found), ``not checked``
(outside what can be checked, with the reason). The paper states (2)-(3) for all x in R^n; symrep
checks them on the model's region and the simulation reports whether the state stayed in it.
"""

from dataclasses import asdict, dataclass

import numpy as np
import sympy as sp
from sympy.calculus.util import function_range

from symrep.algebra.interval import (UnsupportedExpression, bounds_over_box,
                                                          sampled_extremes)
from symrep.control.nonlinear_repetitive.law import exact
from symrep.proofs.exact import zero_residual
from symrep.control.nonlinear_repetitive.law import reference_input

SPLITS = {1: 4000, 2: 64, 3: 16}     # interval sub-boxes per axis, by dimension
SAMPLES = {1: 20001, 2: 401, 3: 61}  # witness grid points per axis, by dimension


@dataclass(frozen=True)
class AssumptionCheck:
    """One line of the report."""

    name: str
    assumption: str
    claim: str
    method: str
    status: str
    value: object = None
    detail: str = ""

    def as_json(self):
        """Plain dict (JSON-serialisable)."""
        return asdict(self)


def _box(model):
    return {s: (lo, hi) for s, lo, hi in zip(model.state, model.region_lower, model.region_upper)}


def bound_check(name, assumption, claim, expr, box, bound, sense="upper"):
    """``sup expr <= bound`` (``sense="upper"``) or ``inf expr >= bound`` (``"lower"``) over ``box``:
    verified by the interval enclosure, violated by a sampled witness, else inconclusive."""
    dim = len(box)
    extreme = exact_extreme(expr, box, sense)
    if extreme is not None:
        holds = bool(extreme <= exact(bound)) if sense == "upper" else bool(extreme >= exact(bound))
        return AssumptionCheck(name, assumption, claim, "exact (critical points, sympy function_range)",
                               "verified" if holds else "violated", float(extreme),
                               f"{'sup' if sense == 'upper' else 'inf'} = {sp.sstr(extreme)} "
                               f"= {float(extreme):.6g}; stated {bound:g}")
    try:
        lower, upper = bounds_over_box(expr, box, SPLITS[dim])
    except UnsupportedExpression as exc:
        return AssumptionCheck(name, assumption, claim, "not checked", "not checked", None,
                               f"interval arithmetic does not support {exc}")
    sampled_min, at_min, sampled_max, at_max = sampled_extremes(expr, box, SAMPLES[dim])
    if sense == "upper":
        enclosed, sampled, where = upper, sampled_max, at_max
        ok, broken = upper <= bound, sampled_max > bound
    else:
        enclosed, sampled, where = lower, sampled_min, at_min
        ok, broken = lower >= bound, sampled_min < bound
    word = "sup <=" if sense == "upper" else "inf >="
    shown = (f"interval {word} {enclosed:.6g}; sampled {'max' if sense == 'upper' else 'min'} "
             f"{sampled:.6g} at {where}; stated {bound:g}")
    if ok:
        return AssumptionCheck(name, assumption, claim, f"interval ({SPLITS[dim]}^{dim} sub-boxes)",
                               "verified", enclosed, shown)
    if broken:
        return AssumptionCheck(name, assumption, claim, f"sampled witness ({SAMPLES[dim]}^{dim} grid)",
                               "violated", sampled, shown)
    return AssumptionCheck(name, assumption, claim, "interval + sampled", "inconclusive", enclosed, shown)


def exact_extreme(expr, box, sense):
    """Exact sup (``"upper"``) or inf of a one-variable, Abs-free ``expr`` over its interval of
    ``box`` (critical points and end points); None when that does not apply or SymPy cannot."""
    free = expr.free_symbols
    if len(free) > 1 or expr.has(sp.Abs, sp.sign, sp.Piecewise):
        return None
    if not free:
        return expr
    (symbol,) = free
    lo, hi = box[symbol]
    try:
        extent = function_range(expr, symbol, sp.Interval(exact(lo), exact(hi)))
    except (NotImplementedError, ValueError, TypeError):
        return None
    if not isinstance(extent, sp.Interval):
        return None
    value = extent.sup if sense == "upper" else extent.inf
    return value if value.is_number and value.is_finite else None


def lipschitz_check(name, symbol, expr, state, box, bound):
    """Assumption 1 (2): ``sup ||grad expr|| <= bound`` on the (convex) region. Exact when a single
    partial derivative is non-zero and depends on one variable; else :func:`bound_check`."""
    claim = f"|{symbol}(x1) - {symbol}(x2)| <= l_{symbol} |x1 - x2|, l_{symbol} = {bound:g}"
    partials = [d for d in (sp.diff(expr, s) for s in state) if d != 0]
    if not partials:
        return AssumptionCheck(name, "1 (2)", claim, "exact (constant)", "verified", 0.0, "gradient 0")
    if len(partials) == 1:
        top, bottom = (exact_extreme(partials[0], box, sense) for sense in ("upper", "lower"))
        if top is not None and bottom is not None:
            sup = sp.Max(top, -bottom)
            return AssumptionCheck(name, "1 (2)", claim, "exact (critical points, sympy function_range)",
                                   "verified" if bool(sup <= exact(bound)) else "violated", float(sup),
                                   f"sup |d{symbol}/dx| = {sp.sstr(sup)}; stated {bound:g}")
    return bound_check(name, "1 (2)", claim, gradient_norm(expr, state), box, bound)


def gradient_norm(expr, state):
    """``||grad expr||_2`` (a Lipschitz constant on a convex region is its supremum)."""
    partials = [sp.diff(expr, s) for s in state]
    nonzero = [d for d in partials if d != 0]
    if len(nonzero) == 1:
        return sp.Abs(nonzero[0])
    return sp.sqrt(sum(d**2 for d in partials))


def time_derivative_of_g(model):
    """``dg/dt = sum_i dg/dx_i x_(i+1)`` when g does not depend on x_n (else None: x^(n) enters)."""
    if sp.diff(model.g, model.state[-1]) != 0:
        return None
    return sum(sp.diff(model.g, model.state[i]) * model.state[i + 1] for i in range(model.n - 1))


def hurwitz(kbar):
    """Exact Hurwitz test of ``s^(n-1) + k_{n-2} s^(n-2) + ... + k_0`` (Hurwitz determinants)."""
    coefficients = [sp.Integer(1)] + [exact(k) for k in kbar]   # a0 s^m + a1 s^(m-1) + ... + am
    m = len(coefficients) - 1
    a = lambda i: coefficients[i] if 0 <= i <= m else 0  # noqa: E731
    H = sp.Matrix(m, m, lambda r, c: a(2 * c - r + 1))
    minors = [H[:k, :k].det() for k in range(1, m + 1)]
    return all(d > 0 for d in minors), minors


def check_assumptions(model):
    """The report for one model: list of :class:`AssumptionCheck`."""
    c, box, state, t = model.constants, _box(model), model.state, model.t
    period = exact(model.period)
    time_box = {t: (0.0, float(model.period))}
    checks = [
        lipschitz_check("lipschitz_f", "f", model.f, state, box, c["l_f"]),
        lipschitz_check("lipschitz_g", "g", model.g, state, box, c["l_g"]),
        bound_check("g_lower", "2 (3)", f"g(x) >= g_l = {c['g_l']:g}", model.g, box, c["g_l"], sense="lower"),
        bound_check("g_upper", "2 (3)", f"g(x) <= g_u = {c['g_u']:g}", model.g, box, c["g_u"]),
    ]
    gdot = time_derivative_of_g(model)
    if gdot is None:
        checks.append(AssumptionCheck("g_dot_bound", "2 (3)", f"|dg/dt| <= alpha = {c['alpha']:g}",
                                      "not checked", "not checked", None,
                                      "g depends on x^(n-1), so dg/dt involves x^(n), unbounded on the region"))
    else:
        checks.append(bound_check("g_dot_bound", "2 (3)", f"|dg/dt| <= alpha = {c['alpha']:g} "
                                        "(the printed |g| <= alpha_g bounds g-dot: (9) needs it)",
                                        sp.Abs(gdot), box, c["alpha"]))
    periodic = zero_residual(model.x_d.subs(t, t + period) - model.x_d)
    checks.append(AssumptionCheck("xd_periodic", "3", f"x_d(t + T) = x_d(t), T = {model.period:g}",
                                  "exact (symbolic identity)", "verified" if periodic.holds else "violated",
                                  None, f"residual {periodic.residual}"))
    derivatives = model.reference_derivatives(model.n)
    for i, s in enumerate(state):
        checks.append(reference_in_region(model, i, s, derivatives[i], time_box))
    checks.append(bound_check("ud_bound", "4 (4)", f"|u_d(t)| <= ubar_d = {c['ubar_d']:g} on [0, T], "
                                    "u_d = g(x_d) x_d^(n) + f(x_d)", sp.Abs(reference_input(model)),
                                    time_box, c["ubar_d"]))
    checks.append(gain_condition(model, time_box, derivatives[-1]))
    stable, minors = hurwitz(model.kbar)
    checks.append(AssumptionCheck("kbar_hurwitz", "(5), (20)", "s^(n-1) + kbar s^... Hurwitz (e -> 0 from z -> 0)",
                                  "exact (Hurwitz determinants)", "verified" if stable else "violated",
                                  None, f"determinants {[str(d) for d in minors]}"))
    checks.append(hybrid_condition(model))
    checks.append(radius_note(model))
    return checks


def hybrid_condition(model):
    """``eps^2 >= 1/(4 k_a k_s)``: V does not increase in the robust branch (obligation
    ``hybrid_robust_branch``), so the two branches' Lyapunov arguments combine."""
    c = {k: exact(v) for k, v in model.constants.items()}
    value = c["eps"]**2 * c["k_a"] * c["k_s"]
    holds = bool(value >= sp.Rational(1, 4))
    return AssumptionCheck("eps_hybrid", "mode switch", "eps^2 k_a k_s >= 1/4 (V non-increasing across modes)",
                           "exact (rational arithmetic)", "verified" if holds else "violated", float(value),
                           f"eps^2 k_a k_s = {value}")


def reference_in_region(model, i, symbol, derivative, time_box):
    """``lower_i <= x_d^(i)(t) <= upper_i`` on [0, T]: both sides, the worse verdict reported."""
    lo, hi = model.region_lower[i], model.region_upper[i]
    claim = f"{lo:g} <= x_d^({i}) <= {hi:g} on [0, T]"
    upper = bound_check(f"xd_in_region_{symbol}", "region", claim, derivative, time_box, hi)
    lower = bound_check(f"xd_in_region_{symbol}", "region", claim, derivative, time_box, lo, sense="lower")
    worse = upper if upper.status != "verified" else lower
    methods = upper.method if upper.method == lower.method else f"{upper.method}; {lower.method}"
    return AssumptionCheck(worse.name, worse.assumption, claim, methods, worse.status, worse.value,
                           f"upper: {upper.detail}; lower: {lower.detail}")


def gain_condition(model, time_box, xdn):
    """``k_l >= g_u ||kbar|| + l_g sup|x_d^(n)| + l_f`` (7) (printed ``l_i``)."""
    c = model.constants
    kbar_norm = float(np.linalg.norm(model.kbar))
    _, sup_xdn = bounds_over_box(sp.Abs(xdn), time_box, SPLITS[1])
    required = c["g_u"] * kbar_norm + c["l_g"] * sup_xdn + c["l_f"]
    _, _, sampled, _ = sampled_extremes(sp.Abs(xdn), time_box, SAMPLES[1])
    required_sampled = c["g_u"] * kbar_norm + c["l_g"] * sampled + c["l_f"]
    if c["k_l"] >= required:
        status, method = "verified", "interval (sup |x_d^(n)| enclosed)"
    elif c["k_l"] < required_sampled:
        status, method = "violated", "sampled witness of |x_d^(n)|"
    else:
        status, method = "inconclusive", "interval + sampled"
    return AssumptionCheck("gain_k_l", "(7)", f"k_l = {c['k_l']:g} >= g_u ||kbar|| + l_g |x_d^(n)| + l_f",
                           method, status, required,
                           f"required <= {required:.6g} (interval), >= {required_sampled:.6g} (sampled)")


def radius_note(model):
    """R_z radius (corrected, rate eta = k_a/(2 g_u)) against eps: informative, not an assumption."""
    c = model.constants
    eta = c["k_a"] / (2 * c["g_u"])
    radius = float(np.sqrt(1 / (2 * c["g_l"] * c["k_s"] * eta)))
    return AssumptionCheck("Rz_radius", "Theorem 1", f"R_z radius sqrt(1/(2 g_l k_s eta)) = {radius:.4g}, "
                           f"eta = {eta:g}/s; eps = {c['eps']:g}", "exact (formula)", "note", radius,
                           "learning starts once |z| < eps; eps >= radius lets the robust branch bring z "
                           "into the learning zone" if c["eps"] >= radius else
                           "eps < radius: the robust branch alone may not bring |z| below eps")


def satisfied(checks):
    """True when every check with a verdict is ``verified`` (notes and not-checked items aside)."""
    return all(ch.status in ("verified", "note", "not checked") for ch in checks) and \
        not any(ch.status in ("violated", "inconclusive") for ch in checks)
