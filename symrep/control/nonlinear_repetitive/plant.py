"""The plant (1) ``g(x) x^(n) + f(x) = u`` of a nonlinear-class model solved for the highest
derivative (the numerical ODE is :class:`symrep.simulation.nonlinear_class_plant.Plant`).
"""

import sympy as sp


def forward_map(model):
    """``x^(n) = (u - f(x)) / g(x)`` as a SymPy expression in ``x1..xn`` and the symbol ``u``."""
    u = sp.Symbol("u", real=True)
    return (u - model.f) / model.g, u
