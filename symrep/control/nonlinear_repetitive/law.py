"""The repetitive controller (7) of Seo & Lee as SymPy expressions, in the form the proof checks
(:mod:`symrep.apps.nonlinear_repetitive.obligations`) settled.

Error coordinates (5): ``E = x - x_d`` (the full state error ``(e, e', ..., e^(n-1))``),
``ebar = [e^(n-2), ..., e', e]``, ``z = e^(n-1) + kbar^T ebar``.

Controller (7), corrected: ``u = u_f + u_i`` with

* ``u_f = -(alpha/2) z - k_l ||E|| sign(z)``: the switching term's magnitude is proportional to the
  tracking error. The printed ``-(alpha/2 + k_l sign(z)) z`` does not give the step (8) -> (9)
  (obligation ``eq9_uf_printed``), and the norm must be the full state error ``||x - x_d||``,
  not ``||ebar||`` (obligation ``eq9_cross_term_needs_full_error``).
* ``u_i = u_i(t - T) - gamma z`` when ``|z| < eps`` (learning; the printed ``u_f(t - T)`` is a typo,
  obligation ``eq7_learning_printed``), ``u_i = -(k_a + k_s ubar_d^2) z`` otherwise.
"""

from dataclasses import dataclass

import sympy as sp


@dataclass(frozen=True)
class ErrorCoordinates:
    """The error signals (5) of an order-``n`` plant, in the state and reference symbols.

    Attributes
    ----------
    x, xd : sympy.Matrix
        State ``(x, ..., x^(n-1))`` and reference ``(x_d, ..., x_d^(n-1))`` (n x 1).
    E : sympy.Matrix
        ``x - xd``.
    ebar : sympy.Matrix
        ``[e^(n-2), ..., e', e]`` ((n-1) x 1).
    z : sympy.Expr
        ``e^(n-1) + kbar^T ebar``.
    norm_E : sympy.Expr
        ``||E||`` (Euclidean).
    """

    x: sp.Matrix
    xd: sp.Matrix
    E: sp.Matrix
    ebar: sp.Matrix
    z: sp.Expr
    norm_E: sp.Expr


def error_coordinates(x, xd, kbar):
    """:class:`ErrorCoordinates` for state ``x``, reference ``xd`` and gains ``kbar`` (5).

    Parameters
    ----------
    x, xd : sequence of sympy.Expr
        Length n, lowest derivative first.
    kbar : sequence
        ``[k_{n-2}, ..., k_0]`` (numbers or symbols).
    """
    x, xd = sp.Matrix(x), sp.Matrix(xd)
    n = x.shape[0]
    E = x - xd
    ebar = sp.Matrix([E[j] for j in range(n - 2, -1, -1)])   # [e^(n-2), ..., e]
    z = E[n - 1] + (sp.Matrix(kbar).T * ebar)[0, 0]
    return ErrorCoordinates(x, xd, E, ebar, z, sp.sqrt(sum(e**2 for e in E)))


def switching_term(z, norm_E, alpha, k_l):
    """Corrected ``u_f = -(alpha/2) z - k_l ||E|| sign(z)`` (7), as proved in (9)."""
    return -alpha / 2 * z - k_l * norm_E * sp.sign(z)


def printed_switching_term(z, alpha, k_l):
    """``u_f = -(alpha/2 + k_l sign(z)) z`` as printed in (7) (refuted by ``eq9_uf_printed``)."""
    return -(alpha / 2 + k_l * sp.sign(z)) * z


def learning_input(u_i_prev, z, gamma):
    """Learning branch of (7), ``|z| < eps``: ``u_i(t) = u_i(t - T) - gamma z(t)``."""
    return u_i_prev - gamma * z


def robust_input(z, k_a, k_s, ubar_d):
    """Robust branch of (7), ``|z| >= eps``: ``u_i = -(k_a + k_s ubar_d^2) z``."""
    return -(k_a + k_s * ubar_d**2) * z


@dataclass(frozen=True)
class ControlLaw:
    """The controller (7) of one model, all constants substituted (exact rationals).

    Attributes
    ----------
    coordinates : ErrorCoordinates
    u_i_prev : sympy.Symbol
        The stored learning input ``u_i(t - T)``.
    u_f, u_learn, u_robust : sympy.Expr
        Switching term and the two branches of ``u_i``.
    eps : sympy.Rational
        Mode threshold: learning iff ``|z| < eps``.
    """

    coordinates: ErrorCoordinates
    u_i_prev: sp.Symbol
    u_f: sp.Expr
    u_learn: sp.Expr
    u_robust: sp.Expr
    eps: sp.Expr


def exact(value):
    """A model float as the exact rational it denotes (``0.5`` -> ``1/2``)."""
    return sp.nsimplify(value, rational=True)


def control_law(model):
    """The :class:`ControlLaw` of a :class:`~symrep.models.nonlinear_class.NonlinearClassModel`."""
    n = model.n
    xd = sp.Matrix(sp.symbols(f"xd0:{n}", real=True))
    c = {k: exact(v) for k, v in model.constants.items()}
    coords = error_coordinates(sp.Matrix(model.state), xd, [exact(k) for k in model.kbar])
    u_i_prev = sp.Symbol("u_i_prev", real=True)
    return ControlLaw(
        coordinates=coords, u_i_prev=u_i_prev,
        u_f=switching_term(coords.z, coords.norm_E, c["alpha"], c["k_l"]),
        u_learn=learning_input(u_i_prev, coords.z, c["gamma"]),
        u_robust=robust_input(coords.z, c["k_a"], c["k_s"], c["ubar_d"]),
        eps=c["eps"],
    )


def on_trajectory(model, expr, signal):
    """``expr`` (in x1..xn) along ``signal(t)``: xi -> d^(i-1) signal / dt^(i-1)."""
    return expr.xreplace({s: sp.diff(signal, model.t, i) for i, s in enumerate(model.state)})


def reference_input(model):
    """``u_d = g(x_d) x_d^(n) + f(x_d)`` (4) as an expression in t."""
    n, x_d = model.n, model.x_d
    return on_trajectory(model, model.g, x_d) * sp.diff(x_d, model.t, n) + on_trajectory(model, model.f, x_d)
