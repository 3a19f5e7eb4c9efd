"""Entry point of the ``symrep`` console script."""

import argparse
import importlib
import sys
import warnings

from symrep import __version__
from symrep.errors import SymrepError

# Each module exposes ``register(subparsers)``; its parser sets ``run=callable(args) -> int``.
COMMAND_MODULES = [
    "symrep.cli.derive",
    "symrep.cli.check",
    "symrep.cli.emit",
    "symrep.cli.demo",
    "symrep.cli.simulate",
    "symrep.cli.zpetc",
    "symrep.cli.assumptions",
    "symrep.cli.kinematics",
    "symrep.cli.import_robot",
]


def build_parser():
    """The argument parser with every verb registered."""
    parser = argparse.ArgumentParser(
        prog="symrep",
        description="Derive, prove and emit the models and controllers of three control papers.")
    parser.add_argument("--version", action="version", version=f"symrep {__version__}")
    subparsers = parser.add_subparsers(title="verbs", metavar="VERB", required=True)
    for module in COMMAND_MODULES:
        importlib.import_module(module).register(subparsers)
    return parser


def _show_warning(message, category, filename, lineno, file=None, line=None):
    """Warnings as one line, ``symrep: warning: ...`` (no source location: they are about inputs)."""
    print(f"symrep: warning: {message}", file=sys.stderr if file is None else file)


def main(argv=None):
    """Parse ``argv`` and run the verb; returns the process exit code."""
    warnings.showwarning = _show_warning
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return int(args.run(args) or 0)
    except SymrepError as exc:
        print(f"symrep: error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
