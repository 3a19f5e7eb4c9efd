"""The repetitive controller (7) of Seo & Lee in discrete time, in Python (the reference the generated
C controller is checked against, and the controller of ``symrep simulate nonlinear-repetitive``).

Sampled at ``rate_hz``; one step at sample k:

* ``z, ||x - x_d||`` from the measured state and the reference (5);
* ``u_f = -(alpha/2) z - k_l ||x - x_d|| sign(z)`` (7, corrected);
* ``|z| < eps``: ``u_i = buffer[k mod N] - gamma z`` (learning, ``buffer[k mod N] = u_i`` of the
  previous period), else ``u_i = -(k_a + k_s ubar_d^2) z``;
* learning: ``buffer[k mod N] = u_i``; robust: the buffer is left as it is (learning paused);
  the output is ``u = u_f + u_i``.

``N = T * rate_hz`` (one period). The buffer starts at zero (no prior learning).

The buffer is the *learning memory* w: the paper (7) writes ``u_i(t - T)``, and its text says the
learning "stops" outside ``|z| < eps``. Storing the robust-branch values too (``memory="literal"``)
replays ``-(k_a + k_s ubar_d^2) z`` of the initial transient (about -100 N m on the example) one
period later as if it were learned; the learning update removes such a short pulse only slowly
(through the zero-order hold, z at a sample does not see that sample's input), so the tracking
error stays about ten times larger (``symrep simulate nonlinear-repetitive`` reports the ablation). With the
memory held, the learning-case relation ``w(t - T) - u_d = u~_i(t) + gamma z``
of (18) holds exactly and the integral term of V2 (16), taken over the memory, is constant while
the robust branch acts, so (9) and (18) combine into one Lyapunov argument across mode switches.
"""

from dataclasses import dataclass

import numpy as np
import sympy as sp

from symrep.control.nonlinear_repetitive.law import control_law, exact, learning_input
from symrep.errors import DomainError


@dataclass
class StepInfo:
    """Diagnostics of one step: ``z``, ``||x - x_d||``, ``u_f``, ``u_i``, ``learning`` (mode)."""

    z: float
    norm_E: float
    u_f: float
    u_i: float
    learning: bool


def _numeric(law, expressions):
    """One NumPy-callable ``(x, xd, u_i_prev) -> tuple`` for ``expressions`` of the law."""
    c = law.coordinates
    args = list(c.x) + list(c.xd) + [law.u_i_prev]
    return sp.lambdify(args, expressions, modules="math", cse=True)


class NonlinearRepetitiveController:
    """Discrete-time controller (7) with a one-period delay buffer of the learning input.

    Parameters
    ----------
    model : NonlinearClassModel
        Plant class model (constants, kbar, period, controller rate).
    switching : sympy.Expr, optional
        Replacement for u_f in the law's symbols (the classic comparison controller passes
        ``-(alpha/2) z - K sign(z)``); default the proved u_f.
    memory : {"hold", "literal"}
        What the delay buffer stores in the robust branch (see the module docstring).
    """

    def __init__(self, model, switching=None, memory="hold"):
        if memory not in ("hold", "literal"):
            raise ValueError(f"memory must be 'hold' or 'literal' (got {memory!r})")
        self.memory = memory
        self.model = model
        self.law = control_law(model)
        self.n = model.n
        self.buffer_length = model.buffer_length
        self.eps = float(self.law.eps)
        u_f = self.law.u_f if switching is None else switching
        c = self.law.coordinates
        self._terms = _numeric(self.law, (c.z, c.norm_E, u_f, self.law.u_robust))
        self._gamma = float(exact(model.constants["gamma"]))
        self.reset()

    def reset(self):
        """Clear the delay buffer (no learning) and restart at sample 0."""
        self.buffer = np.zeros(self.buffer_length)
        self.head = 0

    def step(self, x, xd):
        """One control step: returns ``(u, StepInfo)``; state untouched on non-finite input.

        Parameters
        ----------
        x : array_like, shape (n,)
            Measured state ``(x, x', ..., x^(n-1))``.
        xd : array_like, shape (n,)
            Reference ``(x_d, ..., x_d^(n-1))`` at this sample.
        """
        x, xd = np.asarray(x, dtype=float), np.asarray(xd, dtype=float)
        if x.shape != (self.n,) or xd.shape != (self.n,):
            raise DomainError(f"x and xd must have shape ({self.n},), got {x.shape}, {xd.shape}")
        if not (np.all(np.isfinite(x)) and np.all(np.isfinite(xd))):
            raise DomainError("x and xd must be finite (NaN/Inf given); controller state untouched")
        stored = float(self.buffer[self.head])
        z, norm_E, u_f, u_robust = self._terms(*x, *xd, stored)
        learning = abs(z) < self.eps
        u_i = float(learning_input(stored, z, self._gamma)) if learning else u_robust
        u = u_f + u_i
        if not np.isfinite(u):
            raise DomainError("control output overflowed; controller state untouched")
        if learning or self.memory == "literal":
            self.buffer[self.head] = u_i
        self.head = (self.head + 1) % self.buffer_length
        return u, StepInfo(z, norm_E, u_f, u_i, learning)


def classic_switching(model, magnitude):
    """u_f of the classic comparison: ``-(alpha/2) z - K sign(z)``, constant magnitude K."""
    law = control_law(model)
    z = law.coordinates.z
    return -exact(model.constants["alpha"]) / 2 * z - exact(magnitude) * sp.sign(z)
