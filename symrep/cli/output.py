"""Shared CLI output: JSON on stdout, tables and progress bars on stderr (so --json stays clean)."""

import argparse
import json
import math
import sys
from contextlib import contextmanager

from rich.console import Console
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

stderr = Console(stderr=True)
stdout = Console()


def print_json(document):
    """Write ``document`` as indented JSON to stdout."""
    sys.stdout.write(json.dumps(document, indent=2) + "\n")


@contextmanager
def progress_bar(description, total):
    """A rich progress bar on stderr; yields ``advance(label)``.

    Shown only when stderr is a terminal: piped or captured, a bar's last frame would stand before
    an error as a second line (errors are one line each).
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
