"""The generated functions of the motion simulator (Hong (2007)): IK, loop closure, Jacobians, M, C,
g, friction and dynamics at a pose (stateless FunctionSpecs through the core backends), plus the
Newton forward kinematics and the forward dynamics ``(q, v, tau) -> a`` rendered from
``templates/c/motion_simulator_solve.{c,h}.jinja`` and, for CasADi, built on ``rootfinder``.
"""

from dataclasses import replace
from functools import lru_cache

import casadi as ca
import sympy as sp

from symrep.codegen.casadi_backend import casadi_function, serialized
from symrep.codegen.backend import banner_context
from symrep.codegen.function_spec import SUFFIX, DomainCondition, FunctionSpec, Port, precision_context
from symrep.codegen.selection import select
from symrep.codegen.templates import render
from symrep.codegen.unit import EmitUnit
from symrep.codegen.units.serial_chain import origin_of
from symrep.kinematics.loop_closure import crank_direction, symbolic_motion_simulator
from symrep.kinematics.motion_simulator_ik import motion_simulator_leg_ik
from symrep.mechanics.motion_simulator_dynamics import derive_motion_simulator_dynamics
from symrep.models import load_model

PREFIX = "motion_simulator"
# Functions of the reduced dynamics: large shared subexpressions, emitted as their own unit
# c/<prefix>_dynamics.{c,h} with DAG-linear CSE (FunctionSpec.cse = "dag").
SHARED = ("mass_matrix", "coriolis_matrix", "gravity", "dynamics", "inverse_dynamics",
          "forward_dynamics_at_pose")
NEWTON_ITERATIONS = 12
STEP_TOLERANCE = 1e-12       # rad, last Newton step
RESIDUAL_TOLERANCE = 1e-12   # m^2, |f_i| at the returned pose
# Single precision (float eps 1.2e-7): Newton's last step and residual settle at the rounding
# level of the pose (~1e-7 rad) and of n^2 ~ 0.04 m^2 (~1e-8 m^2); the tolerances leave a margin.
SINGLE_TOLERANCES = (1e-5, 1e-6)
# Functions of the iterative solvers and what each needs (selection keeps the dependencies).
DEPENDENCIES = {"forward_kinematics": ("loop_closure",),
                "forward_dynamics": ("forward_kinematics", "forward_dynamics_at_pose")}


def prefix_of(model):
    """C prefix of a model's functions: ``motion_simulator`` for the shipped model, else its name."""
    return PREFIX if model.name == "motion_simulator" else model.name


def _inverse_2x2(M):
    det = M[0, 0] * M[1, 1] - M[0, 1] * M[1, 0]
    return sp.Matrix([[M[1, 1], -M[0, 1]], [-M[1, 0], M[0, 0]]]), det


@lru_cache(maxsize=None)
def kinematics_functions(model):
    """FunctionSpecs of the kinematics (IK, loop closure, Jacobians), numbers substituted."""
    sim = symbolic_motion_simulator(model)
    num = sim.parameters.substitute
    p = prefix_of(model)
    pose_in = Port("pose", sim.pose, "rad", "platform pose (roll psi about x, pitch phi about y), eq. (1)")
    theta_in = Port("theta", sim.q, "rad", "motor angles (theta_11, theta_12)")
    specs = {}

    def add(name, doc, inputs, outputs, conditions=()):
        specs[f"{p}_{name}"] = FunctionSpec(f"{p}_{name}", model.name, doc, inputs, outputs, conditions)

    # Inverse kinematics (6), (8), (11) with each leg's existence conditions.
    legs = motion_simulator_leg_ik(model)
    conditions = tuple(DomainCondition(num(expr), status, f"leg {leg.index}: {message}", strict)
                       for leg in legs for expr, status, strict, message in leg.conditions)
    add("inverse_kinematics",
        "Inverse kinematics (6), (8), (11): joint angles of both legs for a pose; per-leg existence "
        "conditions |p_iy/n| <= 1, |delta| <= 1 and the leg singularities checked first.",
        (pose_in,),
        (Port("theta1", sp.Matrix([num(l.theta1) for l in legs]), "rad", "theta_1i, motor angles (11)"),
         Port("theta2", sp.Matrix([num(l.theta2) for l in legs]), "rad", "theta_2i (8)"),
         Port("theta3", sp.Matrix([num(l.theta3) for l in legs]), "rad", "theta_3i (6)")),
        conditions)
    # Loop closure f(x, q) = |C_i - B_i|^2 - n^2 (3)-(5) and its Jacobians (Newton's data).
    A, B = num(sim.A), num(sim.B)
    add("loop_closure",
        "Loop closure (3)-(5) as rod lengths f_i = |C_i - B_i|^2 - n^2 (m^2), A = df/dpose, "
        "B = df/dtheta (diagonal); the forward kinematics solves f = 0 for the pose.",
        (pose_in, theta_in),
        (Port("f", num(sim.closure), "m^2", "loop-closure residual per leg"),
         Port("A", A, "m^2/rad", "df/dpose"), Port("B", B, "m^2/rad", "df/dtheta")))
    # Jacobians between platform rates and motor rates: A x' + B theta' = 0.
    A_adj, det_A = _inverse_2x2(A)
    det_B = B[0, 0] * B[1, 1]
    J_fk = -(A_adj * B) / det_A
    J_ik = sp.Matrix([[-A[0, 0] / B[0, 0], -A[0, 1] / B[0, 0]], [-A[1, 0] / B[1, 1], -A[1, 1] / B[1, 1]]])
    rows = [sp.sqrt(A[k, 0] ** 2 + A[k, 1] ** 2) for k in range(2)]
    # Dimensionless distances to the singular sets, in [0, 1]: |sin| of the angle between the
    # rows of A (parallel singularity) and, per leg, |B_ii| / (2 m |C_i - B_i|) = |sin| of the
    # angle between the crank tip's path and the rod (leg singularity, det B = 0).
    rod_vectors = [num(leg.p - sim.m * crank_direction(leg.theta1)) for leg in sim.legs]   # C_i - B_i
    closure_rods = [sp.sqrt(r.dot(r)) for r in rod_vectors]
    distances = sp.Matrix([sp.Abs(det_A) / (rows[0] * rows[1])]
                          + [sp.Abs(B[k, k]) / (2 * num(sim.m) * closure_rods[k]) for k in range(2)])
    add("jacobians",
        "Velocity Jacobians from A x' + B theta' = 0: x' = J_fk theta', theta' = J_ik x'; "
        "determinants and dimensionless distances to the singular sets (det A = 0: parallel, "
        "det B = 0: leg singularity).",
        (pose_in, theta_in),
        (Port("J_fk", J_fk, "1", "dpose/dtheta = -A^-1 B"), Port("J_ik", J_ik, "1", "dtheta/dpose = -B^-1 A"),
         Port("det", sp.Matrix([det_A, det_B]), "m^4/rad^2", "(det A, det B)"),
         Port("distance", distances, "1",
              "(|sin| angle between the rows of A, leg 1 and leg 2 |sin| crank-path/rod angle)")),
        (DomainCondition(det_A**2, "SYMREP_ERR_SINGULAR", "det A != 0 (parallel singularity)", True),
         DomainCondition(det_B**2, "SYMREP_ERR_SINGULAR", "det B != 0 (leg singularity)", True)))
    return specs


@lru_cache(maxsize=None)
def motion_simulator_functions(model):
    """FunctionSpecs of a motion simulator model (kinematics and dynamics); dict name -> spec."""
    derived = derive_motion_simulator_dynamics(model)
    sim = derived.kinematics
    num = derived.parameters.substitute
    p = prefix_of(model)
    q_in = Port("q", sim.q, "rad", "motor angles q = (theta_11, theta_12)")
    pose_q = Port("pose", sim.pose, "rad",
                  "platform pose (psi, phi) of q: the forward kinematics of q (caller's duty)")
    v_in = Port("v", derived.dynamics.v, "rad/s", "motor velocities q'")
    specs = dict(kinematics_functions(model))
    A = num(sim.A)
    _, det_A = _inverse_2x2(A)

    def add(name, doc, inputs, outputs, conditions=()):
        # The reduced dynamics are small DAGs but huge trees: DAG-linear CSE (FunctionSpec.cse).
        cse = "dag" if name in SHARED else "full"
        specs[f"{p}_{name}"] = FunctionSpec(f"{p}_{name}", model.name, doc, inputs, outputs, conditions, cse)

    # Dynamics (21) in q at the pose x(q).
    dyn = derived.structured
    M, C, g = (derived.explicit(x, numeric=True) for x in (dyn.M, dyn.C, dyn.g))
    friction = num(derived.friction)
    regular = (DomainCondition(det_A**2, "SYMREP_ERR_SINGULAR",
                               "det A != 0 (parallel singularity: x(q) not differentiable)", True),)
    M_out = Port("M", M, "kg m^2", "inertia matrix M(q) in the motor angles, symmetric")
    C_out = Port("C", C, "kg m^2/s", "Coriolis matrix C(q, v) (Christoffel): M' - 2C skew")
    g_out = Port("g", g, "N m", "gravity torque g(q)")
    add("mass_matrix", "Inertia matrix M(q) of (21) (platform + payload, rods, cranks, rotors).",
        (q_in, pose_q), (M_out,), regular)
    add("coriolis_matrix", "Coriolis matrix C(q, v) of (21): M' - 2C skew, C v equal to the Christoffel C v.",
        (q_in, pose_q, v_in), (C_out,), regular)
    add("gravity", "Gravity torque g(q) of (21).", (q_in, pose_q), (g_out,), regular)
    add("friction", "Motor friction d = Fc sign(v) + Fv v (Coulomb + viscous, section 5).",
        (v_in,), (Port("tau_f", friction, "N m", "friction torque"),))
    add("dynamics", "M(q), C(q, v), g(q) of (21) in one call (shared subexpressions).",
        (q_in, pose_q, v_in), (M_out, C_out, g_out), regular)
    a = sp.Matrix(sp.symbols("a1 a2", real=True))
    tau = sp.Matrix(sp.symbols("tau1 tau2", real=True))
    add("inverse_dynamics", "tau = M(q) a + C(q, v) v + g(q) + tau_f(v), eq. (21) with d = friction.",
        (q_in, pose_q, v_in, Port("a", a, "rad/s^2", "motor accelerations")),
        (Port("tau", M * a + C * dyn.v + g + friction, "N m", "motor torques"),), regular)
    M_adj, det_M = _inverse_2x2(M)
    add("forward_dynamics_at_pose",
        "a = M(q)^-1 (tau - C(q, v) v - g(q) - tau_f(v)) at a given pose x(q), eq. (21).",
        (q_in, pose_q, v_in, Port("tau", tau, "N m", "motor torques")),
        (Port("a", M_adj * (tau - C * dyn.v - g - friction) / det_M, "rad/s^2", "motor accelerations"),),
        regular + (DomainCondition(det_M, "SYMREP_ERR_SINGULAR", "det M(q) > 0", True),))
    return specs


def forward_kinematics_casadi(closure, name):
    """CasADi forward kinematics ``(theta, guess) -> pose``: rootfinder (Newton) on f(pose, theta)."""
    pose, theta = ca.SX.sym("pose", 2), ca.SX.sym("theta", 2)
    residual = ca.Function("residual", [pose, theta], [closure(pose, theta)[0]])
    solver = ca.rootfinder(f"{name}_newton", "newton", residual,
                           {"abstol": 1e-15, "abstolStep": 1e-15,
                            "max_iter": 50, "error_on_fail": False})
    theta_mx, guess = ca.MX.sym("theta", 2), ca.MX.sym("guess", 2)
    return ca.Function(name, [theta_mx, guess], [solver(guess, theta_mx)], ["theta", "guess"], ["pose"])


def forward_dynamics_casadi(fk, at_pose, name):
    """CasADi forward dynamics ``(q, v, tau) -> a`` with the pose from ``fk`` started at (0, 0)."""
    q, v, tau = ca.MX.sym("q", 2), ca.MX.sym("v", 2), ca.MX.sym("tau", 2)
    pose = fk(q, ca.DM.zeros(2))
    return ca.Function(name, [q, v, tau], [at_pose(q, pose, v, tau)], ["q", "v", "tau"], ["a"])


def solver_entries(p, precision="double", names=("forward_kinematics", "forward_dynamics")):
    """Manifest records of the iterative functions (ABI as in the generated header)."""
    vec = lambda name, unit, what: {"name": name, "shape": [2, 1], "layout": "vector[2]",  # noqa: E731
                                    "unit": unit, "description": what}
    entries = [
        {"name": f"{p}_forward_kinematics", "c_symbol": f"{p}_forward_kinematics",
         "header": f"c/{p}_solve.h", "casadi_file": f"casadi/{p}_forward_kinematics.casadi",
         "doc": f"Newton on the loop closure (3)-(5), {NEWTON_ITERATIONS} iterations, branch checked",
         "inputs": [vec("theta", "rad", "motor angles"), vec("guess", "rad", "starting pose")],
         "outputs": [vec("pose", "rad", "(psi, phi)")]},
        {"name": f"{p}_forward_dynamics", "c_symbol": f"{p}_forward_dynamics",
         "header": f"c/{p}_solve.h", "casadi_file": f"casadi/{p}_forward_dynamics.casadi",
         "doc": "a = M^-1 (tau - C v - g - tau_f) of (21), pose from the forward kinematics at (0, 0)",
         "inputs": [vec("q", "rad", "motor angles"), vec("v", "rad/s", "motor velocities"),
                    vec("tau", "N m", "motor torques")],
         "outputs": [vec("a", "rad/s^2", "motor accelerations")]},
    ]
    return [dict(e, precision=precision) for e in entries if e["name"][len(p) + 1:] in names]


def build_unit(model_ref, precision="double", functions=None):
    """The motion simulator's two :class:`EmitUnit` objects: kinematics (``c/<p>.{c,h}``, with the
    iterative solvers ``c/<p>_solve.{c,h}`` rendered from their own templates) and the reduced
    dynamics (``c/<p>_dynamics.{c,h}``, lowered with DAG-linear CSE, see ``FunctionSpec.cse``).

    ``precision`` ("double" or "single") types every function; ``functions`` (short names such as
    ``inverse_kinematics``, or None for all) selects what is emitted, with its dependencies."""
    model = load_model(model_ref)
    derived = derive_motion_simulator_dynamics(model)
    p = prefix_of(model)
    all_specs = motion_simulator_functions(model)
    solvers = tuple(DEPENDENCIES)
    keep = select(p, [name[len(p) + 1:] for name in all_specs] + list(solvers), DEPENDENCIES, functions)
    specs = {name: replace(s, precision=precision) for name, s in all_specs.items()
             if name[len(p) + 1:] in keep}
    solvers = tuple(name for name in solvers if name in keep)
    origin = origin_of(model)
    shared_names = {f"{p}_{name}" for name in SHARED}
    core = [s for name, s in specs.items() if name not in shared_names]
    shared = [s for name, s in specs.items() if name in shared_names]
    parameters = derived.parameters.as_dict()
    dynamics = EmitUnit(name=f"{p}_dynamics", model=model.name, origin=origin,
                        description=f"{model.description}: dynamics (21) in the motor angles",
                        functions=shared, parameters=parameters)
    units = [u for u in (_kinematics_unit(model, p, origin, core, parameters, precision, solvers, specs),
                         dynamics) if u.functions]
    return units


def _kinematics_unit(model, p, origin, core, parameters, precision, solvers, specs):
    """The kinematics unit with the iterative solvers' C and CasADi files (those selected)."""
    files = {}
    if solvers:
        casadi = {s.name: casadi_function(s) for s in specs.values()}
        fk = forward_kinematics_casadi(casadi[f"{p}_loop_closure"], f"{p}_forward_kinematics")
        files[f"casadi/{p}_forward_kinematics.casadi"] = serialized(fk)
        if "forward_dynamics" in solvers:
            fd = forward_dynamics_casadi(fk, casadi[f"{p}_forward_dynamics_at_pose"], f"{p}_forward_dynamics")
            files[f"casadi/{p}_forward_dynamics.casadi"] = serialized(fd)
        files.update(_solve_files(model, p, origin, precision, solvers))
    return EmitUnit(
        name=p, model=model.name, origin=origin, description=model.description, functions=core,
        parameters=parameters, extra_files=files,
        extra_manifest={"solvers": {"header": f"c/{p}_solve.h", "source": f"c/{p}_solve.c",
                                    "functions": solver_entries(p, precision, solvers)}}
        if solvers else {})


def _solve_files(model, p, origin, precision, solvers):
    """c/<p>_solve.{h,c} from their templates."""
    single = precision == "single"
    step_tol, residual_tol = SINGLE_TOLERANCES if single else (STEP_TOLERANCE, RESIDUAL_TOLERANCE)
    suffix = SUFFIX[precision]
    solve = {"fk": f"{p}_forward_kinematics", "fd": f"{p}_forward_dynamics",
             "fd_at_pose": f"{p}_forward_dynamics_at_pose", "closure": f"{p}_loop_closure",
             "closure_header": f"{p}.h", "dynamics_header": f"{p}_dynamics.h", "header": f"{p}_solve.h",
             "guard": f"SYMREP_{p.upper()}_SOLVE_H", "iterations": NEWTON_ITERATIONS,
             "step_tol": repr(step_tol) + suffix, "residual_tol": repr(residual_tol) + suffix,
             "branches": ", ".join(f"leg {i} {leg.branch:+d}" for i, leg in enumerate(model.legs, 1)),
             "branch_values": ", ".join(f"{float(leg.branch):.1f}{suffix}" for leg in model.legs),
             "solvers": solvers, **precision_context(precision)}
    files = {}
    files[f"c/{p}_solve.h"] = render("c/motion_simulator_solve.h.jinja", **solve,
                                     **banner_context(f"{p}_solve.h", origin))
    files[f"c/{p}_solve.c"] = render("c/motion_simulator_solve.c.jinja", **solve,
                                     **banner_context(f"{p}_solve.c", origin))
    return files
