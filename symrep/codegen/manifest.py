"""``generated/manifest.json``: every generated function, its ABI and where it came from."""

import json

import casadi
import sympy

from symrep import __version__
from symrep.codegen.precision import recorded, recorded_closed_loop
from symrep.codegen.status import STATUSES


def _port(port):
    record = {"name": port.name, "shape": list(port.shape), "layout": port.layout(),
              "unit": port.unit, "description": port.description}
    if port.example is not None:
        record["example"] = [float(v) for v in port.example]
    if port.range is not None:
        record["range"] = [[float(low), float(high)] for low, high in port.range]
    return record


def spec_entry(spec, model, unit_name, header=None):
    """Manifest record of the ABI of one function described by a FunctionSpec of ``model``, in the
    unit ``unit_name``: ports, conditions, files (``header`` defaults to the unit's)."""
    return {
        "name": spec.name, "c_symbol": spec.name, "model": model, "unit": unit_name,
        "header": header or f"c/{unit_name}.h", "casadi_file": f"casadi/{spec.name}.casadi",
        "doc": spec.doc, "inputs": [_port(p) for p in spec.inputs],
        "outputs": [_port(p) for p in spec.outputs],
        "conditions": [{"status": c.status, "message": c.message} for c in spec.conditions],
        "precision": spec.precision,
    }


def function_entry(unit, lowered):
    """Manifest record of one lowered function (with the measured error of its single-precision
    version when there is one, see symrep.codegen.precision)."""
    spec = lowered.spec
    measured = recorded().get(spec.name)
    return {**({"single_precision_error": measured} if measured else {}),
            **spec_entry(spec, unit.model, unit.name), "op_count": lowered.op_count, "op_split": lowered.op_split}


def manifest_text(units_lowered, files=(), renamed_from=None):
    """The manifest as deterministic JSON text, from ``[(unit, [LoweredFunction])]``.

    ``files`` are the relative paths of every file of the tree: the list symrep reads back on the
    next emit to know which files in the folder are its own (symrep.codegen.files). With
    ``renamed_from`` (new name -> former name), that mapping under the key of that name.
    """
    document = {
        "files": sorted(set(files)),
        "generator": {"symrep": __version__, "sympy": sympy.__version__, "casadi": casadi.__version__},
        "status_codes": {s.name: {"value": s.value, "meaning": s.meaning} for s in STATUSES},
        "models": {unit.model: {"origin": unit.origin, "parameters": unit.parameters}
                   for unit, _ in units_lowered},
        "functions": [function_entry(unit, f) for unit, lowered in units_lowered for f in lowered],
        "single_precision_error": {"method": "symrep.codegen.precision (bench/bench_cortex_m4.py "
                                   "--write-precision)", "functions": recorded(),
                                   "closed_loop": recorded_closed_loop()},
        "units": {unit.name: {"model": unit.model, "header": f"c/{unit.name}.h",
                              "source": f"c/{unit.name}.c", **unit.extra_manifest}
                  for unit, _ in units_lowered},
    }
    if renamed_from:
        document["renamed_from"] = dict(renamed_from)
    return json.dumps(document, indent=2, sort_keys=True) + "\n"
