"""Kim, Kim & Ahn reproduction (Section IV): SCARA + computed torque + repetitive control, four cases.

{fixed k_r = 0.3, fuzzy from 0.3} x {G_f exact (26), G_f with 10 % error (27)}. The loop runs as
generated C (``fuzzy_repetitive_simulation_run``: RK4 on the generated forward dynamics, computed torque, reference)
with the generated controller; for the software-in-the-loop check the same C loop is driven by the
pure-Python controller through a callback, and a plain NumPy loop is the speed baseline.
"""

import ctypes
import time
from functools import lru_cache
from pathlib import Path

import numpy as np

from symrep.simulation.params import Param, parse_params
from symrep.simulation.progress import no_progress
from symrep.simulation.reach import reach_text
from symrep.runtime.native import GENERATED, NativeFunction, manifest
from symrep.control.repetitive_controller import DiscreteRepetitiveController
from symrep.apps.fuzzy_repetitive.design import PERIOD, SAMPLE_TIME, controller_designs
from symrep.errors import SymrepError
from symrep.apps.fuzzy_repetitive.native import (CONTROLLER, builtin_config, check, library, pointer,
                                              structures)

CASES = (("exact", "fixed"), ("exact", "fuzzy"), ("perturbed", "fixed"), ("perturbed", "fuzzy"))
THRESHOLDS = (0.002, 0.01)          # rad, axis 1 and axis 2 (Section IV.1)
MU_HAT_SCALE = 1.1                  # 10 % inertia error (Section IV)
PAPER = {  # Section IV, SPEC.md table: convergence time per axis (s), final k_r per axis
    ("exact", "fixed"): {"convergence_time_s": [14, 18], "final_gain": [0.3, 0.3]},
    ("exact", "fuzzy"): {"convergence_time_s": [9, 9], "final_gain": [0.504, 0.505]},
    ("perturbed", "fixed"): {"convergence_time_s": [18, 26], "final_gain": [0.3, 0.3]},
    ("perturbed", "fuzzy"): {"convergence_time_s": [9, 11], "final_gain": [0.605, 0.607]},
}
# RK4 steps per 40 ms sample: Coulomb friction's sign(v) makes fixed-step RK4 first order near
# velocity reversals; 640 (h = 62.5 us) is where halving the step changes the per-period error
# envelope by < 1 % (measured by the step-halving check of every run).
NUMPY_PERIODS = 2   # the NumPy baseline runs the first periods of each case; its time is scaled
PARAMS = (
    Param("periods", "int", 25, 3, 200, doc="repetition periods of 4 s per case"),
    Param("substeps", "int", 640, 1, 1000, doc="RK4 steps per 40 ms sample"),
    Param("gf_perturbed", "choice", "printed", choices=("printed", "consistent"),
          doc="(27) as printed (b0 = 0.6118) or corrected (0.6188)"),
    Param("sil", "int", 1, 0, 1, doc="also drive the C loop with the Python controller"),
    Param("numpy_baseline", "int", 0, 0, 1, doc="time the NumPy loop (speed baseline)"),
    Param("halving_check", "int", 1, 0, 1, doc="rerun one case at half the step"),
    Param("friction_free", "int", 1, 0, 1,
          doc="also run the four cases on the friction-free SCARA (models/scara_friction_free.toml)"),
    Param("friction_free_substeps", "int", 160, 1, 1000,
          doc="RK4 steps per 40 ms sample on the friction-free plant (smooth: no sign(v))"),
)
DEFAULTS = {p.key: p.default for p in PARAMS}


def initial_state():
    """theta(0) = theta_d(0) = 0, theta'(0) = 0."""
    return np.zeros(2), np.zeros(2)


@lru_cache(maxsize=None)
def mu_hat(generated_dir=GENERATED):
    """1.1 M(theta(0)) from the generated mass matrix of the tree's plant (row-major 2 x 2)."""
    plant = manifest(generated_dir)["units"]["fuzzy_repetitive"]["simulation"]["plant"]
    name = plant.removesuffix("_forward_dynamics") + "_mass_matrix"
    (M,), status = NativeFunction(name, generated_dir)(initial_state()[0])
    if status != "SYMREP_OK":
        raise SymrepError(f"{name}: {status}")
    return MU_HAT_SCALE * M.reshape(-1)


def sim_config(samples, substeps, generated_dir=GENERATED):
    """The ``fuzzy_repetitive_simulation_config`` of a run."""
    SimConfig = structures(generated_dir)[3]
    q0, v0 = initial_state()
    cfg = SimConfig(dt=SAMPLE_TIME, substeps=substeps, samples=samples)
    cfg.mu_hat[:] = mu_hat(generated_dir).tolist()
    cfg.q0[:], cfg.v0[:] = q0.tolist(), v0.tolist()
    return cfg


def _outputs(samples, substeps):
    return (np.full(2 * samples, np.nan), np.full(2 * samples, np.nan),
            np.full(2 * samples * substeps, np.nan))


def run_native(gf, tuning, periods, substeps, generated_dir=GENERATED, gf_perturbed="printed"):
    """One case with the generated controller in the generated loop (``gf_perturbed`` picks the
    printed (27) or its corrected b0 for ``gf = "perturbed"``).

    Returns ``dict(e, ur, gain, e_fine, seconds)``; per-sample arrays are (samples, 2).
    """
    lib = library(generated_dir)
    Context = structures(generated_dir)[2]
    samples = periods * PERIOD
    e, ur, e_fine = _outputs(samples, substeps)
    gains = np.full(2 * samples, np.nan)
    context = Context()
    name = "consistent" if (gf, gf_perturbed) == ("perturbed", "consistent") else gf
    config = builtin_config(f"{name}_{tuning}", generated_dir)
    for axis in range(2):
        check(lib.fuzzy_repetitive_init(ctypes.byref(context.axis[axis]), ctypes.byref(config)), "init")
    context.gain_log = pointer(gains)
    cfg = sim_config(samples, substeps, generated_dir)
    start = time.perf_counter()
    adapter = lib.fuzzy_repetitive_simulation_rc_controller
    status = lib.fuzzy_repetitive_simulation_run(ctypes.byref(cfg), ctypes.cast(adapter,
                                                                ctypes.c_void_p),
                                 ctypes.byref(context), pointer(e), pointer(ur), pointer(e_fine))
    seconds = time.perf_counter() - start
    check(status, f"sim_run ({gf}, {tuning})")
    return _result(e, ur, gains, e_fine, seconds, substeps)


def python_controllers(gf, tuning, gf_perturbed="printed"):
    """Two pure-Python controllers (one per axis) for a case."""
    design, tuner = controller_designs(gf_perturbed)[(gf, tuning)]
    return [DiscreteRepetitiveController(design, tuner) for _ in range(2)]


def run_python_controller(gf, tuning, periods, substeps, generated_dir=GENERATED,
                          gf_perturbed="printed"):
    """The same generated loop driven by the pure-Python controller (software-in-the-loop check)."""
    return run_with_controllers(python_controllers(gf, tuning, gf_perturbed), periods, substeps,
                                generated_dir, f"the Python controller ({gf}, {tuning})")


def run_with_controllers(controllers, periods, substeps, generated_dir=GENERATED, what="a callback"):
    """The generated loop of ``generated_dir`` driven through its callback by ``controllers`` (one
    per axis, each with ``step(e) -> u_r`` and ``kr``): the Python controller, or the generated one
    of another tree (a float build, :mod:`symrep.apps.fuzzy_repetitive.single_precision`)."""
    lib = library(generated_dir)
    samples = periods * PERIOD
    e, ur, e_fine = _outputs(samples, substeps)
    gains, counts, failure = np.full(2 * samples, np.nan), [0, 0], []

    def step(_context, axis, error, out):
        try:
            out[0] = controllers[axis].step(error)
        except Exception as exc:   # reported below; C gets a status, not a Python exception
            failure.append(exc)
            return 1
        gains[2 * counts[axis] + axis] = controllers[axis].kr
        counts[axis] += 1
        return 0

    callback = CONTROLLER(step)
    cfg = sim_config(samples, substeps, generated_dir)
    start = time.perf_counter()
    status = lib.fuzzy_repetitive_simulation_run(ctypes.byref(cfg), ctypes.cast(callback, ctypes.c_void_p), None,
                                 pointer(e), pointer(ur), pointer(e_fine))
    seconds = time.perf_counter() - start
    if failure:
        raise failure[0]
    check(status, f"sim_run with {what}")
    return _result(e, ur, gains, e_fine, seconds, substeps)


def _result(e, ur, gains, e_fine, seconds, substeps):
    return {"e": e.reshape(-1, 2), "ur": ur.reshape(-1, 2), "gain": gains.reshape(-1, 2),
            "e_fine": e_fine.reshape(-1, 2), "h": SAMPLE_TIME / substeps, "seconds": seconds}


def convergence_times(e, h, thresholds=THRESHOLDS, first=1):
    """Per axis, the last instant at which |e| exceeds its threshold (0 if it never does);
    row i of ``e`` is at t = (i + first) h (first = 1 for the RK4 log, 0 for the samples)."""
    times = []
    for axis, limit in enumerate(thresholds):
        above = np.nonzero(np.abs(e[:, axis]) > limit)[0]
        times.append(float((above[-1] + first) * h) if above.size else 0.0)
    return times


def reached(e, rows_per_period, thresholds=THRESHOLDS):
    """Per axis, True when |e| stays within its threshold over the whole last period of the run:
    otherwise the run ended before the error settled, and its last exceedance is no convergence
    time ("not reached within N periods")."""
    last = np.abs(e[-rows_per_period:])
    return [bool(np.all(last[:, axis] <= limit)) for axis, limit in enumerate(thresholds)]


def reached_times(e, h, rows_per_period, first=1):
    """``(times, reached)``: :func:`convergence_times`, None on an axis not :func:`reached`."""
    ok = reached(e, rows_per_period)
    return [t if r else None for t, r in zip(convergence_times(e, h, first=first), ok)], ok


def envelope(e_fine, substeps):
    """max |e| per period and axis, shape (periods, 2)."""
    per_period = PERIOD * substeps
    periods = e_fine.shape[0] // per_period
    return np.abs(e_fine[:periods * per_period]).reshape(periods, per_period, 2).max(axis=1)


def final_gains(result):
    """k_r in use at the end of the run, per axis."""
    return [float(g) for g in result["gain"][-1]]


def case_summary(gf, tuning, result):
    """The JSON record of one case, with the paper's numbers beside ours.

    ``convergence_time_s`` is None on an axis whose error has not settled by the last period
    (``reached`` false there).
    """
    substeps = round(SAMPLE_TIME / result["h"])
    times, ok = reached_times(result["e_fine"], result["h"], PERIOD * substeps)
    sampled, _ = reached_times(result["e"], SAMPLE_TIME, PERIOD, first=0)
    return {"gf": gf, "tuning": tuning,
            "convergence_time_s": times, "reached": ok,
            "periods": result["e"].shape[0] // PERIOD,
            "final_gain": final_gains(result),
            # the same criterion on the 40 ms samples the controller sees (no inter-sample peaks)
            "convergence_time_sampled_s": sampled,
            "first_period_max_abs_e": [float(x) for x in envelope(result["e_fine"], round(
                SAMPLE_TIME / result["h"]))[0]],
            "paper": PAPER[(gf, tuning)], "wall_time_s": result["seconds"]}


def _params(params):
    return parse_params(PARAMS, params or {}, "simulate fuzzy-repetitive")


def simulate(out_dir=None, params=None, generated_dir=GENERATED, progress=no_progress):
    """``symrep simulate fuzzy-repetitive``: the four cases, SIL match, step-halving check, plots."""
    from symrep.apps.fuzzy_repetitive.numpy_loop import run_numpy
    from symrep.apps.fuzzy_repetitive.plots import write_plots

    p = _params(params)
    periods, substeps, variant = p["periods"], p["substeps"], p["gf_perturbed"]
    steps = (len(CASES) * (1 + p["sil"] + p["numpy_baseline"]) + p["halving_check"]
             + p["friction_free"] * (len(CASES) + 1 + p["halving_check"]))
    results, cases, sil, numpy_seconds = {}, [], [], 0.0
    with progress("fuzzy repetitive cases", steps) as advance:
        start = time.perf_counter()
        for gf, tuning in CASES:
            results[(gf, tuning)] = run_native(gf, tuning, periods, substeps, generated_dir, variant)
            advance(f"C {gf}/{tuning}")
        c_wall = time.perf_counter() - start
        for gf, tuning in CASES:
            cases.append(case_summary(gf, tuning, results[(gf, tuning)]))
        if p["sil"]:
            for gf, tuning in CASES:
                py = run_python_controller(gf, tuning, periods, substeps, generated_dir, variant)
                c = results[(gf, tuning)]
                sil.append({"gf": gf, "tuning": tuning, **{
                    key: float(np.max(np.abs(py[key] - c[key]))) for key in ("e", "ur", "gain", "e_fine")}})
                advance(f"SIL {gf}/{tuning}")
        if p["numpy_baseline"]:
            # The plain loop runs the first NUMPY_PERIODS periods of each case (the same simulation,
            # truncated); its time is scaled linearly to the full length (per-step cost is constant).
            numpy_periods = min(NUMPY_PERIODS, periods)
            start = time.perf_counter()
            for case, (gf, tuning) in zip(cases, CASES):
                ref = run_numpy(gf, tuning, numpy_periods, substeps, generated_dir, variant)
                rows = ref["e_fine"].shape[0]
                case["numpy_max_abs_e_difference"] = float(np.max(np.abs(
                    ref["e_fine"] - results[(gf, tuning)]["e_fine"][:rows])))
                advance(f"NumPy {gf}/{tuning}")
            numpy_seconds = (time.perf_counter() - start) * periods / numpy_periods
        halving = None
        if p["halving_check"]:
            halving = step_halving(results, periods, substeps, generated_dir, variant)
            advance("step halving")
        friction_free = (run_friction_free(periods, p["friction_free_substeps"], variant, p["halving_check"],
                                           out_dir, advance) if p["friction_free"] else None)
    document = {
        "cases": cases,
        "settings": {"periods": periods, "substeps": substeps, "dt": SAMPLE_TIME, "gf_perturbed": variant,
                     "integrator": "RK4", "mu_hat_scale": MU_HAT_SCALE, "thresholds_rad": THRESHOLDS},
        "wall_time_s": {"four_cases_generated_c": c_wall,
                        **({"four_cases_numpy_scaled": numpy_seconds,
                            "numpy_periods_measured": min(NUMPY_PERIODS, periods),
                            "speedup_over_numpy": numpy_seconds / c_wall} if p["numpy_baseline"] else {})},
        "sil_max_abs_difference": sil,
        "step_halving": halving,
        "expected_shape": expected_shape(cases),
        "friction_free": friction_free,
    }
    if out_dir is not None:
        document["plots"] = [str(path) for path in write_plots(Path(out_dir), results, cases)]
    document["tables"] = _tables(document)
    return document


def step_halving(results, periods, substeps, generated_dir, gf_perturbed):
    """The perturbed/fixed case rerun at half the RK4 step: the largest relative change of its
    per-period error envelope (the integration-error check of every run)."""
    fine = run_native("perturbed", "fixed", periods, 2 * substeps, generated_dir, gf_perturbed)
    coarse = envelope(results[("perturbed", "fixed")]["e_fine"], substeps)
    halved = envelope(fine["e_fine"], 2 * substeps)
    return {"case": "perturbed/fixed", "substeps": [substeps, 2 * substeps],
            "max_relative_envelope_change": float(np.max(np.abs(halved - coarse) / halved))}


def run_friction_free(periods, substeps, gf_perturbed, halving_check, out_dir, advance):
    """The four cases on the friction-free SCARA: its loop emitted and built into
    ``out_dir/friction-free-plant`` (a temporary folder without ``out_dir``), run like the main ones."""
    import tempfile

    from symrep.apps.fuzzy_repetitive.plant_variants import FRICTION_FREE, plant_tree

    with tempfile.TemporaryDirectory() as scratch:
        parent = Path(out_dir) if out_dir is not None else Path(scratch)
        parent.mkdir(parents=True, exist_ok=True)
        folder = plant_tree(FRICTION_FREE, parent / "friction-free-plant")
        advance("friction-free plant emitted and built")
        results, cases = {}, []
        for gf, tuning in CASES:
            results[(gf, tuning)] = run_native(gf, tuning, periods, substeps, folder, gf_perturbed)
            cases.append(case_summary(gf, tuning, results[(gf, tuning)]))
            advance(f"friction-free C {gf}/{tuning}")
        halving = None
        if halving_check:
            halving = step_halving(results, periods, substeps, folder, gf_perturbed)
            advance("friction-free step halving")
        decay = envelope(results[("exact", "fixed")]["e_fine"], substeps)
        # period-to-period ratios from the second period on (the repetitive update acts from
        # there), at most six of them; equal-length slices also for runs shorter than 8 periods
        later = decay[2:8]
        ratio = later / decay[1:1 + len(later)]
    return {"model": FRICTION_FREE.relative_to(FRICTION_FREE.parents[4]).as_posix(), "substeps": substeps,
            "cases": cases, "step_halving": halving, "expected_shape": expected_shape(cases),
            # Theorem 2's linear analysis: the exact fixed-gain envelope shrinks by (1 - k_r) a period
            "exact_fixed_envelope_ratio": [float(x) for x in np.median(ratio, axis=0)]}


def expected_shape(cases):
    """The paper's qualitative claims, evaluated on our numbers (reported, not asserted); a claim
    on convergence times is None (not decided) when a case it compares did not converge."""
    by = {(c["gf"], c["tuning"]): c for c in cases}
    t = lambda gf, tuning: by[(gf, tuning)]["convergence_time_s"]   # noqa: E731

    def no_later(first, second):
        if None in first or None in second:
            return None
        return all(a <= b for a, b in zip(first, second))

    return {
        "fuzzy_no_slower_exact": no_later(t("exact", "fuzzy"), t("exact", "fixed")),
        "fuzzy_no_slower_perturbed": no_later(t("perturbed", "fuzzy"), t("perturbed", "fixed")),
        "fuzzy_gain_larger_under_model_error": all(
            a > b for a, b in zip(by[("perturbed", "fuzzy")]["final_gain"],
                                  by[("exact", "fuzzy")]["final_gain"])),
        "model_error_slows_fixed": no_later(t("exact", "fixed"), t("perturbed", "fixed")),
    }


def _shape_text(value):
    return "not decided (a case did not converge)" if value is None else str(value)


def _tables(document):
    rows = []
    for c in document["cases"]:
        ours, paper = c["convergence_time_s"], c["paper"]["convergence_time_s"]
        rows.append([f"{c['gf']}/{c['tuning']}", " / ".join(reach_text(t, c["periods"]) for t in ours),
                     f"{paper[0]} / {paper[1]}",
                     f"{c['final_gain'][0]:.3f} / {c['final_gain'][1]:.3f}",
                     f"{c['paper']['final_gain'][0]} / {c['paper']['final_gain'][1]}"])
    columns = ["case", "ours t1 / t2 (s)", "paper (s)", "ours k_r", "paper k_r"]
    if document.get("friction_free"):
        columns.insert(0, "plant")
        rows = [["Pelican friction", *row] for row in rows]
        for c in document["friction_free"]["cases"]:
            ours, paper = c["convergence_time_s"], c["paper"]["convergence_time_s"]
            rows.append(["friction-free", f"{c['gf']}/{c['tuning']}",
                         " / ".join(reach_text(t, c["periods"]) for t in ours),
                         f"{paper[0]} / {paper[1]}", f"{c['final_gain'][0]:.3f} / {c['final_gain'][1]:.3f}",
                         f"{c['paper']['final_gain'][0]} / {c['paper']['final_gain'][1]}"])
    tables = [{"title": "Kim, Kim & Ahn: convergence (last |e| > 0.002 / 0.01 rad) and final k_r",
               "columns": columns, "rows": rows}]
    extra = [["four cases, generated C (s)", f"{document['wall_time_s']['four_cases_generated_c']:.3f}"]]
    if "speedup_over_numpy" in document["wall_time_s"]:
        extra.append(["four cases, NumPy loop (s, scaled from "
                      f"{document['wall_time_s']['numpy_periods_measured']} periods)",
                      f"{document['wall_time_s']['four_cases_numpy_scaled']:.1f}"])
        extra.append(["speed-up", f"{document['wall_time_s']['speedup_over_numpy']:.0f}x"])
    if document["sil_max_abs_difference"]:
        worst = max(max(r["e"], r["ur"], r["gain"]) for r in document["sil_max_abs_difference"])
        extra.append(["SIL: max |C - Python| (e, u_r, k_r)", f"{worst:.3g}"])
    if document["step_halving"]:
        extra.append(["envelope change on halving the step",
                      f"{100 * document['step_halving']['max_relative_envelope_change']:.3f} %"])
    for key, value in document["expected_shape"].items():
        extra.append([key.replace("_", " "), _shape_text(value)])
    free = document.get("friction_free")
    if free:
        ratio = free["exact_fixed_envelope_ratio"]
        extra.append(["friction-free: exact/fixed envelope ratio per period (Theorem 2: 1 - k_r = 0.7)",
                      f"{ratio[0]:.3f} / {ratio[1]:.3f}"])
        if free["step_halving"]:
            extra.append(["friction-free: envelope change on halving the step",
                          f"{100 * free['step_halving']['max_relative_envelope_change']:.3f} %"])
        for key, value in free["expected_shape"].items():
            extra.append([f"friction-free: {key.replace('_', ' ')}", _shape_text(value)])
    tables.append({"title": "checks", "columns": ["what", "value"], "rows": extra})
    return tables


def demo_rows(progress=no_progress):
    """``symrep demo`` step: the four cases (plots under out/fuzzy-repetitive/) as summary rows."""
    document = simulate(out_dir=Path("out") / "fuzzy-repetitive", progress=progress)
    rows = []
    for c in document["cases"]:
        t, k = c["convergence_time_s"], c["final_gain"]
        paper = c["paper"]
        rows.append((f"fuzzy repetitive {c['gf']}/{c['tuning']}: convergence t1/t2, final k_r",
                     f"{'/'.join(reach_text(x, c['periods'], digits=1, unit=' s') for x in t)}, "
                     f"{k[0]:.3f}/{k[1]:.3f} (paper "
                     f"{paper['convergence_time_s'][0]}/{paper['convergence_time_s'][1]} s, "
                     f"{paper['final_gain'][0]}/{paper['final_gain'][1]})"))
    for c in (document["friction_free"] or {}).get("cases", []):
        t, k = c["convergence_time_s"], c["final_gain"]
        rows.append((f"fuzzy repetitive friction-free {c['gf']}/{c['tuning']}: convergence t1/t2, final k_r",
                     f"{'/'.join(reach_text(x, c['periods'], digits=1, unit=' s') for x in t)}, "
                     f"{k[0]:.3f}/{k[1]:.3f}"))
    sil = max(max(r["e"], r["ur"], r["gain"]) for r in document["sil_max_abs_difference"])
    rows.append(("fuzzy repetitive SIL: max |generated C - Python controller|", f"{sil:.3g}"))
    rows.append(("fuzzy repetitive four cases in generated C",
                 f"{document['wall_time_s']['four_cases_generated_c']:.2f} s"))
    rows.append(("fuzzy repetitive expected shape",
                 ", ".join(f"{k}={v}" for k, v in document["expected_shape"].items())))
    return rows
