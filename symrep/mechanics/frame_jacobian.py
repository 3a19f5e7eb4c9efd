"""World placement and geometric Jacobian of a frame fixed to a serial chain's body.

Forward kinematics composes the z-aligned link placements, ``R_0i = R_0p R_i Rz(q_i)`` and
``p_0i = p_0p + R_0p r_i``; the frame is ``(R_0k R_f, p_0k + R_0k p_f)`` with its constant placement
in joint k's (z-aligned) frame. Jacobian column j in pinocchio's LOCAL_WORLD_ALIGNED convention
(rows: linear velocity of the frame origin, then angular velocity, world axes):
revolute ``[z_j x (p - p_0j); z_j]``, prismatic ``[z_j; 0]``, with ``z_j = R_0j e_z``; columns of
joints after k are zero.
"""

import sympy as sp

from symrep.mechanics.link_frames import JointTrig, cross, origin_in_parent
from symrep.mechanics.straight_line import constant


def _matmul(program, A, B):
    return [program.lets([sum((A[r][k] * B[k][c] for k in range(3)), sp.Integer(0)) for c in range(3)])
            for r in range(3)]


def _matvec(program, A, x):
    return program.lets([sum((A[r][k] * x[k] for k in range(3)), sp.Integer(0)) for r in range(3)])


def _numeric(matrix):
    return [[constant(matrix[r, c]) for c in range(3)] for r in range(3)]


def joint_placements(program, robot, q, trig=None):
    """``[(R_0i, p_0i)]`` of every z-aligned joint frame (nested lists of expressions)."""
    trig = trig or JointTrig(program, q)
    R, p = [[sp.Integer(int(r == c)) for c in range(3)] for r in range(3)], [sp.Integer(0)] * 3
    placements = []
    for i, link in enumerate(robot.links):
        p = program.lets([p[k] + d for k, d in enumerate(_matvec(program, R, origin_in_parent(program, robot, q, i)))])
        R = _matmul(program, R, _numeric(link.R))
        if not link.prismatic:
            c, s = trig(i)
            R = [program.lets([row[0] * c + row[1] * s, row[1] * c - row[0] * s, row[2]]) for row in R]
        placements.append((R, p))
    return placements


def frame_placement_and_jacobian(program, robot, q, trig=None):
    """``(R 3x3, p 3, J 6xn)`` of the robot's tip frame."""
    placements = joint_placements(program, robot, q, trig)
    Rk, pk = placements[robot.tip_joint]
    R = _matmul(program, Rk, _numeric(robot.tip_R))
    p = program.lets([pk[r] + d for r, d in enumerate(_matvec(program, Rk, [constant(x) for x in robot.tip_p]))])
    columns = []
    for j, link in enumerate(robot.links):
        if j > robot.tip_joint:
            columns.append([sp.Integer(0)] * 6)
            continue
        Rj, pj = placements[j]
        z = [Rj[r][2] for r in range(3)]
        if link.prismatic:
            columns.append(z + [sp.Integer(0)] * 3)
        else:
            columns.append(cross(program, z, program.lets([p[r] - pj[r] for r in range(3)])) + z)
    J = [[columns[j][r] for j in range(robot.n)] for r in range(6)]
    return R, p, J
