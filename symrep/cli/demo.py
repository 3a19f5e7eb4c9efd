"""``symrep demo``: the main job end to end, with a summary at the end.

The foundation steps (prove, emit, build, cross-check) come first, then every application's demo
steps in registry order (:data:`symrep.apps.APPLICATIONS`); each returns summary rows
``[(what, result)]``.
"""

import time

from rich.text import Text

from symrep.apps import APPLICATIONS
from symrep.cli import demo_steps
from symrep.cli.output import print_table, progress_bar, stderr

FOUNDATION = [
    ("prove every obligation", demo_steps.prove),
    ("emit CasADi + C into generated/", demo_steps.emit),
    ("build the C library (host and Cortex-M4F)", demo_steps.build),
    ("cross-check C = CasADi = SymPy = pinocchio", demo_steps.cross_check),
]


def steps():
    """``[(title, run(progress) -> rows)]`` in the order the demo runs them."""
    return ([(title, lambda progress, run=run: run()) for title, run in FOUNDATION]
            + [(step.title, step.run) for app in APPLICATIONS for step in app.demo])


def register(subparsers):
    parser = subparsers.add_parser("demo", help="derive, prove, emit, build and summarise everything")
    parser.set_defaults(run=run)


def run(args):
    table = []
    failed = False
    for title, step in steps():
        stderr.rule(title)
        start = time.perf_counter()
        try:
            rows = step(progress_bar)
        except Exception as exc:  # the demo reports every step, then fails at the end
            rows, failed = [(title, Text(f"FAILED: {type(exc).__name__}: {exc}", style="red"))], True
        elapsed = time.perf_counter() - start
        for i, (what, result) in enumerate(rows):
            table.append([what, result, f"{elapsed:.1f}" if i == 0 else ""])
    print_table(["step", "result", "seconds"], table)
    return 1 if failed else 0
