"""A pinocchio model built from the same TOML as the symbolic derivation (the numeric oracle)."""

import numpy as np
import pinocchio as pin

from symrep.models.pinocchio_model import pinocchio_model


def friction(model, v):
    """Coulomb (asymmetric levels) + viscous friction torque (pinocchio has no such model)."""
    return np.array([(j.friction.coulomb if vi > 0 else -j.friction.coulomb_negative if vi < 0 else 0.0)
                     + j.friction.viscous * vi for j, vi in zip(model.joints, v)])


class PinocchioDynamics:
    """M, C, g, inverse/forward dynamics and tip kinematics of a serial chain, by pinocchio."""

    def __init__(self, model):
        self.model = pinocchio_model(model)
        self.data = self.model.createData()
        self._source = self.source = model
        self.tip_frame = self.model.getFrameId(model.tip.name)

    def M(self, q):
        """CRBA, symmetrised (pinocchio fills the upper triangle)."""
        M = pin.crba(self.model, self.data, np.asarray(q, float)).copy()
        return np.triu(M) + np.triu(M, 1).T

    def C(self, q, v):
        """``computeCoriolisMatrix``."""
        return pin.computeCoriolisMatrix(self.model, self.data, np.asarray(q, float),
                                         np.asarray(v, float)).copy()

    def g(self, q):
        """``computeGeneralizedGravity``."""
        return pin.computeGeneralizedGravity(self.model, self.data, np.asarray(q, float)).copy()

    def bias(self, q, v):
        """``nonLinearEffects``: C(q, v) v + g(q)."""
        return pin.nonLinearEffects(self.model, self.data, np.asarray(q, float), np.asarray(v, float)).copy()

    def inverse_dynamics(self, q, v, a):
        """RNEA (armature included) plus the model's friction."""
        tau = pin.rnea(self.model, self.data, np.asarray(q, float), np.asarray(v, float),
                       np.asarray(a, float)).copy()
        return tau + friction(self._source, v)

    def forward_dynamics(self, q, v, tau):
        """ABA with friction moved to the torque side."""
        return pin.aba(self.model, self.data, np.asarray(q, float), np.asarray(v, float),
                       np.asarray(tau, float) - friction(self._source, v)).copy()

    def rnea_derivatives(self, q, v, a):
        """``computeRNEADerivatives``: (d tau/dq, d tau/dv), viscous friction added to d tau/dv."""
        dq, dv, _ = pin.computeRNEADerivatives(self.model, self.data, np.asarray(q, float),
                                               np.asarray(v, float), np.asarray(a, float))
        return dq.copy(), dv.copy() + np.diag([j.friction.viscous for j in self._source.joints])

    def tip_placement(self, q):
        """World placement of the tip frame: (R 3x3, p 3)."""
        pin.framesForwardKinematics(self.model, self.data, np.asarray(q, float))
        placement = self.data.oMf[self.tip_frame]
        return placement.rotation.copy(), placement.translation.copy()

    def tip_jacobian(self, q):
        """``getFrameJacobian`` of the tip in LOCAL_WORLD_ALIGNED (rows: linear, angular)."""
        pin.computeJointJacobians(self.model, self.data, np.asarray(q, float))
        pin.updateFramePlacements(self.model, self.data)
        return pin.getFrameJacobian(self.model, self.data, self.tip_frame,
                                    pin.ReferenceFrame.LOCAL_WORLD_ALIGNED).copy()
