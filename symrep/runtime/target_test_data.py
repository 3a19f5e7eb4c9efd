"""Test cases of the generated library for the Cortex-M4F image: inputs drawn over each model's
documented ranges, rendered as a C data file (``templates/target/cortex_m4/test_data.c.jinja``),
and the parsing of the harness's output (``target/cortex_m4/test_main.c``).

Ranges (the model files and papers give them where they exist; otherwise stated here):

* SCARA (fuzzy_repetitive): any configuration q in [-pi, pi]; |v| <= 2 rad/s (the reference (21) peaks at
  pi/2); |a| <= 10 rad/s^2; |tau| <= 10 N m. The fuzzy repetitive reference and computed torque: t over the
  25 periods of Section IV, theta_d in [0, 2] rad, theta_d' within +-pi/2, theta_d'' within +-pi^2/4.
* Motion simulator (Hong 2007): pose within the model's ``[workspace]`` (+-20 deg roll and pitch),
  motor angles q = IK(pose) (the host library's inverse kinematics), |v| <= 2 rad/s, |a| <= 20
  rad/s^2, |tau| <= 5 N m.
* H-infinity PID (Hong 2007): gains over the paper's Tables 1 and 2 (k in [2, 80], gamma in
  [0.07, 0.28], K_P in [30, 60], K_I in [120, 240]); |e| <= 0.1 rad, |e'| <= 1 rad/s, |z| <= 0.1.
* Pendulum (nonlinear_repetitive): x in the model's region ([-2, 2] rad x [-4, 4] rad/s), t in [0, 20] s.
* Platform mechanisms (``platform_mechanism`` kind): pose within the model's declared ``[pose.range]``
  (listed as the pose port's ``range`` in the manifest), actuators q = IK(pose), the FK's starting
  guess at the home pose (the port's manifest ``example``).
"""

import math
import re
import struct
import zlib
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from symrep.runtime.native import NativeFunction, function_entries, manifest
from symrep.codegen.templates import render

DEG = math.pi / 180.0
_RANGES = {
    "scara": {"q": (-math.pi, math.pi), "v": (-2.0, 2.0), "a": (-10.0, 10.0), "tau": (-10.0, 10.0)},
    "motion_simulator": {"pose": (-20 * DEG, 20 * DEG), "v": (-2.0, 2.0), "a": (-20.0, 20.0),
                         "tau": (-5.0, 5.0), "guess": (0.0, 0.0)},
    "hinf_pid": {"k": (2.0, 80.0), "kp": (30.0, 60.0), "ki": (120.0, 240.0), "gamma": (0.07, 0.28),
                 "z": (-0.1, 0.1), "e": (-0.1, 0.1), "ed": (-1.0, 1.0)},
    "fuzzy_repetitive": {"t": (0.0, 100.0), "q": (0.0, 2.0), "qd": (0.0, 2.0), "v": (-math.pi / 2, math.pi / 2),
                         "vd": (-math.pi / 2, math.pi / 2), "ad": (-math.pi**2 / 4, math.pi**2 / 4),
                         "ur": (-5.0, 5.0)},
    "pendulum": {"x": ((-2.0, -4.0), (2.0, 4.0)), "xd": ((-2.0, -4.0), (2.0, 4.0)),
                 "u": (-10.0, 10.0), "u_i_prev": (-10.0, 10.0), "t": (0.0, 20.0)},
}
# Ports computed from other inputs rather than drawn: motor angles of the motion simulator.
_FROM_POSE = ("q", "theta")
# Hinf PID controller run: Table 1's middle row (k = 20, gamma = 0.14), Table 2's first gains,
# 1 kHz; torque limits above what the drawn errors ask for (|tau| < 100 N m), so that the
# comparisons see the law and the integral rather than the clamp (the clamp path still runs).
HINF_PID_RUN = {"k": [20.0, 20.0], "kp": [30.0, 30.0], "ki": [120.0, 120.0], "gamma": 0.14,
                "tau_max": [500.0, 500.0], "dt": 1e-3}
# libm functions whose results may differ by an ulp between glibc (host) and newlib (target);
# sqrt is correctly rounded on both, + - * / are IEEE 754 on both (soft-float on the M4F).
_LIBM = re.compile(r"\b(sin|cos|tan|asin|acos|atan|atan2|exp|log|pow|sinh|cosh|tanh)f?\(")


@dataclass
class Case:
    """One test case of the harness (see ``symrep_test.h``)."""

    name: str
    kind: str                 # function, hinf_pid, repetitive, nonlinear_repetitive, closed_loop
    inputs: np.ndarray        # (steps, inputs_per_step)
    outputs_per_step: int
    header: str
    function: str = ""
    prefix: str = ""
    params: dict = field(default_factory=dict)
    single: int = 0
    uses_libm: bool = False
    input_sizes: tuple = ()
    output_sizes: tuple = ()

    @property
    def steps(self):
        return self.inputs.shape[0]


def _model_of(name, units):
    """The model of a unit-group function (e.g. a solver) without a ``model`` field: its unit's."""
    for unit_name in sorted(units, key=len, reverse=True):
        if name.startswith(unit_name + "_"):
            return units[unit_name].get("model", unit_name)
    raise KeyError(f"{name}: no unit of the manifest")


def _bounds(entry, port, ranges):
    """``(low, high)`` of ``port``: its documented range in the manifest (e.g. a platform's declared
    pose range), else the range stated in this module for its model."""
    if "range" in port:
        low, high = zip(*port["range"])
        return low, high
    if port["name"] in ranges:
        return ranges[port["name"]]
    raise KeyError(f"{entry['name']}: input {port['name']!r} has no documented range")


def _draw(rng, bounds, size):
    lo, hi = (np.array(b, dtype=float) for b in bounds)
    if lo.ndim == 0:
        lo, hi = np.full(size, float(lo)), np.full(size, float(hi))
    return lo + (hi - lo) * rng.random(size)


def _body(generated_dir, header, function):
    source = (generated_dir / header).with_suffix(".c").read_text()
    match = re.search(rf"^int {function}\(.*?^}}", source, re.S | re.M)
    return match.group(0) if match else source


def file_uses_libm(generated_dir, header):
    """Whether the C source next to ``header`` calls a libm function anywhere."""
    return bool(_LIBM.search((Path(generated_dir) / header).with_suffix(".c").read_text()))


def uses_libm(generated_dir, function, seen=None):
    """Whether ``function``'s body calls a libm function, directly or through another generated
    function of the manifest (named in the body, or in the entry's ``calls``: a composed function
    may call them through a static helper of its file)."""
    entries = function_entries(generated_dir)
    seen = set() if seen is None else seen
    seen.add(function)
    body = _body(Path(generated_dir), entries[function]["header"], function)
    if _LIBM.search(body):
        return True
    calls = set(entries[function].get("calls", ()))
    return any(uses_libm(generated_dir, other, seen) for other in entries
               if other not in seen and (other in calls or re.search(rf"\b{other}\(", body)))


def function_case(entry, steps, rng, generated_dir):
    """Case of a stateless function of the manifest, inputs drawn over the documented ranges; the
    actuator inputs of a mechanism with an inverse kinematics are its IK of the drawn pose, and an
    input with neither a range nor an IK (a solver's starting guess) is its manifest example."""
    name = entry["name"]
    entries = function_entries(generated_dir)
    model = entry.get("model") or _model_of(name, manifest(generated_dir)["units"])
    ranges = _RANGES.get(model, {})
    ik_name = f"{model}_inverse_kinematics"
    derived = ik_name in entries and any(p["name"] in _FROM_POSE for p in entry["inputs"])
    ik = NativeFunction(ik_name, generated_dir) if derived else None
    ik_pose = next(p for p in entries[ik_name]["inputs"] if p["name"] == "pose") if derived else None
    rows = []
    while len(rows) < steps:
        values, pose = {}, None
        for port in entry["inputs"]:
            size = port["shape"][0] * port["shape"][1]
            if ik is not None and port["name"] in _FROM_POSE:
                continue
            if port["name"] not in ranges and "range" not in port and "example" in port:
                values[port["name"]] = np.array(port["example"], dtype=float)
                continue
            if port["name"] == "mu_hat":   # the fuzzy repetitive loop's estimate: 1.1 M(q) of the SCARA (Section IV)
                (M,), _ = NativeFunction("scara_mass_matrix", generated_dir)(_draw(rng, ranges["q"], 2))
                values["mu_hat"] = 1.1 * M.reshape(-1)
                continue
            values[port["name"]] = _draw(rng, _bounds(entry, port, ranges), size)
            if port["name"] == "pose":
                pose = values["pose"]
        if ik is not None:
            if pose is None:
                pose = _draw(rng, _bounds(entries[ik_name], ik_pose, ranges), ik_pose["shape"][0])
            outputs, status = ik(pose)
            if status != "SYMREP_OK":
                continue
            for port_name in _FROM_POSE:
                values[port_name] = outputs[0].reshape(-1)
        rows.append(np.concatenate([values[p["name"]] for p in entry["inputs"]]))
    sizes = lambda ports: tuple(p["shape"][0] * p["shape"][1] for p in ports)  # noqa: E731
    return Case(name=name, kind="function", inputs=np.array(rows), header=entry["header"][2:],
                outputs_per_step=sum(sizes(entry["outputs"])), function=entry["c_symbol"],
                single=int(entry.get("precision", "double") == "single"),
                uses_libm=uses_libm(generated_dir, entry["c_symbol"]),
                input_sizes=sizes(entry["inputs"]), output_sizes=sizes(entry["outputs"]))


def controller_cases(steps, rng, generated_dir):
    """Cases of the stateful controllers the manifest lists and the fuzzy repetitive closed loop."""
    units = manifest(generated_dir)["units"]
    cases = []
    for unit_name, unit in units.items():
        controller = unit.get("controller")
        if not controller:
            continue
        header, prefix = controller["header"][2:], controller["functions"][0].rsplit("_init", 1)[0]
        single = int(controller.get("precision") == "single")
        if unit_name == "hinf_pid":
            e = np.column_stack([_draw(rng, _RANGES["hinf_pid"]["e"], (steps, 2)),
                                 _draw(rng, _RANGES["hinf_pid"]["ed"], (steps, 2))])
            cases.append(Case(f"{prefix}_step", "hinf_pid", e, 2, header, prefix=prefix,
                              params=HINF_PID_RUN, single=single,
                              uses_libm=file_uses_libm(generated_dir, controller["header"])))
        elif "config_struct" in controller:
            # e along a decaying oscillation, so that the fuzzy tuner sees every rule region; at
            # least 2.5 periods (N = 100), so that the once-per-period tuning runs twice.
            k = np.arange(max(10 * steps, 250))
            e = 0.05 * np.exp(-k / 400.0) * np.sin(2 * np.pi * k / 37.0) + 1e-3 * rng.standard_normal(k.size)
            config = next(c for c in controller["configs"] if c.endswith("perturbed_fuzzy"))
            cases.append(Case(f"{prefix}_step", "repetitive", e.reshape(-1, 1), 2, header,
                              prefix=prefix, params={"config": config}, single=single,
                              uses_libm=file_uses_libm(generated_dir, controller["header"])))
            simulation = unit.get("simulation")
            if simulation:
                sim_prefix = simulation["functions"][0].rsplit("_run", 1)[0]
                mass = NativeFunction(f"{simulation['plant'].rsplit('_', 2)[0]}_mass_matrix", generated_dir)
                (M,), _ = mass(np.zeros(2))
                cases.append(Case(f"{sim_prefix}_run", "closed_loop", np.zeros((2 * steps, 0)), 6,
                                  simulation["header"][2:], prefix=sim_prefix, uses_libm=True,
                                  params={"config": config, "controller": prefix, "dt": 0.04,
                                          "substeps": 16, "mu_hat": list(1.1 * M.reshape(-1))}))
        else:
            lo, hi = _RANGES[unit["model"]]["x"]
            x = np.column_stack([_draw(rng, (lo, hi), (steps, 2)), _draw(rng, (lo, hi), (steps, 2))])
            cases.append(Case(f"{prefix}_step", "nonlinear_repetitive", x, 2, header, prefix=prefix,
                              single=single, uses_libm=file_uses_libm(generated_dir, controller["header"])))
    return cases


def default_cases(generated_dir, steps=6, seed=20240601, names=None):
    """Every stateless function of the manifest, the controllers and the closed loop."""
    # one random stream per function (seeded by its name): a function's inputs do not change when
    # other functions are added to the tree, so recorded measurements stay reproducible
    stream = lambda name: np.random.default_rng([seed, zlib.crc32(name.encode())])  # noqa: E731
    cases = [function_case(entry, steps, stream(name), generated_dir)
             for name, entry in function_entries(generated_dir).items()
             if names is None or name in names]
    controllers = controller_cases(steps, stream("controllers"), generated_dir)
    return cases + [c for c in controllers if names is None or c.name in names]


def _c_double(x):
    """A double as an exact C99 hexadecimal floating literal."""
    return float(x).hex()


def render_data(cases, expected=None):
    """The C test data file for ``cases``; ``expected`` maps case name -> (statuses, outputs)."""
    rendered = []
    for case in cases:
        real = "float" if case.single else "double"
        offsets = lambda sizes: [int(o) for o in np.cumsum((0,) + sizes)[:-1]]  # noqa: E731
        record = {
            "name": case.name, "kind": case.kind, "steps": case.steps, "function": case.function,
            "prefix": case.prefix, "real": real, "single": case.single, "max_ulp": 0,
            "inputs_per_step": case.inputs.shape[1], "outputs_per_step": case.outputs_per_step,
            "inputs": [_c_double(x) for x in case.inputs.reshape(-1)],
            "input_offsets": offsets(case.input_sizes), "output_offsets": offsets(case.output_sizes),
            "params": {k: ([_c_double(x) for x in v] if isinstance(v, list)
                           else _c_double(v) if isinstance(v, float) else v)
                       for k, v in case.params.items()},
            "expected": None, "expected_status": None,
        }
        if expected is not None:
            statuses, outputs = expected[case.name]
            record["expected"] = [_c_double(x) for x in np.asarray(outputs).reshape(-1)]
            record["expected_status"] = list(statuses)
            record["max_ulp"] = 4294967295 if case.uses_libm else 0
        rendered.append(record)
    headers = sorted({c.header for c in cases} | {"symrep_common.h"})
    return render("target/cortex_m4/test_data.c.jinja", cases=rendered, headers=headers,
                  filename="test_data.c", origin="symrep.runtime.target_test_data",
                  version=__import__("symrep").__version__, op_count=None)


def _from_hex(text):
    return struct.unpack(">d", bytes.fromhex(text))[0]


def parse_output(text):
    """``({case: (statuses, outputs (steps, n))}, {case: summary line fields}, failed or None)``."""
    steps, summaries, failed = {}, {}, None
    for line in text.splitlines():
        fields = line.split()
        if not fields:
            continue
        if fields[0] == "S":
            statuses, rows = steps.setdefault(fields[1], ([], []))
            statuses.append(int(fields[3]))
            rows.append([_from_hex(h) for h in fields[4:]])
        elif fields[0] == "C":
            summaries[fields[1]] = {"steps": int(fields[2]), "max_ulp": int(fields[3]),
                                    "status_mismatches": int(fields[4]), "verdict": fields[5]}
        elif fields[0] == "END":
            failed = int(fields[1])
    results = {name: (statuses, np.array(rows)) for name, (statuses, rows) in steps.items()}
    return results, summaries, failed
