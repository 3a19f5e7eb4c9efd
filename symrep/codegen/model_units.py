"""The emission units of one model: the first catalog unit whose model is of the same kind."""

import importlib
from pathlib import Path

from symrep.codegen.catalog import UNITS
from symrep.errors import ModelError
from symrep.models import load_model


def model_reference(model):
    """A model reference (shipped name or path) for a name, a path or a loaded model object."""
    if isinstance(model, (str, Path)):
        return model
    path = getattr(model, "path", None)
    if not isinstance(path, (str, Path)):
        raise ModelError("model", "must be a shipped model name, a model file path or a loaded model",
                         type(model).__name__)
    return path


def units_for_model(model):
    """The :class:`~symrep.codegen.unit.EmitUnit` list of ``model``, as ``symrep emit`` derives them.

    The unit builder is the one the catalog uses for the shipped model of the same kind (the first
    such entry), applied to ``model``.

    Raises
    ------
    ModelError
        If no catalog unit derives models of this kind.
    """
    reference = model_reference(model)
    kind = load_model(reference).kind
    for _, module, default_ref in UNITS:
        if default_ref is not None and load_model(default_ref).kind == kind:
            built = importlib.import_module(module).build_unit(reference)
            return list(built) if isinstance(built, (list, tuple)) else [built]
    raise ModelError("model.kind", "must be a kind symrep emits C for", kind)
