"""Manifest description of a stateful C call (controller init/step/reset), argument by argument.

Stateless functions are described by their ports alone (``int f(const double *in..., double
*out...)``); a controller call mixes a caller-owned state struct, a configuration struct, doubles
passed by value and optional pointers. :func:`call` records exactly that, so that a consumer of
``manifest.json`` (the fuzz harness in ``tests/test_generated_fuzz.py``) can drive every call
without code of its own per function.
"""


def arg(name, role, *, size=1, by_value=False, nullable=False, example=None, c_type=None):
    """One argument of a C call.

    Parameters
    ----------
    name : str
        Parameter name in the C prototype.
    role : {"state", "config", "in", "out"}
        ``state``: pointer to the caller-owned state struct ``c_type``; ``config``: pointer to a
        const configuration struct ``c_type`` (``example`` names a const instance in the library);
        ``in`` / ``out``: ``size`` doubles read / written.
    size : int
        Number of doubles (``in`` and ``out``).
    by_value : bool
        ``in`` only: one double passed by value rather than a pointer.
    nullable : bool
        The pointer may be NULL (optional output or limit).
    example : list of float or str, optional
        Valid values for an ``in`` argument (a call with every argument at its example succeeds),
        or the name of a valid const instance for a ``config``.
    c_type : str, optional
        Struct type of a ``state`` or ``config`` argument.
    """
    entry = {"name": name, "role": role}
    if role in ("in", "out"):
        entry["size"] = int(size)
    if by_value:
        entry["by_value"] = True
    if nullable:
        entry["nullable"] = True
    if example is not None:
        entry["example"] = example if isinstance(example, str) else [float(x) for x in example]
    if c_type is not None:
        entry["c_type"] = c_type
    return entry


def call(c_symbol, role, *args):
    """A call: ``role`` is ``init`` (fills the state from the other arguments), ``step``,
    ``reset`` or ``query`` (reads the state); ``args`` from :func:`arg`, in prototype order."""
    return {"c_symbol": c_symbol, "role": role, "args": list(args)}
