"""Plants and references for the Hong (2007) closed loop, by name (so a Dask task can rebuild them).

* ``motion_simulator`` -- the paper's plant (issue 4): generated
  ``motion_simulator_forward_dynamics`` (M, C, g and Coulomb + viscous motor friction of the
  shipped model), reference: ``symrep.kinematics.trajectories.joint_trajectory`` (the model's
  ``[reference]``: the Fig. 4 quintic roll/pitch through the closed-form IK, Fig. 5).
* ``scara`` -- test plant with the same interface (generated ``scara_forward_dynamics``, a joint
  quintic). The SCARA is light (about 0.1 kg m^2): the paper's gains make the sampled loop
  unstable at dt = 1 ms, so tests use small gains or a short dt.
"""

from functools import lru_cache

import numpy as np

from symrep.runtime.native import NativeFunction
from symrep.errors import SymrepError
from symrep.apps.hinf_pid.loop import Plant, Reference, joint_quintic, native_forward_dynamics

SCARA_MOVE = ((0.0, 0.0), (1.0, 1.5), 0.8)        # rad, rad, s
SCARA_DURATION = 1.0


def scara(generated_dir, duration=None):
    """``(Plant, Reference)`` of the SCARA test plant."""
    plant = Plant("scara", 2, native_forward_dynamics("scara_forward_dynamics", 2, generated_dir))
    q0, q1, move = SCARA_MOVE
    return plant, joint_quintic(q0, q1, move, duration or SCARA_DURATION)


@lru_cache(maxsize=None)
def _motion_simulator_model():
    from symrep.models import load_model

    return load_model("motion_simulator")


@lru_cache(maxsize=8)
def _joint_reference(count, start, stop):
    """q_d, q_d' on ``linspace(start, stop, count)`` (cached: the IK takes ~1 ms a sample and
    every row of a table shares the grid)."""
    from symrep.kinematics import trajectories

    q, qd, _ = trajectories.joint_trajectory(_motion_simulator_model(), np.linspace(start, stop, count))
    return q, qd


def motion_simulator(generated_dir, duration=None):
    """``(Plant, Reference)`` of the motion simulator (issue 4's model, IK and reference)."""
    from symrep.kinematics import trajectories

    plant = Plant("motion_simulator", 2,
                  native_forward_dynamics("motion_simulator_forward_dynamics", 2, generated_dir))

    def sample(t):
        t = np.asarray(t, dtype=float)
        return _joint_reference(t.size, float(t[0]), float(t[-1]))

    return plant, Reference("Fig. 4 quintic roll/pitch through the IK (Fig. 5)",
                            float(duration or trajectories.reference_profiles(_motion_simulator_model())[2]), sample)


PLANTS = {"motion_simulator": motion_simulator, "scara": scara}


def _call(generated_dir, symbol, inputs):
    outputs, status = NativeFunction(symbol, generated_dir)(*inputs)
    if status != "SYMREP_OK":
        raise SymrepError(f"{symbol}: {status}")
    return outputs


def start_inertia(name, generated_dir):
    """Eigenvalues (ascending, kg m^2) of M at the reference's first sample (q_d(0), pose 0)."""
    plant, reference = make_plant(name, generated_dir)
    q0 = reference.sample(np.array([0.0]))[0][0]
    if name == "motion_simulator":
        (M,) = _call(generated_dir, "motion_simulator_mass_matrix", [q0, np.zeros(2)])
    else:
        (M,) = _call(generated_dir, f"{name}_mass_matrix", [q0])
    return np.linalg.eigvalsh(M.reshape(plant.joints, plant.joints))


def make_plant(name, generated_dir, duration=None):
    """``(Plant, Reference)`` registered under ``name``."""
    if name not in PLANTS:
        raise SymrepError(f"plant: must be one of {sorted(PLANTS)} (got {name!r})")
    return PLANTS[name](generated_dir, duration)
