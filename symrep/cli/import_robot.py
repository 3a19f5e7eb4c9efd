"""``symrep import robot.urdf``: a URDF serial chain as a symrep TOML model (read by pinocchio)."""

import sys
from pathlib import Path

from symrep.cli.output import print_json
from symrep.errors import SymrepError


def register(subparsers):
    parser = subparsers.add_parser(
        "import", help="import a URDF serial chain as a TOML model",
        description="Read a URDF with pinocchio (fixed joints merged), keep the chain to --tip, lock "
        "the rest, and write the model as TOML (to stdout without -o). Exit 2 on an invalid URDF.")
    parser.add_argument("urdf", type=Path, help="URDF file")
    parser.add_argument("-o", "--output", type=Path, help="TOML file to write (atomically)")
    parser.add_argument("--tip", metavar="FRAME", help="end-effector frame; joints not moving it are locked")
    parser.add_argument("--lock", action="append", default=[], metavar="JOINT=VALUE",
                        help="lock a joint at VALUE (rad or m); repeatable")
    parser.add_argument("--name", help="model name (a C identifier; default from the URDF)")
    parser.add_argument("--gravity", type=float, nargs=3, metavar=("GX", "GY", "GZ"),
                        help="gravity in m/s^2 (default pinocchio's 0 0 -9.81)")
    parser.add_argument("--keep-angles", action="store_true",
                        help="do not round placement angles within 1e-9 rad of k pi/2")
    parser.add_argument("--json", action="store_true",
                        help="print the model (document and TOML text) as JSON instead of the TOML "
                        "(docs/schemas/import.schema.json); with -o the file is written as well")
    parser.set_defaults(run=run)


def parse_locks(pairs):
    """``["j=0.5"]`` -> ``{"j": 0.5}``, each value a finite number."""
    locks = {}
    for pair in pairs:
        joint, sep, value = pair.partition("=")
        try:
            number = float(value)
        except ValueError:
            number = float("nan")
        if not sep or not joint or number != number or number in (float("inf"), float("-inf")):
            raise SymrepError(f"--lock: must be JOINT=VALUE with a finite number (got {pair!r})")
        locks[joint] = number
    return locks


def import_text(urdf, tip=None, locks=None, name=None, gravity=None, exact_angles=True):
    """The TOML text of a URDF's chain, validated by loading it back (nothing written)."""
    return imported_model(urdf, tip, locks, name, gravity, exact_angles)[1]


def imported_model(urdf, tip=None, locks=None, name=None, gravity=None, exact_angles=True):
    """``(document, text)``: the model document of a URDF's chain (as its TOML parses) and its TOML
    text, validated by loading it back (nothing written)."""
    from symrep.models.serial_chain import parse_serial_chain
    from symrep.models.toml_text import toml_text
    from symrep.models.urdf_import import urdf_document

    document = urdf_document(urdf, tip=tip, locks=locks, name=name, gravity=gravity, exact_angles=exact_angles)
    parse_serial_chain(document, str(urdf))
    lock_text = ", ".join(f"{k}={v!r}" for k, v in sorted((locks or {}).items())) or "none"
    header = (f"Imported by `symrep import` from {Path(urdf).name} (pinocchio's URDF parser; fixed joints\n"
              f"merged). Tip frame: {document['frames'][0]['name']}; locked joints: {lock_text} and any "
              "joint off the path to the tip (at 0).\nLengths m, angles rad, masses kg, inertias kg m^2 "
              "about the CoM in the joint frame.")
    return document, toml_text(document, header)


def run(args):
    locks = parse_locks(args.lock)
    document, text = imported_model(args.urdf, tip=args.tip, locks=locks, name=args.name,
                                    gravity=args.gravity, exact_angles=not args.keep_angles)
    if args.output is not None:
        from symrep.codegen.files import write_atomically

        write_atomically(args.output, text)
        print(f"wrote {args.output}", file=sys.stderr)
    if args.json:
        print_json({"urdf": str(args.urdf), "output": None if args.output is None else str(args.output),
                    "name": document["model"]["name"], "tip": document["frames"][0]["name"],
                    "joints": [joint["name"] for joint in document["joints"]], "locked": locks,
                    "model": document, "toml": text})
    elif args.output is None:
        sys.stdout.write(text)
    return 0
