"""Straight-line programs over SymPy: hash-consed assignments, constants folded, zeros pruned.

The customised symbolic Newton-Euler of Khalil and Kleinfinger (and SymPyBotics, OpenSYMORO)
writes dynamics as a sequence of small assignments ``t_k = f(t_i, t_j, ...)`` in which numeric
parameters are folded, products with 0 and 1 never appear and equal right-hand sides are computed
once. :class:`Program` builds exactly that: :meth:`Program.let` names every non-trivial expression
once (structural hashing), and SymPy's own evaluation folds numbers (``2.0 * 0.5 * x -> x``) and
drops zero terms. The program is then emitted assignment by assignment (no tree expansion).

:meth:`Program.tangent` differentiates in forward mode (one sweep per seed direction), adding the
derivative assignments to the same program; :meth:`Program.evaluate` runs it exactly in rational
arithmetic (or in floats) for the checks.
"""

from fractions import Fraction

import sympy as sp


def constant(value):
    """A numeric parameter as an exact 0 / +-1 / small integer, or a 17-digit Float (an exact
    SymPy Rational is kept as it is)."""
    if isinstance(value, sp.Basic) and value.is_Rational:
        return value
    value = float(value)
    if value == int(value) and abs(value) <= 16:
        return sp.Integer(int(value))
    return sp.Float(value, 17)


def _inline(expr):
    """Atoms and ``number * atom`` stay inline (no assignment of their own)."""
    if expr.is_Atom:
        return True
    return (isinstance(expr, sp.Mul) and len(expr.args) == 2 and expr.args[0].is_Number
            and expr.args[1].is_Atom)


class Program:
    """An ordered list of assignments ``symbol = expression`` with structural sharing."""

    def __init__(self, prefix="t"):
        self.prefix = prefix
        self.assignments = []          # [(Symbol, Expr)] in evaluation order
        self.definition = {}           # Symbol -> Expr
        self._by_expr = {}             # Expr -> Symbol

    def let(self, expr):
        """``expr`` itself when trivial, else the (possibly existing) symbol naming it."""
        expr = sp.sympify(expr)
        if _inline(expr):
            return expr
        known = self._by_expr.get(expr)
        if known is not None:
            return known
        symbol = sp.Symbol(f"{self.prefix}{len(self.assignments)}", real=True)
        self.assignments.append((symbol, expr))
        self.definition[symbol] = expr
        self._by_expr[expr] = symbol
        return symbol

    def lets(self, exprs):
        """:meth:`let` applied to each element of a sequence."""
        return [self.let(e) for e in exprs]

    def needed(self, outputs):
        """The assignments ``outputs`` depend on, in evaluation order (dead code dropped)."""
        live, stack = set(), [s for o in outputs for s in sp.sympify(o).free_symbols]
        while stack:
            symbol = stack.pop()
            if symbol in live or symbol not in self.definition:
                continue
            live.add(symbol)
            stack.extend(self.definition[symbol].free_symbols)
        return [(s, e) for s, e in self.assignments if s in live]

    def tangent(self, outputs, seeds):
        """Forward-mode directional derivatives of ``outputs`` for input tangents ``seeds``.

        Parameters
        ----------
        outputs : list of Expr
            Expressions in the program's symbols and inputs.
        seeds : dict
            Input symbol -> its tangent (an expression; absent inputs have tangent 0). A seeded
            program symbol keeps its seed: its definition is not differentiated (a value whose
            derivative is known otherwise, e.g. by the implicit function theorem).

        Returns
        -------
        list of Expr
            d output along the seeded direction; ``sign`` is differentiated as 0 (almost everywhere).
        """
        tangents = dict(seeds)
        # d sin(q) = cos(q) dq: reuse the program's sin/cos values rather than calling them again
        known = {e: s for e, s in self._by_expr.items() if isinstance(e, (sp.sin, sp.cos))}

        def derivative(expr):
            terms = [expr.diff(s) * tangents[s] for s in expr.free_symbols if s in tangents]
            if not terms:
                return sp.Integer(0)
            return sp.Add(*terms).replace(sp.DiracDelta, lambda *args: sp.Integer(0)).xreplace(known)

        for symbol, expr in self.needed(outputs):
            if symbol in seeds:
                continue
            d = derivative(expr)
            if d != 0:
                tangents[symbol] = self.let(d)
        return [self.let(derivative(sp.sympify(o))) for o in outputs]

    def evaluate(self, outputs, values, exact=True):
        """Evaluate ``outputs`` at ``values`` (input symbol -> number).

        With ``exact``, numbers are :class:`fractions.Fraction` (Floats converted exactly) and
        ``sin``/``cos`` of an input must be supplied in ``values`` as ``sp.sin(q)``/``sp.cos(q)``
        keys (rational points of the unit circle); otherwise floats and ``math`` functions.
        """
        env = dict(values)
        for symbol, expr in self.needed(outputs):
            env[symbol] = _eval(expr, env, exact)
        return [_eval(sp.sympify(o), env, exact) for o in outputs]


def _eval(expr, env, exact):
    if expr in env:
        return env[expr]
    if expr.is_Number:
        if exact:
            return Fraction(expr.p, expr.q) if expr.is_Rational else Fraction(float(expr))
        return float(expr)
    args = [_eval(a, env, exact) for a in expr.args]
    if isinstance(expr, sp.Add):
        return sum(args[1:], args[0])
    if isinstance(expr, sp.Mul):
        result = args[0]
        for a in args[1:]:
            result = result * a
        return result
    if isinstance(expr, sp.Pow) and expr.args[1].is_Integer:
        return args[0] ** int(expr.args[1])
    if isinstance(expr, sp.sign):
        return int(args[0] > 0) - int(args[0] < 0)
    if not exact:
        import math
        if isinstance(expr, sp.sin):
            return math.sin(args[0])
        if isinstance(expr, sp.cos):
            return math.cos(args[0])
    raise ValueError(f"cannot evaluate {type(expr).__name__} {'exactly' if exact else ''}: {expr}")
