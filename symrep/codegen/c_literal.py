"""The one formatter of numbers written into generated C: a double as the shortest decimal that
reads back as the same double (Python's ``repr``), which is a valid C99 floating literal."""

import math


def c_number(value):
    """``value`` as a C99 double literal, e.g. ``0.001``, ``1e-05``, ``324.0``.

    Raises
    ------
    ValueError
        For NaN or infinity (no C literal; the caller's input is out of range).
    """
    number = float(value)
    if not math.isfinite(number):
        raise ValueError(f"{value!r}: only finite numbers have a C literal")
    text = repr(number)
    return text if any(c in text for c in ".e") else f"{text}.0"
