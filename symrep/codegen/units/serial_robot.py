"""Generated functions of any serial robot, per-robot code with its numbers folded in.

Every function is a straight-line program (:mod:`symrep.mechanics.straight_line`) built in the
robot's z-aligned link frames: inverse dynamics by the customised Newton-Euler, M(q) by composite
rigid bodies, g(q) and the bias C(q, v) v + g(q) by the same recursion with zero entries dropped,
the Christoffel C(q, v) matrix from forward-mode derivatives of the CRBA program, forward dynamics
by a generated LDL^T solve, the tip frame's placement and Jacobian, and d tau/dq, d tau/dv by
forward-mode differentiation of the Newton-Euler program. Emitted through the ordinary
FunctionSpec -> C / CasADi backends.
"""

import sympy as sp

from symrep.codegen.function_spec import DomainCondition, FunctionSpec, Port
from symrep.codegen.unit import EmitUnit
from symrep.codegen.units.serial_chain import origin_of
from symrep.mechanics.composite_rigid_body import mass_matrix_program
from symrep.mechanics.coriolis_christoffel import coriolis_matrix_program
from symrep.mechanics.frame_jacobian import frame_placement_and_jacobian
from symrep.mechanics.ldlt_solve import ldlt_solve
from symrep.mechanics.link_frames import JointTrig, robot_from_chain
from symrep.mechanics.newton_euler_custom import joint_drive_terms, rnea_program
from symrep.mechanics.rnea_derivatives import rnea_derivatives_program
from symrep.mechanics.straight_line import Program
from symrep.models import load_model


def _matrix(rows):
    return sp.Matrix(rows)


def _units(robot):
    """Per-joint units (rad or m) of positions, velocities, accelerations and forces."""
    prismatic = [link.prismatic for link in robot.links]
    if all(prismatic):
        return "m", "m/s", "m/s^2", "N"
    if not any(prismatic):
        return "rad", "rad/s", "rad/s^2", "N m"
    return "rad or m", "rad/s or m/s", "rad/s^2 or m/s^2", "N m or N"


def _spec(name, model, doc, inputs, outputs, program, conditions=()):
    values = [e for port in outputs for e in port.flat()] + [c.expr for c in conditions]
    return FunctionSpec(name, model, doc, tuple(inputs), tuple(outputs), tuple(conditions), cse="none",
                        definitions=tuple(program.needed(values)))


class RobotSymbols:
    """Input symbols of a robot's functions."""

    def __init__(self, n):
        self.q = list(sp.symbols(f"q1:{n + 1}", real=True))
        self.v = list(sp.symbols(f"v1:{n + 1}", real=True))
        self.a = list(sp.symbols(f"a1:{n + 1}", real=True))
        self.tau = list(sp.symbols(f"tau1:{n + 1}", real=True))


def inverse_dynamics(program, robot, s, trig):
    """tau = RNEA(q, v, a) + armature a + friction(v), program expressions."""
    tau = rnea_program(program, robot, s.q, s.v, s.a, trig=trig)
    return [program.let(t + d) for t, d in zip(tau, joint_drive_terms(robot, s.v, s.a))]


def serial_robot_functions(robot, prefix):
    """The :class:`FunctionSpec` list of a :class:`~symrep.mechanics.link_frames.Robot`."""
    n = robot.n
    s = RobotSymbols(n)
    qu, vu, au, fu = _units(robot)
    zero = [sp.Integer(0)] * n
    q_in = Port("q", _matrix(s.q), qu, "joint positions")
    v_in = Port("v", _matrix(s.v), vu, "joint velocities")
    a_in = Port("a", _matrix(s.a), au, "joint accelerations")
    specs = []

    def new():
        program = Program()
        return program, JointTrig(program, s.q)

    p, trig = new()
    tau = inverse_dynamics(p, robot, s, trig)
    specs.append(_spec(f"{prefix}_inverse_dynamics", prefix,
                       "tau = M(q) a + C(q, v) v + g(q) + armature a + tau_f(v) (customised Newton-Euler).",
                       (q_in, v_in, a_in), (Port("tau", _matrix(tau), fu, "joint forces"),), p))
    p, trig = new()
    M = mass_matrix_program(p, robot, s.q, trig)
    specs.append(_spec(f"{prefix}_mass_matrix", prefix,
                       "Joint-space inertia M(q), armature included (composite rigid bodies).", (q_in,),
                       (Port("M", _matrix(M), "kg m^2 (kg for prismatic rows)", "M(q), symmetric"),), p))
    p, trig = new()
    g = rnea_program(p, robot, s.q, zero, zero, trig=trig)
    specs.append(_spec(f"{prefix}_gravity", prefix, "Generalized gravity g(q) (Newton-Euler with v = a = 0).",
                       (q_in,), (Port("g", _matrix(g), fu, "gravity torque"),), p))
    p, trig = new()
    bias = rnea_program(p, robot, s.q, s.v, zero, trig=trig)
    specs.append(_spec(f"{prefix}_bias", prefix,
                       "Bias C(q, v) v + g(q) (Newton-Euler with a = 0; friction excluded).", (q_in, v_in),
                       (Port("b", _matrix(bias), fu, "C(q, v) v + g(q)"),), p))
    p, trig = new()
    C = coriolis_matrix_program(p, robot, s.q, s.v, trig)
    specs.append(_spec(f"{prefix}_coriolis_matrix", prefix,
                       "Coriolis matrix C(q, v) = (M' + d(M v)/dq - d(M v)/dq^T) / 2 (Christoffel symbols).",
                       (q_in, v_in), (Port("C", _matrix(C), "kg m^2/s", "C(q, v), torque C v"),), p))
    p, trig = new()
    friction = p.lets(joint_drive_terms(robot, s.v, zero))
    specs.append(_spec(f"{prefix}_friction", prefix,
                       "Joint friction fc+ [v > 0] - fc- [v < 0] + fv v.", (v_in,),
                       (Port("tau_f", _matrix(friction), fu, "friction"),), p))
    p, trig = new()
    M = mass_matrix_program(p, robot, s.q, trig)
    bias = rnea_program(p, robot, s.q, s.v, zero, trig=trig)
    friction = joint_drive_terms(robot, s.v, zero)
    rhs = p.lets([t - b - f for t, b, f in zip(s.tau, bias, friction)])
    acc, pivots = ldlt_solve(p, M, rhs)
    specs.append(_spec(f"{prefix}_forward_dynamics", prefix,
                       "a = M(q)^-1 (tau - C(q, v) v - g(q) - tau_f(v)), by a generated LDL^T solve.",
                       (q_in, v_in, Port("tau", _matrix(s.tau), fu, "applied joint forces")),
                       (Port("a", _matrix(acc), au, "joint accelerations"),), p,
                       tuple(DomainCondition(d, "SYMREP_ERR_SINGULAR", f"LDL^T pivot {k} of M(q) > 0", strict=True)
                             for k, d in enumerate(pivots))))
    p, trig = new()
    R, pos, J = frame_placement_and_jacobian(p, robot, s.q, trig)
    specs.append(_spec(f"{prefix}_tip_placement", prefix, "World placement of the tip frame.", (q_in,),
                       (Port("R", _matrix(R), "1", "rotation world <- tip"),
                        Port("p", _matrix(pos), "m", "tip origin in the world frame")), p))
    specs.append(_spec(f"{prefix}_tip_jacobian", prefix,
                       "Geometric Jacobian of the tip, LOCAL_WORLD_ALIGNED (rows: linear, angular).", (q_in,),
                       (Port("J", _matrix(J), "m or 1 per joint unit", "[v; w] = J v"),), p))
    p, trig = new()
    dq, dv = rnea_derivatives_program(p, robot, s, trig, inverse_dynamics)
    specs.append(_spec(f"{prefix}_inverse_dynamics_derivatives", prefix,
                       "d tau/dq and d tau/dv of the inverse dynamics (forward-mode differentiation).",
                       (q_in, v_in, a_in), (Port("dtau_dq", _matrix(dq), "force per joint unit", "d tau/dq"),
                                           Port("dtau_dv", _matrix(dv), "force per joint rate", "d tau/dv")), p))
    return specs


def build_unit(model_ref):
    """The :class:`EmitUnit` of a serial robot (a shipped name, a TOML or a URDF path)."""
    model = load_model(model_ref)
    robot = robot_from_chain(model)
    return EmitUnit(name=model.name, model=model.name, origin=origin_of(model), description=model.description,
                    functions=serial_robot_functions(robot, model.name), parameters={})


def describe(model_ref, numeric=False):
    """``symrep derive`` of a serial chain: the symbolic-parameter quantities
    (:func:`symrep.mechanics.serial_chain_dynamics.describe`) when that route handles the chain,
    else :func:`describe_robot` (numbers folded; ``numeric`` has no effect)."""
    from symrep.mechanics.serial_chain import symbolic_parameters_supported
    from symrep.mechanics.serial_chain_dynamics import describe as describe_symbolic

    model = load_model(model_ref)
    if symbolic_parameters_supported(model):
        return describe_symbolic(model_ref, numeric)
    return describe_robot(model)


def describe_robot(model):
    """What ``symrep derive`` prints for a robot: each function's operation split, the gravity
    program, and the numbers folded into the code."""
    from symrep.codegen.c_backend import lower

    robot = robot_from_chain(model)
    specs = serial_robot_functions(robot, model.name)
    rows = []
    for spec in specs:
        split = lower(spec).op_split
        label = sp.Symbol(spec.name[len(model.name) + 1:].replace("_", "-"))
        rows.append([label, split["mul"], split["add"], split["other"]])
    gravity = next(s for s in specs if s.name.endswith("_gravity"))
    program = [[symbol, expr] for symbol, expr in gravity.definitions]
    program += [[sp.Symbol(f"g{k + 1}"), e] for k, e in enumerate(gravity.outputs[0].flat())]
    parameters = {}
    for joint in model.joints:
        parameters[f"{joint.name}.mass"] = joint.link.mass
        parameters[f"{joint.name}.armature"] = joint.armature
    return ({"operations (function, mul, add, other)": sp.Matrix(rows),
             "g(q) as a straight-line program (name, value)": sp.Matrix(program)}, parameters)
