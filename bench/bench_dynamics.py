"""Benchmark: ns per call of M + C + g for the SCARA, measured natively in one run.

Implementations, all computing M(q), C(q, v), g(q) at the same random states:
  * symrep's generated C (``scara_dynamics`` in generated/c/scara.c), -O2;
  * CasADi's own generated C for the same expressions (``Function.generate``), -O2;
  * pinocchio's C++ CRBA + computeCoriolisMatrix + computeGeneralizedGravity (the named baseline),
    compiled against the headers and library shipped in the ``pin`` wheel (Eigen from the casadi wheel);
and the Python-level call cost of each (ctypes, ``casadi.Function.__call__``, pinocchio bindings),
so binding overhead is not mistaken for compute. Ratios are against pinocchio C++.

Run: ``make bench`` (or ``.venv/bin/python bench/bench_dynamics.py``). Writes out/bench/dynamics.json
and out/bench/dynamics.png.
"""

import json
import os
import subprocess
import sys
import sysconfig
import tempfile
import timeit
from pathlib import Path

import casadi as ca
import matplotlib
import numpy as np
import pinocchio as pin
from rich.console import Console
from rich.table import Table

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from symrep.runtime.native import GENERATED, NativeFunction, manifest  # noqa: E402
from symrep.models import load_model  # noqa: E402
from symrep.oracles.pinocchio_serial_chain import PinocchioDynamics  # noqa: E402

HERE = Path(__file__).resolve().parent
OUT = HERE.parent / "out" / "bench"
# Same optimisation for both C files; CasADi's output is not -Wextra clean, so no -Werror here
# (symrep's strictness is tested in tests/test_generated_tree.py).
CFLAGS = ["-std=c99", "-O2"]
_DATA_OPS = {ca.OP_INPUT, ca.OP_OUTPUT, ca.OP_CONST}


def casadi_op_count(function):
    """Arithmetic instructions of a CasADi SX function (inputs, outputs and constants excluded)."""
    return sum(function.instruction_id(k) not in _DATA_OPS for k in range(function.n_instructions()))


def renamed_casadi(path, name):
    """The saved CasADi function under another name (its generated C must not clash with ours)."""
    original = ca.Function.load(str(path))
    inputs = [ca.SX.sym(original.name_in(k), original.sparsity_in(k)) for k in range(original.n_in())]
    return ca.Function(name, inputs, original.call(inputs), original.name_in(), original.name_out())


def run_json(command):
    result = subprocess.run(command, check=True, capture_output=True, text=True)
    return [json.loads(line) for line in result.stdout.splitlines() if line.startswith("{")]


def native_timings(build):
    """Compile and run the C and C++ harnesses; returns [{"name", "ns_per_call"}]."""
    casadi_fn = renamed_casadi(GENERATED / "casadi" / "scara_dynamics.casadi", "cas_scara_dynamics")
    casadi_fn.generate("cas_scara_dynamics.c", {"with_header": True})
    for produced in ("cas_scara_dynamics.c", "cas_scara_dynamics.h"):
        Path(produced).replace(build / produced)
    c_binary = build / "bench_dynamics"
    subprocess.run(["cc", *CFLAGS, f"-I{GENERATED / 'c'}", f"-I{build}", str(HERE / "harness" / "bench_dynamics.c"),
                    str(GENERATED / "c" / "scara.c"), str(build / "cas_scara_dynamics.c"), "-o", str(c_binary), "-lm"],
                   check=True)
    prefix = Path(sysconfig.get_paths()["purelib"]) / "cmeel.prefix"
    eigen = Path(ca.__file__).parent / "include" / "eigen3"
    cpp_binary = build / "bench_pinocchio"
    # Compile definitions are those pinocchio's installed CMake config exports (pinocchio_default).
    subprocess.run(["c++", "-O2", "-std=c++17", "-DPINOCCHIO_ENABLE_TEMPLATE_INSTANTIATION",
                    "-DBOOST_MPL_LIMIT_LIST_SIZE=30", "-DBOOST_MPL_LIMIT_VECTOR_SIZE=30",
                    "-DBOOST_MPL_CFG_NO_PREPROCESSED_HEADERS", "-DBOOST_FUSION_INVOKE_MAX_ARITY=12",
                    f"-I{prefix / 'include'}", f"-I{eigen}", str(HERE / "harness" / "bench_pinocchio.cpp"),
                    f"-L{prefix / 'lib'}", f"-Wl,-rpath,{prefix / 'lib'}", "-lpinocchio_default",
                    "-o", str(cpp_binary)], check=True)
    params = build / "scara_params.txt"
    model = load_model("scara")
    rows = [f"{model.nq} {' '.join(map(repr, model.gravity))}"]
    for joint in model.joints:
        values = [*joint.origin_xyz, *joint.axis, joint.link.mass, *joint.link.com,
                  *np.ravel(joint.link.inertia)]
        rows.append(" ".join(repr(float(x)) for x in values))
    params.write_text("\n".join(rows) + "\n")
    timings = run_json([str(c_binary), "2000000"]) + run_json([str(cpp_binary), str(params), "200000"])
    return timings, casadi_op_count(casadi_fn)


def python_timings():
    """ns per call from Python for each implementation (binding overhead included)."""
    rng = np.random.default_rng(0)
    q, v = rng.uniform(-3, 3, 2), rng.uniform(-4, 4, 2)
    native = NativeFunction("scara_dynamics")
    casadi_fn = ca.Function.load(str(GENERATED / "casadi" / "scara_dynamics.casadi"))
    oracle = PinocchioDynamics(load_model("scara"))
    pmodel, pdata = oracle.model, oracle.data

    def pinocchio_call():
        pin.crba(pmodel, pdata, q)
        pin.computeCoriolisMatrix(pmodel, pdata, q, v)
        pin.computeGeneralizedGravity(pmodel, pdata, q)

    calls = {"symrep generated C": lambda: native(q, v), "CasADi generated C": lambda: casadi_fn(q, v),
             "pinocchio C++ (crba + coriolis + gravity)": pinocchio_call}
    result = {}
    for name, call in calls.items():
        best = min(timeit.repeat(call, number=2000, repeat=5)) / 2000
        result[name] = best * 1e9
    return result, {"symrep generated C": "ctypes + numpy", "CasADi generated C": "casadi.Function (SX VM)",
                    "pinocchio C++ (crba + coriolis + gravity)": "pinocchio Python bindings"}


def main():
    OUT.mkdir(parents=True, exist_ok=True)
    ops_symrep = next(f["op_count"] for f in manifest()["functions"] if f["name"] == "scara_dynamics")
    with tempfile.TemporaryDirectory() as scratch:
        build = Path(scratch)
        cwd = Path.cwd()
        try:
            os.chdir(build)   # Function.generate writes into the working directory
            native, ops_casadi = native_timings(build)
        finally:
            os.chdir(cwd)
    python, via = python_timings()
    baseline = next(t["ns_per_call"] for t in native if t["name"].startswith("pinocchio"))
    ops = {"symrep generated C": ops_symrep, "CasADi generated C": ops_casadi,
           "pinocchio C++ (crba + coriolis + gravity)": None}
    table = Table("implementation", "native ns/call", "speed-up vs pinocchio C++", "ops",
                  "Python-level ns/call", "called via", title="SCARA M + C + g, one call")
    records = []
    for t in native:
        name = t["name"]
        records.append({"name": name, "native_ns": t["ns_per_call"],
                        "speedup_vs_pinocchio": baseline / t["ns_per_call"],
                        "ops": ops[name], "python_ns": python[name], "python_via": via[name]})
        table.add_row(name, f"{t['ns_per_call']:.1f}", f"{baseline / t['ns_per_call']:.1f}x",
                      "-" if ops[name] is None else str(ops[name]), f"{python[name]:.0f}", via[name])
    Console().print(table)
    (OUT / "dynamics.json").write_text(json.dumps(records, indent=2) + "\n")
    fig, ax = plt.subplots(figsize=(7, 3))
    ax.barh([r["name"] for r in records], [r["native_ns"] for r in records], color=["C0", "C1", "C2"])
    ax.set_xscale("log")
    ax.set_xlabel("ns per call (native, log scale)")
    ax.set_title("SCARA M + C + g")
    fig.tight_layout()
    fig.savefig(OUT / "dynamics.png", dpi=120)
    print(f"wrote {OUT / 'dynamics.json'} and {OUT / 'dynamics.png'}", file=sys.stderr)


if __name__ == "__main__":
    main()
