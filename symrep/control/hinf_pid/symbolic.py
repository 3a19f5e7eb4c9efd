"""The inverse-optimal H-infinity PID of Hong (2007), equations (21)-(46), in SymPy for n joints.

Two generic plants are used (both "generic symmetric M(q), generic C(q, v) constrained only by
Mdot = C + C^T"):

* :func:`symbol_plant` -- M, C as matrices of independent symbols ``m_ij = m_ji`` and ``c_ij``;
  the time derivative of M along a trajectory is *defined* as ``C + C^T`` (the constraint). All
  residuals are rational in these symbols, so ``zero_residual`` decides them.
* :func:`function_plant` -- M entries as undefined functions ``m_ij(q)`` of ``q = q_d(t) - e``
  (so V(x, t) really depends on t and x, and V_t, V_x are taken by differentiation) and
  ``C = Mdot/2 + S`` with S a generic skew-symmetric symbol matrix: exactly the set of matrices
  with ``C + C^T = Mdot`` (a bijective parametrisation), Mdot derived by the chain rule.

Notation as in the paper: ``e = q_d - q``, ``s = e' + K_P e + K_I int e``, ``x = [int e, e, e']``,
gains K, K_P, K_I diagonal with positive entries, gamma > 0.
"""

from dataclasses import dataclass

import sympy as sp


@dataclass(frozen=True)
class Gains:
    """Diagonal gain matrices of positive symbols and the L2 gain gamma (28), (32)."""

    K: sp.Matrix
    KP: sp.Matrix
    KI: sp.Matrix
    gamma: sp.Symbol

    @property
    def n(self):
        """Number of joints."""
        return self.K.shape[0]


@dataclass(frozen=True)
class ErrorState:
    """The error state of (24): ``z = int e``, ``e`` and ``ed = e'`` (each n x 1)."""

    z: sp.Matrix
    e: sp.Matrix
    ed: sp.Matrix

    @property
    def x(self):
        """x = [int e; e; e'] (3n x 1)."""
        return sp.Matrix.vstack(self.z, self.e, self.ed)


@dataclass(frozen=True)
class SymbolPlant:
    """M (symmetric symbols), C (symbols) and Mdot := C + C^T, the only constraint on C."""

    M: sp.Matrix
    C: sp.Matrix

    @property
    def Mdot(self):
        """dM/dt along the motion, eliminated by the Lagrange property Mdot = C + C^T."""
        return self.C + self.C.T

    def rates(self):
        """{m_ij: dm_ij/dt} for the upper triangle, for :func:`time_derivative`."""
        n = self.M.shape[0]
        return {self.M[i, j]: self.Mdot[i, j] for i in range(n) for j in range(i, n)}


@dataclass(frozen=True)
class FunctionPlant:
    """M(q) as undefined functions of ``q = q_d(t) - e``; ``C = Mdot/2 + S``, S generic skew."""

    t: sp.Symbol
    qd: sp.Matrix
    M: sp.Matrix
    S: sp.Matrix
    e_of_t: dict     # e_i -> e_i(t), to differentiate along the motion
    back: dict       # e_i(t) -> e_i, e_i'(t) -> ed_i

    def total_derivative(self, expr):
        """d/dt of ``expr(q_d(t) - e(t), t)`` along the motion, with e' renamed ``ed``."""
        return expr.xreplace(self.e_of_t).diff(self.t).xreplace(self.back)

    @property
    def Mdot(self):
        """dM/dt along the motion (chain rule through q = q_d(t) - e)."""
        return self.total_derivative(self.M)

    @property
    def C(self):
        """The generic C with C + C^T = Mdot."""
        return self.Mdot / 2 + self.S


def symbolic_gains(n):
    """K = diag(k_i), K_P = diag(kp_i), K_I = diag(ki_i), all positive; gamma positive."""
    def diag(prefix):
        return sp.diag(*sp.symbols(f"{prefix}1:{n + 1}", positive=True))
    return Gains(diag("k"), diag("kp"), diag("ki"), sp.Symbol("gamma", positive=True))


def error_state(n):
    """Real symbols z_i (int e), e_i, ed_i (e')."""
    vector = lambda prefix: sp.Matrix(sp.symbols(f"{prefix}1:{n + 1}", real=True))  # noqa: E731
    return ErrorState(vector("z"), vector("e"), vector("ed"))


def symmetric_symbols(prefix, n):
    """An n x n symmetric matrix of real symbols ``<prefix>ij``, i <= j."""
    M = sp.zeros(n, n)
    for i in range(n):
        for j in range(i, n):
            M[i, j] = M[j, i] = sp.Symbol(f"{prefix}{i + 1}{j + 1}", real=True)
    return M


def skew_symbols(prefix, n):
    """An n x n skew-symmetric matrix of real symbols ``<prefix>ij``, i < j."""
    S = sp.zeros(n, n)
    for i in range(n):
        for j in range(i + 1, n):
            S[i, j] = sp.Symbol(f"{prefix}{i + 1}{j + 1}", real=True)
            S[j, i] = -S[i, j]
    return S


def symbol_plant(n):
    """:class:`SymbolPlant` with M = [m_ij] symmetric and C = [c_ij] unconstrained symbols."""
    C = sp.Matrix(n, n, lambda i, j: sp.Symbol(f"c{i + 1}{j + 1}", real=True))
    return SymbolPlant(symmetric_symbols("m", n), C)


def function_plant(n, state):
    """:class:`FunctionPlant`: ``m_ij(q)`` with ``q = q_d(t) - e`` and Mdot by the chain rule.

    Mdot is derived, not typed: e is made a function of t, every m_ij(q_d(t) - e(t)) is
    differentiated by SymPy, and e' is renamed to the state symbol ``ed``.
    """
    t = sp.Symbol("t", real=True)
    qd = sp.Matrix([sp.Function(f"qd{i + 1}")(t) for i in range(n)])
    q = qd - state.e
    M = sp.zeros(n, n)
    for i in range(n):
        for j in range(i, n):
            M[i, j] = M[j, i] = sp.Function(f"m{i + 1}{j + 1}")(*q)
    e_of_t = {ei: sp.Function(f"{ei}_of_t")(t) for ei in state.e}
    back = {sp.Derivative(f, t): edi for f, edi in zip(e_of_t.values(), state.ed)}
    back.update({f: ei for ei, f in e_of_t.items()})
    return FunctionPlant(t, qd, M, skew_symbols("sk", n), e_of_t, back)


def time_derivative(expr, rates):
    """Chain rule d/dt expr = sum_k d expr/d a_k * rates[a_k] over the symbols a_k in ``rates``."""
    if isinstance(expr, sp.MatrixBase):
        return expr.applyfunc(lambda entry: time_derivative(entry, rates))
    return sum((sp.diff(expr, a) * rate for a, rate in rates.items()), sp.Integer(0))


def identity(n):
    """The n x n identity (``sp.eye``)."""
    return sp.eye(n)


def composite_error(gains, state):
    """s = e' + K_P e + K_I int e (definition under (23))."""
    return state.ed + gains.KP * state.e + gains.KI * state.z


def selector(gains):
    """T = [K_I, K_P, I] (n x 3n), so that s = T x; (34) reads x^T P B = (T x)^T."""
    return sp.Matrix.hstack(gains.KI, gains.KP, identity(gains.n))


def extended_disturbance(M, C, g, d, gains, state, qd_dot, qd_ddot):
    """w of (22), read as ``M (q_d'' + K_P e' + K_I e) + C (q_d' + K_P e + K_I int e) + g + d``.

    The OCR'd text prints ``K_f`` for three of the four gains; this is the only reading with which
    (23) holds (checked by the obligation ``error_model_23``).
    """
    return (M * (qd_ddot + gains.KP * state.ed + gains.KI * state.e)
            + C * (qd_dot + gains.KP * state.e + gains.KI * state.z) + g + d)


def state_space(M, C, gains):
    """A(x, t) and B(x, t) of (24) as printed (M^-1 as adjugate / determinant)."""
    n = gains.n
    Minv = M.adjugate() / M.det(method="berkowitz")
    Z, I = sp.zeros(n, n), identity(n)
    A = sp.Matrix(sp.BlockMatrix([
        [Z, I, Z],
        [Z, Z, I],
        [-Minv * C * gains.KI, -Minv * C * gains.KP - gains.KI, -Minv * C - gains.KP]]))
    B = sp.Matrix.vstack(Z, Z, Minv)
    return A, B


@dataclass(frozen=True)
class FactoredStateSpace:
    """(24) as ``A = A0 - B C T``: A0 = [[0, I, 0], [0, 0, I], [0, -K_I, -K_P]], B = [0; 0; M^-1],
    ``CT = C T`` with T = [K_I, K_P, I]. Equal to the printed A (obligation ``state_space_24``);
    products with A are formed through this split so that M^-1 only ever meets B."""

    A0: sp.Matrix
    B: sp.Matrix
    CT: sp.Matrix

    @property
    def A(self):
        """The assembled A (for comparison with the printed one)."""
        return self.A0 - self.B * self.CT


def factored_state_space(M, C, gains):
    """:class:`FactoredStateSpace` of (24)."""
    n = gains.n
    Z, I = sp.zeros(n, n), identity(n)
    A0 = sp.Matrix(sp.BlockMatrix([[Z, I, Z], [Z, Z, I], [Z, -gains.KI, -gains.KP]]))
    B = sp.Matrix.vstack(Z, Z, M.adjugate() / M.det(method="berkowitz"))
    return FactoredStateSpace(A0, B, C * selector(gains))


def lyapunov_matrix(M, gains):
    """P(x, t) of (28) as printed (block (i, j) written out, not built from T^T M T)."""
    K, KP, KI = gains.K, gains.KP, gains.KI
    return sp.Matrix(sp.BlockMatrix([
        [KI * M * KI + KI * KP * K, KI * M * KP + KI * K, KI * M],
        [KP * M * KI + KI * K, KP * M * KP + KP * K, KP * M],
        [M * KI, M * KP, M]]))


def control_weight_inverse(gains):
    """R^-1 = K + I/gamma^2, the inverse of R (32)."""
    return gains.K + identity(gains.n) / gains.gamma**2


def control_weight(gains):
    """R = (K + I/gamma^2)^-1 (32) (diagonal, inverted entry-wise)."""
    return control_weight_inverse(gains).applyfunc(lambda a: 1 / a if a != 0 else a)


def state_weight(gains):
    """Q of (33) as printed: diag(K_I^2 K, (K_P^2 - 2 K_I) K, K)."""
    K, KP, KI = gains.K, gains.KP, gains.KI
    return sp.diag(KI**2 * K, (KP**2 - 2 * KI) * K, K)


def printed_riccati_parts(gains):
    """The two matrices printed under (33): ``Pdot + A^T P + P A`` and ``P B K B^T P``."""
    K, KP, KI = gains.K, gains.KP, gains.KI
    Z = sp.zeros(gains.n, gains.n)
    first = sp.Matrix(sp.BlockMatrix([[Z, KI * KP * K, KI * K],
                                      [KI * KP * K, 2 * KI * K, KP * K],
                                      [KI * K, KP * K, Z]]))
    second = sp.Matrix(sp.BlockMatrix([[KI**2 * K, KI * KP * K, KI * K],
                                       [KI * KP * K, KP**2 * K, KP * K],
                                       [KI * K, KP * K, K]]))
    return first, second


def riccati(P, Pdot, ss, Rinv, Q, gamma):
    """Left side of the Riccati form (31): Pdot + A^T P + P A - P B R^-1 B^T P + P B B^T P/gamma^2 + Q.

    ``ss`` is a :class:`FactoredStateSpace`; P must be symmetric (A^T P is formed as (P A)^T;
    (28) is, see ``P_condition_28``).
    """
    PB = _cancel(P * ss.B)                       # M^-1 cancels entry-wise (exact)
    PA = P * ss.A0 - PB * ss.CT
    return Pdot + PA.T + PA - PB * Rinv * PB.T + PB * PB.T / gamma**2 + Q


def _cancel(matrix):
    return matrix.applyfunc(sp.cancel)


def value_function(P, x):
    """V(x, t) = x^T P x / 2."""
    return (x.T * P * x)[0, 0] / 2


def value_gradient(V, x):
    """V_x = dV/dx^T as a 1 x 3n row (by differentiation)."""
    return sp.Matrix([[sp.diff(V, xi) for xi in x]])


def hji(V, x, t, ss, Rinv, Q, gamma):
    """Left side of the HJI (26) for V(x, t), with V_t and V_x taken by differentiation.

    ``ss`` is a :class:`FactoredStateSpace`: ``V_x A x = V_x A0 x - (V_x B) (C T x)``, and ``V_x B``
    is cancelled entry-wise (exact rational simplification) before the products are formed.
    """
    Vx = value_gradient(V, x)
    VxB = _cancel(Vx * ss.B)
    VxAx = (Vx * ss.A0 * x)[0, 0] - (VxB * ss.CT * x)[0, 0]
    return (sp.diff(V, t) + VxAx + (VxB * VxB.T)[0, 0] / (2 * gamma**2)
            - (VxB * Rinv * VxB.T)[0, 0] / 2 + (x.T * Q * x)[0, 0] / 2)


def optimal_control(V, x, B, Rinv):
    """u = -R^-1 B^T V_x^T of (27), V_x by differentiation (n x 1)."""
    return -Rinv * _cancel(value_gradient(V, x) * B).T


def cost_weight(Q, P, B, Rinv):
    """The weight of (45): Q + P B R^-1 B^T P (x^T Q x + u^T R u at the optimal u)."""
    PB = _cancel(P * B)
    return Q + PB * Rinv * PB.T


def cost_factors_46(gains, printed=True):
    """K_Pi and K_gamma of (46); ``printed=False`` gives the corrected K_gamma.

    Printed: off-diagonal ``gamma^2/(k gamma^2 + 1)`` (that is R, not R^-1). Corrected:
    ``(k gamma^2 + 1)/gamma^2 = k + 1/gamma^2`` (R^-1), as (45) requires.
    """
    n, g = gains.n, gains.gamma
    I = identity(n)
    K, KP, KI = gains.K, gains.KP, gains.KI
    k_of = lambda i: K[i, i]  # noqa: E731
    coupling = sp.diag(*[(g**2 / (k_of(i) * g**2 + 1)) if printed else (k_of(i) * g**2 + 1) / g**2
                         for i in range(n)])
    middle = sp.diag(*[2 * KI[i, i] * K[i, i] / KP[i, i]**2 for i in range(n)])
    K_pi = sp.diag(KI, KP, I)
    K_gamma = sp.Matrix(sp.BlockMatrix([[K + coupling, coupling, coupling],
                                        [coupling, K + coupling - middle, coupling],
                                        [coupling, coupling, K + coupling]]))
    return K_pi, K_gamma
