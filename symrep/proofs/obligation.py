"""A proof obligation, its verdict, and how one is discharged (timed, never raising).

Status vocabulary (also the JSON of ``symrep check --json``):

``proved``               the claim holds: its residual is exactly zero / its certificate checks.
``refuted``              the claim fails: the residual is not zero / an exact counterexample (reported).
``undecided``            neither proved nor refuted, with the reason: the certificate was not found,
                         the claim was only checked exactly at finitely many (rational) points, which
                         is evidence, not proof (``Verdict(decided=False)``), or the check did not
                         finish within its time budget (detail "time budget: ...").
``refuted-as-expected``  an erratum: the paper's printed claim, known wrong, confirmed wrong;
                         a companion obligation proves the corrected statement.
``error``                the check could not decide (exception, or an erratum that unexpectedly held).

Time budget: :func:`discharge` runs a check under :func:`time_budget` when given one (``symrep
check`` gives :data:`DEFAULT_BUDGET` seconds unless ``--budget``).
In the main thread of a platform with ``signal.setitimer`` a SIGALRM raises a private exception
derived from BaseException, so that SymPy's own ``except Exception`` blocks cannot swallow it; this
interrupts Python-level loops (all of SymPy), not a single long C call. Elsewhere (another thread,
no setitimer) the check runs unbounded.
"""

import math
import signal
import threading
import time
from contextlib import contextmanager
from dataclasses import dataclass, field
from typing import Callable

PROVED, REFUTED, REFUTED_AS_EXPECTED, ERROR = "proved", "refuted", "refuted-as-expected", "error"
UNDECIDED = "undecided"
PASSING = (PROVED, REFUTED_AS_EXPECTED)
# s per obligation (symrep check --budget) and per derivation (derive). The slowest shipped
# obligation (Cv_structured_equals_christoffel) took 77 s on a loaded shared 2-core machine;
# 600 s leaves room for a slow CI runner and still ends a runaway computation.
DEFAULT_BUDGET = 600.0


class _BudgetExceeded(BaseException):
    """Raised by the SIGALRM handler of :func:`time_budget` (BaseException: not swallowed)."""


class BudgetExceeded(Exception):
    """A computation ran past its :func:`time_budget`; ``seconds`` is the budget."""

    def __init__(self, seconds):
        self.seconds = seconds
        super().__init__(f"time budget: not finished within {seconds:g} s")


def budget_enforceable():
    """True when :func:`time_budget` can interrupt (main thread, ``signal.setitimer`` exists)."""
    return hasattr(signal, "setitimer") and threading.current_thread() is threading.main_thread()


@contextmanager
def time_budget(seconds):
    """Run the body for at most ``seconds`` (> 0, finite); raise :class:`BudgetExceeded` past it.

    ``None`` means no budget. Off the main thread the body runs unbounded (see the module
    docstring). The previous SIGALRM handler is restored; nesting is not supported (an outer
    interval timer is cancelled).
    """
    if seconds is None or not budget_enforceable():
        yield
        return
    if not (isinstance(seconds, (int, float)) and math.isfinite(seconds) and seconds > 0):
        raise ValueError(f"time budget must be a finite number of seconds > 0 (got {seconds!r})")

    def on_alarm(signum, frame):
        raise _BudgetExceeded()

    previous = signal.signal(signal.SIGALRM, on_alarm)
    try:
        signal.setitimer(signal.ITIMER_REAL, seconds)
        try:
            yield
        finally:
            try:
                signal.setitimer(signal.ITIMER_REAL, 0)
            finally:
                signal.signal(signal.SIGALRM, previous)
    except _BudgetExceeded:
        raise BudgetExceeded(seconds) from None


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


def discharge(obligation, budget=None):
    """Run ``obligation.check`` within ``budget`` seconds (None: unbounded) and classify the
    outcome; exceptions become ``error``, running out of time ``undecided``."""
    start = time.perf_counter()
    try:
        with time_budget(budget):
            verdict = obligation.check()
    except BudgetExceeded as exc:
        return ObligationResult(obligation.name, obligation.model, UNDECIDED, time.perf_counter() - start,
                                obligation.statement, residual="?", detail=str(exc))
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
