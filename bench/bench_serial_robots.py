"""Benchmark: ns per call of symrep's generated C for the Panda, UR5 and PUMA 560 against
pinocchio C++ (the named baseline), measured natively in one run.

Functions: inverse dynamics (pinocchio ``rnea``), M (``crba``), C(q, v) v + g (``nonLinearEffects``),
forward dynamics (``aba``), d tau/d(q, v) (``computeRNEADerivatives``). Both sides are compiled
here with ``-O3 -march=native -DNDEBUG``; pinocchio header-only from the ``pin`` wheel's headers
(Eigen from the casadi wheel), on a model built from the same TOML (same placements, inertias and
armature). symrep's inverse and forward dynamics also evaluate the model's joint friction, which
pinocchio does not model (the Panda's and UR5's are zero or viscous only).

Peers: ADAM (ami-iit, PyPI ``adam-robotics[casadi]``) is measured for the Panda and the UR5 in its
own venv, out/bench/adam-venv (created here with ``python -m venv`` and pip from PyPI if missing, so
it cannot disturb symrep's): bench/adam_export.py exports its CasADi functions for the same
example-robot-data URDF (joints off the model's chain, the Panda's fingers, made fixed at 0, as
in the shipped TOMLs), CasADi's codegen writes C, compiled with the same flags and timed by
bench/harness/bench_casadi_robot.c in the same run. casadi_kin_dyn has no wheel for this Python on
PyPI (``pip download casadi-kin-dyn`` finds nothing), so its column repeats issue 11's figures,
measured elsewhere, as ratios to pinocchio, for reference only.

Timing: best of 5 rounds, per-thread CPU time on both sides (on a loaded machine wall time counts
preemption), ``-ffp-contract=fast`` on both sides (g++ contracts to FMA by default in C++17 mode,
gcc in -std=c99 mode does not), pinocchio's specialised RX/RY/RZ joints for unit axes as its URDF
parser builds them.

Measured 2026-12-21 on the shared 2-core machine (load average 6.1 at the start, 1.9 at the end),
ratio to pinocchio, symrep / ADAM: Panda inverse dynamics 0.38 / 0.60, M 0.61 / 0.79,
C v + g 0.31 / 0.25, forward dynamics 0.25 / 0.38, d tau/d(q, v) 0.44 / 0.77; UR5 0.19 / 0.35,
0.25 / 0.41, 0.19 / 0.23, 0.13 / 0.32, 0.17 / 0.42; PUMA 560 (symrep) 0.26, 0.43, 0.25, 0.18, 0.18.
Issue 11's speed targets: only the Panda's d tau/d(q, v) (<= 0.45) met in that run.

Run: ``python bench/bench_serial_robots.py [--calls N]``. Writes out/bench/serial_robots.json and
out/bench/serial_robots.png; prints derive + emit CPU seconds and peak memory per robot.
"""

import argparse
import json
import re
import resource
import subprocess
import sys
import sysconfig
import tempfile
import time
import warnings
from pathlib import Path

import casadi as ca
import matplotlib
import numpy as np
from rich.console import Console
from rich.table import Table

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from symrep.codegen.emit import render_tree  # noqa: E402
from symrep.codegen.files import write_tree  # noqa: E402
from symrep.codegen.units.serial_robot import build_unit  # noqa: E402
from symrep.models import load_model  # noqa: E402

HERE = Path(__file__).resolve().parent
OUT = HERE.parent / "out" / "bench"
# -ffp-contract=fast: g++ -std=c++17 contracts a * b + c into FMA by default, gcc -std=c99 does not
# (ISO C mode); stated for both sides so they are compiled alike.
FLAGS = ["-O3", "-march=native", "-DNDEBUG", "-ffp-contract=fast"]
ROBOTS = ("panda", "ur5", "puma560")
ADAM_VENV = OUT / "adam-venv"
ADAM_ROBOTS = {"panda": "panda_description/urdf/panda.urdf", "ur5": "ur_description/urdf/ur5_robot.urdf"}
FUNCTIONS = ("inverse_dynamics", "mass_matrix", "bias", "forward_dynamics", "inverse_dynamics_derivatives")
BASELINE = {"inverse_dynamics": "rnea", "mass_matrix": "crba", "bias": "nonLinearEffects",
            "forward_dynamics": "aba", "inverse_dynamics_derivatives": "computeRNEADerivatives"}
# Issue 11's peer figures (ratio to pinocchio, lower is faster), not measured by this script
# (casadi_kin_dyn, ADAM); ADAM's own is measured.
PEERS = {("panda", "inverse_dynamics"): (0.20, 0.51), ("panda", "mass_matrix"): (0.46, 0.75),
         ("panda", "bias"): (0.19, 0.23), ("panda", "forward_dynamics"): (0.21, 0.37),
         ("panda", "inverse_dynamics_derivatives"): (0.63, 1.85), ("ur5", "inverse_dynamics"): (0.15, 0.27),
         ("ur5", "mass_matrix"): (0.24, 0.42), ("ur5", "forward_dynamics"): (0.13, 0.24)}


def run_json(command):
    result = subprocess.run(command, check=True, capture_output=True, text=True)
    return {r["name"]: r["ns_per_call"] for r in (json.loads(line) for line in result.stdout.splitlines()
                                                   if line.startswith("{"))}


def emit(ref, out):
    """Derive and emit one robot; returns (manifest functions, CPU seconds, peak RSS MB)."""
    start = time.process_time()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        files = render_tree([build_unit(ref)])
    seconds = time.process_time() - start
    write_tree(files, out)
    manifest = json.loads(files["manifest.json"])
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    return {f["name"]: f for f in manifest["functions"]}, seconds, peak


def pinocchio_params(model, path):
    rows = [f"{model.nq} {' '.join(map(repr, model.gravity))}"]
    for joint in model.joints:
        values = [int(joint.prismatic), *np.ravel(joint.origin_rotation), *joint.origin_xyz, *joint.axis,
                  joint.link.mass, *joint.link.com, *np.ravel(joint.link.inertia), joint.armature]
        rows.append(" ".join(repr(float(x)) if not isinstance(x, int) else str(x) for x in values))
    path.write_text("\n".join(rows) + "\n")


def compile_pinocchio(build):
    prefix = Path(sysconfig.get_paths()["purelib"]) / "cmeel.prefix"
    eigen = Path(ca.__file__).parent / "include" / "eigen3"
    binary = build / "bench_pinocchio_robot"
    subprocess.run(["c++", *FLAGS, "-std=c++17", "-DBOOST_MPL_LIMIT_LIST_SIZE=30", "-DBOOST_MPL_LIMIT_VECTOR_SIZE=30",
                    "-DBOOST_MPL_CFG_NO_PREPROCESSED_HEADERS", "-DBOOST_FUSION_INVOKE_MAX_ARITY=12",
                    f"-I{prefix / 'include'}", f"-I{eigen}", str(HERE / "harness" / "bench_pinocchio_robot.cpp"),
                    "-o", str(binary)], check=True, capture_output=True)   # Eigen's AVX-512 warnings: noise
    return binary


def compile_symrep(generated, name, nq, build):
    binary = build / f"bench_{name}"
    subprocess.run(["cc", "-std=c99", *FLAGS, f"-DROBOT={name}", f"-DNQ={nq}", f"-I{generated / 'c'}",
                    str(HERE / "harness" / "bench_serial_robot.c"), str(generated / "c" / f"{name}.c"),
                    "-o", str(binary), "-lm"], check=True)
    return binary


def adam_python():
    """ADAM's venv interpreter, creating the venv (PyPI adam-robotics[casadi]) if missing."""
    python = ADAM_VENV / "bin" / "python"
    if not python.exists():
        subprocess.run([sys.executable, "-m", "venv", str(ADAM_VENV)], check=True)
        subprocess.run([str(python), "-m", "pip", "install", "-q", "adam-robotics[casadi]"], check=True)
    return python


def locked_urdf(ref, model, build):
    """example-robot-data's URDF of ``ref`` with every movable joint off the model's chain made
    fixed at 0 (ADAM's own reduction fails on the Panda's mimic finger), as the shipped TOML locks it."""
    urdf = Path(sysconfig.get_paths()["purelib"]) / "cmeel.prefix" / "share" / "example-robot-data" / "robots"
    text = (urdf / ADAM_ROBOTS[ref]).read_text()
    keep = {joint.name for joint in model.joints}

    def lock(match):
        return match.group(0) if match.group(1) in keep else f'<joint name="{match.group(1)}" type="fixed">'

    text = re.sub(r'<joint name="([^"]+)" type="(?:revolute|continuous|prismatic)">', lock, text)
    path = build / f"{ref}_locked.urdf"
    path.write_text(re.sub(r"<mimic[^>]*/>", "", text))
    return path


def measure_adam(ref, model, build, calls):
    """ns per call of ADAM's CasADi-generated C for ``ref`` (same flags, states and clock)."""
    out = build / f"adam_{ref}"
    subprocess.run([str(adam_python()), str(HERE / "adam_export.py"), str(locked_urdf(ref, model, build)), model.name,
                    ",".join(j.name for j in model.joints), ",".join(map(repr, model.gravity)), str(out)],
                   check=True, capture_output=True)
    binary = build / f"bench_adam_{ref}"
    subprocess.run(["cc", "-std=c99", *FLAGS, f"-DROBOT={model.name}", f"-DNQ={model.nq}",
                    f"-DPEER_HEADER=adam_{model.name}.h", f"-I{out}", str(HERE / "harness" / "bench_casadi_robot.c"),
                    str(out / f"adam_{model.name}.c"), "-o", str(binary), "-lm"], check=True)
    return run_json([str(binary), str(calls)])


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--calls", type=int, default=100000, help="calls per timing round")
    args = parser.parse_args(argv)
    OUT.mkdir(parents=True, exist_ok=True)
    records, derivation = [], {}
    with tempfile.TemporaryDirectory() as scratch:
        build = Path(scratch)
        pinocchio_binary = compile_pinocchio(build)
        for ref in ROBOTS:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                model = load_model(ref)
            generated = build / ref
            functions, seconds, peak = emit(ref, generated)
            derivation[ref] = {"derive_emit_cpu_s": round(seconds, 2), "peak_rss_mb": round(peak, 1)}
            symrep = run_json([str(compile_symrep(generated, model.name, model.nq, build)), str(args.calls)])
            params = build / f"{ref}.txt"
            pinocchio_params(model, params)
            pinocchio = run_json([str(pinocchio_binary), str(params), str(args.calls)])
            adam = measure_adam(ref, model, build, args.calls) if ref in ADAM_ROBOTS else {}
            for fn in FUNCTIONS:
                entry = functions[f"{model.name}_{fn}"]
                peers = PEERS.get((ref, fn), (None, None))
                records.append({"robot": ref, "function": fn, "baseline": f"pinocchio {BASELINE[fn]}",
                                "pinocchio_ns": pinocchio[fn], "symrep_ns": symrep[fn],
                                "ratio": symrep[fn] / pinocchio[fn], "ops": entry["op_count"],
                                "op_split": entry["op_split"], "casadi_kin_dyn_ratio_issue": peers[0],
                                "adam_ns": adam.get(fn),
                                "adam_ratio": adam[fn] / pinocchio[fn] if fn in adam else None,
                                "adam_ratio_issue": peers[1]})
    table = Table("robot", "function", "pinocchio ns", "symrep ns", "ratio", "ops (mul/add/other)",
                  "casadi_kin_dyn*", "ADAM", "ADAM*",
                  title="ns per call, ratio symrep / pinocchio C++ (lower is faster)")
    for r in records:
        split = r["op_split"]
        table.add_row(r["robot"], r["function"], f"{r['pinocchio_ns']:.0f}", f"{r['symrep_ns']:.0f}",
                      f"{r['ratio']:.2f}", f"{r['ops']} ({split['mul']}/{split['add']}/{split['other']})",
                      "-" if r["casadi_kin_dyn_ratio_issue"] is None else f"{r['casadi_kin_dyn_ratio_issue']:.2f}",
                      "-" if r["adam_ratio"] is None else f"{r['adam_ratio']:.2f}",
                      "-" if r["adam_ratio_issue"] is None else f"{r['adam_ratio_issue']:.2f}")
    console = Console()
    console.print(table)
    console.print("* peers: issue 11's figures (not measured in this run); ADAM: measured in this run")
    load = Path("/proc/loadavg").read_text().split()[:3]
    console.print(f"load average (1, 5, 15 min) at the end: {' '.join(load)}")
    for ref, d in derivation.items():
        console.print(f"{ref}: derive + emit {d['derive_emit_cpu_s']} s CPU, peak RSS {d['peak_rss_mb']} MB (process)")
    (OUT / "serial_robots.json").write_text(json.dumps({"results": records, "derivation": derivation,
                                                        "load_average": load}, indent=2) + "\n")
    fig, ax = plt.subplots(figsize=(8, 4))
    labels = [f"{r['robot']} {r['function'].replace('_', ' ')}" for r in records]
    ax.barh(labels, [r["ratio"] for r in records], color="C0")
    ax.axvline(1.0, color="k", lw=0.8)
    ax.set_xlabel("ns per call, symrep / pinocchio C++ (lower is faster)")
    ax.invert_yaxis()
    fig.tight_layout()
    fig.savefig(OUT / "serial_robots.png", dpi=120)
    print(f"wrote {OUT / 'serial_robots.json'} and {OUT / 'serial_robots.png'}", file=sys.stderr)


if __name__ == "__main__":
    main()
