"""``symrep check``: discharge the proof obligations and report each with its status and time."""

import fnmatch

from rich.table import Table

from symrep.application import obligations
from symrep.apps import APPLICATIONS
from symrep.cli.output import add_budget_argument, print_json, progress_bar, stdout
from symrep.proofs.obligation import PASSING, discharge


def register(subparsers):
    parser = subparsers.add_parser("check", help="run the proof obligations (exact symbolic checks)",
                                   description="Run every proof obligation; exit 1 if any is not "
                                   "proved (errata confirmed wrong count as passing; an obligation "
                                   "past its --budget is undecided and does not pass).")
    parser.add_argument("--model", action="append", metavar="MODEL",
                        help="only this model (shipped name or TOML path); repeatable")
    parser.add_argument("--name", metavar="PATTERN", help="only obligations whose name matches (glob)")
    parser.add_argument("--json", action="store_true", help="print the results as JSON")
    add_budget_argument(parser, "per obligation")
    parser.set_defaults(run=run)


def all_obligations(models=None):
    """The obligations ``symrep check`` runs: of ``models`` by kind, or of every application."""
    return obligations(APPLICATIONS, models)


def run(args):
    pending = all_obligations(args.model)
    if args.name:
        pending = [o for o in pending if fnmatch.fnmatch(o.name, args.name)]
    results = []
    with progress_bar("proof obligations", len(pending)) as advance:
        for obligation in pending:
            results.append(discharge(obligation, args.budget))
            advance(f"{obligation.model}/{obligation.name}")
    if args.json:
        print_json([r.as_json() for r in results])
    else:
        table = Table("model", "obligation", "status", "seconds", "detail")
        for r in results:
            colour = "green" if r.status in PASSING else "red"
            table.add_row(r.model, r.name, f"[{colour}]{r.status}[/]", f"{r.seconds:.3f}",
                          r.detail if r.status in PASSING else f"{r.detail} residual: {r.residual}")
        stdout.print(table)
    return 0 if all(r.status in PASSING for r in results) else 1
