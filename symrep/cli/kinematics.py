"""``symrep ik``, ``symrep fk``, ``symrep workspace``: kinematics of every parallel model.

MODEL is a shipped name or a TOML file of kind ``motion_simulator`` (Hong (2007)'s simulator in
its own kind: the default, ``motion_simulator``) or ``platform_mechanism`` (``hong_simulator``,
``stewart_6ups``, ``rotary_hexapod_6rss``, ...); the platform kind is run by
:mod:`symrep.cli.platform_kinematics`. Pose options name coordinates (x, y, z in m; roll,
pitch, yaw in rad, or deg with ``--degrees``); one the model does not have free is a usage error
(exit 2) naming the free ones; a free coordinate not given stays at the model's home (0 for the
motion_simulator kind). An unreachable pose or a forward kinematics that does not converge exits
3; with ``--json`` the JSON document is still printed on stdout first.
"""

import math
from pathlib import Path

from symrep.cli.output import print_json, progress_bar, stderr, stdout, with_document
from symrep.errors import ModelError, SymrepError
from symrep.models import load_model

DEFAULT_MODEL = "motion_simulator"
OUT = Path(__file__).resolve().parents[2] / "out"
POSE = (("x", "m"), ("y", "m"), ("z", "m"), ("roll", "rad"), ("pitch", "rad"), ("yaw", "rad"))
KINDS = ("motion_simulator", "platform_mechanism")
MOTION_SIMULATOR_FREE = ("roll", "pitch")


def register(subparsers):
    ik = subparsers.add_parser("ik", help="parallel model: actuator values (and joint angles) for a pose",
                               description="Inverse kinematics of a parallel model: per leg the crank angle "
                               "(rad) or length (m). Exits 3 naming the leg, its condition and margin when "
                               "the pose is unreachable.")
    _model_argument(ik)
    for name, unit in POSE:
        what = "position" if unit == "m" else "angle"
        ik.add_argument(f"--{name}", type=float, default=None,
                        help=f"pose {what} {name} ({unit}{', or deg with --degrees' if unit == 'rad' else ''}; "
                        "default home)")
    _common(ik)
    ik.set_defaults(run=run_ik)
    fk = subparsers.add_parser("fk", help="parallel model: pose for the actuator values (Newton)",
                               description="Forward kinematics: actuator values -> pose by Newton on the "
                               "loop closure; prints the pose (SI), the iterations and the closure residual.")
    _model_argument(fk)
    fk.add_argument("--actuators", type=float, nargs="+", default=None, metavar="V",
                    help="one value per leg, in leg order: crank angle (rad, or deg with --degrees) or length (m)")
    fk.add_argument("--theta11", type=float, default=None, help="motion_simulator kind: motor angle of leg 1")
    fk.add_argument("--theta12", type=float, default=None, help="motion_simulator kind: motor angle of leg 2")
    fk.add_argument("--guess", type=float, nargs="+", default=None, metavar="G",
                    help="starting pose: the free coordinates in order (angles in the unit of --degrees; "
                    "default home)")
    _common(fk)
    fk.set_defaults(run=run_fk)
    ws = subparsers.add_parser("workspace", help="parallel model: workspace map (PNG)",
                               description="Map which poses of a slice every leg reaches and the distance "
                               "to the singular sets; for the motion_simulator kind also Fig. 4 and Fig. 5.")
    _model_argument(ws)
    ws.add_argument("--points", type=int, default=41, help="grid points per axis (default 41)")
    ws.add_argument("--range-deg", type=float, default=None,
                    help="map +-this many degrees in each angle axis (default: the model's declared range)")
    ws.add_argument("--axes", nargs=2, default=None, metavar=("U", "V"),
                    help="platform_mechanism kind: the two free coordinates mapped (default roll pitch, "
                    "else the first two free), the others at home")
    ws.add_argument("--out", type=Path, default=None, help=f"output folder (default {OUT}/<model>)")
    ws.add_argument("--json", action="store_true", help="print the summary as JSON")
    ws.set_defaults(run=run_workspace)


def _model_argument(parser):
    parser.add_argument("model", nargs="?", default=None, metavar="MODEL",
                        help=f"model name or TOML file, kind {' or '.join(KINDS)} (default {DEFAULT_MODEL}: "
                        "Hong (2007))")
    parser.add_argument("--config", default=None, help="the same as MODEL (older spelling)")


def _common(parser):
    parser.add_argument("--degrees", action="store_true", help="angles in and out in degrees")
    parser.add_argument("--json", action="store_true", help="print JSON (radians and metres)")


def load_parallel_model(args):
    """The model named by MODEL or ``--config`` (default :data:`DEFAULT_MODEL`), of a parallel kind."""
    if args.model is not None and args.config is not None and args.model != args.config:
        raise SymrepError(f"--config: names a second model ({args.config!r} besides MODEL {args.model!r}); give one")
    ref = args.model or args.config or DEFAULT_MODEL
    model = load_model(ref)
    if model.kind not in KINDS:
        raise ModelError("model", f"must be a parallel model (kind {' or '.join(KINDS)})", model.kind, str(ref))
    return model


def free_coordinates(model):
    """The free pose coordinates of either kind."""
    return model.free if model.kind == "platform_mechanism" else MOTION_SIMULATOR_FREE


def finite(value, option):
    """``value`` if finite, else a usage error naming ``option``."""
    if not math.isfinite(value):
        raise SymrepError(f"{option}: must be a finite number (got {value!r})")
    return value


def pose_options(args, model):
    """The pose coordinates given on the command line, SI (rad, m): ``{name: value}``.

    Raises
    ------
    SymrepError
        A coordinate the model does not have free, or a non-finite value (usage, exit 2).
    """
    free = free_coordinates(model)
    pose = {}
    for name, unit in POSE:
        value = getattr(args, name)
        if value is None:
            continue
        if name not in free:
            raise SymrepError(f"--{name}: not a free coordinate of {model.name} (free: {', '.join(free)}; the "
                              "others are fixed)")
        finite(value, f"--{name}")
        pose[name] = math.radians(value) if unit == "rad" and args.degrees else value
    return pose


def json_number(value):
    """A float for JSON, ``None`` when not finite (JSON has no NaN)."""
    value = float(value)
    return value if math.isfinite(value) else None


def _angle(value, degrees, option):
    finite(value, option)
    return math.radians(value) if degrees else value


def _geometry(model):
    return {"c": [list(leg.c) for leg in model.legs], "a": [list(leg.a) for leg in model.legs],
            "m": model.m, "n": model.n}


def _full_pose(roll, pitch):
    return {"x": 0.0, "y": 0.0, "z": 0.0, "roll": float(roll), "pitch": float(pitch), "yaw": 0.0}


def run_ik(args):
    model = load_parallel_model(args)
    pose = pose_options(args, model)
    if model.kind == "platform_mechanism":
        from symrep.cli.platform_kinematics import run_platform_ik

        return run_platform_ik(args, model, pose)
    return _motion_simulator_ik(args, model, pose.get("roll", 0.0), pose.get("pitch", 0.0))


def _motion_simulator_legs(model, roll, pitch, theta1):
    from symrep.kinematics.motion_simulator_ik import leg_margins

    legs = []
    for (index, name, rows), value in zip(leg_margins(model, roll, pitch), theta1):
        legs.append({"name": name, "type": "RSS", "value": json_number(value), "unit": "rad",
                     "reachable": all(holds for _, _, holds in rows),
                     "conditions": [{"condition": m, "margin": json_number(v), "holds": h} for m, v, h in rows]})
    return legs


def _motion_simulator_ik(args, model, roll, pitch):
    from symrep.kinematics.motion_simulator_ik import inverse_kinematics, leg_failures

    failures = leg_failures(model, roll, pitch)
    if failures:
        document = {"model": model.name, "pose": _full_pose(roll, pitch), "reachable": False,
                    "legs": _motion_simulator_legs(model, roll, pitch, [math.nan] * len(model.legs)),
                    "unreachable": [{"leg": model.legs[i - 1].name, "condition": message,
                                     "margin": json_number(value)} for i, message, value in failures]}
        with_document(document, inverse_kinematics, model, roll, pitch)   # the DomainError naming each leg (exit 3)
    solution = inverse_kinematics(model, roll, pitch)
    if args.json:
        print_json({"theta1": solution.theta1.tolist(), "theta2": solution.theta2.tolist(),
                    "theta3": solution.theta3.tolist(), "geometry": _geometry(model),
                    "model": model.name, "pose": _full_pose(roll, pitch), "reachable": True,
                    "legs": _motion_simulator_legs(model, roll, pitch, solution.theta1)})
        return 0
    unit = "deg" if args.degrees else "rad"
    show = (lambda x: math.degrees(x)) if args.degrees else (lambda x: x)
    for i in range(2):
        stdout.print(f"leg {i + 1} ({model.legs[i].name}): theta1 = {show(solution.theta1[i]):.9f} {unit}, "
                     f"theta2 = {show(solution.theta2[i]):.9f} {unit}, theta3 = {show(solution.theta3[i]):.9f} {unit}",
                     soft_wrap=True)
    return 0


def actuator_options(args, model):
    """The actuator values given (``--actuators`` or, for the motion_simulator kind, ``--theta11``
    ``--theta12``), SI; a wrong count or a missing value is a usage error naming the expected count."""
    names = [leg.name for leg in model.legs]
    legacy = [v for v in (args.theta11, args.theta12) if v is not None]
    if legacy and model.kind != "motion_simulator":
        raise SymrepError(f"--theta11/--theta12: only for the motion_simulator kind; give --actuators with "
                          f"{len(names)} values ({', '.join(names)}) for {model.name}")
    if legacy and args.actuators is not None:
        raise SymrepError("--actuators: give either --actuators or --theta11 --theta12, not both")
    values = args.actuators if args.actuators is not None else (
        [args.theta11, args.theta12] if len(legacy) == 2 else None)
    if values is None or len(values) != len(names):
        got = "none" if values is None and not legacy else (len(values) if values is not None else len(legacy))
        raise SymrepError(f"--actuators: {model.name} expects {len(names)} values, one per leg "
                          f"({', '.join(names)}), got {got}")
    rotary = [model.kind == "motion_simulator" or leg.type == "RSS" for leg in model.legs]
    return [_angle(v, args.degrees, "--actuators") if r else finite(v, "--actuators") for v, r in zip(values, rotary)]


def guess_option(args, model):
    """``--guess`` as the free coordinates in SI, or None (the model's default start)."""
    if args.guess is None:
        return None
    free = free_coordinates(model)
    if len(args.guess) != len(free):
        raise SymrepError(f"--guess: {model.name} expects {len(free)} values ({', '.join(free)}), "
                          f"got {len(args.guess)}")
    angles = {"roll", "pitch", "yaw"}
    return [_angle(g, args.degrees, "--guess") if c in angles else finite(g, "--guess")
            for g, c in zip(args.guess, free)]


def run_fk(args):
    model = load_parallel_model(args)
    q = actuator_options(args, model)
    guess = guess_option(args, model)
    if model.kind == "platform_mechanism":
        from symrep.cli.platform_kinematics import run_platform_fk

        return run_platform_fk(args, model, q, guess)
    import numpy as np

    from symrep.runtime.motion_simulator_fk import forward_kinematics, loop_closure_function

    pose = forward_kinematics(model, q, guess if guess is not None else (0.0, 0.0))
    residual = float(np.max(np.abs(np.array(loop_closure_function(model)(pose, q)[0]))))
    if args.json:
        # CasADi's rootfinder does not report its iteration count: null, not a guess.
        print_json({"roll": float(pose[0]), "pitch": float(pose[1]), "theta1": q, "geometry": _geometry(model),
                    "model": model.name, "pose": _full_pose(*pose), "iterations": None, "residual": residual,
                    "converged": True})
        return 0
    unit = "deg" if args.degrees else "rad"
    show = (lambda x: math.degrees(x)) if args.degrees else (lambda x: x)
    stdout.print(f"roll = {show(pose[0]):.12f} {unit}, pitch = {show(pose[1]):.12f} {unit} "
                 f"(loop-closure residual {residual:.1e} m^2)")
    return 0


def points_option(args, high=None):
    """``--points`` checked: an integer >= 2 (and <= ``high``)."""
    if args.points < 2 or (high is not None and args.points > high):
        bound = ">= 2" if high is None else f"in [2, {high}]"
        raise SymrepError(f"--points: must be an integer {bound} (got {args.points})")
    return args.points


def range_option(args):
    """``--range-deg`` as radians, or None."""
    if args.range_deg is None:
        return None
    if not 0 < args.range_deg < 90:
        raise SymrepError(f"--range-deg: must be in (0, 90) degrees (got {args.range_deg})")
    return math.radians(args.range_deg)


def run_workspace(args):
    model = load_parallel_model(args)
    out = args.out if args.out is not None else OUT / model.name
    if model.kind == "platform_mechanism":
        from symrep.cli.platform_kinematics import run_platform_workspace

        return run_platform_workspace(args, model, out)
    if args.axes is not None:
        raise SymrepError(f"--axes: {model.name} (kind motion_simulator) maps roll and pitch only")
    from symrep.apps.motion_simulator.plots import plot_reference, plot_workspace
    from symrep.kinematics.workspace import workspace_map

    points = points_option(args)
    half = range_option(args)
    window = None if half is None else (-half, half)
    with progress_bar("workspace map", points) as advance:
        result = workspace_map(model, window, window, points, advance)
    written = [plot_workspace(result, model, out / f"{model.name}_workspace.png")]
    if result.reachable.all():
        written += plot_reference(model, out / f"{model.name}_fig4_reference.png",
                                  out / f"{model.name}_fig5_joints.png")
    else:
        stderr.print("[yellow]reference plots skipped: the design workspace is not fully reachable[/]")
    summary = {"model": model.name, "reachable_fraction": result.fraction,
               "roll_deg": [math.degrees(result.roll[0]), math.degrees(result.roll[-1])],
               "pitch_deg": [math.degrees(result.pitch[0]), math.degrees(result.pitch[-1])],
               "min_singularity_distance": (None if not result.reachable.any()
                                            else float(result.distance[result.reachable].min())),
               "failures": dict(result.failures), "files": [str(p) for p in written]}
    headline = (f"{model.name}: {100 * result.fraction:.1f} % of the grid reachable; min distance to a "
                f"singular set {summary['min_singularity_distance']}")
    return print_workspace(args, summary, headline, "unreachable at {count} poses: {key}")


def print_workspace(args, summary, headline, failure):
    """The workspace summary: the JSON document, or ``headline``, one line per failure
    (``failure`` formatted with ``key`` and ``count``) and the files written."""
    if args.json:
        print_json(summary)
        return 0
    stdout.print(headline, soft_wrap=True)
    for key, count in sorted(summary["failures"].items()):
        stdout.print("  " + failure.format(key=key, count=count))
    for path in summary["files"]:
        stdout.print(f"  wrote {path}")
    return 0

