"""The one registry of applications: each paper symrep reproduces registers itself once through an
:class:`Application` (its models, obligations, emission units, reproduction and demo steps).

The core never imports an application; the list of applications is built by
:mod:`symrep.apps` (a fixed tuple of modules) and handed to the functions below by the CLI.
"""

from dataclasses import dataclass, field
from importlib import import_module
from typing import Callable

from symrep.errors import SymrepError
from symrep.kinds import emission_units, kind_of


def lazy(module, name, *bound):
    """A callable that imports ``module`` only when called and calls its ``name`` with ``bound``
    arguments first: applications register their heavy code this way, so that listing them (and
    ``symrep --help``) imports nothing of it."""
    def call(*args, **kwargs):
        return getattr(import_module(module), name)(*bound, *args, **kwargs)
    call.__qualname__ = f"{module}.{name}"
    return call


@dataclass(frozen=True)
class DemoStep:
    """One step of ``symrep demo``: ``run(progress) -> [(what, result)]`` summary rows."""

    title: str
    run: Callable


@dataclass(frozen=True)
class Application:
    """One paper's reproduction, registered once.

    Attributes
    ----------
    name : str
        Python name of the application package, e.g. ``fuzzy_repetitive``; the CLI name is the
        same with dashes (:attr:`cli_name`).
    title : str
        One line: what the application reproduces.
    citation : str
        The paper in full: authors, title, venue, year.
    docs : str
        The documentation page, relative to the repository root.
    models : tuple of str
        Shipped models of this application (TOML files under ``symrep/apps/<name>/models/``).
    checked_models : tuple of str
        Models whose kind obligations ``symrep check`` runs by default.
    emitted_models : tuple of str
        Models whose kind units ``symrep emit --all`` writes into the committed tree.
    obligations : callable or None
        ``obligations() -> [Obligation]``: the paper's own claims (no model file needed).
    units : callable or None
        ``units() -> [EmitUnit]``: the application's own emission units (controllers, loops).
    unit_precisions : tuple of str
        Scalar types ``units`` can emit (``symrep emit --unit NAME --precision``); beyond double,
        ``units`` takes ``precision=``.
    simulate : callable or None
        ``simulate(out_dir=None, params=None, progress=no_progress) -> dict``, the document of
        ``symrep simulate <cli_name>`` (see :mod:`symrep.cli.simulate`).
    demo : tuple of DemoStep
        Steps of ``symrep demo``.
    aliases : tuple of str
        Former CLI names, still accepted (hidden).
    renamed_from : dict
        New name -> former name of the application's C symbols, files and models (the manifest
        records it; docs/renames.md lists it).
    """

    name: str
    title: str
    citation: str
    docs: str
    models: tuple = ()
    checked_models: tuple = ()
    emitted_models: tuple = ()
    obligations: Callable | None = None
    units: Callable | None = None
    unit_precisions: tuple = ("double",)
    simulate: Callable | None = None
    demo: tuple = ()
    aliases: tuple = ()
    renamed_from: dict = field(default_factory=dict)

    @property
    def cli_name(self):
        """The name on the command line, e.g. ``fuzzy-repetitive``."""
        return self.name.replace("_", "-")


def obligations(applications, models=None):
    """Proof obligations: of ``models`` (names or paths, by their kind) when given; otherwise of
    every application's checked models followed by every application's own obligations."""
    if models:
        return [o for ref in models for o in kind_of(ref).obligations(ref)]
    result = [o for app in applications for ref in app.checked_models for o in kind_of(ref).obligations(ref)]
    for app in applications:
        if app.obligations is not None:
            result.extend(app.obligations())
    return result


def committed_units(applications):
    """``[(label, build)]`` of the committed tree: every emitted model's kind units (label = model
    name), then every application's own units (label = application name), in registry order."""
    entries = [(ref, lambda ref=ref: emission_units(ref))
               for app in applications for ref in app.emitted_models]
    entries += [(app.name, app.units) for app in applications if app.units is not None]
    return entries


def build_units(entries, progress=None):
    """The :class:`~symrep.codegen.unit.EmitUnit` objects of ``[(label, build)]`` entries (a build
    returns one unit or several); ``progress(label)`` once per entry, not per unit."""
    units = []
    for label, build in entries:
        built = build()
        units.extend(built if isinstance(built, (list, tuple)) else [built])
        if progress is not None:
            progress(label)
    return units


def build_committed_units(applications, progress=None):
    """The :class:`~symrep.codegen.unit.EmitUnit` objects of ``symrep emit --all``."""
    return build_units(committed_units(applications), progress)


def find(applications, name):
    """The application called ``name`` (CLI name, Python name or a former alias)."""
    for app in applications:
        if name in (app.name, app.cli_name, *app.aliases):
            return app
    raise SymrepError(f"must be one of {[a.cli_name for a in applications]} (got {name!r})")


def renames(applications):
    """New name -> former name over every application (sorted by new name)."""
    merged = {}
    for app in applications:
        merged.update(app.renamed_from)
    return dict(sorted(merged.items()))
