"""The composite-error bound (36)-(40) of Hong (2007): its exact algebra, the printed step that is
wrong, a counterexample to the printed bound (40) and the corrected bound.

Printed: from ``d/dt(s^T M s / 2) <= -s^T (K + I/(2 gamma^2)) s + gamma^2 |w|^2 / 2`` (37) the paper
writes ``d/dt(lambda |s|^2 / 2) <= ...`` with lambda the largest eigenvalue of M, i.e. it replaces
``s^T M s`` by ``lambda |s|^2`` *under the derivative*, and concludes (39)-(40)
``|s| <= gamma^2 / sqrt(2 k gamma^2 + 1) ||w||_inf`` (s(0) = 0). That step is not valid unless
M = lambda I. Corrected (standard Lyapunov argument with ``lambda_min <= eig M(q) <= lambda_max``):

    |s(t)| <= sqrt(lambda_max / lambda_min) * (|s(0)| exp(-alpha t / 2)
              + gamma^2 / sqrt(2 k gamma^2 + 1) ||w||_inf),
    alpha = (2 k gamma^2 + 1) / (lambda_max gamma^2).

The factor sqrt(lambda_max/lambda_min) does not depend on gamma or k, so the tuning law (41) is
unaffected; (40) holds as printed when M = lambda I.
"""

from dataclasses import dataclass

import sympy as sp


@dataclass(frozen=True)
class CounterExample:
    """A closed loop (36) with constant M = diag(mu1, mu2), C = 0 (so Mdot = C + C^T), K = k I,
    s(0) = 0 and a piecewise-constant unit disturbance: w = e_1 on [0, T1), e_2 on [T1, T1 + T2].

    ``s1, s2`` are the closed-form solutions on the second interval (time measured from T1).
    """

    mu: tuple
    k: sp.Rational
    gamma: sp.Rational
    T1: sp.Expr
    T2: sp.Expr
    tau: sp.Symbol
    s1_phase1: sp.Expr
    s1: sp.Expr
    s2: sp.Expr


def counterexample():
    """The counterexample used by the erratum obligation (all numbers exact).

    k' = k + 1/gamma^2; phase 1 lasts a = 20 time constants of joint 1 (s_1 -> ~1/k'), phase 2
    lasts b = 1/100 of joint 1's and c = 10 of joint 2's time constant: s_2 rises to ~1/k' while
    s_1 has barely decayed, so |s| ~ sqrt(2)/k' while (40) allows gamma^2/sqrt(2 k gamma^2 + 1).
    """
    mu1, mu2 = sp.Integer(1), sp.Rational(1, 1000)
    k, gamma = sp.Rational(1, 100), sp.Integer(1)
    kk = k + 1 / gamma**2
    tau = sp.Symbol("tau", nonnegative=True)
    T1 = 20 * mu1 / kk
    T2 = sp.Rational(1, 100) * mu1 / kk
    s1_phase1 = (1 - sp.exp(-kk * tau / mu1)) / kk          # w_1 = 1, s(0) = 0
    s1 = s1_phase1.subs(tau, T1) * sp.exp(-kk * tau / mu1)   # w_1 = 0
    s2 = (1 - sp.exp(-kk * tau / mu2)) / kk                  # w_2 = 1, s_2(T1) = 0
    return CounterExample((mu1, mu2), k, gamma, T1, T2, tau, s1_phase1, s1, s2)


def ode_residuals(example):
    """Residuals of ``mu_i s_i' = w_i - k' s_i`` (36) for each piece, and of the initial values."""
    kk = example.k + 1 / example.gamma**2
    mu1, mu2 = example.mu
    tau = example.tau
    return [
        mu1 * sp.diff(example.s1_phase1, tau) - (1 - kk * example.s1_phase1),
        example.s1_phase1.subs(tau, 0),
        mu1 * sp.diff(example.s1, tau) - (0 - kk * example.s1),
        example.s1.subs(tau, 0) - example.s1_phase1.subs(tau, example.T1),
        mu2 * sp.diff(example.s2, tau) - (1 - kk * example.s2),
        example.s2.subs(tau, 0),
    ]


def exp_bounds(x):
    """Rational bounds from exp(x) >= 1 + x: ``1 - x <= exp(-x) <= 1/(1 + x)`` for x >= 0."""
    return 1 - x, 1 / (1 + x)


def counterexample_margin(example):
    """(lower bound of |s(T1 + T2)|^2, square of the printed bound (40), upper bound of |s|^2).

    All three are rationals: the exponentials at the end point are bounded by :func:`exp_bounds`.
    """
    kk = example.k + 1 / example.gamma**2
    mu1, mu2 = example.mu
    a, b, c = kk * example.T1 / mu1, kk * example.T2 / mu1, kk * example.T2 / mu2
    low_b, _ = exp_bounds(b)
    _, high_a = exp_bounds(a)
    _, high_c = exp_bounds(c)
    s1_low = (1 - high_a) * low_b / kk
    s2_low = (1 - high_c) / kk
    lower = s1_low**2 + s2_low**2
    printed = example.gamma**4 / (2 * example.k * example.gamma**2 + 1)   # ||w||_inf = 1
    upper = 2 / kk**2                                                      # each |s_i| <= 1/k'
    return sp.nsimplify(lower), printed, upper


def condition_number_bound(example):
    """Square of the corrected bound for the counterexample (s(0) = 0): kappa * printed^2."""
    mu1, mu2 = example.mu
    kappa = max(mu1, mu2) / min(mu1, mu2)
    return kappa * example.gamma**4 / (2 * example.k * example.gamma**2 + 1)


def corrected_bound_steps():
    """The exact identities behind the corrected bound, as ``[(what, residual expression)]``.

    Scalars: ``ss = |s|^2``, ``V = s^T M s / 2`` with ``lambda_min ss <= 2 V <= lambda_max ss``,
    ``ww = ||w||_inf^2``.
    """
    k, gamma, lmax, lmin, t = sp.symbols("k gamma lambda_max lambda_min t", positive=True)
    ss, V, y0, a, b = sp.symbols("ss V y0 a b", real=True)
    ww = sp.Symbol("ww", positive=True)
    alpha = (2 * k * gamma**2 + 1) / (lmax * gamma**2)
    beta = gamma**2 * ww / 2
    rate = (-(k + 1 / (2 * gamma**2)) * ss) - (-alpha * V)
    y = y0 * sp.exp(-alpha * t) + beta / alpha * (1 - sp.exp(-alpha * t))
    return [
        ("-(k + 1/(2 gamma^2)) |s|^2 = -alpha V - (k + 1/(2 gamma^2)) (|s|^2 - 2V/lambda_max), "
         "and |s|^2 - 2V/lambda_max >= 0", rate + (k + 1 / (2 * gamma**2)) * (ss - 2 * V / lmax)),
        ("comparison solution y = y0 e^{-alpha t} + beta/alpha (1 - e^{-alpha t}): "
         "y' = -alpha y + beta", sp.diff(y, t) - (-alpha * y + beta)),
        ("y(0) = y0", y.subs(t, 0) - y0),
        ("(2/lambda_min) beta/alpha = (lambda_max/lambda_min) gamma^4/(2 k gamma^2 + 1) ||w||^2",
         2 / lmin * beta / alpha - lmax / lmin * gamma**4 / (2 * k * gamma**2 + 1) * ww),
        ("(2/lambda_min) (lambda_max |s0|^2/2) = (lambda_max/lambda_min) |s0|^2 (V(0) <= lambda_max |s0|^2/2)",
         2 / lmin * (lmax * y0 / 2) - lmax / lmin * y0),
        ("(|a| + |b|)^2 - (a^2 + b^2) = 2 |a| |b| >= 0 (the step to (39))",
         (sp.Abs(a) + sp.Abs(b))**2 - (a**2 + b**2) - 2 * sp.Abs(a) * sp.Abs(b)),
        ("sqrt(e^{-alpha t}) = e^{-(k gamma^2 + 1/2) t/(lambda_max gamma^2)}, the rate of (39)",
         sp.sqrt(sp.exp(-alpha * t)) - sp.exp(-(k * gamma**2 + sp.Rational(1, 2)) * t
                                            / (lmax * gamma**2))),
    ]
