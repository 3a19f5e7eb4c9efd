"""The Jinja environment over the top-level ``templates/`` folder (StrictUndefined: a missing
template variable is an error, never an empty string in generated code), and the filters through
which every piece of free text reaches generated files.

From the source tree (or an editable install) the templates are ``<repo>/templates``; a wheel ships
them inside the package as ``symrep/templates`` (the build hook in ``setup.py``).

Free text (a model's description, its file name, port descriptions, parameter reprs, anything a
model file can influence) is untrusted: written as is into a C comment, ``*/ int x = 42; /*``
would become live code. Every template prints such text through ``|c_comment``, which keeps it
inert in a C block comment, a Makefile comment and a C string literal alike.
"""

import re
from functools import lru_cache
from pathlib import Path

import jinja2

from symrep.codegen.c_literal import c_number
from symrep.codegen.c_strings import c_string_literal

_PACKAGED = Path(__file__).resolve().parents[1] / "templates"   # installed from a wheel
_SOURCE = Path(__file__).resolve().parents[2] / "templates"     # the source tree
TEMPLATE_DIR = _PACKAGED if _PACKAGED.is_dir() else _SOURCE

# Longest free text kept in one comment; longer text is cut and ends in COMMENT_ELLIPSIS.
COMMENT_MAX_LENGTH = 200
COMMENT_ELLIPSIS = "..."
_HEADER_NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_]*\.h")


def c_comment(text, max_length=COMMENT_MAX_LENGTH):
    """``text`` made inert inside a C comment, a Makefile comment or a C string literal.

    Kept: printable ASCII (0x20-0x7e) except the backslash and the double quote. Everything else
    becomes one space (newline, tab, other control characters) or ``?`` (non-ASCII). Then the
    comment delimiters ``*/`` and ``/*`` are split by a space, and ``??`` (the start of every C99
    trigraph, e.g. ``??/`` = backslash) becomes ``? ?``, repeatedly until none is left. Finally
    the text is cut to ``max_length`` characters (ellipsis included).

    Parameters
    ----------
    text : object
        Converted with ``str``.
    max_length : int
        Length cap of the result, >= len(COMMENT_ELLIPSIS).

    Returns
    -------
    str
        One line of safe text.
    """
    chars = []
    for ch in str(text):
        if ch in "\\":
            chars.append("/")
        elif ch == '"':
            chars.append("'")
        elif " " <= ch <= "~":
            chars.append(ch)
        elif ch.isspace() or ord(ch) < 0x20 or ord(ch) == 0x7f:
            chars.append(" ")
        else:
            chars.append("?")
    result = "".join(chars)
    if len(result) > max_length:
        result = result[:max_length - len(COMMENT_ELLIPSIS)] + COMMENT_ELLIPSIS
    previous = None
    while previous != result:
        previous = result
        result = result.replace("*/", "* /").replace("/*", "/ *").replace("??", "? ?")
    # Splitting can lengthen the text by a few characters; cut again (cutting never creates a
    # delimiter, since it only removes a suffix).
    if len(result) > max_length:
        result = result[:max_length - len(COMMENT_ELLIPSIS)] + COMMENT_ELLIPSIS
    return result


def c_header_name(name):
    """``name`` unchanged if it is a plain header file name (``identifier.h``), else ValueError.

    Header names go inside ``#include "..."``, where no escaping exists, so they are checked.
    """
    if not isinstance(name, str) or not _HEADER_NAME.fullmatch(name):
        raise ValueError(f"header name {name!r} must match {_HEADER_NAME.pattern}")
    return name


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
    env.filters["c_comment"] = c_comment
    env.filters["c_header_name"] = c_header_name
    env.filters["c_string"] = c_string_literal
    env.filters["c_number"] = c_number   # every number a template writes into C
    return env


def render(template_name, **context):
    """Render one template with ``context``."""
    return environment().get_template(template_name).render(**context)
