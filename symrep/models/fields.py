"""Field validators for model files: each names the field and the valid range when it fails.

Every number of a model is bounded in magnitude (:data:`MAX_MAGNITUDE`, SI units, unless a field
states a tighter bound), so that no literal the code generators print can overflow or underflow a
C ``double``; names that become C identifiers follow :func:`identifier`; every table refuses keys
it does not know (:meth:`Problems.keys`). :class:`Problems` collects the failures of one load so
that one run reports them all (up to :data:`LIMIT`). The rules are listed in ``docs/models.md``.
"""

import difflib
import math
import re

import numpy as np

from symrep.errors import ModelError

MAX_MAGNITUDE = 1e6     # |x| of any model number in SI units (m, kg, kg m^2, N m, s, Hz, ...)
MIN_MAGNITUDE = 1e-12   # a nonzero model number is at least this large in magnitude
MAX_TEXT = 1000         # characters of a free-text field (description, source)
MAX_IDENTIFIER = 40     # characters of a name that becomes (part of) a C identifier
LIMIT = 20              # problems reported by one load before it stops looking
IDENTIFIER = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")
C_KEYWORDS = frozenset(
    "auto break case char const continue default do double else enum extern float for goto if "
    "inline int long register restrict return short signed sizeof static struct switch typedef "
    "union unsigned void volatile while _Bool _Complex _Imaginary".split())


class Problems:
    """The :class:`ModelError` s found while loading one file, raised together at the end.

    Parameters
    ----------
    source : str
        The file being loaded (named in every message).
    """

    def __init__(self, source):
        self.source, self.errors = source, []

    def add(self, error):
        """Record ``error`` (a ModelError, possibly carrying several); stop at :data:`LIMIT`."""
        self.errors.extend(error.errors)
        if len(self.errors) >= LIMIT:
            stop = ModelError("file", f"more problems not checked (stopped after {LIMIT})", None,
                              self.source)
            raise ModelError.combine(self.errors[:LIMIT] + [stop])

    def attempt(self, function, *args, **kwargs):
        """``function(*args, **kwargs)``, or None after recording the ModelError it raised."""
        try:
            return function(*args, **kwargs)
        except ModelError as error:
            self.add(error)
            return None

    def get(self, table, key, path, validate, *args, **kwargs):
        """Validate ``table[key]`` with ``validate(value, path, *args, source=..., **kwargs)``.

        Returns None (recording why) when it is missing or invalid, and None silently when
        ``table`` itself is None (its own failure is recorded already).
        """
        if table is None:
            return None
        return self.attempt(lambda: validate(require(table, key, path, self.source), path, *args,
                                             source=self.source, **kwargs))

    def table(self, parent, key, path, allowed, vocabulary=()):
        """``parent[key]`` checked to be a table with only ``allowed`` keys, or None."""
        if parent is None:
            return None
        value = self.attempt(require, parent, key, path, self.source)
        if value is None:
            return None
        if not isinstance(value, dict):
            self.add(ModelError(path, "must be a table", value, self.source))
            return None
        self.keys(value, allowed, path, vocabulary)
        return value

    def keys(self, table, allowed, path, vocabulary=()):
        """Record every key of ``table`` not in ``allowed``, with a difflib suggestion taken from
        ``allowed`` first, then from ``vocabulary`` (the other keys of this model kind)."""
        where = path or "the top level"
        for key in table:
            if key in allowed:
                continue
            close = (difflib.get_close_matches(str(key), sorted(allowed), n=1)
                     or difflib.get_close_matches(str(key), sorted(set(vocabulary)), n=1))
            hint = f" (did you mean {close[0]!r}?)" if close else ""
            rule = f"unknown key (allowed: {sorted(allowed)})"
            self.add(ModelError(f"{path}.{key}" if path else str(key), rule, None, self.source,
                                message=f"unknown key {str(key)!r} in {where} of {self.source}{hint}; "
                                        f"allowed keys: {', '.join(sorted(allowed))}"))

    def raise_if_any(self):
        """Raise the collected problems as one :class:`ModelError` (one per line)."""
        if self.errors:
            raise ModelError.combine(self.errors)


def require(table, key, path, source=None):
    """Return ``table[key]`` or raise :class:`ModelError` naming the missing field."""
    if not isinstance(table, dict):
        raise ModelError(path.rsplit(".", 1)[0] or path, "must be a table", table, source)
    if key not in table:
        raise ModelError(f"{path}", "is required but missing", None, source)
    return table[key]


def number(value, path, *, minimum=None, strict=False, maximum=MAX_MAGNITUDE, source=None):
    """Validate a finite real number with ``|x| <= maximum``, optionally bounded below
    (``strict`` for ``> minimum``); a nonzero value must be at least :data:`MIN_MAGNITUDE`."""
    bound = ""
    if minimum is not None:
        bound = f" {'>' if strict else '>='} {minimum:g}"
    rule = f"must be a finite number{bound}, 0 or {MIN_MAGNITUDE:g} <= |x| <= {maximum:g}"
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ModelError(path, rule, value, source)
    if isinstance(value, int) and abs(value) > maximum:   # before float(): 10**400 overflows it
        raise ModelError(path, rule, value, source)
    if not math.isfinite(value) or abs(value) > maximum or 0 < abs(value) < MIN_MAGNITUDE:
        raise ModelError(path, rule, value, source)
    if minimum is not None and (value <= minimum if strict else value < minimum):
        raise ModelError(path, rule, value, source)
    return float(value)


def vector(value, path, length, source=None, **bounds):
    """Validate a list of ``length`` finite numbers and return it as a tuple of floats."""
    rule = f"must be a list of {length} finite numbers"
    if not isinstance(value, (list, tuple)) or len(value) != length:
        shown = value if not isinstance(value, (list, tuple)) else f"a list of {len(value)}"
        raise ModelError(path, rule, shown, source)
    problems = Problems(source)
    items = [problems.attempt(number, v, f"{path}[{i}]", source=source, **bounds)
             for i, v in enumerate(value)]
    problems.raise_if_any()
    return tuple(items)


def inertia_tensor(value, path, source=None):
    """Validate a rotational inertia about the centre of mass: 3x3, symmetric, positive definite.

    Also enforces the triangle inequalities of principal moments (Ixx + Iyy >= Izz, ...), which
    every physical rigid body satisfies; pinocchio's ``Inertia`` accepts unphysical tensors.
    """
    rule = "must be a 3x3 list of finite numbers"
    if not isinstance(value, (list, tuple)) or len(value) != 3:
        raise ModelError(path, rule, value, source)
    problems = Problems(source)
    rows = [problems.attempt(vector, row, f"{path}[{i}]", 3, source) for i, row in enumerate(value)]
    problems.raise_if_any()
    tensor = np.array(rows)
    if not np.array_equal(tensor, tensor.T):
        raise ModelError(path, "must be symmetric", rows, source)
    principal = np.linalg.eigvalsh(tensor)
    if principal[0] <= 0.0:
        raise ModelError(path, "must be positive definite (all principal moments > 0)", rows, source)
    a, b, c = principal
    if a + b < c * (1 - 1e-12):
        raise ModelError(path, "principal moments must satisfy the triangle inequality", rows, source)
    return tuple(tuple(r) for r in rows)


def text(value, path, source=None):
    """Validate a non-empty free-text string of at most :data:`MAX_TEXT` characters (templates
    escape it; this only bounds it)."""
    rule = f"must be a non-empty string of at most {MAX_TEXT} characters"
    if not isinstance(value, str) or not value.strip() or len(value) > MAX_TEXT:
        shown = value if not isinstance(value, str) else value[:60]
        raise ModelError(path, rule, shown, source)
    return value


def identifier(value, path, source=None):
    """Validate a name that becomes (part of) a C identifier or a file name.

    Rule: ``[A-Za-z_][A-Za-z0-9_]*``, at most :data:`MAX_IDENTIFIER` characters, not a C99
    keyword, and not reserved by C (a leading ``__`` or ``_`` + capital letter).
    """
    rule = (f"must be a C identifier: [A-Za-z_][A-Za-z0-9_]*, at most {MAX_IDENTIFIER} characters, "
            "not a C keyword, not starting with '__' or '_' + capital")
    if (not isinstance(value, str) or not IDENTIFIER.fullmatch(value) or len(value) > MAX_IDENTIFIER
            or value in C_KEYWORDS or value.startswith("__") or re.match(r"_[A-Z]", value)):
        raise ModelError(path, rule, value if not isinstance(value, str) else value[:60], source)
    return value
