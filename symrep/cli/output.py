"""Shared CLI output: JSON and tables on stdout, progress bars on stderr (so --json stays clean).

JSON conventions (docs/cli.md, "JSON output"; one schema per verb under docs/schemas/), all
applied by :func:`json_value`, the one encoder every ``--json`` document goes through:

* numbers are JSON numbers (floats shortest round-trip, as ``repr``); NaN and infinities are
  ``null``;
* a numeric matrix (SymPy matrix without free symbols, 2-D NumPy array) is
  ``{"shape": [rows, cols], "rows": [[...], ...]}``, row-major; a 1-D array is a plain list;
* a genuinely symbolic matrix is ``{"shape": [rows, cols], "expressions": [["...", ...], ...]}``
  and a symbolic scalar ``{"expression": "..."}``, each element as plain SymPy expression text
  (:func:`expression_text`, floats shortest round-trip), never a ``Matrix(...)`` repr;
* an error is ``{"error": {"message", "exit_code", "field", "problems"}}`` (:func:`error_document`).
"""

import argparse
import json
import math
import numbers
import sys
from contextlib import contextmanager

import numpy as np
import sympy as sp
from rich.console import Console
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn
from rich.table import Table
from rich.text import Text
from sympy.printing.pretty.pretty import PrettyPrinter
from sympy.printing.pretty.stringpict import prettyForm
from sympy.printing.str import StrPrinter

from symrep.errors import DomainError

stderr = Console(stderr=True)
stdout = Console()


class _ShortFloatStr(StrPrinter):
    """``sstr`` with each Float as its shortest round-trip decimal (no 0.024361386399999999)."""

    def _print_Float(self, expr):
        return _short(expr)


class _ShortFloatPretty(PrettyPrinter):
    """``sp.pretty`` with each Float as its shortest round-trip decimal."""

    def _print_Float(self, expr):
        return prettyForm(_short(expr))


def _short(value):
    """A SymPy Float as ``repr(float)``: the shortest text that reads back to the same double."""
    return repr(float(value))


def expression_text(expr):
    """Plain SymPy text of one expression (``sstr`` form), floats shortest round-trip."""
    return _ShortFloatStr({"order": None}).doprint(sp.sympify(expr))


def pretty_text(expr):
    """The 2-D Unicode rendering of ``expr`` for a terminal, floats shortest round-trip."""
    return _ShortFloatPretty({"use_unicode": True, "wrap_line": False}).doprint(expr)


def number_text(value):
    """A number for people: integers as is, floats shortest round-trip (``repr``)."""
    if isinstance(value, (bool, np.bool_)):
        return str(bool(value))
    if isinstance(value, numbers.Integral):
        return str(int(value))
    return repr(float(value))


def _number(value):
    """A SymPy number without free symbols as int or float (None: not a real number)."""
    if value.is_Integer:
        return int(value)
    try:
        number = complex(value)
    except (TypeError, ValueError):
        return None
    if number.imag != 0:
        return None
    return number.real if math.isfinite(number.real) else None


def _matrix(entries, shape):
    """The matrix object of :func:`json_value`: numbers when no entry has a free symbol."""
    if all(v.is_number for row in entries for v in row):
        return {"shape": list(shape), "rows": [[_number(v) for v in row] for row in entries]}
    return {"shape": list(shape), "expressions": [[expression_text(v) for v in row] for row in entries]}


def json_value(value):
    """``value`` as plain JSON data (see the module docstring for the conventions).

    Raises
    ------
    TypeError
        For a type with no JSON form (a bug in the verb, not an input).
    """
    if value is None or isinstance(value, (bool, str)):
        return value
    if isinstance(value, np.bool_):
        return bool(value)
    if isinstance(value, numbers.Integral):
        return int(value)
    if isinstance(value, (float, np.floating)):
        return float(value) if math.isfinite(value) else None
    if isinstance(value, dict):
        return {_key(k): json_value(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [json_value(v) for v in value]
    if isinstance(value, np.ndarray):
        if value.ndim >= 2:
            return {"shape": list(value.shape), "rows": json_value(value.tolist())}
        return json_value(value.tolist())
    if isinstance(value, sp.MatrixBase):
        return _matrix(value.tolist(), value.shape)
    if isinstance(value, sp.Basic):
        if value.is_number:
            number = _number(value)
            if number is not None:
                return number
        return {"expression": expression_text(value)}
    raise TypeError(f"no JSON form for {type(value).__name__}")


def _key(key):
    if isinstance(key, str):
        return key
    raise TypeError(f"JSON object keys must be strings (got {type(key).__name__})")


def json_text(document):
    """``document`` encoded by :func:`json_value` as indented, strict JSON (no NaN)."""
    return json.dumps(json_value(document), indent=2, allow_nan=False)


def print_json(document):
    """Write ``document`` (through :func:`json_value`) as indented JSON to stdout."""
    sys.stdout.write(json_text(document) + "\n")


def with_document(document, function, *args):
    """``function(*args)``; a :class:`~symrep.errors.DomainError` it raises carries ``document`` (the
    verb's partial result), which ``--json`` prints in one document with the error object."""
    try:
        return function(*args)
    except DomainError as exc:
        exc.document = document
        raise


def error_document(problems, exit_code):
    """The ``--json`` form of a failure: ``{"error": {...}}``.

    ``problems`` are exceptions or strings, one per problem. ``message`` and ``field`` are those of
    the first (``field`` the dotted model field a :class:`~symrep.errors.ModelError` names, else
    null); ``problems`` lists every one as ``{"field", "message"}``; ``exit_code`` is the process's.
    """
    listed = [{"field": getattr(p, "field", None), "message": " ".join(str(p).split())} for p in problems]
    first = listed[0] if listed else {"field": None, "message": ""}
    return {"error": {"message": first["message"], "field": first["field"], "exit_code": exit_code,
                      "problems": listed}}


def print_table(columns, rows, title=None):
    """Print a table on stdout, never cut.

    On a terminal: a rich table whose cells fold rather than end in an ellipsis. Piped or captured:
    tab-separated values (``# title`` line, header, one line per row; tabs and newlines inside a
    cell become spaces), the whole content whatever the width. A cell may be a
    :class:`rich.text.Text` (styled on a terminal); anything else is shown as plain text
    (no rich markup), numbers via :func:`number_text`.
    """
    cells = [[_cell(c) for c in row] for row in rows]
    if stdout.is_terminal:
        table = Table(title=title)
        for name in columns:
            table.add_column(name, overflow="fold")
        for row in cells:
            table.add_row(*row)
        stdout.print(table)
        return
    lines = [] if title is None else ["# " + _tsv(title)]
    lines.append("\t".join(_tsv(name) for name in columns))
    lines += ["\t".join(_tsv(c.plain) for c in row) for row in cells]
    sys.stdout.write("\n".join(lines) + "\n")


def _cell(value):
    if isinstance(value, Text):
        return value
    if isinstance(value, (numbers.Number, np.number)) and not isinstance(value, (bool, np.bool_)):
        return Text(number_text(value))
    return Text("" if value is None else str(value))


def _tsv(text):
    return " ".join(str(text).replace("\t", " ").splitlines())


@contextmanager
def progress_bar(description, total):
    """A rich progress bar on stderr; yields ``advance(label)``.

    Shown only when stderr is a terminal: piped or captured, a bar's last frame would stand before
    an error as a second line (errors are one line each). Callers give the number of
    ``advance`` calls they make as ``total``.
    """
    columns = (TextColumn("[bold]{task.description}"), BarColumn(), MofNCompleteColumn(),
               TimeElapsedColumn(), TextColumn("{task.fields[label]}"))
    with Progress(*columns, console=stderr, transient=False,
                  disable=not stderr.is_terminal) as progress:
        task = progress.add_task(description, total=total, label="")

        def advance(label=""):
            progress.update(task, advance=1, label=label)

        yield advance


def add_budget_argument(parser, what):
    """``--budget SECONDS`` (finite, > 0; default DEFAULT_BUDGET) on ``parser``."""
    from symrep.proofs.obligation import DEFAULT_BUDGET

    def seconds(text):
        try:
            value = float(text)
        except ValueError:
            value = math.nan
        if not (math.isfinite(value) and 0 < value <= 86400):
            raise argparse.ArgumentTypeError(f"must be a number of seconds in (0, 86400] (got {text!r})")
        return value

    parser.add_argument("--budget", type=seconds, default=DEFAULT_BUDGET, metavar="SECONDS",
                        help=f"time budget {what}, s (default {DEFAULT_BUDGET:g}); past it: undecided")
