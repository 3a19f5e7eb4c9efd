"""URDF to a serial-chain model, read by pinocchio's parser (``pinocchio.buildModelFromUrdf``).

Fixed joints are merged into their parent body by pinocchio; joints off the path to the chosen tip
frame, and any joint named in ``locks``, are locked (``pinocchio.buildReducedModel``) at the given
value or at 0. What remains must be a chain (each joint the child of the previous one) of revolute,
continuous or prismatic joints; a branching tree is refused with the joints that branch. Joint
placements, axes, link inertias and the URDF's ``<dynamics friction damping>`` come from
pinocchio's model; gravity defaults to pinocchio's (0, 0, -9.81) m/s^2.

URDFs often print pi/2 to 11 digits (``1.57079632679``, 4.9e-12 rad short); unless
``exact_angles=False``, roll-pitch-yaw angles within :data:`ANGLE_ROUNDING` of a multiple of pi/2
are rounded to it, so that the derivation prunes the resulting zeros. The model then differs from
the URDF by at most that angle (the re-import test measures it); the generated code is checked
against pinocchio on the rounded model.
"""

import re
from pathlib import Path

import numpy as np

from symrep.errors import ModelError
from symrep.models.placements import rpy_of

ANGLE_ROUNDING = 1e-9     # rad

_REVOLUTE = {"JointModelRX": (1, 0, 0), "JointModelRY": (0, 1, 0), "JointModelRZ": (0, 0, 1),
             "JointModelRUBX": (1, 0, 0), "JointModelRUBY": (0, 1, 0), "JointModelRUBZ": (0, 0, 1)}
_PRISMATIC = {"JointModelPX": (1, 0, 0), "JointModelPY": (0, 1, 0), "JointModelPZ": (0, 0, 1)}
_UNALIGNED = {"JointModelRevoluteUnaligned": "revolute", "JointModelRevoluteUnboundedUnaligned": "continuous",
              "JointModelPrismaticUnaligned": "prismatic"}


def _identifier(name):
    """A C identifier from a URDF robot name (``ur5 robot`` -> ``ur5_robot``)."""
    cleaned = re.sub(r"[^A-Za-z0-9_]", "_", name).strip("_") or "robot"
    return cleaned if cleaned[0].isalpha() else f"robot_{cleaned}"


def _joint_kind(jmodel, name, path):
    short = jmodel.shortname()
    if short in _REVOLUTE:
        return ("continuous" if "RUB" in short else "revolute"), _REVOLUTE[short]
    if short in _PRISMATIC:
        return "prismatic", _PRISMATIC[short]
    if short in _UNALIGNED:
        axis = np.asarray(jmodel.extract().axis, float)
        return _UNALIGNED[short], tuple(float(a) for a in axis / np.linalg.norm(axis))
    raise ModelError(f"urdf joint '{name}'", "must be revolute, continuous, prismatic or fixed "
                     f"(pinocchio reads it as {short}); lock it with --lock", None, path)


def _reduced(model, tip, locks, path):
    """``(reduced model, tip frame name)`` with off-path and requested joints locked."""
    import pinocchio as pin

    names = list(model.names)
    for joint in locks:
        if joint not in names[1:]:
            raise ModelError("--lock", f"must name a joint of the URDF, one of {names[1:]}", joint, path)
    if tip is not None:
        if not model.existFrame(tip):
            raise ModelError("--tip", "must name a frame (link or joint) of the URDF", tip, path)
        support = set(model.supports[model.frames[model.getFrameId(tip)].parentJoint])
        off_path = [j for j in range(1, model.njoints) if j not in support]
    else:
        off_path = []
    locked = sorted(set(off_path) | {names.index(j) for j in locks})
    if not locked:
        return model, tip
    q_ref = pin.neutral(model)
    for j in locked:
        if model.nqs[j] != 1 and names[j] in locks:
            raise ModelError("--lock", "can only set a 1-coordinate joint", names[j], path)
        if names[j] in locks:
            q_ref[model.idx_qs[j]] = locks[names[j]]
    return pin.buildReducedModel(model, locked, q_ref), tip


def _rounded(rpy, exact_angles):
    """Angles within ANGLE_ROUNDING of a multiple of pi/2 set to it (see the module docstring)."""
    if not exact_angles:
        return [float(a) for a in rpy]
    result = []
    for angle in rpy:
        k = round(angle / (np.pi / 2))
        result.append(float(k * (np.pi / 2)) if abs(angle - k * np.pi / 2) < ANGLE_ROUNDING else float(angle))
    return result


def _default_tip(model):
    last = model.njoints - 1
    bodies = [f.name for f in model.frames if f.parentJoint == last and str(f.type).endswith("BODY")]
    return bodies[-1] if bodies else model.names[last]


def urdf_document(path, tip=None, locks=None, name=None, gravity=None, exact_angles=True):
    """The model document (as a TOML file would parse) of the chain in a URDF.

    Parameters
    ----------
    path : str or Path
    tip : str, optional
        End-effector frame; joints not moving it are locked. Default: the last body of the chain.
    locks : dict, optional
        Joint name -> value (rad or m) to lock it at.
    name : str, optional
        Model name (a C identifier); default from the URDF's robot name.
    gravity : sequence of 3 floats, optional
        Default pinocchio's (0, 0, -9.81) m/s^2.
    exact_angles : bool
        Round near-multiples of pi/2 (module docstring).
    """
    import pinocchio as pin

    from symrep.models.loading import MAX_FILE_BYTES

    path = Path(path)
    if not path.is_file():
        raise ModelError("urdf", "must be an existing URDF file", str(path))
    if path.stat().st_size > MAX_FILE_BYTES:
        raise ModelError("file", f"must be at most {MAX_FILE_BYTES} bytes", None, str(path))
    try:
        full = pin.buildModelFromUrdf(str(path))
    except Exception as exc:   # pinocchio raises ValueError/RuntimeError on malformed URDF
        reason = " ".join(str(exc).split())[:300]
        raise ModelError("urdf", f"must be a URDF pinocchio can read ({reason})", None, str(path)) from None
    model, tip = _reduced(full, tip, dict(locks or {}), str(path))
    for j in range(2, model.njoints):
        if model.parents[j] != j - 1:
            siblings = [model.names[k] for k in range(1, model.njoints) if model.parents[k] == model.parents[j]]
            raise ModelError("urdf", "must describe a serial chain: joints "
                             f"{siblings} branch from '{model.names[model.parents[j]]}'; choose a "
                             "sub-chain with --tip FRAME or lock joints with --lock JOINT=VALUE", None, str(path))
    if model.njoints < 2:
        raise ModelError("urdf", "must have at least one moving joint on the chain", None, str(path))
    tip = tip or _default_tip(model)
    joints = []
    for j in range(1, model.njoints):
        jtype, axis = _joint_kind(model.joints[j], model.names[j], str(path))
        placement, inertia, iv = model.jointPlacements[j], model.inertias[j], model.idx_vs[j]
        joints.append({
            "name": model.names[j], "type": jtype,
            "origin_xyz": [float(x) for x in placement.translation],
            "origin_rpy": _rounded(rpy_of(placement.rotation), exact_angles), "axis": list(axis),
            "link": {"mass": float(inertia.mass), "com": [float(x) for x in inertia.lever],
                     "inertia": [[float(x) for x in row] for row in inertia.inertia]},
            "friction": {"coulomb": float(model.friction[iv]), "viscous": float(model.damping[iv])},
            "drive": {"rotor_inertia": float(model.armature[iv]), "gear_ratio": 1.0},
        })
    frame = model.frames[model.getFrameId(tip)]
    document = {
        "model": {"name": _identifier(name or model.name), "kind": "serial_chain",
                  "description": f"{model.name} ({len(joints)} joints, tip {tip}) imported from URDF",
                  "source": f"URDF {path.name}, read by pinocchio {pin.__version__}"
                            + (f"; angles within {ANGLE_ROUNDING:g} rad of k pi/2 rounded" if exact_angles else ""),
                  "gravity": [float(g) for g in (gravity if gravity is not None else model.gravity.linear)]},
        "joints": joints,
        "frames": [{"name": _identifier(tip), "joint": model.names[frame.parentJoint],
                    "origin_xyz": [float(x) for x in frame.placement.translation],
                    "origin_rpy": _rounded(rpy_of(frame.placement.rotation), exact_angles)}],
    }
    return document


def load_urdf(path, **options):
    """A validated :class:`~symrep.models.serial_chain.SerialChain` from a URDF file."""
    from symrep.models.serial_chain import parse_serial_chain

    return parse_serial_chain(urdf_document(path, **options), str(path))
