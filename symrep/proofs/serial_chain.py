"""Obligations for any serial-chain model: the structural properties of M and C (Spong et al.)."""

from functools import lru_cache

import sympy as sp

from symrep.mechanics.lagrangian import mass_matrix_derivative
from symrep.mechanics.rnea import rnea
from symrep.mechanics.serial_chain import symbolic_parameters_supported
from symrep.mechanics.serial_chain_dynamics import derive_serial_chain_dynamics
from symrep.models import load_model
from symrep.proofs.exact import positivity_certificate, zero_residual
from symrep.proofs.obligation import Obligation, Verdict


@lru_cache(maxsize=None)
def _derived(model_ref):
    return derive_serial_chain_dynamics(load_model(model_ref))


def trailing_principal_minors(M):
    """det of the lower-right k x k blocks, k = 1..n (Sylvester's criterion, reversed order)."""
    n = M.shape[0]
    return [sp.factor(M[n - k:, n - k:].det(method="berkowitz")) for k in range(1, n + 1)]


def check_symmetric(M):
    """Verdict of M = M^T."""
    return zero_residual(M - M.T)


def check_positive_definite(M):
    """Verdict of M > 0 for all q: every trailing principal minor certified positive.

    Sylvester's criterion holds for the nested principal minors in any fixed order; the trailing
    (last-joint-first) order is the one whose minors are sums of positive terms for serial arms.
    """
    for k, minor in enumerate(trailing_principal_minors(M), start=1):
        verdict = positivity_certificate(minor)
        if not verdict.holds:
            # No certificate is not a counterexample: the minor may still be positive everywhere.
            return Verdict(False, verdict.residual, f"certificate not found: trailing minor {k}: "
                           f"{verdict.detail}", decided=False)
    return Verdict(True, "0", f"{M.shape[0]} trailing principal minors certified positive")


def check_skew_symmetry(dynamics):
    """Verdict of N + N^T = 0 with N = M' - 2C, M' along q' = v."""
    N = mass_matrix_derivative(dynamics.M, dynamics.q, dynamics.v) - 2 * dynamics.C
    return zero_residual(N + N.T)


def obligations(model_ref):
    """The serial-chain obligations for one model (a shipped name or a TOML path).

    Chains the symbolic-parameter route does not handle (long, tilted, prismatic, with drives)
    get the numeric-parameter obligations of :mod:`symrep.proofs.serial_robot`.
    """
    model = load_model(model_ref)
    if not symbolic_parameters_supported(model):
        from symrep.proofs import serial_robot

        return serial_robot.obligations(model_ref)
    name = model.name

    def lagrangian_vs_rnea():
        derived = _derived(model_ref)
        a = sp.Matrix(sp.symbols(f"a1:{derived.chain.q.shape[0] + 1}", real=True))
        return zero_residual(rnea(derived.chain, a) - derived.dynamics.inverse_dynamics(a))

    return [
        Obligation("M_symmetric", name, "M(q) = M(q)^T",
                   lambda: check_symmetric(_derived(model_ref).dynamics.M)),
        Obligation("M_positive_definite", name,
                   "M(q) > 0 for every q and every positive mass, length and inertia",
                   lambda: check_positive_definite(_derived(model_ref).dynamics.M)),
        Obligation("Mdot_minus_2C_skew", name,
                   "M'(q) - 2 C(q, v) is skew-symmetric (C from Christoffel symbols)",
                   lambda: check_skew_symmetry(_derived(model_ref).dynamics)),
        Obligation("lagrangian_equals_newton_euler", name,
                   "M a + C v + g from Euler-Lagrange equals recursive Newton-Euler tau(q, v, a)",
                   lagrangian_vs_rnea),
    ]
