"""Obligations of a platform mechanism's dynamics (:mod:`symrep.mechanics.platform_dynamics`).

* ``dynamics_M_symmetric_psd`` (structure): M_x is assembled as ``sum W L^T L`` (checked on the
  program's definitions, exactly), every W is symmetric and positive semidefinite (exact principal
  minors; for the platform rotation ``E = tr(I)/2 1 - I``, whose PSD-ness is the triangle
  inequality of the principal moments of inertia), so ``x'^T M_x x' = sum |W^1/2 L x'|^2 >= 0``.
* ``dynamics_Mdot_minus_2C_skew`` (structure, plus an independent exact check): with W symmetric
  and ``L' = D L`` for the derivation D along (x', q' = J_ik x'), ``M_x' - 2 C_x = sum W_ab (L_a'^T
  L_b - L_a^T L_b')`` is skew; the lemma is verified as an exact symbolic identity on generic
  matrices. Independently, M_x' is formed by differentiating the assembled M_x (not using C) and
  ``N + N^T = 0`` (N = M_x' - 2 C_x) is evaluated exactly, in rationals, at rational points.
* ``actuator_space_skew`` (exact symbolic): for every invertible K (= J_ik^-1) and any K', with
  M_x symmetric and ``M_x' = C_x + C_x^T``, ``M_q = K^T M_x K``, ``C_q = K^T (M_x K' + C_x K)``
  satisfy ``M_q' - 2 C_q`` skew: an identity in generic n x n symbol matrices.
"""

import math
import random
from fractions import Fraction

import sympy as sp

from symrep.kinematics.platform_ik import ik
from symrep.mechanics.platform_dynamics import derive_platform_dynamics
from symrep.models.platform_mechanism import ANGLES
from symrep.proofs.obligation import Verdict

POINTS = 2


def _exact_psd(W):
    """All principal minors of the symmetric rational matrix W are >= 0 (exactly)."""
    from itertools import combinations

    n = W.rows
    minors = [W.extract(list(c), list(c)).det() for k in range(1, n + 1) for c in combinations(range(n), k)]
    return all(m >= 0 for m in minors), minors


def check_mass_matrix(model):
    """M_x = sum W L^T L (program definitions), W symmetric PSD (exact)."""
    dyn = derive_platform_dynamics(model)
    for term in dyn.terms:
        if term.weight != term.weight.T:
            return Verdict(False, str(term.weight), f"{term.name}: weight not symmetric")
        psd, minors = _exact_psd(term.weight)
        if not psd:
            return Verdict(False, f"principal minors {[str(m) for m in minors]}",
                           f"{term.name}: weight not positive semidefinite (for the platform rotation: the "
                           "principal moments of inertia violate the triangle inequality)")
    n = dyn.n
    for i in range(n):
        for j in range(n):
            expected = sum((term.weight[a, b] * sum((term.jacobians[a][r][i] * term.jacobians[b][r][j]
                                                     for r in range(len(term.jacobians[a]))), sp.Integer(0))
                            for term in dyn.terms for a in range(term.weight.rows) for b in range(term.weight.cols)
                            if term.weight[a, b] != 0), sp.Integer(0))
            built = dyn.program.definition.get(dyn.M[i][j], dyn.M[i][j])
            if sp.expand(built - expected) != 0 or dyn.M[i][j] != dyn.M[j][i]:
                return Verdict(False, f"M[{i}][{j}]", "the emitted M_x is not the assembled sum W L^T L")
    rotation = next(t for t in dyn.terms if t.name == "platform.rotation")
    return Verdict(True, "0", f"structure: M_x = sum W L^T L over {len(dyn.terms)} terms (program definitions, "
                   f"exact), every W symmetric PSD by exact principal minors (platform E = tr(I)/2 - I: "
                   f"diagonal {[str(rotation.weight[k, k]) for k in range(3)]}, the triangle inequality); "
                   "holds wherever the legs are regular (B_ii != 0)")


def skew_lemma(n, rows=3, m=3):
    """Generic ``sum_ab W_ab (L_a'^T L_b + L_a^T L_b') - 2 sum_ab W_ab L_a^T L_b'`` + its transpose
    (W symmetric m x m, L_a, L_a' rows x n symbol matrices): zero iff the lemma holds."""
    W = sp.Matrix(m, m, lambda a, b: sp.Symbol(f"w_{min(a, b)}{max(a, b)}"))
    L = [sp.Matrix(rows, n, lambda r, c, a=a: sp.Symbol(f"L{a}_{r}{c}")) for a in range(m)]
    Ld = [sp.Matrix(rows, n, lambda r, c, a=a: sp.Symbol(f"Ld{a}_{r}{c}")) for a in range(m)]
    Mdot = sum((W[a, b] * (Ld[a].T * L[b] + L[a].T * Ld[b]) for a in range(m) for b in range(m)), sp.zeros(n, n))
    C = sum((W[a, b] * L[a].T * Ld[b] for a in range(m) for b in range(m)), sp.zeros(n, n))
    N = Mdot - 2 * C
    return (N + N.T).applyfunc(sp.expand)


def _angle_value(rng, low, high):
    """(cos, sin, shown) of a rational point of the circle: tan(angle/2) = t rational, angle in range."""
    t = Fraction(math.tan(rng.uniform(low, high) / 2)).limit_denominator(200)
    return (1 - t * t) / (1 + t * t), 2 * t / (1 + t * t), f"tan/2={t}"


def rational_points(model, dyn, count, seed=2026):
    """``[(values, shown)]`` for ``Program.evaluate`` of the implicit (``closed_form=False``) program:
    pose angles with rational sin/cos, rational translations, rates, and actuator values near the IK's
    (rational lengths; crank points (cos, sin) rational on the unit circle)."""
    rng = random.Random(seed)
    points = []
    for _ in range(count):
        values, shown, pose = {}, [], []
        for symbol, (low, high) in zip(dyn.pose, model.ranges):
            if str(symbol) in ANGLES:
                c, s, text = _angle_value(rng, low, high)
                values[sp.cos(symbol)], values[sp.sin(symbol)] = c, s
                pose.append(float(sp.atan2(s, c)))
            else:
                value = Fraction(rng.uniform(low, high)).limit_denominator(1000)
                values[symbol], text = value, str(value)
                pose.append(float(value))
            shown.append(f"{symbol}: {text}")
        for rate in dyn.pose_rate:
            values[rate] = Fraction(rng.randint(-40, 40), rng.randint(1, 20))
        solution = ik(model, pose).values
        for actuator, value in zip(dyn.actuators, solution):
            if actuator.leg.type == "RSS":
                t = Fraction(math.tan(value / 2)).limit_denominator(200)
                values[actuator.values[0]], values[actuator.values[1]] = (1 - t * t) / (1 + t * t), 2 * t / (1 + t * t)
            else:
                values[actuator.values[0]] = Fraction(value).limit_denominator(1000)
        points.append((values, ", ".join(shown)))
    return points


def check_skew(model, points=POINTS):
    """Structure + generic lemma (exact symbolic) + N + N^T = 0 exactly at rational points."""
    dyn = derive_platform_dynamics(model, closed_form=False)
    n = dyn.n
    lemma = skew_lemma(n)
    if any(e != 0 for e in lemma):
        return Verdict(False, str(next(e for e in lemma if e != 0)), "the generic lemma fails")
    if any(t.weight != t.weight.T for t in dyn.terms):
        return Verdict(False, "?", "a weight is not symmetric")
    program = dyn.program
    seeds = dict(zip(dyn.pose, dyn.pose_rate))
    for actuator, rate in zip(dyn.actuators, dyn.qdot):
        seeds.update(actuator.seeds(rate))
    # M_x' from M_x itself (not from C): one tangent sweep of the assembled entries
    Mdot = program.tangent([dyn.M[i][j] for i in range(n) for j in range(n)], seeds)
    N = [[Mdot[i * n + j] - 2 * dyn.C[i][j] for j in range(n)] for i in range(n)]
    lhs = [program.let(N[i][j] + N[j][i]) for i in range(n) for j in range(i, n)]
    for values, shown in rational_points(model, dyn, points):
        numbers = program.evaluate(lhs, values)
        bad = [k for k, v in enumerate(numbers) if v != 0]
        if bad:
            return Verdict(False, f"(N + N^T) entry {bad[0]} = {numbers[bad[0]]}",
                           f"exact at a rational point: M_x' - 2 C_x not skew at {shown}")
    return Verdict(True, "0", f"structure: M_x' - 2 C_x = sum W (L'^T L - L^T L') with W symmetric (lemma exact "
                   f"symbolic on generic {n}x{n}); independently N + N^T = 0 exact at {points} rational points "
                   "(M_x' differentiated from M_x; x, q independent rationals: the identity in (x, q) that "
                   "implies it on the closure)")


def check_actuator_space_skew(n):
    """Exact symbolic identity in generic n x n matrices (see the module docstring)."""
    M = sp.Matrix(n, n, lambda i, j: sp.Symbol(f"m_{min(i, j)}{max(i, j)}"))
    C = sp.Matrix(n, n, lambda i, j: sp.Symbol(f"c_{i}{j}"))
    K = sp.Matrix(n, n, lambda i, j: sp.Symbol(f"k_{i}{j}"))
    Kd = sp.Matrix(n, n, lambda i, j: sp.Symbol(f"kd_{i}{j}"))
    Mdot = C + C.T                                           # the pose-space skewness
    Mq_dot = Kd.T * M * K + K.T * Mdot * K + K.T * M * Kd
    Cq = K.T * (M * Kd + C * K)
    N = Mq_dot - 2 * Cq
    residual = (N + N.T).applyfunc(sp.expand)
    bad = [e for e in residual if e != 0]
    if bad:
        return Verdict(False, sp.sstr(bad[0])[:200], "generic identity")
    return Verdict(True, "0", f"exact symbolic identity in generic {n}x{n} M = M^T, C, K, K' with M' = C + C^T "
                   "(K = J_ik^-1 invertible wherever B_ii != 0 and det A != 0)")

