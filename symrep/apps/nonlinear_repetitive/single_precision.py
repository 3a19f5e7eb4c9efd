"""The closed-loop effect of the float repetitive controller (7) on the pendulum reproduction: the
Python closed loop (RK4 on the double plant (1), symrep.simulation.nonlinear_class_loop) driven once
by the generated double controller and once by the float one (a tree emitted with
``symrep emit pendulum --precision single``); the state and reference are rounded to float on the
way into the float controller, its input u comes back as a float.
"""

from symrep.models import load_model
from symrep.runtime.native import GENERATED
from symrep.runtime.nonlinear_repetitive import NativeNonlinearRepetitive
from symrep.simulation.nonlinear_class_loop import run_closed_loop
from symrep.simulation.precision_effect import tracking_difference

MODEL = "pendulum"


def closed_loop_effect(single_dir, periods=None, generated_dir=GENERATED, model_ref=MODEL):
    """:func:`~symrep.simulation.precision_effect.tracking_difference` of the model's loop (its
    ``periods`` by default) with the double controller of ``generated_dir`` and the float one of
    ``single_dir``, plus the largest difference of the control input."""
    model = load_model(model_ref)
    runs = {name: run_closed_loop(model, NativeNonlinearRepetitive(model.name, tree), periods)
            for name, tree in (("double", generated_dir), ("single", single_dir))}
    figures = tracking_difference(runs["double"].e, runs["single"].e, model.buffer_length)
    du = abs(runs["single"].u - runs["double"].u).max()
    return {"case": f"{model.name}, {figures['periods']} periods of {model.period:g} s at {model.rate_hz:g} Hz",
            **figures, "max_abs_u_difference": float(f"{du:.3g}"),
            "max_abs_u": float(f"{abs(runs['double'].u).max():.3g}")}
