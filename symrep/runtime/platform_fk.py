"""Forward kinematics of a platform mechanism: actuator values -> pose, by damped Newton on the
loop closure f(pose, q) = 0, warm-started, the same algorithm and constants as the generated C
(``templates/c/platform_solve.c.jinja``): at most ``NEWTON_ITERATIONS`` steps
``x <- x - t A^-1 f`` with ``t = min(1, MAX_STEP / max|A^-1 f|)``; converged when the last step is
``<= STEP_TOLERANCE``, ``max|f| <= RESIDUAL_TOLERANCE`` and every RSS leg is on its branch."""

from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from symrep.codegen.casadi_backend import casadi_function
from symrep.codegen.units.platform_mechanism import (MAX_STEP, NEWTON_ITERATIONS, RESIDUAL_TOLERANCE,
                                                    STEP_TOLERANCE, platform_functions)
from symrep.errors import DomainError
from symrep.models.platform_mechanism import POSE_COORDINATES


@dataclass(frozen=True)
class FKResult:
    """``pose``: all six coordinates (SI; fixed ones at home), ``iterations``, ``residual`` (max
    |f_i|, m^2), ``converged``, and ``reason`` when not."""

    pose: dict
    iterations: int
    residual: float
    converged: bool
    reason: str = ""

    def as_json(self):
        """JSON record of ``fk --json``."""
        return {"pose": self.pose, "iterations": self.iterations, "residual": self.residual,
                "converged": self.converged, "reason": self.reason}


@lru_cache(maxsize=None)
def loop_closure_function(model):
    """``casadi.Function`` (pose, q) -> (f, A, B) of the model."""
    return casadi_function(platform_functions(model)[f"{model.name}_loop_closure"])


def home_pose(model):
    """The free coordinates at home (the default warm start)."""
    return np.array([model.home_of(c) for c in model.free])


def _evaluate(closure, x, q):
    f, A, B = closure(x, q)
    return np.array(f).ravel(), np.array(A), np.array(B)


def newton(model, q, guess):
    """Damped Newton (see the module docstring): ``(x, iterations, residual, converged, reason)``."""
    closure = loop_closure_function(model)
    x = np.array(guess, dtype=float)
    for k in range(1, NEWTON_ITERATIONS + 1):
        f, A, _ = _evaluate(closure, x, q)
        try:
            dx = np.linalg.solve(A, f)
        except np.linalg.LinAlgError:
            return x, k, float(np.max(np.abs(f))), False, "A singular on the way (parallel singularity)"
        step = float(np.max(np.abs(dx)))
        if not np.isfinite(step):
            return x, k, float("nan"), False, "Newton step not finite"
        x = x - min(1.0, MAX_STEP / step) * dx if step > 0 else x
        if step <= STEP_TOLERANCE:
            break
    else:
        f, _, _ = _evaluate(closure, x, q)
        return (x, NEWTON_ITERATIONS, float(np.max(np.abs(f))), False,
                f"no convergence in {NEWTON_ITERATIONS} iterations")
    f, _, B = _evaluate(closure, x, q)
    residual = float(np.max(np.abs(f)))
    for i, leg in enumerate(model.legs):
        if leg.type == "RSS" and not leg.branch * B[i, i] > 0:
            return x, k, residual, False, f"leg {leg.name} converged to its other branch (sign of B_ii)"
    if not residual <= RESIDUAL_TOLERANCE:
        return x, k, residual, False, f"residual {residual:.3g} m^2 > {RESIDUAL_TOLERANCE:g}"
    return x, k, residual, True, ""


def fk(model, actuators, guess=None):
    """Pose for actuator values (crank angles in rad, lengths in m), warm-started at ``guess``.

    Parameters
    ----------
    model : PlatformMechanism
    actuators : sequence of float, one per leg
    guess : sequence of float, optional
        Free coordinates to start from (default: home).

    Returns
    -------
    FKResult
        Also when not converged (``converged`` False and ``reason``).

    Raises
    ------
    DomainError
        Wrong count, non-finite values, or a length outside its leg's stroke.
    """
    q = np.asarray(actuators, dtype=float).reshape(-1)
    if q.size != model.dof:
        raise DomainError(f"actuators: {model.dof} values expected ({[leg.name for leg in model.legs]}), got {q.size}")
    x0 = home_pose(model) if guess is None else np.asarray(guess, dtype=float).reshape(-1)
    if x0.size != model.dof or not (np.all(np.isfinite(q)) and np.all(np.isfinite(x0))):
        raise DomainError(f"actuators and guess must be {model.dof} finite values (got {q}, {x0})")
    for value, leg in zip(q, model.legs):
        if leg.type != "RSS" and not leg.stroke[0] <= value <= leg.stroke[1]:
            raise DomainError(f"leg {leg.name}: length {value:g} m outside its stroke "
                              f"[{leg.stroke[0]:g}, {leg.stroke[1]:g}] m")
    x, iterations, residual, converged, reason = newton(model, q, x0)
    pose = {c: float(model.home_of(c)) for c in POSE_COORDINATES}
    pose.update({c: float(v) for c, v in zip(model.free, x)})
    return FKResult(pose, int(iterations), residual, bool(converged), reason)


def forward_kinematics(model, actuators, guess=None):
    """Free pose coordinates (numpy array) for actuator values; raises DomainError if not converged."""
    result = fk(model, actuators, guess)
    if not result.converged:
        raise DomainError(f"forward kinematics of {model.name} for {list(actuators)}: {result.reason}")
    return np.array([result.pose[c] for c in model.free])
