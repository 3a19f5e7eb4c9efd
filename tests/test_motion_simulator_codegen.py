"""Generated C == CasADi == SymPy for every motion simulator function (1e-12 relative), status
codes on bad input, and the manifest lists them all."""

import ctypes

import casadi as ca
import numpy as np
import pytest
import sympy as sp

from symrep.runtime.native import GENERATED, load_library
from symrep.codegen.units.motion_simulator import kinematics_functions
from symrep.runtime.native import NativeFunction, function_entries
from symrep.kinematics.motion_simulator_ik import inverse_kinematics
from symrep.mechanics.motion_simulator_dynamics import derive_motion_simulator_dynamics
from symrep.models import load_model

MODEL = load_model("motion_simulator")
RTOL = 1e-12   # generated vs symbolic, relative to the largest element of each output
NAMES = ["inverse_kinematics", "loop_closure", "jacobians", "friction", "mass_matrix", "coriolis_matrix",
         "gravity", "dynamics", "inverse_dynamics", "forward_dynamics_at_pose", "forward_kinematics",
         "forward_dynamics"]


def casadi_of(name):
    return ca.Function.load(str(GENERATED / "casadi" / f"motion_simulator_{name}.casadi"))


def close(a, b):
    a, b = np.asarray(a, float).ravel(), np.asarray(b, float).ravel()
    return np.max(np.abs(a - b)) <= RTOL * max(1.0, np.max(np.abs(b)))


def states(count=12, seed=7):
    rng = np.random.default_rng(seed)
    for _ in range(count):
        pose = rng.uniform(-0.349, 0.349, 2)
        yield pose, inverse_kinematics(MODEL, *pose).theta1, rng.uniform(-1.5, 1.5, 2), rng.uniform(-800, 800, 2)


@pytest.fixture(scope="module")
def reference():
    """SymPy at 30 digits: compact structured M, C, g with J and J' evaluated from their formulas."""
    derived = derive_motion_simulator_dynamics(MODEL)
    values = {s: sp.Float(v, 30) for s, v in derived.parameters.values.items()}
    q, v, pose = derived.lagrangian.q, derived.v, derived.pose

    def at(qn, posen, vn):
        point = {**values, q[0]: sp.Float(qn[0], 30), q[1]: sp.Float(qn[1], 30), pose[0]: sp.Float(posen[0], 30),
                 pose[1]: sp.Float(posen[1], 30), v[0]: sp.Float(vn[0], 30), v[1]: sp.Float(vn[1], 30)}
        J = derived.J.xreplace(point).evalf(30)
        point.update({derived.J_symbols[a, b]: J[a, b] for a in range(2) for b in range(2)})
        Jd = derived.Jdot.xreplace(point).evalf(30)
        point.update({derived.Jdot_symbols[a, b]: Jd[a, b] for a in range(2) for b in range(2)})
        s = derived.structured
        M, C, g = (np.array(x.xreplace(point).evalf(30), dtype=float) for x in (s.M, s.C, s.g))
        f = np.array(derived.friction.xreplace(point).evalf(30), dtype=float)
        return M, C, g.ravel(), f.ravel()
    return at


def test_manifest_lists_every_function():
    entries = function_entries()
    assert {f"motion_simulator_{n}" for n in NAMES} <= set(entries)


def test_kinematics_c_equals_casadi_equals_sympy():
    specs = kinematics_functions(MODEL)
    for pose, theta, _, _ in states():
        for name, args in (("inverse_kinematics", (pose,)), ("loop_closure", (pose, theta)),
                           ("jacobians", (pose, theta))):
            spec = specs[f"motion_simulator_{name}"]
            point = dict(zip(spec.input_symbols(), np.concatenate(args)))
            symbolic = [np.array(p.value.xreplace({k: sp.Float(x, 30) for k, x in point.items()}).evalf(30),
                                 dtype=float) for p in spec.outputs]
            c_out, status = NativeFunction(f"motion_simulator_{name}")(*args)
            assert status == "SYMREP_OK"
            cas = casadi_of(name)(*args)
            cas = [cas] if not isinstance(cas, (list, tuple)) else cas
            for s, c, k in zip(symbolic, c_out, cas):
                assert close(c, s) and close(np.array(k), s), name


def test_dynamics_c_equals_casadi_equals_sympy(reference):
    for pose, q, v, tau in states():
        M, C, g, f = reference(q, pose, v)
        a = np.linalg.solve(M, tau - C @ v - g - f)
        expected = {"mass_matrix": ((q, pose), [M]), "coriolis_matrix": ((q, pose, v), [C]),
                    "gravity": ((q, pose), [g]), "friction": ((v,), [f]), "dynamics": ((q, pose, v), [M, C, g]),
                    "inverse_dynamics": ((q, pose, v, a), [tau]),
                    "forward_dynamics_at_pose": ((q, pose, v, tau), [a]),
                    "forward_kinematics": ((q, np.zeros(2)), [pose]), "forward_dynamics": ((q, v, tau), [a])}
        for name, (args, outs) in expected.items():
            c_out, status = NativeFunction(f"motion_simulator_{name}")(*args)
            assert status == "SYMREP_OK", name
            cas = casadi_of(name)(*args)
            cas = [cas] if not isinstance(cas, (list, tuple)) else cas
            for ref, c, k in zip(outs, c_out, cas):
                assert close(c, ref), (name, c, ref)
                assert close(np.array(k), ref), (name, k, ref)


def test_unreachable_pose_returns_domain_and_leaves_outputs_untouched():
    fn = load_library().motion_simulator_inverse_kinematics
    fn.restype = ctypes.c_int
    pose = (ctypes.c_double * 2)(1.0, 0.9)
    outs = [(ctypes.c_double * 2)(7.0, 7.0) for _ in range(3)]
    assert fn(pose, *outs) == 2                       # SYMREP_ERR_DOMAIN
    assert all(list(o) == [7.0, 7.0] for o in outs)
    pose[0] = float("nan")
    assert fn(pose, *outs) == 1                       # SYMREP_ERR_NONFINITE_INPUT


def test_fk_in_c_reports_non_convergence():
    _, status = NativeFunction("motion_simulator_forward_kinematics")([3.0, -3.0], [0.0, 0.0])
    assert status == "SYMREP_ERR_NOT_CONVERGED"
