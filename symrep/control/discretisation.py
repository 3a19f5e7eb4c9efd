"""Exact zero-order-hold discretisation of a rational G(s), and discrete plants in z^-1.

The discrete plant is kept in the paper's form (1): ``G_s(z^-1) = z^-d B(z^-1) / A(z^-1)`` with
``A(0) = 1`` and ``B(0) != 0``. Coefficients are SymPy expressions (exact: rationals, or exp/cos/sin
of rationals from the ZOH), so that identities about the feedforward built from them can be proved
exactly; numbers are taken only when a ``control.TransferFunction`` is asked for.

Inputs are bounded so that no input can make the exact algebra run for ever: polynomials of degree
at most :data:`MAX_DEGREE` (num, den, and the delay counted in num's leading zeros), sampling
periods in [:data:`DT_MIN`, :data:`DT_MAX`] seconds (beyond them exp(p dt) of any realistic pole
under- or overflows and the exact exponentials grow without use).
"""

from dataclasses import dataclass

import control
import numpy as np
import sympy as sp

from symrep.errors import SymrepError

s, z, w = sp.symbols("s z w")   # w stands for z^-1 in the polynomials A, B
T = sp.Symbol("T", positive=True)

# Highest polynomial degree (plant order) accepted; exact root finding and the Bezout identity of
# the feedforward grow quickly beyond it.
MAX_DEGREE = 12
DT_MIN = 1e-9   # s
DT_MAX = 1e3    # s


def exact_number(value, field):
    """A float/int/str/SymPy number as an exact SymPy number (floats by their decimal digits)."""
    if isinstance(value, sp.Basic):
        return value
    if isinstance(value, (int, np.integer)):
        return sp.Integer(int(value))
    try:
        number = float(value)
    except (TypeError, ValueError):
        raise SymrepError(f"{field}: must be a finite number (got {value!r})") from None
    if not np.isfinite(number):
        raise SymrepError(f"{field}: must be a finite number (got {value!r})")
    # repr gives the shortest decimal that round-trips: 25.452 -> 25452/1000, not the binary value.
    return sp.Rational(repr(number)) if isinstance(value, float) else sp.Rational(str(value))


@dataclass(frozen=True)
class DiscretePlant:
    """``G(z^-1) = z^-delay B(z^-1) / A(z^-1)``, coefficients in ascending powers of z^-1.

    Parameters
    ----------
    num : tuple of sympy.Expr
        B's coefficients ``b_0 .. b_m`` (``b_0 != 0``; the ``z^-delay`` is not included).
    den : tuple of sympy.Expr
        A's coefficients ``1, a_1 .. a_n``.
    delay : int
        d >= 1 for a strictly proper plant (ZOH of a strictly proper G(s) gives d >= 1).
    dt : float
        Sampling period in seconds.
    """

    num: tuple
    den: tuple
    delay: int
    dt: float

    def A(self, x=w):
        """A as a polynomial expression in ``x`` (default ``w`` = z^-1)."""
        return sum(c * x**i for i, c in enumerate(self.den))

    def B(self, x=w):
        """B as a polynomial expression in ``x`` (default ``w`` = z^-1)."""
        return sum(c * x**i for i, c in enumerate(self.num))

    def expression(self):
        """G as a rational expression in ``z``."""
        return z**-self.delay * self.B(1 / z) / self.A(1 / z)

    def numeric(self):
        """``(num, den)`` as float arrays (ascending z^-1)."""
        return (np.array([float(sp.re(sp.N(c, 30))) for c in self.num]),
                np.array([float(sp.re(sp.N(c, 30))) for c in self.den]))

    def tf(self):
        """The plant as a ``control.TransferFunction`` in z (dt = self.dt)."""
        num, den = self.numeric()
        return transfer_function_from_z_inverse(num, den, self.delay, self.dt)


def transfer_function_from_z_inverse(num, den, delay, dt):
    """``z^-delay num(z^-1)/den(z^-1)`` (ascending z^-1 coefficients) as a TransferFunction in z."""
    num, den = list(map(float, num)), list(map(float, den))
    length = max(len(num) + delay, len(den))
    # Multiply by z^length: both become polynomials in z, descending coefficients for control.
    num_z = [0.0] * delay + num + [0.0] * (length - len(num) - delay)
    den_z = den + [0.0] * (length - len(den))
    return control.tf(np.trim_zeros(num_z, "f") or [0.0], den_z, dt)


def discrete_plant(num, den, dt, delay=None):
    """A plant given directly in z^-1, e.g. (24) of Kim, Kim & Ahn.

    Parameters
    ----------
    num : sequence of number
        Numerator coefficients in ascending powers of z^-1, *including* any leading zeros that are
        the delay (``[0, 5.625e-4, 3.993e-4]`` is ``z^-1 (5.625e-4 + 3.993e-4 z^-1)``), unless
        ``delay`` is given, in which case ``num`` is B alone.
    den : sequence of number
        Denominator coefficients in ascending powers of z^-1; ``den[0]`` must not be zero (it is
        normalised to 1).
    dt : float
        Sampling period, s (> 0).
    delay : int, optional
        Explicit d >= 0 (then ``num`` has no leading zeros for it).
    """
    dt = sampling_period(dt)
    _degree_at_most(num, "num")
    _degree_at_most(den, "den")
    num = [exact_number(c, f"num[{i}]") for i, c in enumerate(num)]
    den = [exact_number(c, f"den[{i}]") for i, c in enumerate(den)]
    if not den or den[0] == 0:
        raise SymrepError("den: the constant coefficient den[0] must be non-zero (got "
                          f"{den[:1] or 'nothing'})")
    if delay is None:
        delay = 0
        while num and num[0] == 0:
            num, delay = num[1:], delay + 1
    elif int(delay) != delay or delay < 0:
        raise SymrepError(f"delay: must be an integer >= 0 (got {delay!r})")
    while num and num[-1] == 0:
        num = num[:-1]
    if not num:
        raise SymrepError("num: at least one coefficient must be non-zero")
    a0 = den[0]
    return DiscretePlant(tuple(c / a0 for c in num),
                         tuple(c / a0 for c in den), int(delay), dt)


def _degree_at_most(coefficients, field):
    if len(coefficients) - 1 > MAX_DEGREE:
        raise SymrepError(f"{field}: degree must be <= {MAX_DEGREE}, i.e. at most {MAX_DEGREE + 1} "
                          f"coefficients (got {len(coefficients)})")


def sampling_period(value, field="dt"):
    """``value`` as a float sampling period in [DT_MIN, DT_MAX] s, else SymrepError naming the range."""
    number = _positive(value, field)
    if not DT_MIN <= number <= DT_MAX:
        raise SymrepError(f"{field}: must be a sampling period in [{DT_MIN:g}, {DT_MAX:g}] s "
                          f"(got {value!r})")
    return number


def _positive(value, field):
    try:
        number = float(value)
    except (TypeError, ValueError):
        raise SymrepError(f"{field}: must be a finite number > 0 (got {value!r})") from None
    if not np.isfinite(number) or number <= 0:
        raise SymrepError(f"{field}: must be a finite number > 0 (got {value!r})")
    return number


def _poles_of_step_response(G):
    """``(numerator, leading coefficient, {pole: multiplicity})`` of ``G(s)/s``."""
    G = sp.together(sp.sympify(G))
    N, D = sp.fraction(G)
    if sp.degree(N, s) > sp.degree(D, s):
        raise SymrepError("G(s): must be proper (numerator degree <= denominator degree)")
    P = sp.Poly(sp.expand(D * s), s)
    poles = sp.roots(P)
    if sum(poles.values()) != P.degree():
        raise SymrepError("G(s): its poles could not be found in closed form; give numbers or "
                          "factor the denominator")
    return N, P.LC(), poles


def _residue(N, lead, poles, pole, sample_time):
    """Residue of ``G(s)/s * z/(z - exp(s T))`` at ``pole`` (repeated poles by derivatives)."""
    multiplicity = poles[pole]
    # (s - p)^m G(s)/s with the factor cancelled by construction (all roots are known), so no
    # polynomial division over the radicals of the poles is needed.
    others = sp.Mul(*[(s - q) ** k for q, k in poles.items() if q != pole])
    kernel = N / (lead * others) * z / (z - sp.exp(s * sample_time))
    return sp.diff(kernel, s, multiplicity - 1).subs(s, pole) / sp.factorial(multiplicity - 1)


def zoh_symbolic(G, sample_time=T):
    """Exact ZOH equivalent ``(1 - z^-1) Z{G(s)/s}`` of a rational ``G(s)`` as an expression in z.

    The z-transform of the sampled step response is the sum of the residues of
    ``G(s)/s * z/(z - exp(s T))`` at the poles of ``G(s)/s``, so the result is exact for symbolic
    parameters whenever SymPy finds the poles in radicals. Complex poles appear as complex
    exponentials here (valid for every parameter value); :func:`zoh_discretise` recombines
    conjugate pairs into real form once the parameters are numbers.

    Parameters
    ----------
    G : sympy.Expr
        Proper rational function of the symbol :data:`s` (parameters may be symbols).
    sample_time : sympy.Expr
        The sampling period (default the symbol :data:`T`).
    """
    N, lead, poles = _poles_of_step_response(G)
    total = sum(_residue(N, lead, poles, p, sample_time) for p in poles)
    return (z - 1) / z * total


def _zoh_real(G, sample_time):
    """ZOH of a G(s) with numeric (exact) coefficients, conjugate pole pairs in real form."""
    N, lead, poles = _poles_of_step_response(G)
    total = sp.Integer(0)
    for pole, multiplicity in poles.items():
        imag = sp.N(sp.im(pole), 30)
        if multiplicity > 1 or imag == 0:
            total += _residue(N, lead, poles, pole, sample_time)
        elif imag > 0:
            # r z/(z - e^{pT}) + conj = z (2 Re r z - 2 Re(r e^{conj(p) T})) / |z - e^{pT}|^2
            r = sp.expand_complex(_residue(N, lead, poles, pole, sample_time) * (z - sp.exp(pole * sample_time)) / z)
            sigma, omega = sp.re(pole), sp.im(pole)
            decay = sp.exp(sigma * sample_time)
            re_r, im_r = sp.re(r), sp.im(r)
            cos_, sin_ = sp.cos(omega * sample_time), sp.sin(omega * sample_time)
            total += z * (2 * re_r * z - 2 * decay * (re_r * cos_ + im_r * sin_)) / (
                z**2 - 2 * decay * cos_ * z + decay**2)
    return (z - 1) / z * total


def zoh_discretise(G, dt, parameters=None):
    """Exact ZOH discretisation of ``G(s)`` at sampling period ``dt``, as a :class:`DiscretePlant`.

    Parameters
    ----------
    G : sympy.Expr
        Proper rational function of :data:`s`; symbols other than ``s`` are parameters.
    dt : float
        Sampling period, s.
    parameters : dict, optional
        ``{symbol: value}`` substituted (as exact decimals) after the symbolic discretisation.

    Returns
    -------
    plant : DiscretePlant
        Coefficients exact (exp/cos/sin of rationals and radicals).
    symbolic : sympy.Expr
        The ZOH equivalent in ``z``, ``T`` and the parameters, before substitution.
    """
    dt_exact = exact_number(sampling_period(dt), "dt")
    symbolic = zoh_symbolic(G)
    values = {sym: exact_number(v, str(sym)) for sym, v in (parameters or {}).items()}
    free = sp.sympify(G).free_symbols - {s} - set(values)
    if free:
        raise SymrepError(f"parameters: give a value for {sorted(map(str, free))}")
    # Discretising G with the values substituted is the same map as substituting them into the
    # symbolic result, and lets conjugate poles be recombined in real closed form.
    expression = _zoh_real(sp.sympify(G).subs(values), dt_exact)
    return plant_from_z_expression(expression, float(dt)), symbolic


def plant_from_z_expression(expression, dt):
    """A rational expression in ``z`` with numeric coefficients as a :class:`DiscretePlant`."""
    N, D = sp.fraction(sp.together(expression))
    N, D = sp.Poly(sp.expand(N), z), sp.Poly(sp.expand(D), z)
    num_desc, den_desc = N.all_coeffs(), D.all_coeffs()
    for c in num_desc + den_desc:
        if abs(sp.N(sp.im(c), 30)) > 1e-25 * max(1, abs(sp.N(c, 30))):
            raise SymrepError(f"G: a discretised coefficient is not real ({sp.N(c)})")
    # A common factor (z - 1) or z from the residue sum is removed by exact polynomial gcd on
    # the numeric values' structure: check the trailing/leading structure numerically.
    num_desc, den_desc = _cancel_common_roots(num_desc, den_desc)
    while num_desc and sp.N(num_desc[0], 50) == 0:
        num_desc = num_desc[1:]
    if not num_desc:
        raise SymrepError("G: the discretised numerator is identically zero")
    delay = (len(den_desc) - 1) - (len(num_desc) - 1)
    lead = den_desc[0]
    return DiscretePlant(tuple(c / lead for c in num_desc), tuple(c / lead for c in den_desc),
                         delay, float(dt))


def _cancel_common_roots(num_desc, den_desc):
    """Divide out the factors z and (z - 1) common to both polynomials (they come from the
    (z - 1)/z of the ZOH and the z of each residue; no other cancellation is structural)."""
    for root in (sp.Integer(0), sp.Integer(1)):
        while len(num_desc) > 1 and len(den_desc) > 1:
            n_at = sp.N(sum(c * root**k for k, c in enumerate(reversed(num_desc))), 50)
            d_at = sp.N(sum(c * root**k for k, c in enumerate(reversed(den_desc))), 50)
            if n_at != 0 or d_at != 0:
                break
            num_desc, den_desc = _deflate(num_desc, root), _deflate(den_desc, root)
    return num_desc, den_desc


def _deflate(desc, root):
    """Synthetic division of a polynomial (descending coefficients) by (z - root), exact."""
    out, carry = [], sp.Integer(0)
    for c in desc[:-1]:
        carry = c + carry * root
        out.append(carry)
    return out


def continuous_plant(num, den):
    """``G(s)`` from coefficient lists in *descending* powers of s (control's convention)."""
    _degree_at_most(num, "num")
    _degree_at_most(den, "den")
    num = [exact_number(c, f"num[{i}]") for i, c in enumerate(num)]
    den = [exact_number(c, f"den[{i}]") for i, c in enumerate(den)]
    if not den or all(c == 0 for c in den):
        raise SymrepError("den: must have a non-zero coefficient")
    return sp.Poly(num, s).as_expr() / sp.Poly(den, s).as_expr()
