"""What ``symrep derive MODEL`` prints for a Seo & Lee model (kind ``nonlinear_class``)."""

from symrep.control.nonlinear_repetitive.law import control_law
from symrep.control.nonlinear_repetitive.plant import forward_map
from symrep.models import load_model
from symrep.control.nonlinear_repetitive.law import reference_input


def describe(model_ref, numeric=False):
    """``({name: expr}, {parameter: value})``: plant (1), reference, u_d (4), z (5) and (7).

    The model's expressions are already numbers (exact rationals), so ``numeric`` changes nothing.
    """
    model = load_model(model_ref)
    law = control_law(model)
    acceleration, _ = forward_map(model)
    quantities = {
        "g(x)": model.g, "f(x)": model.f, f"x^({model.n}) = (u - f)/g": acceleration,
        "x_d(t)": model.x_d, "u_d(t) (4)": reference_input(model),
        "z (5)": law.coordinates.z, "u_f (7)": law.u_f,
        "u_i, |z| < eps (7)": law.u_learn, "u_i, |z| >= eps (7)": law.u_robust,
    }
    parameters = {**model.constants, "period": model.period, "rate_hz": model.rate_hz,
                  **{f"kbar[{i}]": k for i, k in enumerate(model.kbar)}}
    return quantities, parameters
