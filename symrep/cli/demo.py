"""``symrep demo``: the main job end to end, with a summary at the end.

The foundation steps (prove, emit, build, cross-check) come first, then every application's demo
steps in registry order (:data:`symrep.apps.APPLICATIONS`); each returns summary rows
``[(what, result)]``. With ``--json`` the same summary is one document on stdout
(docs/schemas/demo.schema.json): a record per step (title, seconds, ok, rows, error) and totals.
"""

import time

from rich.text import Text

from symrep.apps import APPLICATIONS
from symrep.cli import demo_steps
from symrep.cli.output import print_json, print_table, progress_bar, stderr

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
    parser.add_argument("--json", action="store_true",
                        help="print the summary as JSON instead of the table (docs/schemas/demo.schema.json)")
    parser.set_defaults(run=run)


def run(args):
    table = []
    records = []
    for title, step in steps():
        stderr.rule(title)
        start = time.perf_counter()
        error = None
        try:
            rows = step(progress_bar)
        except Exception as exc:  # the demo reports every step, then fails at the end
            error = f"{type(exc).__name__}: {exc}"
            rows = [(title, Text(f"FAILED: {error}", style="red"))]
        elapsed = time.perf_counter() - start
        for i, (what, result) in enumerate(rows):
            table.append([what, result, f"{elapsed:.1f}" if i == 0 else ""])
        records.append({"title": title, "seconds": elapsed, "ok": error is None, "error": error,
                        "rows": [{"what": _plain(what), "result": _plain(result)} for what, result in rows]})
    failed = sum(not record["ok"] for record in records)
    if args.json:
        print_json({"steps": records, "summary": {"steps": len(records), "failed": failed,
                                                  "seconds": sum(record["seconds"] for record in records)}})
    else:
        print_table(["step", "result", "seconds"], table)
    return 1 if failed else 0


def _plain(cell):
    """A summary cell as plain text (a rich Text loses its style)."""
    return cell.plain if isinstance(cell, Text) else str(cell)
