"""Kim, Kim & Ahn simulation pieces: generated reference/computed torque vs SymPy, the C loop vs the
independent NumPy loop, and the convergence-time / envelope measures."""

import numpy as np
import pytest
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


def test_friction_free_plant_tree_is_the_scara_without_friction(tmp_path):
    # The variant's tree holds its own plant: same links (M equal to the shipped SCARA's), and
    # forward dynamics differing from the Pelican plant's by exactly M^-1 F(v).
    from symrep.apps.fuzzy_repetitive.plant_variants import FRICTION_FREE, plant_tree

    folder = plant_tree(FRICTION_FREE, tmp_path / "ff")
    rng = np.random.default_rng(3)
    for _ in range(20):
        q, v, tau = rng.uniform(-np.pi, np.pi, 2), rng.uniform(-2, 2, 2), rng.uniform(-10, 10, 2)
        (M_free,), status = NativeFunction("scara_friction_free_mass_matrix", folder)(q)
        (M,), _ = NativeFunction("scara_mass_matrix")(q)
        assert status == "SYMREP_OK" and np.allclose(M_free, M, rtol=1e-12, atol=0)
        (a_free,), _ = NativeFunction("scara_friction_free_forward_dynamics", folder)(q, v, tau)
        (a,), _ = NativeFunction("scara_forward_dynamics")(q, v, tau)
        (friction,), _ = NativeFunction("scara_friction")(v)
        # M (a_free - a) = F(v); 1e-10: two solves with M (condition number up to ~50) in between
        lhs = M.reshape(2, 2) @ (a_free - a).ravel()
        assert np.allclose(lhs, friction.ravel(), rtol=1e-10, atol=1e-10 * np.max(np.abs(friction)))
    # Theorem 2's linear analysis on a friction-free plant: the exact fixed-gain envelope shrinks
    # by 1 - k_r = 0.7 a period (2 % tolerance: the plant is nonlinear, M(q) varies along the path).
    result = run_native("exact", "fixed", 5, 160, folder)
    decay = envelope(result["e_fine"], 160)
    ratio = decay[2:5] / decay[1:4]
    assert np.all(np.abs(ratio - 0.7) < 0.02), ratio
    assert mu_hat(folder) == pytest.approx(mu_hat(), rel=1e-12)
