"""The Kim, Kim & Ahn closed loop as a plain NumPy/Python loop: the speed baseline of the generated C
loop (same RK4, same computed torque, same pure-Python controller; M, C and friction lambdified
from the same SymPy derivation the C was generated from)."""

import time
from functools import lru_cache

import numpy as np
import sympy as sp

from symrep.runtime.native import GENERATED
from symrep.apps.fuzzy_repetitive.design import KD, KP, PERIOD, SAMPLE_TIME
from symrep.mechanics.serial_chain_dynamics import derive_serial_chain_dynamics
from symrep.models import load_model
from symrep.apps.fuzzy_repetitive.reproduction import initial_state, mu_hat, python_controllers


@lru_cache(maxsize=None)
def plant_functions(model_ref="scara"):
    """``(M(q), C(q, v), friction(v))`` as NumPy callables."""
    derived = derive_serial_chain_dynamics(load_model(model_ref))
    num, dyn, chain = derived.parameters.substitute, derived.dynamics, derived.chain
    args = list(chain.q) + list(chain.v)
    return tuple(sp.lambdify(args, num(expr), "numpy") for expr in (dyn.M, dyn.C, derived.friction))


def run_numpy(gf, tuning, periods, substeps, generated_dir=GENERATED, gf_perturbed="printed"):
    """One case; the same outputs as :func:`symrep.apps.fuzzy_repetitive.reproduction.run_native`."""
    M_fn, C_fn, F_fn = plant_functions()
    mu = mu_hat(generated_dir).reshape(2, 2)
    omega, kp, kd = np.pi / 2, float(KP), float(KD)
    controllers = python_controllers(gf, tuning, gf_perturbed)

    def closed_loop(t, x, ur):
        q, v = x[:2], x[2:]
        qd = 1 - np.cos(omega * t)
        vd = omega * np.sin(omega * t)
        ad = omega**2 * np.cos(omega * t)
        tau = mu @ (ad + kp * (qd - q) + kd * (vd - v) + ur)
        M = np.asarray(M_fn(*q, *v), float)
        rhs = tau - np.asarray(C_fn(*q, *v), float) @ v - np.asarray(F_fn(*q, *v), float).ravel()
        return np.concatenate([v, np.linalg.solve(M, rhs)])

    samples, h = periods * PERIOD, SAMPLE_TIME / substeps
    q0, v0 = initial_state()
    x = np.concatenate([q0, v0])
    e, ur_log, gains = np.zeros((samples, 2)), np.zeros((samples, 2)), np.zeros((samples, 2))
    e_fine = np.zeros((samples * substeps, 2))
    start = time.perf_counter()
    for k in range(samples):
        t = k * SAMPLE_TIME
        e[k] = (1 - np.cos(omega * t)) - x[:2]
        ur = np.array([controllers[a].step(e[k, a]) for a in range(2)])
        ur_log[k], gains[k] = ur, [c.kr for c in controllers]
        for j in range(substeps):
            ts = t + j * h
            k1 = closed_loop(ts, x, ur)
            k2 = closed_loop(ts + 0.5 * h, x + 0.5 * h * k1, ur)
            k3 = closed_loop(ts + 0.5 * h, x + 0.5 * h * k2, ur)
            k4 = closed_loop(ts + h, x + h * k3, ur)
            x = x + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
            e_fine[k * substeps + j] = (1 - np.cos(omega * (t + (j + 1) * h))) - x[:2]
    return {"e": e, "ur": ur_log, "gain": gains, "e_fine": e_fine, "h": h,
            "seconds": time.perf_counter() - start}
