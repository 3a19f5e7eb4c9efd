"""``symrep derive MODEL``: derive a model symbolically and print the result."""

from rich.text import Text

from symrep.cli.output import add_budget_argument, number_text, pretty_text, print_json, stdout
from symrep.errors import NotProvedError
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
    parser.add_argument("--json", action="store_true",
                        help="print as JSON: matrices {shape, rows} of numbers or {shape, expressions} "
                        "of expression text (docs/schemas/derive.schema.json)")
    add_budget_argument(parser, "of the derivation")
    parser.set_defaults(run=run)


def run(args):
    model = load_model(args.model)
    try:
        with time_budget(args.budget):
            quantities, parameters = kind_of(args.model).describe(args.model, numeric=args.numeric)
    except BudgetExceeded as exc:
        raise NotProvedError(f"derive {model.name}: undecided ({exc})") from None
    if args.json:
        print_json({"model": model.name, "kind": model.kind, "numeric": args.numeric,
                    "parameters": parameters, "quantities": quantities})
        return 0
    # Text, not markup: the description comes from the model file ("[/]" in it is no style).
    stdout.print(Text.assemble((model.name, "bold"), f" ({model.kind}): {model.description}"),
                 soft_wrap=True, highlight=False)
    for name, value in quantities.items():
        stdout.print(Text.assemble("\n", (name, "bold"), " ="), soft_wrap=True, highlight=False)
        stdout.print(pretty_text(value), soft_wrap=True, highlight=False, markup=False)
    stdout.print("\nparameters: " + ", ".join(f"{k} = {number_text(v)}" for k, v in parameters.items()),
                 soft_wrap=True, highlight=False, markup=False)
    return 0
