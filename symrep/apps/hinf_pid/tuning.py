"""Tuning-law predictions of Hong (2007): the composite rule (41) and the optimality prediction (46).

(41): ``|s| ∝ f(k, gamma) = gamma^2 / sqrt(2 k gamma^2 + 1)``, so going from gamma_u (row above)
to gamma_c (this row) at fixed k the error shrinks by ``f(k, gamma_u) / f(k, gamma_c)`` -- the
"predicted" column of Table 1. (46): ``||K_Pi x|| ≈ const`` with ``K_Pi = diag(K_I, K_P, I)``, so
scaling K_P and K_I *together* by c divides ||x|| by c -- the prediction of Table 2. (46) says
nothing when K_P and K_I change by different factors; the prediction is then ``None``.

Ratios are computed exactly (SymPy rationals from the decimal digits of the gains) and returned as
floats. The paper's printed tables are kept here as comparison targets only.
"""

from dataclasses import dataclass

import sympy as sp

from symrep.errors import SymrepError


def exact(value, field):
    """A finite real number as an exact SymPy number (floats by their shortest decimal)."""
    if isinstance(value, sp.Basic):
        return value
    try:
        number = float(value)
    except (TypeError, ValueError):
        raise SymrepError(f"{field}: must be a finite number (got {value!r})") from None
    if number != number or number in (float("inf"), float("-inf")):
        raise SymrepError(f"{field}: must be a finite number (got {value!r})")
    return sp.Rational(repr(number)) if isinstance(value, float) else sp.Rational(str(value))


def _positive(value, field):
    number = exact(value, field)
    if not number > 0:
        raise SymrepError(f"{field}: must be a finite number > 0 (got {value!r})")
    return number


def composite_gain(k, gamma):
    """f(k, gamma) = gamma^2 / sqrt(2 k gamma^2 + 1) of (40)-(41), exact."""
    k, gamma = _positive(k, "k"), _positive(gamma, "gamma")
    return gamma**2 / sp.sqrt(2 * k * gamma**2 + 1)


def predicted_ratio_41(k, gamma_above, gamma_current):
    """``f(k, gamma_u) / f(k, gamma_c)`` (41): predicted improvement from the row above."""
    return float(composite_gain(k, gamma_above) / composite_gain(k, gamma_current))


def predicted_ratio_46(kp_above, ki_above, kp_current, ki_current):
    """Prediction (46): c when ``(K_P, K_I)`` is scaled by a common factor c, else ``None``."""
    kp_u, ki_u = _positive(kp_above, "kp"), _positive(ki_above, "ki")
    kp_c, ki_c = _positive(kp_current, "kp"), _positive(ki_current, "ki")
    factor = kp_c / kp_u
    return float(factor) if ki_c / ki_u == factor else None


@dataclass(frozen=True)
class Table1Row:
    """One row of Table 1 (gain study in k, gamma at fixed K_P, K_I)."""

    k: float
    gamma: float
    x_norm: float
    x_ratio: object      # None in the first row of a k group
    e_inf: float
    e_ratio: object
    predicted_ratio: object


@dataclass(frozen=True)
class Table2Row:
    """One row of Table 2 (gain study in K_P/K_I at gamma = 0.07, k = 80)."""

    kp: float
    ki: float
    x_norm: float
    x_ratio: object
    e_inf: float
    e_ratio: object
    predicted_ratio: object


# The paper's grids (section 5) and printed values (comparison targets only; 4 decimals printed).
TABLE1_K = (2.0, 20.0, 80.0)
TABLE1_GAMMA = (0.28, 0.14, 0.07)
TABLE1_KP, TABLE1_KI = 30.0, 120.0
TABLE2_GAMMA, TABLE2_K = 0.07, 80.0
TABLE2_GAINS = ((30.0, 120.0), (45.0, 180.0), (60.0, 240.0))
PAPER_TABLE1 = (
    Table1Row(2, 0.28, 32.8426, None, 0.3542, None, None),
    Table1Row(2, 0.14, 8.5244, 3.8528, 0.0918, 3.8584, 3.6243),
    Table1Row(2, 0.07, 3.0554, 2.7899, 0.0153, 6.00, 3.8894),
    Table1Row(20, 0.28, 15.2160, None, 0.1757, None, None),
    Table1Row(20, 0.14, 5.7462, 2.6480, 0.0587, 2.9932, 2.6270),
    Table1Row(20, 0.07, 2.3520, 2.4431, 0.0139, 4.2230, 3.2751),
    Table1Row(80, 0.28, 5.7800, None, 0.0397, None, None),
    Table1Row(80, 0.14, 3.9608, 1.4593, 0.0262, 1.5153, 2.2104),
    Table1Row(80, 0.07, 1.5651, 2.5307, 0.0108, 2.4259, 2.6270),
)
# Table 2 prints a single prediction, 1.5, on the 45/180 row (the text claims 1.5 "each" step,
# but 60/45 = 4/3; the last row's prediction cell is empty).
PAPER_TABLE2 = (
    Table2Row(30, 120, 1.5651, None, 0.0108, None, None),
    Table2Row(45, 180, 1.4006, 1.1174, 0.0072, 1.5000, 1.5),
    Table2Row(60, 240, 1.1833, 1.1836, 0.0055, 1.3091, None),
)


def table1_predictions(ks=TABLE1_K, gammas=TABLE1_GAMMA):
    """[(k, gamma, predicted ratio or None)] in the paper's order: k groups, gamma within."""
    rows = []
    for k in ks:
        for i, gamma in enumerate(gammas):
            rows.append((k, gamma, predicted_ratio_41(k, gammas[i - 1], gamma) if i else None))
    return rows


def table2_predictions(gains=TABLE2_GAINS):
    """[(kp, ki, predicted ratio or None)] for consecutive rows of a (K_P, K_I) list."""
    rows = []
    for i, (kp, ki) in enumerate(gains):
        rows.append((kp, ki, predicted_ratio_46(*gains[i - 1], kp, ki) if i else None))
    return rows


def ratio_limits(gamma=sp.Symbol("gamma", positive=True)):
    """Exact limits of ``f(gamma)/f(gamma/2)`` for k -> 0 and k -> oo (the rules behind (42))."""
    k = sp.Symbol("k", positive=True)
    f = gamma**2 / sp.sqrt(2 * k * gamma**2 + 1)
    ratio = sp.simplify(f / f.subs(gamma, gamma / 2))
    return sp.limit(ratio, k, 0, "+"), sp.limit(ratio, k, sp.oo)


def quasi_static_gain(k, gamma):
    """``gamma^2 / (k gamma^2 + 1) = (k + 1/gamma^2)^-1``: the w -> s gain of (36) for slowly
    varying w (equilibrium of ``(K + I/gamma^2) s = w``), exact."""
    k, gamma = _positive(k, "k"), _positive(gamma, "gamma")
    return gamma**2 / (k * gamma**2 + 1)


def quasi_static_ratio(k, gamma_above, gamma_current):
    """Improvement of |s| from gamma_u to gamma_c predicted by :func:`quasi_static_gain`.

    Tends to 4 per halving of gamma when k gamma^2 << 1 (the square rule) but to 1 -- not 2 --
    when k gamma^2 >> 1: the "linear rule" is a property of the bound (40), whose square root
    comes from completing the square in (37), not of the closed loop.
    """
    return float(quasi_static_gain(k, gamma_above) / quasi_static_gain(k, gamma_current))
