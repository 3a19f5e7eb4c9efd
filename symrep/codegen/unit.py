"""An emission unit: the functions of one model that go into one C file pair."""

from dataclasses import dataclass, field


@dataclass
class EmitUnit:
    """Functions derived from one model, emitted as ``c/<name>.{c,h}`` and ``casadi/<fn>.casadi``.

    Parameters
    ----------
    name : str
        File stem and prefix of every C symbol, e.g. ``scara``.
    model : str
        Model name.
    origin : str
        Where it was derived from, for the banner (e.g. ``model scara (symrep/models/data/scara.toml)``).
    description : str
        One line for the header comment.
    functions : list of FunctionSpec
        Stateless functions, lowered by the C backend and translated by the CasADi backend.
    parameters : dict
        Parameter name -> value compiled in (manifest and header).
    extra_files : dict
        Relative path -> text of further generated files (stateful controllers rendered from their
        own templates); they are written, listed and staleness-checked like the rest.
    extra_manifest : dict
        Further manifest entries of this unit (e.g. controller state structs).
    includes : tuple of str
        Headers (file names in ``c/``) that the unit's header includes: the declarations of
        functions rendered from the unit's own templates (``extra_files``) that callers expect
        next to its generated ones (e.g. the composed platform inverse and forward dynamics).
    """

    name: str
    model: str
    origin: str
    description: str
    functions: list
    parameters: dict
    extra_files: dict = field(default_factory=dict)
    extra_manifest: dict = field(default_factory=dict)
    includes: tuple = ()
