"""Rigorous interval enclosures of SymPy expressions over boxes (mpmath's outward-rounded interval
arithmetic, ``mpmath.iv``), used to check the bounds of assumptions 1-4 over a model's region.

``enclosure(expr, box)`` returns an interval guaranteed to contain ``expr(p)`` for every point p
of the box; subdividing the box (``bounds_over_box``) tightens it. Expressions outside the
supported vocabulary raise :class:`UnsupportedExpression` (the assumption is then reported as not
checked).
"""

import itertools

import mpmath
import numpy as np
import sympy as sp

iv = mpmath.iv
_FUNCTIONS = {sp.sin: iv.sin, sp.cos: iv.cos, sp.exp: iv.exp, sp.log: iv.log}


class UnsupportedExpression(ValueError):
    """The expression uses an operation the interval evaluator does not enclose."""


def enclosure(expr, box):
    """Interval (``mpmath.iv.mpf``) containing ``expr`` over ``box``.

    Parameters
    ----------
    expr : sympy.Expr
        Built from numbers, pi, E, symbols of ``box``, ``+ * /``, integer powers, square roots,
        sin, cos, exp, log, Abs.
    box : dict
        Symbol -> ``(lower, upper)``.
    """
    if expr is sp.pi:
        return iv.pi
    if expr is sp.E:
        return iv.e
    if expr.is_Rational:
        return iv.mpf(int(expr.p)) / iv.mpf(int(expr.q))
    if expr.is_Float:
        return iv.mpf(str(expr))
    if expr.is_Symbol:
        if expr not in box:
            raise UnsupportedExpression(f"symbol {expr} has no interval")
        lo, hi = box[expr]
        return iv.mpf([lo, hi])
    if isinstance(expr, sp.Add):
        return sum((enclosure(a, box) for a in expr.args[1:]), enclosure(expr.args[0], box))
    if isinstance(expr, sp.Mul):
        result = enclosure(expr.args[0], box)
        for a in expr.args[1:]:
            result = result * enclosure(a, box)
        return result
    if isinstance(expr, sp.Pow):
        base, exponent = expr.args
        inner = enclosure(base, box)
        if exponent.is_Integer:
            k = int(exponent)
            return inner**k if k >= 0 else 1 / inner**(-k)
        if exponent == sp.Rational(1, 2):
            return iv.sqrt(inner)
        raise UnsupportedExpression(f"power {expr}")
    if isinstance(expr, sp.Abs):
        inner = enclosure(expr.args[0], box)
        return abs(inner)
    for kind, fn in _FUNCTIONS.items():
        if isinstance(expr, kind):
            return fn(enclosure(expr.args[0], box))
    raise UnsupportedExpression(f"{type(expr).__name__} in {expr}")


def sub_boxes(box, splits):
    """The ``splits^d`` equal sub-boxes of ``box`` (dict symbol -> (lo, hi))."""
    symbols = list(box)
    edges = [np.linspace(box[s][0], box[s][1], splits + 1) for s in symbols]
    for index in itertools.product(range(splits), repeat=len(symbols)):
        yield {s: (float(edges[d][i]), float(edges[d][i + 1])) for d, (s, i) in enumerate(zip(symbols, index))}


def bounds_over_box(expr, box, splits):
    """Rigorous ``(lower, upper)`` of ``expr`` over ``box``, from ``splits^d`` sub-box enclosures."""
    lower, upper = np.inf, -np.inf
    for piece in sub_boxes(box, splits):
        value = enclosure(expr, piece)
        lower, upper = min(lower, float(value.a)), max(upper, float(value.b))
    return lower, upper


def sampled_extremes(expr, box, points):
    """``(min, argmin, max, argmax)`` of ``expr`` on a ``points^d`` grid (a witness, not a bound)."""
    symbols = list(box)
    fn = sp.lambdify(symbols, expr, "numpy")
    grids = np.meshgrid(*[np.linspace(box[s][0], box[s][1], points) for s in symbols], indexing="ij")
    values = np.broadcast_to(np.asarray(fn(*grids), dtype=float), grids[0].shape)
    i_min, i_max = np.unravel_index(np.argmin(values), values.shape), np.unravel_index(np.argmax(values), values.shape)
    at = lambda i: {str(s): float(g[i]) for s, g in zip(symbols, grids)}  # noqa: E731
    return float(values[i_min]), at(i_min), float(values[i_max]), at(i_max)
