"""d tau/dq and d tau/dv of inverse dynamics by forward-mode differentiation of its program.

One tangent sweep of the Newton-Euler program per direction e_j of q and of v (2n sweeps),
sharing the primal assignments; ``sign(v)`` of the Coulomb term differentiates to 0 (the
derivative exists for v != 0 only), the viscous term to its coefficient.
"""


def rnea_derivatives_program(program, robot, symbols, trig, inverse_dynamics):
    """``(dtau_dq, dtau_dv)`` as n x n nested lists (row i: joint force i)."""
    tau = inverse_dynamics(program, robot, symbols, trig)
    n = robot.n
    columns_q = [program.tangent(tau, {symbols.q[j]: 1}) for j in range(n)]
    columns_v = [program.tangent(tau, {symbols.v[j]: 1}) for j in range(n)]
    return ([[columns_q[j][i] for j in range(n)] for i in range(n)],
            [[columns_v[j][i] for j in range(n)] for i in range(n)])
