"""Emission unit of Hong's PID (35): the stateless law and a stateful controller.

* ``hinf_pid_torque`` (C backend + CasADi): ``tau = -u`` with u the optimal control (27) *derived*
  from V = x^T P x / 2 (P (28), R (32)) by :func:`symrep.control.hinf_pid.symbolic.optimal_control`
  -- the expression is not typed in; gains are inputs so one library serves every gain study.
* ``hinf_pid_init/step/reset`` over a caller-owned ``hinf_pid_state`` (templates
  ``templates/c/hinf_pid.{h,c}.jinja`` -> ``c/hinf_pid_controller.{h,c}``): per-joint integral of
  e, optional torque saturation with conditional-integration anti-windup, the same update as
  :class:`symrep.control.hinf_pid.law.HinfPid`.
"""

from dataclasses import replace

import sympy as sp

from symrep import __version__
from symrep.codegen.c_struct import CStruct, Dim, Field
from symrep.codegen.function_spec import C_TYPE, FunctionSpec, Port, precision_context
from symrep.codegen.status import BY_NAME
from symrep.codegen.templates import render
from symrep.codegen.unit import EmitUnit
from symrep.codegen.units.signature import arg, call
from symrep.control.hinf_pid import symbolic as hs

NAME = "hinf_pid"
JOINTS = 2          # the motion simulator's actuated joints theta_11, theta_12
ORIGIN = "Hong (2007) eq. (27), (35) (symrep/control/hinf_pid/symbolic.py)"
# Gain bounds of hinf_pid_controller.h per precision and the numbers of the finiteness argument
# written there: with every gain and signal <= gain_max, |tau_u| < tau < the type's largest value.
GAIN_BOUNDS = {
    "double": {"gain_max": "1e100", "gamma_min": "1e-50", "s": "3e200", "sum": "2e100", "tau": "6e300",
               "limit": "DBL_MAX (1.8e308)", "kp2": "1e200", "rounding": ""},
    "single": {"gain_max": "1e10", "gamma_min": "1e-5", "s": "3e20", "sum": "2e10", "tau": "6.1e30",
               "limit": "FLT_MAX (3.4e38)", "kp2": "1e20",
               "rounding": " up to the rounding of 1e-5f, 1e-7 relative"},
}


def derived_torque(n):
    """``(gains, state, tau)``: tau = -u(27) for n joints, u derived from V by differentiation."""
    gains, state = hs.symbolic_gains(n), hs.error_state(n)
    plant = hs.function_plant(n, state)
    ss = hs.factored_state_space(plant.M, plant.C, gains)
    V = hs.value_function(hs.lyapunov_matrix(plant.M, gains), state.x)
    u = hs.optimal_control(V, state.x, ss.B, hs.control_weight_inverse(gains))
    return gains, state, (-u).applyfunc(sp.factor)


def _real(symbols):
    """The same names as plain real symbols (the C/CasADi ports carry no sign assumptions)."""
    return {s: sp.Symbol(s.name, real=True) for s in symbols}


def torque_spec(n=JOINTS):
    """FunctionSpec of ``hinf_pid_torque(k, kp, ki, gamma, z, e, ed) -> tau`` (35)."""
    gains, state, tau = derived_torque(n)
    diag = lambda D: sp.Matrix([D[i, i] for i in range(n)])  # noqa: E731
    k, kp, ki = diag(gains.K), diag(gains.KP), diag(gains.KI)
    rename = _real(list(k) + list(kp) + list(ki) + [gains.gamma])
    real = lambda m: m.xreplace(rename)  # noqa: E731
    return FunctionSpec(
        f"{NAME}_torque", "hinf_pid",
        "PID torque (35) tau = (K + I/gamma^2)(e' + K_P e + K_I int e), derived from (27).",
        (Port("k", real(k), "N m s/rad", "diagonal of K (> 0)"),
         Port("kp", real(kp), "1/s", "diagonal of K_P (> 0)"),
         Port("ki", real(ki), "1/s^2", "diagonal of K_I (> 0)"),
         Port("gamma", real(sp.Matrix([gains.gamma])), "sqrt(rad/(N m s))", "L2 gain gamma (> 0)"),
         Port("z", state.z, "rad s", "integral of e per joint"),
         Port("e", state.e, "rad", "e = q_d - q"),
         Port("ed", state.ed, "rad/s", "e' = q_d' - q'")),
        (Port("tau", real(tau), "N m", "joint torques, unsaturated"),))


def state_struct(n=JOINTS, precision="double"):
    """The caller-owned controller state, declared once (header, manifest, ctypes mirror); its
    reals are ``float`` in single precision."""
    real = C_TYPE[precision]
    joints = Dim(f"{NAME.upper()}_JOINTS", n)
    return CStruct(f"{NAME}_state", (
        Field("k", real, (joints,), "diagonal of K, N m s/rad, > 0"),
        Field("kp", real, (joints,), "diagonal of K_P, 1/s, > 0"),
        Field("ki", real, (joints,), "diagonal of K_I, 1/s^2, > 0, kp^2 > 2 ki"),
        Field("gamma", real, (), "L2 gain, sqrt(rad/(N m s)), > 0"),
        Field("tau_max", real, (joints,), "torque limits, N m, > 0 (unused when saturate == 0)"),
        Field("saturate", "int", (), "1: clamp tau to +-tau_max with anti-windup; 0: no limits"),
        Field("z", real, (joints,), "integral of e, rad s"),
    ))


def controller_files(n=JOINTS, precision="double"):
    """``{"c/hinf_pid_controller.h": ..., "c/hinf_pid_controller.c": ...}`` from the templates."""
    prefix = NAME
    context = {"state": state_struct(n, precision), "bounds": GAIN_BOUNDS[precision],
        "prefix": prefix, "macro": prefix.upper(), "joints": n, "law_header": f"{NAME}.h",
        "header": f"{prefix}_controller.h", "guard": f"SYMREP_{prefix.upper()}_CONTROLLER_H",
        "torque": f"{NAME}_torque", "origin": ORIGIN, "version": __version__, "op_count": None,
        "status": {name: name for name in BY_NAME}, **precision_context(precision),
    }
    return {
        f"c/{prefix}_controller.h": render("c/hinf_pid.h.jinja", filename=f"{prefix}_controller.h",
                                           **context),
        f"c/{prefix}_controller.c": render("c/hinf_pid.c.jinja", filename=f"{prefix}_controller.c",
                                           **context),
    }


def controller_calls(n=JOINTS):
    """Argument-level description of init/reset/step for the manifest (see ``signature``)."""
    state = arg("state", "state", c_type=f"{NAME}_state")
    return [
        call(f"{NAME}_init", "init", state, arg("k", "in", size=n, example=[1.0] * n),
             arg("kp", "in", size=n, example=[2.0] * n), arg("ki", "in", size=n, example=[1.0] * n),
             arg("gamma", "in", by_value=True, example=[1.0]),
             arg("tau_max", "in", size=n, nullable=True, example=[50.0] * n)),
        call(f"{NAME}_reset", "reset", state),
        call(f"{NAME}_step", "step", state, arg("e", "in", size=n, example=[0.1] * n),
             arg("ed", "in", size=n, example=[-0.2] * n), arg("dt", "in", by_value=True, example=[1e-3]),
             arg("tau", "out", size=n)),
    ]


def build_unit(precision="double"):
    """The :class:`EmitUnit` ``hinf_pid`` (no model file: gains are run-time parameters), its law
    and controller in ``precision`` ("double" or "single")."""
    state = state_struct(precision=precision)
    return EmitUnit(
        name=NAME, model="hinf_pid", origin=ORIGIN,
        description="Inverse-optimal H-infinity PID (35) of Hong (2007); gains are arguments.",
        functions=[replace(torque_spec(), precision=precision)], parameters={"joints": JOINTS},
        extra_files=controller_files(precision=precision),
        extra_manifest={"controller": {
            "header": f"c/{NAME}_controller.h", "source": f"c/{NAME}_controller.c",
            "state_struct": state.name, "joints": JOINTS,
            "functions": [f"{NAME}_init", f"{NAME}_reset", f"{NAME}_step"],
            "state_layout": state.layout(), "structs": [state.manifest()],
            "sizes": {state.name: f"{state.name}_size"},
            "calls": controller_calls(), "precision": precision,
        }},
    )
