"""Benchmark: cost of the generated functions on an emulated Cortex-M4F, double vs single.

Per call, for SCARA M + C + g (``scara_dynamics``), the fuzzy repetitive controller step,
the H-infinity PID step, the motion simulator's IK, forward kinematics and forward dynamics (and
the other controllers): instructions executed on qemu-system-arm's mps2-an386 (counted exactly by a
TCG plugin, bench/harness/cortex_m4_count_plugin.c) and two cycle estimates, since QEMU models no
timing:

* ``core``: each executed instruction weighted by its Cortex-M4 TRM cycle count (FPU single ops 1,
  VDIV/VSQRT 14, loads 2, LDM/POP 1+N, branches 2-4, ...), i.e. zero-wait-state memory;
* ``fetch``: 6 cycles per 16 bytes of code executed, the sequential flash bandwidth of a 168 MHz
  STM32F4 at 5 wait states (128-bit line per 6 cycles). The generated code is long straight-line
  code, so the ART cache rarely helps; ``max(core, fetch)`` is the estimate used for the budget.

The baseline of the ratio column is the double version of the same function in the same run.
Budget: a 1 kHz loop on a 168 MHz Cortex-M4F has 168 000 cycles per sample; "fits" means the worst
call's estimate is under 50 % of it (margin for the rest of the loop: I/O, the plant interface).

Flash: each function's own text (``nm -S``) and the linked image (``size``); RAM: the image's
data + bss (the harness's stack use is not included).

Run: ``.venv/bin/python bench/bench_cortex_m4.py [--single-dir D] [--write-precision]``.
Writes out/bench/cortex_m4.json and prints the tables (docs/cortex_m4.md quotes them).
"""

import argparse
import json
import re
import subprocess
import sys
import time
from dataclasses import replace
from pathlib import Path

import numpy as np

from symrep.codegen import precision
from symrep.runtime import cortex_m4_run as target
from symrep.runtime import precision_error
from symrep.runtime import target_test_data as data
from symrep.runtime.native import GENERATED, build_library

HERE = Path(__file__).resolve().parent
OUT = HERE.parent / "out" / "bench" / "cortex_m4"
PLUGIN_SOURCE = HERE / "harness" / "cortex_m4_count_plugin.c"
# emitted in single precision: these models (by their kind) and application units
SINGLE_MODELS, SINGLE_UNITS = ("scara", "motion_simulator", "pendulum"), ("hinf_pid", "fuzzy_repetitive")
FUNCTIONS = ("scara_dynamics", "scara_forward_dynamics", "fuzzy_repetitive_step", "hinf_pid_step",
             "hinf_pid_torque", "motion_simulator_inverse_kinematics",
             "motion_simulator_forward_kinematics", "motion_simulator_forward_dynamics",
             "pendulum_controller_step")
CLOCK_HZ, LOOP_HZ, MARGIN = 168e6, 1e3, 0.5
FLASH_BYTES_PER_LINE, FLASH_CYCLES_PER_LINE = 16, 6
# Cortex-M4 TRM (r0p1) cycle counts; branches: taken 1 + P (P = pipeline refill, 1..3, taken 2).
_COST = {"ldr": 2, "ldrb": 2, "ldrh": 2, "ldrsb": 2, "ldrsh": 2, "ldrd": 3, "strd": 2,
         "vldr": 2, "vstr": 2, "vdiv": 14, "vsqrt": 14, "vmla": 3, "vmls": 3, "vnmla": 3,
         "vnmls": 3, "vfma": 3, "vfms": 3, "vfnma": 3, "vfnms": 3, "sdiv": 7, "udiv": 7,
         "b": 3, "bl": 4, "bx": 3, "blx": 4, "cbz": 2, "cbnz": 2}
_MULTIPLE = ("ldm", "ldmia", "ldmdb", "ldmfd", "pop", "stm", "stmia", "stmdb", "stmea", "push",
             "vldmia", "vldmdb", "vstmia", "vstmdb", "vpush", "vpop")
_CONDITIONS = ("eq", "ne", "cs", "cc", "hs", "lo", "mi", "pl", "vs", "vc", "hi", "ls", "ge",
               "lt", "gt", "le")
_LINE = re.compile(r"^\s*([0-9a-f]+):\s+(?:[0-9a-f]{4}\s?){1,2}\s+([a-z][\w.]*)\s*(.*)$")


def _registers(operands):
    count = 0
    for item in re.findall(r"\{([^}]*)\}", operands)[:1]:
        for part in item.split(","):
            part = part.strip()
            bounds = re.match(r"[a-z]+(\d+)-[a-z]+(\d+)", part)
            count += int(bounds.group(2)) - int(bounds.group(1)) + 1 if bounds else 1
    return count


def instruction_cost(mnemonic, operands):
    """Cycle weight of one instruction (see the module docstring)."""
    name = mnemonic.split(".")[0]
    if name in _MULTIPLE:
        return 1 + _registers(operands) + (3 if "pc" in operands else 0)
    if name in _COST:
        return _COST[name]
    if name[:-2] in _COST and name[-2:] in _CONDITIONS:
        return 2 if name[:-2] == "b" else _COST[name[:-2]]   # conditional: taken or not, 2 avg
    return 1


def weights(image, path):
    """Write the per-address weight file of ``image`` for the plugin."""
    listing = subprocess.run(["arm-none-eabi-objdump", "-d", str(image)], capture_output=True,
                             text=True, check=True).stdout
    with open(path, "w") as handle:
        for line in listing.splitlines():
            match = _LINE.match(line)
            if match:
                cost = instruction_cost(match.group(2), match.group(3))
                if cost != 1:
                    handle.write(f"{match.group(1)} {cost}\n")


def symbols(image):
    """``{name: (address, size)}`` of the image's functions."""
    listing = subprocess.run(["arm-none-eabi-nm", "-S", str(image)], capture_output=True, text=True,
                             check=True).stdout
    result = {}
    for line in listing.splitlines():
        fields = line.split()
        if len(fields) == 4 and fields[2] in "tT":
            result[fields[3]] = (int(fields[0], 16), int(fields[1], 16))
    return result


def stack_usage(generated_dir, build_dir):
    """``{function: bytes}``: each function's own stack frame (gcc -fstack-usage, Cortex-M4F flags)."""
    flags = subprocess.run(["make", "-s", "-C", str(generated_dir), "-pn"], capture_output=True,
                           text=True).stdout
    arm_flags = re.search(r"^ARM_FLAGS = (.*)$", flags, re.M).group(1).split()
    result = {}
    for source in sorted((Path(generated_dir) / "c").glob("*.c")):
        obj = build_dir / "stack" / (source.stem + ".o")
        obj.parent.mkdir(parents=True, exist_ok=True)
        subprocess.run(["arm-none-eabi-gcc", "-std=c99", "-O2", *arm_flags, "-fstack-usage",
                        f"-I{Path(generated_dir) / 'c'}", "-c", str(source), "-o", str(obj)], check=True)
        for line in obj.with_suffix(".su").read_text().splitlines():
            location, size, _ = line.split("\t")
            result[location.rsplit(":", 1)[-1]] = int(size)
    return result


def image_size(image):
    fields = subprocess.run(["arm-none-eabi-size", str(image)], capture_output=True, text=True,
                            check=True).stdout.splitlines()[1].split()
    return {"text": int(fields[0]), "data": int(fields[1]), "bss": int(fields[2])}


def build_plugin():
    OUT.mkdir(parents=True, exist_ok=True)
    plugin = OUT / "count_plugin.so"
    subprocess.run(["cc", "-O2", "-shared", "-fPIC", "-Wall", "-Wextra", "-Werror", "-o", str(plugin),
                    str(PLUGIN_SOURCE)], check=True)
    return plugin


def count(generated_dir, cases, build_dir, plugin):
    """Per case: arrays of (instructions, core cycles, bytes) per bracketed call, and the image."""
    build_dir.mkdir(parents=True, exist_ok=True)
    (build_dir / "cases.c").write_text(data.render_data(cases))
    image = target.build_image(generated_dir, build_dir / "cases.c", build_dir)
    weights(image, build_dir / "weights.txt")
    mark = symbols(image)["symrep_test_mark"][0]
    status, text = target.run_qemu(image, timeout=1200, extra=(
        "-plugin", f"{plugin},mark={mark:x},weights={build_dir / 'weights.txt'}", "-d", "plugin"))
    if status != 0:
        raise RuntimeError(text[-2000:])
    marks = np.array([[int(x) for x in line.split()[1:]] for line in text.splitlines()
                      if line.startswith("MARK ")])
    spans = marks[1::2] - marks[0::2]
    result, k = {}, 0
    for case in cases:
        calls = 1 if case.kind == "closed_loop" else case.steps
        result[case.name] = spans[k:k + calls]
        k += calls
    if k != len(spans):
        raise RuntimeError(f"{len(spans)} bracketed calls, expected {k}")
    return result, image


def emit_single(out):
    command = [sys.executable, "-m", "symrep.cli.main", "emit", *SINGLE_MODELS, "--precision", "single",
               "--out", str(out)]
    for unit in SINGLE_UNITS:
        command += ["--unit", unit]
    out.parent.mkdir(parents=True, exist_ok=True)   # emit creates the folder, not its parents
    subprocess.run(command, check=True)
    return out


def closed_loop_effects(single_dir):
    """The closed-loop effect of the float controllers on the reproductions (host, double plant)."""
    from symrep.apps.fuzzy_repetitive import single_precision as fuzzy_repetitive
    from symrep.apps.nonlinear_repetitive import single_precision as nonlinear_repetitive
    result = {f"fuzzy_repetitive_{case}": fuzzy_repetitive.closed_loop_effect(single_dir, case)
              for case in fuzzy_repetitive.CASES}
    result[nonlinear_repetitive.MODEL] = nonlinear_repetitive.closed_loop_effect(single_dir)
    return result


def summarise(spans, closed_loop_samples=None):
    insns, core, fetched = spans[:, 0], spans[:, 1], spans[:, 2]
    fetch = fetched / FLASH_BYTES_PER_LINE * FLASH_CYCLES_PER_LINE
    estimate = np.maximum(core, fetch)
    scale = closed_loop_samples or 1
    return {"instructions": float(np.mean(insns)) / scale, "instructions_min": int(insns.min()) // scale,
            "instructions_max": int(insns.max()) // scale, "core_cycles": float(np.mean(core)) / scale,
            "fetch_cycles": float(np.mean(fetch)) / scale, "cycles": float(np.mean(estimate)) / scale,
            "cycles_max": float(np.max(estimate)) / scale}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--single-dir", type=Path, help="a tree emitted with --precision single "
                        f"({', '.join(SINGLE_MODELS + SINGLE_UNITS)}); default: emit one into out/")
    parser.add_argument("--steps", type=int, default=5, help="calls per function (inputs differ)")
    parser.add_argument("--write-precision", action="store_true",
                        help="also measure single-vs-double errors (functions on the target, "
                        "closed loops on the host) and store them in "
                        f"{precision.RECORDED.relative_to(HERE.parent)}")
    args = parser.parse_args()
    target.require_tools()
    build_library(GENERATED)
    started = time.perf_counter()
    single_dir = args.single_dir or emit_single(OUT / "single")
    build_library(single_dir)
    plugin = build_plugin()
    cases = [c for c in data.default_cases(GENERATED, steps=args.steps) if c.name in FUNCTIONS]
    single_names = precision_error.single_functions(single_dir)
    single_cases = [replace(c, single=1) for c in cases if c.name in single_names]
    double_counts, double_image = count(GENERATED, cases, OUT / "double", plugin)
    single_counts, single_image = count(single_dir, single_cases, OUT / "single-build", plugin)
    sizes = {"double": symbols(double_image), "single": symbols(single_image)}
    stacks = {"double": stack_usage(GENERATED, OUT / "double"), "single": stack_usage(single_dir, OUT / "single-build")}
    rows = {}
    for case in cases:
        samples = case.steps if case.kind == "closed_loop" else None
        row = {"double": summarise(double_counts[case.name], samples)}
        if case.name in single_counts:
            row["single"] = summarise(single_counts[case.name], samples)
        for p in row:
            # the function and any clone gcc made of it (name.part.0, name.constprop.0)
            symbol = case.function or case.name
            row[p]["text_bytes"] = sum(size for name, (_, size) in sizes[p].items()
                                       if name == symbol or name.startswith(symbol + "."))
            row[p]["stack_bytes"] = stacks[p].get(symbol)
            # the worst call counts for a real-time loop (the fuzzy tuner runs once per period)
            row[p]["budget_fraction"] = row[p]["cycles_max"] / (CLOCK_HZ / LOOP_HZ)
            row[p]["fits_1khz"] = row[p]["budget_fraction"] < MARGIN
        rows[case.name] = row
    document = {"clock_hz": CLOCK_HZ, "loop_hz": LOOP_HZ, "margin": MARGIN, "functions": rows,
                "images": {"double": image_size(double_image), "single": image_size(single_image)},
                "seconds": time.perf_counter() - started}
    if args.write_precision:
        measured = precision_error.measure(GENERATED, single_dir, OUT / "precision")
        closed_loop = closed_loop_effects(single_dir)
        precision.write(measured, 200, closed_loop)
        document["precision"], document["closed_loop"] = measured, closed_loop
    (OUT.parent / "cortex_m4.json").write_text(json.dumps(document, indent=2, sort_keys=True) + "\n")
    print("| function | precision | instructions mean (min-max) | core cycles | fetch cycles | "
          "worst cycles | worst % of 1 kHz @ 168 MHz | fits (< 50 %) | cycles single/double | "
          "text bytes | stack bytes |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for name, row in rows.items():
        for p, r in row.items():
            ratio = r["cycles"] / row["double"]["cycles"]
            print(f"| {name}{' (per sample)' if name.endswith('_run') else ''} | {p} | "
                  f"{r['instructions']:.0f} ({r['instructions_min']}-{r['instructions_max']}) | "
                  f"{r['core_cycles']:.0f} | {r['fetch_cycles']:.0f} | {r['cycles_max']:.0f} | "
                  f"{100 * r['budget_fraction']:.2f} | "
                  f"{'yes' if r['fits_1khz'] else 'no'} | {ratio:.3f} | {r['text_bytes']} | "
                  f"{r['stack_bytes']} |")
    print("images:", document["images"])
    if args.write_precision:
        for name, entry in document["precision"].items():
            print(f"{name}: {entry}")
        for name, entry in document["closed_loop"].items():
            print(f"closed loop {name}: {entry}")


if __name__ == "__main__":
    main()
