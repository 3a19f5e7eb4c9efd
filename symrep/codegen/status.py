"""Status codes returned by every generated C function (0 = ok). Single source for header and docs."""

from dataclasses import dataclass

from symrep.errors import SymrepError


@dataclass(frozen=True)
class Status:
    """One status code: C macro name, value and meaning."""

    name: str
    value: int
    meaning: str


STATUSES = (
    Status("SYMREP_OK", 0, "success; outputs written"),
    Status("SYMREP_ERR_NONFINITE_INPUT", 1, "an input element is NaN or infinite; outputs untouched"),
    Status("SYMREP_ERR_DOMAIN", 2, "input outside the function's valid domain (e.g. unreachable pose); "
           "outputs untouched"),
    Status("SYMREP_ERR_SINGULAR", 3, "singular configuration: a determinant or divisor that must be nonzero "
           "(or positive) is not; outputs untouched"),
    Status("SYMREP_ERR_NONFINITE_OUTPUT", 4, "a result overflowed to NaN/Inf; outputs untouched"),
    Status("SYMREP_ERR_NOT_CONVERGED", 5, "an iterative solve did not converge; outputs untouched"),
    Status("SYMREP_ERR_ARGUMENT", 6, "invalid argument (null pointer, parameter out of range); state untouched"),
)
BY_NAME = {s.name: s for s in STATUSES}


def status_name(code):
    """The macro name of a status ``code`` returned by generated C (``"unknown status N"`` if none)."""
    status = _BY_VALUE.get(code)
    return status.name if status else f"unknown status {code}"


def status_meaning(code):
    """The documented meaning of a status ``code`` (``"not a symrep status"`` if none)."""
    status = _BY_VALUE.get(code)
    return status.meaning if status else "not a symrep status"


def raise_for_status(code, what):
    """Raise :class:`~symrep.errors.SymrepError` ``"<what>: <NAME>"`` unless ``code`` is SYMREP_OK."""
    if code != 0:
        raise SymrepError(f"{what}: {status_name(code)}")


_BY_VALUE = {s.value: s for s in STATUSES}
