"""Plant variants of the Section IV reproduction: the same controller, loop and reference on another
SCARA model (today the friction-free one, ``models/scara_friction_free.toml``).

The committed ``generated/`` tree holds the loop on the Pelican-friction SCARA only (the unit's C
names are fixed, so one tree holds one plant). A variant gets its own tree: the model's
``forward_dynamics`` and ``mass_matrix`` plus this application's unit built on it, rendered and
written as a whole into a folder (``symrep.codegen.files.write_tree``) and built there; the
reproduction then runs on that folder exactly as on ``generated/``.
"""

from pathlib import Path

from symrep.codegen.emit import render_tree
from symrep.codegen.files import write_tree
from symrep.kinds import emission_units
from symrep.runtime.native import build_library
from symrep.apps.fuzzy_repetitive.units import build_unit

MODELS = Path(__file__).resolve().parent / "models"
FRICTION_FREE = MODELS / "scara_friction_free.toml"
# What the loop calls of the plant: RK4 on forward dynamics, mu_hat = 1.1 M(theta(0)).
PLANT_FUNCTIONS = ("forward_dynamics", "mass_matrix")


def plant_tree(model_path, out_dir):
    """Emit and build the loop on the SCARA ``model_path`` into ``out_dir``; returns ``out_dir``.

    Parameters
    ----------
    model_path : str or pathlib.Path
        A serial-chain TOML with two revolute joints (the SCARA's layout).
    out_dir : str or pathlib.Path
        The folder for the tree (replaced as a whole; refused if it holds files symrep did not write).
    """
    units = emission_units(str(model_path), functions=list(PLANT_FUNCTIONS))
    units.append(build_unit(str(model_path)))
    write_tree(render_tree(units), Path(out_dir))
    build_library(out_dir)
    return Path(out_dir)
