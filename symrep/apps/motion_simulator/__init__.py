"""The 2-DOF parallel motion simulator: loop-closure kinematics and dynamics of Hong's mechanism.

Seong-Il Hong (홍성일), "Kinematics and Robust PID Trajectory Tracking Control of Parallel Motion
Simulator", Journal of the Korea Institute of Military Science and Technology, vol. 10, no. 3,
September 2007 (its controller is :mod:`symrep.apps.hinf_pid`).

Here: the model files (``models/motion_simulator.toml``, the printed geometry
``models/motion_simulator_printed_c2.toml``), the Fig. 4-5 and workspace plots (:mod:`.plots`) and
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
    models=("motion_simulator", "motion_simulator_printed_c2"),
    checked_models=("motion_simulator",),
    emitted_models=("motion_simulator",),
    demo=(DemoStep("motion simulator: IK/FK round trip, dynamics vs pinocchio",
                   lazy("symrep.apps.motion_simulator.demo", "demo_rows")),),
    renamed_from={"motion_simulator (model of three paper obligations)": "seed001"},
)
