"""Solve ``M x = b`` for a symmetric positive-definite M as straight-line code: LDL^T, in place.

Fixed size, no pivoting (M > 0 needs none), one division per pivot: ``D_j = M_jj - sum_k L_jk^2 D_k``,
``L_ij = (M_ij - sum_k L_ik L_jk D_k) / D_j``, then ``L y = b``, ``z = D^-1 y``, ``L^T x = z``
(Golub and Van Loan, Matrix Computations, Alg. 4.1.2). The pivots are returned so that the caller
can refuse a non-positive one (a status code, not a silent NaN).
"""

import sympy as sp


def ldlt_solve(program, M, b):
    """``(x, pivots)`` with ``M x = b`` (M: n x n nested list, b: list), as program expressions."""
    n = len(b)
    L = [[sp.Integer(0)] * n for _ in range(n)]
    LD = [[sp.Integer(0)] * n for _ in range(n)]     # L_ik D_k, each product formed once
    D, inverse = [None] * n, [None] * n
    for j in range(n):
        D[j] = program.let(M[j][j] - sum((L[j][k] * LD[j][k] for k in range(j)), sp.Integer(0)))
        inverse[j] = program.let(1 / D[j])
        for i in range(j + 1, n):
            LD[i][j] = program.let(M[i][j] - sum((L[i][k] * LD[j][k] for k in range(j)), sp.Integer(0)))
            L[i][j] = program.let(LD[i][j] * inverse[j])
    y = [None] * n
    for i in range(n):
        y[i] = program.let(b[i] - sum((L[i][k] * y[k] for k in range(i)), sp.Integer(0)))
    x = [None] * n
    for i in reversed(range(n)):
        x[i] = program.let(y[i] * inverse[i] - sum((L[k][i] * x[k] for k in range(i + 1, n)), sp.Integer(0)))
    return x, D
