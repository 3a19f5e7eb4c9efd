"""The applications: one package per paper symrep reproduces, each registering one
:class:`symrep.application.Application` as its module attribute ``APPLICATION``.

The tuple below is the one list of applications (its order is the order of ``symrep emit --all``,
``symrep check`` and ``symrep demo``). Applications do not import each other; what two of them
share lives in the core.
"""

from importlib import import_module

MODULES = ("hinf_pid", "fuzzy_repetitive", "motion_simulator", "nonlinear_repetitive")

APPLICATIONS = tuple(import_module(f"{__name__}.{name}").APPLICATION for name in MODULES)
