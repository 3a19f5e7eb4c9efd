"""Every emission unit of ``symrep emit --all``, in a fixed order (the order of the manifest)."""

import importlib

# (unit label, module exposing build_unit(model_ref) or build_unit(), model ref or None);
# build_unit returns one EmitUnit or a list of them (one C file pair each).
UNITS = [
    ("scara", "symrep.codegen.units.serial_chain", "scara"),
    ("motion_simulator", "symrep.codegen.units.motion_simulator", "motion_simulator"),
    ("seed002", "symrep.codegen.units.seed002_controller", "seed002_pendulum"),
    ("hinf_pid", "symrep.codegen.units.hinf_pid", None),
    ("seed000", "symrep.codegen.units.seed000_controller", "scara"),
    # platform mechanisms (kind platform_mechanism); rotary_hexapod_6rss is emitted on demand
    # (build_unit("rotary_hexapod_6rss"): +30 s of derivation and CSE)
    ("hong_simulator", "symrep.codegen.units.platform_mechanism", "hong_simulator"),
    ("stewart_6ups", "symrep.codegen.units.platform_mechanism", "stewart_6ups"),
]


def unit_labels():
    """Labels of all units, in emission order."""
    return [label for label, _, _ in UNITS]


def build_units(labels=None, model_overrides=None):
    """Build the :class:`~symrep.codegen.unit.EmitUnit` objects for ``labels`` (default all)."""
    overrides = model_overrides or {}
    units = []
    for label, module, model_ref in UNITS:
        if labels is not None and label not in labels:
            continue
        builder = importlib.import_module(module).build_unit
        ref = overrides.get(label, model_ref)
        built = builder(ref) if ref is not None else builder()
        units.extend(built if isinstance(built, (list, tuple)) else [built])
    return units
