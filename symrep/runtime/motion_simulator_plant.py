"""Numeric plant of the motion simulator for simulation: M, C, g, friction and the forward
dynamics ``(q, v, tau) -> a`` of (21) as numpy calls, backed by the emitted CasADi functions.

By default the functions are loaded from ``generated/casadi/`` (what ``symrep emit --all`` wrote,
fast); ``source="derive"`` builds them from the model instead (any TOML, ~15 s).
"""

from pathlib import Path

import casadi as ca
import numpy as np

from symrep.runtime.native import GENERATED
from symrep.errors import DomainError, SymrepError

_NAMES = ("mass_matrix", "coriolis_matrix", "gravity", "friction", "dynamics", "inverse_dynamics",
          "forward_dynamics_at_pose", "forward_kinematics", "forward_dynamics", "inverse_kinematics",
          "jacobians", "loop_closure")


class MotionSimulatorPlant:
    """``M(q) a + C(q, v) v + g(q) + tau_f(v) = tau`` in the motor angles q = (theta_11, theta_12).

    Parameters
    ----------
    model : MotionSimulator, optional
        Needed for ``source="derive"``; the shipped model otherwise.
    source : {"generated", "derive"}
    generated_dir : path
        Folder with ``casadi/`` when ``source="generated"``.
    """

    def __init__(self, model=None, source="generated", generated_dir=GENERATED):
        if source == "generated":
            folder = Path(generated_dir) / "casadi"
            prefix = "motion_simulator" if model is None or model.name == "motion_simulator" else model.name
            missing = [n for n in _NAMES if not (folder / f"{prefix}_{n}.casadi").is_file()]
            if missing:
                raise SymrepError(f"{folder}: missing {missing}; run `symrep emit --all` or use source='derive'")
            self.functions = {n: ca.Function.load(str(folder / f"{prefix}_{n}.casadi")) for n in _NAMES}
        elif source == "derive":
            from symrep.codegen.casadi_backend import casadi_function
            from symrep.codegen.units.motion_simulator import (forward_dynamics_casadi, forward_kinematics_casadi,
                                                               motion_simulator_functions, prefix_of)
            if model is None:
                raise SymrepError("MotionSimulatorPlant: source='derive' needs a model")
            prefix = prefix_of(model)
            built = {k[len(prefix) + 1:]: casadi_function(s) for k, s in motion_simulator_functions(model).items()}
            built["forward_kinematics"] = forward_kinematics_casadi(built["loop_closure"],
                                                                    f"{prefix}_forward_kinematics")
            built["forward_dynamics"] = forward_dynamics_casadi(built["forward_kinematics"],
                                                                built["forward_dynamics_at_pose"],
                                                                f"{prefix}_forward_dynamics")
            self.functions = built
        else:
            raise SymrepError(f"MotionSimulatorPlant: source must be 'generated' or 'derive' (got {source!r})")

    def _call(self, name, *args):
        out = self.functions[name](*[np.asarray(a, dtype=float).reshape(-1) for a in args])
        return [np.array(o) for o in out] if isinstance(out, (list, tuple)) else [np.array(out)]

    def pose(self, q, guess=(0.0, 0.0)):
        """Forward kinematics x(q) (radians); raises DomainError when Newton does not converge."""
        x = self._call("forward_kinematics", q, guess)[0].ravel()
        f = self._call("loop_closure", x, q)[0]
        if not (np.all(np.isfinite(x)) and np.max(np.abs(f)) <= 1e-12):
            raise DomainError(f"forward kinematics did not converge for q = {np.asarray(q)} rad")
        return x

    def M(self, q, pose=None):
        """Inertia matrix (2x2, kg m^2)."""
        pose = self.pose(q) if pose is None else pose
        return self._call("mass_matrix", q, pose)[0]

    def C(self, q, v, pose=None):
        """Coriolis matrix (2x2); C v is the Coriolis/centrifugal torque."""
        pose = self.pose(q) if pose is None else pose
        return self._call("coriolis_matrix", q, pose, v)[0]

    def g(self, q, pose=None):
        """Gravity torque (N m)."""
        pose = self.pose(q) if pose is None else pose
        return self._call("gravity", q, pose)[0].ravel()

    def friction(self, v):
        """Coulomb + viscous motor friction (N m)."""
        return self._call("friction", v)[0].ravel()

    def forward_dynamics(self, q, v, tau, pose=None):
        """Motor accelerations a = M^-1 (tau - C v - g - tau_f), rad/s^2."""
        pose = self.pose(q) if pose is None else pose
        return self._call("forward_dynamics_at_pose", q, pose, v, tau)[0].ravel()

    def inverse_dynamics(self, q, v, a, pose=None):
        """Motor torques tau = M a + C v + g + tau_f (N m)."""
        pose = self.pose(q) if pose is None else pose
        return self._call("inverse_dynamics", q, pose, v, a)[0].ravel()
