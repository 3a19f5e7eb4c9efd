"""The generated functions of a serial-chain model: M, C, g, friction, inverse and forward dynamics."""

from dataclasses import replace
from pathlib import Path

import sympy as sp

from symrep.codegen.function_spec import DomainCondition, FunctionSpec, Port
from symrep.codegen.selection import select
from symrep.codegen.unit import EmitUnit
from symrep.errors import SymrepError
from symrep.mechanics.serial_chain import symbolic_parameters_supported
from symrep.mechanics.serial_chain_dynamics import derive_serial_chain_dynamics
from symrep.models import load_model

_REPO = Path(__file__).resolve().parents[3]
# Forward dynamics inverts M symbolically (adjugate / det); beyond this size that is the wrong
# method (expression swell) and a numeric factorisation belongs in the caller.
FORWARD_DYNAMICS_MAX_DOF = 3


def origin_of(model):
    """Banner text naming the model and its file relative to the source tree when inside it."""
    path = Path(model.path).resolve()
    shown = path.relative_to(_REPO).as_posix() if path.is_relative_to(_REPO) else path.name
    return f"model '{model.name}' ({shown})"


def serial_chain_functions(derived, model_name):
    """FunctionSpecs of a derived serial chain, with parameters substituted by their values."""
    chain, dyn, params = derived.chain, derived.dynamics, derived.parameters
    n = chain.q.shape[0]
    num = params.substitute
    M, C, g, friction = (num(x) for x in (dyn.M, dyn.C, dyn.g, derived.friction))
    a = sp.Matrix(sp.symbols(f"a1:{n + 1}", real=True))
    tau = sp.Matrix(sp.symbols(f"tau1:{n + 1}", real=True))
    q_in = Port("q", chain.q, "rad", "joint angles")
    v_in = Port("v", chain.v, "rad/s", "joint velocities")
    M_out = Port("M", M, "kg m^2", "joint-space inertia matrix M(q), symmetric")
    C_out = Port("C", C, "kg m^2/s", "Coriolis/centrifugal matrix C(q, v) (Christoffel), torque C v")
    g_out = Port("g", g, "N m", "generalized gravity torque g(q)")
    p = model_name
    specs = [
        FunctionSpec(f"{p}_mass_matrix", p, "Joint-space inertia matrix M(q) (Kim, Kim & Ahn eq. (10): mu).",
                     (q_in,), (M_out,)),
        FunctionSpec(f"{p}_coriolis_matrix", p,
                     "Coriolis matrix C(q, v) from Christoffel symbols; V(q, v) = C v (eq. (10)).",
                     (q_in, v_in), (C_out,)),
        FunctionSpec(f"{p}_gravity", p, "Generalized gravity g(q) = dV/dq.", (q_in,), (g_out,)),
        FunctionSpec(f"{p}_friction", p, "Joint friction tau_f = F_c sign(v) + F_v v (eq. (10): F).",
                     (v_in,), (Port("tau_f", friction, "N m", "friction torque"),)),
        FunctionSpec(f"{p}_dynamics", p, "M(q), C(q, v) and g(q) in one call (shared subexpressions).",
                     (q_in, v_in), (M_out, C_out, g_out)),
        FunctionSpec(f"{p}_inverse_dynamics", p,
                     "tau = M(q) a + C(q, v) v + g(q) + tau_f(v).",
                     (q_in, v_in, Port("a", a, "rad/s^2", "joint accelerations")),
                     (Port("tau", M * a + C * chain.v + g + friction, "N m", "joint torques"),)),
    ]
    if n <= FORWARD_DYNAMICS_MAX_DOF:
        det = sp.factor(M.det(method="berkowitz"))
        rhs = tau - C * chain.v - g - friction
        acceleration = (M.adjugate() * rhs) / det
        specs.append(FunctionSpec(
            f"{p}_forward_dynamics", p,
            "a = M(q)^-1 (tau - C(q, v) v - g(q) - tau_f(v)), for simulation.",
            (q_in, v_in, Port("tau", tau, "N m", "applied joint torques")),
            (Port("a", acceleration, "rad/s^2", "joint accelerations"),),
            (DomainCondition(det, "SYMREP_ERR_SINGULAR", "det M(q) > 0", strict=True),)))
    return specs


def build_unit(model_ref, precision="double", functions=None):
    """The :class:`EmitUnit` of a serial-chain model, every function in ``precision``; ``functions``
    (short names such as ``dynamics``, or None for all) selects what is emitted. Symbolic
    parameters when the Lagrangian route handles the chain
    (:func:`~symrep.mechanics.serial_chain.symbolic_parameters_supported`), else the serial-robot
    unit (numbers folded, :mod:`symrep.codegen.units.serial_robot`; double, all functions)."""
    model = load_model(model_ref)
    if not symbolic_parameters_supported(model):
        from symrep.codegen.units import serial_robot

        if precision != "double" or functions is not None:
            raise SymrepError(f"{model.name}: a serial robot (numbers folded) is emitted in double "
                              "precision with all its functions; --precision and --functions "
                              "apply to symbolic-parameter chains")
        return serial_robot.build_unit(model_ref)
    derived = derive_serial_chain_dynamics(model)
    specs = serial_chain_functions(derived, model.name)
    short = [s.name[len(model.name) + 1:] for s in specs]
    keep = select(model.name, short, {}, functions)
    return EmitUnit(
        name=model.name, model=model.name, origin=origin_of(model), description=model.description,
        functions=[replace(s, precision=precision) for s, name in zip(specs, short) if name in keep],
        parameters=derived.parameters.as_dict(),
    )
