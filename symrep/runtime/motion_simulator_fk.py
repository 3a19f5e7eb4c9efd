"""Forward kinematics of the motion simulator: motor angles -> (roll, pitch), by Newton on the
loop closure (3)-(5) with CasADi's ``rootfinder``; the result is accepted only when it solves the
closure to tolerance and each leg is on its model branch (the assembly mode of (8))."""

from functools import lru_cache

import numpy as np

from symrep.codegen.casadi_backend import casadi_function
from symrep.codegen.units.motion_simulator import (RESIDUAL_TOLERANCE, forward_kinematics_casadi,
                                                   kinematics_functions, prefix_of)
from symrep.errors import DomainError


@lru_cache(maxsize=None)
def loop_closure_function(model):
    """``casadi.Function`` (pose, theta) -> (f, A, B) of the model."""
    return casadi_function(kinematics_functions(model)[f"{prefix_of(model)}_loop_closure"])


@lru_cache(maxsize=None)
def forward_kinematics_function(model):
    """``casadi.Function`` (theta, guess) -> pose (rootfinder, Newton)."""
    return forward_kinematics_casadi(loop_closure_function(model), f"{prefix_of(model)}_forward_kinematics")


def forward_kinematics(model, theta, guess=(0.0, 0.0)):
    """Platform pose (roll psi, pitch phi) in radians for motor angles ``theta`` (radians).

    Parameters
    ----------
    model : MotionSimulator
    theta : array_like, shape (2,)
        (theta_11, theta_12).
    guess : array_like, shape (2,)
        Starting pose of the Newton iteration.

    Returns
    -------
    numpy.ndarray, shape (2,)

    Raises
    ------
    DomainError
        Non-finite input, no convergence, or convergence to the other assembly mode of a leg.
    """
    theta = np.asarray(theta, dtype=float).reshape(2)
    guess = np.asarray(guess, dtype=float).reshape(2)
    if not (np.all(np.isfinite(theta)) and np.all(np.isfinite(guess))):
        raise DomainError(f"forward kinematics: theta and guess must be finite (got {theta}, {guess})")
    with np.errstate(all="ignore"):
        pose = np.array(forward_kinematics_function(model)(theta, guess)).ravel()
        if not np.all(np.isfinite(pose)):
            raise DomainError(f"forward kinematics: Newton from {guess} diverged for theta = {theta} rad")
        f, _, B = (np.array(x) for x in loop_closure_function(model)(pose, theta))
    if np.max(np.abs(f)) > RESIDUAL_TOLERANCE:
        raise DomainError(f"forward kinematics: no pose for theta = {theta} rad from {guess}: loop "
                          f"closure residual {np.max(np.abs(f)):.3g} m^2 > {RESIDUAL_TOLERANCE:g}")
    for i, leg in enumerate(model.legs):
        # df_i/dtheta_1i = -2 m n sin(theta_3i) sin(theta_2i): the branch is the sign of -B_ii.
        if not leg.branch * B[i, i] < 0:
            raise DomainError(f"forward kinematics: theta = {theta} rad converged to the other assembly "
                              f"mode of leg {i + 1} ({leg.name}, branch {leg.branch:+d}) from {guess}")
    return pose

