"""Emission unit of the fuzzy repetitive controller (Kim, Kim & Ahn): the reference (21) and the
computed-torque law (11), (15) as stateless functions, the repetitive controller with its fuzzy
tuner (``templates/c/repetitive_controller.*``) and the software-in-the-loop simulation loop
(``templates/c/repetitive_simulation.*``) that drives the generated SCARA plant with it.

C symbols: ``fuzzy_repetitive_reference``, ``fuzzy_repetitive_computed_torque`` (``c/fuzzy_repetitive.h``),
``fuzzy_repetitive_*`` (controller, and the const configurations ``fuzzy_repetitive_<gf>_<tuning>``
of Section IV; ``c/fuzzy_repetitive_controller.h``), ``fuzzy_repetitive_simulation_*``
(``c/fuzzy_repetitive_simulation.h``).

``--precision single`` (``build_unit(..., precision="single")``) emits the reference, the computed
torque and the controller in float; the simulation loop is then not emitted: it is the host's
software-in-the-loop harness, whose plant stands for the robot and stays double (the closed-loop
effect of the float controller is measured with the double loop,
:mod:`symrep.apps.fuzzy_repetitive.single_precision`).
"""

from dataclasses import replace

import sympy as sp

from symrep import __version__
from symrep.codegen.c_literal import c_number
from symrep.codegen.c_struct import CStruct, Dim, Field
from symrep.codegen.function_spec import C_TYPE, FunctionSpec, Port, precision_context
from symrep.codegen.templates import render
from symrep.codegen.unit import EmitUnit
from symrep.codegen.units.serial_chain import origin_of
from symrep.codegen.units.signature import arg, call
from symrep.control.computed_torque import computed_torque, reference
from symrep.control.fuzzy_tuner import FuzzyTuner
from symrep.apps.fuzzy_repetitive.design import KD, KP, PERIOD_S, controller_designs
from symrep.models import load_model

NAME = "fuzzy_repetitive"
# C prefixes of the controller and of the simulation loop, and their header files
RC, SIM = NAME, f"{NAME}_simulation"
RC_HEADER, SIM_HEADER = f"{NAME}_controller", SIM
LIMITS = {"max_period": 512, "max_nq": 4, "max_gf": 8, "max_points": 1001}
AXES = 2
# The period rings u_r, f and the G_f filter's f history are double in every precision: they
# accumulate u_r(k + N) = u_r(k) + k_r f over every period (7). Measured on the 25-period closed
# loop (fixed k_r, G_f (27)), max_k |e_float(k) - e_double(k)| with the rest of the controller in
# float: 1.7e-5 / 1.1e-4 rad (axis 1 / 2) with float rings, 2.4e-7 / 6.9e-6 rad with double rings
# (docs/cortex_m4.md); the cost is 4 KiB of RAM per axis and a few soft-double operations per sample.
ACCUMULATOR = "double"


def controller_structs(precision="double"):
    """The controller's configuration and per-axis state, declared once (header, manifest, ctypes);
    their reals are ``float`` in single precision except the accumulators (ACCUMULATOR)."""
    real = C_TYPE[precision]
    m = RC.upper()
    gf, nq = Dim(f"{m}_MAX_GF", LIMITS["max_gf"]), LIMITS["max_nq"]
    taps = Dim(f"2 * {m}_MAX_NQ + 1", 2 * nq + 1)
    ring = Dim(f"{m}_RING", LIMITS["max_period"] + nq + 1)
    config = CStruct(f"{RC}_config", (
        Field("gf_num", real, (gf,), "G_f numerator, ascending powers of z^-1"),
        Field("gf_num_len", "int", (), "1 .. MAX_GF"),
        Field("gf_den", real, (gf,), "G_f denominator, ascending powers of z^-1, gf_den[0] = 1"),
        Field("gf_den_len", "int", (), "1 .. MAX_GF"),
        Field("period", "int", (), "N, samples per period: N2 + nq <= N <= MAX_PERIOD"),
        Field("preview", "int", (), "N2, 0 .. MAX_PERIOD"),
        Field("nq", "int", (), "q-filter half length, 0 .. MAX_NQ"),
        Field("q", real, (taps,), "q_{-nq} .. q_{nq} (first 2 nq + 1 used)"),
        Field("kr", real, (), "initial gain k_r(0), kr_min <= kr <= kr_max"),
        Field("kr_min", real, (), "lower end of the clamp interval inside the admissible range, >= 0"),
        Field("kr_max", real, (), "upper end of the clamp interval, >= kr_min"),
        Field("tuning", "int", (), "0: fixed gain, 1: fuzzy tuner"),
        Field("e_sets", real, (6, 3), "E triangles"),
        Field("de_sets", real, (5, 3), "dE triangles"),
        Field("out_sets", real, (11, 3), "output triangles on the universe"),
        Field("rules", "int", (5, 6), "Table 1: output-set index per (dE row, E column)"),
        Field("universe_lo", real, (), "output universe, lo < hi"),
        Field("universe_hi", real, (), "output universe upper end"),
        Field("universe_points", "int", (), "2 .. MAX_POINTS samples for the centroid"),
        Field("base", real, (), "factor = base^u, > 1"),
        Field("e_ref", real, (), "normalisation of E (<= 0: see above)"),
        Field("de_ref", real, (), "normalisation of dE (<= 0: see above)"),
    ))
    state = CStruct(f"{RC}_state", (
        Field("cfg", config.name, (), "validated copy of the configuration"),
        Field("ur_ring", ACCUMULATOR, (ring,), "u_r history, slot k mod (N + nq + 1)"),
        Field("f_ring", ACCUMULATOR, (ring,), "f = G_f e history, same slots"),
        Field("e_past", real, (gf,), "e(k-1), e(k-2), ..."),
        Field("f_past", ACCUMULATOR, (gf,), "f(k-1), f(k-2), ..."),
        Field("length", "int", (), "N + nq + 1"),
        Field("pos", "int", (), "slot of the current sample"),
        Field("in_period", "int", (), "samples seen in the current period"),
        Field("periods", "long", (), "completed periods"),
        Field("kr", real, (), "gain in use"),
        Field("e_max", real, (), "max |e| this period"),
        Field("e_max_previous", real, (), "max |e| last period"),
        Field("e_first", real, (), "max |e| of the first period"),
    ))
    return config, state


def simulation_structs(state):
    """The simulation loop's configuration and the context of its controller adapter."""
    axes = Dim(f"{SIM.upper()}_AXES", AXES)
    config = CStruct(f"{SIM}_config", (
        Field("dt", "double", (), "controller sample period, s (> 0)"),
        Field("substeps", "int", (), "RK4 steps per sample (>= 1)"),
        Field("samples", "long", (), "controller samples to simulate, 1 .. LONG_MAX / 2 / substeps"),
        Field("mu_hat", "double", (4,), "inertia estimate of (11), kg m^2, row-major 2x2"),
        Field("q0", "double", (2,), "initial angles, rad"),
        Field("v0", "double", (2,), "initial velocities, rad/s"),
    ))
    context = CStruct(f"{SIM}_rc_context", (
        Field("axis", state.name, (axes,), "one controller state per axis, initialised by the caller"),
        Field("gain_log", "double *", (), "[2*samples] or NULL"),
        Field("count", "long", (axes,), "samples stepped per axis (set to 0 before a run)"),
    ))
    return config, context


def reference_function():
    """(21) on both axes: theta_d, theta_d', theta_d''."""
    t = sp.Symbol("t", real=True)
    omega = 2 * sp.pi / sp.nsimplify(PERIOD_S)   # the C backend prints pi as a C99 literal
    theta, velocity, acceleration = reference(t, 1, omega)
    duplicate = lambda e: sp.Matrix([e, e])   # noqa: E731
    return FunctionSpec(
        f"{NAME}_reference", NAME, "Reference (21): theta_d = 1 - cos(pi t / 2) on both axes.",
        (Port("t", sp.Matrix([t]), "s", "time"),),
        (Port("qd", duplicate(theta), "rad", "theta_d"),
         Port("vd", duplicate(velocity), "rad/s", "theta_d'"),
         Port("ad", duplicate(acceleration), "rad/s^2", "theta_d''")))


def computed_torque_function():
    """(11), (15) with V_hat = F_hat = 0 and the gains (22)."""
    vec = lambda name: sp.Matrix(sp.symbols(f"{name}1:3", real=True))   # noqa: E731
    q, v, qd, vd, ad, ur = (vec(n) for n in ("q", "v", "qd", "vd", "ad", "ur"))
    mu = sp.Matrix(2, 2, sp.symbols("mu1:5", real=True))
    gains_p, gains_d = [sp.Float(float(KP), 17)] * 2, [sp.Float(float(KD), 17)] * 2
    tau = computed_torque(q, v, qd, vd, ad, ur, mu, gains_p, gains_d)
    return FunctionSpec(
        f"{NAME}_computed_torque", NAME,
        "Computed torque (11), (15): tau = mu_hat (theta_d'' + Kp e + Kd e' + u_r), "
        "Kp = 324, Kd = 25.452 (22), V_hat = F_hat = 0.",
        (Port("q", q, "rad", "joint angles"), Port("v", v, "rad/s", "joint velocities"),
         Port("qd", qd, "rad", "theta_d"), Port("vd", vd, "rad/s", "theta_d'"),
         Port("ad", ad, "rad/s^2", "theta_d''"), Port("ur", ur, "rad/s^2", "repetitive input u_r"),
         Port("mu_hat", mu, "kg m^2", "inertia estimate mu_hat")),
        (Port("tau", tau, "N m", "joint torques"),))


def config_context(design, tuner, precision="double"):
    """Template data of one const controller configuration (numbers as C literals of ``precision``)."""
    tuner_data = tuner or FuzzyTuner()
    lo, hi, points = tuner_data.universe
    number = lambda x: c_number(x, precision)  # noqa: E731
    pad = lambda values, n: [number(x) for x in values] + [number(0.0)] * (n - len(values))  # noqa: E731
    nq = len(design.q) // 2
    return {
        "gf_num": pad(design.gf_num, LIMITS["max_gf"])[:max(len(design.gf_num), 1)],
        "gf_den": pad(design.gf_den, LIMITS["max_gf"])[:max(len(design.gf_den), 1)],
        "period": design.period, "preview": design.preview, "nq": nq,
        "q": [number(x) for x in design.q],
        "kr": number(design.kr), "kr_min": number(design.kr_min),
        "kr_max": number(design.kr_max), "tuning": 0 if tuner is None else 1,
        "e_sets": [[number(x) for x in t] for t in tuner_data.e_sets],
        "de_sets": [[number(x) for x in t] for t in tuner_data.de_sets],
        "out_sets": [[number(x) for x in t] for t in tuner_data.out_sets],
        "rules": tuner_data.rule_indices(),
        "universe_lo": number(lo), "universe_hi": number(hi), "universe_points": int(points),
        "base": number(tuner_data.base),
        "e_ref": number(tuner_data.e_ref or 0.0), "de_ref": number(tuner_data.de_ref or 0.0),
    }


def _designs(precision="double"):
    docs = {"exact": "G_f from the exact model (26)",
            "perturbed": "G_f with 10 % error (27), as printed (b0 = 0.6118)",
            "consistent": "G_f with 10 % error (27), b0 corrected to 0.6188"}
    designs = dict(controller_designs())
    for tuning in ("fixed", "fuzzy"):
        designs[("consistent", tuning)] = controller_designs("consistent")[("perturbed", tuning)]
    result = []
    for (gf, tuning), (design, tuner) in designs.items():
        context = config_context(design, tuner, precision)
        context["doc"] = (f"Section IV: {docs[gf]}, {tuning} k_r from {design.kr:g}, N = "
                          f"{design.period}, N2 = {design.preview}, k_r clamp [{design.kr_min:.6g}, "
                          f"{design.kr_max:.6g}]")
        result.append((f"{gf}_{tuning}", context))
    return result


def controller_files(origin, model, precision="double"):
    """The controller and (in double) simulation-loop files rendered from their templates."""
    common = {"origin": origin, "version": __version__, "op_count": None, **LIMITS}
    config, state = controller_structs(precision)
    sim_config, context = simulation_structs(state)
    rc = {"config": config, "state": state, "prefix": RC, "macro": RC.upper(), "guard": f"SYMREP_{RC_HEADER.upper()}_H",
          "header": f"{RC_HEADER}.h", "designs": _designs(precision), **common, **precision_context(precision),
          "acc": ACCUMULATOR}
    sim = {"config": sim_config, "context": context, "prefix": SIM, "macro": SIM.upper(),
           "guard": f"SYMREP_{SIM_HEADER.upper()}_H",
           "header": f"{SIM_HEADER}.h", "model": model.name, "model_header": f"{model.name}.h",
           "unit_header": f"{NAME}.h", "controller_header": f"{RC_HEADER}.h", "controller_prefix": RC,
           "forward": f"{model.name}_forward_dynamics", "torque": f"{NAME}_computed_torque",
           "reference": f"{NAME}_reference", **common}
    files = {
        f"c/{RC_HEADER}.h": render("c/repetitive_controller.h.jinja", filename=f"{RC_HEADER}.h", **rc),
        f"c/{RC_HEADER}.c": render("c/repetitive_controller.c.jinja", filename=f"{RC_HEADER}.c", **rc),
    }
    if precision != "double":
        return files
    return {
        **files,
        f"c/{SIM_HEADER}.h": render("c/repetitive_simulation.h.jinja", filename=f"{SIM_HEADER}.h", **sim),
        f"c/{SIM_HEADER}.c": render("c/repetitive_simulation.c.jinja", filename=f"{SIM_HEADER}.c", **sim),
    }


def controller_calls(example_config):
    """Argument-level description of the controller calls for the manifest (see ``signature``);
    ``example_config`` names a valid const configuration."""
    state = arg("s", "state", c_type=f"{RC}_state")
    return [
        call(f"{RC}_init", "init", state,
             arg("cfg", "config", c_type=f"{RC}_config", example=example_config)),
        call(f"{RC}_reset", "reset", state),
        call(f"{RC}_step", "step", state, arg("e", "in", by_value=True, example=[0.01]),
             arg("ur", "out")),
        call(f"{RC}_gain", "query", state, arg("kr", "out")),
    ]


def build_unit(model_ref, precision="double"):
    """The fuzzy repetitive unit, driving the serial-chain model ``model_ref`` (the SCARA), in
    ``precision`` ("double" or "single"; single has no simulation loop, see the module docstring)."""
    model = load_model(model_ref)
    config, state = controller_structs(precision)
    sim_config, context = simulation_structs(state)
    double = precision == "double"
    structs = [s.manifest() for s in ((config, state, sim_config, context) if double else (config, state))]
    sizes = {s.name: f"{s.name}_size" for s in ((config, state, context) if double else (config, state))}
    origin = f"fuzzy repetitive design (symrep/apps/fuzzy_repetitive/design.py) on {origin_of(model)}"
    configs = [f"{RC}_{name}" for name, _ in _designs()]
    simulation = {"simulation": {"header": f"c/{SIM_HEADER}.h", "source": f"c/{SIM_HEADER}.c",
                                 "functions": [f"{SIM}_run", f"{SIM}_rc_controller"],
                                 "plant": f"{model.name}_forward_dynamics"}} if double else {}
    return EmitUnit(
        name=NAME, model=NAME, origin=origin,
        description="Fuzzy repetitive control: reference (21) and computed torque (11), (15) for the SCARA",
        functions=[replace(f, precision=precision) for f in (reference_function(), computed_torque_function())],
        parameters={"Kp": float(KP), "Kd": float(KD), "period_s": PERIOD_S},
        extra_files=controller_files(origin, model, precision),
        extra_manifest={
            "controller": {"header": f"c/{RC_HEADER}.h", "source": f"c/{RC_HEADER}.c",
                           "state_struct": f"{RC}_state", "config_struct": f"{RC}_config",
                           "functions": [f"{RC}_init", f"{RC}_reset", f"{RC}_step", f"{RC}_gain"],
                           "configs": configs, "calls": controller_calls(configs[0]),
                           "state_layout": state.layout(), "structs": structs, "sizes": sizes,
                           "precision": precision, **LIMITS},
            **simulation,
        },
    )
