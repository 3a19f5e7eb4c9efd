"""Velocity Jacobians and singularity measures of a platform mechanism at a pose.

From the loop closure ``A pose' + B q' = 0`` (A = df/dpose, B = df/dq diagonal):
inverse Jacobian ``J_ik = dq/dpose = -B^-1 A``, forward Jacobian ``J_fk = dpose/dq = -A^-1 B``.
Measures in [0, 1], 0 on a singular set:

* ``parallel``: Hadamard ratio ``|det A| / prod_i |A_i.|`` (the volume spanned by the unit rows of
  A; with pose rows in m and rad, so it depends on that choice of units);
* ``legs``: per RSS leg ``|B_ii| / (2 r s)``, the |sin| of the angle between the crank tip's path
  and the rod; 1 for a prismatic leg (it moves along itself).
"""

from functools import lru_cache

import numpy as np

from symrep.codegen.casadi_backend import casadi_function
from symrep.codegen.units.platform_mechanism import platform_functions
from symrep.runtime.platform_fk import loop_closure_function


@lru_cache(maxsize=None)
def _inverse_jacobian_function(model):
    return casadi_function(platform_functions(model)[f"{model.name}_inverse_jacobian"])


def hadamard_ratio(A):
    """``|det A| / prod_i |A_i.|`` in [0, 1] (0 when A is singular or has a zero row)."""
    A = np.asarray(A, dtype=float)
    rows = np.prod(np.linalg.norm(A, axis=1))
    return float(abs(np.linalg.det(A)) / rows) if rows > 0 else 0.0


def jacobians(model, pose, q):
    """``{"J_ik", "J_fk", "A", "B", "parallel", "legs", "det_A"}`` at a pose and its actuators.

    ``J_fk`` is NaN-filled when A is singular.
    """
    pose, q = np.asarray(pose, float).reshape(-1), np.asarray(q, float).reshape(-1)
    _, A, B = (np.array(v) for v in loop_closure_function(model)(pose, q))
    J_ik, legs = (np.array(v) for v in _inverse_jacobian_function(model)(pose, q))
    try:
        J_fk = -np.linalg.solve(A, B)
    except np.linalg.LinAlgError:
        J_fk = np.full_like(A, np.nan)
    return {"J_ik": J_ik, "J_fk": J_fk, "A": A, "B": B, "parallel": hadamard_ratio(A),
            "legs": legs.ravel(), "det_A": float(np.linalg.det(A))}
