"""Certificates over a box of parameters by interval arithmetic with bisection.

* :func:`certify_positive`: every expression is > 0 (or >= 0) on the box (natural extension
  intersected with the mean-value form).
* :func:`certify_regular`: a square matrix of expressions is non-singular at every point of the
  box. Per sub-box, with ``[M]`` an interval enclosure of the matrix and ``C`` the (floating)
  inverse of its midpoint: ``||I - C [M]||_inf < 1`` implies every matrix in ``[M]`` is
  non-singular (``C M = I - E`` with ``||E|| < 1`` is invertible), the standard test of strong
  regularity. The matrix may also depend on variables given implicitly (the crank angles of
  :mod:`symrep.proofs.crank_enclosure`).

Both evaluate their enclosures vectorised over batches of boxes, outward-rounded in doubles
(:mod:`symrep.algebra.interval_arrays`).

A box that does not pass is bisected along its widest (scaled) side, up to ``max_boxes``; the
result is "proved" only when every leaf passes, else "undecided" with the box that did not (never
"refuted": an enclosure that fails proves nothing). Rationals enter as the doubles around their
exact value, floats as their binary value; every operation rounds outwards.
"""

import time
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from symrep.algebra.interval_arrays import CentredForm, add, mul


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


def _bounds(boxes):
    """Lower and upper bounds of a list of boxes (each d pairs) as arrays of shape (d, boxes)."""
    bounds = np.array(boxes, dtype=float)   # (boxes, d, 2)
    return bounds[..., 0].T, bounds[..., 1].T


def _split(box, scale):
    widths = [(hi - lo) / s for (lo, hi), s in zip(box, scale)]
    k = int(np.argmax(widths))
    lo, hi = box[k]
    mid = (lo + hi) / 2
    left, right = list(box), list(box)
    left[k], right[k] = (lo, mid), (mid, hi)
    return tuple(left), tuple(right)


def certify_positive(symbols, expressions, box, strict=True, max_boxes=4000, max_seconds=None, batch=256):
    """Prove ``e > 0`` (``>= 0`` unless strict) on ``box`` for every expression.

    Parameters
    ----------
    symbols : sequence of sympy.Symbol
    expressions : sequence of sympy.Expr
    box : sequence of (low, high)
        One interval per symbol (floats; taken as exact binary values).
    max_boxes, max_seconds : int, float or None
        Limits of the search (boxes examined, wall time); past one the result is undecided.
    batch : int
        Boxes tested per vectorised call.

    Each expression's lower bound on a sub-box is the larger of its natural interval extension
    and its mean-value form ``f(c) + sum_j [df/dx_j](box) (x_j - c_j)`` (second order in the box
    width), both outward-rounded (:class:`symrep.algebra.interval_arrays.CentredForm`).
    """
    form = _centred_form(tuple(symbols), tuple(expressions))

    @np.errstate(invalid="ignore", over="ignore")   # NaN / inf bounds: the box fails
    def test(boxes):
        lo, hi = _bounds(boxes)
        lows = form(lo, hi, (lo + hi) / 2)[0].min(axis=0)
        passed = np.isfinite(lows) & ((lows > 0) if strict else (lows >= 0))
        return [float(v) if good else None for v, good in zip(lows, passed)]

    return _bisect(box, test, max_boxes, min, float("inf"), max_seconds, batch)


def _bisect(box, test, max_boxes, combine, start, max_seconds=None, batch=1):
    """Depth-first bisection of ``box``: ``test(sub_boxes)`` returns, per sub-box, a figure when
    it passes (combined into ``worst`` by ``combine``) or None to split it (widest scaled side);
    up to ``batch`` boxes from the top of the stack are tested per call (vectorised tests).
    Stops undecided past ``max_boxes`` boxes or ``max_seconds`` of wall time."""
    scale = [max(hi - lo, 1e-300) for lo, hi in box]
    stack, boxes, worst, certified, depth = [(tuple(box), 0)], 0, start, 0, 0
    deadline = None if max_seconds is None else time.monotonic() + max_seconds
    while stack:
        limit = (f"the limit of {max_boxes} boxes" if boxes >= max_boxes else
                 f"the time limit of {max_seconds:g} s" if deadline is not None and time.monotonic() > deadline
                 else "")
        if limit:
            current, level = stack[-1]
            return BoxResult(False, boxes + 1, worst, current, certified, len(stack), max(depth, level), limit)
        chunk = stack[-min(batch, max_boxes - boxes):]
        del stack[-len(chunk):]
        boxes += len(chunk)
        for (current, level), figure in zip(chunk, test([current for current, _ in chunk])):
            depth = max(depth, level)
            if figure is None:
                stack.extend((half, level + 1) for half in _split(current, scale))
                continue
            worst = combine(worst, figure)
            certified += 1
    return BoxResult(True, boxes, worst, None, certified, 0, depth)


_UNIT = 2.0**-53


def _mid_rad(lo, hi):
    """Midpoints and radii (rounded up) of interval arrays: ``[lo, hi] within mid +- rad``."""
    mid = (lo + hi) / 2
    return mid, np.nextafter(np.maximum(hi - mid, mid - lo), np.inf)


def _residual_bound(C, lo, hi, gamma):
    """Entrywise upper bound of ``|I - C M|`` over ``M in [lo, hi]`` (batched (boxes, n, n)):
    ``|I - C Mc| + |C| Mr`` in midpoint-radius form, plus the rounding of the float products,
    bounded a priori by ``gamma (|C| |Mc| + |C| Mr + 1)`` (Higham, Accuracy and Stability,
    Lemma 3.5; the 1 covers the subtraction from I)."""
    mid, rad = _mid_rad(lo, hi)
    absC = np.abs(C)
    return np.abs(np.eye(C.shape[-1]) - C @ mid) + absC @ rad + gamma * (absC @ np.abs(mid) + absC @ rad + 1.0)


def _product_bound(C, lo, hi, gamma):
    """Entrywise upper bound of ``|C M|`` over ``M in [lo, hi]`` (as :func:`_residual_bound`)."""
    mid, rad = _mid_rad(lo, hi)
    absC = np.abs(C)
    return np.abs(C @ mid) + absC @ rad + gamma * (absC @ np.abs(mid) + absC @ rad)


def _inverses(mid):
    """Float inverses of a batch of matrices (the preconditioners) and which ones exist."""
    usable = np.all(np.isfinite(mid), axis=(1, 2))
    safe = np.where(usable[:, None, None], mid, np.eye(mid.shape[-1]))
    try:
        return np.linalg.inv(safe), usable
    except np.linalg.LinAlgError:
        inverses = np.empty_like(safe)
        for k, matrix in enumerate(safe):
            try:
                inverses[k] = np.linalg.inv(matrix)
            except np.linalg.LinAlgError:
                inverses[k], usable[k] = np.eye(len(matrix)), False
        return inverses, usable


def _square(values, n):
    """(n*n, boxes) row-major entries -> (boxes, n, n)."""
    return values.T.reshape(-1, n, n)


@lru_cache(maxsize=16)
def _centred_form(symbols, entries):
    """Compiled once per matrix (a model's Jacobian is certified by several callers)."""
    return CentredForm(symbols, entries)


def certify_regular(symbols, matrix, box, max_boxes=4000, max_seconds=None, implicit=None, batch=256):
    """Prove the square ``matrix`` (sympy) non-singular at every point of ``box`` (limits as in
    :func:`certify_positive`).

    Per sub-box X (centre c, half-widths r_j), with ``C`` the float inverse of the matrix at the
    centre, ``|I - C M(x)|`` is bounded entrywise by the smaller of the natural extension's
    ``|I - C [M](X)|`` and the preconditioned centred form ``|I - C [M](c)| + sum_j r_j |C [T_j]|``,
    ``T_j`` an enclosure of ``dM/dx_j`` over X; a row-sum norm < 1 certifies the box.

    ``implicit`` (optional, e.g. :class:`symrep.proofs.crank_enclosure.CrankEnclosure`): the
    matrix also contains the symbols ``implicit.symbols``, functions of the box's symbols given
    implicitly; ``implicit(lo, hi)`` returns ``(ok, lo, hi, mid)`` enclosures of them over boxes
    (rows: symbols; columns: boxes) and ``implicit.slopes(lo, hi, t_lo, t_hi)`` enclosures of
    their derivatives. The matrix is then enclosed over ``X x Theta(X)`` and the total derivative
    ``T_j = dM/dx_j + sum_i dM/dtheta_i dtheta_i/dx_j`` (chain rule along the implicit functions,
    C^1 on X) enters the centred form, with ``M(c)`` over ``c x Theta(c)``. ``batch`` boxes are
    tested per vectorised call.
    """
    n, d = matrix.shape[0], len(symbols)
    extra = list(implicit.symbols) if implicit is not None else []
    form = _centred_form(tuple(symbols) + tuple(extra), tuple(matrix))
    gamma = (n + 2) * _UNIT / (1 - (n + 2) * _UNIT)

    @np.errstate(invalid="ignore", over="ignore")   # NaN / inf bounds: the box fails, see below
    def test(boxes):
        lo, hi = _bounds(boxes)
        center = (lo + hi) / 2
        ok = np.ones(lo.shape[1], dtype=bool)
        z_lo, z_hi, c_lo, c_hi = lo, hi, center, center
        if implicit is not None:
            found, t_lo, t_hi, _ = implicit(lo, hi)
            found_c, tc_lo, tc_hi, _ = implicit(center, center)
            ok &= found & found_c
            z_lo, z_hi = np.vstack([lo, t_lo]), np.vstack([hi, t_hi])
            c_lo, c_hi = np.vstack([center, tc_lo]), np.vstack([center, tc_hi])
        at_lo, at_hi = (_square(v, n) for v in form.natural(c_lo, c_hi))
        C, usable = _inverses((at_lo + at_hi) / 2)
        ok &= usable
        natural = _residual_bound(C, *(_square(v, n) for v in form.natural(z_lo, z_hi)), gamma)
        g_lo, g_hi = form.gradient(z_lo, z_hi)            # (n*n, d + extra, boxes)
        total = (g_lo[:, :d], g_hi[:, :d])
        if implicit is not None:
            s_lo, s_hi = implicit.slopes(lo, hi, t_lo, t_hi)
            for i in range(len(extra)):
                total = add(total, mul((g_lo[:, d + i, None], g_hi[:, d + i, None]), (s_lo[i][None], s_hi[i][None])))
        radius = np.nextafter(np.maximum(center - lo, hi - center), np.inf)
        centred = _residual_bound(C, at_lo, at_hi, gamma)
        for j in range(d):
            centred = centred + radius[j][:, None, None] * _product_bound(
                C, _square(total[0][:, j], n), _square(total[1][:, j], n), gamma)
        # the sums and products of non-negative doubles above: a relative 1e-10 covers their rounding
        norms = np.max(np.minimum(natural, centred).sum(axis=2), axis=1) * (1 + 1e-10)
        ok &= np.isfinite(norms) & (norms < 1)
        return [float(v) if good else None for v, good in zip(norms, ok)]

    return _bisect(box, test, max_boxes, max, 0.0, max_seconds, batch)
