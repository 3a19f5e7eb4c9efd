"""Typed, ranged ``--param KEY=VALUE`` settings of a reproduction: each application declares its
keys once as :class:`Param` objects and :func:`parse_params` validates the strings against them
(an error names the key and its valid range; unknown keys are refused)."""

import math
from dataclasses import dataclass

from symrep.errors import SymrepError

KINDS = ("int", "float", "choice", "floats", "pairs", "text")


@dataclass(frozen=True)
class Param:
    """One setting.

    Parameters
    ----------
    key : str
    kind : {"int", "float", "choice", "floats", "pairs", "text"}
        ``floats``: comma-separated numbers; ``pairs``: comma-separated ``A/B`` pairs; ``text``:
        any non-empty string (a model reference, an address), checked by the consumer.
    default : object
        The value when the key is not given (``None``: the consumer decides).
    low, high : float, optional
        Inclusive range of numbers (each number of ``floats`` and ``pairs``).
    positive : bool
        Numbers must be > 0 (for ``floats`` and ``pairs`` and any kind with no ``low``).
    choices : tuple of str
        Allowed values of a ``choice``.
    doc : str
        What the setting means (shown with the range in errors and ``--help``).
    """

    key: str
    kind: str
    default: object = None
    low: float = None
    high: float = None
    positive: bool = False
    choices: tuple = ()
    doc: str = ""

    def __post_init__(self):
        if self.kind not in KINDS:
            raise ValueError(f"{self.key}: kind must be one of {KINDS}")

    def rule(self):
        """The valid values in words, e.g. ``an integer in [1, 100]``."""
        span = f" in [{self.low:g}, {self.high:g}]" if self.low is not None else (" > 0" if self.positive else "")
        return {
            "int": f"an integer{span}", "float": f"a finite number{span}",
            "choice": "one of " + ", ".join(self.choices),
            "floats": f"comma-separated numbers{span}", "pairs": f"comma-separated A/B pairs of numbers{span}",
            "text": "a non-empty string",
        }[self.kind]

    def _number(self, text, cast=float):
        value = cast(text)
        if not math.isfinite(value):
            raise ValueError(text)
        if self.low is not None and not self.low <= value <= self.high:
            raise ValueError(text)
        if self.positive and not value > 0:
            raise ValueError(text)
        return value

    def parse(self, text):
        """The typed value of ``text``; ``ValueError`` when it is out of range."""
        if self.kind == "int":
            return self._number(text, int)
        if self.kind == "float":
            return self._number(text)
        if self.kind == "choice":
            if text not in self.choices:
                raise ValueError(text)
            return text
        if self.kind == "floats":
            return tuple(self._number(item) for item in text.split(","))
        if self.kind == "pairs":
            pairs = tuple(tuple(self._number(x) for x in item.split("/")) for item in text.split(","))
            if not all(len(pair) == 2 for pair in pairs):
                raise ValueError(text)
            return pairs
        if not text:
            raise ValueError(text)
        return text


def describe(declared):
    """``{key: "rule (default ...): doc"}`` for help texts."""
    return {p.key: f"{p.rule()} (default {p.default!r}){': ' + p.doc if p.doc else ''}" for p in declared}


def parse_params(declared, given, where):
    """``{key: typed value}`` for every declared key (defaults filled in) from ``given``.

    Parameters
    ----------
    declared : sequence of Param
    given : dict of str to str
        The ``--param`` strings.
    where : str
        Prefix of error messages, e.g. ``"simulate hinf-pid"``.

    Raises
    ------
    SymrepError
        ``"<where>: --param KEY: must be <rule> (got 'VALUE')"``, or naming unknown keys.
    """
    by_key = {p.key: p for p in declared}
    unknown = sorted(set(given) - set(by_key))
    if unknown:
        raise SymrepError(f"{where}: unknown --param {unknown}; known: {sorted(by_key)}")
    values = {}
    for key, param in by_key.items():
        if key not in given:
            values[key] = param.default
            continue
        try:
            values[key] = param.parse(given[key])
        except ValueError:
            raise SymrepError(f"{where}: --param {key}: must be {param.rule()} "
                              f"(got {given[key]!r})") from None
    return values
