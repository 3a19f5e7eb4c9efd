"""Outward-rounded interval evaluation of SymPy expressions over many boxes at once (NumPy arrays).

:class:`IntervalArrays` compiles expressions (common subexpressions shared) into a tape of
interval operations on arrays of lower and upper bounds, one entry per box: the natural interval
extension, vectorised, so that a bisection can test hundreds of boxes per Python-level operation
(:mod:`symrep.proofs.interval_box`). ``mpmath.iv`` (:mod:`symrep.algebra.interval`) evaluates one
box per call and is kept for the small enclosures elsewhere.

Soundness (every result contains the exact value of the expression at every point of the box):

* ``+ - *`` and ``1/x`` on doubles are correctly rounded to nearest (IEEE 754), so the exact
  result lies within half an ulp of the computed one; each computed bound is then moved one ulp
  outwards (``np.nextafter``), which contains it. Products take the min/max of the four endpoint
  products, each rounded outwards. A reciprocal of an interval containing 0 is (-inf, inf).
* Integer powers are repeated products (even powers of ``|x|``, so ``x^2 >= 0``).
* Constants: a Rational or a Float enters as the double nearest its exact (binary) value, widened
  by one ulp each way unless that double equals it exactly.
* ``sin``, ``cos``: the function at both endpoints, plus the extreme value +-1 when an extremum
  ``pi/2 + k pi`` (sin) or ``k pi`` (cos) lies in the interval (tested with a margin of 1e-9 rad
  towards including it, far above the rounding of ``k 2 pi`` for arguments below 1e3; larger
  arguments or intervals wider than 2 pi give [-1, 1]). The endpoint values come from NumPy's
  sin/cos (glibc or its SIMD kernels, accurate to a few ulp); they are widened by 2^-45 ~ 2.8e-14
  absolute, more than 100 ulp of a value of magnitude <= 1, and clipped to [-1, 1].
* An operation that produces NaN (e.g. inf - inf after an unbounded reciprocal) marks the box's
  result as undefined: callers treat a non-finite bound as "not certified".
"""

from fractions import Fraction

import numpy as np
import sympy as sp

_TRIG_MARGIN = 2.0**-45
_EXTREMUM_SLACK = 1e-9
_LARGE = 1e3


def _down(x):
    return np.nextafter(x, -np.inf)


def _up(x):
    return np.nextafter(x, np.inf)


def add(a, b):
    """[a] + [b], rounded outwards."""
    return _down(a[0] + b[0]), _up(a[1] + b[1])


def mul(a, b):
    """[a] * [b], rounded outwards (min and max of the four endpoint products)."""
    p = (a[0] * b[0], a[0] * b[1], a[1] * b[0], a[1] * b[1])
    lo = np.minimum(np.minimum(p[0], p[1]), np.minimum(p[2], p[3]))
    hi = np.maximum(np.maximum(p[0], p[1]), np.maximum(p[2], p[3]))
    return _down(lo), _up(hi)


def reciprocal(a):
    """1 / [a], rounded outwards; (-inf, inf) when [a] contains 0."""
    with np.errstate(divide="ignore", invalid="ignore"):
        lo, hi = _down(1.0 / a[1]), _up(1.0 / a[0])
    zero = (a[0] <= 0) & (a[1] >= 0)
    return np.where(zero, -np.inf, lo), np.where(zero, np.inf, hi)


def _magnitude(a):
    """[|x| : x in [a]] (exact: no rounding)."""
    lo = np.where((a[0] <= 0) & (a[1] >= 0), 0.0, np.minimum(np.abs(a[0]), np.abs(a[1])))
    return lo, np.maximum(np.abs(a[0]), np.abs(a[1]))


def power(a, k):
    """[a]^k for an integer k (repeated outward products; an even power of |[a]|)."""
    if k == 0:
        return np.ones_like(a[0]), np.ones_like(a[1])
    base = _magnitude(a) if k % 2 == 0 else a
    result = base
    for _ in range(abs(k) - 1):
        result = mul(result, base)
    return reciprocal(result) if k < 0 else result


def _contains_point(a, offset):
    """Whether some ``offset + 2 pi k`` lies in [a] (erring towards yes by 1e-9 rad)."""
    k = np.ceil((a[0] - offset) / (2 * np.pi) - _EXTREMUM_SLACK)
    return offset + 2 * np.pi * k <= a[1] + _EXTREMUM_SLACK


def _trig(a, fn, top, bottom):
    v0, v1 = fn(a[0]), fn(a[1])
    lo, hi = np.minimum(v0, v1) - _TRIG_MARGIN, np.maximum(v0, v1) + _TRIG_MARGIN
    whole = (a[1] - a[0] >= 2 * np.pi) | (np.abs(a[0]) > _LARGE) | (np.abs(a[1]) > _LARGE) | np.isnan(v0 + v1)
    hi = np.where(whole | _contains_point(a, top), 1.0, np.minimum(hi, 1.0))
    lo = np.where(whole | _contains_point(a, bottom), -1.0, np.maximum(lo, -1.0))
    return lo, hi


def sin(a):
    """sin [a] (maxima at pi/2 + 2 pi k, minima at -pi/2 + 2 pi k)."""
    return _trig(a, np.sin, np.pi / 2, -np.pi / 2)


def cos(a):
    """cos [a] (maxima at 2 pi k, minima at pi + 2 pi k)."""
    return _trig(a, np.cos, 0.0, np.pi)


def constant(value):
    """The tightest double interval around an exact SymPy number (Rational or Float)."""
    exact = Fraction(int(sp.Rational(value).p), int(sp.Rational(value).q))
    nearest = float(exact)
    if Fraction(nearest) == exact:
        return nearest, nearest
    return float(_down(nearest)), float(_up(nearest))


class IntervalArrays:
    """Interval enclosures of ``expressions`` in ``symbols`` over arrays of boxes.

    Calling it with ``lo, hi`` (arrays of shape (n_symbols, n_boxes)) returns ``(lo, hi)`` of
    shape (n_expressions, n_boxes). Vocabulary: numbers, the symbols, ``+``, ``*``, integer
    powers, ``sin``, ``cos``; anything else raises ``ValueError`` at compile time.
    """

    def __init__(self, symbols, expressions):
        self._symbols = list(symbols)
        replacements, reduced = sp.cse(list(expressions), symbols=sp.numbered_symbols("_interval_cse"))
        self._tape, self._slots = [], {s: i for i, s in enumerate(self._symbols)}
        self._constants = {}
        for name, expr in replacements:
            self._slots[name] = self._compile(expr)
        self._outputs = [self._compile(e) for e in reduced]

    def _emit(self, op, *args):
        self._tape.append((op, args))
        return len(self._symbols) + len(self._tape) - 1

    def _compile(self, expr):
        if expr in self._slots:
            return self._slots[expr]
        if expr.is_Symbol:
            raise ValueError(f"symbol {expr} has no interval")
        if expr.is_Number:
            if expr not in self._constants:
                self._constants[expr] = self._emit("const", constant(expr))
            return self._constants[expr]
        if isinstance(expr, (sp.Add, sp.Mul)):
            slots = [self._compile(a) for a in expr.args]
            result = slots[0]
            for s in slots[1:]:
                result = self._emit("add" if isinstance(expr, sp.Add) else "mul", result, s)
        elif isinstance(expr, sp.Pow) and expr.exp.is_Integer:
            result = self._emit("pow", self._compile(expr.base), int(expr.exp))
        elif isinstance(expr, (sp.sin, sp.cos)):
            result = self._emit(type(expr).__name__, self._compile(expr.args[0]))
        else:
            raise ValueError(f"no interval extension for {type(expr).__name__} in {expr}")
        self._slots[expr] = result
        return result

    def __call__(self, lo, hi):
        lo, hi = np.asarray(lo, dtype=float), np.asarray(hi, dtype=float)
        shape = lo.shape[1:]
        values = [(lo[i], hi[i]) for i in range(len(self._symbols))]
        with np.errstate(invalid="ignore", over="ignore"):   # NaN / inf bounds: "undefined", see above
            self._run(values, shape)
        out_lo = np.array([np.broadcast_to(values[k][0], shape) for k in self._outputs])
        out_hi = np.array([np.broadcast_to(values[k][1], shape) for k in self._outputs])
        return out_lo, out_hi

    def _run(self, values, shape):
        for op, args in self._tape:
            if op == "const":
                values.append((np.full(shape, args[0][0]), np.full(shape, args[0][1])))
            elif op == "add":
                values.append(add(values[args[0]], values[args[1]]))
            elif op == "mul":
                values.append(mul(values[args[0]], values[args[1]]))
            elif op == "pow":
                values.append(power(values[args[0]], args[1]))
            else:
                values.append((sin if op == "sin" else cos)(values[args[0]]))


def offsets(lo, hi, center):
    """[lo - center, hi - center], rounded outwards."""
    return _down(lo - center), _up(hi - center)


class CentredForm:
    """The natural extension of ``expressions`` intersected with the mean-value form
    ``f(c) + sum_j [df/dz_j](box) (z_j - c_j)`` (valid for any centre c in the box: the segment
    from c to z stays in the box), second order in the box width instead of first.

    ``self(lo, hi, center)`` returns ``(lo, hi)`` like :class:`IntervalArrays`; ``gradient(lo,
    hi)`` the enclosures of ``df_i/dz_j`` (shape (n_expressions, n_symbols, n_boxes)) and
    ``at(center)`` the (point, outward-rounded) values ``f(c)``.
    """

    def __init__(self, symbols, expressions):
        symbols, expressions = list(symbols), list(expressions)
        self._n, self._m = len(symbols), len(expressions)
        self._natural = IntervalArrays(symbols, expressions)
        self._pairs = [(i, j) for i, e in enumerate(expressions) for j, s in enumerate(symbols) if e.has(s)]
        self._derivative = IntervalArrays(symbols, [sp.diff(expressions[i], symbols[j]) for i, j in self._pairs])

    def natural(self, lo, hi):
        """The natural extension alone."""
        return self._natural(lo, hi)

    def at(self, center):
        """Enclosures of ``f(center)`` (a point: only rounding widens them)."""
        return self._natural(center, center)

    def gradient(self, lo, hi):
        """Enclosures of every ``df_i/dz_j`` over the boxes (0 where f_i does not contain z_j)."""
        d_lo, d_hi = self._derivative(lo, hi)
        shape = (self._m, self._n, np.asarray(lo).shape[1])
        g_lo, g_hi = np.zeros(shape), np.zeros(shape)
        for k, (i, j) in enumerate(self._pairs):
            g_lo[i, j], g_hi[i, j] = d_lo[k], d_hi[k]
        return g_lo, g_hi

    def __call__(self, lo, hi, center):
        lo, hi, center = (np.asarray(v, dtype=float) for v in (lo, hi, center))
        n_lo, n_hi = self._natural(lo, hi)
        total = self.at(center)
        g_lo, g_hi = self.gradient(lo, hi)
        step = offsets(lo, hi, center)
        with np.errstate(invalid="ignore", over="ignore"):
            for j in range(self._n):
                total = add(total, mul((g_lo[:, j], g_hi[:, j]), (step[0][j], step[1][j])))
        return np.maximum(n_lo, total[0]), np.minimum(n_hi, total[1])
