"""symrep: derive, prove and emit the models and controllers of three published control designs.

A generic core that knows no paper -- ``models`` (kinds, validation), ``algebra``, ``mechanics``,
``kinematics``, ``control``, ``proofs``, ``codegen`` (CasADi and C backends), ``runtime`` (calling
generated code), ``simulation`` -- and one package per paper under ``apps`` that registers itself
through one :class:`symrep.application.Application` (see docs/architecture.md).

The public API (docs/python_api.md) is imported lazily on first use, so ``import symrep`` is cheap:
``symrep.load``, ``symrep.derive``, ``symrep.check``, ``symrep.emit``, ``symrep.compile`` and
``symrep.StatusError``.
"""

__version__ = "0.1.0"

# public name -> module defining it (imported on first attribute access, PEP 562)
_LAZY = {
    "load": "symrep.api", "derive": "symrep.api", "check": "symrep.api", "emit": "symrep.api",
    "Derivation": "symrep.api", "compile": "symrep.runtime.compiled", "CompiledModel": "symrep.runtime.compiled",
    "StatusError": "symrep.runtime.status_error", "SymrepError": "symrep.errors", "ModelError": "symrep.errors",
}
__all__ = sorted(_LAZY)


def __getattr__(name):
    if name in _LAZY:
        import importlib

        value = getattr(importlib.import_module(_LAZY[name]), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'symrep' has no attribute {name!r}")


def __dir__():
    return sorted(set(globals()) | set(_LAZY))
