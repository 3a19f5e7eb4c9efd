"""Inverse dynamics from the energies, as a program: an independent route to Newton-Euler's tau.

``T = sum_i 1/2 m_i |p_ci'|^2 + 1/2 w_i^T R_i Ic_i R_i^T w_i + 1/2 sum_k armature_k v_k^2`` and
``V = -sum_i m_i g . p_ci`` from world-frame forward kinematics (:func:`~symrep.mechanics.
frame_jacobian.joint_placements`); ``p_ci'`` is the forward-mode derivative of ``p_ci`` along
``q' = v`` and ``w_i = sum_{j <= i, revolute} z_j v_j``. Then
``tau_k = d/dt dT/dv_k - dT/dq_k + dV/dq_k``, each derivative one tangent sweep of the program
(the time derivative along ``(q', v') = (v, a)``). Nothing is shared with the link-frame
recursions of :mod:`symrep.mechanics.newton_euler_custom` except the forward kinematics.
"""

import sympy as sp

from symrep.mechanics.frame_jacobian import joint_placements
from symrep.mechanics.link_frames import JointTrig
from symrep.mechanics.straight_line import constant


def energies(program, robot, q, v, trig=None):
    """``(T, V)`` as program expressions."""
    trig = trig or JointTrig(program, q)
    placements = joint_placements(program, robot, q, trig)
    velocity_seed = dict(zip(q, v))
    T, V = sp.Integer(0), sp.Integer(0)
    omega = [sp.Integer(0)] * 3
    for i, (link, (R, p)) in enumerate(zip(robot.links, placements)):
        if not link.prismatic:
            omega = program.lets([omega[r] + R[r][2] * v[i] for r in range(3)])
        c = [constant(x) for x in link.com]
        p_com = program.lets([p[r] + sum(R[r][k] * c[k] for k in range(3)) for r in range(3)])
        p_dot = program.tangent(p_com, velocity_seed)
        body_omega = program.lets([sum(R[k][r] * omega[k] for k in range(3)) for r in range(3)])   # R^T w
        Ic = link.inertia_com
        rotational = sum(body_omega[r] * constant(Ic[r, k]) * body_omega[k] for r in range(3) for k in range(3))
        m = constant(link.mass)
        T = program.let(T + m * sum(x * x for x in p_dot) / 2 + rotational / 2
                        + constant(link.armature) * v[i] ** 2 / 2)
        V = program.let(V - m * sum(constant(robot.gravity[r]) * p_com[r] for r in range(3)))
    return T, V


def euler_lagrange_torques(program, robot, q, v, a):
    """``tau = d/dt dT/dv - dT/dq + dV/dq`` (friction excluded), program expressions."""
    T, V = energies(program, robot, q, v)
    L_q = [program.tangent([V - T], {qk: 1})[0] for qk in q]
    dT_dv = [program.tangent([T], {vk: 1})[0] for vk in v]
    time_seed = {**dict(zip(q, v)), **dict(zip(v, a))}
    dt_dT_dv = program.tangent(dT_dv, time_seed)
    return [program.let(x + y) for x, y in zip(dt_dT_dv, L_q)]
