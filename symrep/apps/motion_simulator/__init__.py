"""The 2-DOF parallel motion simulator: loop-closure kinematics and dynamics of Hong's mechanism.

Seong-Il Hong (홍성일), "Kinematics and Robust PID Trajectory Tracking Control of Parallel Motion
Simulator", Journal of the Korea Institute of Military Science and Technology, vol. 10, no. 3,
September 2007 (its controller is :mod:`symrep.apps.hinf_pid`).

Here: the model files (``models/motion_simulator.toml``, the printed geometry
``models/motion_simulator_printed_c2.toml``, and ``models/hong_simulator.toml``, the same mechanism
in the generic ``platform_mechanism`` kind), the Fig. 4-5 and workspace plots (:mod:`.plots`) and
the demo step (:mod:`.demo`). The mechanism kind (loop closure, IK, FK, reduced dynamics, its
obligations and emission) is generic: :mod:`symrep.models.motion_simulator`,
:mod:`symrep.kinematics`, :mod:`symrep.mechanics.motion_simulator_dynamics`,
:mod:`symrep.proofs.motion_simulator`, :mod:`symrep.codegen.units.motion_simulator`.
Documentation: ``docs/apps/motion_simulator.md``.
"""

from symrep.application import Application, DemoStep, lazy

CITATION = ("Seong-Il Hong, \"Kinematics and Robust PID Trajectory Tracking Control of Parallel "
            "Motion Simulator\", Journal of the Korea Institute of Military Science and Technology, "
            "vol. 10, no. 3, September 2007")


APPLICATION = Application(
    name="motion_simulator",
    title="2-DOF parallel motion simulator: IK/FK round trip, dynamics vs pinocchio",
    citation=CITATION,
    docs="docs/apps/motion_simulator.md",
    models=("hong_simulator", "motion_simulator", "motion_simulator_printed_c2"),
    checked_models=("motion_simulator",),
    # hong_simulator: the same mechanism in the generic platform_mechanism kind; stewart_6ups (a
    # core model of that kind) rides along as the 6-DOF example. rotary_hexapod_6rss is emitted on
    # demand (symrep emit rotary_hexapod_6rss: +30 s of derivation and CSE).
    emitted_models=("motion_simulator", "hong_simulator", "stewart_6ups"),
    demo=(DemoStep("motion simulator: IK/FK round trip, dynamics vs pinocchio",
                   lazy("symrep.apps.motion_simulator.demo", "demo_rows")),),
    renamed_from={"motion_simulator (model of three paper obligations)": "seed001"},
)
