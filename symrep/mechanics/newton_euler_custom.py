"""Customised recursive Newton-Euler inverse dynamics in link frames (Khalil and Kleinfinger).

``tau = M(q) a + C(q, v) v + g(q) + armature a + tau_f(v)`` as a straight-line program with every
numeric parameter folded (Khalil, Dombre, "Modeling, identification and control of robots",
2002, Sect. 9.5; SymPyBotics and OpenSYMORO implement the same scheme). Quantities of body i are
expressed in its z-aligned frame (:mod:`symrep.mechanics.link_frames`):

forward, i = 1..n (Khalil eq. 9.93-9.97, with ``U = [w']x + [w]x [w]x``):
    w_i = R^T w_p + v_i z,  w'_i = R^T w'_p + a_i z + (R^T w_p) x v_i z,   (revolute)
    a_i = R^T (a_p + U_p r_i) [+ 2 w_i x v_i z + a_i z if prismatic],   a_0 = -g,
    F_i = m_i a_i + U_i ms_i,   N_i = J_i w'_i + w_i x (J_i w_i) + ms_i x a_i;
backward, i = n..1:
    f_i = F_i + R_c f_c,   n_i = N_i + R_c n_c + r_c x (R_c f_c),   tau_i = z . n_i (or z . f_i),
where ``ms = m c`` is the first moment and ``J`` the inertia about the joint origin. Passing
``v = 0`` and ``a = 0`` gives g(q); ``a = 0`` gives the bias C(q, v) v + g(q); zero entries vanish
from the program, so each is its own small function.
"""

import sympy as sp

from symrep.mechanics.link_frames import JointTrig, const_matvec, cross, origin_in_parent, to_child, to_parent
from symrep.mechanics.straight_line import constant


def _u_matrix(program, w, dw):
    """Khalil's ``U = [w']x + [w]x^2`` as a lazily filled map (only used entries are emitted)."""
    cache = {}

    def entry(r, c):
        if (r, c) not in cache:
            if r == c:
                others = [k for k in range(3) if k != r]
                value = -(w[others[0]] ** 2 + w[others[1]] ** 2)
            else:
                k = 3 - r - c
                sign = 1 if (r, c) in ((0, 2), (1, 0), (2, 1)) else -1   # [w']x entries
                value = w[r] * w[c] + sign * dw[k]
            cache[(r, c)] = program.let(value)
        return cache[(r, c)]

    def times(vector):
        return program.lets([sum((entry(r, c) * vector[c] for c in range(3) if vector[c] != 0),
                                 sp.Integer(0)) for r in range(3)])

    return times


def _matvec(program, matrix, vector):
    return const_matvec(program, matrix, vector)


def rnea_program(program, robot, q, v, a, gravity=True, trig=None):
    """Joint forces of ``robot`` as program expressions (friction and armature excluded).

    Parameters
    ----------
    program : Program
    robot : :class:`~symrep.mechanics.link_frames.Robot`
    q, v, a : list
        Joint positions, velocities, accelerations: symbols or 0.
    gravity : bool
        Include the gravity of the robot (as the base acceleration ``-g``).
    """
    trig = trig or JointTrig(program, q)
    n = robot.n
    zero = [sp.Integer(0)] * 3
    w, dw = zero, zero
    acc = [-constant(x) for x in robot.gravity] if gravity else zero
    U = None
    frames = []
    for i, link in enumerate(robot.links):
        r = origin_in_parent(program, robot, q, i)
        parent_acc = program.lets([acc[k] + u for k, u in enumerate(U(r))]) if U is not None else acc
        w_bar = to_child(program, robot, trig, i, w)
        dw_bar = to_child(program, robot, trig, i, dw)
        acc = to_child(program, robot, trig, i, parent_acc)
        if link.prismatic:
            w, dw = w_bar, dw_bar
            coriolis = cross(program, w, [0, 0, 2 * v[i]])
            acc = program.lets([acc[0] + coriolis[0], acc[1] + coriolis[1], acc[2] + coriolis[2] + a[i]])
        else:
            w = program.lets([w_bar[0], w_bar[1], w_bar[2] + v[i]])
            dw = program.lets([dw_bar[0] + w_bar[1] * v[i], dw_bar[1] - w_bar[0] * v[i], dw_bar[2] + a[i]])
        U = _u_matrix(program, w, dw)
        ms = [constant(x) for x in link.first_moment]
        force = program.lets([constant(link.mass) * acc[k] + um for k, um in enumerate(U(ms))])
        Jw = _matvec(program, link.inertia_origin, w)
        Jdw = _matvec(program, link.inertia_origin, dw)
        gyro = cross(program, w, Jw)
        lever = cross(program, ms, acc)
        moment = program.lets([Jdw[k] + gyro[k] + lever[k] for k in range(3)])
        frames.append((force, moment))
    tau = [None] * n
    f_child = n_child = None
    for i in reversed(range(n)):
        force, moment = frames[i]
        if f_child is not None:
            f_rot = to_parent(program, robot, trig, i + 1, f_child)
            n_rot = to_parent(program, robot, trig, i + 1, n_child)
            lever = cross(program, origin_in_parent(program, robot, q, i + 1), f_rot)
            force = program.lets([force[k] + f_rot[k] for k in range(3)])
            moment = program.lets([moment[k] + n_rot[k] + lever[k] for k in range(3)])
        tau[i] = force[2] if robot.links[i].prismatic else moment[2]
        f_child, n_child = force, moment
    return tau


def joint_drive_terms(robot, v, a, friction=True):
    """Armature ``J_m G^2 a_i`` plus friction ``fc+ [v > 0] - fc- [v < 0] + fv v`` per joint.

    The asymmetric Coulomb term is written ``(fc+ + fc-)/2 sign(v) + (fc+ - fc-)/2 sign(v)^2``,
    which is 0 at v = 0.
    """
    terms = []
    for i, link in enumerate(robot.links):
        term = constant(link.armature) * a[i]
        if friction:
            mean = (link.coulomb_positive + link.coulomb_negative) / 2
            half_gap = (link.coulomb_positive - link.coulomb_negative) / 2
            sign = sp.sign(v[i])
            term += constant(mean) * sign + constant(half_gap) * sign ** 2 + constant(link.viscous) * v[i]
        terms.append(term)
    return terms
