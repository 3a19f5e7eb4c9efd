"""Kim, Kim & Ahn simulation pieces: generated reference/computed torque vs SymPy, the C loop vs the
independent NumPy loop, and the convergence-time / envelope measures."""

import numpy as np
import sympy as sp

from symrep.runtime.native import NativeFunction
from symrep.control.computed_torque import computed_torque, reference
from symrep.mechanics.serial_chain_dynamics import derive_serial_chain_dynamics
from symrep.models import load_model
from symrep.apps.fuzzy_repetitive.reproduction import convergence_times, envelope, mu_hat, run_native
from symrep.apps.fuzzy_repetitive.numpy_loop import run_numpy


def test_generated_reference_and_computed_torque_match_sympy():
    t = sp.Symbol("t")
    exprs = reference(t, 1, sp.pi / 2)
    (qd, vd, ad), status = NativeFunction("fuzzy_repetitive_reference")([1.3])
    assert status == "SYMREP_OK"
    for got, expr in zip((qd, vd, ad), exprs):
        expected = float(expr.subs(t, sp.Rational(13, 10)))
        assert np.allclose(got, expected, rtol=1e-12, atol=1e-15)
    rng = np.random.default_rng(1)
    q, v, qd, vd, ad, ur = (rng.normal(size=2) for _ in range(6))
    mu = rng.normal(size=(2, 2))
    (tau,), status = NativeFunction("fuzzy_repetitive_computed_torque")(q, v, qd, vd, ad, ur, mu)
    expected = computed_torque(*(sp.Matrix(x) for x in (q, v, qd, vd, ad, ur)), sp.Matrix(mu),
                               [324.0] * 2, [25.452] * 2)
    assert status == "SYMREP_OK"
    assert np.allclose(tau.ravel(), np.array(expected, dtype=float).ravel(), rtol=1e-12)


def test_generated_loop_matches_the_numpy_loop():
    # Independent plant code (lambdified M, C, friction and numpy.linalg.solve vs the generated
    # adjugate forward dynamics), same RK4 and controller: agreement to rounding over 2 periods.
    c = run_native("perturbed", "fuzzy", 2, 8)
    ref = run_numpy("perturbed", "fuzzy", 2, 8)
    assert np.max(np.abs(c["e_fine"] - ref["e_fine"])) < 1e-9
    assert np.max(np.abs(c["ur"] - ref["ur"])) < 1e-6   # u_r ~ 1/b0 = 1.6e3 times e


def test_mu_hat_is_1_1_times_the_symbolic_inertia_at_the_initial_pose():
    derived = derive_serial_chain_dynamics(load_model("scara"))
    M0 = derived.parameters.substitute(derived.dynamics.M).subs({q: 0 for q in derived.chain.q})
    assert np.allclose(mu_hat(), 1.1 * np.array(M0, dtype=float).ravel(), rtol=1e-12, atol=0)


def test_convergence_time_is_the_last_exceedance_and_envelope_is_per_period():
    e = np.zeros((10, 2))
    e[3, 0], e[7, 1], e[8, 1] = 0.003, -0.02, 0.005
    assert convergence_times(e, 0.5) == [2.0, 4.0]           # rows at (i + 1) h
    assert convergence_times(e, 0.5, first=0) == [1.5, 3.5]
    assert convergence_times(np.zeros((4, 2)), 0.1) == [0.0, 0.0]
    fine = np.arange(2 * 100 * 2 * 2, dtype=float).reshape(-1, 2)   # 2 periods x 2 substeps
    env = envelope(fine, 2)
    assert env.shape == (2, 2) and env[1, 1] == fine[-1, 1] and env[0, 0] == fine[199, 0]
