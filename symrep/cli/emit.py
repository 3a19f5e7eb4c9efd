"""``symrep emit``: regenerate the CasADi functions, C library and manifest.

``symrep emit --all`` writes the committed tree (every application's models and units, in
registry order); ``symrep emit MODEL [MODEL ...] --out DIR`` the units of any models (shipped
names or TOML paths, by their kind); ``--unit APP`` adds an application's own units.

The output folder is checked, locked and staged before anything is derived, and the new tree
replaces the old one as a whole (symrep.codegen.files): an interrupted emit leaves the old tree,
and files symrep did not write are kept.
"""

from pathlib import Path

from symrep.application import build_units, committed_units, renames
from symrep.apps import APPLICATIONS
from symrep.cli.output import print_json, progress_bar, stderr
from symrep.codegen.emit import render_tree
from symrep.codegen.files import output_folder, read_tree
from symrep.codegen.selection import unit_options
from symrep.errors import SymrepError
from symrep.kinds import emission_units

DEFAULT_OUT = Path(__file__).resolve().parents[2] / "generated"


def register(subparsers):
    parser = subparsers.add_parser("emit", help="generate CasADi functions and C into generated/",
                                   description="Render every emission unit in memory, write the tree "
                                   "into a sibling folder and swap it in as a whole. Only files listed "
                                   "in the folder's symrep manifest.json are replaced or removed. "
                                   "Deterministic: the same bytes every run.")
    parser.add_argument("models", nargs="*", metavar="MODEL",
                        help="shipped model name or path to a TOML or URDF file; its kind's units are emitted")
    parser.add_argument("--all", action="store_true", help="emit every unit (the committed tree)")
    parser.add_argument("--unit", action="append", default=[], choices=_application_units(),
                        help="also emit this application's own units (controllers, loops)")
    parser.add_argument("--out", type=Path, default=DEFAULT_OUT, help="output folder (default: generated/)")
    parser.add_argument("--force", action="store_true",
                        help="write into a non-empty folder that has no symrep manifest "
                        "(its files are kept; a name clash is still refused)")
    parser.add_argument("--precision", choices=("double", "single"), default="double",
                        help="scalar type of the emitted C: single = float ports, literals and "
                        "sinf/cosf (serial_chain, motion_simulator and nonlinear_class models, --unit hinf_pid, "
                        "--unit fuzzy_repetitive); default double")
    parser.add_argument("--functions", metavar="F1,F2",
                        help="with one MODEL: emit only these functions and what they call, "
                        "e.g. inverse_kinematics,forward_dynamics")
    parser.add_argument("--check", action="store_true",
                        help="write nothing; exit 1 if the output folder differs from a fresh emit")
    parser.add_argument("--json", action="store_true",
                        help="print what was written (or, with --check, what differs) as JSON "
                        "(docs/schemas/emit.schema.json)")
    parser.set_defaults(run=run)


def _application_units():
    return [app.name for app in APPLICATIONS if app.units is not None]


def _selected(args):
    """``([(label, build() -> EmitUnit or [EmitUnit])], renamed_from)`` for the arguments (nothing
    derived yet)."""
    functions = _functions(args)
    if args.all:
        if args.models or args.unit:
            raise SymrepError("emit: --all emits the committed tree; give no MODEL or --unit with it")
        if args.precision != "double":
            raise SymrepError("emit: the committed tree is double; give --precision with a MODEL or --unit")
        return committed_units(APPLICATIONS), renames(APPLICATIONS)
    if not args.models and not args.unit:
        raise SymrepError("emit: give --all, a MODEL (shipped name, .toml or .urdf path) or --unit APP")
    apps = {app.name: app for app in APPLICATIONS}

    entries = [(ref, lambda ref=ref: emission_units(ref, args.precision, functions))
               for ref in dict.fromkeys(args.models)]
    for name in args.unit:
        app = apps[name]
        entries.append((name, lambda app=app, name=name: app.units(
            **unit_options(f"unit {name}", args.precision, None, app.unit_precisions))))
    return entries, None


def _functions(args):
    """The names of ``--functions`` (None without it), checked against the other arguments."""
    if args.functions is None:
        return None
    if args.all or args.unit or len(args.models) != 1:
        raise SymrepError("emit: --functions needs exactly one MODEL (and no --all or --unit)")
    functions = [name.strip() for name in args.functions.split(",") if name.strip()]
    if not functions:
        raise SymrepError("emit: --functions: give at least one function name")
    return functions


def run(args):
    entries, renamed_from = _selected(args)
    if not args.all and args.out.resolve() == DEFAULT_OUT and not args.check:
        raise SymrepError("emit: a partial emit would replace the committed generated/; pass --out DIR")
    if args.check:
        return _check(args.out, _render(entries, renamed_from), args.json)
    with output_folder(args.out, force=args.force) as folder:   # fails fast, before deriving
        files = _render(entries, renamed_from)
        removed = folder.commit(files)
    stderr.print(f"wrote {len(files)} files to {args.out}"
                 + (f", removed {len(removed)} stale" if removed else ""))
    if args.json:
        print_json({"mode": "write", "out": str(args.out), "files": sorted(files), "removed": removed,
                    "casadi_functions": casadi_function_count(files)})
    return 0


def casadi_function_count(files):
    """The number of CasADi functions in an emitted tree ``{relative path: content}``."""
    return sum(1 for name in files if name.startswith("casadi/"))


def _render(entries, renamed_from):
    """Derive the units (one step per model or application), then render them (one step per
    unit: a model may yield several units, so the second total is known only after the first)."""
    with progress_bar("deriving", len(entries)) as advance:
        units = build_units(entries, progress=advance)
    with progress_bar("emitting", len(units)) as advance:
        return render_tree(units, progress=advance, renamed_from=renamed_from)


def _check(out, files, as_json=False):
    existing = read_tree(out)
    expected = {k: (v.encode() if isinstance(v, str) else v) for k, v in files.items()}
    stale = sorted(k for k in expected if existing.get(k) != expected[k])
    extra = sorted(k for k in existing if k not in expected and k.split("/", 1)[0] in ("c", "casadi", "target"))
    for path in stale:
        stderr.print(f"[red]stale:[/] {path}")
    for path in extra:
        stderr.print(f"[red]not generated by symrep:[/] {path}")
    if as_json:
        print_json({"mode": "check", "out": str(out), "up_to_date": not (stale or extra), "files": sorted(files),
                    "stale": stale, "extra": extra})
    if stale or extra:
        stderr.print(f"{out} is stale: run `symrep emit --all` and commit the result")
        return 1
    stderr.print(f"{out}: up to date ({len(files)} files)")
    return 0
