"""The closed-loop effect of the float fuzzy repetitive controller on the Section IV reproduction:
the generated double loop (RK4 on the double SCARA plant, the double computed torque (11), (15) and
reference (21)) driven through its controller callback once by the double controller and once by
the float one (a tree emitted with ``--unit fuzzy_repetitive --precision single``): G_f with 10 %
error (27) with fixed k_r, and with the fuzzy tuner (the target tests' closed loop,
symrep.runtime.target_test_data).
What runs at the sample rate on a controller board is the repetitive controller with its tuner;
the computed torque is evaluated inside the RK4 stages here (a continuous-time law), so it stays
on the plant's side of the comparison.
"""

from symrep.apps.fuzzy_repetitive.design import PERIOD
from symrep.apps.fuzzy_repetitive.native import NativeFuzzyRepetitive, builtin_config
from symrep.apps.fuzzy_repetitive.reproduction import run_with_controllers
from symrep.errors import SymrepError
from symrep.runtime.native import GENERATED
from symrep.simulation.precision_effect import tracking_difference

CASES = ("perturbed_fixed", "perturbed_fuzzy")
PERIODS, SUBSTEPS = 25, 640   # the reproduction's: 25 periods of 4 s, h = 62.5 us


class _Axis:
    """``step(e) -> u_r`` and ``kr`` over a generated controller (any precision)."""

    def __init__(self, case, generated_dir):
        self.native = NativeFuzzyRepetitive(builtin_config(case, generated_dir), generated_dir)

    def step(self, e):
        u, status = self.native.step(e)
        if status != "SYMREP_OK":
            raise SymrepError(f"fuzzy_repetitive_step: {status}")
        return u

    @property
    def kr(self):
        return self.native.gain


def closed_loop_effect(single_dir, case, periods=PERIODS, substeps=SUBSTEPS, generated_dir=GENERATED):
    """:func:`~symrep.simulation.precision_effect.tracking_difference` of the loop of ``case`` (one
    of CASES) with the double controller of ``generated_dir`` and with the float one of
    ``single_dir``, per axis, plus the final k_r of both."""
    runs = {name: run_with_controllers([_Axis(case, tree) for _ in range(2)], periods, substeps, generated_dir,
                                       f"the {name} controller ({case})")
            for name, tree in (("double", generated_dir), ("single", single_dir))}
    figures = tracking_difference(runs["double"]["e"], runs["single"]["e"], PERIOD)
    figures["final_gain"] = {name: [float(f"{g:.6g}") for g in run["gain"][-1]] for name, run in runs.items()}
    return {"case": f"fuzzy_repetitive {case}, {periods} periods, RK4 h = 40 ms / {substeps}", **figures}
