"""The Jinja environment over the top-level ``templates/`` folder (StrictUndefined: a missing
template variable is an error, never an empty string in generated code).

From the source tree (or an editable install) the templates are ``<repo>/templates``; a wheel ships
them inside the package as ``symrep/templates`` (the build hook in ``setup.py``)."""

from functools import lru_cache
from pathlib import Path

import jinja2

from symrep.codegen.c_literal import c_number

_PACKAGED = Path(__file__).resolve().parents[1] / "templates"   # installed from a wheel
_SOURCE = Path(__file__).resolve().parents[2] / "templates"     # the source tree
TEMPLATE_DIR = _PACKAGED if _PACKAGED.is_dir() else _SOURCE


@lru_cache(maxsize=None)
def environment():
    """The shared environment; templates are addressed as ``c/unit.c.jinja`` etc."""
    if not TEMPLATE_DIR.is_dir():
        raise FileNotFoundError(f"templates folder not found (looked in {_PACKAGED} and {_SOURCE}): "
                                "reinstall symrep (the wheel ships them as symrep/templates)")
    env = jinja2.Environment(
        loader=jinja2.FileSystemLoader(str(TEMPLATE_DIR)),
        undefined=jinja2.StrictUndefined,
        keep_trailing_newline=True,
        trim_blocks=True,
        lstrip_blocks=True,
        autoescape=False,
    )
    env.filters["c_number"] = c_number   # every number a template writes into C
    return env


def render(template_name, **context):
    """Render one template with ``context``."""
    return environment().get_template(template_name).render(**context)
