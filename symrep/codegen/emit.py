"""Render emission units into the generated tree: C files, CasADi files, Makefile, manifest."""

from symrep import __version__
from symrep.codegen.backend import BACKENDS, C, banner_context
from symrep.codegen.cortex_m4_files import target_files
from symrep.codegen.manifest import manifest_text
from symrep.codegen.status import STATUSES
from symrep.codegen.templates import render

__all__ = ["banner_context", "render_tree", "render_unit"]


def render_unit(unit):
    """``({relative path: content}, [LoweredFunction])`` for one :class:`EmitUnit`: every backend's
    files, then the unit's own ``extra_files``."""
    files, lowered = {}, []
    for backend in BACKENDS:
        rendered = backend.render_unit(unit)
        files.update(rendered.files)
        if backend is C:
            lowered = rendered.functions
    files.update(unit.extra_files)
    return files, lowered


def render_tree(units, progress=None, renamed_from=None):
    """Every file of the generated tree for ``units`` (in memory; nothing is written here);
    ``renamed_from`` (new name -> former name) is recorded in the manifest when given."""
    files = {
        "c/symrep_common.h": render("c/symrep_common.h.jinja", statuses=STATUSES,
                                    **banner_context("symrep_common.h", "symrep/codegen/status.py")),
        "Makefile": render("make/Makefile.jinja", version=__version__),
        "symrep.pc": render("make/symrep.pc.jinja", version=__version__),
    }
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
    files["manifest.json"] = manifest_text(units_lowered, [*files, "manifest.json"], renamed_from)
    return files
