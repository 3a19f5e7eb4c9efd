"""Proof obligations of Seo & Lee x^(n) + f(x) = u):
the steps (4)-(19) of the proof of Theorem 1, each an exact symbolic check.

Identities are decided by :func:`symrep.proofs.exact.zero_residual` (plant functions f, g and the
signals are undefined SymPy functions, so an identity holds for every plant of the class).
Inequalities are proved by exact non-negativity certificates
(:func:`symrep.proofs.nonnegativity.certified_nonnegative`): the hypotheses of a step enter as
non-negative slack symbols, ``|z|`` as the symbol ``zeta >= 0`` and ``sign(z) q`` (for a bounded
``q``) as a symbol ``rho_q``. Printed claims that fail are obligations with ``erratum=True``,
refuted by an exact residual or an exact admissible witness, next to the corrected statement.

What the checks settle (see ``docs/apps/nonlinear_repetitive.md``):

* u_f must be ``-(alpha/2) z - k_l ||x - x_d|| sign(z)`` (full state-error norm).
* The rate eta = k_a/(2 g_u) of (10) holds (conservatively; 2 k_a/g_u also holds).
* (11)-(13) as printed are wrong (sign of the exponent, missing 1/eta); the corrected comparison
  bound is ``V1 <= V1(0) e^(-eta t) + (1 - e^(-eta t)) / (4 k_s eta)``.
* Hence R_z has radius ``sqrt(1/(2 g_l k_s eta))``; neither the statement's ``sqrt(1/(g_u k_s))``
  nor the proof's ``sqrt(1/(2 g_l k_s))`` follows (they hold only when eta happens to be 1 ...).
* (18) gives ``dV2/dt <= -(gamma/2) z^2`` (printed ``-(1/(2 gamma)) z^2``), hence (19)
  ``(gamma/2) int_0^t z^2 <= V2(0)``.
"""

import sympy as sp

from symrep.control.nonlinear_repetitive.law import (error_coordinates, learning_input,
                                                     printed_switching_term, robust_input,
                                                     switching_term)
from symrep.proofs.exact import equal, zero_residual
from symrep.proofs.nonnegativity import certified_nonnegative, refuted_at
from symrep.proofs.obligation import Obligation, Verdict

MODEL = "nonlinear_repetitive"
ORDERS = (2, 3)   # the generic identities are checked for these plant orders n

t, tau = sp.symbols("t tau", real=True)
_pos = dict(positive=True)
_nonneg = dict(nonnegative=True)
alpha, gamma = sp.Symbol("alpha", **_nonneg), sp.Symbol("gamma", **_pos)
k_l, k_a, k_s = (sp.Symbol(n, **_pos) for n in ("k_l", "k_a", "k_s"))
g_l, g_u, l_f, l_g, ubar = (sp.Symbol(n, **_pos) for n in ("g_l", "g_u", "l_f", "l_g", "ubar_d"))
eta, T = sp.Symbol("eta", **_pos), sp.Symbol("T", **_pos)
zeta, N = sp.Symbol("zeta", **_nonneg), sp.Symbol("N", **_nonneg)   # |z|, ||x - x_d||
z = sp.Symbol("z", real=True)
c_ks = 1 / (4 * k_s)   # the constant 1/(4 k_s) of (9)


def _sigma(i):
    """Non-negative slack ``sigma_i`` of a hypothesis."""
    return sp.Symbol(f"sigma_{i}", **_nonneg)


# ----------------------------------------------------------------------------- plant signals ---

def _plant_signals(n):
    """Signals of (1), (4), (5) for order n, with generic f, g and generic kbar."""
    x, xd = sp.Function("x", real=True)(t), sp.Function("x_d", real=True)(t)
    X = [sp.diff(x, t, k) for k in range(n)]
    Xd = [sp.diff(xd, t, k) for k in range(n)]
    g, f = sp.Function("g", real=True), sp.Function("f", real=True)
    kbar = [sp.Symbol(f"k{j}", real=True) for j in range(n - 2, -1, -1)]
    coords = error_coordinates(X, Xd, kbar)
    u = g(*X) * sp.diff(x, t, n) + f(*X)               # (1)
    u_d = g(*Xd) * sp.diff(xd, t, n) + f(*Xd)          # (4)
    return dict(x=x, xd=xd, X=X, Xd=Xd, g=g(*X), gd=g(*Xd), f=f(*X), fd=f(*Xd), u=u, u_d=u_d,
                kbar=sp.Matrix(kbar), coords=coords, xdn=sp.diff(xd, t, n), en=sp.diff(x - xd, t, n))


def check_error_equation(n):
    """(4) second form: ``g(x) e^(n) + (g(x) - g(x_d)) x_d^(n) + f(x) - f(x_d) = u - u_d``."""
    s = _plant_signals(n)
    lhs = s["g"] * s["en"] + (s["g"] - s["gd"]) * s["xdn"] + s["f"] - s["fd"]
    return equal(lhs, s["u"] - s["u_d"], "generic f, g, x, x_d")


def check_z_dynamics(n, printed=False):
    """(6): ``g z' = g kbar^T ebar' - g~ x_d^(n) - f~ + u - u_d`` (``printed``: as transcribed,
    ``g z = g kbar^T ebar - ...`` with no derivatives)."""
    s = _plant_signals(n)
    coords, kbar = s["coords"], s["kbar"]
    gt, ft = s["g"] - s["gd"], s["f"] - s["fd"]
    if printed:
        lhs, cross = s["g"] * coords.z, s["g"] * (kbar.T * coords.ebar)[0, 0]
    else:
        lhs, cross = s["g"] * sp.diff(coords.z, t), s["g"] * (kbar.T * coords.ebar.diff(t))[0, 0]
    return equal(lhs, cross - gt * s["xdn"] - ft + s["u"] - s["u_d"], "generic f, g, x, x_d")


def check_all_orders(check, **kwargs):
    """Run an order-dependent check for every n in :data:`ORDERS`; first failure wins."""
    details = []
    for n in ORDERS:
        verdict = check(n, **kwargs)
        if not verdict.holds:
            return Verdict(False, verdict.residual, f"n = {n}: {verdict.detail}")
        details.append(f"n = {n}")
    return Verdict(True, "0", ", ".join(details) + ": exact identity")


# ------------------------------------------------------------------ the switching term (9) ---

def check_uf_identity():
    """Corrected u_f: ``z u_f = -(alpha/2) z^2 - k_l |z| ||E||`` in each sign case of z."""
    u_f_of_z = switching_term(z, N, alpha, k_l)
    for sign, z_value, abs_value in ((1, zeta, zeta), (-1, -zeta, zeta), (0, 0, 0)):
        u_f = u_f_of_z.subs(sp.sign(z), sign).subs(z, z_value)
        verdict = equal(z_value * u_f, -alpha / 2 * abs_value**2 - k_l * abs_value * N)
        if not verdict.holds:
            return Verdict(False, verdict.residual, f"case sign(z) = {sign}")
    return Verdict(True, "0", "exact in the cases z = |z| > 0, z = -|z| < 0, z = 0")


def _witness_state(n=2):
    """n = 2 error state e = 0, e' = -1 with k0 = 1: z = -1, ||E|| = 1 (admissible, exact)."""
    e, ed = sp.symbols("e ed", real=True)
    coords = error_coordinates([e, ed], [0, 0], [1])
    return coords, {e: 0, ed: -1}


def check_uf_printed():
    """Printed u_f: (9) needs ``-(alpha/2) z^2 - k_l |z| ||E|| - z u_f >= 0``; refuted."""
    coords, point = _witness_state()
    u_f = printed_switching_term(coords.z, alpha, k_l)
    needed = -alpha / 2 * coords.z**2 - k_l * sp.Abs(coords.z) * coords.norm_E - coords.z * u_f
    symbolic = sp.simplify(needed.subs(coords.z, z))
    verdict = refuted_at(needed, {**point, alpha: 1, k_l: 1},
                         f"z = e' + e with e = 0, e' = -1; in general the gap is {sp.sstr(symbolic)}")
    return verdict


def check_cross_term_with_ebar():
    """With ``||ebar||`` instead of ``||E||``, the bound ``|kbar^T ebar'| <= ||kbar|| ||ebar||`` used
    for (9) fails: n = 2, e = 0, e' = 1, k0 = 1 gives ``|k0 e'| = 1 > 0 = |k0| |e|``."""
    e, ed = sp.symbols("e ed", real=True)
    k0 = sp.Symbol("k0", **_pos)
    claim = sp.Abs(k0) * sp.sqrt(e**2) - sp.Abs(k0 * ed)   # ||kbar|| ||ebar|| - |kbar^T ebar'|
    return refuted_at(claim, {e: 0, ed: 1, k0: 1},
                      "ebar' contains e^(n-1), which ebar does not; the norm must be ||x - x_d||")


def cauchy_schwarz_certificate(n):
    """``(||kbar|| ||E||)^2 - (kbar^T ebar')^2`` and its Lagrange-identity certificate, order n."""
    E = sp.symbols(f"E0:{n}", real=True)          # e, e', ..., e^(n-1)
    kbar = sp.symbols(f"kk0:{n - 1}", real=True)  # k_{n-2}, ..., k_0
    ebar_dot = [E[j] for j in range(n - 1, 0, -1)]  # [e^(n-1), ..., e']
    K2, N2 = sum(k**2 for k in kbar), sum(v**2 for v in E)
    a = sum(k * v for k, v in zip(kbar, ebar_dot))
    lagrange = sum((kbar[i] * ebar_dot[j] - kbar[j] * ebar_dot[i])**2
                   for i in range(n - 1) for j in range(i + 1, n - 1))
    return K2 * N2 - a**2, K2 * E[0]**2 + lagrange


def check_cauchy_schwarz():
    """``|kbar^T ebar'| <= ||kbar|| ||x - x_d||`` (squared), n in ORDERS, by Lagrange's identity."""
    for n in ORDERS:
        expr, certificate = cauchy_schwarz_certificate(n)
        verdict = certified_nonnegative(expr, certificate, f"n = {n}")
        if not verdict.holds:
            return verdict
    return Verdict(True, "0", f"Lagrange identity certificates for n in {ORDERS}")


def check_cross_term_bound():
    """``|z| k_l ||E|| - z (g kbar^T ebar' - g~ x_d^(n) - f~) >= 0`` under (2), (3) and the gain
    condition ``k_l >= g_u ||kbar|| + l_g |x_d^(n)| + l_f`` (printed ``l_i``)."""
    g, K, X = sp.Symbol("g", **_pos), sp.Symbol("Kbar", **_nonneg), sp.Symbol("Xdn", **_nonneg)
    mu_1, mu_2, mu_3, mu_g, mu_k = (sp.Symbol(f"mu_{s}", **_nonneg) for s in ("1", "2", "3", "g", "k"))
    # sign(z)-weighted terms, each written through its hypothesis slack:
    rho_1 = K * N - mu_1            # sign(z) kbar^T ebar' <= ||kbar|| ||E||     (Cauchy-Schwarz)
    rho_2 = mu_2 - l_g * N * X      # -sign(z) g~ x_d^(n) <= l_g ||E|| |x_d^(n)|  (2)
    rho_3 = mu_3 - l_f * N          # -sign(z) f~ <= l_f ||E||                    (2)
    gain = (g + mu_g) * K + l_g * X + l_f + mu_k          # k_l, gain condition of (7), g_u = g + mu_g
    z_times_cross = zeta * (g * rho_1 - rho_2 - rho_3)    # z c = |z| sign(z) c
    certificate = zeta * (mu_k * N + mu_g * K * N + g * mu_1 + mu_2 + mu_3)
    return certified_nonnegative(zeta * gain * N - z_times_cross, certificate,
                                 "g_u = g + mu_g (3), hypothesis slacks mu_*")


def check_completing_square():
    """(9): ``-k_s ubar^2 z^2 + |z| ubar = -k_s (|z| ubar - 1/(2 k_s))^2 + 1/(4 k_s)``."""
    return equal(-k_s * ubar**2 * zeta**2 + zeta * ubar,
                 -k_s * (zeta * ubar - 1 / (2 * k_s))**2 + c_ks, "exact identity")


def dV1_outside():
    """dV1/dt for ``|z| >= eps`` from (6), (8), written through the hypotheses' slacks."""
    gdot = alpha - _sigma(1)                              # |g'| <= alpha (3)
    z_cross = zeta * k_l * N - _sigma(2)                  # check_cross_term_bound
    z_uf = -alpha / 2 * zeta**2 - k_l * zeta * N          # check_uf_identity
    z_ui = sp.expand(z * robust_input(z, k_a, k_s, ubar)).subs(z, zeta)   # z u_i = -(..) |z|^2 (7)
    minus_z_ud = zeta * ubar - _sigma(3)                  # |u_d| <= ubar_d (4)
    return sp.Rational(1, 2) * gdot * zeta**2 + z_cross + z_uf + z_ui + minus_z_ud


def check_eq9():
    """(9): ``dV1/dt <= -k_a z^2 + 1/(4 k_s)`` for ``|z| >= eps``."""
    certificate = (_sigma(1) * zeta**2 / 2 + _sigma(2) + _sigma(3)
                   + k_s * (zeta * ubar - 1 / (2 * k_s))**2)
    return certified_nonnegative(-k_a * zeta**2 + c_ks - dV1_outside(), certificate,
                                 "slack of |g'| <= alpha, cross-term bound, |u_d| <= ubar_d, square")


def check_V1_derivative():
    """(8): ``d/dt (g z^2 / 2) = g' z^2 / 2 + z g z'`` (the first line of (9))."""
    G, Z = sp.Function("G", real=True)(t), sp.Function("Z", real=True)(t)
    return equal(sp.diff(G * Z**2 / 2, t), sp.diff(G, t) * Z**2 / 2 + Z * G * sp.diff(Z, t))


# ------------------------------------------------------------- the exponential bound (10)-(15) ---

def check_eq10(rate):
    """(10): ``dV1/dt <= -rate V1 + 1/(4 k_s)`` from (9), V1 = g z^2/2 and g <= g_u."""
    mu_g = sp.Symbol("mu_g", **_nonneg)
    g = g_u - mu_g
    dV1 = -k_a * zeta**2 + c_ks - _sigma(9)               # (9) with its slack
    expr = -rate * g * zeta**2 / 2 + c_ks - dV1
    coefficient = sp.factor(sp.expand(expr - _sigma(9)) / zeta**2)
    certificate = zeta**2 * sp.expand(coefficient) + _sigma(9)
    return certified_nonnegative(expr, certificate, f"rate {rate}, g = g_u - mu_g")


def check_eq11_printed():
    """Printed (11): ``d/dt(V1 e^(-eta t)) = V1' e^(-eta t) + eta V1 e^(-eta t)``."""
    V = sp.Function("V1", real=True)(t)
    return equal(sp.diff(V * sp.exp(-eta * t), t),
                 sp.diff(V, t) * sp.exp(-eta * t) + eta * V * sp.exp(-eta * t))


def check_eq11_corrected():
    """(11) corrected: ``d/dt(V1 e^(eta t)) <= e^(eta t)/(4 k_s)`` under (10)."""
    V = sp.Function("V1", real=True)(t)
    rhs_10 = -eta * V + c_ks - _sigma(10)                 # (10) with its slack
    derivative = sp.diff(V * sp.exp(eta * t), t).subs(sp.Derivative(V, t), rhs_10)
    return certified_nonnegative(c_ks * sp.exp(eta * t) - derivative,
                                 _sigma(10) * sp.exp(eta * t), "slack of (10) times e^(eta t)")


def check_eq12_printed():
    """Printed (12): ``int_0^t e^(-eta tau)/(4 k_s) dtau = (e^(-eta t) - 1)/(4 k_s)``."""
    integral = sp.integrate(sp.exp(-eta * tau) * c_ks, (tau, 0, t))
    return equal(integral, c_ks * (sp.exp(-eta * t) - 1))


def comparison_bound():
    """``W(t) = V1(0) e^(-eta t) + (1 - e^(-eta t)) / (4 k_s eta)``, the corrected (13)."""
    V0 = sp.Symbol("V1_0", **_nonneg)
    return V0, V0 * sp.exp(-eta * t) + c_ks / eta * (1 - sp.exp(-eta * t))


def check_eq12_13_corrected():
    """(12)-(13) corrected: ``V1(t) <= W(t)``: W solves (10) with equality from V1(0), and
    ``d/dt((V1 - W) e^(eta t)) = -sigma_10 e^(eta t) <= 0`` with ``(V1 - W)(0) = 0``."""
    V = sp.Function("V1", real=True)(t)
    V0, W = comparison_bound()
    integral = equal(sp.integrate(sp.exp(eta * tau) * c_ks, (tau, 0, t)),
                     c_ks * (sp.exp(eta * t) - 1) / eta)
    if not integral.holds:
        return Verdict(False, integral.residual, "int_0^t e^(eta tau)/(4 k_s)")
    ode = zero_residual(sp.diff(W, t) + eta * W - c_ks)
    start = zero_residual(W.subs(t, 0) - V0)
    if not (ode.holds and start.holds):
        return Verdict(False, ode.residual if not ode.holds else start.residual, "W' = -eta W + c")
    derivative = sp.diff((V - W) * sp.exp(eta * t), t).subs(
        sp.Derivative(V, t), -eta * V + c_ks - _sigma(10))
    return certified_nonnegative(-derivative, _sigma(10) * sp.exp(eta * t),
                                 "W' = -eta W + 1/(4 k_s), W(0) = V1(0); (V1 - W) e^(eta t) non-increasing")


def check_RV1_printed():
    """Printed (13): from (10), ``V1 <= V1(0) e^(-eta t) + 1/(4 k_s)``. Witness: W of (10) with
    equality, V1(0) = 0, eta = 1/2, at ``e^(-eta t) = 1/4``: W = 3/(8 k_s) > 1/(4 k_s)."""
    V0, W = comparison_bound()
    claim = V0 * sp.exp(-eta * t) + c_ks - W              # printed bound minus an admissible V1
    claim = claim.subs(sp.exp(-eta * t), sp.Rational(1, 4))
    return refuted_at(claim, {V0: 0, eta: sp.Rational(1, 2), k_s: 1},
                      "W satisfies (10) with equality; the printed bound drops the factor 1/eta")


def radius_squared(rate):
    """Radius^2 of R_z implied by (13)-(15) at rate ``rate``: ``(2/g_l) / (4 k_s rate)``."""
    return 2 / g_l * c_ks / rate


def check_eq14():
    """(14): ``z^2 <= (2/g_l) V1`` from V1 = g z^2/2 and g >= g_l."""
    mu = sp.Symbol("mu_l", **_nonneg)
    V1 = (g_l + mu) * zeta**2 / 2
    return certified_nonnegative(2 / g_l * V1 - zeta**2, mu * zeta**2 / g_l, "g = g_l + mu_l")


def check_eq15_sqrt():
    """(15): ``sqrt(b^2 + c^2) <= |b| + |c|`` (squared: ``(|b| + |c|)^2 - b^2 - c^2 = 2|b||c|``)."""
    b, c = sp.symbols("b_abs c_abs", **_nonneg)
    return certified_nonnegative((b + c)**2 - b**2 - c**2, 2 * b * c, "both sides non-negative")


def check_radius_printed(printed_radius_squared, detail):
    """A printed radius^2 against the one (13)-(15) imply at eta = k_a/(2 g_u): refuted when an
    admissible constant set gives a smaller printed radius."""
    implied = radius_squared(k_a / (2 * g_u))
    witness = {g_l: 1, g_u: 2, k_a: 1, k_s: 1}
    verdict = refuted_at(printed_radius_squared - implied, witness, detail)
    if verdict.holds:
        return verdict
    return Verdict(False, f"{verdict.residual}; implied r^2 = {sp.sstr(sp.simplify(implied))}",
                   verdict.detail)


def check_radius_corrected():
    """R_z radius^2 = ``1/(2 g_l k_s eta)`` = ``g_u/(g_l k_a k_s)`` at eta = k_a/(2 g_u)."""
    first = equal(radius_squared(eta), 1 / (2 * g_l * k_s * eta))
    second = equal(radius_squared(k_a / (2 * g_u)), g_u / (g_l * k_a * k_s))
    if not (first.holds and second.holds):
        return Verdict(False, first.residual if not first.holds else second.residual)
    return Verdict(True, "0", "from (14) and the corrected (13): z^2 <= (2/g_l)(V1(0) e^(-eta t) "
                   "+ 1/(4 k_s eta))")


# ------------------------------------------------------------- learning branch (16)-(19) ---

def check_learning_relation(printed=False):
    """(7) -> (18): ``u~_i(t - T) = u~_i(t) + gamma z`` with u~_i = u_i - u_d, u_d T-periodic."""
    u_i_prev, u_f_prev, u_d = sp.symbols("u_i_prev u_f_prev u_d", real=True)
    stored = u_f_prev if printed else u_i_prev
    u_i_now = learning_input(stored, z, gamma)
    return equal(u_i_prev - u_d, (u_i_now - u_d) + gamma * z,
                 "u_d(t - T) = u_d(t) (assumptions 3, 4)")


def check_integral_derivative(printed=False):
    """(17): ``d/dt int_{t-T}^t u~^2 = u~(t)^2 - u~(t-T)^2`` (printed: without the squares)."""
    u = sp.Function("u_tilde", real=True)
    derivative = sp.diff(sp.Integral(u(tau)**2, (tau, t - T, t)), t).doit()
    if printed:
        return equal(derivative, u(t) - u(t - T))
    return equal(derivative, u(t)**2 - u(t - T)**2)


def dV2_inside():
    """dV2/dt for ``|z| < eps`` from (6), (16), (17), written through the slacks."""
    u_tilde = sp.Symbol("u_tilde", real=True)             # u~_i(t)
    u_tilde_prev = u_tilde + gamma * z                     # check_learning_relation
    gdot = alpha - _sigma(1)
    z_cross = zeta * k_l * N - _sigma(2)
    z_uf = -alpha / 2 * z**2 - k_l * zeta * N              # z^2 = |z|^2
    return (sp.Rational(1, 2) * gdot * z**2 + z_cross + z_uf + z * u_tilde
            + (u_tilde**2 - u_tilde_prev**2) / (2 * gamma))


def check_eq18():
    """(18) corrected: ``dV2/dt <= -(gamma/2) z^2``."""
    return certified_nonnegative(-gamma / 2 * z**2 - dV2_inside(),
                                 _sigma(1) * z**2 / 2 + _sigma(2), "slacks of |g'| <= alpha and the cross term")


def check_eq18_printed():
    """Printed (18): ``dV2/dt <= -(1/(2 gamma)) z^2``; witness: slacks 0, gamma = 1/2, z = 1."""
    u_tilde = sp.Symbol("u_tilde", real=True)
    witness = {_sigma(1): 0, _sigma(2): 0, gamma: sp.Rational(1, 2), z: 1, zeta: 1, u_tilde: 0,
               alpha: 0, k_l: 1, N: 1}
    return refuted_at(-z**2 / (2 * gamma) - dV2_inside(), witness,
                      "(1/(2 gamma)) gamma^2 z^2 = (gamma/2) z^2, not z^2/(2 gamma)")


def check_eq19():
    """(19): ``Phi = V2(0) - V2(t) - (gamma/2) int_0^t z^2`` has ``Phi(0) = 0``, ``Phi' = sigma >= 0``
    under (18), and V2 >= 0; hence ``(gamma/2) int_0^t z^2 <= V2(0)`` (z in L2)."""
    V2, Zf = sp.Function("V2", real=True), sp.Function("Z", real=True)
    sigma = sp.Function("sigma", nonnegative=True)(t)
    phi = V2(0) - V2(t) - gamma / 2 * sp.Integral(Zf(tau)**2, (tau, 0, t))
    derivative = sp.diff(phi, t).doit().subs(sp.Derivative(V2(t), t), -gamma / 2 * Zf(t)**2 - sigma)
    if not zero_residual(derivative - sigma).holds:
        return Verdict(False, sp.sstr(derivative - sigma), "Phi' = sigma")
    if phi.subs(t, 0).doit() != 0:
        return Verdict(False, sp.sstr(phi.subs(t, 0).doit()), "Phi(0) = 0")
    g, J = sp.Symbol("g", **_pos), sp.Symbol("J", **_nonneg)   # J = int_{t-T}^t u~^2 >= 0
    V2_value = g * z**2 / 2 + J / (2 * gamma)
    return certified_nonnegative(V2_value, V2_value, "Phi(0) = 0, Phi' = sigma >= 0; V2 = g z^2/2 + J/(2 gamma) >= 0")


def check_eq19_printed():
    """Printed (19) coefficient: ``(1/(2 gamma)) int z^2 <= V2(0) - V2(t)``; with (18) at equality,
    ``V2(0) - V2(t) = (gamma/2) int z^2``; witness gamma = 1/2, int z^2 = 1."""
    I = sp.Symbol("I_z2", **_nonneg)
    return refuted_at(gamma / 2 * I - I / (2 * gamma), {gamma: sp.Rational(1, 2), I: 1},
                      "V2 decreases by exactly (gamma/2) int z^2 when the slacks vanish")


def check_hybrid_robust_branch():
    """Mode switching (with the learning memory held while ``|z| >= eps``, see
    :mod:`symrep.control.nonlinear_repetitive.controller`): V = g z^2/2 + (1/(2 gamma)) int over the
    memory of (w - u_d)^2 has V' = V1' in the robust branch, and V1' <= -k_a z^2 + 1/(4 k_s) <= 0
    there when ``eps^2 >= 1/(4 k_a k_s)``. With (18) in the learning branch, V never increases."""
    eps, delta, mu = sp.Symbol("eps", **_pos), sp.Symbol("delta", **_nonneg), sp.Symbol("mu_eps", **_nonneg)
    dV1 = -k_a * zeta**2 + c_ks - _sigma(9)                          # (9) with its slack
    expr = (-dV1).subs(zeta, eps + delta).subs(eps, sp.sqrt(c_ks / k_a + mu))   # |z| = eps + delta
    root = sp.sqrt(c_ks / k_a + mu)
    certificate = k_a * mu + k_a * (2 * root * delta + delta**2) + _sigma(9)
    return certified_nonnegative(expr, certificate, "|z| = eps + delta, eps^2 = 1/(4 k_a k_s) + mu_eps")


def obligations():
    """All Seo & Lee proof obligations (model-free: they hold for every plant of the class)."""
    O = Obligation
    eta_paper = k_a / (2 * g_u)
    return [
        O("eq4_error_equation", MODEL, "(4) from (1), (4): g(x)e^(n) + (g(x)-g(x_d))x_d^(n) + f(x)-f(x_d) = u - u_d",
          lambda: check_all_orders(check_error_equation)),
        O("eq6_z_dynamics", MODEL, "(6) with z = e^(n-1) + kbar^T ebar (5): g z' = g kbar^T ebar' - g~ x_d^(n) - f~ + u - u_d",
          lambda: check_all_orders(check_z_dynamics)),
        O("eq6_printed_literal", MODEL, "(6) as transcribed, without derivatives: g z = g kbar^T ebar - g~ x_d^(n) - f~ + u - u_d",
          lambda: check_all_orders(check_z_dynamics, printed=True), erratum=True),
        O("eq8_V1_derivative", MODEL, "(8)-(9): d/dt (g z^2/2) = g' z^2/2 + z g z'", check_V1_derivative),
        O("eq9_uf_printed", MODEL, "(7) printed u_f = -(alpha/2 + k_l sign z) z gives z u_f <= -(alpha/2) z^2 - k_l |z| ||E|| (needed for (9))",
          check_uf_printed, erratum=True),
        O("eq9_uf_corrected", MODEL, "u_f = -(alpha/2) z - k_l ||x - x_d|| sign(z) gives z u_f = -(alpha/2) z^2 - k_l |z| ||x - x_d||",
          check_uf_identity),
        O("eq9_cross_term_needs_full_error", MODEL, "the (9) bound with ||ebar|| (not ||x - x_d||): |kbar^T ebar'| <= ||kbar|| ||ebar||",
          check_cross_term_with_ebar, erratum=True),
        O("eq9_cauchy_schwarz", MODEL, "(9): |kbar^T ebar'| <= ||kbar|| ||x - x_d|| (Lagrange identity)", check_cauchy_schwarz),
        O("eq9_cross_term_bound", MODEL, "(9): z (g kbar^T ebar' - g~ x_d^(n) - f~) <= k_l |z| ||x - x_d|| under (2), (3), k_l >= g_u||kbar|| + l_g|x_d^(n)| + l_f",
          check_cross_term_bound),
        O("eq9_completing_square", MODEL, "(9): -k_s ubar^2 z^2 + |z| ubar = -k_s(|z| ubar - 1/(2k_s))^2 + 1/(4k_s)",
          check_completing_square),
        O("eq9_bound", MODEL, "(9): for |z| >= eps, dV1/dt <= -k_a z^2 + 1/(4 k_s)", check_eq9),
        O("eq10_rate_paper", MODEL, "(10): dV1/dt <= -eta V1 + 1/(4k_s) with eta = k_a/(2 g_u)",
          lambda: check_eq10(eta_paper)),
        O("eq10_rate_sharp", MODEL, "(10) also holds with eta = 2 k_a/g_u (the paper's eta is conservative by 4)",
          lambda: check_eq10(2 * k_a / g_u)),
        O("eq11_printed", MODEL, "(11) printed: d/dt(V1 e^(-eta t)) = V1' e^(-eta t) + eta V1 e^(-eta t)",
          check_eq11_printed, erratum=True),
        O("eq11_corrected", MODEL, "(11) corrected: d/dt(V1 e^(eta t)) <= e^(eta t)/(4 k_s)", check_eq11_corrected),
        O("eq12_printed", MODEL, "(12) printed: int_0^t e^(-eta tau)/(4k_s) dtau = (e^(-eta t) - 1)/(4k_s)",
          check_eq12_printed, erratum=True),
        O("eq12_13_corrected", MODEL, "(12)-(13) corrected: V1 <= V1(0) e^(-eta t) + (1 - e^(-eta t))/(4 k_s eta)",
          check_eq12_13_corrected),
        O("eq13_RV1_printed", MODEL, "(13) printed: V1 <= V1(0) e^(-eta t) + 1/(4 k_s), i.e. R_V1 = {V1 <= 1/(4k_s)}",
          check_RV1_printed, erratum=True),
        O("eq14_z_bound", MODEL, "(14): z^2 <= (2/g_l) V1", check_eq14),
        O("eq15_sqrt_split", MODEL, "(15): sqrt(b^2 + c^2) <= |b| + |c|", check_eq15_sqrt),
        O("Rz_radius_corrected", MODEL, "R_z = {|z| <= sqrt(1/(2 g_l k_s eta))} = {|z| <= sqrt(g_u/(g_l k_a k_s))}, rate eta = k_a/(2 g_u)",
          check_radius_corrected),
        O("Rz_radius_statement", MODEL, "Theorem 1 statement: R_z radius sqrt(1/(g_u k_s)) is what (13)-(15) imply",
          lambda: check_radius_printed(1 / (g_u * k_s), "g_l = 1, g_u = 2, k_a = 1, k_s = 1 (eta = 1/4)"),
          erratum=True),
        O("Rz_radius_proof", MODEL, "proof after (15): R_z radius sqrt(1/(2 g_l k_s)) is what (13)-(15) imply",
          lambda: check_radius_printed(1 / (2 * g_l * k_s), "g_l = 1, g_u = 2, k_a = 1, k_s = 1 (eta = 1/4)"),
          erratum=True),
        O("eq7_learning_printed", MODEL, "(7) printed learning branch u_i = u_f(t-T) - gamma z gives u~_i(t-T) = u~_i(t) + gamma z",
          lambda: check_learning_relation(printed=True), erratum=True),
        O("eq7_learning_relation", MODEL, "(7) with u_i = u_i(t-T) - gamma z: u~_i(t-T) = u~_i(t) + gamma z",
          check_learning_relation),
        O("eq17_printed", MODEL, "(17) printed: d/dt int_{t-T}^t u~^2 = u~(t) - u~(t-T)",
          lambda: check_integral_derivative(printed=True), erratum=True),
        O("eq17_integral_derivative", MODEL, "(17): d/dt int_{t-T}^t u~^2 = u~(t)^2 - u~(t-T)^2",
          check_integral_derivative),
        O("eq18_printed", MODEL, "(18) printed: dV2/dt <= -(1/(2 gamma)) z^2", check_eq18_printed, erratum=True),
        O("eq18_V2_derivative", MODEL, "(18) corrected: for |z| < eps, dV2/dt <= -(gamma/2) z^2", check_eq18),
        O("eq19_printed", MODEL, "(19) printed: (1/(2 gamma)) int_0^t z^2 <= V2(0) - V2(t)", check_eq19_printed,
          erratum=True),
        O("eq19_L2", MODEL, "(19) corrected: (gamma/2) int_0^t z^2 <= V2(0), so z in L2", check_eq19),
        O("hybrid_robust_branch", MODEL, "with the memory held while |z| >= eps and eps^2 >= 1/(4 k_a k_s), "
          "V (16) does not increase in the robust branch either (not in the paper)", check_hybrid_robust_branch),
    ]
