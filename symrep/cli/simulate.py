"""``symrep simulate TARGET``: run one paper's closed-loop reproduction and report it.

Targets are listed in :data:`SIMULATIONS` as ``"name": "module:function"``; adding a target is one
line. The function is called as ``function(out_dir=Path | None, params={str: str})`` and returns a
JSON-serialisable ``dict`` (printed as is with ``--json``). Two optional keys are rendered for
people: ``"tables"``, a list of ``{"title": str, "columns": [str], "rows": [[...]]}``, and
``"plots"``, a list of PNG paths written under ``out_dir``. ``params`` holds the ``--param KEY=VALUE``
pairs verbatim; the target validates them and raises :class:`symrep.errors.SymrepError` naming the
key and its valid range (and refuses keys it does not know).
"""

import importlib
from pathlib import Path

from rich.table import Table

from symrep.cli.output import print_json, stderr, stdout
from symrep.errors import SymrepError

# target -> "module:function" (see the module docstring for the contract)
SIMULATIONS = {
    "seed000": "symrep.apps.fuzzy_repetitive.reproduction:simulate",
    "seed002": "symrep.apps.nonlinear_repetitive.reproduction:simulate",
    "seed001": "symrep.apps.hinf_pid.reproduction:simulate",
}

DEFAULT_OUT = Path("out")


def register(subparsers):
    parser = subparsers.add_parser("simulate", help="run a paper's closed-loop reproduction",
                                   description="Simulate one seed paper's closed loop and report the "
                                   "figures next to the paper's; plots go to --out.")
    parser.add_argument("target", choices=sorted(SIMULATIONS), help="which reproduction")
    parser.add_argument("--json", action="store_true", help="print the result document as JSON")
    parser.add_argument("--out", type=Path, default=None,
                        help="folder for plots (default: out/TARGET/)")
    parser.add_argument("--no-plots", action="store_true", help="write no plots")
    parser.add_argument("--param", action="append", default=[], metavar="KEY=VALUE",
                        help="target-specific setting, repeatable (see docs/<target>.md)")
    parser.add_argument("--scheduler", metavar="ADDRESS",
                        help="Dask scheduler of an existing cluster (tcp://HOST:PORT) for targets that "
                        "run sweeps (seed001); default: a local cluster. Same as --param scheduler=ADDRESS")
    parser.set_defaults(run=run)


def resolve(target):
    """The callable registered for ``target``."""
    if target not in SIMULATIONS:
        raise SymrepError(f"simulate: target must be one of {sorted(SIMULATIONS)} (got {target!r})")
    module, _, function = SIMULATIONS[target].partition(":")
    return getattr(importlib.import_module(module), function)


def parse_params(pairs):
    """``["k=v", ...]`` -> ``{"k": "v"}``; a malformed pair is an error naming it."""
    params = {}
    for pair in pairs:
        key, sep, value = pair.partition("=")
        if not sep or not key:
            raise SymrepError(f"--param: must be KEY=VALUE (got {pair!r})")
        params[key] = value
    return params


def _print_tables(document):
    for spec in document.get("tables", []):
        table = Table(*spec["columns"], title=spec.get("title"))
        for row in spec["rows"]:
            table.add_row(*[str(cell) for cell in row])
        stdout.print(table)
    for path in document.get("plots", []):
        stdout.print(f"plot: {path}")


def run(args):
    simulate = resolve(args.target)
    out_dir = None if args.no_plots else (args.out or DEFAULT_OUT / args.target)
    params = parse_params(args.param)
    if args.scheduler is not None:
        if "scheduler" in params:
            raise SymrepError("simulate: give the scheduler once (--scheduler or --param scheduler=...)")
        params["scheduler"] = args.scheduler
    document = simulate(out_dir=out_dir, params=params)
    if args.json:
        print_json(document)
    else:
        _print_tables(document)
        if "tables" not in document:
            print_json(document)
    stderr.print(f"simulate {args.target}: done")
    return 0
