"""The Jinja environment over the top-level ``templates/`` folder (StrictUndefined: a missing
template variable is an error, never an empty string in generated code)."""

from functools import lru_cache
from pathlib import Path

import jinja2

from symrep.codegen.c_strings import c_string_literal

TEMPLATE_DIR = Path(__file__).resolve().parents[2] / "templates"


@lru_cache(maxsize=None)
def environment():
    """The shared environment; templates are addressed as ``c/unit.c.jinja`` etc."""
    if not TEMPLATE_DIR.is_dir():
        raise FileNotFoundError(f"templates folder not found at {TEMPLATE_DIR} "
                                "(symrep must be installed editable from its source tree)")
    env = jinja2.Environment(
        loader=jinja2.FileSystemLoader(str(TEMPLATE_DIR)),
        undefined=jinja2.StrictUndefined,
        keep_trailing_newline=True,
        trim_blocks=True,
        lstrip_blocks=True,
        autoescape=False,
    )
    env.filters["c_string"] = c_string_literal
    return env


def render(template_name, **context):
    """Render one template with ``context``."""
    return environment().get_template(template_name).render(**context)
