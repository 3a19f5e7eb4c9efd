"""Rigorous enclosures of the IK's RSS crank angles over pose boxes, by an interval Newton step.

For RSS leg i the closure ``phi_i(pose, theta)`` (:mod:`symrep.kinematics.leg_types`) involves
its own crank angle only. Over a pose box X, with ``Theta0 = [lo, hi]`` a candidate interval
and ``m`` a point of it (floats: m the IK at the box's centre, the width from |phi(X, m)| over
the slope at the centre; a guess, verified here, never trusted), let ``D`` enclose
``dphi_i/dtheta`` over ``X x Theta0`` and ``F`` enclose ``phi_i(X, m)``; the Newton interval is
``N = m - F / D``.

Claim: if ``0 not in D`` and ``N`` is inside ``Theta0`` then, for every pose x in X,
``theta -> phi_i(x, theta)`` has exactly one root in ``Theta0``, and it lies in ``N``.
Proof (one variable, x fixed; write f = phi_i(x, .), take D > 0, the case D < 0 is the mirror):
f' is in D, so f is strictly increasing on Theta0 and has at most one root there. If f(m) > 0,
then ``m - f(m)/d`` is in N, so in Theta0, for the smallest slope d = min D, i.e.
f(m) <= d (m - lo), and f(lo) = f(m) - f'(xi)(m - lo) <= f(m) - d (m - lo) <= 0: a root lies in
[lo, m] (intermediate values). f(m) < 0 is the same towards hi, f(m) = 0 is the root m. The
root t satisfies 0 = f(m) + f'(xi)(t - m) with xi in Theta0, so t = m - f(m)/f'(xi) is in N.

That root is the IK's angle, modulo 2 pi: on branch sigma the IK's (cos theta, sin theta) =
``(a c - sigma b w, b c + sigma a w) / rho^2``, at which ``dphi/dtheta = 2 r (a sin theta -
b cos theta) = 2 r sigma w`` (``tests/test_platform_proofs.py`` checks this exactly); the other
root of ``a cos theta + b sin theta = c`` has the slope ``-2 r sigma w``. So when D has the sign
of sigma (strictly, which also gives w > 0: the pose is reachable and away from the leg
singularity) the root in Theta0 is the branch's. The IK reports it in (centre - pi, centre + pi],
a multiple of 2 pi away at most; the closure Jacobian A depends on theta only through cos theta
and sin theta, so the reporting range does not change A.
"""

import numpy as np
import sympy as sp

from symrep.algebra.interval_arrays import CentredForm, add, mul, reciprocal

# Theta0 = m +- delta: the first-order range of the root times these (tried in turn), plus the floor
_WIDEN = (1.5, 4.0)
_FLOOR = 1e-9


class CrankEnclosure:
    """Enclosures of every RSS leg's crank angle over batches of pose boxes.

    ``self(lo, hi)`` with pose bounds of shape (n_pose, n_boxes) returns ``(ok, lo, hi, mid)``:
    ``ok`` (n_boxes,) true where every RSS leg's Newton test passed, and per RSS leg (rows, in
    the order of ``self.legs``) an interval containing the IK's angle (mod 2 pi) at every pose
    of the box, and the float IK at the box's centre.
    """

    def __init__(self, sim):
        self.pose = list(sim.pose)
        self.legs = [leg for leg in sim.legs if leg.type == "RSS"]
        # per leg: phi_i and its gradient in (pose, theta_i), and the float IK (the guess)
        self._forms = [CentredForm(self.pose + [leg.q], [leg.closure]) for leg in self.legs]
        self._ik = [sp.lambdify(self.pose, leg.ik, "numpy") for leg in self.legs]

    @property
    def symbols(self):
        """The crank-angle symbols, in the order of the enclosures."""
        return [leg.q for leg in self.legs]

    def __call__(self, lo, hi):
        lo, hi = np.asarray(lo, dtype=float), np.asarray(hi, dtype=float)
        n, d = lo.shape[1], len(self.pose)
        center = (lo + hi) / 2
        ok = np.ones(n, dtype=bool)
        out_lo, out_hi, mids = [], [], []
        for k, leg in enumerate(self.legs):
            form = self._forms[k]
            with np.errstate(invalid="ignore"):
                m = np.broadcast_to(np.asarray(self._ik[k](*center), dtype=float), (n,))
            # phi(X, m), centred form (theta = m is a point: only the pose terms count)
            F = form(np.vstack([lo, m]), np.vstack([hi, m]), np.vstack([center, m]))
            # Theta0: the first-order size of the root's range, |phi(X, m)| / |slope at the centre|,
            # widened by the first factor of _WIDEN, then (where that fails) by the next ones
            g = form.gradient(np.vstack([center, m]), np.vstack([center, m]))
            with np.errstate(invalid="ignore", divide="ignore"):
                size = np.maximum(-F[0][0], F[1][0]) / np.abs((g[0][0, d] + g[1][0, d]) / 2)
            passed, N = np.zeros(n, dtype=bool), (np.full(n, -np.inf), np.full(n, np.inf))
            for widen in _WIDEN:
                found, trial = self._newton(form, leg.branch, lo, hi, m, F, widen * size + _FLOOR)
                N = tuple(np.where(passed, old, new) for old, new in zip(N, trial))
                passed |= found
            ok &= passed & np.isfinite(m)
            out_lo.append(N[0])
            out_hi.append(N[1])
            mids.append(m)
        return ok, np.array(out_lo).reshape(-1, n), np.array(out_hi).reshape(-1, n), np.array(mids).reshape(-1, n)

    @staticmethod
    def _newton(form, branch, lo, hi, m, F, delta):
        """One interval Newton step on Theta0 = m +- delta: (passed, N) per box."""
        d = lo.shape[0]
        theta0 = (m - delta, m + delta)
        g_lo, g_hi = form.gradient(np.vstack([lo, theta0[0]]), np.vstack([hi, theta0[1]]))
        D = (g_lo[0, d], g_hi[0, d])
        quotient = mul((F[0][0], F[1][0]), reciprocal(D))
        N = add((m, m), (-quotient[1], -quotient[0]))
        # the slope has the branch's sign on X x Theta0, and N lies strictly inside Theta0 (the
        # root is then a C^1 function of the pose on X: implicit functions)
        slope_ok = (D[0] > 0) if branch > 0 else (D[1] < 0)
        inside = (N[0] > theta0[0]) & (N[1] < theta0[1])
        return np.isfinite(delta) & slope_ok & inside, N

    def slopes(self, lo, hi, theta_lo, theta_hi):
        """Enclosures of ``d theta_i / d pose_j = -(dphi_i/dpose_j) / (dphi_i/dtheta_i)`` over the
        pose boxes and the crank enclosures (implicit functions; shape (n_rss, n_pose, n_boxes)):
        valid where the Newton test passed, since dphi_i/dtheta_i then keeps its sign there."""
        d = len(self.pose)
        out_lo, out_hi = [], []
        for k, form in enumerate(self._forms):
            g_lo, g_hi = form.gradient(np.vstack([lo, theta_lo[k][None]]), np.vstack([hi, theta_hi[k][None]]))
            inverse = reciprocal((g_lo[0, d], g_hi[0, d]))
            q = mul((g_lo[0, :d], g_hi[0, :d]), (inverse[0][None], inverse[1][None]))
            out_lo.append(-q[1])
            out_hi.append(-q[0])
        n = np.asarray(lo).shape[1]
        return np.array(out_lo).reshape(-1, d, n), np.array(out_hi).reshape(-1, d, n)
