"""The closed-loop effect of a controller's precision: the tracking errors of the same loop run with
the double controller and with the float one (the plant and the loop stay double), compared per
period. Used by the applications' single-precision comparisons (``single_precision`` modules)."""

import numpy as np


def tracking_difference(e_double, e_single, samples_per_period):
    """Per-period and final figures of two tracking-error records of the same loop.

    Parameters
    ----------
    e_double, e_single : array_like (K,) or (K, axes)
        Tracking error at the controller samples, with the double and the float controller.
    samples_per_period : int
        Samples of one repetition period (K a multiple of it).

    Returns
    -------
    dict
        Per axis (lists): ``max_abs_e_last_period`` of each run, ``rms_e_last_period`` of each run,
        ``max_abs_difference`` = max_k |e_single(k) - e_double(k)|,
        ``max_period_max_difference`` = max over periods of |max|e_single| - max|e_double||, and
        ``difference_over_last_max`` = max_abs_difference / max_abs_e_last_period (double), the
        float controller's effect against the error it leaves.
    """
    double = np.asarray(e_double, float).reshape(len(e_double), -1)
    single = np.asarray(e_single, float).reshape(len(e_single), -1)
    periods = double.shape[0] // samples_per_period
    if periods < 1 or single.shape != double.shape or periods * samples_per_period != double.shape[0]:
        raise ValueError("e_double and e_single: same shape, a whole number (>= 1) of periods")
    by_period = lambda e: np.abs(e).reshape(periods, samples_per_period, -1)  # noqa: E731
    last = slice((periods - 1) * samples_per_period, None)
    difference = np.max(np.abs(single - double), axis=0)
    last_max = {name: np.max(np.abs(e[last]), axis=0) for name, e in (("double", double), ("single", single))}
    figures = {
        "periods": periods,
        "max_abs_e_last_period": {k: v.tolist() for k, v in last_max.items()},
        "rms_e_last_period": {name: np.sqrt(np.mean(e[last] ** 2, axis=0)).tolist()
                              for name, e in (("double", double), ("single", single))},
        "max_abs_difference": difference.tolist(),
        "max_period_max_difference": np.max(np.abs(by_period(single).max(axis=1)
                                                   - by_period(double).max(axis=1)), axis=0).tolist(),
        "difference_over_last_max": (difference / last_max["double"]).tolist(),
    }
    return {k: ([float(f"{x:.3g}") for x in v] if isinstance(v, list) else
                {n: [float(f"{x:.3g}") for x in xs] for n, xs in v.items()} if isinstance(v, dict) else v)
            for k, v in figures.items()}
