"""The inverse-optimal H-infinity PID of a parallel motion simulator, and its gain studies.

Seong-Il Hong (홍성일), "Kinematics and Robust PID Trajectory Tracking Control of Parallel Motion
Simulator" (병렬형 모션 시뮬레이터의 기구학적 해석과 강인 궤적추종 PID 제어기의 설계), Journal of the
Korea Institute of Military Science and Technology (한국군사과학기술학회지), vol. 10, no. 3,
September 2007. The mechanism of the same paper is :mod:`symrep.apps.motion_simulator`.

Here: the paper's obligations on (22)-(46) (:mod:`.obligations`), the tuning predictions of
Tables 1-2 (:mod:`.tuning`), the emitted PID law and controller (:mod:`.units`) and the Tables 1-2
reproduction (:mod:`.reproduction`, :mod:`.loop`, :mod:`.plants`, :mod:`.plots`). The generic law
is :mod:`symrep.control.hinf_pid`. Documentation: ``docs/apps/hinf_pid.md``.
"""

from symrep.application import Application, DemoStep

CITATION = ("Seong-Il Hong, \"Kinematics and Robust PID Trajectory Tracking Control of Parallel "
            "Motion Simulator\", Journal of the Korea Institute of Military Science and Technology, "
            "vol. 10, no. 3, September 2007")


def _obligations():
    from symrep.apps.hinf_pid.obligations import obligations
    return obligations()


def _units():
    from symrep.apps.hinf_pid.units import build_unit
    return build_unit()


def _simulate(out_dir=None, params=None, **kwargs):
    from symrep.apps.hinf_pid.reproduction import simulate
    return simulate(out_dir=out_dir, params=params, **kwargs)


def _demo(progress):
    from symrep.apps.hinf_pid.reproduction import demo_rows
    return demo_rows(progress)


APPLICATION = Application(
    name="hinf_pid",
    title="H-infinity PID gain studies, Tables 1-2",
    citation=CITATION,
    docs="docs/apps/hinf_pid.md",
    obligations=_obligations,
    units=_units,
    simulate=_simulate,
    demo=(DemoStep("H-infinity PID: gain studies, Tables 1-2", _demo),),
    aliases=("seed001",),
    renamed_from={
        "hinf_pid (model of the hinf_pid unit and of its obligations)": "seed001",
        "symrep simulate hinf-pid": "symrep simulate seed001",
    },
)
