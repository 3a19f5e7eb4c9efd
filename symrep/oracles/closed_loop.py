"""What the closed-loop pinocchio oracles share: the constraint vectors and their data, initialised
for ``pinocchio.constraintDynamics``, and the rotation that aligns a rod body with its rod."""

import numpy as np
import pinocchio as pin


def rotation_taking(a, b):
    """The rotation about a x b taking unit vector a to unit vector b (no spin about b)."""
    axis = np.cross(a, b)
    s, c = np.linalg.norm(axis), float(a @ b)
    if s < 1e-15:
        return np.eye(3)
    return pin.AngleAxis(np.arctan2(s, c), axis / s).toRotationMatrix()


def closed_loop(model, constraints):
    """``(data, constraint_models, constraint_datas)`` of ``model`` closed by ``constraints``.

    Parameters
    ----------
    model : pinocchio.Model
        The kinematic tree (every body and joint added).
    constraints : iterable of pinocchio.RigidConstraintModel
        The loop closures.

    Returns
    -------
    (pinocchio.Data, pinocchio.StdVec_RigidConstraintModel, pinocchio.StdVec_RigidConstraintData)
        Ready for ``pinocchio.constraintDynamics`` (``initConstraintDynamics`` has run).
    """
    data = model.createData()
    models = pin.StdVec_RigidConstraintModel()
    for c in constraints:
        models.append(c)
    datas = pin.StdVec_RigidConstraintData()
    for c in models:
        datas.append(c.createData())
    pin.initConstraintDynamics(model, data, models, datas)
    return data, models, datas
