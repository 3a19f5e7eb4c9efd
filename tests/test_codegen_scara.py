"""SCARA: generated C = CasADi = SymPy = pinocchio (CRBA, Coriolis, gravity, RNEA, ABA)."""

import numpy as np

from symrep.runtime.native import NativeFunction
from symrep.oracles.cross_check import cross_check_serial_chain

# 1e-12 relative (norm-relative, see symrep.oracles.cross_check for the C(q, v) scale).
TOLERANCE = 1e-12


def test_thousand_random_states_agree_to_1e_12():
    report = cross_check_serial_chain("scara", samples=1000, seed=7)
    assert set(report) == {"mass_matrix", "coriolis_matrix", "gravity", "inverse_dynamics", "forward_dynamics"}
    for quantity, pairs in report.items():
        for pair, error in pairs.items():
            assert error <= TOLERANCE, f"{quantity} {pair}: {error:.2e}"


def test_forward_and_inverse_dynamics_are_inverse_of_each_other():
    inverse, forward = NativeFunction("scara_inverse_dynamics"), NativeFunction("scara_forward_dynamics")
    rng = np.random.default_rng(3)
    for _ in range(100):
        q, v, a = rng.uniform(-3, 3, 2), rng.uniform(-4, 4, 2), rng.uniform(-20, 20, 2)
        (tau,), status = inverse(q, v, a)
        (a_back,), status_back = forward(q, v, tau)
        assert status == status_back == "SYMREP_OK"
        np.testing.assert_allclose(a_back.ravel(), a, rtol=1e-12, atol=1e-12 * np.max(np.abs(a)))


def test_nan_input_gives_an_error_code_not_a_nan():
    for name, args in (("scara_mass_matrix", ([np.nan, 0.0],)),
                       ("scara_dynamics", ([0.0, 0.0], [np.inf, 0.0])),
                       ("scara_forward_dynamics", ([0.0, 0.0], [0.0, 0.0], [0.0, -np.inf]))):
        outputs, status = NativeFunction(name)(*args)
        assert status == "SYMREP_ERR_NONFINITE_INPUT"
        assert all(np.isnan(o).all() for o in outputs)   # prefilled NaN: untouched
