"""Every emission unit of ``symrep emit --all``, in a fixed order (the order of the manifest)."""

import importlib

from symrep.errors import SymrepError

# (unit label, module exposing build_unit(model_ref) or build_unit(), model ref or None);
# build_unit returns one EmitUnit or a list of them (one C file pair each).
UNITS = [
    ("scara", "symrep.codegen.units.serial_chain", "scara"),
    ("motion_simulator", "symrep.codegen.units.motion_simulator", "motion_simulator"),
    ("seed002", "symrep.codegen.units.seed002_controller", "seed002_pendulum"),
    ("hinf_pid", "symrep.codegen.units.hinf_pid", None),
    ("seed000", "symrep.codegen.units.seed000_controller", "scara"),
]


def unit_labels():
    """Labels of all units, in emission order."""
    return [label for label, _, _ in UNITS]


def build_units(labels=None, model_overrides=None, precision="double", functions=None):
    """Build the :class:`~symrep.codegen.unit.EmitUnit` objects for ``labels`` (default all).

    ``precision`` "single" emits float code (only units whose module sets ``SUPPORTS_SINGLE``);
    ``functions`` selects functions (modules that set ``SELECTABLE``), with their dependencies."""
    overrides = model_overrides or {}
    units = []
    for label, module, model_ref in UNITS:
        if labels is not None and label not in labels:
            continue
        unit_module = importlib.import_module(module)
        options = {}
        if precision != "double":
            if not getattr(unit_module, "SUPPORTS_SINGLE", False):
                supported = [lab for lab, mod, _ in UNITS
                             if getattr(importlib.import_module(mod), "SUPPORTS_SINGLE", False)]
                raise SymrepError(f"--precision {precision}: unit {label} is double only "
                                  f"(single is available for {', '.join(supported)})")
            options["precision"] = precision
        if functions is not None:
            if not getattr(unit_module, "SELECTABLE", False):
                raise SymrepError(f"--functions: unit {label} has no function selection "
                                  "(available for scara and motion_simulator)")
            options["functions"] = functions
        ref = overrides.get(label, model_ref)
        built = unit_module.build_unit(ref, **options) if ref is not None \
            else unit_module.build_unit(**options)
        units.extend(built if isinstance(built, (list, tuple)) else [built])
    return units
