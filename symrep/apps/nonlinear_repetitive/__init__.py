"""Repetitive control for a class of nonlinear systems ``g(x) x^(n) + f(x) = u``.

Won G. Seo and J. S. Lee (서원기, 이진수; Pohang University of Science and Technology),
"Repetitive Control for a Class of Nonlinear Systems" (비선형 시스템에 대한 반복 제어기),
Korean conference paper; the copy symrep works from prints no venue or year (its latest reference
is of 1998).

Here: the steps (4)-(19) of the proof of Theorem 1 as obligations (:mod:`.obligations`), the
reproduction against classic switching (:mod:`.reproduction`, :mod:`.plots`) and the example
models (``models/pendulum.toml``, ``models/pendulum_violating.toml``). The model kind, the law (7)
and its emission are generic: :mod:`symrep.models.nonlinear_class`,
:mod:`symrep.control.nonlinear_repetitive`, :mod:`symrep.codegen.units.nonlinear_class`.
Documentation: ``docs/apps/nonlinear_repetitive.md``.
"""

from symrep.application import Application, DemoStep, lazy

CITATION = ("Won G. Seo and J. S. Lee, \"Repetitive Control for a Class of Nonlinear Systems\", "
            "Pohang University of Science and Technology, Korean conference paper (venue and year "
            "not printed in the copy; it cites work of 1998)")


APPLICATION = Application(
    name="nonlinear_repetitive",
    title="repetitive control of g(x) x^(n) + f(x) = u against classic switching",
    citation=CITATION,
    docs="docs/apps/nonlinear_repetitive.md",
    models=("pendulum", "pendulum_violating"),
    checked_models=("pendulum",),
    emitted_models=("pendulum",),
    obligations=lazy("symrep.apps.nonlinear_repetitive.obligations", "obligations"),
    simulate=lazy("symrep.apps.nonlinear_repetitive.reproduction", "simulate"),
    demo=(DemoStep("nonlinear repetitive: repetitive control simulation vs classic switching",
                   lazy("symrep.apps.nonlinear_repetitive.reproduction", "demo_rows")),),
    aliases=("seed002",),
    renamed_from={
        "nonlinear_repetitive (model of the Theorem 1 obligations)": "seed002",
        "pendulum (model; C symbols pendulum_*, files c/pendulum*.{c,h})": "seed002_pendulum",
        "pendulum_violating (model)": "seed002_violating",
        "symrep simulate nonlinear-repetitive": "symrep simulate seed002",
    },
)
