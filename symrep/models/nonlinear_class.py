"""The plant class of Seo & Lee, ``g(x) x^(n) + f(x) = u`` (1), with its reference and the constants
of Theorem 1, parsed and validated from TOML.

State ``x = (x1, ..., xn) = (x, x', ..., x^(n-1))``; ``g`` and ``f`` are SymPy-parsable strings in
``x1..xn``, the reference ``x_d`` a string in ``t``. ``kbar = [k_{n-2}, ..., k_0]`` (5). The
constants are those of assumptions 1-4 and of the controller (7); their meaning is documented in
``docs/apps/nonlinear_repetitive.md``. The model states a ``region`` (a box in state space) over which the assumptions
are checked (:mod:`symrep.proofs.nonlinear_class_assumptions`).
"""

from dataclasses import dataclass

import sympy as sp

from symrep.errors import ModelError
from symrep.models import fields
from symrep.models.expression_field import parse_expression

# Theorem-1 constants: name -> (strictly positive?, meaning)
CONSTANTS = {
    "l_f": (True, "Lipschitz constant of f (2)"),
    "l_g": (True, "Lipschitz constant of g (2)"),
    "g_l": (True, "lower bound of g (3)"),
    "g_u": (True, "upper bound of g (3)"),
    "alpha": (False, "bound on |dg(x(t))/dt| (3) (the printed alpha_g bounds g-dot)"),
    "ubar_d": (True, "bound on |u_d| along x_d (4)"),
    "k_l": (True, "switching gain of u_f (7)"),
    "k_a": (True, "robust gain k_a of u_i, |z| >= eps (7)"),
    "k_s": (True, "robust gain k_s of u_i, |z| >= eps (7)"),
    "gamma": (True, "learning gain (7)"),
    "eps": (True, "mode switch threshold on |z| (7)"),
}
MAX_ORDER = 6
MAX_BUFFER = 100_000   # one-period delay buffer length limit (doubles) for the generated controller


@dataclass(frozen=True)
class NonlinearClassModel:
    """A plant ``g(x) x^(n) + f(x) = u`` (Seo & Lee (1)) with reference, gains and constants.

    Attributes
    ----------
    n : int
        Order of the plant.
    state : tuple of sympy.Symbol
        ``x1..xn`` (real).
    t : sympy.Symbol
        Time (real).
    g, f : sympy.Expr
        In ``state``.
    x_d : sympy.Expr
        Reference in ``t``, period ``period`` (assumption 3).
    kbar : tuple of float
        ``[k_{n-2}, ..., k_0]`` of (5).
    constants : dict
        Name -> value for every key of :data:`CONSTANTS`.
    region_lower, region_upper : tuple of float
        The state box over which assumptions 1-2 are claimed and checked.
    rate_hz : float
        Controller sample rate; ``period * rate_hz`` is the delay-buffer length.
    initial_state : tuple of float
        ``x(0)`` of the simulation.
    periods : int
        Simulated periods.
    k_switch : float
        Magnitude K of the classic ``-K sign(z)`` switching controller used for comparison.
    """

    kind = "nonlinear_class"  # class attribute: the [model] kind this parser reads
    name: str
    description: str
    source: str
    n: int
    state: tuple
    t: sp.Symbol
    g: sp.Expr
    f: sp.Expr
    g_text: str
    f_text: str
    x_d: sp.Expr
    x_d_text: str
    period: float
    kbar: tuple
    constants: dict
    region_lower: tuple
    region_upper: tuple
    rate_hz: float
    initial_state: tuple
    periods: int
    k_switch: float
    path: str

    @property
    def buffer_length(self):
        """Samples per period ``N = T * rate`` (the one-period delay of the learning input)."""
        return int(round(self.period * self.rate_hz))

    @property
    def dt(self):
        """Controller sample time (s)."""
        return 1.0 / self.rate_hz

    def reference_derivatives(self, order=None):
        """``[x_d, x_d', ..., x_d^(order)]`` as SymPy expressions in ``t`` (default order n)."""
        order = self.n if order is None else order
        return [sp.diff(self.x_d, self.t, k) for k in range(order + 1)]


def state_symbols(n):
    """``x1..xn`` as real symbols."""
    return tuple(sp.Symbol(f"x{i}", real=True) for i in range(1, n + 1))


# table -> keys it may hold (refused otherwise, with a suggestion from VOCABULARY)
KEYS = {
    "": ("model", "plant", "reference", "controller", "constants", "simulation"),
    "model": ("name", "kind", "description", "source"),
    "plant": ("n", "g", "f", "region"),
    "plant.region": ("lower", "upper"),
    "reference": ("x_d", "period"),
    "controller": ("kbar", "rate_hz"),
    "constants": tuple(CONSTANTS),
    "simulation": ("initial_state", "periods", "k_switch"),
}
VOCABULARY = tuple(k for keys in KEYS.values() for k in keys)


def _integer(value, path, minimum, maximum, source=None):
    rule = f"must be an integer in [{minimum}, {maximum}]"
    if isinstance(value, bool) or not isinstance(value, int) or not minimum <= value <= maximum:
        raise ModelError(path, rule, value if not isinstance(value, int) or abs(value) < 10**12
                         else "an integer of %d digits" % len(str(abs(value))), source)
    return value


def _constants(problems, table):
    if table is None:
        return None
    values = {}
    for name, (positive, meaning) in CONSTANTS.items():
        values[name] = problems.get(table, name, f"constants.{name}", fields.number,
                                    minimum=0.0, strict=positive)
    if values["g_u"] is not None and values["g_l"] is not None and values["g_u"] < values["g_l"]:
        problems.add(ModelError("constants.g_u", f"must be >= constants.g_l = {values['g_l']:g}",
                                values["g_u"], problems.source))
    return values


def _region(problems, table, n):
    if table is None or n is None:
        return None, None
    lower = problems.get(table, "lower", "plant.region.lower", fields.vector, n)
    upper = problems.get(table, "upper", "plant.region.upper", fields.vector, n)
    if lower is None or upper is None:
        return None, None
    for i, (lo, hi) in enumerate(zip(lower, upper)):
        if not lo < hi:
            problems.add(ModelError(f"plant.region.upper[{i}]", f"must be > plant.region.lower[{i}] = {lo:g}",
                                    hi, problems.source))
    return lower, upper


def _timing(problems, controller, period):
    rate = problems.get(controller, "rate_hz", "controller.rate_hz", fields.number, minimum=0.0, strict=True)
    if rate is None or period is None:
        return None
    samples = period * rate
    if abs(samples - round(samples)) > 1e-9 * max(1.0, samples) or not 1 <= round(samples) <= MAX_BUFFER:
        problems.add(ModelError("controller.rate_hz", "must make reference.period * rate_hz an integer "
                                f"number of samples in [1, {MAX_BUFFER}] (the delay-buffer length)",
                                rate, problems.source))
        return None
    return rate


def _nonvanishing_g(g, state, lower, upper, source):
    """Refuse a degenerate plant: g identically zero, or zero at the centre of the region.

    ``g(x) x^(n) = u - f(x)`` (1) needs ``g != 0`` (assumption 2: ``g >= g_l > 0`` on the region);
    a g that vanishes makes ``x^(n)`` infinite (zoo) and every identity about (1) vacuous. The
    value at the centre is computed exactly (rational point): nonzero there proves g is not
    identically zero; zero there already breaks assumption 2.
    """
    rule = ("must not vanish: g(x) x^(n) + f(x) = u (1) needs g >= g_l > 0 on plant.region "
            "(assumption 2)")
    if g.is_zero:
        raise ModelError("plant.g", rule + "; g is identically 0", sp.sstr(g), source)
    if lower is None or upper is None:   # the region's own problem is reported already
        return g
    centre = {s: (sp.Rational(lo) + sp.Rational(hi)) / 2 for s, lo, hi in zip(state, lower, upper)}
    value = g.xreplace(centre)
    zero = value.is_zero
    if zero is None:   # undecided by SymPy's assumptions: 30 significant digits decide
        zero = abs(sp.N(value, 30)) < sp.Float("1e-25", 30)
    if zero:
        shown = ", ".join(f"{s} = {v}" for s, v in centre.items())
        what = "g is identically 0" if sp.simplify(g) == 0 else f"g = 0 at the region centre ({shown})"
        raise ModelError("plant.g", f"{rule}; {what}", sp.sstr(g), source)
    return g


def _expression(value, path, variables, source=None):
    """:func:`parse_expression` in the argument order of :meth:`fields.Problems.get`."""
    return parse_expression(value, variables, path, source)


def parse_nonlinear_class(document, source):
    """Build a :class:`NonlinearClassModel` from a parsed TOML document, validating every field.

    Raises
    ------
    ModelError
        Carrying every problem found (``errors``), up to :data:`symrep.models.fields.LIMIT`.
    """
    problems = fields.Problems(source)
    get = problems.get
    problems.keys(document, KEYS[""], "", VOCABULARY)
    tables = {key: problems.table(document, key, key, KEYS[key], VOCABULARY)
              for key in ("model", "plant", "reference", "controller", "constants", "simulation")}
    plant, reference, controller, simulation = (tables[k] for k in ("plant", "reference", "controller",
                                                                    "simulation"))
    n = get(plant, "n", "plant.n", _integer, 2, MAX_ORDER)
    state = state_symbols(n) if n is not None else ()
    variables = {str(s): s for s in state}
    t = sp.Symbol("t", real=True)
    g = get(plant, "g", "plant.g", _expression, variables) if n is not None else None
    f = get(plant, "f", "plant.f", _expression, variables) if n is not None else None
    x_d = get(reference, "x_d", "reference.x_d", _expression, {"t": t})
    period = get(reference, "period", "reference.period", fields.number, minimum=0.0, strict=True)
    kbar = get(controller, "kbar", "controller.kbar", fields.vector, n - 1) if n is not None else None
    region = problems.table(plant, "region", "plant.region", KEYS["plant.region"], VOCABULARY)
    lower, upper = _region(problems, region, n)
    if g is not None:
        g = problems.attempt(_nonvanishing_g, g, state, lower, upper, source)
    initial = get(simulation, "initial_state", "simulation.initial_state", fields.vector, n) if n else None
    periods = get(simulation, "periods", "simulation.periods", _integer, 2, 1000)
    k_switch = get(simulation, "k_switch", "simulation.k_switch", fields.number, minimum=0.0, strict=True)
    constants = _constants(problems, tables["constants"])
    rate = _timing(problems, controller, period)
    model = tables["model"]
    name = get(model, "name", "model.name", fields.identifier)
    description = get(model, "description", "model.description", fields.text)
    origin = get(model, "source", "model.source", fields.text)
    problems.raise_if_any()
    return NonlinearClassModel(
        name=name, description=description, source=origin,
        n=n, state=state, t=t, g=g, f=f, g_text=plant["g"], f_text=plant["f"], x_d=x_d,
        x_d_text=reference["x_d"], period=period, kbar=kbar, constants=constants,
        region_lower=lower, region_upper=upper, rate_hz=rate,
        initial_state=initial, periods=periods, k_switch=k_switch, path=str(source),
    )
