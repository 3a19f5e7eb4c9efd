"""``symrep derive MODEL``: derive a model symbolically and print the result."""

import sympy as sp

from symrep.cli.output import add_budget_argument, print_json, stderr, stdout
from symrep.kinds import kind_of
from symrep.models import load_model
from symrep.proofs.obligation import BudgetExceeded, time_budget


def register(subparsers):
    parser = subparsers.add_parser("derive", help="derive a model symbolically and print it",
                                   description="Derive a model (shipped name or TOML path) and print "
                                   "its symbolic quantities, parameters as symbols or, with --numeric, "
                                   "as the model's values.")
    parser.add_argument("model", help="shipped model name or path to a TOML file")
    parser.add_argument("--numeric", action="store_true", help="substitute the parameter values")
    parser.add_argument("--json", action="store_true", help="print as JSON (expressions as strings)")
    add_budget_argument(parser, "of the derivation")
    parser.set_defaults(run=run)


def run(args):
    model = load_model(args.model)
    try:
        with time_budget(args.budget):
            quantities, parameters = kind_of(args.model).describe(args.model, numeric=args.numeric)
    except BudgetExceeded as exc:
        stderr.print(f"symrep: derive {model.name}: undecided ({exc})", markup=False, highlight=False)
        return 1
    if args.json:
        print_json({"model": model.name, "kind": model.kind, "parameters": parameters,
                    "quantities": {k: sp.sstr(v) for k, v in quantities.items()}})
        return 0
    stdout.print(f"[bold]{model.name}[/] ({model.kind}): {model.description}")
    for name, value in quantities.items():
        stdout.print(f"\n[bold]{name}[/] =")
        stdout.print(sp.pretty(value, use_unicode=True, wrap_line=False), soft_wrap=True, highlight=False)
    stdout.print("\nparameters: " + ", ".join(f"{k} = {v:g}" for k, v in parameters.items()))
    return 0
