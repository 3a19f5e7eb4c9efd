"""Benchmark: how derivation time and generated-code size grow with the number of joints.

For spatial chains of n = 1, 2, ... revolute joints (axes cycling z, y, x, offsets in every
direction, gravity on) this derives the inverse dynamics tau(q, v, a) two ways and lowers each to C
(joint CSE, parameters substituted):

* Euler-Lagrange (``symrep.mechanics.lagrangian``: M from T, C from Christoffel symbols, g from V),
* recursive Newton-Euler (``symrep.mechanics.rnea``), the baseline,

reporting seconds and op counts and their ratio to RNEA. It stops growing n once a derivation takes
longer than ``--budget`` seconds. Writes out/bench/derivation_scaling.{json,png}.

Run: ``.venv/bin/python bench/bench_derivation_scaling.py [--max-joints 6] [--budget 60]``.
"""

import argparse
import json
import time
from pathlib import Path

import matplotlib
import sympy as sp
from rich.console import Console
from rich.table import Table

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from symrep.codegen.c_backend import lower  # noqa: E402
from symrep.codegen.function_spec import FunctionSpec, Port  # noqa: E402
from symrep.mechanics.lagrangian import lagrangian_dynamics  # noqa: E402
from symrep.mechanics.rnea import rnea  # noqa: E402
from symrep.mechanics.serial_chain import kinetic_energy, potential_energy, symbolic_serial_chain  # noqa: E402
from symrep.models.friction import Friction  # noqa: E402
from symrep.models.serial_chain import Link, RevoluteJoint, SerialChain  # noqa: E402

OUT = Path(__file__).resolve().parent.parent / "out" / "bench"
AXES = ((0.0, 0.0, 1.0), (0.0, 1.0, 0.0), (1.0, 0.0, 0.0))


def spatial_chain(n):
    """A made-up n-joint spatial arm (every parameter non-zero, so nothing drops out)."""
    joints = []
    for i in range(n):
        k = i + 1
        joints.append(RevoluteJoint(
            name=f"j{k}", origin_xyz=(0.1 * k, 0.02 * k, 0.05), axis=AXES[i % 3],
            link=Link(mass=1.0 + 0.5 * k, com=(0.05 * k, 0.01, 0.02),
                      inertia=((0.02, 0.001, 0.0), (0.001, 0.03, 0.002), (0.0, 0.002, 0.025))),
            friction=Friction(0.0, 0.0)))
    return SerialChain("bench", "scaling benchmark arm", "synthetic", (0.0, 0.0, -9.81), tuple(joints), "-")


def lowered_ops(chain, tau, a):
    """Op count of the C the backend emits for tau(q, v, a) with the parameters substituted."""
    spec = FunctionSpec("tau", "bench", "inverse dynamics",
                        (Port("q", chain.q, "rad", "q"), Port("v", chain.v, "rad/s", "v"),
                         Port("a", a, "rad/s^2", "a")),
                        (Port("tau", chain.parameters.substitute(tau), "N m", "tau"),))
    return lower(spec).op_count


def measure(n):
    chain = symbolic_serial_chain(spatial_chain(n))
    a = sp.Matrix(sp.symbols(f"a1:{n + 1}", real=True))
    start = time.perf_counter()
    dyn = lagrangian_dynamics(kinetic_energy(chain), potential_energy(chain), chain.q, chain.v)
    tau_lagrange = dyn.inverse_dynamics(a)
    lagrange_s = time.perf_counter() - start
    start = time.perf_counter()
    tau_rnea = rnea(chain, a)
    rnea_s = time.perf_counter() - start
    return {"joints": n, "lagrange_seconds": lagrange_s, "rnea_seconds": rnea_s,
            "lagrange_ops": lowered_ops(chain, tau_lagrange, a), "rnea_ops": lowered_ops(chain, tau_rnea, a)}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--max-joints", type=int, default=6)
    parser.add_argument("--budget", type=float, default=60.0, help="stop after a derivation this slow (s)")
    args = parser.parse_args()
    rows = []
    for n in range(1, args.max_joints + 1):
        rows.append(measure(n))
        Console(stderr=True).print(f"n = {n}: {rows[-1]}")
        if rows[-1]["lagrange_seconds"] > args.budget:
            break
    table = Table("joints", "Lagrange s", "RNEA s", "Lagrange ops", "RNEA ops", "ops ratio (Lagrange / RNEA)",
                  title="inverse dynamics tau(q, v, a): derivation time and emitted op count")
    for r in rows:
        table.add_row(str(r["joints"]), f"{r['lagrange_seconds']:.2f}", f"{r['rnea_seconds']:.3f}",
                      str(r["lagrange_ops"]), str(r["rnea_ops"]), f"{r['lagrange_ops'] / r['rnea_ops']:.2f}")
    Console().print(table)
    OUT.mkdir(parents=True, exist_ok=True)
    (OUT / "derivation_scaling.json").write_text(json.dumps(rows, indent=2) + "\n")
    fig, (left, right) = plt.subplots(1, 2, figsize=(9, 3.5))
    joints = [r["joints"] for r in rows]
    for key, label in (("lagrange", "Euler-Lagrange"), ("rnea", "Newton-Euler")):
        left.semilogy(joints, [r[f"{key}_seconds"] for r in rows], "o-", label=label)
        right.semilogy(joints, [r[f"{key}_ops"] for r in rows], "o-", label=label)
    left.set(xlabel="joints", ylabel="derivation time (s)")
    right.set(xlabel="joints", ylabel="ops in generated C")
    left.legend()
    fig.tight_layout()
    fig.savefig(OUT / "derivation_scaling.png", dpi=120)


if __name__ == "__main__":
    main()
