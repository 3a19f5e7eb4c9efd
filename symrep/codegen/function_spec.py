"""The one description of a generated function that every backend reads.

A :class:`FunctionSpec` names the function, its inputs (matrices of SymPy symbols), its outputs
(matrices of SymPy expressions in those symbols, all parameters already numbers) and optional
domain conditions. Matrices are passed to C row-major (``M[i*cols + j]``); CasADi functions take
and return ordinary (column-major) ``DM`` matrices of the same shape.
"""

import re
from dataclasses import dataclass, field

import sympy as sp

from symrep.codegen.status import BY_NAME

_IDENTIFIER = re.compile(r"^[A-Za-z][A-Za-z0-9_]*$")
PRECISIONS = ("double", "single")
# Per precision: C scalar type, all-finite check of symrep_common.h, suffix of literals and of
# the math functions (0.5f, fabsf) in templates.
C_TYPE = {"double": "double", "single": "float"}
FINITE_CHECK = {"double": "symrep_all_finite", "single": "symrep_all_finite_float"}
SUFFIX = {"double": "", "single": "f"}


def precision_context(precision):
    """The template variables every hand-written C template takes for its scalar type:
    ``real`` (double or float), ``mf`` (suffix of literals and math functions: ``0.5{{ mf }}``,
    ``fabs{{ mf }}``), ``finite`` (the all-finite check) and ``precision`` itself."""
    if precision not in PRECISIONS:
        raise ValueError(f"precision must be one of {PRECISIONS}, got {precision!r}")
    return {"real": C_TYPE[precision], "mf": SUFFIX[precision], "finite": FINITE_CHECK[precision],
            "precision": precision}
_RESERVED = re.compile(r"^(t\d+|out|status|i|symrep_.*)$")


def _symbols_in(expressions):
    """Symbols of ``expressions``, visiting each distinct node object once.

    ``free_symbols`` walks the expression *tree*; dynamics reduced through a loop closure are small
    DAGs whose trees are huge, so this walks the DAG instead (identity-keyed visited set).
    """
    found, seen, stack = set(), set(), [sp.sympify(e) for e in expressions]
    while stack:
        node = stack.pop()
        if id(node) in seen:
            continue
        seen.add(id(node))
        if isinstance(node, sp.Symbol):
            found.add(node)
        else:
            stack.extend(node.args)
    return found


@dataclass(frozen=True)
class Port:
    """A named input or output: a SymPy matrix with unit and meaning documented.

    Parameters
    ----------
    name : str
        C identifier of the argument (e.g. ``q``).
    value : sympy.Matrix
        Symbols (inputs) or expressions (outputs); its shape is the port's shape.
    unit : str
        Physical unit of every element, e.g. ``rad`` or ``N m``.
    description : str
        What the elements mean, e.g. ``joint angles (theta1, theta2)``.
    example : tuple of float, optional
        A valid input (row-major), listed in the manifest: the fuzz harness starts its ordinary
        calls from it when random inputs would almost never be in the domain.
    range : tuple of (float, float), optional
        The documented ``(low, high)`` of each element (row-major), listed in the manifest: the
        ranges over which the target tests and the single-precision error draw their inputs.
    """

    name: str
    value: sp.Matrix
    unit: str
    description: str
    example: tuple = None
    range: tuple = None

    def __post_init__(self):
        if not _IDENTIFIER.match(self.name) or _RESERVED.match(self.name):
            raise ValueError(f"port name {self.name!r} must be a C identifier and not reserved "
                             "(t<digits>, out, status, i, symrep_*)")
        object.__setattr__(self, "value", sp.Matrix(self.value))

    @property
    def shape(self):
        """(rows, cols)."""
        return tuple(self.value.shape)

    @property
    def size(self):
        """Number of elements."""
        return self.value.shape[0] * self.value.shape[1]

    def flat(self):
        """Elements in row-major order (the C layout)."""
        rows, cols = self.shape
        return [self.value[r, c] for r in range(rows) for c in range(cols)]

    def layout(self):
        """Human-readable layout string for headers and the manifest."""
        rows, cols = self.shape
        if cols == 1:
            return f"vector[{rows}]"
        return f"row-major {rows}x{cols}: element (i, j) at [i*{cols} + j]"


@dataclass(frozen=True)
class DomainCondition:
    """A condition the inputs must meet: ``expr > 0`` (strict) or ``expr >= 0``.

    When it fails the C function returns ``status`` and writes nothing; NaN fails every condition.
    """

    expr: sp.Expr
    status: str
    message: str
    strict: bool = False

    def __post_init__(self):
        if self.status not in BY_NAME:
            raise ValueError(f"status {self.status!r} must be one of {sorted(BY_NAME)}")


@dataclass(frozen=True)
class FunctionSpec:
    """A function to generate: ``name(inputs...) -> outputs...``.

    Parameters
    ----------
    name : str
        C symbol and CasADi function name, e.g. ``scara_mass_matrix``.
    model : str
        Model it was derived from (banner and manifest).
    doc : str
        One-paragraph description, citing the paper's equation.
    inputs, outputs : tuple of Port
        In ABI order.
    conditions : tuple of DomainCondition
        Checked after the inputs are known finite, before anything is written.
    precision : {"double", "single"}
        Scalar type of the ports and of the arithmetic: ``double`` (default) or ``float`` with
        f-suffixed literals and sinf/cosf/... (single-precision FPUs such as the Cortex-M4F's).
    definitions : tuple of (Symbol, Expr)
        A straight-line program (:class:`~symrep.mechanics.straight_line.Program`) evaluated in
        order before the outputs; outputs and conditions may use its symbols. Its symbols are
        named ``t<digits>`` and are printed as they are (such specs use ``cse="none"``).
    cse : {"full", "dag", "none"}
        How the C backend eliminates common subexpressions. ``"full"`` (default) runs SymPy's
        "basic" pre-optimisation and canonical ordering: best for expression *trees*. ``"dag"``
        skips both, which walk every occurrence of every shared subtree: for expressions that are
        small DAGs but huge trees (dynamics reduced through a loop closure) it is linear in the DAG.
        ``"none"``: no elimination; the definitions already share every repeated subexpression.
    """

    name: str
    model: str
    doc: str
    inputs: tuple
    outputs: tuple
    conditions: tuple = field(default=())
    cse: str = "full"
    precision: str = "double"
    definitions: tuple = field(default=())

    def __post_init__(self):
        if not _IDENTIFIER.match(self.name):
            raise ValueError(f"function name {self.name!r} must be a C identifier")
        if self.cse not in ("full", "dag", "none"):
            raise ValueError(f"{self.name}: cse must be 'full', 'dag' or 'none', got {self.cse!r}")
        if self.definitions and self.cse != "none":
            raise ValueError(f"{self.name}: a spec with definitions must use cse='none'")
        if self.precision not in PRECISIONS:
            raise ValueError(f"{self.name}: precision must be one of {PRECISIONS}, got {self.precision!r}")
        names = [p.name for p in self.inputs + self.outputs]
        if len(set(names)) != len(names):
            raise ValueError(f"{self.name}: port names must be unique, got {names}")
        known = set().union(*(set(p.flat()) for p in self.inputs)) if self.inputs else set()
        for symbol in self.input_symbols():
            if not isinstance(symbol, sp.Symbol):
                raise ValueError(f"{self.name}: inputs must be matrices of symbols")
        for symbol, expr in self.definitions:
            free = _symbols_in([expr])
            if not free <= known:
                raise ValueError(f"{self.name}: definition {symbol} depends on unbound symbols "
                                 f"{sorted(map(str, free - known))}")
            known.add(symbol)
        for port in self.outputs:
            free = _symbols_in(port.flat())
            if not free <= known:
                raise ValueError(f"{self.name}: output {port.name} depends on unbound symbols "
                                 f"{sorted(map(str, free - known))} (substitute the parameters first)")

    def input_symbols(self):
        """All input symbols, in ABI order."""
        return [s for p in self.inputs for s in p.flat()]

    def output_expressions(self):
        """All output expressions, in ABI order (each port row-major)."""
        return [e for p in self.outputs for e in p.flat()]
