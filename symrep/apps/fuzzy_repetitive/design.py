"""The numbers of Kim, Kim & Ahn's design (22)-(27), in one place.

``paper_plant()`` is the exact ZOH (24) of the error dynamics (19), (23) with the gains (22); the
feedforwards are (26) (perfect tracking from that plant) and (27) (printed, 10 % coefficient
error). (27) prints the numerator's first coefficient as 0.6118 where 1.1 x 0.5625 = 0.61875
rounds to 0.6188; both are available (``"printed"``, ``"consistent"``).
"""

from functools import lru_cache

import sympy as sp

from symrep.control.discretisation import s, zoh_discretise
from symrep.control.feedforward import design_feedforward
from symrep.errors import SymrepError

KP, KD = sp.Rational(324), sp.Rational("25.452")   # (22)
SAMPLE_TIME = 0.04                                    # s, Section IV
PERIOD_S = 4.0                                        # s, reference (21)
PERIOD = 100                                          # N = 4 s / 40 ms
INITIAL_GAIN = 0.3                                    # k_r(0), Section IV.1
# (24) as printed, ascending powers of z^-1 (numerator without its z^-1 and 1e-3)
PRINTED_24 = {"num": ("0.5625", "0.3993"), "den": ("1", "-1.0496", "0.3613")}
# (27) as printed: numerator (our A) and denominator (our B, times 1e-3)
PRINTED_27 = {"A": ("1", "-1.1546", "0.3974"), "B": ("0.6118", "0.4392")}
CONSISTENT_27_B0 = "0.6188"


def error_dynamics():
    """G_s(s) = 1 / (s^2 + Kd s + Kp) (19), with Kd and Kp as symbols, and their values."""
    kd, kp = sp.symbols("K_d K_p", positive=True)
    return 1 / (s**2 + kd * s + kp), {kd: KD, kp: KP}


@lru_cache(maxsize=None)
def paper_plant():
    """The exact ZOH discretisation (24) at T = 40 ms."""
    G, values = error_dynamics()
    plant, _ = zoh_discretise(G, SAMPLE_TIME, values)
    return plant


@lru_cache(maxsize=None)
def exact_feedforward():
    """(26): perfect tracking G_f = A/B from :func:`paper_plant`."""
    return design_feedforward(paper_plant())


def perturbed_feedforward_coefficients(which="printed"):
    """(27)'s ``(num, den)`` in ascending z^-1, exact rationals; ``which`` = printed|consistent."""
    if which not in ("printed", "consistent"):
        raise SymrepError(f"gf_perturbed: must be 'printed' or 'consistent' (got {which!r})")
    b = list(PRINTED_27["B"])
    if which == "consistent":
        b[0] = CONSISTENT_27_B0
    num = tuple(sp.Rational(c) for c in PRINTED_27["A"])
    den = tuple(sp.Rational(c) / 1000 for c in b)
    return num, den


@lru_cache(maxsize=None)
def perturbed_feedforward(which="printed"):
    """(27): the feedforward with 10 % coefficient error (same N2 = 1 as (26))."""
    return exact_feedforward().with_coefficients(*perturbed_feedforward_coefficients(which))


def controller_designs(gf_perturbed="printed", margin=0.01, q=(1.0,)):
    """The four controllers of Section IV: ``{(gf, tuning): (RepetitiveDesign, FuzzyTuner|None)}``
    for gf in (exact, perturbed) and tuning in (fixed, fuzzy); the admissible range (and hence the
    tuner's clamp) is computed against the exact plant (24) in both cases."""
    from symrep.control.fuzzy_tuner import FuzzyTuner
    from symrep.control.repetitive import design_repetitive_controller

    feedforwards = {"exact": exact_feedforward(), "perturbed": perturbed_feedforward(gf_perturbed)}
    designs = {}
    for gf, ff in feedforwards.items():
        design, _ = design_repetitive_controller(ff, PERIOD, INITIAL_GAIN, q=q, plant=paper_plant(),
                                                 margin=margin)
        designs[(gf, "fixed")] = (design, None)
        designs[(gf, "fuzzy")] = (design, FuzzyTuner())
    return designs
