"""M(q) by the composite-rigid-body algorithm in z-aligned link frames (Walker and Orin, 1982).

Backward pass: the composite body of links i..n, held as mass m, first moment h and inertia J about
joint i's origin in joint i's frame, is ``link_i + X_c(composite_{i+1})`` with the transform of a
body from the child frame to the parent (R = R_c Rz(q_c), r = the child's origin in the parent):

    h' = R h + m r,    J' = R J R^T - m [r]x^2 - [r]x [R h]x - [R h]x [r]x.

Column i of M is the momentum of the composite i moving at unit speed of joint i, carried to each
ancestor j and projected on joint j's axis: for a revolute joint (f, n) = (e_z x h, J e_z), for a
prismatic one (m e_z, h x e_z); one level up ``f' = R f``, ``n' = R n + r x f'``. The armature is
added on the diagonal. M_ij and M_ji are the same program symbol (symmetric by construction).
"""


from symrep.mechanics.link_frames import JointTrig, cross, origin_in_parent, to_parent
from symrep.mechanics.straight_line import constant

_UPPER = ((0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2))


def _sym(J):
    """3x3 nested list of a symmetric matrix from its 6 upper entries."""
    return [[J[(min(r, c), max(r, c))] for c in range(3)] for r in range(3)]


def _rotate_inertia(program, robot, trig, i, J):
    """``R J R^T`` with ``R = R_i Rz(q_i)``: columns then rows through :func:`to_parent`."""
    full = _sym(J)
    # R J R^T = R (R J)^T since J is symmetric: rotate the columns, transpose, rotate again.
    columns = [to_parent(program, robot, trig, i, [full[r][c] for r in range(3)]) for c in range(3)]
    rows = [to_parent(program, robot, trig, i, [columns[c][r] for c in range(3)]) for r in range(3)]
    return {(r, c): rows[c][r] for r, c in _UPPER}


def _skew_product_sym(a, b):
    """Upper entries of ``[a]x [b]x + [b]x [a]x = a b^T + b a^T - 2 (a . b) E``."""
    dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
    return {(r, c): a[r] * b[c] + b[r] * a[c] - (2 * dot if r == c else 0) for r, c in _UPPER}


def composite_inertias(program, robot, q, trig):
    """``[(m, h, J)]`` of the composite bodies i..n in frame i (J: dict of upper entries)."""
    n = robot.n
    composites = [None] * n
    for i in reversed(range(n)):
        link = robot.links[i]
        m = constant(link.mass)
        h = [constant(x) for x in link.first_moment]
        J = {(r, c): constant(link.inertia_origin[r, c]) for r, c in _UPPER}
        if i + 1 < n:
            mc, hc, Jc = composites[i + 1]
            r = origin_in_parent(program, robot, q, i + 1)
            Rh = to_parent(program, robot, trig, i + 1, hc)
            RJ = _rotate_inertia(program, robot, trig, i + 1, Jc)
            rr = _skew_product_sym(r, r)           # [r]x^2 + [r]x^2 = 2 [r]x^2
            rh = _skew_product_sym(r, Rh)
            m = program.let(m + mc)
            h = program.lets([h[k] + Rh[k] + mc * r[k] for k in range(3)])
            J = {key: program.let(J[key] + RJ[key] - mc * rr[key] / 2 - rh[key]) for key in _UPPER}
        composites[i] = (m, h, J)
    return composites


def mass_matrix_program(program, robot, q, trig=None):
    """M(q) (armature included) as an n x n nested list of program expressions."""
    trig = trig or JointTrig(program, q)
    n = robot.n
    composites = composite_inertias(program, robot, q, trig)
    M = [[None] * n for _ in range(n)]
    for i in range(n):
        m, h, J = composites[i]
        if robot.links[i].prismatic:
            f, moment = [0, 0, m], program.lets([h[1], -h[0], 0])
        else:
            f, moment = program.lets([-h[1], h[0], 0]), [J[(0, 2)], J[(1, 2)], J[(2, 2)]]
        own = f[2] if robot.links[i].prismatic else moment[2]
        M[i][i] = program.let(own + constant(robot.links[i].armature))
        for j in reversed(range(i)):
            f_up = to_parent(program, robot, trig, j + 1, f)
            n_up = to_parent(program, robot, trig, j + 1, moment)
            lever = cross(program, origin_in_parent(program, robot, q, j + 1), f_up)
            f, moment = f_up, program.lets([n_up[k] + lever[k] for k in range(3)])
            M[i][j] = M[j][i] = f[2] if robot.links[j].prismatic else moment[2]
    return M


