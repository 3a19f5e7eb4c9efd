"""The exception of a generated C function called from Python that returned a non-OK status.

It lives with the runtime, not in :mod:`symrep.errors`, because its message names the status from
the table of :mod:`symrep.codegen.status` (the bottom layer imports nothing of symrep)."""

from symrep.codegen.status import status_meaning, status_name
from symrep.errors import SymrepError


class StatusError(SymrepError):
    """A generated C function returned a non-OK status (raised by :func:`symrep.compile` functions).

    Parameters
    ----------
    function : str
        The C symbol, e.g. ``scara_forward_dynamics``.
    code : int
        The status value returned (see :data:`symrep.codegen.status.STATUSES`).
    inputs : dict of str to numpy.ndarray
        Copies of the inputs at the failing state (one row of a batch).
    index : int or None
        Row of the batch that failed first, or ``None`` for a single call.

    Attributes
    ----------
    status : str
        The status macro name, e.g. ``SYMREP_ERR_SINGULAR``.
    """

    def __init__(self, function, code, inputs, index=None):
        self.function, self.code, self.inputs, self.index = function, code, inputs, index
        self.status = status_name(code)
        where = "" if index is None else f" at batch index {index}"
        shown = ", ".join(f"{name}={_short(value)}" for name, value in inputs.items())
        super().__init__(f"{function}: {self.status} ({status_meaning(code)}){where}; inputs {shown}")


def _short(value):
    """An input array on one line, shortest round-trip digits (``numpy.ndarray.tolist`` reprs)."""
    return repr(value.tolist()) if hasattr(value, "tolist") else repr(value)
