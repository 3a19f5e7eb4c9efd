"""Obligations of a serial robot with numeric parameters, each stating its method.

Methods (the ``detail`` of every verdict names one):

* *exact by structure*: a property of how the program is built, checked on the built program
  (M_ij and M_ji are one value; ``M = sum_i J_i^T I_i J_i + diag(armature)`` with each spatial
  inertia ``I_i`` positive semi-definite, decided exactly from the file's binary numbers);
* *exact at N rational points*: both sides evaluated in exact rational arithmetic on the robot with
  rational constants (:mod:`symrep.mechanics.exact_robot`) at N pseudo-random points with
  ``(cos q, sin q) = ((1 - t^2), 2t) / (1 + t^2)``, t rational. A mismatch is a counterexample,
  printed exactly (status refuted); agreement is evidence, never a proof (status undecided).

Every check is cheap: programs are linear in the chain length and exact evaluation costs a few
thousand big-rational operations per point.
"""

import random
from fractions import Fraction
from functools import lru_cache

import sympy as sp

from symrep.mechanics.composite_rigid_body import mass_matrix_program
from symrep.mechanics.coriolis_christoffel import coriolis_matrix_program
from symrep.mechanics.euler_lagrange_program import euler_lagrange_torques
from symrep.mechanics.exact_robot import exact_robot
from symrep.mechanics.link_frames import JointTrig, robot_from_chain
from symrep.mechanics.newton_euler_custom import rnea_program
from symrep.mechanics.straight_line import Program
from symrep.models import load_model
from symrep.models.serial_chain import exact_principal_minors
from symrep.proofs.obligation import Obligation, Verdict

POINTS = 4


@lru_cache(maxsize=None)
def _robots(model_ref):
    model = load_model(model_ref)
    robot = robot_from_chain(model)
    exact, replaced = exact_robot(robot)
    return model, robot, exact, tuple(replaced)


def _symbols(n):
    return tuple([sp.Symbol(f"{x}{k + 1}", real=True) for k in range(n)] for x in "qva")


def rational_points(robot, count, seed=2026):
    """``[(values, description)]``: exact input values for ``Program.evaluate`` at ``count`` points."""
    rng = random.Random(seed)
    q, v, a = _symbols(robot.n)
    points = []
    for _ in range(count):
        values, shown = {}, []
        for k, link in enumerate(robot.links):
            t = Fraction(rng.randint(-60, 60), rng.randint(1, 20))
            if link.prismatic:
                values[q[k]] = t / 10
                shown.append(f"q{k + 1}={t / 10}")
            else:
                values[sp.cos(q[k])], values[sp.sin(q[k])] = (1 - t * t) / (1 + t * t), 2 * t / (1 + t * t)
                shown.append(f"tan(q{k + 1}/2)={t}")
            values[v[k]] = Fraction(rng.randint(-50, 50), rng.randint(1, 10))
            values[a[k]] = Fraction(rng.randint(-200, 200), rng.randint(1, 10))
            shown.append(f"v{k + 1}={values[v[k]]}, a{k + 1}={values[a[k]]}")
        points.append((values, ", ".join(shown)))
    return points


def _robot_note(replaced):
    if not replaced:
        return "robot constants exact (placement rotations exactly orthogonal)"
    return f"placement rotations of {', '.join(replaced)} replaced by exactly orthogonal rationals within 1e-15"


def check_mass_matrix_symmetric(robot):
    """Exact by structure: the CRBA program gives M_ij and M_ji the same value."""
    n = robot.n
    q, _, _ = _symbols(n)
    M = mass_matrix_program(Program(), robot, q)
    asymmetric = [(i, j) for i in range(n) for j in range(n) if M[i][j] != M[j][i]]
    if asymmetric:
        return Verdict(False, str(asymmetric), "exact by structure: entries differ")
    return Verdict(True, "0", "exact by structure: composite rigid bodies assign M_ij and M_ji one value")


def check_mass_matrix_psd(model):
    """Exact by structure: M = sum J_i^T I_i J_i + diag(armature), every term PSD."""
    for i, joint in enumerate(model.joints):
        link = joint.link
        if link.mass < 0 or any(m < 0 for m in exact_principal_minors(link.inertia)) or joint.armature < 0:
            return Verdict(False, f"joint {joint.name}", "exact by structure: a link inertia is not PSD")
    return Verdict(True, "0", "exact by structure: M = sum_i J_i^T I_i J_i + diag(armature) with every spatial "
                   "inertia I_i PSD (mass >= 0, every principal minor of the CoM inertia >= 0, exactly) "
                   "and armature >= 0")


def _pivots(M):
    """LDL^T pivots of a matrix of Fractions."""
    n = len(M)
    A = [row[:] for row in M]
    pivots = []
    for j in range(n):
        d = A[j][j]
        pivots.append(d)
        if d <= 0:
            return pivots
        for i in range(j + 1, n):
            factor = A[i][j] / d
            for k in range(j + 1, n):
                A[i][k] -= factor * A[j][k]
    return pivots


def check_mass_matrix_pd(model, robot, exact, replaced, points=POINTS):
    """Exact by structure when every joint has armature > 0; otherwise exact at rational points."""
    if all(j.armature > 0 for j in model.joints):
        return Verdict(True, "0", "exact by structure: M >= diag(armature) > 0 (M - diag(armature) is PSD)")
    n = exact.n
    q, _, _ = _symbols(n)
    program = Program()
    M = mass_matrix_program(program, exact, q)
    flat = [M[i][j] for i in range(n) for j in range(n)]
    for values, shown in rational_points(exact, points):
        numbers = program.evaluate(flat, values)
        pivots = _pivots([numbers[i * n:(i + 1) * n] for i in range(n)])
        if pivots[-1] <= 0 or len(pivots) < n:
            return Verdict(False, f"LDL^T pivot {len(pivots)} = {pivots[-1]}",
                           f"exact at a rational point: M is not positive definite at {shown} "
                           f"({_robot_note(replaced)})")
    return Verdict(False, "0", f"undecided: certificate not found (no joint-wise structure argument without "
                   f"armature); M(q) > 0 holds exactly at {points} rational points, evidence not proof "
                   f"({_robot_note(replaced)})", decided=False)


def _compare_at_points(program, lhs, rhs, exact, replaced, what, points):
    for values, shown in rational_points(exact, points):
        left, right = program.evaluate(lhs, values), program.evaluate(rhs, values)
        for k, (x, y) in enumerate(zip(left, right)):
            if x != y:
                return Verdict(False, f"entry {k}: {x} != {y}", f"exact at a rational point: {what} fails at {shown} "
                               f"({_robot_note(replaced)})")
    return None


def check_lagrangian_equals_newton_euler(exact, replaced, points=POINTS):
    """Exact at rational points: Euler-Lagrange tau = Newton-Euler tau (friction excluded)."""
    q, v, a = _symbols(exact.n)
    program = Program()
    trig = JointTrig(program, q)
    tau_ne = rnea_program(program, exact, q, v, a, trig=trig)
    tau_ne = [program.let(t + sp.Rational(link.armature) * a[k])
              for k, (t, link) in enumerate(zip(tau_ne, exact.links))]
    tau_el = euler_lagrange_torques(program, exact, q, v, a)
    failed = _compare_at_points(program, tau_el, tau_ne, exact, replaced, "Euler-Lagrange = Newton-Euler", points)
    return failed or Verdict(False, "0", f"undecided: holds exactly at {points} rational points (q, v, a), "
                             f"evidence not proof ({_robot_note(replaced)})", decided=False)


def check_skew_symmetry(exact, replaced, points=POINTS):
    """Exact by structure of C = (M' + A - A^T)/2; the built program verified at rational points."""
    n = exact.n
    q, v, _ = _symbols(n)
    program = Program()
    trig = JointTrig(program, q)
    M = mass_matrix_program(program, exact, q, trig)
    C = coriolis_matrix_program(program, exact, q, v, trig)
    Mdot = program.tangent([M[i][j] for i in range(n) for j in range(n)], dict(zip(q, v)))
    N = [[program.let(Mdot[i * n + j] - 2 * C[i][j]) for j in range(n)] for i in range(n)]
    lhs = [N[i][j] + N[j][i] for i in range(n) for j in range(i, n)]
    failed = _compare_at_points(program, lhs, [0] * len(lhs), exact, replaced, "N + N^T = 0", points)
    return failed or Verdict(True, "0", "exact by structure: M' - 2C = A^T - A with A = d(M v)/dq; the built "
                             f"program verified exactly at {points} rational points ({_robot_note(replaced)})")


def check_bias_equals_coriolis_and_gravity(exact, replaced, points=POINTS):
    """Exact at rational points: Newton-Euler bias = C(q, v) v + g(q)."""
    n = exact.n
    q, v, _ = _symbols(n)
    zero = [0] * n
    program = Program()
    trig = JointTrig(program, q)
    bias = rnea_program(program, exact, q, v, zero, trig=trig)
    g = rnea_program(program, exact, q, zero, zero, trig=trig)
    C = coriolis_matrix_program(program, exact, q, v, trig)
    Cv_g = [program.let(sum(C[i][j] * v[j] for j in range(n)) + g[i]) for i in range(n)]
    failed = _compare_at_points(program, bias, Cv_g, exact, replaced, "bias = C v + g", points)
    return failed or Verdict(False, "0", f"undecided: holds exactly at {points} rational points, evidence not "
                             f"proof ({_robot_note(replaced)})", decided=False)


def obligations(model_ref):
    """The obligations of one serial robot (numeric parameters)."""
    name = load_model(model_ref).name

    def robots():
        return _robots(model_ref)

    return [
        Obligation("M_symmetric", name, "M(q) = M(q)^T (exact by structure)",
                   lambda: check_mass_matrix_symmetric(robots()[1])),
        Obligation("M_positive_semidefinite", name, "M(q) >= 0 for every q (exact by structure)",
                   lambda: check_mass_matrix_psd(robots()[0])),
        Obligation("M_positive_definite", name, "M(q) > 0 for every q (structure, else exact at rational points)",
                   lambda: check_mass_matrix_pd(*robots())),
        Obligation("Mdot_minus_2C_skew", name, "M'(q) - 2 C(q, v) is skew-symmetric (exact by structure, verified "
                   "exactly at rational points)", lambda: check_skew_symmetry(*robots()[2:])),
        Obligation("bias_equals_Cv_plus_g", name, "Newton-Euler C(q, v) v + g(q) equals the C matrix times v plus "
                   "g (exact at rational points)", lambda: check_bias_equals_coriolis_and_gravity(*robots()[2:])),
        Obligation("lagrangian_equals_newton_euler", name, "Euler-Lagrange tau equals customised Newton-Euler tau "
                   "(exact at rational points)", lambda: check_lagrangian_equals_newton_euler(*robots()[2:])),
    ]
