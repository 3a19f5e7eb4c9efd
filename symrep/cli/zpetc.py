"""``symrep zpetc``: discretise a plant, design its feedforward (perfect tracking or ZPETC) and
report N2, the uncancelled zeros and the admissible repetitive gain range."""

import sympy as sp

from symrep.cli.output import print_json, print_table


def register(subparsers):
    parser = subparsers.add_parser(
        "zpetc", help="feedforward (perfect tracking / ZPETC) and k_r range for a plant",
        description="Continuous plant: --num/--den in descending powers of s, discretised exactly "
        "with a zero-order hold at --dt. With --discrete: --num/--den in ascending powers of z^-1 "
        "(leading zeros of num are the delay). Prints the discrete plant, the causal feedforward "
        "(G_f G_s z^N2 is the tracking transfer), N2, the uncancelled zeros and the admissible k_r.")
    parser.add_argument("--num", type=float, nargs="+", required=True, help="numerator coefficients")
    parser.add_argument("--den", type=float, nargs="+", required=True, help="denominator coefficients")
    parser.add_argument("--dt", type=float, required=True, help="sampling period, s (> 0)")
    parser.add_argument("--discrete", action="store_true", help="num/den are in z^-1 already")
    parser.add_argument("--radius", type=float, default=1.0,
                        help="zeros of modulus >= radius are not cancelled (default 1)")
    parser.add_argument("--q-order", type=int, default=0,
                        help="binomial zero-phase q-filter order for the k_r range (default 0: q = 1)")
    parser.add_argument("--json", action="store_true", help="print JSON")
    parser.set_defaults(run=run)


def design(num, den, dt, discrete=False, radius=1.0, q_order=0):
    """The JSON document of ``symrep zpetc`` (every polynomial ascending in z^-1)."""
    # Imported here: python-control costs ~0.8 s to import, which every other verb would pay.
    from symrep.control.discretisation import continuous_plant, discrete_plant, zoh_discretise
    from symrep.control.feedforward import design_feedforward
    from symrep.control.repetitive import admissible_gain_range, zero_phase_lowpass

    if discrete:
        plant = discrete_plant(num, den, dt)
    else:
        plant, _ = zoh_discretise(continuous_plant(num, den), dt)
    ff = design_feedforward(plant, radius)
    gain_range = admissible_gain_range(ff, q=zero_phase_lowpass(q_order))
    p_num, p_den = plant.numeric()
    f_num, f_den = ff.numeric()
    zeros = [complex(sp.N(r, 30)) for r in ff.unstable_zeros]
    return {
        "plant": {"num": p_num.tolist(), "den": p_den.tolist(), "delay": plant.delay, "dt": dt},
        "feedforward": {"num": f_num.tolist(), "den": f_den.tolist(), "method": ff.method},
        "preview": ff.preview,
        "unstable_zeros": [z.real if z.imag == 0 else [z.real, z.imag] for z in zeros],
        "kr_range": [gain_range.lo, gain_range.hi] if not gain_range.empty else None,
        "kr_range_binding_omega": [gain_range.omega_lo, gain_range.omega_hi],
    }


def _poly_text(coefficients):
    terms = []
    for i, c in enumerate(coefficients):
        terms.append(f"{c:.6g}" + ("" if i == 0 else f" z^-{i}"))
    return " + ".join(terms).replace("+ -", "- ")


def _zero_text(zero):
    """A zero of :func:`design` (real, or ``[re, im]``) as ``%.6g`` text."""
    return f"{zero:.6g}" if isinstance(zero, float) else f"{zero[0]:.6g}{zero[1]:+.6g}j"


def run(args):
    document = design(args.num, args.den, args.dt, args.discrete, args.radius, args.q_order)
    if args.json:
        print_json(document)
        return 0
    plant, ff = document["plant"], document["feedforward"]
    kr = document["kr_range"]
    rows = [["G_s(z^-1)", f"z^-{plant['delay']} ({_poly_text(plant['num'])}) / ({_poly_text(plant['den'])})"],
            ["G_f(z^-1)", f"({_poly_text(ff['num'])}) / ({_poly_text(ff['den'])})  [{ff['method']}]"],
            ["N2", document["preview"]],
            ["uncancelled zeros", ", ".join(map(_zero_text, document["unstable_zeros"])) or "none"],
            ["admissible k_r", f"({kr[0]:.6g}, {kr[1]:.6g})" if kr else "empty"]]
    print_table(["quantity", "value"], rows, title="Kim, Kim & Ahn feedforward design")
    return 0
