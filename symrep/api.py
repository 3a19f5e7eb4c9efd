"""The public Python API: load, derive, check, emit and compile a model (docs/python_api.md).

Every name here is re-exported lazily by :mod:`symrep` (``symrep.load``, ``symrep.compile``, ...), so
``import symrep`` stays fast and imports neither SymPy nor CasADi until a function is called.
"""

import fnmatch
from dataclasses import dataclass
from pathlib import Path

from symrep.models import load_model


def load(model):
    """Load and validate a model.

    Parameters
    ----------
    model : str or pathlib.Path
        A shipped model name (``symrep.models.available_models()``), a path to a TOML model file
        or a path to a URDF file (a serial chain read by pinocchio).

    Returns
    -------
    object
        The validated model, e.g. :class:`symrep.models.serial_chain.SerialChain`.

    Raises
    ------
    symrep.errors.ModelError
        Naming the offending field and its valid range.

    Examples
    --------
    >>> import symrep
    >>> arm = symrep.load("scara")
    >>> arm.name, arm.kind, arm.nq
    ('scara', 'serial_chain', 2)
    """
    return load_model(model)


@dataclass(frozen=True)
class Derivation:
    """A model's symbolic quantities, as ``symrep derive`` prints them.

    Attributes
    ----------
    model : str
        The model's name.
    quantities : dict of str to sympy.Matrix
        E.g. ``"M(q)"``, ``"C(q, v)"``, ``"g(q)"`` for a serial chain.
    parameters : dict of str to float
        Parameter symbol name -> value.
    """

    model: str
    quantities: dict
    parameters: dict


def derive(model, numeric=False):
    """Derive a model symbolically.

    Parameters
    ----------
    model : str, pathlib.Path or model object
        As for :func:`load` (or a model it returned).
    numeric : bool, optional
        Substitute the parameter values (default: keep them as symbols).

    Returns
    -------
    Derivation

    Examples
    --------
    >>> import symrep
    >>> d = symrep.derive("scara")
    >>> sorted(d.quantities)
    ['C(q, v)', 'M(q)', 'g(q)', 'tau_f(v)']
    >>> d.quantities["M(q)"].shape
    (2, 2)
    """
    from symrep.kinds import kind_of, model_reference

    reference = model_reference(model)
    loaded = load_model(reference)
    quantities, parameters = kind_of(reference).describe(reference, numeric=numeric)
    return Derivation(loaded.name, quantities, parameters)


def check(model=None, name=None):
    """Discharge the proof obligations of ``model`` (default: every shipped model and paper claim).

    Parameters
    ----------
    model : str, pathlib.Path or model object, optional
        Only this model's obligations.
    name : str, optional
        Only obligations whose name matches this glob pattern.

    Returns
    -------
    list of symrep.proofs.obligation.ObligationResult
        One per obligation, with ``status`` (``"proved"``, ``"refuted as expected"``, ``"undecided"``,
        ...), ``seconds`` and ``detail``.

    Examples
    --------
    >>> import symrep
    >>> [(r.name, r.status) for r in symrep.check("scara", name="M_symmetric")]
    [('M_symmetric', 'proved')]
    """
    from symrep.application import obligations as obligations_of
    from symrep.apps import APPLICATIONS
    from symrep.kinds import model_reference
    from symrep.proofs.obligation import discharge

    obligations = obligations_of(APPLICATIONS, None if model is None else [model_reference(model)])
    if name is not None:
        obligations = [o for o in obligations if fnmatch.fnmatch(o.name, name)]
    return [discharge(o) for o in obligations]


def emit(model, out):
    """Emit a model's C library, CasADi functions, Makefile and manifest into ``out``.

    Everything is rendered in memory first and each file written atomically (as ``symrep emit``).

    Parameters
    ----------
    model : str, pathlib.Path, model object or None
        The model to emit; ``None`` emits every unit (the committed ``generated/`` tree).
    out : str or pathlib.Path
        Output folder (created if missing).

    Returns
    -------
    list of str
        The relative paths written, sorted.

    Examples
    --------
    >>> import symrep, tempfile
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     written = symrep.emit("scara", folder)
    >>> [p for p in written if p.startswith("c/")]
    ['c/scara.c', 'c/scara.h', 'c/symrep_common.h']
    """
    from symrep.application import build_committed_units, renames
    from symrep.apps import APPLICATIONS
    from symrep.codegen.emit import render_tree
    from symrep.codegen.files import write_tree
    from symrep.kinds import emission_units, model_reference

    if model is None:
        files = render_tree(build_committed_units(APPLICATIONS), renamed_from=renames(APPLICATIONS))
    else:
        files = render_tree(emission_units(model_reference(model)))
    write_tree(files, Path(out))
    return sorted(files)
