"""Write a model document (nested dicts and lists of numbers and strings) as TOML text.

Only what model files use: tables, arrays of tables, numbers (``repr``, which round-trips
binary64 exactly), strings (JSON escapes, valid TOML basic strings), lists of numbers or of
lists of numbers. Deterministic: the same document gives the same bytes.
"""

import json
import math


def _value(value):
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (int, float)):
        value = float(value)
        if not math.isfinite(value):
            raise ValueError(f"cannot write a non-finite number {value!r} to a model file")
        return repr(value + 0.0)   # no "-0.0"
    if isinstance(value, str):
        return json.dumps(value, ensure_ascii=True)
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_value(v) for v in value) + "]"
    raise TypeError(f"unsupported TOML value {type(value).__name__}")


def _table(lines, prefix, table, indent):
    scalars = {k: v for k, v in table.items() if not isinstance(v, dict)
               and not (isinstance(v, list) and v and isinstance(v[0], dict))}
    for key, value in scalars.items():
        lines.append(f"{indent}{key} = {_value(value)}")
    for key, value in table.items():
        if isinstance(value, dict):
            lines.append(f"{indent}[{prefix}{key}]")
            _table(lines, f"{prefix}{key}.", value, indent + "  ")


def toml_text(document, header=""):
    """TOML text of ``document`` (top level: tables and arrays of tables), after ``header`` comments."""
    lines = [f"# {line}".rstrip() for line in header.splitlines()]
    for key, value in document.items():
        if isinstance(value, dict):
            lines += ["", f"[{key}]"]
            _table(lines, f"{key}.", value, "")
        else:
            for item in value:
                lines += ["", f"[[{key}]]"]
                _table(lines, f"{key}.", item, "")
    return "\n".join(lines).lstrip("\n") + "\n"
