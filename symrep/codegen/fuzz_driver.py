"""Fuzz driver for a generated C tree, built from ``manifest.json`` alone.

Every stateless function (``int f(const double *in..., double *out...)``, described by its ports)
and every stateful controller call (described argument by argument under a unit group's
``calls``, see :mod:`symrep.codegen.units.signature`) becomes one *callable* of the driver
``templates/c/fuzz_driver.c.jinja``; a function added to the manifest is fuzzed with no new code.
The driver's checks are written in the template; this module only lays out the arguments.
"""

import json
import subprocess
from pathlib import Path

from symrep.codegen.status import STATUSES
from symrep.codegen.templates import render

SANITIZE = ("-fsanitize=address,undefined", "-fno-sanitize-recover=all", "-fno-omit-frame-pointer")
STRICT = ("-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic")


def _stateless(entry):
    # an input port may carry a valid "example" (e.g. a solver's home pose): the ordinary calls
    # start from it, as for a controller call's arguments
    args = [{"name": p["name"], "role": "in", "size": _size(p["shape"]),
             **({"example": p["example"]} if "example" in p else {})} for p in entry["inputs"]]
    args += [{"name": p["name"], "role": "out", "size": _size(p["shape"])} for p in entry["outputs"]]
    return _normalised({"c_symbol": entry["c_symbol"], "role": "function", "args": args})


def _size(shape):
    size = 1
    for extent in shape:
        size *= int(extent)
    return size


def _normalised(call):
    """Fill the defaults of :func:`~symrep.codegen.units.signature.arg` the template relies on."""
    args = []
    for a in call["args"]:
        args.append({"size": 1, "by_value": False, "nullable": False, "example": None, "c_type": None,
                     **a})
    return {**call, "args": args}


def callables(manifest):
    """``(headers, [callable])`` of a parsed manifest: every stateless function (the manifest's
    ``functions`` and any unit group's port-described ``functions``) and every controller call.

    A stateful call other than ``init`` gets ``setup``: the group's ``init`` call, made with each
    argument at its example before the call under test; ``warmup`` is the group's ``step``.
    """
    headers = set()
    found = []
    for entry in manifest["functions"]:
        headers.add(entry["header"])
        found.append(_stateless(entry))
    for unit in manifest["units"].values():
        for group in unit.values():
            if not isinstance(group, dict):
                continue
            for entry in group.get("functions", []):
                if isinstance(entry, dict) and "inputs" in entry:
                    headers.add(entry["header"])
                    found.append(_stateless(entry))
            calls = [_normalised(c) for c in group.get("calls", [])]
            init = next((c for c in calls if c["role"] == "init"), None)
            step = next((c for c in calls if c["role"] == "step"), None)
            for c in calls:
                headers.add(group["header"])
                found.append({**c, "setup": init if c["role"] != "init" else None,
                              "warmup": step if c["role"] != "init" else None})
    for c in found:
        c.setdefault("setup", None)
        c.setdefault("warmup", None)
    return sorted(headers), sorted(found, key=lambda c: c["c_symbol"])


def driver_source(generated_dir):
    """The C text of the fuzz driver for the tree at ``generated_dir``."""
    manifest = json.loads((Path(generated_dir) / "manifest.json").read_text())
    headers, found = callables(manifest)
    return render("c/fuzz_driver.c.jinja", headers=[h.split("/", 1)[1] for h in headers],
                  callables=found, statuses=STATUSES)


def build(generated_dir, compiler, out_dir):
    """Render the driver into ``out_dir`` and compile it with the whole C tree under ASan + UBSan.

    Returns the path of the executable; raises ``subprocess.CalledProcessError`` on a build error.
    """
    generated_dir, out_dir = Path(generated_dir), Path(out_dir)
    source = out_dir / "fuzz_driver.c"
    source.write_text(driver_source(generated_dir))
    binary = out_dir / f"fuzz-{compiler}"
    sources = sorted(str(p) for p in (generated_dir / "c").glob("*.c"))
    subprocess.run([compiler, *STRICT, "-O1", "-g", *SANITIZE, f"-I{generated_dir / 'c'}",
                    str(source), *sources, "-lm", "-o", str(binary)],
                   check=True, capture_output=True, text=True)
    return binary


def run(binary, iterations, seed=1, timeout=600):
    """Run a built driver: ``(returncode, {c_symbol: [count per status value]}, stdout, stderr)``."""
    result = subprocess.run([str(binary), str(int(iterations)), str(int(seed))],
                            capture_output=True, text=True, timeout=timeout)
    counts = {}
    for line in result.stdout.splitlines():
        if line.startswith("counts "):
            fields = line.split()
            counts[fields[1]] = [int(x) for x in fields[2:]]
    return result.returncode, counts, result.stdout, result.stderr
