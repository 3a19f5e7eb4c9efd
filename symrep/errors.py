"""Exception types shared by every layer of symrep."""


class SymrepError(Exception):
    """Base class of every error symrep raises on purpose (the CLI prints these without a trace)."""


class ModelError(SymrepError, ValueError):
    """A model file or parameter violates a rule.

    Parameters
    ----------
    field : str
        Dotted path of the offending field, e.g. ``joints[1].link.mass``.
    rule : str
        The rule it breaks, phrased as the valid range, e.g. ``must be a finite number > 0``.
    value : object, optional
        The value found (``None`` when the field is missing).
    source : str, optional
        File the field was read from.
    message : str, optional
        The whole message, when the ``field in source: rule`` form does not read well.
    """

    def __init__(self, field, rule, value=None, source=None, *, message=None):
        self.field, self.rule, self.value, self.source = field, rule, value, source
        where = f" in {source}" if source else ""
        shown = repr(value)
        found = "" if value is None else f" (got {shown if len(shown) <= 200 else shown[:197] + '...'})"
        super().__init__(message or f"{field}{where}: {rule}{found}")
        self.errors = [self]   # every problem of one load; see :meth:`combine`

    @classmethod
    def combine(cls, errors):
        """One error carrying several: ``errors`` holds them all, ``str`` gives one per line.

        ``field``, ``rule``, ``value`` and ``source`` are those of the first problem, so callers
        that look at one field keep working.
        """
        flat = [e for error in errors for e in error.errors]
        if len(flat) == 1:
            return flat[0]
        first = flat[0]
        combined = cls(first.field, first.rule, first.value, first.source,
                       message="\n".join(str(e) for e in flat))
        combined.errors = flat
        return combined


class DomainError(SymrepError, ValueError):
    """An input lies outside the domain where a derived function is valid (e.g. unreachable pose)."""


class NotProvedError(SymrepError):
    """A check ended without proving what was asked, or had nothing to check (e.g. ``symrep check
    --name`` matching no obligation, a derivation past its time budget): exit code 1."""
