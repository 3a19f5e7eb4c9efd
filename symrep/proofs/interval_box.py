"""Certificates over a box of parameters by interval arithmetic (``mpmath.iv``) with bisection.

Enclosures: :class:`Enclosure` (natural extension intersected with the mean-value form).

* :func:`certify_positive`: every expression is > 0 (or >= 0) on the box.
* :func:`certify_regular`: a square matrix of expressions is non-singular at every point of the
  box. Per sub-box, with ``[M]`` an interval enclosure of the matrix and ``C`` the (floating)
  inverse of its midpoint: ``||I - C [M]||_inf < 1`` implies every matrix in ``[M]`` is
  non-singular (``C M = I - E`` with ``||E|| < 1`` is invertible), the standard test of strong
  regularity.

A box that does not pass is bisected along its widest (scaled) side, up to ``max_boxes``; the
result is "proved" only when every leaf passes, else "undecided" with the box that did not (never
"refuted": an enclosure that fails proves nothing). Rationals are evaluated as exact intervals,
floats as their binary value; every operation rounds outwards.
"""

import time
from dataclasses import dataclass

import mpmath
import numpy as np
import sympy as sp
from mpmath import iv

_NAMESPACE = {"sin": iv.sin, "cos": iv.cos, "sqrt": iv.sqrt, "atan2": None,
              "mpf": lambda value: iv.mpf(mpmath.mpf(value) if isinstance(value, tuple) else value)}


@dataclass
class BoxResult:
    """``proved`` when every leaf box passed; ``boxes`` examined; ``worst``: the smallest lower
    bound seen on a passing leaf (positivity) or the largest ||I - C [M]|| (regularity);
    ``failed_box`` when undecided: the box at which the ``max_boxes`` limit was reached.
    ``certified``: leaf boxes that passed; ``open``: boxes left unresolved when the search stopped
    (0 when proved); ``depth``: the deepest bisection level reached (0: the whole box)."""

    proved: bool
    boxes: int
    worst: float
    failed_box: tuple = None
    certified: int = 0
    open: int = 0
    depth: int = 0
    stopped_by: str = ""

    def undecided_reason(self, test):
        """One sentence for an undecided result: how far the bisection got with ``test``."""
        return (f"{test}: {self.open} of {self.open + self.certified} boxes still open (the others certified) "
                f"when the search stopped at {self.stopped_by}, bisection depth {self.depth}; first open box "
                f"{self.failed_box}")


def interval_function(symbols, expressions):
    """Compile ``expressions`` (list) of ``symbols`` for interval evaluation."""
    return sp.lambdify(list(symbols), list(expressions), modules=[_NAMESPACE, "mpmath"], cse=True)


class Enclosure:
    """Interval enclosures of ``expressions`` over boxes: the intersection of the natural
    extension and the mean-value form ``f(c) + sum_j [df/dx_j](box) (x_j - c_j)`` (second order in
    the box width, so far fewer boxes in several dimensions). ``None`` when an operation is
    undefined on the box (e.g. sqrt of an interval reaching below 0): the caller bisects."""

    def __init__(self, symbols, expressions, mean_value=True):
        symbols, expressions = list(symbols), list(expressions)
        self._n, self._m = len(symbols), len(expressions)
        self._natural = interval_function(symbols, expressions)
        self._gradient = None
        if mean_value:
            self._gradient = interval_function(symbols, [sp.diff(e, x) for e in expressions for x in symbols])

    def __call__(self, box):
        intervals = _intervals(box)
        center = [(lo + hi) / 2 for lo, hi in box]
        try:
            natural = self._natural(*intervals)
            if self._gradient is None:
                return natural
            at_center = self._natural(*[iv.mpf(c) for c in center])
            slopes = self._gradient(*intervals)
        except (ValueError, ZeroDivisionError, ArithmeticError):
            return None
        result = []
        for i in range(self._m):
            mean = at_center[i] + sum((slopes[i * self._n + j] * (intervals[j] - center[j]) for j in range(self._n)),
                                      iv.mpf(0))
            lo = max(mpmath.mpf(natural[i].a), mpmath.mpf(mean.a))
            hi = min(mpmath.mpf(natural[i].b), mpmath.mpf(mean.b))
            result.append(iv.mpf([lo, hi]))
        return result


def _split(box, scale):
    widths = [(hi - lo) / s for (lo, hi), s in zip(box, scale)]
    k = int(np.argmax(widths))
    lo, hi = box[k]
    mid = (lo + hi) / 2
    left, right = list(box), list(box)
    left[k], right[k] = (lo, mid), (mid, hi)
    return tuple(left), tuple(right)


def _intervals(box):
    return [iv.mpf([lo, hi]) for lo, hi in box]


def certify_positive(symbols, expressions, box, strict=True, max_boxes=4000, max_seconds=None):
    """Prove ``e > 0`` (``>= 0`` unless strict) on ``box`` for every expression.

    Parameters
    ----------
    symbols : sequence of sympy.Symbol
    expressions : sequence of sympy.Expr
    box : sequence of (low, high)
        One interval per symbol (floats; taken as exact binary values).
    max_boxes, max_seconds : int, float or None
        Limits of the search (boxes examined, wall time); past one the result is undecided.
    """
    fn = Enclosure(symbols, expressions)

    def test(current):
        values = fn(current)
        if values is None:
            return None
        lows = [float(mpmath.mpf(v.a)) for v in values]
        if all((lo > 0) if strict else (lo >= 0) for lo in lows):
            return min(lows)
        return None

    return _bisect(box, test, max_boxes, min, float("inf"), max_seconds)


def _bisect(box, test, max_boxes, combine, start, max_seconds=None):
    """Depth-first bisection of ``box``: ``test(sub_box)`` returns a figure when the sub-box
    passes (combined into ``worst`` by ``combine``), None to split it (widest scaled side).
    Stops undecided past ``max_boxes`` boxes or ``max_seconds`` of wall time."""
    scale = [max(hi - lo, 1e-300) for lo, hi in box]
    stack, boxes, worst, certified, depth = [(tuple(box), 0)], 0, start, 0, 0
    deadline = None if max_seconds is None else time.monotonic() + max_seconds
    while stack:
        current, level = stack.pop()
        depth = max(depth, level)
        boxes += 1
        limit = (f"the limit of {max_boxes} boxes" if boxes > max_boxes else
                 f"the time limit of {max_seconds:g} s" if deadline is not None and time.monotonic() > deadline
                 else "")
        if limit:
            return BoxResult(False, boxes, worst, current, certified, len(stack) + 1, depth, limit)
        figure = test(current)
        if figure is None:
            stack.extend((half, level + 1) for half in _split(current, scale))
            continue
        worst = combine(worst, figure)
        certified += 1
    return BoxResult(True, boxes, worst, None, certified, 0, depth)


_UNIT = 2.0**-53


def _residual_norm(C, values, n):
    """Upper bound of ``||I - C [M]||_inf`` for interval entries ``values`` (row-major).

    Midpoint-radius arithmetic in doubles: ``[M] within Mc +- Mr`` (endpoints are doubles, the
    radius rounded up), ``|I - C M| <= |I - C Mc| + |C| Mr`` and the rounding of the float products
    bounded a priori by ``gamma_{n+2} (|C| |Mc| + |C| Mr)`` (Higham, Accuracy and Stability,
    Lemma 3.5), with a further factor 1 + 1e-12 on the sum.
    """
    lo = np.array([float(mpmath.mpf(v.a)) for v in values]).reshape(n, n)
    hi = np.array([float(mpmath.mpf(v.b)) for v in values]).reshape(n, n)
    mid = (lo + hi) / 2
    rad = np.nextafter(np.maximum(hi - mid, mid - lo), np.inf)
    absC = np.abs(C)
    E = np.abs(np.eye(n) - C @ mid) + absC @ rad
    gamma = (n + 2) * _UNIT / (1 - (n + 2) * _UNIT)
    bound = E + gamma * (absC @ np.abs(mid) + absC @ rad + 1.0)
    return float(np.max(bound.sum(axis=1)) * (1 + 1e-12))


def certify_regular(symbols, matrix, box, max_boxes=4000, max_seconds=None):
    """Prove the square ``matrix`` (sympy) non-singular at every point of ``box`` (limits as in
    :func:`certify_positive`)."""
    n = matrix.shape[0]
    # Natural extension only: for the Jacobians of the shipped models the mean-value form costs
    # more per box than it saves in boxes.
    fn = Enclosure(symbols, list(matrix), mean_value=False)
    midpoint = sp.lambdify(list(symbols), matrix, "numpy")

    def test(current):
        center = [(lo + hi) / 2 for lo, hi in current]
        try:
            C = np.linalg.inv(np.array(midpoint(*center), dtype=float))
        except np.linalg.LinAlgError:
            return None
        values = fn(current)
        if values is None:
            return None
        norm = _residual_norm(C, values, n)
        return norm if norm < 1 else None

    return _bisect(box, test, max_boxes, max, 0.0, max_seconds)
