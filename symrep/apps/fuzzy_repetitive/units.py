"""Emission unit of the fuzzy repetitive controller (Kim, Kim & Ahn): the reference (21) and the
computed-torque law (11), (15) as stateless functions, the repetitive controller with its fuzzy tuner (``templates/c/repetitive_controller.*``)
and the software-in-the-loop simulation loop (``templates/c/repetitive_simulation.*``) that drives
the generated SCARA plant with it.

C symbols: ``fuzzy_repetitive_reference``, ``fuzzy_repetitive_computed_torque`` (``c/fuzzy_repetitive.h``),
``fuzzy_repetitive_*`` (controller, and the const configurations ``fuzzy_repetitive_<gf>_<tuning>``
of Section IV; ``c/fuzzy_repetitive_controller.h``), ``fuzzy_repetitive_simulation_*``
(``c/fuzzy_repetitive_simulation.h``).
"""

import sympy as sp
from sympy.printing.c import C99CodePrinter

from symrep import __version__
from symrep.codegen.function_spec import FunctionSpec, Port
from symrep.codegen.templates import render
from symrep.codegen.unit import EmitUnit
from symrep.codegen.units.serial_chain import origin_of
from symrep.control.computed_torque import computed_torque, reference
from symrep.control.fuzzy_tuner import FuzzyTuner
from symrep.apps.fuzzy_repetitive.design import KD, KP, PERIOD_S, controller_designs
from symrep.models import load_model

NAME = "fuzzy_repetitive"
# C prefixes of the controller and of the simulation loop, and their header files
RC, SIM = NAME, f"{NAME}_simulation"
RC_HEADER, SIM_HEADER = f"{NAME}_controller", SIM
LIMITS = {"max_period": 512, "max_nq": 4, "max_gf": 8, "max_points": 1001}
_printer = C99CodePrinter()


def c_number(value):
    """A double as a C99 literal with 17 significant digits (round-trips exactly)."""
    return _printer.doprint(sp.Float(float(value), 17))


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


def config_context(design, tuner):
    """Template data of one const controller configuration (numbers as C literals)."""
    tuner_data = tuner or FuzzyTuner()
    lo, hi, points = tuner_data.universe
    pad = lambda values, n: [c_number(x) for x in values] + ["0.0"] * (n - len(values))  # noqa: E731
    nq = len(design.q) // 2
    return {
        "gf_num": pad(design.gf_num, LIMITS["max_gf"])[:max(len(design.gf_num), 1)],
        "gf_den": pad(design.gf_den, LIMITS["max_gf"])[:max(len(design.gf_den), 1)],
        "period": design.period, "preview": design.preview, "nq": nq,
        "q": [c_number(x) for x in design.q],
        "kr": c_number(design.kr), "kr_min": c_number(design.kr_min),
        "kr_max": c_number(design.kr_max), "tuning": 0 if tuner is None else 1,
        "e_sets": [[c_number(x) for x in t] for t in tuner_data.e_sets],
        "de_sets": [[c_number(x) for x in t] for t in tuner_data.de_sets],
        "out_sets": [[c_number(x) for x in t] for t in tuner_data.out_sets],
        "rules": tuner_data.rule_indices(),
        "universe_lo": c_number(lo), "universe_hi": c_number(hi), "universe_points": int(points),
        "base": c_number(tuner_data.base),
        "e_ref": c_number(tuner_data.e_ref or 0.0), "de_ref": c_number(tuner_data.de_ref or 0.0),
    }


def _designs():
    docs = {"exact": "G_f from the exact model (26)",
            "perturbed": "G_f with 10 % error (27), as printed (b0 = 0.6118)",
            "consistent": "G_f with 10 % error (27), b0 corrected to 0.6188"}
    designs = dict(controller_designs())
    for tuning in ("fixed", "fuzzy"):
        designs[("consistent", tuning)] = controller_designs("consistent")[("perturbed", tuning)]
    result = []
    for (gf, tuning), (design, tuner) in designs.items():
        context = config_context(design, tuner)
        context["doc"] = (f"Section IV: {docs[gf]}, {tuning} k_r from {design.kr:g}, N = "
                          f"{design.period}, N2 = {design.preview}, k_r clamp [{design.kr_min:.6g}, "
                          f"{design.kr_max:.6g}]")
        result.append((f"{gf}_{tuning}", context))
    return result


def controller_files(origin, model):
    """The controller and simulation-loop files rendered from their templates."""
    common = {"origin": origin, "version": __version__, "op_count": None, **LIMITS}
    rc = {"prefix": RC, "macro": RC.upper(), "guard": f"SYMREP_{RC_HEADER.upper()}_H",
          "header": f"{RC_HEADER}.h", "designs": _designs(), **common}
    sim = {"prefix": SIM, "macro": SIM.upper(), "guard": f"SYMREP_{SIM_HEADER.upper()}_H",
           "header": f"{SIM_HEADER}.h", "model": model.name, "model_header": f"{model.name}.h",
           "unit_header": f"{NAME}.h", "controller_header": f"{RC_HEADER}.h", "controller_prefix": RC,
           "forward": f"{model.name}_forward_dynamics", "torque": f"{NAME}_computed_torque",
           "reference": f"{NAME}_reference", **common}
    return {
        f"c/{RC_HEADER}.h": render("c/repetitive_controller.h.jinja", filename=f"{RC_HEADER}.h", **rc),
        f"c/{RC_HEADER}.c": render("c/repetitive_controller.c.jinja", filename=f"{RC_HEADER}.c", **rc),
        f"c/{SIM_HEADER}.h": render("c/repetitive_simulation.h.jinja", filename=f"{SIM_HEADER}.h", **sim),
        f"c/{SIM_HEADER}.c": render("c/repetitive_simulation.c.jinja", filename=f"{SIM_HEADER}.c", **sim),
    }


def build_unit(model_ref):
    """The fuzzy repetitive unit, driving the serial-chain model ``model_ref`` (the SCARA)."""
    model = load_model(model_ref)
    origin = f"fuzzy repetitive design (symrep/apps/fuzzy_repetitive/design.py) on {origin_of(model)}"
    return EmitUnit(
        name=NAME, model=NAME, origin=origin,
        description="Fuzzy repetitive control: reference (21) and computed torque (11), (15) for the SCARA",
        functions=[reference_function(), computed_torque_function()],
        parameters={"Kp": float(KP), "Kd": float(KD), "period_s": PERIOD_S},
        extra_files=controller_files(origin, model),
        extra_manifest={
            "controller": {"header": f"c/{RC_HEADER}.h", "source": f"c/{RC_HEADER}.c",
                           "state_struct": f"{RC}_state", "config_struct": f"{RC}_config",
                           "functions": [f"{RC}_init", f"{RC}_reset", f"{RC}_step", f"{RC}_gain"],
                           "configs": [f"{RC}_{name}" for name, _ in _designs()], **LIMITS},
            "simulation": {"header": f"c/{SIM_HEADER}.h", "source": f"c/{SIM_HEADER}.c",
                           "functions": [f"{SIM}_run", f"{SIM}_rc_controller"],
                           "plant": f"{model.name}_forward_dynamics"},
        },
    )
