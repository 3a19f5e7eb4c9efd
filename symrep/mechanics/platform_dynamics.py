"""Dynamics of a platform mechanism in its free pose coordinates x, and reduced to the actuators.

Bodies (:mod:`symrep.models.platform_mechanism`): the platform with its payload (mass, CoM,
inertia about the CoM); per UPS/SPS leg the two point masses on the leg axis, at
``A + lower_com u`` and ``C - upper_com u`` (``u = (C - A) / l``); per RSS leg the crank (inertia
about the motor axis, CoM on the crank) and the rod (CoM at ``B + rod_com u_r``, transverse
inertia, ``u_r = (C - B) / s``); per actuator the reflected rotor ``N^2 J_m`` of its transmission.
Not modelled: the rod's spin about its own axis (with spherical joints at both ends it is a
passive coordinate decoupled from the rest; it is not one of x), the inertia of the U/S joints.

The kinetic energy is a sum of terms ``1/2 sum_ab W_ab (L_a x').(L_b x')`` in which every
``L_a = dp_a/dx`` is the true Jacobian of a position-like function ``p_a(x)`` and W is a constant
symmetric matrix: a point mass (W = m, p its position), the platform rotation (p = the columns
r_j = R e_j, ``W = E = tr(I)/2 1 - I``: ``1/2 sum_jk E_jk r_j'.r_k' = 1/2 w^T I w``), the rod swing
(W = rod_inertia, p = u_r), an actuator (W = crank_inertia + N^2 J_m, p = q_i(x)). The
Lagrange equations then give exactly

    M_x = sum W_ab L_a^T L_b,   C_x = sum W_ab L_a^T L_b',   g_x = dV/dx = -sum m L_com^T g,

with ``L' = sum_j dL/dx_j x'_j``, and ``M_x' - 2 C_x = sum W_ab (L_a'^T L_b - L_a^T L_b')`` is
skew because W is symmetric (the proofs check this and, independently, M_x' from M_x).

Actuator space: ``q = IK(x)``, ``q' = J_ik x'`` (``J_ik = -B^-1 A`` of the loop closure), actuator
forces tau (joint side: crank torque N m, leg force N) with ``J_ik^T (tau - tau_f(q')) = M_x x'' +
C_x x' + g_x``; with ``K = J_ik^-1``: ``M_q = K^T M_x K``, ``C_q = K^T (M_x K' + C_x K)``.

Everything is one straight-line program (:class:`~symrep.mechanics.straight_line.Program`); the
derivatives are its forward-mode tangents. The actuator values enter either as the closed-form
IK (``closed_form=True``, what is emitted: UPS ``l = sqrt(d.d)``, RSS cos/sin of theta of
:mod:`symrep.kinematics.leg_types`) or as free symbols (``False``: l_i, c_i = cos theta_i,
s_i = sin theta_i; rational in everything, for exact checks). Either way their tangent is taken
from ``q' = J_ik x'`` (implicit function theorem), never by differentiating the IK formula.
"""

from dataclasses import dataclass
from functools import lru_cache

import sympy as sp

from symrep.kinematics.leg_types import prismatic_leg, rotary_leg
from symrep.kinematics.platform_closure import exact, exact_vector, motor_frame, symbolic_platform
from symrep.mechanics.friction import friction_torque
from symrep.mechanics.ldlt_solve import ldlt_solve
from symrep.mechanics.straight_line import Program
from symrep.models.platform_mechanism import ANGLES
from symrep.models.transmission_field import direct_drive


@dataclass
class EnergyTerm:
    """``1/2 sum_ab W_ab (L_a x').(L_b x')``: ``weight`` W (exact, symmetric), ``positions`` p_a
    (lists of program expressions: 3 entries, or 1 for an actuator coordinate), ``jacobians`` L_a
    (rows x n nested lists) and ``rates`` L_a' (same shape, in x and x')."""

    name: str
    weight: sp.Matrix
    positions: list
    jacobians: list = None
    rates: list = None


@dataclass
class Actuator:
    """Leg i's actuator in the program: ``values`` (UPS [l]; RSS [cos theta, sin theta]) and the
    closure row ``f`` in x and these values."""

    leg: object
    values: list
    closure: sp.Expr
    conditions: list

    def seeds(self, rate):
        """Tangents of ``values`` for the actuator rate ``rate`` (q_i')."""
        if self.leg.type == "RSS":
            c, s = self.values
            return {c: -s * rate, s: c * rate}
        return {self.values[0]: rate}

    def frozen(self):
        """Zero tangents (partial derivatives in x at fixed q)."""
        return {v: sp.Integer(0) for v in self.values}


@dataclass
class PlatformDynamics:
    """The program and its outputs (program expressions): ``M`` (n x n), ``C`` (n x n), ``g`` (n),
    ``J_ik`` (n x n), ``bias`` = J_ik' x' (n), ``qdot`` = J_ik x' (n), ``friction`` tau_f(q') (n),
    the energy ``terms`` and the actuators' ``conditions`` [(expr, status, strict, message)]."""

    model: object
    program: Program
    pose: list
    pose_rate: list
    actuators: list
    J_ik: list
    bias: list
    qdot: list
    M: list
    C: list
    g: list
    friction: list
    terms: list
    conditions: list
    closed_form: bool

    @property
    def n(self):
        return len(self.pose)

    def actuator_symbols(self):
        """The actuator value symbols (inputs when not ``closed_form``)."""
        return [v for a in self.actuators for v in a.values]

    def forward_dynamics(self, tau):
        """``(x'', pivots)``: x'' = M_x^-1 (J_ik^T (tau - tau_f) - C_x x' - g_x) by LDL^T."""
        p, n = self.program, self.n
        net = [tau[i] - self.friction[i] for i in range(n)]
        rhs = [p.let(sum((self.J_ik[i][j] * net[i] for i in range(n)), sp.Integer(0))
                     - sum((self.C[j][k] * self.pose_rate[k] for k in range(n)), sp.Integer(0)) - self.g[j])
               for j in range(n)]
        return ldlt_solve(p, self.M, rhs)

    def inverse_dynamics(self, acc):
        """``(tau, pivots)``: tau = J_ik^-T (M_x x'' + C_x x' + g_x) + tau_f, the solve as
        (J_ik J_ik^T) tau' = J_ik h by LDL^T (J_ik J_ik^T > 0 wherever J_ik is invertible)."""
        p, n = self.program, self.n
        h = [p.let(sum((self.M[j][k] * acc[k] + self.C[j][k] * self.pose_rate[k] for k in range(n)), sp.Integer(0))
                   + self.g[j]) for j in range(n)]
        G = [[p.let(sum((self.J_ik[i][k] * self.J_ik[j][k] for k in range(n)), sp.Integer(0))) for j in range(n)]
             for i in range(n)]
        rhs = [p.let(sum((self.J_ik[i][k] * h[k] for k in range(n)), sp.Integer(0))) for i in range(n)]
        tau, pivots = ldlt_solve(p, G, rhs)
        return [p.let(t + f) for t, f in zip(tau, self.friction)], pivots


def _trig(program, sim):
    """sin/cos of the free angles as program values: ``{sin(a): s, cos(a): c}``."""
    mapping = {}
    for symbol in sim.pose:
        if str(symbol) in ANGLES:
            mapping[sp.sin(symbol)] = program.let(sp.sin(symbol))
            mapping[sp.cos(symbol)] = program.let(sp.cos(symbol))
    return mapping


def _vector(program, expressions):
    return [program.let(e) for e in expressions]


def _dot(a, b):
    return sum((x * y for x, y in zip(a, b)), sp.Integer(0))


def actuator_friction(model, q_dot):
    """Per leg, the joint-side friction ``tau_f = F_c sign(q') + F_v q'`` at the actuator rates
    ``q_dot`` (a column), with the model's coefficients as exact rationals."""
    coefficients = [(exact(leg.friction.coulomb), exact(leg.friction.viscous)) for leg in model.legs]
    return friction_torque(q_dot, coefficients)


def _ik_prismatic(program, leg, d, closed_form, index):
    # The generic leg's closure, IK and stroke conditions, with its d.d bound to one program value.
    g = prismatic_leg()
    dd = program.let(_dot(d, d))
    binding = {g.l_min: exact(leg.stroke[0]), g.l_max: exact(leg.stroke[1])}

    def bound(expr):
        return expr.subs(g.d.dot(g.d), dd).xreplace(binding)

    l = program.let(bound(g.ik)) if closed_form else sp.Symbol(f"l_{index}", real=True)
    prefix = f"leg {index} ({leg.name})"
    conditions = [(program.let(bound(c.expr)), c.status, c.strict, f"{prefix}: {c.message}") for c in g.conditions]
    return Actuator(leg, [l], program.let(bound(g.closure).xreplace({g.l: l})), conditions)


def _ik_rotary(program, leg, d, closed_form, index):
    u0, v0, k = motor_frame(leg)
    a, b, h = (program.let(_dot(d, axis)) for axis in (u0, v0, k))
    r, s = exact(leg.crank_length), exact(leg.rod_length)
    g = rotary_leg(leg.branch)
    binding = {g.a: a, g.b: b, g.h: h, g.r: r, g.s: s}
    disc = program.let(g.conditions[0].expr.xreplace(binding))
    prefix = f"leg {index} ({leg.name})"
    conditions = [(disc, c.status, c.strict, f"{prefix}: {c.message}") for c in g.conditions]
    if closed_form:
        W = sp.Symbol("W")
        root = {sp.sqrt(g.conditions[0].expr): W}
        w = program.let(sp.sqrt(disc))
        rho2 = program.let(a**2 + b**2)
        inverse = program.let(1 / rho2)
        c_theta = program.let(g.cos_theta.xreplace(root).xreplace({**binding, W: w}) * inverse)
        s_theta = program.let(g.sin_theta.xreplace(root).xreplace({**binding, W: w}) * inverse)
    else:
        c_theta, s_theta = sp.symbols(f"c_{index} s_{index}", real=True)
    crank = [r * (c_theta * u0[m] + s_theta * v0[m]) for m in range(3)]
    rod = _vector(program, [d[m] - crank[m] for m in range(3)])
    return Actuator(leg, [c_theta, s_theta], program.let(_dot(rod, rod) - s**2), conditions)


def _rate_seeds(actuators, rates):
    seeds = {}
    for actuator, rate in zip(actuators, rates):
        seeds.update(actuator.seeds(rate))
    return seeds


def _leg_bodies(program, leg, actuator, A, C, J_row, gravity_points):
    """Energy terms of one leg; appends (mass, position) of its centres of mass."""
    terms = []
    t = leg.transmission or direct_drive()
    if leg.type == "RSS":
        u0, v0, _ = motor_frame(leg)
        c, s = actuator.values
        r, n = exact(leg.crank_length), exact(leg.rod_length)
        B = _vector(program, [A[m] + r * (c * u0[m] + s * v0[m]) for m in range(3)])
        u_r = _vector(program, [(C[m] - B[m]) / n for m in range(3)])
        rod_com = _vector(program, [B[m] + exact(leg.rod_com) * u_r[m] for m in range(3)])
        crank_com = _vector(program, [A[m] + exact(leg.crank_com) * (c * u0[m] + s * v0[m]) for m in range(3)])
        rotor = exact(leg.crank_inertia) + exact(t.ratio) ** 2 * exact(t.rotor_inertia)
        terms.append(EnergyTerm(f"{leg.name}.crank", sp.Matrix([[rotor]]), [None], [[list(J_row)]]))
        terms.append(EnergyTerm(f"{leg.name}.rod_mass", sp.Matrix([[exact(leg.rod_mass)]]), [rod_com]))
        terms.append(EnergyTerm(f"{leg.name}.rod_swing", sp.Matrix([[exact(leg.rod_inertia)]]), [u_r]))
        gravity_points += [(exact(leg.crank_mass), crank_com), (exact(leg.rod_mass), rod_com)]
    else:
        l = actuator.values[0]
        inverse = program.let(1 / l)
        u = _vector(program, [(C[m] - A[m]) * inverse for m in range(3)])
        lower = _vector(program, [A[m] + exact(leg.lower_com) * u[m] for m in range(3)])
        upper = _vector(program, [C[m] - exact(leg.upper_com) * u[m] for m in range(3)])
        terms.append(EnergyTerm(f"{leg.name}.lower", sp.Matrix([[exact(leg.lower_mass)]]), [lower]))
        terms.append(EnergyTerm(f"{leg.name}.upper", sp.Matrix([[exact(leg.upper_mass)]]), [upper]))
        rotor = exact(t.ratio) ** 2 * exact(t.rotor_inertia)
        terms.append(EnergyTerm(f"{leg.name}.rotor", sp.Matrix([[rotor]]), [None], [[list(J_row)]]))
        gravity_points += [(exact(leg.lower_mass), lower), (exact(leg.upper_mass), upper)]
    return [term for term in terms if any(w != 0 for w in term.weight)]


@lru_cache(maxsize=None)
def derive_platform_dynamics(model, closed_form=True):
    """Build the :class:`PlatformDynamics` program of a
    :class:`~symrep.models.platform_mechanism.PlatformMechanism`.

    Parameters
    ----------
    model : PlatformMechanism
    closed_form : bool
        Actuator values from the closed-form IK (emitted) or free symbols (exact checks).
    """
    sim = symbolic_platform(model)
    program = Program()
    x = list(sim.pose)
    n = len(x)
    xd = [sp.Symbol(f"{s}_dot", real=True) for s in x]
    trig = _trig(program, sim)
    R = [[program.let(sim.R[i, j].xreplace(trig)) for j in range(3)] for i in range(3)]
    p = [program.let(e) for e in sim.p]
    plat = model.platform
    com = exact_vector(plat.com)

    def world(point):
        return _vector(program, [p[i] + _dot(R[i], point) for i in range(3)])

    actuators, joints = [], []
    for i, leg in enumerate(model.legs, start=1):
        A, C = list(exact_vector(leg.base)), world(exact_vector(leg.platform))
        d = _vector(program, [C[m] - A[m] for m in range(3)])
        build = _ik_rotary if leg.type == "RSS" else _ik_prismatic
        actuators.append(build(program, leg, d, closed_form, i))
        joints.append((A, C))
    frozen = {}
    for a in actuators:
        frozen.update(a.frozen())
    f = [a.closure for a in actuators]
    # A = df/dx at fixed q (one sweep per coordinate), B_ii = df_i/dq_i at fixed x.
    A_cols = [program.tangent(f, {**frozen, x[j]: sp.Integer(1)}) for j in range(n)]
    B = [program.tangent([a.closure], a.seeds(sp.Integer(1)))[0] for a in actuators]
    inverse_B = [program.let(1 / b) for b in B]
    J = [[program.let(-A_cols[j][i] * inverse_B[i]) for j in range(n)] for i in range(n)]
    conditions = [c for a in actuators for c in a.conditions]
    conditions += [(program.let(b**2), "SYMREP_ERR_SINGULAR", True,
                    f"leg {i} ({a.leg.name}): B_ii != 0 (leg singularity)")
                   for i, (a, b) in enumerate(zip(actuators, B), start=1)]

    # Bodies
    gravity_points = [(exact(plat.mass), world(com))]
    I = sp.Matrix(3, 3, lambda r, c: exact(plat.inertia[r][c]))
    euler = I.trace() / 2 * sp.eye(3) - I
    terms = [EnergyTerm("platform.mass", sp.Matrix([[exact(plat.mass)]]), [gravity_points[0][1]]),
             EnergyTerm("platform.rotation", euler, [[R[m][j] for m in range(3)] for j in range(3)])]
    for i, (leg, actuator, (A, C)) in enumerate(zip(model.legs, actuators, joints)):
        terms += _leg_bodies(program, leg, actuator, A, C, J[i], gravity_points)

    # L = dp/dx: one sweep per coordinate over every position at once, with q' = J_ik e_j.
    points = [pos for term in terms for pos in term.positions if pos is not None]
    points += [pos for _, pos in gravity_points]
    flat = [e for pos in points for e in pos]
    columns = [program.tangent(flat, {x[j]: sp.Integer(1), **_rate_seeds(actuators, [J[i][j] for i in range(n)])})
               for j in range(n)]
    jacobian_of, k = {}, 0
    for pos in points:
        if id(pos) not in jacobian_of:
            jacobian_of[id(pos)] = [[columns[j][k + m] for j in range(n)] for m in range(len(pos))]
        k += len(pos)
    for term in terms:
        if term.jacobians is None:
            term.jacobians = [jacobian_of[id(pos)] for pos in term.positions]

    # L' = sum_j dL/dx_j x'_j (and J_ik'), one sweep along (x', q' = J_ik x').
    qdot = [program.let(sum((J[i][j] * xd[j] for j in range(n)), sp.Integer(0))) for i in range(n)]
    along = {**dict(zip(x, xd)), **_rate_seeds(actuators, qdot)}
    entries = [e for term in terms for L in term.jacobians for row in L for e in row]
    entries += [e for row in J for e in row]
    rates = program.tangent(entries, along)
    k = 0
    for term in terms:
        term.rates = []
        for L in term.jacobians:
            term.rates.append([[rates[k + r * n + c] for c in range(n)] for r in range(len(L))])
            k += len(L) * n
    J_dot = [[rates[k + i * n + j] for j in range(n)] for i in range(n)]
    bias = [program.let(sum((J_dot[i][j] * xd[j] for j in range(n)), sp.Integer(0))) for i in range(n)]

    M, Cx = _assemble(program, terms, n)
    gravity = exact_vector(model.gravity)
    g = [program.let(-sum((m * _dot([jacobian_of[id(pos)][r][j] for r in range(3)], gravity)
                          for m, pos in gravity_points if m != 0), sp.Integer(0))) for j in range(n)]
    friction = program.lets(list(actuator_friction(model, sp.Matrix(qdot))))
    return PlatformDynamics(model, program, x, xd, actuators, J, bias, qdot, M, Cx, g, friction, terms,
                            conditions, closed_form)


def _assemble(program, terms, n):
    """M = sum W_ab L_a^T L_b (symmetric by construction), C = sum W_ab L_a^T L_b'."""
    M = [[None] * n for _ in range(n)]
    C = [[None] * n for _ in range(n)]

    def pair_sum(second, i, j):
        total = sp.Integer(0)
        for term in terms:
            W = term.weight
            for a in range(W.rows):
                for b in range(W.cols):
                    if W[a, b] != 0:
                        La, Xb = term.jacobians[a], getattr(term, second)[b]
                        total += W[a, b] * sum((La[r][i] * Xb[r][j] for r in range(len(La))), sp.Integer(0))
        return program.let(total)

    for i in range(n):
        for j in range(n):
            if j >= i:
                M[i][j] = M[j][i] = pair_sum("jacobians", i, j)
            C[i][j] = pair_sum("rates", i, j)
    return M, C
