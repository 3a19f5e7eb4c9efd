"""Generated functions of a platform mechanism: closed-form IK with per-leg reachability checks,
the loop closure with A = df/dpose and B = df/dq, the inverse Jacobian (FunctionSpecs through the
core backends), and the damped-Newton forward kinematics and forward Jacobian rendered from
``templates/c/platform_solve.{c,h}.jinja`` (CasADi: the same Newton unrolled, see
:func:`forward_kinematics_casadi`); the dynamics in the pose coordinates, the actuator rates and
the actuator friction (straight-line programs of :mod:`symrep.mechanics.platform_dynamics`, their
own unit ``c/<name>_dynamics.{c,h}``), and the inverse and forward dynamics composed of those in
C (``templates/c/platform_dynamics_solve.{c,h}.jinja``: the generated calls, then an LDL^T in
loops) while their CasADi files keep the whole symbolic program (:func:`build_dynamics_unit`)."""

from functools import lru_cache

import casadi as ca
import sympy as sp

from symrep.codegen.casadi_backend import casadi_function, serialized
from symrep.codegen.emit import banner_context
from symrep.codegen.function_spec import DomainCondition, FunctionSpec, Port
from symrep.codegen.manifest import spec_entry
from symrep.codegen.templates import render
from symrep.codegen.unit import EmitUnit
from symrep.codegen.units.serial_chain import origin_of
from symrep.kinematics.platform_closure import symbolic_platform
from symrep.kinematics.platform_ik import ik
from symrep.mechanics.platform_dynamics import actuator_friction, derive_platform_dynamics
from symrep.models import load_model
from symrep.models.platform_mechanism import CONVENTIONS

NEWTON_ITERATIONS = 30       # cap; a warm start converges in 3-5
STEP_TOLERANCE = 1e-8        # m or rad: the step after which the error is ~K 1e-16 (quadratic)
RESIDUAL_TOLERANCE = 1e-12   # m^2, |f_i| at the returned pose
MAX_STEP = 0.25              # m or rad, damping bound of one Newton step
CHORD_TOLERANCE = 1e-13      # m or rad: estimated error theta / (1 - theta) |step| after a chord step
# Dynamics functions whose C is composed of the generated ones (templates/c/platform_dynamics_solve.c.jinja)
# rather than lowered from their own straight-line programs, which re-derive M_x, C_x, g_x and J_ik.
COMPOSED = ("inverse_dynamics", "forward_dynamics")


def pose_port(sim, example=None, ranges=None):
    names = ", ".join(str(s) for s in sim.pose)
    return Port("pose", sim.pose, "m, rad", f"free pose coordinates ({names})", example, ranges)


def actuator_port(model, sim, example=None):
    units = ", ".join(("rad" if leg.type == "RSS" else "m") for leg in model.legs)
    return Port("q", sim.q, "rad or m", f"actuators, crank angle (RSS) or length (UPS/SPS) per leg: ({units})",
                example)


@lru_cache(maxsize=None)
def platform_functions(model):
    """FunctionSpecs ``{name: spec}`` of the kinematics of ``model`` (numbers substituted)."""
    sim = symbolic_platform(model)
    p = model.name
    home, q_home = _home_example(model)
    pose_in = pose_port(sim, tuple(home), tuple(model.ranges))   # the declared [pose.range]
    q_in = actuator_port(model, sim, tuple(q_home))
    conditions = tuple(DomainCondition(expr, status, message, strict)
                       for leg in sim.legs for expr, status, strict, message in leg.conditions)
    specs = {}
    # CSE mode (FunctionSpec.cse): SymPy's "basic" pre-pass costs 4-10 s a function on RSS trees
    # for at most ~10 % fewer operations, and nothing on the IK; it is kept where it is cheap.
    heavy = any(leg.type == "RSS" for leg in model.legs)

    def add(name, doc, inputs, outputs, conds=()):
        cse = "dag" if heavy or name == "inverse_kinematics" else "full"
        specs[f"{p}_{name}"] = FunctionSpec(f"{p}_{name}", model.name, doc, inputs, outputs, conds, cse)

    add("inverse_kinematics",
        "Closed-form inverse kinematics per leg: UPS/SPS length |C_i - A_i|; RSS crank angle solving "
        "a cos theta + b sin theta = c on the model branch; reachability (stroke, a^2 + b^2 >= c^2) and "
        "leg singularities checked per leg first.",
        (pose_in,), (Port("q_out", sp.Matrix([leg.ik for leg in sim.legs]), "rad or m",
                          "actuator values, same order and units as the input q of the other functions"),),
        conditions)
    A, B = sim.A, sim.B
    add("loop_closure",
        "Loop closure f_i(pose, q_i) = 0 per leg (m^2), A = df/dpose, B = df/dq (diagonal): the FK solves "
        "f = 0 for the pose; det A = 0 is the parallel singularity, B_ii = 0 a leg singularity.",
        (pose_in, q_in),
        (Port("f", sim.closure, "m^2", "loop-closure residual per leg"),
         Port("A", A, "m^2 per pose unit", "df/dpose"), Port("B", B, "m^2 per actuator unit", "df/dq")))
    add("closure_residual",
        "Loop closure f_i(pose, q_i) (m^2) and the diagonal of B = df/dq only: the FK's final check "
        "(residual and, by the sign of B_ii, the branch of each RSS leg) without A.",
        (pose_in, q_in),
        (Port("f", sim.closure, "m^2", "loop-closure residual per leg"),
         Port("b", sp.Matrix([B[i, i] for i in range(len(sim.legs))]), "m^2 per actuator unit", "B_ii = df_i/dq_i")))
    n = len(sim.legs)
    J_ik = sp.Matrix(n, n, lambda i, j: -A[i, j] / B[i, i])
    measures = []
    for leg in sim.legs:
        if leg.type == "RSS":
            # |sin| of the angle between the crank tip's path and the rod: |B_ii| / (2 r s) at closure.
            measures.append(sp.Abs(B[leg.index - 1, leg.index - 1]) / (2 * leg.crank * leg.rod))
        else:
            measures.append(sp.Integer(1))   # a prismatic actuator moves along its leg: never singular
    add("inverse_jacobian",
        "Inverse Jacobian q' = J_ik pose' = -B^-1 A pose' (from A pose' + B q' = 0) and the per-leg "
        "singularity measures in [0, 1] (0: leg singularity).",
        (pose_in, q_in),
        (Port("J_ik", J_ik, "actuator unit per pose unit", "dq/dpose = -B^-1 A"),
         Port("leg_measure", sp.Matrix(measures), "1",
              "RSS: |B_ii| / (2 r s), |sin| of the crank-path/rod angle; UPS/SPS: 1")),
        tuple(DomainCondition(B[i, i] ** 2, "SYMREP_ERR_SINGULAR", f"B_{i + 1}{i + 1} != 0 (leg {i + 1} singular)",
                              True) for i in range(n)))
    return specs


def forward_kinematics_casadi(closure, model, name):
    """CasADi FK ``(q, guess) -> (pose, info)``: damped Newton with the C code's cap, unrolled.

    Unlike C it cannot return early: it runs all iterations (a converged Newton step is ~0). It
    takes full Newton steps only (C keeps A's factors while chord steps contract); both stop at the
    same root within the step tolerances.
    """
    n = len(model.legs)
    q, guess = ca.MX.sym("q", n), ca.MX.sym("guess", n)
    x, done = guess, ca.MX(0)
    for _ in range(NEWTON_ITERATIONS):
        f, A, _ = closure(x, q)
        dx = ca.solve(A, f)
        step = ca.mmax(ca.fabs(dx))
        scale = ca.if_else(step > MAX_STEP, MAX_STEP / step, 1.0)
        x = ca.if_else(done, x, x - scale * dx)
        done = ca.logic_or(done, step <= STEP_TOLERANCE)
    f, _, _ = closure(x, q)
    return ca.Function(name, [q, guess], [x, ca.mmax(ca.fabs(f))], ["q", "guess"], ["pose", "residual"])


def rootfinder_casadi(closure, model, name):
    """CasADi ``rootfinder`` (Newton) on the same closure: ``(q, guess) -> pose`` (the FK baseline)."""
    n = len(model.legs)
    pose, q = ca.SX.sym("pose", n), ca.SX.sym("q", n)
    residual = ca.Function("residual", [pose, q], [closure(pose, q)[0]])
    solver = ca.rootfinder(f"{name}_newton", "newton", residual,
                           {"abstol": 1e-13, "abstolStep": 1e-14, "max_iter": NEWTON_ITERATIONS,
                            "error_on_fail": False})
    q_mx, guess = ca.MX.sym("q", n), ca.MX.sym("guess", n)
    return ca.Function(name, [q_mx, guess], [solver(guess, q_mx)], ["q", "guess"], ["pose"])


def _ports(*names, size=None):
    return [{"name": name, "size": size} for name in names]


def _solve_context(model, sim):
    p = model.name
    limits = [(1, leg.stroke) if leg.type != "RSS" else (0, (0.0, 0.0)) for leg in model.legs]
    return {
        "model": model.name, "n": len(model.legs), "fk": f"{p}_forward_kinematics", "fj": f"{p}_forward_jacobian",
        "closure": f"{p}_loop_closure", "residual": f"{p}_closure_residual", "closure_header": f"{p}.h",
        "header": f"{p}_solve.h",
        # pointer arguments (NULL-checked: SYMREP_ERR_ARGUMENT) and the inputs checked finite
        "fk_ports": _ports("q", "guess", "pose", "info"), "fk_inputs": _ports("q", "guess", size=len(model.legs)),
        "fj_ports": _ports("pose", "q", "J_fk", "measure"), "fj_inputs": _ports("pose", "q", size=len(model.legs)),
        "guard": f"SYMREP_{p.upper()}_SOLVE_H", "iterations": NEWTON_ITERATIONS,
        "step_tol": repr(STEP_TOLERANCE), "residual_tol": repr(RESIDUAL_TOLERANCE), "max_step": repr(MAX_STEP),
        "chord_tol": repr(CHORD_TOLERANCE),
        "pose_names": ", ".join(str(s) for s in sim.pose), "convention": CONVENTIONS[model.convention],
        "actuator_names": ", ".join(f"{leg.name} ({'crank angle, rad' if leg.type == 'RSS' else 'length, m'})"
                                    for leg in model.legs),
        "branches": ", ".join(f"{leg.name} {leg.branch:+d}" for leg in model.legs if leg.type == "RSS") or "none",
        "branch_values": ", ".join(f"{float(getattr(leg, 'branch', 0)):.1f}" for leg in model.legs),
        "limited_values": ", ".join(str(flag) for flag, _ in limits),
        "low_values": ", ".join(repr(float(lim[0])) for _, lim in limits),
        "high_values": ", ".join(repr(float(lim[1])) for _, lim in limits),
    }


def _home_example(model):
    """(home pose, its actuator values): the valid example inputs the fuzz harness starts from."""
    pose = [float(model.home_of(c)) for c in model.free]
    return pose, [float(v) for v in ik(model, pose).values]


def solver_entries(model):
    """Manifest records of the template functions (same stateless ABI as the generated header);
    every input carries a valid ``example`` (the home pose and its IK)."""
    p, n = model.name, len(model.legs)
    home, q_home = _home_example(model)
    vec = lambda name, size, unit, what: {"name": name, "shape": [size, 1], "layout": f"vector[{size}]",  # noqa: E731
                                          "unit": unit, "description": what}
    return [
        {"name": f"{p}_forward_kinematics", "c_symbol": f"{p}_forward_kinematics", "header": f"c/{p}_solve.h",
         "casadi_file": f"casadi/{p}_forward_kinematics.casadi",
         "doc": f"damped Newton on the loop closure (chord steps while they contract), at most "
                f"{NEWTON_ITERATIONS} iterations, branch checked",
         "inputs": [{**vec("q", n, "rad or m", "actuators"), "example": q_home},
                    {**vec("guess", n, "m, rad", "starting pose"), "example": home}],
         "outputs": [vec("pose", n, "m, rad", "pose"), vec("info", 2, "1, m^2", "(iterations, max |f|)")]},
        {"name": f"{p}_forward_jacobian", "c_symbol": f"{p}_forward_jacobian", "header": f"c/{p}_solve.h",
         "doc": "J_fk = -A^-1 B and the Hadamard ratio of A",
         "inputs": [{**vec("pose", n, "m, rad", "pose"), "example": home,
                     "range": [[float(low), float(high)] for low, high in model.ranges]},
                    {**vec("q", n, "rad or m", "actuators"), "example": q_home}],
         "outputs": [{"name": "J_fk", "shape": [n, n], "layout": f"row-major {n}x{n}", "unit": "pose/actuator",
                      "description": "dpose/dq"}, vec("measure", 1, "1", "|det A| / prod |A_i.|")]},
    ]


def _dynamics_spec(name, model, doc, inputs, outputs, program, conditions):
    values = [e for port in outputs for e in port.flat()] + [c.expr for c in conditions]
    return FunctionSpec(name, model.name, doc, tuple(inputs), tuple(outputs), tuple(conditions), cse="none",
                        definitions=tuple(program.needed(values)))


def _pose_units(model):
    """Per free coordinate: (position, rate, acceleration, generalized force) units."""
    units = [("rad", "rad/s", "rad/s^2", "N m") if c in ("roll", "pitch", "yaw") else ("m", "m/s", "m/s^2", "N")
             for c in model.free]
    return [", ".join(u[k] for u in units) for k in range(4)]


@lru_cache(maxsize=None)
def platform_dynamics_functions(model):
    """FunctionSpecs ``{name: spec}`` of the dynamics of ``model`` (pose space and actuators):
    ``<p>_dynamics``, ``<p>_actuator_rates``, ``<p>_friction`` (emitted as they are) and
    ``<p>_inverse_dynamics``, ``<p>_forward_dynamics`` as whole programs (their CasADi files; their
    C is composed of the first three, see :func:`build_dynamics_unit`, with the same ports and
    conditions).

    Layouts: ``M``, ``C``, ``J_ik`` row-major n x n over the free pose coordinates (and the legs,
    rows of J_ik); ``g``, ``tau`` vectors. Units per pose coordinate: m or rad (position), N or
    N m (generalized force: g, M x'', C x'); actuator forces tau joint side (crank torque N m for
    RSS, leg force N for UPS/SPS; the motor side is N eta tau_m, :mod:`symrep.mechanics.transmission`).
    """
    dyn = derive_platform_dynamics(model)
    sim = symbolic_platform(model)
    program, n, p = dyn.program, dyn.n, model.name
    home, _ = _home_example(model)
    position, rate, acceleration, force = _pose_units(model)
    pose_in = pose_port(sim, tuple(home), tuple(model.ranges))
    rate_in = Port("pose_rate", sp.Matrix(dyn.pose_rate), rate, "pose rates x'", tuple([0.0] * n))
    acc = sp.Matrix(sp.symbols(f"pose_acc1:{n + 1}", real=True))
    tau = sp.Matrix(sp.symbols(f"tau1:{n + 1}", real=True))
    acc_in = Port("pose_acc", acc, acceleration, "pose accelerations x''", tuple([0.0] * n))
    tau_units = ", ".join("N m" if leg.type == "RSS" else "N" for leg in model.legs)
    tau_in = Port("tau", tau, "N m or N", f"actuator forces, joint side, per leg ({tau_units})", tuple([0.0] * n))
    conditions = tuple(DomainCondition(expr, status, message, strict)
                       for expr, status, strict, message in dyn.conditions)
    matrix = lambda rows: sp.Matrix(rows)  # noqa: E731
    M = Port("M", matrix(dyn.M), "kg, kg m, kg m^2 (pose units)", "M_x(x): sum W L^T L, symmetric >= 0")
    C = Port("C", matrix(dyn.C), "M_x units per s", "C_x(x, x'): sum W L^T L', M_x' - 2 C_x skew")
    g = Port("g", matrix(dyn.g), force, "g_x(x) = dV/dx")
    specs = {}
    specs[f"{p}_dynamics"] = _dynamics_spec(
        f"{p}_dynamics", model,
        "Pose-space dynamics M_x(x) x'' + C_x(x, x') x' + g_x(x) = J_ik^T (tau - tau_f): platform, legs and "
        "reflected rotors (docs/parallel_mechanisms.md, Dynamics); actuator values from the closed-form IK.",
        (pose_in, rate_in), (M, C, g), program, conditions)
    specs[f"{p}_actuator_rates"] = _dynamics_spec(
        f"{p}_actuator_rates", model,
        "Actuator rates q' = J_ik x', J_ik = -B^-1 A, and the acceleration bias J_ik' x' (q'' = J_ik x'' + J_ik' x').",
        (pose_in, rate_in),
        (Port("q_dot", matrix(dyn.qdot), "rad/s or m/s", "actuator rates"),
         Port("J_ik", matrix(dyn.J_ik), "actuator unit per pose unit", "dq/dpose"),
         Port("q_acc_bias", matrix(dyn.bias), "rad/s^2 or m/s^2", "J_ik' x'")),
        program, conditions)
    q_dot = sp.Matrix(sp.symbols(f"q_dot1:{n + 1}", real=True))
    specs[f"{p}_friction"] = FunctionSpec(
        f"{p}_friction", model.name,
        "Actuator friction tau_f = F_c sign(q') + F_v q' per leg, joint side (the tau_f(J_ik x') of the dynamics).",
        (Port("q_dot", q_dot, "rad/s or m/s", "actuator rates q'", tuple([0.0] * n)),),
        (Port("tau_f", actuator_friction(model, q_dot), "N m or N", "friction force per leg, joint side"),))
    # The inverse and forward dynamics as whole programs: the definition (the CasADi files, and the
    # reference of the composed C in the tests); the C calls the three functions above instead.
    tau_out, pivots = dyn.inverse_dynamics(list(acc))
    specs[f"{p}_inverse_dynamics"] = _dynamics_spec(
        f"{p}_inverse_dynamics", model,
        "Actuator forces tau = J_ik^-T (M_x x'' + C_x x' + g_x) + tau_f(J_ik x'); the solve is an "
        "LDL^T of J_ik J_ik^T ((J_ik J_ik^T) tau' = J_ik h), SYMREP_ERR_SINGULAR at a non-positive pivot.",
        (pose_in, rate_in, acc_in), (Port("tau", matrix(tau_out), "N m or N", "actuator forces, joint side"),),
        program, conditions + tuple(DomainCondition(d, "SYMREP_ERR_SINGULAR", f"LDL^T pivot {k} of J_ik J_ik^T > 0",
                                                    True) for k, d in enumerate(pivots)))
    acc_out, pivots = dyn.forward_dynamics(list(tau))
    specs[f"{p}_forward_dynamics"] = _dynamics_spec(
        f"{p}_forward_dynamics", model,
        "Pose accelerations x'' = M_x^-1 (J_ik^T (tau - tau_f(J_ik x')) - C_x x' - g_x) at a pose, by an "
        "LDL^T of M_x, SYMREP_ERR_SINGULAR at a non-positive pivot.",
        (pose_in, rate_in, tau_in), (Port("pose_acc", matrix(acc_out), acceleration, "pose accelerations x''"),),
        program, conditions + tuple(DomainCondition(d, "SYMREP_ERR_SINGULAR", f"LDL^T pivot {k} of M_x > 0", True)
                                    for k, d in enumerate(pivots)))
    return specs


def build_unit(model_ref):
    """The :class:`EmitUnit` of a platform mechanism: ``c/<name>.{c,h}`` (IK, closure, inverse
    Jacobian) plus ``c/<name>_solve.{c,h}`` (FK, forward Jacobian) and the CasADi FK."""
    model = load_model(model_ref)
    sim = symbolic_platform(model)
    specs = platform_functions(model)
    origin = origin_of(model)   # repository-relative: the banner must not depend on the checkout
    context = _solve_context(model, sim)
    closure = casadi_function(specs[f"{model.name}_loop_closure"])
    fk = forward_kinematics_casadi(closure, model, f"{model.name}_forward_kinematics")
    files = {f"casadi/{model.name}_forward_kinematics.casadi": serialized(fk),
             f"c/{model.name}_solve.h": render("c/platform_solve.h.jinja", **context,
                                               **banner_context(f"{model.name}_solve.h", origin)),
             f"c/{model.name}_solve.c": render("c/platform_solve.c.jinja", **context,
                                               **banner_context(f"{model.name}_solve.c", origin))}
    return EmitUnit(name=model.name, model=model.name, origin=origin, description=model.description,
                    functions=list(specs.values()), parameters={}, extra_files=files,
                    extra_manifest={"solvers": {"header": f"c/{model.name}_solve.h",
                                                "source": f"c/{model.name}_solve.c",
                                                "functions": solver_entries(model)}})


def build_dynamics_unit(model_ref):
    """The :class:`EmitUnit` ``c/<name>_dynamics.{c,h}``: pose-space dynamics, actuator rates and
    friction (straight-line programs, no further CSE), with the inverse and forward dynamics in
    ``c/<name>_dynamics_solve.{c,h}`` (declared through ``<name>_dynamics.h`` too).

    Their C is composed (``templates/c/platform_dynamics_solve.c.jinja``): it calls the three
    generated functions and solves with an LDL^T in loops, instead of a straight-line program that
    would derive M_x, C_x, g_x and J_ik once more in each (two thirds of the unit's C, and of its
    compile time, before). Their CasADi files are still the whole symbolic programs of
    :func:`platform_dynamics_functions` (one expression graph each), which the tests compare the
    composed C with."""
    model = load_model(model_ref)
    specs = platform_dynamics_functions(model)
    p, unit_name = model.name, f"{model.name}_dynamics"
    origin = origin_of(model)
    composed = {f"{p}_{short}": specs[f"{p}_{short}"] for short in COMPOSED}
    calls = [f"{p}_dynamics", f"{p}_actuator_rates", f"{p}_friction"]
    header, source = f"{unit_name}_solve.h", f"{unit_name}_solve.c"
    solved = {"inverse_dynamics": "J_ik J_ik^T", "forward_dynamics": "M_x"}
    functions = {short: {"name": f"{p}_{short}", "spec": specs[f"{p}_{short}"],
                         "operations": f"those of {', '.join(calls)} ({unit_name}.h), then products and an "
                                       f"LDL^T of {solved[short]} in loops"} for short in COMPOSED}
    context = {"model": p, "n": len(model.legs), "guard": f"SYMREP_{unit_name.upper()}_SOLVE_H",
               "header": header, "dynamics_header": f"{unit_name}.h", "dynamics": calls[0], "rates": calls[1],
               "friction": calls[2], "functions": list(functions.values()),
               "inverse": functions["inverse_dynamics"], "forward": functions["forward_dynamics"]}
    files = {f"c/{header}": render("c/platform_dynamics_solve.h.jinja", **context, **banner_context(header, origin)),
             f"c/{source}": render("c/platform_dynamics_solve.c.jinja", **context, **banner_context(source, origin))}
    files.update({f"casadi/{name}.casadi": serialized(casadi_function(spec)) for name, spec in composed.items()})
    entries = [{**spec_entry(spec, model.name, unit_name, f"c/{header}"), "calls": calls} for spec in composed.values()]
    return EmitUnit(name=unit_name, model=model.name, origin=origin,
                    description=f"{model.description}: dynamics in the pose coordinates and the actuators",
                    functions=[spec for name, spec in specs.items() if name not in composed], parameters={},
                    extra_files=files, includes=(header,),
                    extra_manifest={"composed": {"header": f"c/{header}", "source": f"c/{source}",
                                                 "functions": entries}})


def build_units(model_ref):
    """Both units of a platform mechanism (what ``symrep emit`` writes): :func:`build_unit` and
    :func:`build_dynamics_unit`."""
    return [build_unit(model_ref), build_dynamics_unit(model_ref)]
