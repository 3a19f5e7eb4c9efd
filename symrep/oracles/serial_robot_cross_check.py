"""Cross-check a serial robot's generated C and CasADi functions against pinocchio at random states.

Three evaluations of each quantity: the generated C (ctypes), the saved CasADi function and
pinocchio (rnea, crba, computeGeneralizedGravity, nonLinearEffects, computeCoriolisMatrix, aba,
computeRNEADerivatives, frame placement, getFrameJacobian) on a model built from the same file;
friction, which pinocchio does not model, against :func:`~symrep.oracles.pinocchio_serial_chain.friction`.
Errors are norm-relative, ``max |x - ref| / max(max |ref|, scale)``, with ``scale`` the size of the
terms the quantity is a sum of where it can cancel to ~0 while its terms do not: ``max|M| max|v|``
for C(q, v) (see :mod:`symrep.oracles.cross_check`) and ``max|M| (1 + max|v|^2)`` for
d tau/dq (each entry sums inertial, centrifugal and gravity terms); for the others 0.
"""

from pathlib import Path

import casadi as ca
import numpy as np

from symrep.runtime.native import NativeFunction
from symrep.oracles.cross_check import random_states, relative_error
from symrep.oracles.pinocchio_serial_chain import PinocchioDynamics, friction

QUANTITIES = ("inverse_dynamics", "mass_matrix", "gravity", "bias", "coriolis_matrix", "forward_dynamics",
              "tip_placement", "tip_jacobian", "inverse_dynamics_derivatives", "friction")


def _references(oracle, q, v, x):
    """pinocchio's value of each quantity at one state, as a list of output arrays."""
    return {
        "inverse_dynamics": lambda: [oracle.inverse_dynamics(q, v, x)],
        "mass_matrix": lambda: [oracle.M(q)],
        "gravity": lambda: [oracle.g(q)],
        "bias": lambda: [oracle.bias(q, v)],
        "coriolis_matrix": lambda: [oracle.C(q, v)],
        "forward_dynamics": lambda: [oracle.forward_dynamics(q, v, x)],
        "tip_placement": lambda: list(oracle.tip_placement(q)),
        "tip_jacobian": lambda: [oracle.tip_jacobian(q)],
        "inverse_dynamics_derivatives": lambda: list(oracle.rnea_derivatives(q, v, x)),
        # pinocchio has no friction model: the oracle module's own formula
        "friction": lambda: [friction(oracle.source, v)],
    }


def cross_check_serial_robot(model, generated_dir, samples=1000, seed=0, quantities=QUANTITIES):
    """Worst relative error per quantity of C vs pinocchio, CasADi vs pinocchio and C vs CasADi.

    Parameters
    ----------
    model : SerialChain
        The model the tree in ``generated_dir`` was emitted from.
    """
    oracle = PinocchioDynamics(model)
    q, v, x = random_states(model.nq, samples, seed)
    report = {}
    for quantity in quantities:
        name = f"{model.name}_{quantity}"
        native = NativeFunction(name, generated_dir)
        casadi_fn = ca.Function.load(str(Path(generated_dir) / "casadi" / f"{name}.casadi"))
        worst = {"c_vs_pinocchio": 0.0, "casadi_vs_pinocchio": 0.0, "c_vs_casadi": 0.0}
        for k in range(samples):
            state = {"q": q[k], "v": v[k], "a": x[k], "tau": x[k]}
            args = [state[p["name"]] for p in native.entry["inputs"]]
            outputs, status = native(*args)
            if status != "SYMREP_OK":
                raise AssertionError(f"{name} returned {status} at {args}")
            cas = casadi_fn(*args)
            cas = [np.array(c) for c in (cas if isinstance(cas, (list, tuple)) else [cas])]
            refs = _references(oracle, q[k], v[k], x[k])[quantity]()
            scale = 0.0
            if quantity == "coriolis_matrix":
                scale = np.max(np.abs(oracle.M(q[k]))) * np.max(np.abs(v[k]))
            elif quantity == "inverse_dynamics_derivatives":
                scale = np.max(np.abs(oracle.M(q[k]))) * (1 + np.max(np.abs(v[k])) ** 2)
            for c_out, cas_out, ref in zip(outputs, cas, refs):
                shape = c_out.shape
                ref, cas_out = np.asarray(ref).reshape(shape), cas_out.reshape(shape)
                for key, value, reference in (("c_vs_pinocchio", c_out, ref),
                                              ("casadi_vs_pinocchio", cas_out, ref),
                                              ("c_vs_casadi", c_out, cas_out)):
                    worst[key] = max(worst[key], relative_error(value, reference, scale))
        report[quantity] = worst
    return report
