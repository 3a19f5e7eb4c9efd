"""A proof obligation, its verdict, and how one is discharged (timed, never raising).

Status vocabulary (also the JSON of ``symrep check --json``):

``proved``               the claim holds: its residual is exactly zero / its certificate checks.
``refuted``              the claim fails: the residual is not zero / an exact counterexample (reported).
``undecided``            neither: the reason is given (certificate not found, or the claim was only
                         checked exactly at finitely many points, which is evidence, not proof).
``refuted-as-expected``  an erratum: the paper's printed claim, known wrong, confirmed wrong;
                         a companion obligation proves the corrected statement.
``error``                the check could not decide (exception, or an erratum that unexpectedly held).
"""

import time
from dataclasses import dataclass, field
from typing import Callable

PROVED, REFUTED, REFUTED_AS_EXPECTED, ERROR = "proved", "refuted", "refuted-as-expected", "error"
UNDECIDED = "undecided"
PASSING = (PROVED, REFUTED_AS_EXPECTED)


@dataclass(frozen=True)
class Verdict:
    """Outcome of one exact check: ``holds`` and, when it does not, the residual left over.

    ``decided=False`` means the check neither proved nor refuted the claim (``detail`` says why).
    """

    holds: bool
    residual: str = "0"
    detail: str = ""
    decided: bool = True


@dataclass(frozen=True)
class Obligation:
    """A named claim about a model and the exact check that decides it.

    Parameters
    ----------
    name : str
        Stable identifier, e.g. ``Mdot_minus_2C_skew``.
    model : str
        Model or paper the claim is about, e.g. ``scara``.
    statement : str
        The claim in words, citing the paper's equation numbers.
    check : callable
        No-argument function returning a :class:`Verdict`.
    erratum : bool
        True when this is a printed claim expected to be false.
    """

    name: str
    model: str
    statement: str
    check: Callable[[], Verdict]
    erratum: bool = False


@dataclass
class ObligationResult:
    """A discharged obligation, as reported by ``symrep check``."""

    name: str
    model: str
    status: str
    seconds: float
    statement: str
    residual: str = "0"
    detail: str = ""
    extra: dict = field(default_factory=dict)

    def as_json(self):
        """The JSON record: name, model, status, seconds, plus statement/residual/detail."""
        return {"name": self.name, "model": self.model, "status": self.status,
                "seconds": round(self.seconds, 6), "statement": self.statement,
                "residual": self.residual, "detail": self.detail}


def discharge(obligation):
    """Run ``obligation.check`` and classify the outcome; exceptions become ``error``."""
    start = time.perf_counter()
    try:
        verdict = obligation.check()
    except Exception as exc:  # a proof check must report, not crash the whole run
        return ObligationResult(obligation.name, obligation.model, ERROR, time.perf_counter() - start,
                                obligation.statement, detail=f"{type(exc).__name__}: {exc}")
    seconds = time.perf_counter() - start
    if obligation.erratum:
        status = REFUTED_AS_EXPECTED if not verdict.holds else ERROR
        detail = verdict.detail if not verdict.holds else "printed claim was expected false but holds"
    elif not verdict.decided:
        status, detail = UNDECIDED, verdict.detail
    else:
        status, detail = (PROVED if verdict.holds else REFUTED), verdict.detail
    return ObligationResult(obligation.name, obligation.model, status, seconds, obligation.statement,
                            verdict.residual, detail)
