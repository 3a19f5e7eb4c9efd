"""``symrep ik`` / ``fk`` / ``workspace`` for a model of kind ``platform_mechanism`` (parsing and
the motion_simulator kind: :mod:`symrep.cli.kinematics`).

The numbers come from :func:`symrep.kinematics.platform_ik.ik`,
:func:`symrep.runtime.platform_fk.fk` and :func:`symrep.runtime.platform_workspace.slice_map`;
this module only formats them.
"""

import math

from symrep.cli.kinematics import json_number, points_option, print_workspace, range_option
from symrep.cli.output import print_json, stdout, with_document
from symrep.errors import DomainError, SymrepError
from symrep.models.platform_mechanism import ANGLES

MAX_POINTS = 401    # slice_map's limit


def _leg_json(leg):
    record = leg.as_json()
    record["value"], record["margin"] = json_number(leg.value), json_number(leg.margin)
    return record


def _show(value, unit, degrees):
    if unit == "rad" and degrees:
        return f"{math.degrees(value):.9f} deg"
    return f"{value:.9f} {unit}"


def run_platform_ik(args, model, pose):
    """IK at ``pose`` (given coordinates, SI; the other free ones at home)."""
    from symrep.kinematics.platform_ik import ik, inverse_kinematics

    result = ik(model, pose)
    document = {"model": model.name, "pose": result.pose, "reachable": result.reachable,
                "legs": [_leg_json(leg) for leg in result.legs]}
    if not result.reachable:
        document["unreachable"] = [{"leg": leg.name, "condition": leg.condition, "margin": json_number(leg.margin)}
                                   for leg in result.legs if not leg.reachable]
        with_document(document, inverse_kinematics, model, pose)   # the DomainError naming each leg (exit 3)
    if args.json:
        print_json(document)
    if not args.json:
        for leg in result.legs:
            stdout.print(f"{leg.name} ({leg.type}): {_show(leg.value, leg.unit, args.degrees)} "
                         f"(margin {leg.margin:.6g})", soft_wrap=True)
    return 0


def run_platform_fk(args, model, q, guess):
    """FK for actuator values ``q`` (SI) from ``guess`` (free coordinates, SI) or home."""
    from symrep.runtime.platform_fk import fk

    result = fk(model, q, guess)
    if args.json:
        document = {"model": model.name, "actuators": list(q), **result.as_json()}
        document["residual"] = json_number(result.residual)
        print_json(document)
    if not result.converged:
        raise DomainError(f"forward kinematics of {model.name} did not converge: {result.reason} "
                          f"(after {result.iterations} iterations, residual {result.residual:.3g} m^2)")
    if not args.json:
        for c in model.free:
            stdout.print(f"{c} = {_show(result.pose[c], 'rad' if c in ANGLES else 'm', args.degrees)}")
        stdout.print(f"{result.iterations} Newton iterations, loop-closure residual {result.residual:.1e} m^2")
    return 0


def _axes(args, model):
    if args.axes is not None:
        axes = tuple(args.axes)
        bad = [a for a in axes if a not in model.free]
        if bad or axes[0] == axes[1]:
            raise SymrepError(f"--axes: must be two distinct free coordinates of {model.name} "
                              f"(free: {', '.join(model.free)}), got {' '.join(axes)}")
        return axes
    if len(model.free) < 2:
        raise SymrepError(f"model: a workspace map needs two free coordinates; {model.name} has "
                          f"{', '.join(model.free)}")
    return ("roll", "pitch") if {"roll", "pitch"} <= set(model.free) else model.free[:2]


def run_platform_workspace(args, model, out):
    """Slice map over two free coordinates (PNG) and its summary."""
    from symrep.runtime.platform_workspace import plot_slice, slice_map

    axes = _axes(args, model)
    points = points_option(args, MAX_POINTS)
    half = range_option(args)
    ranges = tuple((-half, half) if half is not None and a in ANGLES else model.range_of(a) for a in axes)
    result = slice_map(model, axes, ranges, None, points)
    written = [plot_slice(result, out / f"{model.name}_workspace_{axes[0]}_{axes[1]}.png")]
    measure = None if not result.reachable.any() else float(result.measure[result.reachable].min())
    summary = {"model": model.name, "axes": list(axes), "ranges": [list(map(float, r)) for r in ranges],
               "points": points, "fixed": {c: float(v) for c, v in result.fixed.items() if c not in axes},
               "reachable_fraction": result.fraction, "min_singularity_measure": measure,
               "failures": dict(result.failures), "files": [str(p) for p in written]}
    headline = (f"{model.name}: {100 * result.fraction:.1f} % of the {axes[0]} x {axes[1]} grid reachable; "
                f"min singularity measure {measure}")
    return print_workspace(args, summary, headline, "leg {key} unreachable at {count} poses")
