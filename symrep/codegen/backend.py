"""The backend protocol: what turns an emission unit's stateless functions into files, and the two
backends symrep has (C99 through Jinja templates, CasADi serialised functions).

A backend has a ``name``, the ``template_folder`` of its templates under ``templates/`` (``None``
when it writes no text templates) and ``render_unit(unit) -> Rendered``. :func:`symrep.codegen.emit.render_tree`
runs every backend of :data:`BACKENDS` on every unit.
"""

from dataclasses import dataclass, field
from typing import Protocol

from symrep import __version__
from symrep.codegen.c_backend import lower
from symrep.codegen.casadi_backend import casadi_function, serialized
from symrep.codegen.templates import render


@dataclass
class Rendered:
    """A backend's output for one unit: ``files`` (relative path -> text or bytes) and ``functions``
    (backend-specific records the manifest lists, e.g. the C backend's lowered functions)."""

    files: dict
    functions: list = field(default_factory=list)


class Backend(Protocol):
    """What :func:`symrep.codegen.emit.render_tree` needs of a backend."""

    name: str
    template_folder: str | None

    def render_unit(self, unit) -> Rendered:
        """The files of one :class:`~symrep.codegen.unit.EmitUnit`."""


def banner_context(filename, origin, op_count=None):
    """Template variables of templates/c/banner.jinja for one generated file."""
    return {"filename": filename, "origin": origin, "version": __version__, "op_count": op_count}


class CBackend:
    """C99: CSE'd statements from :func:`symrep.codegen.c_backend.lower`, laid out by
    ``templates/c/unit.{h,c}.jinja`` into ``c/<unit>.{h,c}``."""

    name = "c"
    template_folder = "c"

    def render_unit(self, unit):
        lowered = [lower(spec) for spec in unit.functions]
        total_ops = sum(f.op_count for f in lowered)
        header = f"{unit.name}.h"
        context = {
            "unit": unit, "functions": lowered, "header": header,
            "guard": f"SYMREP_{unit.name.upper()}_H",
            "parameters": sorted((k, repr(v)) for k, v in unit.parameters.items()),
        }
        files = {
            f"c/{header}": render(f"{self.template_folder}/unit.h.jinja", **context,
                                  **banner_context(header, unit.origin, total_ops)),
            f"c/{unit.name}.c": render(f"{self.template_folder}/unit.c.jinja", **context,
                                       **banner_context(f"{unit.name}.c", unit.origin, total_ops)),
        }
        return Rendered(files, lowered)


class CasadiBackend:
    """CasADi: each function as a serialised ``casadi.Function`` in ``casadi/<function>.casadi``."""

    name = "casadi"
    template_folder = None

    def render_unit(self, unit):
        return Rendered({f"casadi/{spec.name}.casadi": serialized(casadi_function(spec))
                         for spec in unit.functions})


C = CBackend()
CASADI = CasadiBackend()
# Every unit goes through every backend, in this order.
BACKENDS = (C, CASADI)
