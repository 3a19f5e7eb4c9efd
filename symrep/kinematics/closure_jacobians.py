"""The loop closure of a parallel mechanism stacked over its legs and its two Jacobians.

For a mechanism whose legs each close one loop f_i(pose, q_i) = 0: the stacked closure f, A =
df/dpose (det A = 0 is the parallel, forward-kinematic singularity) and B = df/dq (diagonal, since
leg i involves only its own actuator q_i; B_ii = 0 is the leg, inverse-kinematic singularity).
"""

import sympy as sp


class ClosureJacobians:
    """Mixin of a symbolic mechanism with ``legs`` (each with a ``closure``), ``pose`` and ``q``."""

    @property
    def closure(self):
        """f(pose, q) = 0, one row per leg."""
        return sp.Matrix([leg.closure for leg in self.legs])

    @property
    def A(self):
        """df/dpose (legs x pose coordinates): the parallel singularity is det A = 0."""
        return self.closure.jacobian(self.pose)

    @property
    def B(self):
        """df/dq (legs x legs, diagonal): the leg singularity is B_ii = 0."""
        return self.closure.jacobian(self.q)
