"""The plant (1) ``g(x) x^(n) + f(x) = u`` of a nonlinear-class model as a numerical ODE, and its
reference signals, for simulation.

``x^(n) = (u - f(x)) / g(x)``; the state derivative is ``(x2, ..., xn, x^(n))``. A zero-order-hold
input is integrated with classical Runge-Kutta (fixed sub-steps per control sample).
"""

import numpy as np
import sympy as sp

from symrep.control.nonlinear_repetitive.plant import forward_map
from symrep.errors import DomainError
from symrep.simulation.integrators import rk4_step


class Plant:
    """Numerical plant of a :class:`~symrep.models.nonlinear_class.NonlinearClassModel`."""

    def __init__(self, model):
        self.model = model
        acceleration, u = forward_map(model)
        self._accel = sp.lambdify(list(model.state) + [u], acceleration, modules="math")
        self._g = sp.lambdify(list(model.state), model.g, modules="math")
        self._reference = sp.lambdify(model.t, model.reference_derivatives(model.n), modules="math")

    def derivative(self, x, u):
        """``dx/dt`` at state ``x`` under input ``u``; DomainError when g(x) <= 0."""
        if self._g(*x) <= 0:
            raise DomainError(f"g(x) = {self._g(*x):g} <= 0 at x = {list(x)}: the plant (1) is singular")
        return np.append(x[1:], self._accel(*x, u))

    def rk4(self, x, u, dt, substeps):
        """State after ``dt`` seconds of constant input ``u`` (RK4, ``substeps`` steps)."""
        h = dt / substeps
        for _ in range(substeps):
            x = rk4_step(lambda state: self.derivative(state, u), x, h)
        return x

    def reference(self, t):
        """``[x_d, ..., x_d^(n)]`` at time ``t`` (the last entry is x_d^(n))."""
        return np.array(self._reference(t), dtype=float)

    def g_value(self, x):
        """``g(x)``."""
        return float(self._g(*x))
