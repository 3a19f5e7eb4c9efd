"""``symrep assumptions MODEL``: check assumptions 1-4 and the gain conditions of Seo & Lee's
Theorem 1 for a ``nonlinear_class`` model and say how each was checked (exact, interval, sampled).

Exit status: 0 when every checkable assumption is verified, 1 when one is violated or
inconclusive (the report names it), 2 on a bad model file.
"""

from rich.text import Text

from symrep.cli.output import print_json, print_table, progress_bar, stdout
from symrep.errors import SymrepError
from symrep.models import load_model

_COLOURS = {"verified": "green", "violated": "red", "inconclusive": "yellow", "not checked": "yellow",
            "note": "blue"}


def register(subparsers):
    parser = subparsers.add_parser("assumptions", help="check Seo & Lee's assumptions 1-4 for a model",
                                   description="Check assumptions 1-4 of Seo & Lee (Lipschitz f, g; "
                                   "bounds on g and g-dot; periodic x_d; bounded u_d) and the gain "
                                   "conditions of (7) over the model's region; each line says how.")
    parser.add_argument("model", help="shipped model name or TOML path (kind nonlinear_class)")
    parser.add_argument("--json", action="store_true", help="print the report as JSON")
    parser.set_defaults(run=run)


def run(args):
    # Imported here so that other verbs do not pay for python-control / mpmath at start-up.
    from symrep.proofs.nonlinear_class_assumptions import check_assumptions, satisfied

    model = load_model(args.model)
    if model.kind != "nonlinear_class":
        raise SymrepError(f"assumptions: model must be of kind nonlinear_class (got {model.kind!r})")
    with progress_bar("assumption checks", 1) as advance:
        checks = check_assumptions(model)
        advance(model.name)
    ok = satisfied(checks)
    if args.json:
        print_json({"model": model.name, "satisfied": ok, "checks": [c.as_json() for c in checks]})
    else:
        print_table(["check", "assumption", "claim", "method", "status", "detail"],
                    [[c.name, c.assumption, c.claim, c.method, Text(c.status, style=_COLOURS.get(c.status, "white")),
                      c.detail] for c in checks],
                    title=f"{model.name}: assumptions of Theorem 1 on the region")
        stdout.print(Text("all checkable assumptions hold", style="green") if ok
                     else Text("an assumption is violated or undecided (see above)", style="red"), soft_wrap=True)
    return 0 if ok else 1
