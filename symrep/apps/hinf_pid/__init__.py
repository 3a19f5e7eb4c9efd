"""The inverse-optimal H-infinity PID of a parallel motion simulator, and its gain studies.

Seong-Il Hong (홍성일), "Kinematics and Robust PID Trajectory Tracking Control of Parallel Motion
Simulator" (병렬형 모션 시뮬레이터의 기구학적 해석과 강인 궤적추종 PID 제어기의 설계), Journal of the
Korea Institute of Military Science and Technology (한국군사과학기술학회지), vol. 10, no. 3,
September 2007. The mechanism of the same paper is :mod:`symrep.apps.motion_simulator`.

Here: the paper's obligations on (22)-(46) (:mod:`.obligations`), the tuning predictions of
Tables 1-2 (:mod:`.tuning`), the emitted PID law and controller (:mod:`.units`) and the Tables 1-2
reproduction (:mod:`.reproduction`, :mod:`.loop`, :mod:`.plants`, :mod:`.plots`), and the same rows on
the geared variant of the mechanism (``models/hong_simulator_geared.toml``, :mod:`.geared_plant`;
docs/parallel_mechanisms.md). The generic law
is :mod:`symrep.control.hinf_pid`. Documentation: ``docs/apps/hinf_pid.md``.
"""

from symrep.application import Application, DemoStep, lazy

CITATION = ("Seong-Il Hong, \"Kinematics and Robust PID Trajectory Tracking Control of Parallel "
            "Motion Simulator\", Journal of the Korea Institute of Military Science and Technology, "
            "vol. 10, no. 3, September 2007")


APPLICATION = Application(
    name="hinf_pid",
    title="H-infinity PID gain studies, Tables 1-2",
    citation=CITATION,
    docs="docs/apps/hinf_pid.md",
    models=("hong_simulator_geared",),
    obligations=lazy("symrep.apps.hinf_pid.obligations", "obligations"),
    units=lazy("symrep.apps.hinf_pid.units", "build_unit"),
    unit_precisions=("double", "single"),
    simulate=lazy("symrep.apps.hinf_pid.reproduction", "simulate"),
    demo=(DemoStep("H-infinity PID: gain studies, Tables 1-2",
                   lazy("symrep.apps.hinf_pid.reproduction", "demo_rows")),),
    aliases=("seed001",),
    renamed_from={
        "hinf_pid (model of the hinf_pid unit and of its obligations)": "seed001",
        "symrep simulate hinf-pid": "symrep simulate seed001",
    },
)
