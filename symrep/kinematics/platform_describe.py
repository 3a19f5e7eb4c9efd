"""What ``symrep derive`` prints for a platform mechanism: the orientation R, each leg's closure
row and its IK derived from it, and the loop-closure Jacobians A = df/dpose, B = df/dq."""

from symrep.kinematics.platform_closure import symbolic_platform
from symrep.models import load_model


def describe(model_ref, numeric=False):
    """Quantities printed by ``symrep derive``: ``({name: expr}, {parameter: value})``.

    The geometry enters the closure as exact numbers already (no parameter symbols), so
    ``numeric`` changes nothing and the parameter table is empty.
    """
    sim = symbolic_platform(load_model(model_ref))
    quantities = {"R(pose)": sim.R}
    for leg in sim.legs:
        unit = "crank angle, rad" if leg.type == "RSS" else "length, m"
        quantities[f"leg {leg.name} ({leg.type}): closure f_{leg.index}"] = leg.closure
        quantities[f"leg {leg.name} ({leg.type}): IK {leg.q} ({unit})"] = leg.ik
    quantities["A = df/dpose (parallel singularity: det A = 0)"] = sim.A
    quantities["B = df/dq (diagonal; leg singularity: B_ii = 0)"] = sim.B
    return quantities, {}
