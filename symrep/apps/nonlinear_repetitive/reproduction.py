"""``symrep simulate nonlinear-repetitive``: the example plant under the repetitive controller (7), against the
classic constant-magnitude switching controller, with the figures Theorem 1 predicts.

Reported (``--json`` gives the same document):

* ``convergence``: |z(t)| against the proved envelope (15), corrected,
  ``sqrt((2/g_l) V1(0) e^(-eta t) + r^2)`` with ``eta = k_a/(2 g_u)``, ``r^2 = 1/(2 g_l k_s eta)``,
  while the robust branch acts; when z first enters R_z = {|z| <= r} (``reached`` false and a null
  ``entry_time`` when it does not within the run) and the largest |z| after it.
* ``periods``: per period max|e|, max|z|, total variation of u, ``max|u_i^(j) - u_i^(j-1)|`` (the
  learning term period by period) and the RMS of ``u_i - u_d``.
* ``comparison``: the same plant and reference with u_f replaced by ``-(alpha/2) z - K sign(z)``
  (K = ``simulation.k_switch``): total variation of u per period and steady-state error (max|e|
  over the last period) of both.
* ``memory_literal``: the ablation that also stores robust-branch values in the delay buffer.
"""

from pathlib import Path

import numpy as np
import sympy as sp

from symrep.simulation.params import Param, parse_params
from symrep.simulation.progress import no_progress
from symrep.simulation.reach import reach_text
from symrep.control.nonlinear_repetitive.controller import NonlinearRepetitiveController, classic_switching
from symrep.simulation.nonlinear_class_plant import Plant
from symrep.errors import SymrepError
from symrep.models import load_model
from symrep.control.nonlinear_repetitive.law import reference_input
from symrep.simulation.nonlinear_class_loop import run_closed_loop

DEFAULT_MODEL = "pendulum"
PARAMS = (
    Param("model", "text", DEFAULT_MODEL, doc="shipped model name or TOML path of kind nonlinear_class"),
    Param("periods", "int", None, 2, 1000, doc="number of periods (default: the model's)"),
)


def _parse_params(params):
    where = "simulate nonlinear-repetitive"
    values = parse_params(PARAMS, params, where)
    model = load_model(values["model"])
    if model.kind != "nonlinear_class":
        raise SymrepError(f"{where}: --param model must be of kind nonlinear_class (got {model.kind})")
    return model, model.periods if values["periods"] is None else values["periods"]


def theorem_figures(model):
    """Rate and R_z radius of Theorem 1 as proved (corrected), plus the printed radii."""
    c = model.constants
    eta = c["k_a"] / (2 * c["g_u"])
    eta_sharp = 2 * c["k_a"] / c["g_u"]
    return {
        "eta": eta, "eta_sharp": eta_sharp,
        "radius": float(np.sqrt(1 / (2 * c["g_l"] * c["k_s"] * eta))),
        "radius_sharp": float(np.sqrt(1 / (2 * c["g_l"] * c["k_s"] * eta_sharp))),
        "radius_printed_statement": float(np.sqrt(1 / (c["g_u"] * c["k_s"]))),
        "radius_printed_proof": float(np.sqrt(1 / (2 * c["g_l"] * c["k_s"]))),
        "eps": c["eps"],
    }


def per_period(model, trajectory, u_d):
    """Per-period figures of one closed-loop run (list of dicts, period index from 0)."""
    N = model.buffer_length
    periods = len(trajectory.t) // N
    rows = []
    for j in range(periods):
        now = slice(j * N, (j + 1) * N)
        row = {
            "period": j,
            "max_abs_e": float(np.max(np.abs(trajectory.e[now]))),
            "max_abs_z": float(np.max(np.abs(trajectory.z[now]))),
            "total_variation_u": float(np.sum(np.abs(np.diff(trajectory.u[now])))),
            "rms_u_i_minus_u_d": float(np.sqrt(np.mean((trajectory.u_i[now] - u_d[now])**2))),
            "learning_fraction": float(np.mean(trajectory.learning[now])),
        }
        if j > 0:
            before = slice((j - 1) * N, j * N)
            row["max_abs_delta_u_i"] = float(np.max(np.abs(trajectory.u_i[now] - trajectory.u_i[before])))
        rows.append(row)
    return rows


def convergence(model, trajectory, plant_g0, figures):
    """|z| against the corrected envelope (15) and the entry into R_z (both rates)."""
    c = model.constants
    z = np.abs(trajectory.z)
    V1_0 = plant_g0 * z[0]**2 / 2
    robust = ~trajectory.learning
    first_learning = int(np.argmax(trajectory.learning)) if trajectory.learning.any() else len(z)
    result = {"z0": float(z[0]), "V1_0": float(V1_0), "first_learning_time": float(trajectory.t[first_learning])}
    for key, rate, radius in (("paper_rate", figures["eta"], figures["radius"]),
                              ("sharp_rate", figures["eta_sharp"], figures["radius_sharp"])):
        envelope = np.sqrt(2 / c["g_l"] * V1_0 * np.exp(-rate * trajectory.t) + radius**2)
        phase = slice(0, first_learning)   # (15) is proved while the robust branch acts
        inside = np.nonzero(z <= radius)[0]
        entry = int(inside[0]) if inside.size else None
        result[key] = {
            "eta": rate, "radius": radius,
            "max_ratio_to_envelope_robust_phase": float(np.max(z[phase] / envelope[phase])) if first_learning else 0.0,
            "envelope_holds_robust_phase": bool(np.all(z[phase] <= envelope[phase])),
            "envelope_holds_robust_samples": bool(np.all(z[robust] <= envelope[robust])),
            "reached": entry is not None,
            "entry_time": None if entry is None else float(trajectory.t[entry]),
            # time at which the envelope (15) itself reaches eps: z is below eps by then at the latest
            "envelope_time_to_eps": (float(np.log(2 / c["g_l"] * V1_0 / (c["eps"]**2 - radius**2)) / rate)
                                     if c["eps"] > radius else None),
            "max_abs_z_after_entry": None if entry is None else float(np.max(z[entry:])),
            "stays_after_entry": None if entry is None else bool(np.all(z[entry:] <= radius)),
        }
    return result


def _summary(rows):
    last = rows[-1]
    e = [r["max_abs_e"] for r in rows]
    return {"steady_state_max_abs_e": last["max_abs_e"], "total_variation_u_last_period": last["total_variation_u"],
            "max_abs_e_decreasing_every_period": bool(all(b < a for a, b in zip(e, e[1:]))),
            "max_abs_e_per_period": e}


def _tables(result):
    rows = [[r["period"], f"{r['max_abs_e']:.3e}", f"{r['max_abs_z']:.3e}", f"{r['total_variation_u']:.1f}",
             f"{r['max_abs_delta_u_i']:.3e}" if "max_abs_delta_u_i" in r else "-", f"{r['rms_u_i_minus_u_d']:.3e}"]
            for r in result["periods"]]
    p, k = result["comparison"]["paper"], result["comparison"]["classic"]
    conv = result["convergence"]["paper_rate"]
    return [
        {"title": "nonlinear repetitive: repetitive controller (7), per period",
         "columns": ["period", "max|e| rad", "max|z|", "TV(u)", "max|u_i - u_i(prev)|", "rms(u_i - u_d)"],
         "rows": rows},
        {"title": "chattering: (7) vs classic -K sign(z) switching",
         "columns": ["controller", "TV(u) last period", "steady-state max|e| rad", "max|e| decreasing"],
         "rows": [["(7), u_f = -(a/2)z - k_l||E||sign z", f"{p['total_variation_u_last_period']:.1f}",
                   f"{p['steady_state_max_abs_e']:.3e}", p["max_abs_e_decreasing_every_period"]],
                  [f"classic, K = {result['comparison']['k_switch']:g}", f"{k['total_variation_u_last_period']:.1f}",
                   f"{k['steady_state_max_abs_e']:.3e}", k["max_abs_e_decreasing_every_period"]]]},
        {"title": "Theorem 1: convergence of z into R_z (corrected radius)",
         "columns": ["eta 1/s", "radius r", "|z| <= envelope (robust phase)", "|z| < eps at s",
                     "envelope reaches eps at s", "R_z entry s", "max|z| after", "stays"],
         "rows": [[f"{v['eta']:g}", f"{v['radius']:.4f}", v["envelope_holds_robust_phase"],
                   f"{result['convergence']['first_learning_time']:.3f}",
                   "-" if v["envelope_time_to_eps"] is None else f"{v['envelope_time_to_eps']:.3f}",
                   reach_text(v["entry_time"], result["period_count"], digits=3),
                   "-" if v["max_abs_z_after_entry"] is None else f"{v['max_abs_z_after_entry']:.4f}",
                   "-" if v["stays_after_entry"] is None else v["stays_after_entry"]]
                  for v in (conv, result["convergence"]["sharp_rate"])]},
    ]


def _runs(model, periods, advance):
    """(paper, classic, literal-memory) trajectories."""
    controllers = {
        "paper": NonlinearRepetitiveController(model),
        "classic": NonlinearRepetitiveController(model, classic_switching(model, model.k_switch)),
        "literal": NonlinearRepetitiveController(model, memory="literal"),
    }
    return {name: run_closed_loop(model, ctl, periods, progress=lambda label, n=name: advance(f"{n} {label}"))
            for name, ctl in controllers.items()}


def simulate(out_dir=None, params=None, progress=no_progress):
    """Run the Seo & Lee reproduction; returns the JSON document (see the module docstring)."""
    model, periods = _parse_params(params or {})
    with progress("nonlinear repetitive closed loops", 3 * periods) as advance:
        runs = _runs(model, periods, advance)
    t = runs["paper"].t
    u_d = np.broadcast_to(sp.lambdify(model.t, reference_input(model), "numpy")(t), t.shape)
    figures = theorem_figures(model)
    g0 = Plant(model).g_value(np.array(model.initial_state))
    paper_rows = per_period(model, runs["paper"], u_d)
    classic_rows = per_period(model, runs["classic"], u_d)
    literal_rows = per_period(model, runs["literal"], u_d)
    result = {
        "model": model.name, "period_count": periods, "rate_hz": model.rate_hz,
        "buffer_length": model.buffer_length, "theorem": figures,
        "convergence": convergence(model, runs["paper"], g0, figures),
        "state_in_region": {name: bool(np.all((tr.x >= model.region_lower) & (tr.x <= model.region_upper)))
                            for name, tr in runs.items()},
        "periods": paper_rows,
        "comparison": {"k_switch": model.k_switch, "paper": _summary(paper_rows), "classic": _summary(classic_rows)},
        "memory_literal": {**_summary(literal_rows),
                           "max_abs_z_last_period": literal_rows[-1]["max_abs_z"],
                           "learning_fraction_last_period": literal_rows[-1]["learning_fraction"]},
    }
    result["tables"] = _tables(result)
    if out_dir is not None:
        from symrep.apps.nonlinear_repetitive.plots import write_plots
        result["plots"] = [str(p) for p in write_plots(Path(out_dir), model, runs, result)]
    return result


def demo_rows(progress=no_progress):
    """Summary rows for ``symrep demo`` (plots to ``out/nonlinear-repetitive/``)."""
    result = simulate(out_dir=Path("out") / "nonlinear-repetitive", params={}, progress=progress)
    conv = result["convergence"]["paper_rate"]
    paper, classic = result["comparison"]["paper"], result["comparison"]["classic"]
    return [
        ("nonlinear repetitive: z into R_z", f"r = {conv['radius']:.3f} entered at t = "
                                 f"{reach_text(conv['entry_time'], result['period_count'], digits=3, unit=' s')}, "
                                 f"stays: {conv['stays_after_entry']}, under envelope (15): "
                                 f"{conv['envelope_holds_robust_phase']}"),
        ("nonlinear repetitive: max|e| last period", f"{paper['steady_state_max_abs_e']:.2e} rad (classic "
                                         f"{classic['steady_state_max_abs_e']:.2e}), decreasing: "
                                         f"{paper['max_abs_e_decreasing_every_period']}"),
        ("nonlinear repetitive: TV(u) per period", f"{paper['total_variation_u_last_period']:.0f} (classic K sign z: "
                                       f"{classic['total_variation_u_last_period']:.0f})"),
    ]
