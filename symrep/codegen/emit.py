"""Render emission units into the generated tree: C files, CasADi files, Makefile, manifest."""

from symrep import __version__
from symrep.codegen.c_backend import lower
from symrep.codegen.casadi_backend import casadi_function, serialized
from symrep.codegen.manifest import manifest_text
from symrep.codegen.status import STATUSES
from symrep.codegen.templates import render


def banner_context(filename, origin, op_count=None):
    """Template variables of templates/c/banner.jinja for one generated file."""
    return {"filename": filename, "origin": origin, "version": __version__, "op_count": op_count}


def render_unit(unit):
    """``({relative path: content}, [LoweredFunction])`` for one :class:`EmitUnit`."""
    lowered = [lower(spec) for spec in unit.functions]
    total_ops = sum(f.op_count for f in lowered)
    header = f"{unit.name}.h"
    context = {
        "unit": unit, "functions": lowered, "header": header,
        "guard": f"SYMREP_{unit.name.upper()}_H",
        "parameters": sorted((k, repr(v)) for k, v in unit.parameters.items()),
    }
    files = {
        f"c/{header}": render("c/unit.h.jinja", **context, **banner_context(header, unit.origin, total_ops)),
        f"c/{unit.name}.c": render("c/unit.c.jinja", **context,
                                   **banner_context(f"{unit.name}.c", unit.origin, total_ops)),
    }
    for spec in unit.functions:
        files[f"casadi/{spec.name}.casadi"] = serialized(casadi_function(spec))
    files.update(unit.extra_files)
    return files, lowered


def render_tree(units, progress=None):
    """Every file of the generated tree for ``units`` (in memory; nothing is written here)."""
    files = {
        "c/symrep_common.h": render("c/symrep_common.h.jinja", statuses=STATUSES,
                                    **banner_context("symrep_common.h", "symrep/codegen/status.py")),
        "Makefile": render("make/Makefile.jinja", version=__version__),
    }
    # Imported here: cortex_m4_files imports banner_context from this module.
    from symrep.codegen.cortex_m4_files import target_files
    files.update(target_files())
    units_lowered = []
    for unit in units:
        unit_files, lowered = render_unit(unit)
        overlap = set(unit_files) & set(files)
        if overlap:
            raise ValueError(f"unit {unit.name} would overwrite {sorted(overlap)}")
        files.update(unit_files)
        units_lowered.append((unit, lowered))
        if progress is not None:
            progress(unit.name)
    files["manifest.json"] = manifest_text(units_lowered)
    return files
