"""symrep: derive, prove and emit the models and controllers of three published control designs.

The package reads as the pipeline:

``models`` (parameters as TOML data) -> ``mechanics`` / control derivations (SymPy)
-> ``proofs`` (exact symbolic obligations) -> ``codegen`` (CasADi and C backends)
-> ``generated/`` (the committed C library, CasADi functions and manifest)
-> ``runtime`` (the generated C called from Python).

The public API (docs/python_api.md) is imported lazily on first use, so ``import symrep`` is cheap:
``symrep.load``, ``symrep.derive``, ``symrep.check``, ``symrep.emit``, ``symrep.compile`` and
``symrep.StatusError``.
"""

__version__ = "0.1.0"

# public name -> module defining it (imported on first attribute access, PEP 562)
_LAZY = {
    "load": "symrep.api", "derive": "symrep.api", "check": "symrep.api", "emit": "symrep.api",
    "Derivation": "symrep.api", "compile": "symrep.runtime.compiled", "CompiledModel": "symrep.runtime.compiled",
    "StatusError": "symrep.errors", "SymrepError": "symrep.errors", "ModelError": "symrep.errors",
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
