"""The one formatter of numbers written into generated C: a double as the shortest decimal that
reads back as the same double (Python's ``repr``), which is a valid C99 floating literal; in single
precision the float nearest to it, 9 significant digits (enough to read back as the same float) and
the F suffix."""

import math

import numpy as np


def c_number(value, precision="double"):
    """``value`` as a C99 literal, e.g. ``0.001``, ``1e-05``, ``324.0`` (double) or ``0.00100000005F``
    (``precision="single"``).

    Raises
    ------
    ValueError
        For NaN or infinity, or beyond float's range in single precision (no C literal; the
        caller's input is out of range).
    """
    number = float(value)
    if not math.isfinite(number):
        raise ValueError(f"{value!r}: only finite numbers have a C literal")
    if precision == "single":
        if abs(number) > float(np.finfo(np.float32).max):
            raise ValueError(f"{value!r}: beyond float's range (FLT_MAX 3.4e38)")
        text = f"{float(np.float32(number)):.9g}"
        return (text if any(c in text for c in ".e") else f"{text}.0") + "F"
    text = repr(number)
    return text if any(c in text for c in ".e") else f"{text}.0"
