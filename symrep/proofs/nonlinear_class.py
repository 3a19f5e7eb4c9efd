"""Proof obligations of one Seo & Lee model file (kind ``nonlinear_class``): the error equation (6)
for the model's own f and g, periodicity of x_d and u_d (assumptions 3, 4), and that the
controller symrep emits for it is the form of (7) that :mod:`symrep.apps.nonlinear_repetitive.obligations` proves.

Assumption *bounds* (g_l <= g <= g_u, Lipschitz constants, gain condition) are not obligations:
they are reported by ``symrep assumptions MODEL``
(:mod:`symrep.proofs.nonlinear_class_assumptions`).
"""

from functools import lru_cache

import sympy as sp

from symrep.control.nonlinear_repetitive.law import (control_law, error_coordinates, exact, on_trajectory,
                                                     reference_input)
from symrep.models import load_model
from symrep.proofs.exact import equal, zero_residual
from symrep.proofs.obligation import Obligation, Verdict


@lru_cache(maxsize=None)
def _model(model_ref):
    return load_model(model_ref)


def check_model_error_equation(model):
    """(6) for this model's f, g with generic x(t), x_d(t)."""
    t, n = model.t, model.n
    x, xd = sp.Function("x", real=True)(t), sp.Function("x_d", real=True)(t)
    X, Xd = [sp.diff(x, t, k) for k in range(n)], [sp.diff(xd, t, k) for k in range(n)]
    kbar = [exact(k) for k in model.kbar]
    coords = error_coordinates(X, Xd, kbar)
    g, gd = on_trajectory(model, model.g, x), on_trajectory(model, model.g, xd)
    f, fd = on_trajectory(model, model.f, x), on_trajectory(model, model.f, xd)
    u, u_d = g * sp.diff(x, t, n) + f, gd * sp.diff(xd, t, n) + fd
    cross = g * (sp.Matrix(kbar).T * coords.ebar.diff(t))[0, 0]
    return equal(g * sp.diff(coords.z, t), cross - (g - gd) * sp.diff(xd, t, n) - (f - fd) + u - u_d,
                 f"g = {model.g_text}, f = {model.f_text}")


def check_periodic(model, expr):
    """``expr(t + T) - expr(t) = 0`` exactly, T = the model's period."""
    period = exact(model.period)
    return zero_residual(expr.subs(model.t, model.t + period) - expr, f"T = {period}")


def check_controller_form(model):
    """The emitted u_f and u_i branches equal (7) in the proved form, built here independently
    from the model's numbers: ``u_f = -(alpha/2) z - k_l ||x - x_d|| sign(z)``."""
    law = control_law(model)
    c = {k: exact(v) for k, v in model.constants.items()}
    x, xd = law.coordinates.x, law.coordinates.xd
    n = model.n
    e = [x[i] - xd[i] for i in range(n)]
    z = e[n - 1] + sum(exact(k) * e[n - 2 - j] for j, k in enumerate(model.kbar))
    expected = {
        "u_f": -c["alpha"] / 2 * z - c["k_l"] * sp.sqrt(sum(v**2 for v in e)) * sp.sign(z),
        "u_learn": law.u_i_prev - c["gamma"] * z,
        "u_robust": -(c["k_a"] + c["k_s"] * c["ubar_d"]**2) * z,
    }
    for name, value in expected.items():
        difference = sp.simplify(getattr(law, name) - value)
        if difference != 0:
            return Verdict(False, sp.sstr(difference), name)
    return Verdict(True, "0", "u_f, u_i (learning), u_i (robust) as proved")


def obligations(model_ref):
    """The model-specific obligations of a ``nonlinear_class`` model."""
    model = _model(model_ref)
    name = model.name
    return [
        Obligation("eq6_for_model", name, "(6) holds for this model's g(x), f(x)",
                   lambda: check_model_error_equation(model)),
        Obligation("xd_periodic", name, "assumption 3: x_d(t + T) = x_d(t)",
                   lambda: check_periodic(model, model.x_d)),
        Obligation("ud_periodic", name, "assumption 4: u_d = g(x_d) x_d^(n) + f(x_d) (4) is T-periodic",
                   lambda: check_periodic(model, reference_input(model))),
        Obligation("controller_is_proved_form", name,
                   "the emitted controller implements (7) with the corrected u_f and u_i(t - T)",
                   lambda: check_controller_form(model)),
    ]
