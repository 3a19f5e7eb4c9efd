"""Proof obligations of Kim, Kim & Ahn: the feedforward identities (8), (9), Theorem 2's gain bound and
the printed coefficients of (27). Every check is an exact rational or polynomial identity.
"""

from functools import lru_cache

import sympy as sp

from symrep.control.discretisation import DiscretePlant, discrete_plant, s, z, zoh_discretise
from symrep.control.feedforward import design_feedforward, zpetc_from_factors, zpetc_target
from symrep.apps.fuzzy_repetitive.design import paper_plant, perturbed_feedforward_coefficients
from symrep.proofs.exact import equal, zero_residual
from symrep.proofs.obligation import Obligation, Verdict

PAPER = "fuzzy_repetitive"


@lru_cache(maxsize=None)
def _nonminimum_phase_plants():
    """Plants with zeros outside the unit circle, exact coefficients."""
    # ZOH of 1/s^3 at T = 1 s: T^3/6 (z^2 + 4 z + 1)/(z - 1)^3, sampling zeros -2 +- sqrt(3).
    # (ZOH plants whose zeros involve exp() are checked against python-control in the tests; an
    # exact identity over nested exp/sqrt constants is beyond what SymPy cancels in reasonable time.)
    sampling_zeros, _ = zoh_discretise(1 / s**3, 1)
    return {
        "zoh_triple_integrator": sampling_zeros,
        "real_zero_at_2": discrete_plant([0, 1, sp.Rational(-3, 2), -1], [1, sp.Rational(-1, 2)], 0.01),
    }


def _perfect_tracking_paper():
    ff = design_feedforward(paper_plant())
    if ff.method != "perfect-tracking":
        return Verdict(False, ff.method, "the zero of (24) was not accepted")
    return zero_residual(ff.tracking_expression() * z ** 0 - 1,
                         "G_f = A/B from the exact ZOH of (23) with Kd = 25.452, T = 40 ms")


def _zpetc_identity(name):
    ff = design_feedforward(_nonminimum_phase_plants()[name])
    detail = f"nu = {len(ff.unstable_zeros)}, N2 = {ff.preview}, zeros {ff.unstable_zeros}"
    return equal(ff.tracking_expression(), zpetc_target(ff), detail)


def _generic_symbols(prefix, count):
    return tuple(sp.symbols(f"{prefix}0:{count}", real=True))


def _zpetc_generic():
    """(9) with symbolic A (deg 2), B+ (deg 1), B- (deg 2), d = 1: the design code's formula."""
    a = (sp.Integer(1),) + _generic_symbols("a", 3)[1:]
    bp, bm = _generic_symbols("p", 2), (sp.Integer(1),) + _generic_symbols("m", 3)[1:]
    b = sp.Poly(sp.expand(sum(c * z**i for i, c in enumerate(bp))
                          * sum(c * z**i for i, c in enumerate(bm))), z)
    num = tuple(b.coeff_monomial(z**i) for i in range(4))
    plant = DiscretePlant(num, a, 1, 1.0)
    ff = zpetc_from_factors(plant, bp, bm)
    return equal(ff.tracking_expression(), zpetc_target(ff),
                 "A, B+, B- with symbolic coefficients, B = B+ B-, d = 1")


def _zpetc_zero_phase_unit_dc():
    """B-(z) B-(z^-1)/B-(1)^2 is invariant under z -> 1/z and equals 1 at z = 1 (any real B-).

    Invariance under z -> 1/z with real coefficients means H(conj z) = conj H(z) = H(1/z) on
    |z| = 1, i.e. H is real there: zero phase.
    """
    bm = (sp.Integer(1),) + _generic_symbols("m", 3)[1:]
    ff = zpetc_from_factors(DiscretePlant((sp.Integer(1),), (sp.Integer(1),), 1, 1.0),
                            (sp.Integer(1),), bm)
    target = zpetc_target(ff)
    dc = equal(target.subs(z, 1), 1)
    if not dc.holds:
        return Verdict(False, dc.residual, "DC gain is not 1")
    return equal(target.subs(z, 1 / z), target, "H(1/z) = H(z) with real B-; H(1) = 1")


def _theorem2():
    """With H = G_f G_s z^N2 = 1 and q = 1, |1 - k_r|^2 < 1 is k_r (k_r - 2) < 0: 0 < k_r < 2."""
    k = sp.Symbol("k_r", real=True)
    return equal((1 - k) ** 2 - 1, k * (k - 2), "|1 - k H|^2 - 1 at H = 1 factors as k (k - 2)")


def _printed_27_leading(which):
    num, den = perturbed_feedforward_coefficients(which)
    printed_b0 = den[0] * 1000
    claim = sp.Rational(11, 10) * sp.Rational("0.5625")
    if which == "printed":
        return equal(printed_b0, claim, "(27) prints 0.6118")
    ok = abs(printed_b0 - claim) <= sp.Rational(1, 20000)
    return Verdict(bool(ok), "0" if ok else sp.sstr(printed_b0 - claim),
                   f"|{printed_b0} - 1.1 * 0.5625| <= 0.00005 (rounding to 4 digits)")


def obligations():
    """The Kim, Kim & Ahn obligations (standalone: no model file)."""
    result = [
        Obligation("perfect_tracking_identity", PAPER,
                   "(8): G_f = A/B gives G_f G_s z^d = 1 exactly for the ZOH plant (23)-(24)",
                   _perfect_tracking_paper),
        Obligation("zpetc_identity_generic", PAPER,
                   "(9): G_f G_s z^N2 = B-(z) B-(z^-1) / B-(1)^2 for symbolic A, B+, B-",
                   _zpetc_generic),
        Obligation("zpetc_zero_phase_unit_dc", PAPER,
                   "(9): the ZPETC tracking transfer is real on the unit circle and 1 at DC",
                   _zpetc_zero_phase_unit_dc),
        Obligation("theorem2_gain_bound", PAPER,
                   "Theorem 2: with exact inversion the condition |1 - k_r| < 1 is 0 < k_r < 2",
                   _theorem2),
        Obligation("eq27_numerator_is_10_percent_of_24", PAPER,
                   "(27) as printed: 0.6118 = 1.1 x 0.5625 (erratum: 1.1 x 0.5625 = 0.61875)",
                   lambda: _printed_27_leading("printed"), erratum=True),
        Obligation("eq27_corrected_numerator", PAPER,
                   "(27) corrected: 0.6188 is 1.1 x 0.5625 rounded to 4 digits",
                   lambda: _printed_27_leading("consistent")),
    ]
    for name in sorted(_nonminimum_phase_plants()):
        result.append(Obligation(f"zpetc_identity_{name}", PAPER,
                                 f"(9) on plant {name}: G_f G_s z^N2 = B-(z) B-(z^-1) / B-(1)^2",
                                 lambda name=name: _zpetc_identity(name)))
    return result
