"""What every closed-loop pinocchio oracle does once its tree is built: the constraint vectors and
their data, initialised for ``pinocchio.constraintDynamics``."""

import pinocchio as pin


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
