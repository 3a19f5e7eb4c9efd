"""Cross-check a serial chain's generated code against SymPy and pinocchio at random states.

Four evaluations of the same quantities: SymPy ``lambdify`` of the derived expressions (parameters
substituted), the saved CasADi functions in ``generated/casadi``, the generated C (ctypes) and
pinocchio's algorithms on a model built from the same TOML. Errors are norm-relative:
``max |x - ref| / max(max |ref|, scale)`` per quantity and sample. ``scale`` is 0 except for
C(q, v), where it is ``max |M(q)| * max |v|``: near sin(q2) = 0 the entries of C vanish while the
terms pinocchio's recursion sums to get them do not, so its rounding (~1e-17 absolute) must be
measured against the size of those terms, not against a C that is itself ~1e-6.
"""

from pathlib import Path

import casadi as ca
import numpy as np
import sympy as sp

from symrep.runtime.native import GENERATED, NativeFunction
from symrep.codegen.units.serial_chain import serial_chain_functions
from symrep.mechanics.serial_chain_dynamics import derive_serial_chain_dynamics
from symrep.models import load_model
from symrep.oracles.pinocchio_serial_chain import PinocchioDynamics

QUANTITIES = ("mass_matrix", "coriolis_matrix", "gravity", "inverse_dynamics", "forward_dynamics")


def relative_error(value, reference, scale=0.0):
    """``max |value - reference| / max(max |reference|, scale)`` (absolute when both are zero)."""
    value, reference = np.asarray(value, float), np.asarray(reference, float)
    scale = max(np.max(np.abs(reference)), scale)
    difference = np.max(np.abs(value - reference))
    return difference / scale if scale > 0 else difference


def random_states(nq, samples, seed):
    """Random (q, v, a_or_tau) rows: q in [-pi, pi], v in [-5, 5] rad/s, a in [-20, 20]."""
    rng = np.random.default_rng(seed)
    return (rng.uniform(-np.pi, np.pi, (samples, nq)), rng.uniform(-5, 5, (samples, nq)),
            rng.uniform(-20, 20, (samples, nq)))


def cross_check_serial_chain(model_ref="scara", samples=1000, seed=0, generated_dir=GENERATED):
    """Worst relative error of each implementation pair per quantity over ``samples`` states.

    Returns
    -------
    dict
        ``{quantity: {"c_vs_sympy": e, "casadi_vs_sympy": e, "c_vs_pinocchio": e, ...}}``
    """
    model = load_model(model_ref)
    derived = derive_serial_chain_dynamics(model)
    specs = {s.name[len(model.name) + 1:]: s for s in serial_chain_functions(derived, model.name)}
    oracle = PinocchioDynamics(model)
    pin_eval = {
        "mass_matrix": lambda q, v, x: oracle.M(q), "coriolis_matrix": lambda q, v, x: oracle.C(q, v),
        "gravity": lambda q, v, x: oracle.g(q), "inverse_dynamics": oracle.inverse_dynamics,
        "forward_dynamics": oracle.forward_dynamics,
    }
    q, v, x = random_states(model.nq, samples, seed)
    report = {}
    for quantity in QUANTITIES:
        if quantity not in specs:
            continue
        spec = specs[quantity]
        symbolic = sp.lambdify(spec.input_symbols(), spec.outputs[0].value, modules="numpy")
        casadi_fn = ca.Function.load(str(Path(generated_dir) / "casadi" / f"{spec.name}.casadi"))
        native = NativeFunction(spec.name, generated_dir)
        worst = {"c_vs_sympy": 0.0, "casadi_vs_sympy": 0.0, "c_vs_casadi": 0.0,
                 "c_vs_pinocchio": 0.0, "sympy_vs_pinocchio": 0.0}
        for k in range(samples):
            state = {"q": q[k], "v": v[k], "a": x[k], "tau": x[k]}
            args = tuple(state[port.name] for port in spec.inputs)
            reference_sympy = np.array(symbolic(*np.concatenate(args)), dtype=float).reshape(spec.outputs[0].shape)
            outputs, status = native(*args)
            if status != "SYMREP_OK":
                raise AssertionError(f"{spec.name} returned {status} at {args}")
            c_value = outputs[0]
            casadi_value = np.array(casadi_fn(*args)).reshape(spec.outputs[0].shape)
            pin_value = np.asarray(pin_eval[quantity](q[k], v[k], x[k])).reshape(spec.outputs[0].shape)
            scale = (np.max(np.abs(oracle.M(q[k]))) * np.max(np.abs(v[k]))
                     if quantity == "coriolis_matrix" else 0.0)
            pairs = (("c_vs_sympy", c_value, reference_sympy),
                     ("casadi_vs_sympy", casadi_value, reference_sympy),
                     ("c_vs_casadi", c_value, casadi_value), ("c_vs_pinocchio", c_value, pin_value),
                     ("sympy_vs_pinocchio", reference_sympy, pin_value))
            for key, error in ((key, relative_error(a, b, scale)) for key, a, b in pairs):
                worst[key] = max(worst[key], error)
        report[quantity] = worst
    return report
