"""Caller-owned C structs (controller state and configuration) declared once, in Python.

One :class:`CStruct` is the single description from which the generated header's ``typedef
struct`` (template macro ``c_struct`` in ``templates/c/macros.jinja``), the manifest's
``state_layout`` / ``structs`` entries and the ctypes mirror
(:func:`symrep.runtime.structs.ctypes_structure`) are all produced.
"""

from dataclasses import dataclass

# C scalar types a field may have (pointers are written "double *")
SCALARS = ("double", "float", "int", "long", "double *")


@dataclass(frozen=True)
class Dim:
    """An array dimension: the C expression the header prints and its value."""

    text: str
    value: int


@dataclass(frozen=True)
class Field:
    """One member: ``ctype name[dims...];  /* doc */``.

    Parameters
    ----------
    name : str
    ctype : str
        One of :data:`SCALARS` or the name of another :class:`CStruct` declared before it.
    dims : tuple of Dim or int
        Array dimensions, outermost first (an int is printed as itself).
    doc : str
        Unit and meaning, printed as the member's comment.
    """

    name: str
    ctype: str
    dims: tuple = ()
    doc: str = ""

    def __post_init__(self):
        if self.ctype not in SCALARS and not self.ctype.isidentifier():
            raise ValueError(f"{self.name}: C type must be one of {SCALARS} or a struct name")
        object.__setattr__(self, "dims", tuple(d if isinstance(d, Dim) else Dim(str(int(d)), int(d))
                                               for d in self.dims))

    def shape(self):
        """Array dimensions as integers."""
        return [d.value for d in self.dims]

    def layout(self):
        """The declaration with every dimension as a number (the manifest's ``state_layout``)."""
        dims = "".join(f"[{n}]" for n in self.shape())
        space = "" if self.ctype.endswith("*") else " "
        return f"{self.ctype}{space}{self.name}{dims}"


@dataclass(frozen=True)
class CStruct:
    """A ``typedef struct { ... } name;`` with its members in order."""

    name: str
    fields: tuple

    def __post_init__(self):
        names = [f.name for f in self.fields]
        if len(set(names)) != len(names):
            raise ValueError(f"{self.name}: duplicate member names {names}")

    def layout(self):
        """``["double memory[1000]", "int head"]``: the manifest's ``state_layout``."""
        return [f.layout() for f in self.fields]

    def manifest(self):
        """The machine-readable description the ctypes mirror is built from (the manifest lists
        these in declaration order: a struct may contain the ones before it)."""
        return {"name": self.name,
                "fields": [{"name": f.name, "type": f.ctype, "shape": f.shape()} for f in self.fields]}
