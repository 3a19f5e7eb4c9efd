"""Entry point of the ``symrep`` console script.

Exit codes (README.md, "Exit codes"): 0 ok; 1 a check or assumption not proved; 2 usage or invalid
model (also an output place that cannot be written); 3 domain (e.g. an unreachable pose);
130 interrupted (Ctrl-C). Anything a user can cause ends in one line per problem on stderr,
never a traceback; with ``--json`` the same problems are also printed on stdout as one
``{"error": {...}}`` document (:func:`symrep.cli.output.error_document`).
"""

import argparse
import importlib
import os
import sys
import warnings

from symrep import __version__
from symrep.cli.output import error_document, print_json
from symrep.errors import DomainError, NotProvedError, SymrepError

EXIT_OK, EXIT_NOT_PROVED, EXIT_USAGE, EXIT_DOMAIN, EXIT_INTERRUPTED = 0, 1, 2, 3, 130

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


class _UsageError(Exception):
    """Raised by :class:`_ArgumentParser` instead of exiting, so that ``main`` can also print it as JSON."""

    def __init__(self, parser, message):
        super().__init__(message)
        self.parser = parser


class _UsageProblem(str):
    """An argparse message; ``field`` is the option it names (``argument --budget: ...``), if any."""

    @property
    def field(self):
        head, sep, _ = self.partition(": ")
        return head.removeprefix("argument ") if sep and head.startswith("argument ") else None


class _ArgumentParser(argparse.ArgumentParser):
    """argparse whose usage errors reach :func:`main` (subparsers inherit the class)."""

    def error(self, message):
        raise _UsageError(self, message)


def build_parser():
    """The argument parser with every verb registered."""
    parser = _ArgumentParser(
        prog="symrep",
        description="Derive, prove and emit the models and controllers of three control papers.",
        epilog="exit codes: 0 ok, 1 a check or assumption not proved, 2 usage or invalid model, "
               "3 domain (e.g. unreachable pose), 130 interrupted")
    parser.add_argument("--version", action="version", version=f"symrep {__version__}")
    subparsers = parser.add_subparsers(title="verbs", metavar="VERB", required=True)
    for module in COMMAND_MODULES:
        importlib.import_module(module).register(subparsers)
    return parser


def _os_error_line(exc):
    where = exc.filename if exc.filename is not None else ""
    reason = exc.strerror or exc.__class__.__name__
    return f"{where}: {reason}" if where else reason


def _raised_by_the_toml_parser(exc):
    """True when ``exc`` was raised inside tomllib (a model file it cannot read: not UTF-8, or an
    integer beyond Python's digit limit), whatever the model loader did with it."""
    frame = exc.__traceback__
    while frame is not None:
        if frame.tb_frame.f_globals.get("__name__", "").startswith("tomllib"):
            return True
        frame = frame.tb_next
    return False


class _Failure:
    """Prints a failure: one line per problem on stderr and, with ``--json``, the error document."""

    def __init__(self, argv):
        self.json = "--json" in argv   # until the arguments are parsed

    def __call__(self, problems, code, document=None):
        """``document``: the verb's partial result (e.g. an unreachable pose's legs), printed as one
        JSON document together with the error object."""
        for line in problems:
            # One line per problem: a newline inside a message would look like a second problem.
            print("symrep: error: " + " ".join(str(line).split()), file=sys.stderr)
        if self.json:
            print_json({**(document or {}), **error_document(problems, code)})
        return code


def _show_warning(message, category, filename, lineno, file=None, line=None):
    """Warnings as one line, ``symrep: warning: ...`` (no source location: they are about inputs)."""
    print("symrep: warning: " + " ".join(str(message).split()), file=sys.stderr if file is None else file)


def error_problems(exc):
    """The problems of a symrep error: the ones it carries (``errors``), else itself."""
    problems = getattr(exc, "errors", None)
    if isinstance(problems, (list, tuple)) and problems:
        return list(problems)
    return [exc]


def main(argv=None):
    """Parse ``argv`` and run the verb; returns the process exit code (see the module docstring).

    A usage error exits (``SystemExit(2)``) after argparse's usage and message on stderr.
    """
    warnings.showwarning = _show_warning
    argv = sys.argv[1:] if argv is None else list(argv)
    fail = _Failure(argv)
    try:
        parser = build_parser()
        try:
            args = parser.parse_args(argv)
        except _UsageError as exc:
            exc.parser.print_usage(sys.stderr)
            print(f"{exc.parser.prog}: error: {exc}", file=sys.stderr)
            if fail.json:
                print_json(error_document([_UsageProblem(str(exc))], EXIT_USAGE))
            raise SystemExit(EXIT_USAGE) from None
        fail.json = bool(getattr(args, "json", False))
        return int(args.run(args) or 0)
    except KeyboardInterrupt:
        print("symrep: interrupted; nothing written", file=sys.stderr)
        if fail.json:
            print_json(error_document(["interrupted; nothing written"], EXIT_INTERRUPTED))
        return EXIT_INTERRUPTED
    except NotProvedError as exc:
        return fail(error_problems(exc), EXIT_NOT_PROVED)
    except DomainError as exc:
        return fail(error_problems(exc), EXIT_DOMAIN, getattr(exc, "document", None))
    except SymrepError as exc:
        return fail(error_problems(exc), EXIT_USAGE)
    except OSError as exc:
        # E.g. an output place that is read-only or vanished mid-run: the user's to fix.
        return fail([_os_error_line(exc)], EXIT_USAGE)
    except RecursionError:
        return fail(["input nested too deeply to process"], EXIT_USAGE)
    except ValueError as exc:
        if not _raised_by_the_toml_parser(exc):
            raise   # a bug, not an input: keep the traceback
        return fail([f"model file is not readable TOML: {exc}"], EXIT_USAGE)


def entry(argv=None):
    """The ``symrep`` console script: :func:`main` on ``argv``, then exit with its code.

    After Ctrl-C the process leaves through ``os._exit(130)`` once the streams are flushed (every
    cleanup has already run while the interrupt unwound): CPython 3.11 remembers a
    KeyboardInterrupt that passed through a nested ``eval``/``exec`` of a string (SymPy and mpmath
    run some) even when it was caught later, and would end the process by SIGINT (exit -2) at
    shutdown instead of with the documented 130.
    """
    code = main(argv)
    if code == EXIT_INTERRUPTED:
        sys.stdout.flush()
        sys.stderr.flush()
        os._exit(code)
    sys.exit(code)


if __name__ == "__main__":
    entry()
