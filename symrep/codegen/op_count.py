"""Arithmetic operation count of an expression as the C backend prints it.

Counts what the CPU executes: n-ary sums and products as n-1 binary operations; a term ``-x`` of a
sum as the subtraction the printer writes (``a - x``), a negation anywhere else as one; an integer
power x**k as |k|-1 multiplications (plus one division when k < 0, as the backend expands them);
every elementary function call as one, ``sign`` as its two comparisons and one subtraction.

:func:`op_split` classifies them: ``mul`` (multiplications and divisions), ``add`` (additions and
subtractions), ``other`` (negations, function calls, comparisons).
"""

import sympy as sp

_EXPANDED_POWER_LIMIT = 4   # the C backend expands x**k into products for |k| <= this


def _negated(expr):
    """``x`` if ``expr`` is ``-1 * x`` (printed as a minus sign), else None."""
    if isinstance(expr, sp.Mul) and expr.args[0] == -1:
        return sp.Mul(*expr.args[1:], evaluate=False) if len(expr.args) > 2 else expr.args[1]
    return None


def _count(expr, tally):
    if expr.is_Atom:
        return
    if isinstance(expr, sp.Add):
        terms = expr.args
        negated = [_negated(t) for t in terms]
        for term, inner in zip(terms, negated):
            _count(inner if inner is not None else term, tally)
        tally["add"] += len(terms) - 1
        if all(inner is not None for inner in negated):
            tally["other"] += 1          # "-a - b": one leading negation
        return
    for arg in expr.args:
        _count(arg, tally)
    if isinstance(expr, sp.Mul):
        factors = len(expr.args)
        if expr.args[0] == -1:
            tally["other"] += 1
            factors -= 1
        tally["mul"] += factors - 1
    elif isinstance(expr, sp.Pow):
        exponent = expr.args[1]
        if exponent.is_Integer and abs(int(exponent)) <= _EXPANDED_POWER_LIMIT:
            k = abs(int(exponent))
            tally["mul"] += (k - 1) + (1 if exponent < 0 else 0)
        else:
            tally["other"] += 1
    elif isinstance(expr, sp.sign):
        tally["other"] += 3
    else:
        tally["other"] += 1


def op_split(exprs):
    """``{"mul", "add", "other"}`` operation counts of evaluating every expression of ``exprs`` once."""
    tally = {"mul": 0, "add": 0, "other": 0}
    for expr in exprs:
        _count(sp.sympify(expr), tally)
    return tally


def op_count(expr):
    """Operations needed to evaluate ``expr`` once, treating symbols as free loads."""
    return sum(op_split([expr]).values())
