"""Model kinds: what symrep does with a model file of each kind (derive, check, emit).

The kind is the ``[model] kind`` field of a model file; its parser is in
:mod:`symrep.models.loading`. Each entry here names the generic code of the kind: the quantities
``symrep derive`` prints, the obligations ``symrep check --model`` runs and the emission units
``symrep emit MODEL`` writes. No paper lives here: applications (:mod:`symrep.application`) choose
which shipped models of a kind they check and emit.
"""

from dataclasses import dataclass
from pathlib import Path
from typing import Callable

from symrep.errors import ModelError
from symrep.models import load_model


@dataclass(frozen=True)
class ModelKind:
    """The generic code of one model kind (callables take a model reference: name or path).

    Attributes
    ----------
    name : str
        The ``[model] kind`` value.
    describe : callable
        ``describe(model_ref, numeric=False) -> ({quantity: sympy object}, {parameter: value})``.
    obligations : callable
        ``obligations(model_ref) -> [Obligation]``: the structural claims checked for any model.
    emission_units : callable
        ``emission_units(model_ref) -> EmitUnit | [EmitUnit]``: what ``symrep emit MODEL`` writes.
        With ``precisions`` beyond double it also takes ``precision=``; when ``selectable``,
        ``functions=`` (short names; :func:`symrep.codegen.selection.select`).
    precisions : tuple of str
        Scalar types its C can be emitted in (``symrep emit --precision``).
    selectable : bool
        Whether its functions can be selected (``symrep emit --functions``).
    """

    name: str
    describe: Callable
    obligations: Callable
    emission_units: Callable
    precisions: tuple = ("double",)
    selectable: bool = False


# Imported lazily so that loading a model or starting the CLI does not derive anything.
def _serial_chain():
    # Both routes of a serial chain (symbolic parameters, or numbers folded for long, tilted,
    # prismatic or driven chains) dispatch on the model inside these functions.
    from symrep.codegen.units.serial_chain import build_unit
    from symrep.codegen.units.serial_robot import describe
    from symrep.proofs.serial_chain import obligations
    return describe, obligations, build_unit


def _nonlinear_class():
    from symrep.codegen.units.nonlinear_class import build_unit
    from symrep.control.nonlinear_repetitive.describe import describe
    from symrep.proofs.nonlinear_class import obligations
    return describe, obligations, build_unit


def _motion_simulator():
    from symrep.codegen.units.motion_simulator import build_unit
    from symrep.mechanics.motion_simulator_describe import describe
    from symrep.proofs.motion_simulator import obligations
    return describe, obligations, build_unit


def _platform_mechanism():
    from symrep.codegen.units.platform_mechanism import build_units
    from symrep.kinematics.platform_describe import describe
    from symrep.proofs.platform_mechanism import obligations
    return describe, obligations, build_units


def _lazy(loader, index):
    def call(*args, **kwargs):
        return loader()[index](*args, **kwargs)
    return call


def _kind(name, loader, **options):
    return ModelKind(name, _lazy(loader, 0), _lazy(loader, 1), _lazy(loader, 2), **options)


KINDS = {kind.name: kind for kind in (
    _kind("serial_chain", _serial_chain, precisions=("double", "single"), selectable=True),
    _kind("nonlinear_class", _nonlinear_class, precisions=("double", "single")),
    _kind("motion_simulator", _motion_simulator, precisions=("double", "single"), selectable=True),
    _kind("platform_mechanism", _platform_mechanism),
)}


def model_reference(model):
    """A model reference (shipped name or path) for a name, a path or a loaded model object."""
    if isinstance(model, (str, Path)):
        return model
    path = getattr(model, "path", None)
    if not isinstance(path, (str, Path)):
        raise ModelError("model", "must be a shipped model name, a model file path or a loaded model",
                         type(model).__name__)
    return path


def kind_of(model_ref):
    """The :class:`ModelKind` of a model (shipped name or TOML path), validating the model."""
    model = load_model(model_ref)
    if model.kind not in KINDS:
        raise ModelError("model.kind", f"must be one of {sorted(KINDS)}", model.kind, str(model.path))
    return KINDS[model.kind]


def emission_units(model_ref, precision="double", functions=None):
    """The :class:`~symrep.codegen.unit.EmitUnit` list of one model, from its kind (what ``symrep
    emit MODEL`` writes), in ``precision``, only ``functions`` (and what they call) when given.

    Raises
    ------
    ModelError
        If the model is invalid or symrep emits no C for its kind.
    SymrepError
        If the kind has no such precision or no function selection.
    """
    from symrep.codegen.selection import unit_options   # here: importing codegen loads SymPy
    kind = kind_of(model_ref)
    options = unit_options(f"model kind {kind.name}", precision, functions, kind.precisions, kind.selectable)
    built = kind.emission_units(model_ref, **options)
    return list(built) if isinstance(built, (list, tuple)) else [built]
