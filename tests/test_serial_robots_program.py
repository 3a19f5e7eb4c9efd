"""Straight-line programs: sharing, folding, pruning, forward-mode derivatives, exact evaluation."""

from fractions import Fraction

import sympy as sp

from symrep.codegen.op_count import op_split
from symrep.mechanics.straight_line import Program, constant


def test_equal_expressions_are_named_once_and_trivial_ones_inline():
    p = Program()
    x, y = sp.symbols("x y", real=True)
    a, b = p.let(x * y + 1), p.let(x * y + 1)
    assert a is b and len(p.assignments) == 1
    assert p.let(3 * x) == 3 * x and p.let(constant(0.0) * a) == 0 and p.let(constant(1.0) * a) is a
    assert constant(2.0) == 2 and isinstance(constant(0.5), sp.Float)


def test_tangent_is_the_derivative_and_shares_sin_cos():
    p = Program()
    q, v = sp.symbols("q v", real=True)
    s, c = p.let(sp.sin(q)), p.let(sp.cos(q))
    f = p.let(s * c * v + v ** 2 * s)
    (df_dq,) = p.tangent([f], {q: 1})
    (df_dv,) = p.tangent([f], {v: 1})
    values = {q: 0.7, v: -1.3}
    expected_q = sp.diff(sp.sin(q) * sp.cos(q) * v + v ** 2 * sp.sin(q), q).subs(values)
    expected_v = sp.diff(sp.sin(q) * sp.cos(q) * v + v ** 2 * sp.sin(q), v).subs(values)
    got = p.evaluate([df_dq, df_dv], values, exact=False)
    assert abs(got[0] - float(expected_q)) < 1e-15 and abs(got[1] - float(expected_v)) < 1e-15
    assert not any(e.has(sp.sin(q)) and e != sp.sin(q) for _, e in p.assignments)   # sin q computed once


def test_exact_evaluation_on_a_rational_point_of_the_circle():
    p = Program()
    q = sp.Symbol("q", real=True)
    one = p.let(p.let(sp.sin(q)) ** 2 + p.let(sp.cos(q)) ** 2)
    t = Fraction(3, 7)
    values = {sp.cos(q): (1 - t * t) / (1 + t * t), sp.sin(q): 2 * t / (1 + t * t)}
    assert p.evaluate([one], values) == [Fraction(1)]


def test_op_split_counts_what_the_printer_writes():
    x, y, z = sp.symbols("x y z")
    assert op_split([x - y]) == {"mul": 0, "add": 1, "other": 0}
    assert op_split([-x]) == {"mul": 0, "add": 0, "other": 1}
    assert op_split([x * y - z, sp.sin(x)]) == {"mul": 1, "add": 1, "other": 1}
