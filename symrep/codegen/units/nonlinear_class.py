"""Emission unit of a Seo & Lee model (kind ``nonlinear_class``): the plant's f, g and forward map,
the reference, the controller (7)'s terms as stateless functions, and the stateful controller
(7) with its one-period learning memory rendered from ``templates/c/nonlinear_repetitive.*.jinja``.

C symbols are prefixed with the model name, e.g. ``pendulum_plant_g`` and
``pendulum_controller_step``. In single precision every function and the controller (its learning
memory too: the measured closed-loop effect, docs/cortex_m4.md, does not call for a double memory)
are float.
"""

from dataclasses import replace

import sympy as sp

from symrep import __version__
from symrep.codegen.c_backend import lower
from symrep.codegen.c_struct import CStruct, Dim, Field
from symrep.codegen.function_spec import C_TYPE, DomainCondition, FunctionSpec, Port, precision_context
from symrep.codegen.templates import render
from symrep.codegen.unit import EmitUnit
from symrep.codegen.units.serial_chain import origin_of
from symrep.codegen.units.signature import arg, call
from symrep.control.nonlinear_repetitive.law import control_law
from symrep.control.nonlinear_repetitive.plant import forward_map
from symrep.models import load_model




def _state_port(model, name, symbols, description):
    return Port(name, sp.Matrix(symbols), "model units (x, x', ..., x^(n-1))", description)


def plant_functions(model):
    """f(x), g(x) and the forward map ``x^(n) = (u - f(x)) / g(x)`` (DomainCondition g > 0)."""
    p = model.name
    x_in = _state_port(model, "x", model.state, "plant state (x, x', ..., x^(n-1)) (1)")
    acceleration, u = forward_map(model)
    g, f = model.g, model.f
    u_in = Port("u", sp.Matrix([u]), "model input unit (e.g. N m)", "plant input u (1)")
    positive_g = DomainCondition(g, "SYMREP_ERR_SINGULAR", "g(x) > 0 (assumption 2)", strict=True)
    return [
        FunctionSpec(f"{p}_plant_f", p, f"f(x) of (1): {model.f_text}.", (x_in,),
                     (Port("f", sp.Matrix([f]), "model input unit", "f(x)"),)),
        FunctionSpec(f"{p}_plant_g", p, f"g(x) of (1): {model.g_text}.", (x_in,),
                     (Port("g", sp.Matrix([g]), "input unit per x^(n) unit", "g(x)"),)),
        FunctionSpec(f"{p}_plant_forward", p, "x^(n) = (u - f(x)) / g(x), the plant (1) solved for the "
                     "highest derivative, for simulation.", (x_in, u_in),
                     (Port("xn", sp.Matrix([acceleration]), "x^(n) unit", "x^(n)"),), (positive_g,)),
    ]


def reference_function(model):
    """``[x_d, ..., x_d^(n)]`` at time t (assumption 3, x_d^(n) enters (4))."""
    p = model.name
    values = sp.Matrix(model.reference_derivatives(model.n))
    return FunctionSpec(f"{p}_reference", p, f"Reference x_d(t) = {model.x_d_text} and its derivatives "
                        f"(period {model.period:g} s).",
                        (Port("t", sp.Matrix([model.t]), "s", "time"),),
                        (Port("xd", values, "model units", "x_d, x_d', ..., x_d^(n)"),))


def control_terms_function(model):
    """The controller (7)'s expressions for one sample: z (5), u_f, and both u_i branches."""
    p = model.name
    law = control_law(model)
    c = law.coordinates
    n = model.n
    return FunctionSpec(
        f"{p}_control_terms", p,
        "Controller (7) terms: z = e^(n-1) + kbar^T ebar (5), u_f = -(alpha/2) z - k_l ||x - x_d|| "
        "sign(z), u_learn = u_i_prev - gamma z (|z| < eps), u_robust = -(k_a + k_s ubar_d^2) z.",
        (_state_port(model, "x", c.x, "plant state (1)"),
         Port("xd", c.xd, "model units", f"reference x_d, ..., x_d^({n - 1})"),
         Port("u_i_prev", sp.Matrix([law.u_i_prev]), "model input unit", "learning memory u_i(t - T)")),
        (Port("z", sp.Matrix([c.z]), "x^(n-1) unit", "z (5)"),
         Port("u_f", sp.Matrix([law.u_f]), "model input unit", "switching term u_f (7)"),
         Port("u_learn", sp.Matrix([law.u_learn]), "model input unit", "u_i, learning branch"),
         Port("u_robust", sp.Matrix([law.u_robust]), "model input unit", "u_i, robust branch")))


def state_struct(model, precision="double"):
    """The caller-owned state of the controller (7), declared once (header, manifest, ctypes)."""
    prefix = f"{model.name}_controller"
    buffer = Dim(f"{prefix.upper()}_BUFFER", model.buffer_length)
    return CStruct(f"{prefix}_state", (
        Field("memory", C_TYPE[precision], (buffer,), "learning memory u_i(t - T), one period, model input unit"),
        Field("head", "int", (), "slot of the current sample, 0 <= head < BUFFER"),
    ))


def controller_files(model, terms_spec, origin):
    """``{"c/<model>_controller.h": ..., "c/<model>_controller.c": ...}`` from the templates, in
    the precision of ``terms_spec``."""
    lowered = lower(terms_spec)
    prefix = f"{model.name}_controller"
    context = {
        "prefix": prefix, "guard": f"SYMREP_{prefix.upper()}_H", "header": f"{prefix}.h",
        "macro": prefix.upper(), "n": model.n, "buffer_length": model.buffer_length,
        "period": model.period, "rate_hz": model.rate_hz, "state": state_struct(model, terms_spec.precision),
        "eps": float(control_law(model).eps), "terms": lowered,
        "constants": sorted(model.constants.items()), "kbar": list(model.kbar), "model": model,
        "origin": origin, "version": __version__, "op_count": lowered.op_count,
        **precision_context(terms_spec.precision),
    }
    return {
        f"c/{prefix}.h": render("c/nonlinear_repetitive.h.jinja", filename=f"{prefix}.h", **context),
        f"c/{prefix}.c": render("c/nonlinear_repetitive.c.jinja", filename=f"{prefix}.c", **context),
    }


def controller_calls(prefix, n):
    """Argument-level description of init/reset/step for the manifest (see ``signature``)."""
    state = arg("state", "state", c_type=f"{prefix}_state")
    return [
        call(f"{prefix}_init", "init", state),
        call(f"{prefix}_reset", "reset", state),
        call(f"{prefix}_step", "step", state, arg("x", "in", size=n, example=[0.1] * n),
             arg("xd", "in", size=n, example=[0.0] * n), arg("u", "out"),
             arg("z", "out", nullable=True)),
    ]


def build_unit(model_ref, precision="double"):
    """The :class:`EmitUnit` of a ``nonlinear_class`` model, in ``precision`` ("double" or "single")."""
    model = load_model(model_ref)
    origin = origin_of(model)
    terms = replace(control_terms_function(model), precision=precision)
    prefix = f"{model.name}_controller"
    state = state_struct(model, precision)
    return EmitUnit(
        name=model.name, model=model.name, origin=origin, description=model.description,
        functions=[replace(f, precision=precision) for f in plant_functions(model) + [reference_function(model)]]
        + [terms],
        parameters={**model.constants, **{f"kbar[{i}]": k for i, k in enumerate(model.kbar)},
                    "period": model.period, "rate_hz": model.rate_hz},
        extra_files=controller_files(model, terms, origin),
        extra_manifest={"controller": {
            "header": f"c/{prefix}.h", "source": f"c/{prefix}.c", "state_struct": state.name,
            "functions": [f"{prefix}_init", f"{prefix}_reset", f"{prefix}_step"],
            "buffer_length": model.buffer_length, "order": model.n,
            "state_layout": state.layout(), "structs": [state.manifest()],
            "sizes": {state.name: f"{state.name}_size"},
            "calls": controller_calls(prefix, model.n), "precision": precision,
        }},
    )
