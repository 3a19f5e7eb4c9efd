"""Refuse a serial chain whose joint-space inertia M(q) is singular, naming the joint and links.

Masses and inertias may individually be zero (massless or point-mass links are physical); what
must not happen is a joint whose motion moves no inertia at all. M(q) is evaluated by pinocchio's
CRBA (armature included) at a few fixed pseudo-random configurations and factored from the last
joint to the first (``M = L^T D L``): pivot k is the inertia joint k moves with the joints after it
free, so a vanishing pivot names joint k and the links it carries. A chain is refused only if the
pivot vanishes at every sampled configuration (a singularity at isolated q is a property of the
arm, not an error in the file).
"""

import numpy as np

from symrep.errors import ModelError

SAMPLES = 4
RELATIVE_TOLERANCE = 1e-12


def trailing_pivots(M):
    """Pivots of the ``M = L^T D L`` factorisation, last joint first (returned in joint order)."""
    A = np.array(M, dtype=float)
    n = A.shape[0]
    pivots = np.zeros(n)
    for k in range(n - 1, -1, -1):
        pivots[k] = A[k, k]
        if pivots[k] <= 0.0:
            continue
        row = A[k, :k] / pivots[k]
        A[:k, :k] -= np.outer(row, A[k, :k])
    return pivots


def refuse_singular_mass_matrix(chain, source=None):
    """Raise :class:`ModelError` naming the first joint whose pivot vanishes at every sample."""
    import pinocchio as pin   # heavy: imported on first use

    from symrep.models.pinocchio_model import pinocchio_model

    model = pinocchio_model(chain)
    data = model.createData()
    rng = np.random.default_rng(12345)
    singular = np.ones(chain.nq, dtype=bool)
    for _ in range(SAMPLES):
        M = pin.crba(model, data, rng.uniform(-np.pi, np.pi, chain.nq))
        M = np.triu(M) + np.triu(M, 1).T     # pinocchio fills the upper triangle
        scale = max(np.max(np.abs(M)), np.finfo(float).tiny)
        singular &= trailing_pivots(M) <= RELATIVE_TOLERANCE * scale
    if singular.any():
        k = int(np.argmax(singular))
        carried = ", ".join(j.name for j in chain.joints[k:])
        raise ModelError(f"joints[{k}]", f"must move some inertia: joint '{chain.joints[k].name}' "
                         f"carries links of joints {carried} with no inertia about its axis and no "
                         "armature, so M(q) is singular", None, source)
