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


def _integer(value, path, minimum, maximum, source):
    rule = f"must be an integer in [{minimum}, {maximum}]"
    if isinstance(value, bool) or not isinstance(value, int) or not minimum <= value <= maximum:
        raise ModelError(path, rule, value, source)
    return value


def _table(document, key, source):
    table = fields.require(document, key, key, source)
    if not isinstance(table, dict):
        raise ModelError(key, "must be a table", table, source)
    return table


def _constants(table, source):
    values = {}
    for name, (positive, meaning) in CONSTANTS.items():
        path = f"constants.{name}"
        values[name] = fields.number(fields.require(table, name, path, source), path,
                                     minimum=0.0, strict=positive, source=source)
    unknown = sorted(set(table) - set(CONSTANTS))
    if unknown:
        raise ModelError("constants", f"unknown keys {unknown}; allowed {sorted(CONSTANTS)}",
                         None, source)
    if values["g_u"] < values["g_l"]:
        raise ModelError("constants.g_u", f"must be >= constants.g_l = {values['g_l']:g}",
                         values["g_u"], source)
    return values


def _region(table, n, source):
    lower = fields.vector(fields.require(table, "lower", "plant.region.lower", source),
                          "plant.region.lower", n, source)
    upper = fields.vector(fields.require(table, "upper", "plant.region.upper", source),
                          "plant.region.upper", n, source)
    for i, (lo, hi) in enumerate(zip(lower, upper)):
        if not lo < hi:
            raise ModelError(f"plant.region.upper[{i}]", f"must be > plant.region.lower[{i}] = {lo:g}",
                             hi, source)
    return lower, upper


def _timing(controller, period, source):
    rate = fields.number(fields.require(controller, "rate_hz", "controller.rate_hz", source),
                         "controller.rate_hz", minimum=0.0, strict=True, source=source)
    samples = period * rate
    if abs(samples - round(samples)) > 1e-9 * max(1.0, samples) or not 1 <= round(samples) <= MAX_BUFFER:
        raise ModelError("controller.rate_hz", "must make reference.period * rate_hz an integer "
                         f"number of samples in [1, {MAX_BUFFER}] (the delay-buffer length)",
                         rate, source)
    return rate


def parse_nonlinear_class(document, source):
    """Build a :class:`NonlinearClassModel` from a parsed TOML document, validating every field."""
    model = _table(document, "model", source)
    plant = _table(document, "plant", source)
    reference = _table(document, "reference", source)
    controller = _table(document, "controller", source)
    simulation = _table(document, "simulation", source)
    n = _integer(fields.require(plant, "n", "plant.n", source), "plant.n", 2, MAX_ORDER, source)
    state = state_symbols(n)
    variables = {str(s): s for s in state}
    t = sp.Symbol("t", real=True)
    g_text, f_text = (fields.require(plant, k, f"plant.{k}", source) for k in ("g", "f"))
    g = parse_expression(g_text, variables, "plant.g", source)
    f = parse_expression(f_text, variables, "plant.f", source)
    x_d_text = fields.require(reference, "x_d", "reference.x_d", source)
    x_d = parse_expression(x_d_text, {"t": t}, "reference.x_d", source)
    period = fields.number(fields.require(reference, "period", "reference.period", source),
                           "reference.period", minimum=0.0, strict=True, source=source)
    kbar = fields.vector(fields.require(controller, "kbar", "controller.kbar", source),
                         "controller.kbar", n - 1, source)
    lower, upper = _region(fields.require(plant, "region", "plant.region", source), n, source)
    initial = fields.vector(fields.require(simulation, "initial_state", "simulation.initial_state", source),
                            "simulation.initial_state", n, source)
    periods = _integer(fields.require(simulation, "periods", "simulation.periods", source),
                       "simulation.periods", 2, 1000, source)
    k_switch = fields.number(fields.require(simulation, "k_switch", "simulation.k_switch", source),
                             "simulation.k_switch", minimum=0.0, strict=True, source=source)
    return NonlinearClassModel(
        name=fields.text(fields.require(model, "name", "model.name", source), "model.name", source),
        description=fields.text(fields.require(model, "description", "model.description", source),
                                "model.description", source),
        source=fields.text(fields.require(model, "source", "model.source", source), "model.source", source),
        n=n, state=state, t=t, g=g, f=f, g_text=g_text, f_text=f_text, x_d=x_d, x_d_text=x_d_text,
        period=period, kbar=kbar, constants=_constants(_table(document, "constants", source), source),
        region_lower=lower, region_upper=upper, rate_hz=_timing(controller, period, source),
        initial_state=initial, periods=periods, k_switch=k_switch, path=str(source),
    )

