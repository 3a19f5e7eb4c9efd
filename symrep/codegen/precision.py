"""The recorded error of the single-precision (float) functions against the double ones, which the
manifest quotes per function. The measurement itself (on the emulated Cortex-M4F) is
:mod:`symrep.runtime.precision_error`; ``bench/bench_cortex_m4.py --write-precision`` stores it here.

``RECORDED`` is symrep/codegen/data/single_precision.json.
"""

import json
from pathlib import Path

RECORDED = Path(__file__).resolve().parent / "data" / "single_precision.json"


def recorded():
    """The recorded measurement, ``{function: {...}}`` (empty when never measured)."""
    return json.loads(RECORDED.read_text())["functions"] if RECORDED.is_file() else {}


def write(result, steps):
    """Store a measurement in RECORDED (deterministic JSON)."""
    RECORDED.parent.mkdir(exist_ok=True)
    document = {"method": "normwise relative error of float (Cortex-M4F, qemu) vs double (host), "
                          f"{steps} samples per function over the documented ranges "
                          "(symrep.runtime.target_test_data)",
                "functions": {k: {f: (float(f"{v:.3g}") if isinstance(v, float) else v)
                                  for f, v in entry.items()} for k, entry in sorted(result.items())}}
    RECORDED.write_text(json.dumps(document, indent=2, sort_keys=True) + "\n")
