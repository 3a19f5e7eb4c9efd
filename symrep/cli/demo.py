"""``symrep demo``: the main job end to end, with a summary at the end.

Steps run in order; each returns summary rows ``[(what, result)]``. Later work adds its simulations
to :data:`STEPS` (module path, function name).
"""

import importlib
import time

from rich.table import Table

from symrep.cli.output import stderr, stdout

STEPS = [
    ("prove every obligation", "symrep.cli.demo_steps", "prove"),
    ("emit CasADi + C into generated/", "symrep.cli.demo_steps", "emit"),
    ("build the C library (host and Cortex-M4F)", "symrep.cli.demo_steps", "build"),
    ("cross-check C = CasADi = SymPy = pinocchio", "symrep.cli.demo_steps", "cross_check"),
    ("seed 002: repetitive control simulation vs classic switching", "symrep.apps.nonlinear_repetitive.reproduction", "demo_rows"),
    ("seed 001: motion simulator IK/FK round trip, dynamics vs pinocchio", "symrep.cli.kinematics", "demo_rows"),
    ("seed 001: H-infinity PID gain studies, Tables 1-2", "symrep.apps.hinf_pid.reproduction", "demo_rows"),
    ("seed 000: fuzzy-tuned repetitive control of the SCARA, four cases", "symrep.apps.fuzzy_repetitive.reproduction", "demo_rows"),
]


def register(subparsers):
    parser = subparsers.add_parser("demo", help="derive, prove, emit, build and summarise everything")
    parser.set_defaults(run=run)


def run(args):
    table = Table("step", "result", "seconds")
    failed = False
    for title, module, function in STEPS:
        stderr.rule(title)
        start = time.perf_counter()
        try:
            rows = getattr(importlib.import_module(module), function)()
        except Exception as exc:  # the demo reports every step, then fails at the end
            rows, failed = [(title, f"[red]FAILED: {type(exc).__name__}: {exc}[/]")], True
        elapsed = time.perf_counter() - start
        for i, (what, result) in enumerate(rows):
            table.add_row(what, str(result), f"{elapsed:.1f}" if i == 0 else "")
    stdout.print(table)
    return 1 if failed else 0
