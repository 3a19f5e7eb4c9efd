"""``symrep check``: discharge the proof obligations and report each with its status and time,
then a summary (counts per status, elapsed time)."""

import fnmatch
import time

from rich.text import Text

from symrep.application import obligations
from symrep.apps import APPLICATIONS
from symrep.cli.output import add_budget_argument, print_json, print_table, progress_bar, stdout
from symrep.errors import NotProvedError
from symrep.proofs.obligation import ERROR, PASSING, PROVED, REFUTED, REFUTED_AS_EXPECTED, UNDECIDED, discharge

# The summary's counts, in the order of the summary line.
SUMMARY_STATUSES = (PROVED, REFUTED_AS_EXPECTED, REFUTED, UNDECIDED, ERROR)


def register(subparsers):
    parser = subparsers.add_parser("check", help="run the proof obligations (exact symbolic checks)",
                                   description="Run every proof obligation and print a summary line; "
                                   "exit 1 if any is not proved (errata confirmed wrong count as "
                                   "passing; an obligation past its --budget is undecided and does not "
                                   "pass) or if --model/--name select nothing.")
    parser.add_argument("--model", action="append", metavar="MODEL",
                        help="only this model (shipped name or TOML path); repeatable")
    parser.add_argument("--name", metavar="PATTERN", help="only obligations whose name matches (glob)")
    parser.add_argument("--json", action="store_true",
                        help="print {results, summary} as JSON (docs/schemas/check.schema.json)")
    add_budget_argument(parser, "per obligation")
    parser.set_defaults(run=run)


def all_obligations(models=None):
    """The obligations ``symrep check`` runs: of ``models`` by kind, or of every application."""
    return obligations(APPLICATIONS, models)


def selected(models, pattern):
    """The obligations of ``models`` whose name matches ``pattern``; raises
    :class:`~symrep.errors.NotProvedError` naming the filter when that is none."""
    pending = all_obligations(models)
    if pattern:
        pending = [o for o in pending if fnmatch.fnmatch(o.name, pattern)]
    if not pending:
        filters = ([f"--model {m}" for m in models or []]) + ([f"--name {pattern!r}"] if pattern else [])
        raise NotProvedError(f"check: no obligation matches {' '.join(filters) or 'the selection'}")
    return pending


def summary(results, seconds):
    """``{status: count for SUMMARY_STATUSES, "total", "passed", "seconds"}`` of a run."""
    counts = {status: sum(r.status == status for r in results) for status in SUMMARY_STATUSES}
    return {**counts, "total": len(results), "passed": sum(r.status in PASSING for r in results),
            "seconds": round(seconds, 3)}


def summary_line(counts):
    """``12 proved, 1 refuted as expected, 0 refuted, 0 undecided, 0 error in 3.2 s``."""
    parts = [f"{counts[status]} {status.replace('-', ' ')}" for status in SUMMARY_STATUSES]
    return f"{', '.join(parts)} ({counts['total']} obligations) in {counts['seconds']:.1f} s"


def run(args):
    start = time.perf_counter()
    pending = selected(args.model, args.name)
    results = []
    with progress_bar("proof obligations", len(pending)) as advance:
        for obligation in pending:
            results.append(discharge(obligation, args.budget))
            advance(f"{obligation.model}/{obligation.name}")
    counts = summary(results, time.perf_counter() - start)
    if args.json:
        print_json({"results": [r.as_json() for r in results], "summary": counts})
    else:
        rows = []
        for r in results:
            passing = r.status in PASSING
            rows.append([r.model, r.name, Text(r.status, style="green" if passing else "red"), f"{r.seconds:.3f}",
                         r.detail if passing else f"{r.detail} residual: {r.residual}"])
        print_table(["model", "obligation", "status", "seconds", "detail"], rows)
        ok = counts["passed"] == counts["total"]
        stdout.print(Text(summary_line(counts), style="green" if ok else "red"), soft_wrap=True)
    return 0 if all(r.status in PASSING for r in results) else 1
