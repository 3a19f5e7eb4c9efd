"""The discrete repetitive controller (20) with a once-per-period fuzzy gain update, in Python.

This is the reference the generated C controller (``templates/c/repetitive_controller.c.jinja``)
is checked against (software in the loop): the same operations in the same order, one sample at
a time. With q-filter taps q_{-nq} .. q_{nq} and f = G_f e,

    u_r(k) = sum_i q_i [u_r(k - N + i) + k_r f(k - N + N2 + i)]          (7), (20)

(q = 1 gives (7): u_r(k + N) = u_r(k) + k_r (G_f e)(k + N2)); values before k = 0 are zero. At the
last sample of each period p >= 1 the tuner (if any) multiplies k_r by base**u and clamps it to
[kr_min, kr_max].
"""

import math

from symrep.errors import DomainError


class DiscreteRepetitiveController:
    """One axis: ``u_r = step(e)`` once per sample.

    Parameters
    ----------
    design : RepetitiveDesign
        G_f, N, N2, q and the gain bounds.
    tuner : FuzzyTuner, optional
        None for a fixed gain.
    """

    def __init__(self, design, tuner=None):
        self.design, self.tuner = design, tuner
        self.reset()

    def reset(self):
        """Back to k = 0 with k_r = k_r(0) and empty memories."""
        d = self.design
        self.length = d.period + len(d.q) // 2 + 1
        self.ur_ring = [0.0] * self.length
        self.f_ring = [0.0] * self.length
        self.e_past = [0.0] * (len(d.gf_num) - 1)
        self.f_past = [0.0] * (len(d.gf_den) - 1)
        self.pos = 0
        self.kr = d.kr
        self.in_period = 0
        self.periods = 0
        self.e_max = 0.0
        self.e_max_previous = 0.0
        self.e_first = 0.0
        self.gains = [d.kr]     # k_r used in each period

    def step(self, e):
        """Advance one sample with tracking error ``e`` (rad); returns u_r(k) (rad/s^2)."""
        if not math.isfinite(e):
            raise DomainError(f"e: must be finite (got {e!r}); controller state unchanged")
        d = self.design
        b, a = d.gf_num, d.gf_den
        f = b[0] * e
        for i in range(1, len(b)):
            f += b[i] * self.e_past[i - 1]
        for i in range(1, len(a)):
            f -= a[i] * self.f_past[i - 1]
        nq = len(d.q) // 2
        L = self.length
        self.f_ring[self.pos] = f
        u = 0.0
        for i in range(-nq, nq + 1):
            u += d.q[i + nq] * (self.ur_ring[(self.pos - d.period + i) % L]
                                + self.kr * self.f_ring[(self.pos - d.period + d.preview + i) % L])
        self.ur_ring[self.pos] = u
        self.pos = (self.pos + 1) % L
        if self.e_past:
            self.e_past = [e] + self.e_past[:-1]
        if self.f_past:
            self.f_past = [f] + self.f_past[:-1]
        self._track_period(abs(e))
        return u

    def _track_period(self, magnitude):
        if magnitude > self.e_max:
            self.e_max = magnitude
        self.in_period += 1
        if self.in_period < self.design.period:
            return
        if self.periods == 0:
            self.e_first = self.e_max
        elif self.tuner is not None:
            E, dE = self.tuner.normalised_inputs(self.e_max, self.e_max_previous, self.e_first)
            gain = self.kr * math.pow(self.tuner.base, self.tuner.exponent(E, dE))
            self.kr = min(max(gain, self.design.kr_min), self.design.kr_max)
        self.e_max_previous = self.e_max
        self.e_max = 0.0
        self.in_period = 0
        self.periods += 1
        self.gains.append(self.kr)
