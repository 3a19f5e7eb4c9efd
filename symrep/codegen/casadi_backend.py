"""CasADi backend: translate SymPy expression trees into ``casadi.SX`` graphs, node by node.

No strings are evaluated: each SymPy node type maps to the CasADi operation of the same meaning,
shared subtrees are translated once (memoised), and the result is a ``casadi.Function`` with the
spec's named inputs and outputs.
"""

import os
import tempfile

import casadi as ca
import sympy as sp

_FUNCTIONS = {
    sp.sin: ca.sin, sp.cos: ca.cos, sp.tan: ca.tan, sp.asin: ca.asin, sp.acos: ca.acos,
    sp.atan: ca.atan, sp.sinh: ca.sinh, sp.cosh: ca.cosh, sp.tanh: ca.tanh, sp.exp: ca.exp,
    sp.log: ca.log, sp.Abs: ca.fabs, sp.sign: ca.sign, sp.floor: ca.floor, sp.ceiling: ca.ceil,
}
_BINARY = {sp.atan2: ca.atan2}
_RELATIONS = {
    sp.StrictLessThan: lambda a, b: a < b, sp.LessThan: lambda a, b: a <= b,
    sp.StrictGreaterThan: lambda a, b: a > b, sp.GreaterThan: lambda a, b: a >= b,
    sp.Equality: lambda a, b: a == b, sp.Unequality: lambda a, b: a != b,
}


class SympyToCasadi:
    """Translator bound to a mapping from SymPy symbols to CasADi ``SX`` scalars."""

    def __init__(self, symbols):
        self._memo = dict(symbols)

    def __call__(self, expr):
        """Translate one SymPy expression (or boolean) into an ``SX`` scalar."""
        expr = sp.sympify(expr)
        if expr in self._memo:
            return self._memo[expr]
        result = self._translate(expr)
        self._memo[expr] = result
        return result

    def _translate(self, expr):
        if expr.is_Number or expr in (sp.pi, sp.E):
            return ca.SX(float(expr))
        if expr is sp.true:
            return ca.SX(1.0)
        if expr is sp.false:
            return ca.SX(0.0)
        if isinstance(expr, sp.Symbol):
            raise ValueError(f"unbound symbol {expr} (not an input of the function)")
        args = [self(a) for a in expr.args] if not isinstance(expr, sp.Piecewise) else None
        if isinstance(expr, sp.Add):
            return _fold(args, lambda a, b: a + b)
        if isinstance(expr, sp.Mul):
            return _fold(args, lambda a, b: a * b)
        if isinstance(expr, sp.Pow):
            base, exponent = expr.args
            if exponent == sp.Rational(1, 2):
                return ca.sqrt(args[0])
            if exponent == -1:
                return 1 / args[0]
            if exponent.is_Integer:
                return ca.constpow(args[0], int(exponent))
            return ca.power(args[0], args[1])
        for kind, fn in _FUNCTIONS.items():
            if isinstance(expr, kind):
                return fn(*args)
        for kind, fn in _BINARY.items():
            if isinstance(expr, kind):
                return fn(*args)
        if isinstance(expr, (sp.Max, sp.Min)):
            return _fold(args, ca.fmax if isinstance(expr, sp.Max) else ca.fmin)
        for kind, fn in _RELATIONS.items():
            if isinstance(expr, kind):
                return fn(*args)
        if isinstance(expr, sp.And):
            return _fold(args, ca.logic_and)
        if isinstance(expr, sp.Or):
            return _fold(args, ca.logic_or)
        if isinstance(expr, sp.Not):
            return ca.logic_not(args[0])
        if isinstance(expr, sp.Piecewise):
            return self._piecewise(expr.args)
        raise NotImplementedError(f"no CasADi translation for {type(expr).__name__}: {expr}")

    def _piecewise(self, pieces):
        (value, condition), rest = pieces[0], pieces[1:]
        if condition is sp.true or not rest:
            return self(value)
        return ca.if_else(self(condition), self(value), self._piecewise(rest))


def _fold(items, op):
    result = items[0]
    for item in items[1:]:
        result = op(result, item)
    return result


def casadi_function(spec):
    """Build the ``casadi.Function`` of a :class:`~symrep.codegen.function_spec.FunctionSpec`."""
    inputs, mapping = [], {}
    for port in spec.inputs:
        rows, cols = port.shape
        sx = ca.SX.sym(port.name, rows, cols)
        for r in range(rows):
            for c in range(cols):
                mapping[port.value[r, c]] = sx[r, c]
        inputs.append(sx)
    translate = SympyToCasadi(mapping)
    for symbol, expr in spec.definitions:     # straight-line program, in order
        translate._memo[symbol] = translate(expr)
    outputs = []
    for port in spec.outputs:
        rows, cols = port.shape
        outputs.append(ca.vertcat(*[ca.horzcat(*[translate(port.value[r, c]) for c in range(cols)])
                                    for r in range(rows)]))
    return ca.Function(spec.name, inputs, outputs,
                       [p.name for p in spec.inputs], [p.name for p in spec.outputs])


def serialized(function):
    """Bytes of ``function`` as ``Function.save`` writes them (loadable by ``Function.load``)."""
    with tempfile.TemporaryDirectory() as scratch:
        path = os.path.join(scratch, "f.casadi")
        function.save(path)
        with open(path, "rb") as handle:
            return handle.read()
