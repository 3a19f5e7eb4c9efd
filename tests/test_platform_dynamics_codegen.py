"""Generated platform dynamics (c/<model>_dynamics{,_solve}.{c,h} of the committed generated/ tree):
C vs CasADi vs the symbolic program evaluated at 30 digits, 1e-12 relative (the inverse and forward
dynamics: C composed of the generated functions, CasADi and the reference the whole program);
status codes with outputs untouched outside the domain."""

from pathlib import Path

import casadi as ca
import numpy as np
import pytest
import sympy as sp

from symrep.codegen.units.platform_mechanism import platform_dynamics_functions
from symrep.models import load_model
from symrep.runtime.native import GENERATED, NativeFunction, manifest

MODELS = ("hong_simulator", "stewart_6ups")     # one RSS and one UPS mechanism (compile and 30-digit cost)
RTOL = 1e-12


def _symbolic(spec, inputs):
    """The spec's program and outputs evaluated at 30 significant digits."""
    values = np.concatenate([np.ravel(i) for i in inputs])
    env = {s: sp.Float(float(v), 30) for s, v in zip(spec.input_symbols(), values)}
    for symbol, expr in spec.definitions:
        env[symbol] = expr.xreplace(env).evalf(30)
    return [np.array([float(e.xreplace(env).evalf(30)) for e in port.flat()]) for port in spec.outputs]


def _relative(value, reference):
    value, reference = np.ravel(value), np.ravel(reference)
    return float(np.max(np.abs(value - reference)) / max(1.0, np.max(np.abs(reference))))


def _state(model, rng):
    low, high = (np.array([r[k] for r in model.ranges]) for k in (0, 1))
    span = high - low
    return rng.uniform(low, high), rng.uniform(-2, 2, model.dof) * span, rng.uniform(-20, 20, model.dof) * span


@pytest.mark.parametrize("name", MODELS)
def test_generated_dynamics_match_casadi_and_the_symbolic_program(name):
    model = load_model(name)
    specs = platform_dynamics_functions(model)
    rng = np.random.default_rng(7)
    for _ in range(2):
        x, xd, third = _state(model, rng)
        for short in ("dynamics", "actuator_rates", "inverse_dynamics", "forward_dynamics"):
            spec = specs[f"{name}_{short}"]
            inputs = [x, xd] + ([third * (100 if short == "forward_dynamics" else 1)] if len(spec.inputs) == 3 else [])
            c_out, status = NativeFunction(spec.name)(*inputs)
            assert status == "SYMREP_OK", (spec.name, status)
            casadi_fn = ca.Function.load(str(Path(GENERATED) / "casadi" / f"{spec.name}.casadi"))
            casadi_out = casadi_fn(*inputs)
            casadi_out = [np.array(casadi_out)] if len(spec.outputs) == 1 else [np.array(v) for v in casadi_out]
            reference = _symbolic(spec, inputs)
            for port, c, cas, ref in zip(spec.outputs, c_out, casadi_out, reference):
                c, cas = np.ravel(c), np.ravel(cas.reshape(port.shape))   # CasADi: column-major DM
                assert _relative(c, ref) < RTOL, (spec.name, port.name)
                assert _relative(cas, ref) < RTOL, (spec.name, port.name)
        # the friction the composed inverse and forward dynamics call, at the actuator rates
        (q_dot, _, _), _ = NativeFunction(f"{name}_actuator_rates")(x, xd)
        spec = specs[f"{name}_friction"]
        (tau_f,), status = NativeFunction(spec.name)(q_dot)
        assert status == "SYMREP_OK" and _relative(tau_f, _symbolic(spec, [q_dot])[0]) < RTOL


@pytest.mark.parametrize("name", MODELS)
def test_inverse_and_forward_dynamics_are_composed_in_c(name):
    """Their C calls the generated M_x, C_x, g_x, J_ik and tau_f (the manifest says which) and has
    no straight-line program of its own; <name>_dynamics.h still declares them (it includes the
    composed header)."""
    unit = manifest()["units"][f"{name}_dynamics"]
    group = unit["composed"]
    assert [f["name"] for f in group["functions"]] == [f"{name}_inverse_dynamics", f"{name}_forward_dynamics"]
    source = (Path(GENERATED) / group["source"]).read_text()
    straight_line = (Path(GENERATED) / unit["source"]).read_text()
    for entry in group["functions"]:
        assert entry["calls"] == [f"{name}_dynamics", f"{name}_actuator_rates", f"{name}_friction"]
        assert f"int {entry['c_symbol']}(" in source and f"int {entry['c_symbol']}(" not in straight_line
        assert all(f"{call}(" in source for call in entry["calls"])
    assert f'#include "{Path(group["header"]).name}"' in (Path(GENERATED) / unit["header"]).read_text()


def test_out_of_stroke_pose_is_a_domain_error_with_outputs_untouched():
    model = load_model("stewart_6ups")
    x = np.array([0.0, 0.0, 2.0, 0.0, 0.0, 0.0])           # legs longer than l_max = 1.35 m
    for short in ("dynamics", "forward_dynamics"):
        spec = platform_dynamics_functions(model)[f"stewart_6ups_{short}"]
        inputs = [x, np.zeros(6)] + ([np.zeros(6)] if len(spec.inputs) == 3 else [])
        outputs, status = NativeFunction(spec.name)(*inputs)
        assert status == "SYMREP_ERR_DOMAIN"
        assert all(np.all(np.isnan(o)) for o in outputs)   # NativeFunction fills NaN: nothing written


def test_unreachable_crank_is_a_status_not_a_nan():
    # roll = 60 deg: both rods miss their crank circles (a^2 + b^2 < c^2, ik margin -4.7)
    outputs, status = NativeFunction("hong_simulator_inverse_dynamics")(
        np.array([np.radians(60.0), 0.0]), np.zeros(2), np.zeros(2))
    assert status == "SYMREP_ERR_DOMAIN" and np.all(np.isnan(outputs[0]))
