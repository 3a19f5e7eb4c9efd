"""Kinematics of the parallel-mechanism kind (Hong's 2-DOF layout today): loop closure, derived IK,
Jacobians, workspace and reference trajectories (the Newton FK is :mod:`symrep.runtime.motion_simulator_fk`)."""
