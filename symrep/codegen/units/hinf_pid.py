"""Emission unit of seed 001's PID (35): the stateless law and a stateful controller.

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
from symrep.codegen.function_spec import C_TYPE, FINITE_CHECK, SUFFIX, FunctionSpec, Port
from symrep.codegen.status import BY_NAME
from symrep.codegen.templates import render
from symrep.codegen.unit import EmitUnit
from symrep.control.hinf_pid import symbolic as hs

NAME = "hinf_pid"
JOINTS = 2          # the motion simulator's actuated joints theta_11, theta_12
ORIGIN = "seed 001 eq. (27), (35) (symrep/control/hinf_pid/symbolic.py)"
SUPPORTS_SINGLE = True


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
        f"{NAME}_torque", "seed001",
        "PID torque (35) tau = (K + I/gamma^2)(e' + K_P e + K_I int e), derived from (27).",
        (Port("k", real(k), "N m s/rad", "diagonal of K (> 0)"),
         Port("kp", real(kp), "1/s", "diagonal of K_P (> 0)"),
         Port("ki", real(ki), "1/s^2", "diagonal of K_I (> 0)"),
         Port("gamma", real(sp.Matrix([gains.gamma])), "sqrt(rad/(N m s))", "L2 gain gamma (> 0)"),
         Port("z", state.z, "rad s", "integral of e per joint"),
         Port("e", state.e, "rad", "e = q_d - q"),
         Port("ed", state.ed, "rad/s", "e' = q_d' - q'")),
        (Port("tau", real(tau), "N m", "joint torques, unsaturated"),))


def controller_files(n=JOINTS, precision="double"):
    """``{"c/hinf_pid_controller.h": ..., "c/hinf_pid_controller.c": ...}`` from the templates."""
    prefix = NAME
    context = {
        "prefix": prefix, "macro": prefix.upper(), "joints": n, "law_header": f"{NAME}.h",
        "header": f"{prefix}_controller.h", "guard": f"SYMREP_{prefix.upper()}_CONTROLLER_H",
        "torque": f"{NAME}_torque", "origin": ORIGIN, "version": __version__, "op_count": None,
        "status": {name: name for name in BY_NAME},
        "real": C_TYPE[precision], "mf": SUFFIX[precision], "finite": FINITE_CHECK[precision],
    }
    return {
        f"c/{prefix}_controller.h": render("c/hinf_pid.h.jinja", filename=f"{prefix}_controller.h",
                                           **context),
        f"c/{prefix}_controller.c": render("c/hinf_pid.c.jinja", filename=f"{prefix}_controller.c",
                                           **context),
    }


STATE_LAYOUT = ["double k[JOINTS]", "double kp[JOINTS]", "double ki[JOINTS]", "double gamma",
                "double tau_max[JOINTS]", "int saturate", "double z[JOINTS]"]


def build_unit(precision="double"):
    """The :class:`EmitUnit` ``hinf_pid`` (no model file: gains are run-time parameters), its law
    and controller in ``precision`` ("double" or "single")."""
    real = C_TYPE[precision]
    return EmitUnit(
        name=NAME, model="seed001", origin=ORIGIN,
        description="Inverse-optimal H-infinity PID (35) of seed 001; gains are arguments.",
        functions=[replace(torque_spec(), precision=precision)], parameters={"joints": JOINTS},
        extra_files=controller_files(precision=precision),
        extra_manifest={"controller": {
            "header": f"c/{NAME}_controller.h", "source": f"c/{NAME}_controller.c",
            "state_struct": f"{NAME}_state", "joints": JOINTS,
            "functions": [f"{NAME}_init", f"{NAME}_reset", f"{NAME}_step"],
            "state_layout": [entry.replace("JOINTS", str(JOINTS)).replace("double", real)
                             for entry in STATE_LAYOUT],
            "precision": precision,
        }},
    )
