"""``symrep simulate hinf-pid``: the gain studies of Tables 1 and 2 of Hong (2007) (Hong 2007).

Every table row is one independent closed-loop run (:mod:`symrep.apps.hinf_pid.loop`): the
plant's generated forward dynamics with Coulomb + viscous friction at the motors (the paper's
disturbance), the quintic reference through the IK, the generated C PID (35) in the loop. The
runs go through :func:`symrep.simulation.sweep.run_sweep` (Dask; local cluster by default).

Reported per row: ``x_norm`` (the paper's L2 norm of x = [int e, e, e'] over the run),
``e_inf`` (largest joint error), the ratios to the row above, the predicted ratio of (41) (Table 1)
or (46) (Table 2), the quasi-static ratio (see :func:`symrep.apps.hinf_pid.tuning.quasi_static_ratio`)
and the paper's printed values. Angles in degrees (``--param units=rad`` for radians).

``--param`` keys (all optional): see :data:`PARAMS`.
"""

from pathlib import Path

import numpy as np

from symrep.simulation.progress import no_progress
from symrep.runtime.native import GENERATED, build_library
from symrep.apps.hinf_pid import tuning
from symrep.control.hinf_pid.law import PidGains
from symrep.apps.hinf_pid.loop import closed_loop, make_controller
from symrep.apps.hinf_pid.plants import PLANTS, make_plant, start_inertia
from symrep.simulation.params import Param, parse_params as parse_declared
from symrep.simulation.sweep import run_sweep

PARAMS = (
    Param("plant", "choice", "motion_simulator", choices=tuple(sorted(PLANTS)), doc="the plant"),
    Param("dt", "float", 1e-3, 1e-5, 1e-2, doc="controller sample time, s"),
    Param("substeps", "int", 1, 1, 100, doc="RK4 plant steps per sample"),
    Param("duration", "float", None, 0.1, 600.0, doc="run length, s (default: the plant's reference)"),
    Param("controller", "choice", "c", choices=("c", "python"),
          doc="c (generated) or python (the reference law)"),
    Param("units", "choice", "deg", choices=("deg", "rad"), doc="for x_norm, e_inf and the plots"),
    Param("scheduler", "text", None,
          doc="Dask scheduler address tcp://HOST:PORT, or serial (default: a local cluster)"),
    Param("workers", "int", 2, 1, 2, doc="local cluster workers"),
    Param("table1_k", "floats", tuning.TABLE1_K, positive=True, doc="k values of Table 1"),
    Param("table1_gamma", "floats", tuning.TABLE1_GAMMA, positive=True, doc="gamma values of Table 1"),
    Param("table2_gains", "pairs", tuning.TABLE2_GAINS, positive=True, doc="KP/KI pairs of Table 2"),
    Param("table2_k", "float", tuning.TABLE2_K, positive=True, doc="k of Table 2"),
    Param("table2_gamma", "float", tuning.TABLE2_GAMMA, positive=True, doc="gamma of Table 2"),
    Param("generated_dir", "text", str(GENERATED), doc="generated tree with the hinf_pid unit"),
)
SAMPLES_KEPT = 1500      # time-series points returned per run (for the plots)


def parse_params(params):
    """Validated settings from the ``--param`` strings (errors name the key and its range)."""
    return parse_declared(PARAMS, params, "simulate hinf-pid")


def tasks(settings):
    """One task per table row: Table 1 (k x gamma at K_P, K_I = 30, 120), then Table 2."""
    common = {key: settings[key] for key in ("plant", "dt", "substeps", "duration", "controller",
                                             "units", "generated_dir")}
    result = [{**common, "table": "table1", "k": k, "gamma": g, "kp": tuning.TABLE1_KP,
               "ki": tuning.TABLE1_KI} for k in settings["table1_k"] for g in settings["table1_gamma"]]
    result += [{**common, "table": "table2", "k": settings["table2_k"], "gamma": settings["table2_gamma"],
                "kp": kp, "ki": ki} for kp, ki in settings["table2_gains"]]
    return result


def run_case(task):
    """One closed-loop run (module level: this is what Dask workers execute).

    Returns x_norm, e_inf (in ``task["units"]``) and a thinned time series of e for the plots.
    """
    plant, reference = make_plant(task["plant"], task["generated_dir"], task["duration"])
    gains = PidGains.uniform(plant.joints, task["k"], task["kp"], task["ki"], task["gamma"])
    controller = make_controller(gains, task["controller"], task["generated_dir"])
    run = closed_loop(plant, reference, controller, task["dt"], task["substeps"])
    scale = 180.0 / np.pi if task["units"] == "deg" else 1.0
    every = max(1, len(run.t) // SAMPLES_KEPT)
    return {"x_norm": run.x_norm(scale), "e_inf": run.e_inf(scale),
            "t": run.t[::every].tolist(), "e": (run.e[::every] * scale).tolist(),
            "tau_max": float(np.max(np.abs(run.tau)))}


def _ratio(above, current, key):
    if above is None or not above.ok or not current.ok:
        return None
    return above.result[key] / current.result[key]


def _paper_row(rows, match):
    for row in rows:
        if match(row):
            return row
    return None


def table1_rows(outcomes, settings):
    """Rows of Table 1 in the paper's layout (k groups, gamma within), with paper values."""
    rows, gammas = [], settings["table1_gamma"]
    for i, outcome in enumerate(outcomes):
        k, gamma = outcome.task["k"], outcome.task["gamma"]
        j = i % len(gammas)
        above = outcomes[i - 1] if j else None
        paper = _paper_row(tuning.PAPER_TABLE1, lambda r: r.k == k and r.gamma == gamma)
        rows.append({
            "k": k, "gamma": gamma,
            "x_norm": outcome.result.get("x_norm"), "e_inf": outcome.result.get("e_inf"),
            "x_ratio": _ratio(above, outcome, "x_norm"), "e_ratio": _ratio(above, outcome, "e_inf"),
            "predicted_ratio": tuning.predicted_ratio_41(k, gammas[j - 1], gamma) if j else None,
            "quasi_static_ratio": tuning.quasi_static_ratio(k, gammas[j - 1], gamma) if j else None,
            "paper": None if paper is None else vars(paper),
            "error": None if outcome.ok else outcome.error,
        })
    return rows


def table2_rows(outcomes):
    """Rows of Table 2 (K_P/K_I at gamma = 0.07, k = 80), with paper values."""
    rows = []
    for i, outcome in enumerate(outcomes):
        kp, ki = outcome.task["kp"], outcome.task["ki"]
        above = outcomes[i - 1] if i else None
        paper = _paper_row(tuning.PAPER_TABLE2, lambda r: (r.kp, r.ki) == (kp, ki)
                           and (outcome.task["k"], outcome.task["gamma"]) == (tuning.TABLE2_K, tuning.TABLE2_GAMMA))
        rows.append({
            "kp": kp, "ki": ki, "k": outcome.task["k"], "gamma": outcome.task["gamma"],
            "x_norm": outcome.result.get("x_norm"), "e_inf": outcome.result.get("e_inf"),
            "x_ratio": _ratio(above, outcome, "x_norm"), "e_ratio": _ratio(above, outcome, "e_inf"),
            "predicted_ratio": (tuning.predicted_ratio_46(above.task["kp"], above.task["ki"], kp, ki)
                                if above else None),
            "paper": None if paper is None else vars(paper),
            "error": None if outcome.ok else outcome.error,
        })
    return rows


def routh_margin(row, inertia):
    """``(k + 1/gamma^2) K_P / (m K_I)`` with m the largest inertia eigenvalue at the start: the
    linear closed loop with constant inertia m is stable iff this is > 1
    (obligation ``hinf_pid_closed_loop_stability``)."""
    kp, ki = (row["kp"], row["ki"]) if "kp" in row else (tuning.TABLE1_KP, tuning.TABLE1_KI)
    return float((row["k"] + 1.0 / row["gamma"]**2) * kp / (inertia * ki))


def _cell(value, digits=4):
    return "" if value is None else f"{value:.{digits}g}" if digits > 4 else f"{value:.{digits}f}"


def _rows(row, label, quasi_static=True):
    """Our row, then the paper's row beneath it (if the paper has one)."""
    ours = [label, _cell(row["x_norm"]), _cell(row["x_ratio"]), _cell(row["e_inf"], 5),
            _cell(row["e_ratio"]), _cell(row["predicted_ratio"])]
    if quasi_static:
        ours.append(_cell(row["quasi_static_ratio"]))
    if row["error"] is not None:
        ours[1] = f"FAILED: {row['error']}"   # whole: tables are never cut (symrep.cli.output)
    result = [ours]
    paper = row["paper"]
    if paper is not None:
        result.append(["  paper", _cell(paper["x_norm"]), _cell(paper["x_ratio"]),
                       _cell(paper["e_inf"]), _cell(paper["e_ratio"]),
                       _cell(paper["predicted_ratio"])] + ([""] if quasi_static else []))
    return result


def human_tables(table1, table2, units):
    """Tables for ``symrep simulate``: each of our rows with the paper's printed row beneath."""
    head = ["row", "||x||", "ratio", "||e||inf", "ratio", "predicted"]
    body1 = [line for r in table1 for line in _rows(r, f"k={r['k']:g} g={r['gamma']:g}")]
    body2 = [line for r in table2 for line in _rows(r, f"{r['kp']:g}/{r['ki']:g}", False)]
    where = f"gamma = {table2[0]['gamma']:g}, k = {table2[0]['k']:g}" if table2 else ""
    return [
        {"title": f"Table 1 (K_P = 30, K_I = 120), ours in {units}; predicted = (41); "
                  "q-static = quasi-static gain ratio",
         "columns": head + ["q-static"], "rows": body1},
        {"title": f"Table 2 ({where}), ours in {units}; predicted = (46)",
         "columns": ["KP/KI"] + head[1:], "rows": body2},
    ]


def simulate(out_dir=None, params=None, progress=no_progress):
    """Run both gain studies; the JSON document of ``symrep simulate hinf-pid``."""
    settings = parse_params(params or {})
    build_library(settings["generated_dir"])          # once, before workers load it
    work = tasks(settings)
    with progress("H-infinity PID closed loops", len(work)) as advance:
        outcomes = run_sweep(run_case, work, scheduler=settings["scheduler"],
                             workers=settings["workers"],
                             advance=lambda task: advance(f"{task['table']} k={task['k']:g} "
                                                          f"gamma={task['gamma']:g} {task['kp']:g}/{task['ki']:g}"))
    n1 = len(settings["table1_k"]) * len(settings["table1_gamma"])
    table1, table2 = table1_rows(outcomes[:n1], settings), table2_rows(outcomes[n1:])
    inertia = start_inertia(settings["plant"], settings["generated_dir"])
    for row in table1 + table2:
        row["routh_margin"] = routh_margin(row, inertia[-1])
    document = {
        "plant": settings["plant"], "units": settings["units"], "dt": settings["dt"],
        "controller": settings["controller"],
        "scheduler": settings["scheduler"] or "local cluster",
        "inertia_eigenvalues_at_start": inertia.tolist(),
        "table1": table1, "table2": table2,
        "failures": [{"task": {k: v for k, v in o.task.items() if k != "generated_dir"},
                      "error": o.error} for o in outcomes if not o.ok],
        "tables": human_tables(table1, table2, settings["units"]),
    }
    if out_dir is not None:
        from symrep.apps.hinf_pid.plots import write_plots
        document["plots"] = [str(p) for p in write_plots(Path(out_dir), outcomes[:n1],
                                                         outcomes[n1:], settings)]
    return document


def demo_rows(progress=no_progress):
    """``symrep demo`` summary: the Tables 1-2 ratios against (41)/(46) on the default plant."""
    document = simulate(out_dir=Path("out") / "hinf-pid", params={}, progress=progress)
    rows = []
    for row in document["table1"]:
        if row["x_ratio"] is not None:
            rows.append((f"H-infinity PID Table 1 k={row['k']:g} gamma={row['gamma']:g}",
                         f"||x|| ratio {row['x_ratio']:.3f}, ||e|| ratio {row['e_ratio']:.3f}, "
                         f"(41) {row['predicted_ratio']:.3f}, quasi-static {row['quasi_static_ratio']:.3f}"))
    for row in document["table2"]:
        if row["x_ratio"] is not None:
            rows.append((f"H-infinity PID Table 2 {row['kp']:g}/{row['ki']:g}",
                         f"||x|| ratio {row['x_ratio']:.3f}, ||e|| ratio {row['e_ratio']:.3f}, "
                         f"(46) {row['predicted_ratio']:.3f}"))
    for failure in document["failures"]:
        task = failure["task"]
        rows.append((f"H-infinity PID {task['table']} k={task['k']:g} gamma={task['gamma']:g} "
                     f"{task['kp']:g}/{task['ki']:g} failed", failure["error"]))
    return rows
