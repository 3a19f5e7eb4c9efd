"""``symrep simulate TARGET``: run one paper's closed-loop reproduction and report it.

Targets are the applications (:data:`symrep.apps.APPLICATIONS`) with a ``simulate``; former names
(``seed000`` ...) are accepted as hidden aliases. It is called as
``simulate(out_dir=Path | None, params={str: str}, progress=progress_bar)`` and returns a
JSON-serialisable ``dict`` (printed as is with ``--json``). Two optional keys are rendered for
people: ``"tables"``, a list of ``{"title": str, "columns": [str], "rows": [[...]]}``, and
``"plots"``, a list of PNG paths written under ``out_dir``. ``params`` holds the ``--param KEY=VALUE``
pairs verbatim; the target validates them and raises :class:`symrep.errors.SymrepError` naming the
key and its valid range (and refuses keys it does not know).
"""

import argparse
from pathlib import Path

from symrep.application import find
from symrep.apps import APPLICATIONS
from symrep.cli.output import print_json, print_table, progress_bar, stderr, stdout
from symrep.errors import SymrepError

DEFAULT_OUT = Path("out")


def targets():
    """``{CLI name: Application}`` of the applications with a reproduction."""
    return {app.cli_name: app for app in APPLICATIONS if app.simulate is not None}


def _target(text):
    """argparse type: a target or a former alias, as the application's CLI name."""
    try:
        app = find([a for a in APPLICATIONS if a.simulate is not None], text)
    except SymrepError as exc:
        raise argparse.ArgumentTypeError(f"target {exc}") from None
    return app.cli_name


def register(subparsers):
    parser = subparsers.add_parser("simulate", help="run a paper's closed-loop reproduction",
                                   description="Simulate one paper's closed loop and report the "
                                   "figures next to the paper's; plots go to --out.")
    parser.add_argument("target", type=_target, metavar="{" + ",".join(sorted(targets())) + "}",
                        help="which reproduction")
    parser.add_argument("--json", action="store_true", help="print the result document as JSON")
    parser.add_argument("--out", type=Path, default=None,
                        help="folder for plots (default: out/TARGET/)")
    parser.add_argument("--no-plots", action="store_true", help="write no plots")
    parser.add_argument("--param", action="append", default=[], metavar="KEY=VALUE",
                        help="target-specific setting, repeatable (see docs/apps/<target>.md)")
    parser.add_argument("--scheduler", metavar="ADDRESS",
                        help="Dask scheduler of an existing cluster (tcp://HOST:PORT) for targets that "
                        "run sweeps (hinf-pid); default: a local cluster. Same as --param scheduler=ADDRESS")
    parser.set_defaults(run=run)


def resolve(target):
    """The ``simulate`` callable of ``target`` (CLI name or former alias)."""
    return targets()[_target(target)].simulate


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
        print_table(spec["columns"], spec["rows"], title=spec.get("title"))
    for path in document.get("plots", []):
        stdout.print(f"plot: {path}", soft_wrap=True, markup=False, highlight=False)


def run(args):
    simulate = resolve(args.target)
    out_dir = None if args.no_plots else (args.out or DEFAULT_OUT / args.target)
    params = parse_params(args.param)
    if args.scheduler is not None:
        if "scheduler" in params:
            raise SymrepError("simulate: give the scheduler once (--scheduler or --param scheduler=...)")
        params["scheduler"] = args.scheduler
    document = simulate(out_dir=out_dir, params=params, progress=progress_bar)
    if args.json:
        print_json(document)
    else:
        _print_tables(document)
        if "tables" not in document:
            print_json(document)
    stderr.print(f"simulate {args.target}: done")
    return 0
