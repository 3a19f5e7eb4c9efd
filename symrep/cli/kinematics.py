"""``symrep ik``, ``symrep fk``, ``symrep workspace``: kinematics of the motion simulator (Hong (2007))."""

import math
from pathlib import Path

from symrep.cli.output import print_json, progress_bar, stderr, stdout
from symrep.errors import ModelError, SymrepError
from symrep.models import load_model

DEFAULT_CONFIG = "motion_simulator"
OUT = Path(__file__).resolve().parents[2] / "out" / "motion_simulator"


def register(subparsers):
    ik = subparsers.add_parser("ik", help="motion simulator: joint angles of both legs for a pose",
                               description="Inverse kinematics (6), (8), (11) of the Hong (2007) motion "
                               "simulator. Exits 3 with the per-leg reason when the pose is unreachable.")
    ik.add_argument("--roll", type=float, required=True, help="roll psi about x (rad, or deg with --degrees)")
    ik.add_argument("--pitch", type=float, required=True, help="pitch phi about y")
    _common(ik)
    ik.set_defaults(run=run_ik)
    fk = subparsers.add_parser("fk", help="motion simulator: pose for the motor angles (Newton)",
                               description="Forward kinematics: (theta_11, theta_12) -> (roll, pitch) by "
                               "Newton on the loop closure (3)-(5).")
    fk.add_argument("--theta11", type=float, required=True, help="motor angle of leg 1 (rad, or deg)")
    fk.add_argument("--theta12", type=float, required=True, help="motor angle of leg 2")
    fk.add_argument("--guess", type=float, nargs=2, default=(0.0, 0.0), metavar=("ROLL", "PITCH"),
                    help="starting pose of Newton (same unit as the angles; default 0 0)")
    _common(fk)
    fk.set_defaults(run=run_fk)
    ws = subparsers.add_parser("workspace", help="motion simulator: workspace map and reference plots (PNG)",
                               description="Map which (roll, pitch) the geometry reaches (feasibility "
                               "check) and the distance to the singular sets; plot Fig. 4 and Fig. 5.")
    ws.add_argument("--config", default=DEFAULT_CONFIG, help="model name or TOML (default motion_simulator)")
    ws.add_argument("--points", type=int, default=41, help="grid points per axis (default 41)")
    ws.add_argument("--range-deg", type=float, default=None,
                    help="map +-this many degrees in both angles (default: the model's design workspace)")
    ws.add_argument("--out", type=Path, default=OUT, help=f"output folder (default {OUT})")
    ws.add_argument("--json", action="store_true", help="print the summary as JSON")
    ws.set_defaults(run=run_workspace)


def _common(parser):
    parser.add_argument("--config", default=DEFAULT_CONFIG, help="model name or TOML file (default motion_simulator)")
    parser.add_argument("--degrees", action="store_true", help="angles in and out in degrees")
    parser.add_argument("--json", action="store_true", help="print JSON (radians and metres)")


def _model(ref):
    model = load_model(ref)
    if model.kind != "motion_simulator":
        raise ModelError("--config", "must be a motion_simulator model", model.kind, str(ref))
    return model


def _angle(value, degrees, name):
    if not math.isfinite(value):
        raise SymrepError(f"--{name}: must be a finite number (got {value!r})")
    return math.radians(value) if degrees else value


def _geometry(model):
    return {"c": [list(leg.c) for leg in model.legs], "a": [list(leg.a) for leg in model.legs],
            "m": model.m, "n": model.n}


def run_ik(args):
    from symrep.kinematics.motion_simulator_ik import inverse_kinematics

    model = _model(args.config)
    solution = inverse_kinematics(model, _angle(args.roll, args.degrees, "roll"),
                                  _angle(args.pitch, args.degrees, "pitch"))
    if args.json:
        print_json({"theta1": solution.theta1.tolist(), "theta2": solution.theta2.tolist(),
                    "theta3": solution.theta3.tolist(), "geometry": _geometry(model)})
        return 0
    unit = "deg" if args.degrees else "rad"
    show = (lambda x: math.degrees(x)) if args.degrees else (lambda x: x)
    for i in range(2):
        stdout.print(f"leg {i + 1} ({model.legs[i].name}): theta1 = {show(solution.theta1[i]):.9f} {unit}, "
                     f"theta2 = {show(solution.theta2[i]):.9f} {unit}, theta3 = {show(solution.theta3[i]):.9f} {unit}",
                     soft_wrap=True)
    return 0


def run_fk(args):
    from symrep.runtime.motion_simulator_fk import forward_kinematics

    model = _model(args.config)
    theta = [_angle(args.theta11, args.degrees, "theta11"), _angle(args.theta12, args.degrees, "theta12")]
    guess = [_angle(g, args.degrees, "guess") for g in args.guess]
    pose = forward_kinematics(model, theta, guess)
    if args.json:
        print_json({"roll": float(pose[0]), "pitch": float(pose[1]), "theta1": theta, "geometry": _geometry(model)})
        return 0
    unit = "deg" if args.degrees else "rad"
    show = (lambda x: math.degrees(x)) if args.degrees else (lambda x: x)
    stdout.print(f"roll = {show(pose[0]):.12f} {unit}, pitch = {show(pose[1]):.12f} {unit}")
    return 0


def run_workspace(args):
    from symrep.apps.motion_simulator.plots import plot_reference, plot_workspace
    from symrep.kinematics.workspace import workspace_map

    model = _model(args.config)
    if args.points < 2:
        raise SymrepError(f"--points: must be an integer >= 2 (got {args.points})")
    window = None
    if args.range_deg is not None:
        if not 0 < args.range_deg < 90:
            raise SymrepError(f"--range-deg: must be in (0, 90) degrees (got {args.range_deg})")
        window = (-math.radians(args.range_deg), math.radians(args.range_deg))
    with progress_bar("workspace map", args.points) as advance:
        result = workspace_map(model, window, window, args.points, advance)
    written = [plot_workspace(result, model, args.out / f"{model.name}_workspace.png")]
    if result.reachable.all():
        written += plot_reference(model, args.out / f"{model.name}_fig4_reference.png",
                                  args.out / f"{model.name}_fig5_joints.png")
    else:
        stderr.print("[yellow]reference plots skipped: the design workspace is not fully reachable[/]")
    summary = {"model": model.name, "reachable_fraction": result.fraction,
               "roll_deg": [math.degrees(result.roll[0]), math.degrees(result.roll[-1])],
               "pitch_deg": [math.degrees(result.pitch[0]), math.degrees(result.pitch[-1])],
               "min_singularity_distance": (None if not result.reachable.any()
                                            else float(result.distance[result.reachable].min())),
               "failures": dict(result.failures), "files": [str(p) for p in written]}
    if args.json:
        print_json(summary)
    else:
        stdout.print(f"{model.name}: {100 * result.fraction:.1f} % of the grid reachable; min distance to a "
                     f"singular set {summary['min_singularity_distance']}", soft_wrap=True)
        for message, count in sorted(result.failures.items()):
            stdout.print(f"  unreachable at {count} poses: {message}")
        for path in written:
            stdout.print(f"  wrote {path}")
    return 0
