"""Benchmark: Python-level cost of SCARA M + C + g, symrep.compile's extension against pinocchio.

All in one process, at the same random state, each statement timed with ``timeit`` (best of 40
short runs, wall clock):
  * ``symrep.compile("scara").dynamics(q, v)``: the generated CPython extension, fresh outputs;
  * the same with ``out=`` buffers;
  * ``NativeFunction("scara_dynamics")(q, v)``: ctypes on generated/build/libsymrep.so (the old path);
  * ``casadi.Function`` of the same expressions (CasADi's SX virtual machine);
  * pinocchio's Python bindings: ``crba`` + ``computeCoriolisMatrix`` + ``computeGeneralizedGravity``
    (the named baseline; ratios are baseline / implementation, > 1 = faster than pinocchio);
and batches of N = 10 000 states through the extension (GIL released), on one thread
(``threads=1``: one C loop) and on the default number of threads (``dyn.batch_threads(N)``: one
per CPU the process may use, at most one per MIN_ROWS_PER_THREAD rows), reported per state, with
the threads used, and as the speed-up per state over single extension calls and over single ctypes
calls, next to the C-only floor: bench/harness/batch_loop.c calling ``scara_dynamics`` over the same
number of states on one thread with no Python at all (-O2, the generated Makefile's optimisation),
and the combined throughput of one such process per CPU at once (what any number of threads can
get from the machine).
A last table times batches of 512 to 16 384 rows on one thread and on two, out= buffers: where a
second thread starts to pay (the basis of MIN_ROWS_PER_THREAD). The load average before and after
is recorded: on a shared machine the threaded figures need idle CPUs.

Each figure is the best of ROUNDS interleaved rounds (see ROUNDS). Run:
``.venv/bin/python bench/bench_python_calls.py``. Writes out/bench/python_calls.json.
"""

import json
import os
import subprocess
import sys
import tempfile
import timeit
from pathlib import Path

import casadi as ca
import numpy as np
import pinocchio as pin
from rich.console import Console
from rich.table import Table

import symrep
from symrep.runtime.extension import MIN_ROWS_PER_THREAD
from symrep.runtime.native import GENERATED, NativeFunction
from symrep.models import load_model
from symrep.oracles.pinocchio_serial_chain import PinocchioDynamics

OUT = Path(__file__).resolve().parents[1] / "out" / "bench"
HARNESS = Path(__file__).resolve().parent / "harness"
BATCH = 10_000
# Every measurement is repeated in ROUNDS interleaved rounds and its best round kept: this shared
# virtual machine alternates, over seconds, between phases where everything runs at full speed and
# phases ~1.7x slower, so a ratio of two figures taken in different phases would be off by that much.
ROUNDS = 5
BASELINE = "pinocchio bindings (crba + coriolis + gravity)"


def best_ns(statement, namespace, number, repeat=40):
    """Best of ``repeat`` runs of ``number`` executions, in ns per execution.

    Many short runs rather than a few long ones: on a shared machine the best short run is the one
    least disturbed by other processes, for every implementation alike."""
    return min(timeit.repeat(statement, number=number, repeat=repeat, globals=namespace)) / number * 1e9


def single_calls(dyn, q, v):
    """ns per single call, {implementation: (ns, how it is called)}."""
    oracle = PinocchioDynamics(load_model("scara"))
    namespace = {"dyn": dyn.dynamics, "q": q, "v": v, "native": NativeFunction("scara_dynamics"),
                 "casadi_fn": ca.Function.load(str(GENERATED / "casadi" / "scara_dynamics.casadi")),
                 "pin": pin, "pm": oracle.model, "pd": oracle.data,
                 "out": (np.empty((2, 2)), np.empty((2, 2)), np.empty(2))}
    statements = {
        "symrep extension, fresh outputs": ("dyn(q, v)", "METH_FASTCALL + numpy C API", 1000),
        "symrep extension, out= buffers": ("dyn(q, v, out=out)", "METH_FASTCALL + numpy C API", 1000),
        "symrep ctypes NativeFunction": ("native(q, v)", "ctypes + numpy", 100),
        "CasADi Function": ("casadi_fn(q, v)", "casadi.Function (SX VM)", 100),
        BASELINE: ("pin.crba(pm, pd, q); pin.computeCoriolisMatrix(pm, pd, q, v); "
                   "pin.computeGeneralizedGravity(pm, pd, q)", "pinocchio Python bindings", 200),
    }
    return {name: (best_ns(stmt, namespace, number), via) for name, (stmt, via, number) in statements.items()}


def batch_namespace(dyn, rng, n):
    Q, V = rng.uniform(-3, 3, (n, 2)), rng.uniform(-4, 4, (n, 2))
    return {"dyn": dyn.dynamics, "Q": Q, "V": V,
            "out": (np.empty((n, 2, 2)), np.empty((n, 2, 2)), np.empty((n, 2)))}


def batch_calls(dyn, rng):
    """{label: (ns per state, threads)} for a batch of BATCH states: one thread and the default,
    fresh outputs and out= buffers."""
    namespace = batch_namespace(dyn, rng, BATCH)
    default = dyn.batch_threads(BATCH)
    result = {}
    for threads, label in ((1, "1 thread"), (default, f"default, {default} threads")):
        namespace["threads"] = threads
        for outputs, statement in (("fresh outputs", "dyn(Q, V, threads=threads)"),
                                   ("out= buffers", "dyn(Q, V, out=out, threads=threads)")):
            result[f"{label}, {outputs}"] = (best_ns(statement, namespace, 2) / BATCH, threads)
    return result


def thread_crossover(dyn, rng):
    """{rows: {threads: ns per state}} with out= buffers, one thread against two."""
    table = {}
    for n in (512, 1024, 2048, 4096, 8192, 16384):
        namespace = batch_namespace(dyn, rng, n)
        number = max(2, 40_000 // n)
        table[n] = {t: best_ns(f"dyn(Q, V, out=out, threads={t})", namespace, number) / n for t in (1, 2)}
    return table


def best_rounds(measure, rounds):
    """``measure()`` -> {key: (ns, info)} (or {key: {sub: ns}}) repeated; the best round per key."""
    best = {}
    for _ in range(rounds):
        for key, value in measure().items():
            if isinstance(value, dict):
                best[key] = {k: min(v, best.get(key, {}).get(k, v)) for k, v in value.items()}
            elif key not in best or value[0] < best[key][0]:
                best[key] = value
    return best


def c_loop_ns(copies):
    """ns per state of the C-only batch loop (bench/harness/batch_loop.c): on one CPU, and the
    combined throughput of ``copies`` processes running it at once (one per CPU: the most any
    number of threads can get from this machine), ``1 / sum(1 / ns_i)``."""
    with tempfile.TemporaryDirectory() as scratch:
        binary = Path(scratch) / "batch_loop"
        subprocess.run(["cc", "-std=c99", "-O2", f"-I{GENERATED / 'c'}", str(HARNESS / "batch_loop.c"),
                        str(GENERATED / "c" / "scara.c"), "-o", str(binary), "-lm"], check=True)
        single = json.loads(subprocess.run([str(binary)], check=True, capture_output=True,
                                           text=True).stdout)["ns_per_state"]
        running = [subprocess.Popen([str(binary)], stdout=subprocess.PIPE, text=True) for _ in range(copies)]
        each = [json.loads(process.communicate()[0])["ns_per_state"] for process in running]
    return single, 1 / sum(1 / ns for ns in each)


def main():
    OUT.mkdir(parents=True, exist_ok=True)
    load_before = os.getloadavg()
    rng = np.random.default_rng(0)
    q, v = rng.uniform(-3, 3, 2), rng.uniform(-4, 4, 2)
    dyn = symrep.compile("scara")
    cpus = len(os.sched_getaffinity(0))

    def one_round():
        one_cpu, all_cpus = c_loop_ns(cpus)
        loops = {"C loop, no Python (floor, one CPU)": (one_cpu, 1)}
        if cpus > 1:
            loops[f"C loop on {cpus} CPUs at once ({cpus} processes, combined)"] = (all_cpus, cpus)
        return {**{("single", k): v for k, v in single_calls(dyn, q, v).items()},
                **{("batch", k): v for k, v in batch_calls(dyn, rng).items()},
                **{("batch", k): v for k, v in loops.items()}}

    measured = best_rounds(one_round, ROUNDS)
    single = {k: v for (kind, k), v in measured.items() if kind == "single"}
    batch = {k: v for (kind, k), v in measured.items() if kind == "batch"}
    baseline = single[BASELINE][0]
    table = Table("implementation", "ns/call", "vs pinocchio bindings", "called via",
                  title="SCARA M + C + g from Python, one state per call")
    for name, (ns, via) in single.items():
        table.add_row(name, f"{ns:.0f}", f"{baseline / ns:.2f}x", via)
    console = Console()
    console.print(table)
    fresh = single["symrep extension, fresh outputs"][0]
    ctypes_ns = single["symrep ctypes NativeFunction"][0]
    batch_table = Table("batch of 10 000", "threads", "ns/state", "vs single extension call", "vs single ctypes call",
                        "vs pinocchio bindings", title="SCARA M + C + g, batched (GIL released)")
    for name, (ns, threads) in batch.items():
        batch_table.add_row(name, str(threads), f"{ns:.1f}", f"{fresh / ns:.1f}x", f"{ctypes_ns / ns:.0f}x",
                            f"{baseline / ns:.0f}x")
    console.print(batch_table)
    crossover = best_rounds(lambda: thread_crossover(dyn, rng), ROUNDS)
    crossover_table = Table("rows", "1 thread, ns/state", "2 threads, ns/state", "2 threads vs 1",
                            title=f"where a second thread pays (out= buffers; default: >= {MIN_ROWS_PER_THREAD} "
                            "rows per thread)")
    for n, by_threads in crossover.items():
        crossover_table.add_row(str(n), f"{by_threads[1]:.1f}", f"{by_threads[2]:.1f}",
                                f"{by_threads[1] / by_threads[2]:.2f}x")
    console.print(crossover_table)
    load_after = os.getloadavg()
    console.print(f"load average (1, 5, 15 min) before {load_before}, after {load_after}; "
                  f"CPUs usable: {len(os.sched_getaffinity(0))}")
    record = {"single_ns": {name: ns for name, (ns, _) in single.items()},
              "single_speedup_vs_pinocchio": {name: baseline / ns for name, (ns, _) in single.items()},
              "batch": {"states": BATCH, "ns_per_state": {k: ns for k, (ns, _) in batch.items()},
                        "threads": {k: t for k, (_, t) in batch.items()},
                        "speedup_vs_single_extension_call": {k: fresh / ns for k, (ns, _) in batch.items()},
                        "speedup_vs_single_ctypes_call": {k: ctypes_ns / ns for k, (ns, _) in batch.items()}},
              "thread_crossover_ns_per_state": {str(n): {str(t): ns for t, ns in v.items()}
                                                for n, v in crossover.items()},
              "load_average": {"before": load_before, "after": load_after},
              "cpus": len(os.sched_getaffinity(0))}
    (OUT / "python_calls.json").write_text(json.dumps(record, indent=2) + "\n")
    print(f"wrote {OUT / 'python_calls.json'}", file=sys.stderr)


if __name__ == "__main__":
    main()
