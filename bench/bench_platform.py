"""Benchmark of the generated platform kinematics (run: .venv/bin/python bench/bench_platform.py
[--emit]).

Stewart platform ``stewart_6ups`` (6-UPS), one run, all timings in the same process:

1. Inverse kinematics, ns per pose: generated C (timed in C by ``bench/harness/bench_platform.c``,
   a loop of 2e5 calls between two ``clock_gettime``, so no Python call overhead; compiled against
   ``generated/c`` -- or, with ``--emit``, a tree emitted afresh -- at the generated Makefile's -O2
   and, for information, at -O3 -march=native) against a NumPy implementation of the same formula
   ``l_i = |p + R c_i - a_i|`` (per pose, and vectorised over the whole batch). Target: C <= 100 ns
   per pose.
2. Forward kinematics warm-started from the previous sample of a 1 kHz trajectory, us per solve:
   generated C damped Newton against CasADi's ``rootfinder`` (Newton) on the same loop closure and
   the Python damped Newton of :mod:`symrep.runtime.platform_fk` (NumPy over CasADi's closure).
   Target: C <= 2 us.

All timings are CPU time of this process (CLOCK_PROCESS_CPUTIME_ID in C, time.process_time in
Python), so a machine shared with other jobs slows them less than wall time would.
"""

import argparse
import os
import subprocess
import tempfile
import time
from pathlib import Path

import numpy as np

from symrep.codegen.emit import render_tree
from symrep.codegen.files import write_tree
from symrep.codegen.units.platform_mechanism import build_unit, rootfinder_casadi
from symrep.runtime.platform_fk import loop_closure_function, newton
from symrep.models import load_model

HERE = Path(__file__).resolve().parent
MODEL = "stewart_6ups"


GENERATED = HERE.parent / "generated"
STRICT = ["-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic"]
LEVELS = {"-O2": ["-O2"], "-O3 -march=native": ["-O3", "-march=native"]}   # -O2: the generated Makefile's


def c_timings(tree, flags, scratch):
    """``{name: value}`` printed by the C harness compiled with ``flags`` together with the
    Stewart unit's two sources of the generated ``tree`` (one translation unit each)."""
    c = Path(tree) / "c"
    exe = Path(scratch) / f"bench_platform{len(list(Path(scratch).glob('bench_platform*')))}"
    subprocess.run(["cc", *STRICT, *flags, f"-I{c}", str(HERE / "harness" / "bench_platform.c"),
                    str(c / f"{MODEL}.c"), str(c / f"{MODEL}_solve.c"), "-lm", "-o", str(exe)], check=True)
    lines = subprocess.run([str(exe)], check=True, capture_output=True, text=True).stdout
    return {name: float(value) for name, value in (line.split() for line in lines.splitlines())}


def trajectory(samples=4000):
    """The harness's trajectory (same formula), rows (x, y, z, roll, pitch, yaw)."""
    t = 1e-3 * np.arange(samples)
    w = 2 * np.pi
    return np.stack([0.05 * np.sin(w * 0.5 * t), 0.05 * np.sin(w * 0.3 * t + 1.0), 1.0 + 0.05 * np.sin(w * 0.7 * t),
                     0.09 * np.sin(w * 0.4 * t + 0.5), 0.09 * np.sin(w * 0.6 * t + 2.0), 0.09 * np.sin(w * 0.2 * t)],
                    axis=1)


def numpy_ik(model):
    """The NumPy baseline: ``l_i = |p + R c_i - a_i|``, R = R_z(yaw) R_y(pitch) R_x(roll)."""
    a = np.array([leg.base for leg in model.legs])
    c = np.array([leg.platform for leg in model.legs])

    def rotation(roll, pitch, yaw):
        cr, sr, cp, sp_, cy, sy = np.cos(roll), np.sin(roll), np.cos(pitch), np.sin(pitch), np.cos(yaw), np.sin(yaw)
        one, zero = np.ones_like(cr), np.zeros_like(cr)
        Rx = np.array([[one, zero, zero], [zero, cr, -sr], [zero, sr, cr]])
        Ry = np.array([[cp, zero, sp_], [zero, one, zero], [-sp_, zero, cp]])
        Rz = np.array([[cy, -sy, zero], [sy, cy, zero], [zero, zero, one]])
        return np.einsum("ij...,jk...,kl...->...il", Rz, Ry, Rx)

    def single(pose):
        R = rotation(*pose[3:])
        return np.linalg.norm(pose[:3] + c @ R.T - a, axis=1)

    def batch(poses):
        R = rotation(poses[:, 3], poses[:, 4], poses[:, 5])              # (k, 3, 3)
        return np.linalg.norm(poses[:, None, :3] + np.einsum("kij,lj->kli", R, c) - a[None], axis=2)

    return single, batch


def per_call(fn, args, repeats=1):
    start = time.process_time()
    for _ in range(repeats):
        for arg in args:
            fn(*arg)
    return (time.process_time() - start) / (repeats * len(args))


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--emit", action="store_true", help="time a tree emitted afresh instead of generated/")
    args = parser.parse_args(argv)
    model = load_model(MODEL)
    with tempfile.TemporaryDirectory() as scratch:
        tree = GENERATED
        if args.emit:
            tree = Path(scratch) / "tree"
            write_tree(render_tree([build_unit(MODEL)]), tree)
        timings = {level: c_timings(tree, flags, scratch) for level, flags in LEVELS.items()}
    c = timings["-O2"]
    poses = trajectory()
    single, batch = numpy_ik(model)
    lengths = batch(poses)
    numpy_single = per_call(lambda p: single(p), [(p,) for p in poses[:1000]]) * 1e9
    start = time.process_time()
    for _ in range(20):
        batch(poses)
    numpy_batch = (time.process_time() - start) / (20 * len(poses)) * 1e9
    closure = loop_closure_function(model)
    rootfinder = rootfinder_casadi(closure, model, "fk_rootfinder")
    warm = [(lengths[k], poses[k - 1]) for k in range(1, 400)]
    casadi_us = per_call(lambda q, g: rootfinder(q, g), warm) * 1e6
    python_us = per_call(lambda q, g: newton(model, q, g), warm) * 1e6
    error = max(np.max(np.abs(np.array(rootfinder(q, g)).ravel() - poses[k + 1])) for k, (q, g) in enumerate(warm))
    print(f"{MODEL}: one run, {len(poses)} poses of a 1 kHz 6-DOF trajectory, C from {tree.name}/, "
          f"load average {os.getloadavg()[0]:.1f} (CPU time)")
    fast = timings["-O3 -march=native"]
    print(f"IK  generated C -O2      {c['ik_ns']:9.1f} ns/pose   (target <= 100 ns: "
          f"{'met' if c['ik_ns'] <= 100 else 'not met'})")
    print(f"IK  generated C -O3 -march=native {fast['ik_ns']:9.1f} ns/pose")
    print(f"IK  floor: 3 sin + 3 cos alone (-O2) {c['trig_ns']:9.1f} ns/pose")
    print(f"IK  NumPy per pose       {numpy_single:9.1f} ns/pose   C is {numpy_single / c['ik_ns']:7.1f}x faster")
    print(f"IK  NumPy batch of 4000  {numpy_batch:9.1f} ns/pose   C is {numpy_batch / c['ik_ns']:7.1f}x faster")
    print(f"FK  generated C -O2, warm {c['fk_warm_ns'] / 1e3:8.3f} us/solve  (target <= 2 us: "
          f"{'met' if c['fk_warm_ns'] <= 2000 else 'not met'}), {c['fk_warm_iterations']:.2f} Newton iterations, "
          f"round-trip error {c['fk_round_trip_error']:.1e}")
    print(f"FK  generated C -O3 -march=native, warm {fast['fk_warm_ns'] / 1e3:8.3f} us/solve")
    print(f"FK  CasADi rootfinder    {casadi_us:9.3f} us/solve  C is {casadi_us * 1e3 / c['fk_warm_ns']:7.1f}x "
          f"faster (round-trip error {error:.1e})")
    print(f"FK  Python damped Newton {python_us:9.3f} us/solve  C is {python_us * 1e3 / c['fk_warm_ns']:7.1f}x faster")


if __name__ == "__main__":
    main()
