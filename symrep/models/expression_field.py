"""Expression fields of model files, parsed by a whitelist over Python's ``ast`` (no evaluation).

A model may give a function such as ``g(x) = 1.5 + 0.5*cos(x1)`` as a string. The text is parsed
with :func:`ast.parse` (which only builds a syntax tree, it runs nothing) and the tree is walked
node by node: only the nodes of the grammar below are turned into SymPy objects, anything else is
refused with a :class:`ModelError` naming the field and the offending token. No evaluator or
SymPy string parser ever sees the text. Grammar (``docs/models.md``)::

    expr   := number | name | expr op expr | ('-' | '+') expr | '(' expr ')'
            | function '(' expr ')' | 'atan2' '(' expr ',' expr ')' | expr '**' exponent
    op     := '+' | '-' | '*' | '/'
    exponent := ['-'] rational literal p/q (written 2, 0.5, (1/3), -2 ...) with |p|, q <= 32

Decimal literals become exact rationals (``0.5`` -> ``1/2``), so proofs about the model are exact.
Bounds keep every input cheap: text length, syntax-tree nodes and depth, literal magnitude,
exponent size, and the size of any number computed while building (``9**9**9**9`` is refused at
once: its exponent is not a literal).
"""

import ast
import warnings
from fractions import Fraction

import sympy as sp

from symrep.errors import ModelError

# name -> (SymPy function, number of arguments) a model expression may call
FUNCTIONS = {
    "sin": (sp.sin, 1), "cos": (sp.cos, 1), "tan": (sp.tan, 1), "exp": (sp.exp, 1),
    "log": (sp.log, 1), "sqrt": (sp.sqrt, 1), "Abs": (sp.Abs, 1), "sign": (sp.sign, 1),
    "tanh": (sp.tanh, 1), "sinh": (sp.sinh, 1), "cosh": (sp.cosh, 1), "atan": (sp.atan, 1),
    "asin": (sp.asin, 1), "acos": (sp.acos, 1), "atan2": (sp.atan2, 2),
}
CONSTANTS = {"pi": sp.pi, "E": sp.E}
MAX_LENGTH = 2000          # characters of one expression
MAX_NODES = 400            # syntax-tree nodes
MAX_DEPTH = 40             # syntax-tree depth
MAX_LITERAL = 10**9        # |numeric literal| (a nonzero one is also >= 1/MAX_LITERAL)
MAX_EXPONENT = 32          # p/q exponent: |p| <= 32 and 1 <= q <= 32, also after SymPy combines powers
MAX_NUMBER_BITS = 1024     # bits of numerator + denominator of any number computed while building

# The text may hold only these characters (so no comment, string, newline, quote or ';' can ride
# along into the documentation the code generators print), and never '/*' or '*/'.
_CHARACTERS = frozenset("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_+-*/()., ")
_OPERATORS = {ast.Add: lambda a, b: a + b, ast.Sub: lambda a, b: a - b,
              ast.Mult: lambda a, b: a * b, ast.Div: lambda a, b: a / b}
_SYMBOLS = {ast.Add: "+", ast.Sub: "-", ast.Mult: "*", ast.Div: "/", ast.Pow: "**",
            ast.FloorDiv: "//", ast.Mod: "%", ast.MatMult: "@", ast.BitAnd: "&", ast.BitOr: "|",
            ast.BitXor: "^", ast.LShift: "<<", ast.RShift: ">>", ast.Invert: "~", ast.Not: "not"}


class _Refused(Exception):
    """Internal: the walk met something outside the grammar (converted to ModelError)."""


def grammar(variables):
    """The rule quoted in every refusal: the grammar in one line, with the allowed names."""
    return (f"must be an expression in {sorted(variables)} using numbers, + - * / ** (exponent a "
            f"rational literal p/q, |p|, q <= {MAX_EXPONENT}), parentheses, constants "
            f"{sorted(CONSTANTS)} and functions {sorted(FUNCTIONS)}")


def _token(text, node):
    """The source text of ``node`` (shortened), to name the offending token."""
    segment = ast.get_source_segment(text, node) or type(node).__name__
    return segment if len(segment) <= 40 else segment[:37] + "..."


def _check_size(value):
    """Refuse a computed number too large to stay cheap (numerator + denominator bits)."""
    if isinstance(value, sp.Rational) and value.p.bit_length() + value.q.bit_length() > MAX_NUMBER_BITS:
        raise _Refused(f"a number computed from it exceeds {MAX_NUMBER_BITS} bits")
    return value


def _literal(node, text):
    """A numeric literal as an exact Rational (decimals read from their shortest repr)."""
    value = node.value
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise _Refused(f"literal {_token(text, node)!r} is not allowed (numbers only)")
    if isinstance(value, int):
        exact = Fraction(value)
    else:
        exact = Fraction(repr(value)) if value == value and abs(value) != float("inf") else None
    if exact is None or abs(exact) > MAX_LITERAL or (exact != 0 and abs(exact) < Fraction(1, MAX_LITERAL)):
        raise _Refused(f"number {_token(text, node)!r} is outside 0 or 1e-9 <= |x| <= 1e9")
    return sp.Rational(exact.numerator, exact.denominator)


def _exponent(node, text):
    """The exponent of ``**``: a rational literal p/q, possibly signed and parenthesised."""
    def value(n):
        if isinstance(n, ast.Constant):
            return _literal(n, text)
        if isinstance(n, ast.UnaryOp) and isinstance(n.op, (ast.USub, ast.UAdd)):
            inner = value(n.operand)
            return -inner if isinstance(n.op, ast.USub) else inner
        if isinstance(n, ast.BinOp) and isinstance(n.op, ast.Div):
            den = value(n.right)
            if den == 0:
                raise _Refused(f"exponent {_token(text, node)!r} divides by zero")
            return value(n.left) / den
        raise _Refused(f"exponent {_token(text, node)!r} must be a rational literal p/q")
    exponent = value(node)
    if abs(exponent.p) > MAX_EXPONENT or exponent.q > MAX_EXPONENT:
        raise _Refused(f"exponent {_token(text, node)!r} must have |p|, q <= {MAX_EXPONENT}")
    return exponent


def _power(base, exponent, text, node):
    if isinstance(base, sp.Rational) and base != 0:
        bits = base.p.bit_length() + base.q.bit_length()
        if bits * abs(exponent) > MAX_NUMBER_BITS:
            raise _Refused(f"{_token(text, node)!r} would exceed {MAX_NUMBER_BITS} bits")
    return _check_size(base ** exponent)


def _build(node, text, names, depth):
    """SymPy object for one whitelisted node (recursive; depth was bounded before the walk)."""
    if isinstance(node, ast.Expression):
        return _build(node.body, text, names, depth + 1)
    if isinstance(node, ast.Constant):
        return _literal(node, text)
    if isinstance(node, ast.Name):
        if node.id not in names:
            raise _Refused(f"unknown names [{node.id!r}]")
        return names[node.id]
    if isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.USub, ast.UAdd)):
        operand = _build(node.operand, text, names, depth + 1)
        return -operand if isinstance(node.op, ast.USub) else operand
    if isinstance(node, ast.BinOp) and isinstance(node.op, ast.Pow):
        base = _build(node.left, text, names, depth + 1)
        return _power(base, _exponent(node.right, text), text, node)
    if isinstance(node, ast.BinOp) and type(node.op) in _OPERATORS:
        left = _build(node.left, text, names, depth + 1)
        right = _build(node.right, text, names, depth + 1)
        return _check_size(_OPERATORS[type(node.op)](left, right))
    if isinstance(node, ast.Call):
        return _call(node, text, names, depth)
    if isinstance(node, (ast.BinOp, ast.UnaryOp)):
        raise _Refused(f"operator {_SYMBOLS.get(type(node.op), type(node.op).__name__)!r} in "
                       f"{_token(text, node)!r} is not allowed")
    kind = {ast.Attribute: "attribute access", ast.Subscript: "subscript", ast.Lambda: "lambda",
            ast.Compare: "comparison", ast.BoolOp: "boolean operator", ast.IfExp: "conditional",
            ast.JoinedStr: "f-string", ast.NamedExpr: "assignment", ast.Starred: "starred"}
    what = next((v for k, v in kind.items() if isinstance(node, k)), type(node).__name__)
    raise _Refused(f"{what} {_token(text, node)!r} is not allowed")


def _call(node, text, names, depth):
    name = node.func.id if isinstance(node.func, ast.Name) else None
    if name not in FUNCTIONS:
        raise _Refused(f"unknown function {_token(text, node.func)!r}")
    function, arity = FUNCTIONS[name]
    if node.keywords or any(isinstance(a, ast.Starred) for a in node.args):
        raise _Refused(f"call {_token(text, node)!r}: positional arguments only")
    if len(node.args) != arity:
        raise _Refused(f"{name} takes {arity} argument{'s' if arity > 1 else ''} "
                       f"(got {len(node.args)} in {_token(text, node)!r})")
    return _check_size(function(*(_build(a, text, names, depth + 1) for a in node.args)))


def _depth(node):
    """Depth of the tree, iteratively (a deep tree must not exhaust the Python stack)."""
    deepest, stack = 0, [(node, 1)]
    while stack:
        current, level = stack.pop()
        deepest = max(deepest, level)
        stack.extend((child, level + 1) for child in ast.iter_child_nodes(current))
    return deepest


def _tree(text):
    """``ast.parse`` in eval mode, with its own failures as refusals; size and depth bounded."""
    bad = next((c for c in text if c not in _CHARACTERS), None)
    if bad is not None:
        raise _Refused(f"character {bad!r} is not allowed (letters, digits, _ + - * / ( ) . , space)")
    if "/*" in text or "*/" in text:
        raise _Refused("'/*' and '*/' are not allowed")
    try:
        with warnings.catch_warnings():   # "invalid decimal literal" and the like: refused below
            warnings.simplefilter("ignore")
            tree = ast.parse(text, mode="eval")
    except SyntaxError as exc:
        raise _Refused(f"not valid expression syntax ({exc.msg})") from None
    except (ValueError, RecursionError, MemoryError) as exc:  # null bytes, too deeply nested
        raise _Refused(f"not valid expression syntax ({type(exc).__name__})") from None
    nodes = sum(1 for _ in ast.walk(tree))
    if nodes > MAX_NODES:
        raise _Refused(f"too large: {nodes} syntax nodes (at most {MAX_NODES})")
    depth = _depth(tree)
    if depth > MAX_DEPTH:
        raise _Refused(f"too deeply nested: depth {depth} (at most {MAX_DEPTH})")
    return tree


def _check_result(expr):
    """Refuse results that are not real, finite, or whose powers SymPy combined beyond the bound."""
    if not isinstance(expr, sp.Expr):
        raise _Refused("does not denote a scalar expression")
    if expr.has(sp.I, sp.zoo, sp.oo, -sp.oo, sp.nan):
        raise _Refused("must be real and finite (it contains a division by zero, an infinity or I)")
    for power in expr.atoms(sp.Pow):
        exponent = power.exp
        if exponent.is_Rational and (abs(exponent.p) > MAX_EXPONENT or exponent.q > MAX_EXPONENT):
            raise _Refused(f"power {sp.sstr(power)[:40]!r} has exponent {exponent} beyond "
                           f"|p|, q <= {MAX_EXPONENT} (polynomial degree bound)")


def parse_expression(text, variables, path, source=None):
    """Parse ``text`` into a SymPy expression in ``variables`` over the whitelist grammar.

    Parameters
    ----------
    text : str
        The expression, e.g. ``"2*sin(x1) + 0.5*x2"``; ``**`` is the power operator.
    variables : dict
        Allowed variable names -> SymPy symbols, e.g. ``{"x1": x1, "x2": x2}``.
    path : str
        Dotted field name for error messages, e.g. ``plant.f``.
    source : str, optional
        File the field was read from.

    Returns
    -------
    sympy.Expr
        A real, finite expression whose free symbols are among ``variables`` and whose functions
        are in :data:`FUNCTIONS`; decimal literals are exact rationals.

    Raises
    ------
    ModelError
        Naming ``path``, the grammar and the offending token when the text is not such an
        expression (or exceeds one of the size bounds of this module).
    """
    rule = grammar(variables)
    if not isinstance(text, str) or not text.strip() or len(text) > MAX_LENGTH:
        shown = text if not isinstance(text, str) else text[:60]
        raise ModelError(path, f"{rule} (a non-empty string of at most {MAX_LENGTH} characters)",
                         shown, source)
    names = {**CONSTANTS, **variables}
    try:
        expr = _build(_tree(text.strip()), text.strip(), names, 0)
        _check_result(expr)
    except _Refused as refusal:
        raise ModelError(path, f"{refusal}; {rule}", text[:200], source) from None
    return expr
