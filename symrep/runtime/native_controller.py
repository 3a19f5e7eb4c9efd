"""Generated stateful controllers called from Python: the ctypes mirror of their caller-owned
structs, built from the manifest's description (which the unit wrote from its one
:class:`symrep.codegen.c_struct.CStruct` declaration), and one base class that checks every
mirrored struct's ``sizeof`` against the library's own when it loads."""

import ctypes

from symrep.codegen.status import raise_for_status, status_name
from symrep.errors import SymrepError
from symrep.runtime.native import GENERATED, load_library, manifest

_SCALARS = {"double": ctypes.c_double, "float": ctypes.c_float, "int": ctypes.c_int,
            "long": ctypes.c_long,
            "double *": ctypes.POINTER(ctypes.c_double)}
DOUBLE_P = ctypes.POINTER(ctypes.c_double)
_REALS = {"double": ctypes.c_double, "single": ctypes.c_float}


def ctypes_structures(described):
    """``{name: ctypes.Structure}`` for the manifest's ``structs`` (``[{name, fields: [{name, type,
    shape}]}]`` in declaration order: a struct may contain the ones before it)."""
    types = {}
    for struct in described:
        struct_name, fields = struct["name"], []
        for member in struct["fields"]:
            base = types.get(member["type"]) or _SCALARS.get(member["type"])
            if base is None:
                raise SymrepError(f"{struct_name}.{member['name']}: unknown C type {member['type']!r}")
            for size in reversed(member["shape"]):
                base = base * size
            fields.append((member["name"], base))
        types[struct_name] = type(struct_name, (ctypes.Structure,), {"_fields_": fields})
    return types


def pointer(array):
    """``double *`` of a contiguous float64 array (``None`` stays NULL)."""
    return None if array is None else array.ctypes.data_as(DOUBLE_P)


class NativeController:
    """Base of the Python views of a generated controller unit.

    Parameters
    ----------
    unit : str
        The unit's name in the manifest; its ``controller`` entry lists ``structs`` (the struct
        descriptions), ``sizes`` (struct name -> C function returning its ``sizeof``) and
        ``state_struct``.
    generated_dir : path, optional
        The generated tree (built with its Makefile when needed).

    Raises
    ------
    SymrepError
        If the unit has no controller, or a mirrored struct's size differs from the library's.
    """

    def __init__(self, unit, generated_dir=GENERATED):
        units = manifest(generated_dir)["units"]
        if unit not in units or "controller" not in units[unit]:
            raise SymrepError(f"{unit}: no generated controller in {generated_dir}")
        self.entry = units[unit]["controller"]
        self.library = load_library(generated_dir)
        self.types = ctypes_structures(self.entry["structs"])
        for struct_name, function in self.entry["sizes"].items():
            size = getattr(self.library, function)
            size.restype, size.argtypes = ctypes.c_long, []
            if ctypes.sizeof(self.types[struct_name]) != size():
                raise SymrepError(f"{struct_name}: ctypes mirror has {ctypes.sizeof(self.types[struct_name])} "
                                  f"bytes, the generated library {size()} ({generated_dir})")
        self.state = self.types[self.entry["state_struct"]]()

    @property
    def real(self):
        """ctypes scalar of the controller's precision (``c_double``, or ``c_float`` for a unit
        emitted with ``--precision single``)."""
        return _REALS[self.entry.get("precision", "double")]

    def function(self, name, argtypes, restype=ctypes.c_int):
        """The library function ``name`` with its prototype declared."""
        fn = getattr(self.library, name)
        fn.argtypes, fn.restype = argtypes, restype
        return fn

    @staticmethod
    def check(status, what):
        """Raise :class:`SymrepError` naming ``what`` and the status unless it is SYMREP_OK."""
        raise_for_status(status, what)

    @staticmethod
    def status(code):
        """The status name of a return code."""
        return status_name(code)
