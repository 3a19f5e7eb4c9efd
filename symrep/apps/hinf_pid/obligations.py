"""Proof obligations of Hong's inverse-optimal H-infinity PID, equations (22)-(46).

Standalone provider (no model file): every check runs on a generic Lagrange system with n joints
-- symmetric M, C constrained only by Mdot = C + C^T -- see :mod:`symrep.control.hinf_pid.symbolic`.
Obligations are generated for n = 1, 2, 3 (``JOINT_COUNTS``); names end in ``_n<joints>``.
"""

from functools import lru_cache

import sympy as sp

from symrep.apps.hinf_pid import tuning
from symrep.control.hinf_pid import bound, conditions, symbolic as hs
from symrep.proofs.exact import equal, positivity_certificate, zero_residual
from symrep.proofs.obligation import Obligation, Verdict

MODEL = "hinf_pid"
JOINT_COUNTS = (1, 2, 3)


@lru_cache(maxsize=None)
def _symbolic(n):
    """Gains, state and both generic plants for n joints (built once per n)."""
    gains, state = hs.symbolic_gains(n), hs.error_state(n)
    return gains, state, hs.symbol_plant(n), hs.function_plant(n, state)


@lru_cache(maxsize=None)
def _function_setup(n):
    """V, A, B of the function plant: V(x, t) = x^T P(q_d(t) - e) x / 2."""
    gains, state, _, fp = _symbolic(n)
    ss = hs.factored_state_space(fp.M, fp.C, gains)
    P = hs.lyapunov_matrix(fp.M, gains)
    return P, hs.value_function(P, state.x), ss


def check_error_model_23(n):
    """(21) + (22) + the definition of s give (23): M s' + C s = w + u, u = -tau."""
    gains, state, plant, _ = _symbolic(n)
    vec = lambda p: sp.Matrix(sp.symbols(f"{p}1:{n + 1}", real=True))  # noqa: E731
    g, d, tau, qd_dot, qd_ddot = (vec(p) for p in ("g", "d", "tau", "qdd", "qddd"))
    M, C = plant.M, plant.C
    q_dot = qd_dot - state.ed
    q_ddot = M.adjugate() * (tau - C * q_dot - g - d) / M.det(method="berkowitz")   # (21)
    s = hs.composite_error(gains, state)
    s_dot = (qd_ddot - q_ddot) + gains.KP * state.ed + gains.KI * state.e           # d/dt of s
    w = hs.extended_disturbance(M, C, g, d, gains, state, qd_dot, qd_ddot)           # (22)
    return zero_residual(M * s_dot + C * s - (w - tau), "M s' + C s - (w + u)")


def check_state_space_24(n):
    """(23) in the state x = [int e, e, e'] is x' = A x + B w + B u with A, B as printed (24)."""
    gains, state, plant, _ = _symbolic(n)
    w, u = (sp.Matrix(sp.symbols(f"{p}1:{n + 1}", real=True)) for p in ("w", "u"))
    M, C = plant.M, plant.C
    s = hs.composite_error(gains, state)
    s_dot = M.adjugate() * (w + u - C * s) / M.det(method="berkowitz")               # from (23)
    e_ddot = s_dot - gains.KP * state.ed - gains.KI * state.e
    x_dot = sp.Matrix.vstack(state.e, state.ed, e_ddot)
    A, B = hs.state_space(M, C, gains)
    verdict = zero_residual(x_dot - (A * state.x + B * w + B * u))
    if not verdict.holds:
        return Verdict(False, verdict.residual, "x' - (A x + B w + B u)")
    factored = hs.factored_state_space(M, C, gains)
    verdict = zero_residual(factored.A - A)
    if not verdict.holds:
        return Verdict(False, verdict.residual, "A0 - B C T differs from the printed A")
    return zero_residual(factored.B - B, "x' = A x + B (w + u); printed A = A0 - B C T")


def check_value_gradient_30_34(n):
    """(30), (34): V_x B = x^T P B = s^T, V_x by differentiation of V(x, t) = x^T P(q) x / 2."""
    gains, state, _, _ = _symbolic(n)
    P, V, ss = _function_setup(n)
    VxB = (hs.value_gradient(V, state.x) * ss.B).applyfunc(sp.cancel)
    verdict = zero_residual(VxB - state.x.T * P * ss.B)
    if not verdict.holds:
        return Verdict(False, verdict.residual, "V_x B != x^T P B")
    return zero_residual(VxB - hs.composite_error(gains, state).T, "x^T P B = s^T")


def check_hji_is_riccati_31(n):
    """(26) with V = x^T P x / 2 equals x^T (31) x / 2 for every symmetric Q and R^-1 (29)-(31).

    Pdot is the total derivative of P(q_d(t) - e) along the motion.
    """
    gains, state, _, fp = _symbolic(n)
    P, V, ss = _function_setup(n)
    Q = hs.symmetric_symbols("Q", 3 * n)
    Rinv = hs.symmetric_symbols("Ri", n)
    lhs = hs.hji(V, state.x, fp.t, ss, Rinv, Q, gains.gamma)
    ric = hs.riccati(P, fp.total_derivative(P), ss, Rinv, Q, gains.gamma)
    rhs = (state.x.T * ric * state.x)[0, 0] / 2
    return zero_residual(lhs - rhs, "HJI(26) - x^T Riccati(31) x / 2, Q and R^-1 generic")


def check_hji_26(n):
    """The HJI (26) holds identically for V = x^T P x/2 with P (28), R (32) and Q (33)."""
    gains, state, _, fp = _symbolic(n)
    _, V, ss = _function_setup(n)
    H = hs.hji(V, state.x, fp.t, ss, hs.control_weight_inverse(gains), hs.state_weight(gains),
               gains.gamma)
    return zero_residual(H, "HJI(26) with M(q) generic functions, C = Mdot/2 + S (S skew)")


def derived_state_weight(n):
    """Q solved from the Riccati equation (31) with P (28), R (32), Pdot = T^T (C + C^T) T."""
    gains, _, plant, _ = _symbolic(n)
    P = hs.lyapunov_matrix(plant.M, gains)
    Pdot = hs.time_derivative(P, plant.rates())
    ss = hs.factored_state_space(plant.M, plant.C, gains)
    zero_q = sp.zeros(3 * n, 3 * n)
    ric = hs.riccati(P, Pdot, ss, hs.control_weight_inverse(gains), zero_q, gains.gamma)
    return (-ric).applyfunc(sp.cancel)


def check_riccati_q_33(n):
    """(31) with P (28) and R (32) holds with exactly Q (33): Q derived from (31) equals (33)."""
    gains = _symbolic(n)[0]
    return equal(derived_state_weight(n), hs.state_weight(gains),
                 "Q = -(Pdot + A^T P + P A - P B K B^T P), Mdot = C + C^T")


def check_riccati_parts_33(n):
    """The two matrices printed under (33): Pdot + A^T P + P A and P B K B^T P."""
    gains, _, plant, _ = _symbolic(n)
    P = hs.lyapunov_matrix(plant.M, gains)
    ss = hs.factored_state_space(plant.M, plant.C, gains)
    first, second = hs.printed_riccati_parts(gains)
    PB = (P * ss.B).applyfunc(sp.cancel)
    PA = P * ss.A0 - PB * ss.CT
    verdict = zero_residual(hs.time_derivative(P, plant.rates()) + PA.T + PA - first)
    if not verdict.holds:
        return Verdict(False, verdict.residual, "Pdot + A^T P + P A differs from the print")
    return zero_residual(PB * gains.K * PB.T - second, "both printed matrices (A = A0 - B C T)")


def check_optimal_control_27_35(n):
    """u = -R^-1 B^T V_x^T (27), V_x by differentiation, equals -(K + I/gamma^2) s; tau = -u (35)."""
    gains, state, _, _ = _symbolic(n)
    _, V, ss = _function_setup(n)
    Rinv = hs.control_weight_inverse(gains)
    u = hs.optimal_control(V, state.x, ss.B, Rinv)
    return zero_residual(u + Rinv * hs.composite_error(gains, state), "u(27) + (K + I/gamma^2) s")


def _condition_verdict(per_joint, expected, gains, what):
    n = gains.n
    for i in range(n):
        if per_joint[i] != [sp.expand(expected(i))]:
            return Verdict(False, sp.sstr(per_joint[i]), f"joint {i + 1}: derived {what} condition")
    comparisons = [conditions.compare(per_joint[i][0], conditions.paper_condition(gains, i))
                   for i in range(n)]
    return Verdict(True, "0", f"derived: {' and '.join(f'{c[0]} > 0' for c in per_joint)}; "
                   f"paper's K_P^2 > 2 K_I is {comparisons[0].verdict} ({comparisons[0].evidence})")


def check_p_condition(n):
    """P (28) > 0  <=>  M > 0 and kp_i^2 > ki_i for every joint (given K, K_P, K_I > 0)."""
    gains, _, plant, _ = _symbolic(n)
    per_joint = conditions.p_conditions(hs.lyapunov_matrix(plant.M, gains), plant.M, gains)
    return _condition_verdict(per_joint, lambda i: gains.KP[i, i]**2 - gains.KI[i, i], gains, "P > 0")


def check_p_condition_paper_sufficient(n):
    """The paper's K_P^2 > 2 K_I is sufficient but not necessary for P > 0."""
    gains, _, plant, _ = _symbolic(n)
    per_joint = conditions.p_conditions(hs.lyapunov_matrix(plant.M, gains), plant.M, gains)
    for i in range(n):
        c = conditions.compare(per_joint[i][0], conditions.paper_condition(gains, i))
        if not (c.sufficient and not c.necessary):
            return Verdict(False, c.verdict, f"joint {i + 1}: {c.evidence}")
    return Verdict(True, "0", c.evidence)


def check_q_condition(n):
    """Q (33) > 0  <=>  kp_i^2 > 2 ki_i for every joint: the paper's condition, necessary and
    sufficient (given K > 0, K_I > 0); and Q is the one derived from (31), see riccati_Q_33."""
    gains = _symbolic(n)[0]
    per_joint = conditions.q_conditions(hs.state_weight(gains), n)
    verdict = _condition_verdict(per_joint, lambda i: conditions.paper_condition(gains, i), gains,
                                 "Q > 0")
    if verdict.holds:
        c = conditions.compare(per_joint[0][0], conditions.paper_condition(gains, 0))
        if not (c.sufficient and c.necessary):
            return Verdict(False, c.verdict, c.evidence)
    return verdict


def check_lyapunov_derivative_37(n):
    """Along (36), d/dt(s^T M s / 2) = -s^T (K + I/gamma^2) s + s^T w (Mdot = C + C^T)."""
    gains, _, plant, _ = _symbolic(n)
    s, w = (sp.Matrix(sp.symbols(f"{p}1:{n + 1}", real=True)) for p in ("s", "w"))
    M, C = plant.M, plant.C
    Rinv = hs.control_weight_inverse(gains)
    s_dot = M.adjugate() * (w - C * s - Rinv * s) / M.det(method="berkowitz")          # (36)
    W = (s.T * M * s)[0, 0] / 2
    rates = dict(plant.rates())
    rates.update(dict(zip(s, s_dot)))
    return equal(hs.time_derivative(W, rates), (-s.T * Rinv * s + s.T * w)[0, 0],
                 "product rule over s and the entries of M")


def check_completing_square_37(n):
    """-s^T(K + I/g^2)s + s^T w = -s^T(K + I/(2g^2))s - g^2/2 |s/g^2 - w|^2 + g^2/2 |w|^2 (37)."""
    gains = _symbolic(n)[0]
    s, w = (sp.Matrix(sp.symbols(f"{p}1:{n + 1}", real=True)) for p in ("s", "w"))
    g2 = gains.gamma**2
    lhs = (-s.T * hs.control_weight_inverse(gains) * s + s.T * w)[0, 0]
    r = s / g2 - w
    rhs = (-s.T * (gains.K + hs.identity(n) / (2 * g2)) * s)[0, 0] - g2 / 2 * (r.T * r)[0, 0] \
        + g2 / 2 * (w.T * w)[0, 0]
    return equal(lhs, rhs)


def check_k_min_step(n):
    """-s^T K s <= -k |s|^2 with k = min k_i: s^T K s - k |s|^2 = sum (k_i - k) s_i^2 >= 0."""
    s = sp.Matrix(sp.symbols(f"s1:{n + 1}", real=True))
    k = sp.Symbol("k", positive=True)
    delta = sp.symbols(f"delta1:{n + 1}", nonnegative=True)        # k_i = k + delta_i
    K = sp.diag(*[k + d for d in delta])
    gap = sp.expand((s.T * K * s)[0, 0] - k * (s.T * s)[0, 0])
    terms = sp.Add.make_args(gap)
    if not all(t.as_coeff_Mul()[0] > 0 for t in terms):
        return Verdict(False, sp.sstr(gap), "not a non-negative combination")
    return equal(gap, sum(d * si**2 for d, si in zip(delta, s)), "sum of delta_i s_i^2")


def check_bound_40_printed():
    """Printed (40) fails: an exact counterexample with n = 2, constant M, C = 0, s(0) = 0."""
    example = bound.counterexample()
    for residual in bound.ode_residuals(example):
        verdict = zero_residual(residual)
        if not verdict.holds:
            raise ValueError(f"counterexample is not a solution of (36): {verdict.residual}")
    lower, printed, upper = bound.counterexample_margin(example)
    corrected = bound.condition_number_bound(example)
    if not upper <= corrected:
        raise ValueError("counterexample violates the corrected bound too")
    if lower > printed:
        return Verdict(False, f"|s(T)|^2 >= {lower} > {printed} = (gamma^2 ||w||_inf)^2/(2 k gamma^2 + 1)",
                       f"M = diag{example.mu}, k = {example.k}, gamma = {example.gamma}, "
                       f"w = e1 on [0, {example.T1}), e2 for {example.T2}; corrected bound squared "
                       f"{corrected} >= |s|^2 (<= {upper})")
    return Verdict(True, "0", "counterexample does not exceed the printed bound")


def check_bound_corrected():
    """Corrected (39)-(40): every algebraic step, exact (see symrep.control.hinf_pid.bound)."""
    for what, residual in bound.corrected_bound_steps():
        verdict = zero_residual(residual)
        if not verdict.holds:
            return Verdict(False, verdict.residual, what)
    return Verdict(True, "0", f"{len(bound.corrected_bound_steps())} identities")


def check_tuning_rules_41():
    """Square rule at small k, linear rule at large k: r(k) = f(gamma)/f(gamma/2) decreases
    strictly in k from 4 (k -> 0) to 2 (k -> oo), f = gamma^2/sqrt(2 k gamma^2 + 1)."""
    small, large = tuning.ratio_limits()
    if (small, large) != (4, 2):
        return Verdict(False, f"limits {small}, {large}", "expected 4 and 2")
    k, gamma = sp.symbols("k gamma", positive=True)
    f = gamma**2 / sp.sqrt(2 * k * gamma**2 + 1)
    r_squared = sp.cancel((f / f.subs(gamma, gamma / 2))**2)
    numerator, denominator = sp.fraction(sp.cancel(-sp.diff(r_squared, k)))
    verdict = positivity_certificate(numerator)
    if not verdict.holds:
        return Verdict(False, verdict.residual, "-d(r^2)/dk numerator not certified positive")
    return Verdict(True, "0", f"limits 4 and 2; -d(r^2)/dk = {numerator}/({sp.factor(denominator)})")


def check_tuning_rules_42_printed():
    """Printed (42): |s| ∝ gamma^2 for *large* k (and ∝ gamma for small k) -- labels swapped."""
    _, large = tuning.ratio_limits()
    return equal(large, 4, "lim_{k->oo} f(gamma)/f(gamma/2) (square rule would give 4)")


def check_cost_factorisation_46(n, printed):
    """(45)-(46): Q + P B R^-1 B^T P = K_Pi K_gamma K_Pi."""
    gains, _, plant, _ = _symbolic(n)
    _, B = hs.state_space(plant.M, plant.C, gains)
    P = hs.lyapunov_matrix(plant.M, gains)
    W = hs.cost_weight(hs.state_weight(gains), P, B, hs.control_weight_inverse(gains))
    K_pi, K_gamma = hs.cost_factors_46(gains, printed=printed)
    return equal(W, K_pi * K_gamma * K_pi, "printed K_gamma" if printed else "corrected K_gamma")


def check_quasi_static_gain_36():
    """For constant w, M and C = 0 the equilibrium of (36) is s = gamma^2/(k gamma^2 + 1) w, and
    g(gamma)/g(gamma/2) tends to 4 as k -> 0 and to 1 (not 2) as k -> oo."""
    k, gamma = sp.symbols("k gamma", positive=True)
    w = sp.Symbol("w", real=True)
    s = sp.solve(sp.Eq(0, w - (k + 1 / gamma**2) * sp.Symbol("s")), sp.Symbol("s"))[0]  # (36), s' = 0
    verdict = equal(s, gamma**2 / (k * gamma**2 + 1) * w)
    if not verdict.holds:
        return Verdict(False, verdict.residual, "equilibrium of (36)")
    g = s / w
    ratio = sp.cancel(g / g.subs(gamma, gamma / 2))
    limits = (sp.limit(ratio, k, 0, "+"), sp.limit(ratio, k, sp.oo))
    if limits != (4, 1):
        return Verdict(False, f"limits {limits}", "expected 4 and 1")
    return Verdict(True, "0", f"ratio {ratio}: 4 as k -> 0, 1 as k -> oo")


def _linear_closed_loop():
    """n = 1, constant inertia m, C = g = d = 0, q_d constant: (21) with tau (35) is linear in
    x = (int e, e, e'); its characteristic polynomial and Hurwitz determinant Delta_2."""
    m, k, gamma, kp, ki, p = sp.symbols("m k gamma kp ki p", positive=True)
    G = k + 1 / gamma**2
    # e = q_d - q, q'' = tau/m = G s/m, so e'' = -G (e' + kp e + ki int e)/m
    A = sp.Matrix([[0, 1, 0], [0, 0, 1], [-G * ki / m, -G * kp / m, -G / m]])
    a3, a2, a1, a0 = sp.Poly(sp.expand(m * (p * sp.eye(3) - A).det()), p).all_coeffs()
    return (m, k, gamma, kp, ki), G, (a3, a2, a1, a0), sp.factor(a2 * a1 - a3 * a0)


def check_closed_loop_stability():
    """Linear closed loop (n = 1, constant m): Hurwitz iff (k + 1/gamma^2) kp > m ki (Routh)."""
    (m, k, gamma, kp, ki), G, coefficients, delta2 = _linear_closed_loop()
    if not all(positivity_certificate(c).holds for c in coefficients):
        return Verdict(False, sp.sstr(coefficients), "coefficients not all positive")
    numerator, denominator = sp.fraction(sp.cancel(delta2))
    if not denominator.is_positive:
        return Verdict(False, sp.sstr(denominator), "denominator of Delta_2 not positive")
    sign, condition = conditions.essential_factor(numerator)
    verdict = equal(sign * condition, (k * gamma**2 + 1) * kp - m * ki * gamma**2)
    if not verdict.holds:
        return Verdict(False, verdict.residual, "Routh-Hurwitz Delta_2 condition")
    return Verdict(True, "0", f"char. poly coefficients {coefficients}; Delta_2 = {delta2}: "
                   f"stable iff (k + 1/gamma^2) kp > m ki")


def check_always_stable_printed():
    """Printed (section 4.3): the PID (35) makes the system EDISS, 'always stable', for every
    admissible gain. Counterexample: m = 50 kg m^2, k = 2, gamma = 0.28, K_P = 30, K_I = 120
    (Table 1's first row; K_P^2 > 2 K_I holds)."""
    symbols, _, coefficients, delta2 = _linear_closed_loop()
    point = dict(zip(symbols, (sp.Integer(50), sp.Integer(2), sp.Rational(7, 25), sp.Integer(30),
                               sp.Integer(120))))
    value = delta2.xreplace(point)
    if all(c.xreplace(point) > 0 for c in coefficients) and value < 0:
        return Verdict(False, f"Delta_2 = {value} < 0 at {point}: two roots in Re p > 0",
                       "w (22) contains M (K_P e' + K_I e) + C (K_P e + K_I int e): it is not "
                       "exogenous, so the bound (40) in ||w||_inf does not close the loop")
    return Verdict(True, "0", f"Delta_2 = {value} at the counterexample")


def _per_n(n):
    def ob(name, statement, check, erratum=False):
        return Obligation(f"hinf_pid_{name}_n{n}", MODEL, f"[n = {n}] {statement}", check, erratum)

    return [
        ob("error_model_23", "(21), (22) and s = e' + K_P e + K_I int e give (23) M s' + C s = w + u",
           lambda: check_error_model_23(n)),
        ob("state_space_24", "(23) in x = [int e, e, e'] is (24) with A(x, t), B(x, t) as printed",
           lambda: check_state_space_24(n)),
        ob("value_gradient_30_34", "V_x B = x^T P B = s^T for V = x^T P(q) x / 2 (30), (34)",
           lambda: check_value_gradient_30_34(n)),
        ob("hji_is_riccati_29_31", "HJI (26) = x^T [Riccati (31)] x / 2 for any Q, R (29)-(31)",
           lambda: check_hji_is_riccati_31(n)),
        ob("riccati_Q_33", "(31) with P (28), R (32) holds with exactly Q (33)",
           lambda: check_riccati_q_33(n)),
        ob("riccati_parts_33", "the matrices Pdot + A^T P + P A and P B K B^T P printed under (33)",
           lambda: check_riccati_parts_33(n)),
        ob("hji_26", "HJI (26) holds identically with P (28), R (32), Q (33)",
           lambda: check_hji_26(n)),
        ob("optimal_control_27_35", "u = -R^-1 B^T V_x^T (27) equals -(K + I/gamma^2) s (35)",
           lambda: check_optimal_control_27_35(n)),
        ob("P_condition_28", "P (28) > 0 iff M > 0 and kp_i^2 > ki_i (K, K_P, K_I > 0)",
           lambda: check_p_condition(n)),
        ob("P_condition_paper_28", "the paper's K_P^2 > 2 K_I is sufficient, not necessary, for P > 0",
           lambda: check_p_condition_paper_sufficient(n)),
        ob("Q_condition_33", "Q (33) > 0 iff kp_i^2 > 2 ki_i: the paper's condition, necessary and "
           "sufficient", lambda: check_q_condition(n)),
        ob("lyapunov_derivative_37", "d/dt(s^T M s/2) = -s^T (K + I/gamma^2) s + s^T w along (36)",
           lambda: check_lyapunov_derivative_37(n)),
        ob("completing_square_37", "the completing-the-square step of (37)",
           lambda: check_completing_square_37(n)),
        ob("k_min_step_37", "-s^T K s <= -k |s|^2, k = min_i k_i (second line of (37) to (38))",
           lambda: check_k_min_step(n)),
        ob("cost_factorisation_46_printed", "printed (46): Q + P B R^-1 B^T P = K_Pi K_gamma K_Pi "
           "with K_gamma's coupling gamma^2/(k gamma^2 + 1)", lambda: check_cost_factorisation_46(n, True),
           erratum=True),
        ob("cost_factorisation_46", "corrected (46): the same with coupling (k gamma^2 + 1)/gamma^2 "
           "= k + 1/gamma^2 (R^-1, not R)", lambda: check_cost_factorisation_46(n, False)),
    ]


def obligations():
    """Every Hong (2007) obligation: per joint count, then the n-free ones."""
    result = [o for n in JOINT_COUNTS for o in _per_n(n)]
    result += [
        Obligation("hinf_pid_bound_40_printed", MODEL,
                   "printed (38)-(40): |s(t)| <= gamma^2/sqrt(2 k gamma^2 + 1) ||w||_inf (s(0) = 0) "
                   "for every Lagrange system", check_bound_40_printed, erratum=True),
        Obligation("hinf_pid_bound_39_40", MODEL,
                   "corrected (39)-(40): |s(t)| <= sqrt(lambda_max/lambda_min) (|s(0)| e^{-alpha t/2} "
                   "+ gamma^2/sqrt(2 k gamma^2 + 1) ||w||_inf), alpha = (2 k gamma^2 + 1)/(lambda_max "
                   "gamma^2)", check_bound_corrected),
        Obligation("hinf_pid_tuning_rules_41", MODEL,
                   "(41): f(gamma)/f(gamma/2) falls from 4 (square rule, small k) to 2 (linear rule, "
                   "large k)", check_tuning_rules_41),
        Obligation("hinf_pid_tuning_rules_42_printed", MODEL,
                   "printed (42): |s| ∝ gamma^2 for large k, ∝ gamma for small k",
                   check_tuning_rules_42_printed, erratum=True),
        Obligation("hinf_pid_quasi_static_gain_36", MODEL,
                   "quasi-static w -> s gain of (36) is gamma^2/(k gamma^2 + 1): ratio per halving "
                   "of gamma 4 (k -> 0) to 1 (k -> oo)", check_quasi_static_gain_36),
        Obligation("hinf_pid_always_stable_printed", MODEL,
                   "printed (section 4.3, (43)): with the PID (35) the system is EDISS and 'always "
                   "stable' for every admissible K, K_P, K_I, gamma", check_always_stable_printed,
                   erratum=True),
        Obligation("hinf_pid_closed_loop_stability", MODEL,
                   "corrected: n = 1, constant inertia m, no gravity/friction: the closed loop is "
                   "stable iff (k + 1/gamma^2) K_P > m K_I (Routh-Hurwitz)",
                   check_closed_loop_stability),
    ]
    return result
