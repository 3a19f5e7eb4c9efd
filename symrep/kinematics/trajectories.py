"""Reference motions of a motion simulator: quintic roll/pitch profiles and the joint trajectories
through the IK.

The waypoints and segment times are data: the model's ``[reference]`` table
(:class:`symrep.models.motion_simulator.Reference`).

A quintic segment from ``start`` to ``end`` over ``duration`` has zero velocity and acceleration at
both ends: ``x(t) = start + (end - start) s(tau)``, ``s = 10 tau^3 - 15 tau^4 + 6 tau^5``,
``tau = t / duration``. A profile chains segments through waypoints and holds the last one.
"""

from dataclasses import dataclass
from functools import lru_cache

import numpy as np
import sympy as sp

from symrep.errors import SymrepError
from symrep.kinematics.loop_closure import symbolic_motion_simulator
from symrep.kinematics.motion_simulator_ik import inverse_kinematics, motion_simulator_leg_ik


def quintic(start, end, duration, t):
    """Position, velocity and acceleration of one quintic segment at times ``t`` (clamped).

    Parameters
    ----------
    start, end : float
        Values at t = 0 and t = duration.
    duration : float
        Seconds, > 0.
    t : array_like
        Times, seconds.

    Returns
    -------
    (numpy.ndarray, numpy.ndarray, numpy.ndarray)
        x, x', x'' at ``t``.
    """
    if not duration > 0:
        raise SymrepError(f"quintic: duration must be > 0 s (got {duration!r})")
    t = np.asarray(t, dtype=float)
    tau = np.clip(t / duration, 0.0, 1.0)
    inside = (t >= 0) & (t <= duration)
    span = end - start
    x = start + span * (10 * tau**3 - 15 * tau**4 + 6 * tau**5)
    xd = np.where(inside, span * (30 * tau**2 - 60 * tau**3 + 30 * tau**4) / duration, 0.0)
    xdd = np.where(inside, span * (60 * tau - 180 * tau**2 + 120 * tau**3) / duration**2, 0.0)
    return x, xd, xdd


@dataclass(frozen=True)
class QuinticProfile:
    """A chain of quintic segments through ``waypoints`` (rad), segment ``durations`` (s)."""

    waypoints: tuple
    durations: tuple

    def __post_init__(self):
        if len(self.waypoints) != len(self.durations) + 1:
            raise SymrepError("QuinticProfile: need len(waypoints) == len(durations) + 1")
        if any(not d > 0 for d in self.durations):
            raise SymrepError(f"QuinticProfile: durations must be > 0 s (got {self.durations})")

    @property
    def duration(self):
        """Total time, seconds."""
        return float(sum(self.durations))

    def __call__(self, t):
        """(x, x', x'') at times ``t``; before 0 the first and after the end the last waypoint."""
        t = np.atleast_1d(np.asarray(t, dtype=float))
        x = np.full(t.shape, float(self.waypoints[0]))
        xd, xdd = np.zeros(t.shape), np.zeros(t.shape)
        t0 = 0.0
        for k, duration in enumerate(self.durations):
            mask = t >= t0
            xs, xds, xdds = quintic(self.waypoints[k], self.waypoints[k + 1], duration, t[mask] - t0)
            x[mask], xd[mask], xdd[mask] = xs, xds, xdds
            t0 += duration
        return x, xd, xdd


def reference_profiles(model):
    """The (roll, pitch) :class:`QuinticProfile` s and the duration (s) of ``model``'s reference.

    Raises
    ------
    SymrepError
        When the model has no ``[reference]`` table.
    """
    reference = getattr(model, "reference", None)
    if reference is None:
        raise SymrepError(f"model {model.name}: has no [reference] table (roll_deg, pitch_deg, segments_s, "
                          "duration_s), so it has no reference motion")
    return (QuinticProfile(reference.roll, reference.segments), QuinticProfile(reference.pitch, reference.segments),
            reference.duration)


def reference_pose(model, t):
    """Platform pose, rate and acceleration of ``model``'s reference at ``t``: three arrays of
    shape (len(t), 2) (rad, rad/s, rad/s^2)."""
    roll, pitch, _ = reference_profiles(model)
    r, rd, rdd = roll(t)
    p, pd, pdd = pitch(t)
    return np.stack([r, p], 1), np.stack([rd, pd], 1), np.stack([rdd, pdd], 1)


@lru_cache(maxsize=None)
def _ik_derivatives(model):
    """d theta_1 / d pose and the Hessians of theta_1(pose), numeric functions of the pose."""
    sim = symbolic_motion_simulator(model)
    pose = sim.pose
    theta1 = sp.Matrix([sim.parameters.substitute(leg.theta1) for leg in motion_simulator_leg_ik(model)])
    jac = theta1.jacobian(pose)
    hessians = [jac[i, :].jacobian(pose) for i in range(2)]
    return (sp.lambdify(tuple(pose), jac, "numpy", cse=True),
            [sp.lambdify(tuple(pose), h, "numpy", cse=True) for h in hessians])


def joint_trajectory(model, t):
    """Motor angles q = (theta_11, theta_12), q' and q'' along ``model``'s reference pose.

    q = IK(x) (6)-(11); q' = (dIK/dx) x'; q'' = (dIK/dx) x'' + x'^T (d^2 IK/dx^2) x'.

    Returns
    -------
    (numpy.ndarray, numpy.ndarray, numpy.ndarray)
        q, q', q'' of shape (len(t), 2), radians and seconds.

    Raises
    ------
    DomainError
        When the reference leaves the reachable workspace (names the time, leg and condition).
    SymrepError
        When the model has no ``[reference]`` table.
    """
    x, xd, xdd = reference_pose(model, t)
    jac, hessians = _ik_derivatives(model)
    q, qd, qdd = (np.zeros(x.shape) for _ in range(3))
    for k, (pose, rate, acc) in enumerate(zip(x, xd, xdd)):
        q[k] = inverse_kinematics(model, pose[0], pose[1]).theta1
        Jk = np.asarray(jac(pose[0], pose[1]), dtype=float)
        qd[k] = Jk @ rate
        qdd[k] = Jk @ acc + np.array([rate @ np.asarray(h(pose[0], pose[1]), float) @ rate
                                      for h in hessians])
    return q, qd, qdd
