"""The recorded error of the single-precision (float) functions against the double ones, which the
manifest quotes per function, and the closed-loop effect of the float controllers on the
reproductions. The measurements themselves are :mod:`symrep.runtime.precision_error` (per function,
on the emulated Cortex-M4F) and the applications' ``single_precision`` modules (closed loops, host);
``bench/bench_cortex_m4.py --write-precision`` stores them here.

``RECORDED`` is symrep/codegen/data/single_precision.json.
"""

import json
from pathlib import Path

RECORDED = Path(__file__).resolve().parent / "data" / "single_precision.json"


def recorded():
    """The recorded measurement, ``{function: {...}}`` (empty when never measured)."""
    return json.loads(RECORDED.read_text())["functions"] if RECORDED.is_file() else {}


def recorded_closed_loop():
    """The recorded closed-loop effect, ``{loop: {...}}`` (empty when never measured)."""
    return json.loads(RECORDED.read_text()).get("closed_loop", {}) if RECORDED.is_file() else {}


def write(result, steps, closed_loop=None):
    """Store a measurement in RECORDED (deterministic JSON); ``closed_loop`` maps a loop's name to
    its figures (:func:`symrep.simulation.precision_effect.tracking_difference` and the case)."""
    RECORDED.parent.mkdir(exist_ok=True)
    document = {"method": "normwise relative error of float (Cortex-M4F, qemu) vs double (host), "
                          f"{steps} samples per function over the documented ranges "
                          "(symrep.runtime.target_test_data)",
                "functions": {k: {f: (float(f"{v:.3g}") if isinstance(v, float) else v)
                                  for f, v in entry.items()} for k, entry in sorted(result.items())},
                "closed_loop": dict(sorted((closed_loop or {}).items()))}
    RECORDED.write_text(json.dumps(document, indent=2, sort_keys=True) + "\n")
