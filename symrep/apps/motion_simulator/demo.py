"""``symrep demo`` step of the motion simulator: IK/FK round trip, and the generated C forward
dynamics against pinocchio's closed-loop dynamics."""

from symrep.errors import SymrepError
from symrep.models import load_model
from symrep.simulation.progress import no_progress


def demo_rows(progress=no_progress):
    """``symrep demo`` step: IK/FK round trip, C forward dynamics vs pinocchio's closed loop."""
    import numpy as np

    from symrep.runtime.native import NativeFunction
    from symrep.runtime.motion_simulator_fk import forward_kinematics
    from symrep.kinematics.motion_simulator_ik import inverse_kinematics
    from symrep.runtime.motion_simulator_plant import MotionSimulatorPlant
    from symrep.oracles.pinocchio_motion_simulator import PinocchioMotionSimulator

    model = load_model("motion_simulator")
    rng = np.random.default_rng(0)
    plant, oracle = MotionSimulatorPlant(), PinocchioMotionSimulator(model)
    fd = NativeFunction("motion_simulator_forward_dynamics")
    round_trip, versus_pinocchio = 0.0, 0.0
    for _ in range(20):
        # roll from the roll range, pitch from the pitch range (the two differ in general)
        pose = np.array([rng.uniform(*model.roll_range), rng.uniform(*model.pitch_range)])
        q = inverse_kinematics(model, *pose).theta1
        round_trip = max(round_trip, float(np.max(np.abs(forward_kinematics(model, q) - pose))))
        v, tau = rng.uniform(-1.5, 1.5, 2), rng.uniform(-800, 800, 2)
        (a,), status = fd(q, v, tau)
        if status != "SYMREP_OK":
            raise SymrepError(f"motion_simulator_forward_dynamics: {status}")
        rate = np.array(plant.functions["jacobians"](pose, q)[0]) @ v
        a_pin = oracle.motor_accelerations(pose, q, rate, v, tau - plant.friction(v))
        versus_pinocchio = max(versus_pinocchio, float(np.max(np.abs(a.ravel() - a_pin)) / np.max(np.abs(a_pin))))
    return [("motion simulator: max |FK(IK(pose)) - pose| (20 poses)", f"{round_trip:.2e} rad"),
            ("motion simulator: C forward dynamics vs pinocchio constraintDynamics (max rel.)",
             f"{versus_pinocchio:.2e}")]
