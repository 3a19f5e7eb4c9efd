"""The Coriolis matrix C(q, v) of the Christoffel symbols, from derivatives of the M(q) program.

With ``Gamma_ijk = (dM_kj/dq_i + dM_ki/dq_j - dM_ij/dq_k) / 2`` and ``C_kj = sum_i Gamma_ijk v_i``,
in matrix form ``C = (M' + A - A^T) / 2`` where ``M' = sum_i dM/dq_i v_i`` and ``A = d(M v)/dq``,
column j of A being ``(dM/dq_j) v``. Each ``dM/dq_j`` is one forward-mode sweep of the CRBA
program. This is the C for which ``M' - 2C = A^T - A`` is skew-symmetric (Spong et al.).
"""

from symrep.mechanics.composite_rigid_body import mass_matrix_program


def coriolis_matrix_program(program, robot, q, v, trig):
    """C(q, v) as an n x n nested list of program expressions."""
    n = robot.n
    M = mass_matrix_program(program, robot, q, trig)
    flat = [M[r][c] for r in range(n) for c in range(n)]
    dM = []
    for j in range(n):
        d = program.tangent(flat, {q[j]: 1})
        dM.append([[d[r * n + c] for c in range(n)] for r in range(n)])
    Mdot = [[program.let(sum(dM[i][r][c] * v[i] for i in range(n))) for c in range(n)] for r in range(n)]
    A = [[program.let(sum(dM[j][r][c] * v[c] for c in range(n))) for j in range(n)] for r in range(n)]
    return [[program.let((Mdot[k][j] + A[k][j] - A[j][k]) / 2) for j in range(n)] for k in range(n)]
