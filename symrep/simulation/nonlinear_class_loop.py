"""Closed loop of a Seo & Lee plant under a sampled controller (Python or generated C).

The controller is sampled at the model's rate (zero-order hold); between samples the plant (1) is
integrated by RK4 with ``substeps`` steps. Any object with ``step(x, xd) -> (u, info)`` works as
controller (``info`` may be ``None``).
"""

from dataclasses import dataclass

import numpy as np

from symrep.simulation.nonlinear_class_plant import Plant

SUBSTEPS = 4   # RK4 steps per control sample (dt/4 = 0.25 ms at 1 kHz)


@dataclass
class Trajectory:
    """Sampled closed-loop signals, one row per control sample k (t_k = k dt).

    Attributes
    ----------
    t : ndarray (K,)
    x : ndarray (K, n)
        State at the sample (before the step's input acts).
    xd : ndarray (K, n + 1)
        ``x_d, ..., x_d^(n)``.
    u, z, norm_E, u_f, u_i : ndarray (K,)
        NaN where the controller gave no diagnostics.
    learning : ndarray (K,) of bool
    """

    t: np.ndarray
    x: np.ndarray
    xd: np.ndarray
    u: np.ndarray
    z: np.ndarray
    norm_E: np.ndarray
    u_f: np.ndarray
    u_i: np.ndarray
    learning: np.ndarray

    @property
    def e(self):
        """Tracking error ``x - x_d``."""
        return self.x[:, 0] - self.xd[:, 0]


def run_closed_loop(model, controller, periods=None, substeps=SUBSTEPS, progress=None):
    """Simulate ``periods`` periods (default the model's) from ``model.initial_state``.

    Parameters
    ----------
    model : NonlinearClassModel
    controller : object
        ``step(x, xd) -> (u, info)``, already reset.
    progress : callable, optional
        Called once per completed period.
    """
    plant = Plant(model)
    n, N, dt = model.n, model.buffer_length, model.dt
    periods = model.periods if periods is None else periods
    K = periods * N
    t = np.arange(K) * dt
    x = np.empty((K, n))
    xd = np.empty((K, n + 1))
    u, z, norm_E, u_f, u_i = (np.full(K, np.nan) for _ in range(5))
    learning = np.zeros(K, dtype=bool)
    state = np.array(model.initial_state, dtype=float)
    for k in range(K):
        x[k], xd[k] = state, plant.reference(t[k])
        u[k], info = controller.step(state, xd[k, :n])
        if info is not None:
            z[k], norm_E[k], u_f[k], u_i[k], learning[k] = (info.z, info.norm_E, info.u_f,
                                                            info.u_i, info.learning)
        state = plant.rk4(state, u[k], dt, substeps)
        if progress is not None and (k + 1) % N == 0:
            progress(f"period {(k + 1) // N}")
    return Trajectory(t, x, xd, u, z, norm_E, u_f, u_i, learning)
