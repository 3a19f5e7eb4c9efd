"""Vectorised outward-rounded interval arithmetic (symrep.algebra.interval_arrays): every
enclosure contains the value, computed at 50 digits, at random points of its box (and at the box's
endpoints), including sin/cos across their extrema, even and negative powers, inexact constants;
the centred form is contained in the natural extension and still encloses."""

import mpmath
import numpy as np
import sympy as sp

from symrep.algebra.interval_arrays import CentredForm, IntervalArrays, constant, cos, sin

x, y = sp.symbols("x y", real=True)
EXPRESSIONS = [
    sp.sin(x) * y**2 - sp.Rational(3, 7) * x,
    sp.cos(3 * x + y) - sp.Float("0.34202014332566871", 17) * sp.sin(y) ** 3,
    (x - y) ** 4 / 3 + x**-2,
    sp.sin(x) ** 2 + sp.cos(x) ** 2,
    sp.Float("1e-7", 17) * x * y - sp.Rational(1, 10),
]


def _exact(expr, values):
    with mpmath.workdps(50):
        return sp.N(expr.xreplace({x: sp.Float(values[0], 60), y: sp.Float(values[1], 60)}), 50)


def test_enclosures_contain_the_value_at_random_points():
    rng = np.random.default_rng(3)
    lo = np.array([rng.uniform(-4, 3, 40), rng.uniform(-2, 2, 40)])
    lo[0][lo[0] * (lo[0] + 1) <= 0.5] = 0.75          # keep 1/x^2 away from x = 0
    hi = lo + np.array([rng.uniform(0, 1.5, 40), rng.uniform(0, 3, 40)])
    f = IntervalArrays([x, y], EXPRESSIONS)
    out_lo, out_hi = f(lo, hi)
    assert np.all(np.isfinite(out_lo)) and np.all(out_lo <= out_hi)
    for b in range(40):
        points = [lo[:, b], hi[:, b]] + [rng.uniform(lo[:, b], hi[:, b]) for _ in range(10)]
        for p in points:
            for k, e in enumerate(EXPRESSIONS):
                value = _exact(e, p)
                assert out_lo[k, b] <= value <= out_hi[k, b], (e, p, out_lo[k, b], out_hi[k, b])


def test_trig_extrema_and_constants():
    # sin over [1, 2] contains pi/2: the upper bound is exactly 1; cos over [3, 3.5] reaches -1
    assert sin((np.array([1.0]), np.array([2.0])))[1][0] == 1.0
    assert cos((np.array([3.0]), np.array([3.5])))[0][0] == -1.0
    # an interval without an extremum: both bounds come from the endpoints (within 1e-13)
    lo, hi = sin((np.array([0.1]), np.array([0.2])))
    assert np.sin(0.1) - 1e-13 < lo[0] <= np.sin(0.1) and np.sin(0.2) <= hi[0] < np.sin(0.2) + 1e-13
    third = constant(sp.Rational(1, 3))
    assert third[0] < third[1] and sp.Rational(third[0]) < sp.Rational(1, 3) < sp.Rational(third[1])
    assert constant(sp.Rational(1, 4)) == (0.25, 0.25)


def test_reciprocal_of_an_interval_across_zero_is_unbounded():
    lo, hi = IntervalArrays([x], [1 / x])(np.array([[-1.0]]), np.array([[1.0]]))
    assert lo[0, 0] == -np.inf and hi[0, 0] == np.inf


def test_centred_form_is_inside_the_natural_extension_and_encloses():
    e = x**2 - 2 * x * y + sp.sin(x) * y   # x, y appear repeatedly: the natural extension overestimates
    form = CentredForm([x, y], [e])
    lo, hi = np.array([[0.49], [0.19]]), np.array([[0.51], [0.21]])
    n_lo, n_hi = form.natural(lo, hi)
    c_lo, c_hi = form(lo, hi, (lo + hi) / 2)
    assert n_lo[0, 0] <= c_lo[0, 0] and c_hi[0, 0] <= n_hi[0, 0]
    assert c_hi[0, 0] - c_lo[0, 0] < n_hi[0, 0] - n_lo[0, 0]
    rng = np.random.default_rng(5)
    for _ in range(200):
        p = rng.uniform(lo[:, 0], hi[:, 0])
        assert c_lo[0, 0] <= _exact(e, p) <= c_hi[0, 0]
