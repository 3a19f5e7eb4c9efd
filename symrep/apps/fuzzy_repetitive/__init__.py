"""Fuzzy-tuned discrete-time repetitive control of a direct-drive SCARA.

Sung-Hyun Kim, Do-Hyun Kim and Hyun-Sik Ahn, "Design and Implementation of a Fuzzy Tuning
Discrete-Time Repetitive Controller for a Direct Drive Robot" (직접구동형 로봇에 대한 퍼지 튜닝
이산시간 반복제어기의 설계 및 실시간 구현), Journal of the Institute of Electronics Engineers of
Korea, paper 98-35S-3-9 (vol. 35-S, no. 3), 1998.

Here: the design numbers (22)-(27) (:mod:`.design`), the paper's obligations (:mod:`.obligations`),
the emitted controller and simulation loop (:mod:`.units`), the Section IV reproduction
(:mod:`.reproduction`, :mod:`.plots`, :mod:`.numpy_loop`, :mod:`.native`) and the SCARA model
(``models/scara.toml``; ``models/scara_friction_free.toml``, the same arm without friction, is the
reproduction's second plant, :mod:`.plant_variants`). Documentation: ``docs/apps/fuzzy_repetitive.md``.
"""

from symrep.application import Application, DemoStep, lazy

CITATION = ("Sung-Hyun Kim, Do-Hyun Kim and Hyun-Sik Ahn, \"Design and Implementation of a Fuzzy "
            "Tuning Discrete-Time Repetitive Controller for a Direct Drive Robot\", Journal of the "
            "Institute of Electronics Engineers of Korea, paper 98-35S-3-9 (vol. 35-S, no. 3), 1998")


APPLICATION = Application(
    name="fuzzy_repetitive",
    title="fuzzy-tuned repetitive control of the SCARA, four cases",
    citation=CITATION,
    docs="docs/apps/fuzzy_repetitive.md",
    models=("scara", "scara_friction_free"),
    checked_models=("scara",),
    emitted_models=("scara",),
    obligations=lazy("symrep.apps.fuzzy_repetitive.obligations", "obligations"),
    units=lazy("symrep.apps.fuzzy_repetitive.units", "build_unit", "scara"),
    unit_precisions=("double", "single"),
    simulate=lazy("symrep.apps.fuzzy_repetitive.reproduction", "simulate"),
    demo=(DemoStep("fuzzy repetitive: fuzzy-tuned repetitive control of the SCARA, four cases",
                   lazy("symrep.apps.fuzzy_repetitive.reproduction", "demo_rows")),),
    aliases=("seed000",),
    renamed_from={
        "fuzzy_repetitive (unit, c/fuzzy_repetitive.{c,h})": "seed000 (c/seed000.{c,h})",
        "fuzzy_repetitive_reference": "seed000_reference",
        "fuzzy_repetitive_computed_torque": "seed000_computed_torque",
        "fuzzy_repetitive_* (c/fuzzy_repetitive_controller.{c,h})": "seed000_rc_* (c/seed000_rc.{c,h})",
        "FUZZY_REPETITIVE_*": "SEED000_RC_*",
        "fuzzy_repetitive_simulation_* (c/fuzzy_repetitive_simulation.{c,h})": "seed000_sim_* (c/seed000_sim.{c,h})",
        "FUZZY_REPETITIVE_SIMULATION_*": "SEED000_SIM_*",
        "symrep simulate fuzzy-repetitive": "symrep simulate seed000",
    },
)
