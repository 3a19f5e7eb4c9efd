"""C backend: joint common-subexpression elimination over all outputs (and domain conditions) of a
function, printed by SymPy's C99 printer; the layout of the files comes from Jinja templates.

This module produces the *data* the templates lay out (temporaries, conditions, results); it writes
no C structure itself.
"""

from dataclasses import dataclass

import sympy as sp
from sympy.codegen.ast import float32, real
from sympy.codegen.rewriting import create_expand_pow_optimization, optimize
from sympy.printing.c import C99CodePrinter

from symrep.codegen.function_spec import C_TYPE, FINITE_CHECK
from symrep.codegen.op_count import _EXPANDED_POWER_LIMIT, op_count, op_split

_expand_small_powers = create_expand_pow_optimization(_EXPANDED_POWER_LIMIT)


class _PortPrinter(C99CodePrinter):
    """C99 printer that prints input symbols as array accesses (``q[1]``); in single precision
    literals carry the F suffix (9 significant digits) and math functions are sinf, sqrtf, ..."""

    def __init__(self, names, precision="double"):
        # No math macros (M_PI_2, M_SQRT2, M_LN2, ...): they are POSIX, not C99.
        settings = {"strict": False, "math_macros": {}}
        if precision == "single":
            settings["type_aliases"] = {real: float32}
        super().__init__(settings)
        self._names = names
        self._single = precision == "single"

    def _print_Symbol(self, expr):
        return self._names.get(expr) or super()._print_Symbol(expr)

    # Strict C99 has no M_PI / M_E (they are POSIX): print the constants as 17-digit literals
    # (lower() already substitutes them; this covers any other use of the printer).
    def _print_Pi(self, expr):
        return self._print(sp.Float(sp.pi, 17))

    def _print_sign(self, expr):
        # The comparison difference is an int: cast it, or -Wconversion flags int -> float.
        text = super()._print_sign(expr)
        return f"((float){text})" if self._single else text

    def _print_Exp1(self, expr):
        return self._print(sp.Float(sp.E, 17))


@dataclass
class LoweredFunction:
    """What the C templates need to lay out one function."""

    spec: object
    temporaries: list        # [(name, code)]
    conditions: list         # [(code, status name, message)]
    results: list            # code of each output element, ABI order
    op_count: int
    op_split: dict           # {"mul": .., "add": .., "other": ..}, summing to op_count

    @property
    def name(self):
        return self.spec.name

    @property
    def real(self):
        """C scalar type of the ports and temporaries."""
        return C_TYPE[self.spec.precision]

    @property
    def finite(self):
        """Name of the all-finite check of symrep_common.h for that type."""
        return FINITE_CHECK[self.spec.precision]


def lower(spec):
    """Lower a :class:`~symrep.codegen.function_spec.FunctionSpec` to C statements.

    All outputs and conditions share one CSE pass, so e.g. M, C and g of an arm compute
    ``sin(q2)``/``cos(q2)`` once. Integer powers up to 4 become products.
    """
    names = {}
    for port in spec.inputs:
        for k, symbol in enumerate(port.flat()):
            names[symbol] = f"{port.name}[{k}]"
    # pi and e as 17-digit numbers before CSE, so that constant factors fold (pi/2 -> one literal).
    constants = {sp.pi: sp.Float(sp.pi, 17), sp.E: sp.Float(sp.E, 17)}
    condition_exprs = [sp.sympify(c.expr).xreplace(constants) for c in spec.conditions]
    outputs = [sp.sympify(e).xreplace(constants) for e in spec.output_expressions()]
    if spec.cse == "none":        # a straight-line program: its definitions are the temporaries
        replacements = [(s, sp.sympify(e).xreplace(constants)) for s, e in spec.definitions]
        reduced = condition_exprs + outputs
    else:
        options = ({"optimizations": "basic", "order": "canonical"} if spec.cse == "full"
                   else {"optimizations": None, "order": "none"})   # see FunctionSpec.cse
        replacements, reduced = sp.cse(condition_exprs + outputs, symbols=sp.numbered_symbols("t"), **options)
    printer = _PortPrinter(names, spec.precision)

    def code(expr):
        return printer.doprint(optimize(expr, [_expand_small_powers]))

    temporaries = [(str(sym), code(value)) for sym, value in replacements]
    ops = sum(op_count(value) for _, value in replacements) + sum(op_count(e) for e in reduced)
    split = op_split([value for _, value in replacements] + list(reduced))
    conditions = []
    for cond, expr in zip(spec.conditions, reduced[:len(condition_exprs)]):
        relation = ">" if cond.strict else ">="
        conditions.append((f"{code(expr)} {relation} 0", cond.status, cond.message))
    ops += len(conditions)
    split["other"] += len(conditions)
    results = [code(e) for e in reduced[len(condition_exprs):]]
    return LoweredFunction(spec, temporaries, conditions, results, ops, split)
