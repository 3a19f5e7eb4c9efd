"""Platform-type parallel mechanisms as data: a moving platform driven by legs from a fixed base.

The model kind ``platform_mechanism`` covers Stewart-Gough hexapods (six prismatic UPS/SPS legs),
rotary hexapods (six RSS crank-rod legs) and 2- or 3-DOF platforms on a central passive joint
(Hong's simulator: a universal joint and two RSS legs). Frames: the base frame (fixed, ``base``
points) and the platform frame (moving, ``platform`` points), coincident at the home pose with all
coordinates zero. The pose is ``(x, y, z, roll, pitch, yaw)``: the platform origin in the base
frame (m) and the platform orientation (rad) in the named ``angle_convention``:

* ``"xyz"``: ``R = R_x(roll) R_y(pitch) R_z(yaw)`` (intrinsic x, y', z''; Hong's (1) with yaw = 0);
* ``"zyx"``: ``R = R_z(yaw) R_y(pitch) R_x(roll)`` (intrinsic z, y', x'': the aerospace angles).

Any subset of the six coordinates may be free (listed in ``pose.free``, canonical order x, y, z,
roll, pitch, yaw); the others are fixed at their ``pose.home`` value. A central joint at the
platform origin (``central_joint.type``) fixes the translation: ``universal`` leaves roll and
pitch free (requires ``xyz``: first axis x fixed, second axis y moving), ``spherical`` leaves the
three angles free. There is one actuated leg per free coordinate.

Leg types (``legs[].type``):

* ``UPS`` / ``SPS``: prismatic, actuated length ``l = |C - A|`` between the base joint A and the
  platform joint C, within ``stroke = [l_min, l_max]`` (m).
* ``RSS``: a motor at A (revolute, unit ``motor_axis`` k) turns a crank of length ``crank_length``
  from its zero direction ``crank_zero`` u0 (perpendicular to k) by the crank angle theta about k:
  ``B = A + r (cos theta u0 + sin theta (k x u0))``; a rod of length ``rod_length`` joins B to C
  through spherical joints. ``branch`` (+1 / -1) selects one of the two crank angles of a pose
  (the sign of the acos term of the IK); ``angle_center_deg`` places the 360 deg range reported.
"""

import math
from dataclasses import dataclass

import numpy as np

from symrep.errors import ModelError
from symrep.models import fields
from symrep.models.friction import Friction
from symrep.models.transmission_field import KEYS as TRANSMISSION_KEYS
from symrep.models.transmission_field import parse_transmission, refuse_unknown

POSE_COORDINATES = ("x", "y", "z", "roll", "pitch", "yaw")
ANGLES = ("roll", "pitch", "yaw")
CONVENTIONS = {"xyz": "R = R_x(roll) R_y(pitch) R_z(yaw)", "zyx": "R = R_z(yaw) R_y(pitch) R_x(roll)"}
CENTRAL_JOINTS = {"universal": ("roll", "pitch"), "spherical": ("roll", "pitch", "yaw")}
LEG_TYPES = ("UPS", "SPS", "RSS")
MAX_LENGTH = 100.0          # m: bound on every coordinate and length (a typo guard)
MAX_MASS = 1e6              # kg
ORTHOGONALITY = 1e-9        # |cos| between motor_axis and crank_zero


HOME_KEYS = ("x", "y", "z", "roll_deg", "pitch_deg", "yaw_deg")
# table -> keys it may hold (refused otherwise, with a suggestion from VOCABULARY); pose.range
# takes the keys of the free coordinates only (x, ..., roll_deg, ...)
KEYS = {
    "": ("model", "pose", "central_joint", "platform", "legs"),
    "model": ("name", "kind", "description", "source", "gravity"),
    "pose": ("free", "angle_convention", "home", "range"),
    "pose.home": HOME_KEYS,
    "central_joint": ("type",),
    "platform": ("mass", "com", "inertia"),
    "legs[] prismatic": ("name", "type", "base", "platform", "stroke", "body", "friction", "transmission"),
    "legs[] rotary": ("name", "type", "base", "platform", "motor_axis", "crank_zero", "crank_length",
                      "rod_length", "branch", "angle_center_deg", "body", "friction", "transmission"),
    "legs[].body prismatic": ("lower_mass", "lower_com", "upper_mass", "upper_com"),
    "legs[].body rotary": ("crank_inertia", "crank_mass", "crank_com", "rod_mass", "rod_com", "rod_inertia"),
    "legs[].friction": ("coulomb", "viscous"),
    "legs[].transmission": TRANSMISSION_KEYS,
}
VOCABULARY = tuple(k for keys in KEYS.values() for k in keys)


def _known(table, table_name, path, source):
    refuse_unknown(table, KEYS[table_name], path, source, VOCABULARY)


@dataclass(frozen=True)
class PrismaticLeg:
    """UPS/SPS leg: base joint ``base`` (m, base frame), platform joint ``platform`` (m, platform
    frame), stroke (m). Inertia (point masses on the leg axis, see docs/parallel_mechanisms.md):
    the cylinder ``lower_mass`` at ``lower_com`` from A, the piston ``upper_mass`` at ``upper_com``
    from C (kg, m)."""

    name: str
    type: str
    base: tuple
    platform: tuple
    stroke: tuple
    lower_mass: float
    lower_com: float
    upper_mass: float
    upper_com: float
    friction: Friction
    transmission: object


@dataclass(frozen=True)
class RotaryLeg:
    """RSS leg: motor at ``base``, unit ``motor_axis``, unit ``crank_zero`` (both base frame,
    normalised on load), crank and rod lengths (m), platform joint ``platform``; ``branch``;
    ``angle_center`` (rad). Inertia: crank about the motor axis ``crank_inertia`` (kg m^2, rotor
    excluded when a transmission is given), ``crank_mass`` at ``crank_com`` from A; rod
    ``rod_mass`` at ``rod_com`` from B with transverse inertia ``rod_inertia`` about its centre."""

    name: str
    type: str
    base: tuple
    platform: tuple
    motor_axis: tuple
    crank_zero: tuple
    crank_length: float
    rod_length: float
    branch: int
    angle_center: float
    angle_center_deg: float
    crank_inertia: float
    crank_mass: float
    crank_com: float
    rod_mass: float
    rod_com: float
    rod_inertia: float
    friction: Friction
    transmission: object


@dataclass(frozen=True)
class RigidBody:
    """The platform with its payload: mass (kg), centre of mass (m) and inertia about it (kg m^2),
    platform frame."""

    mass: float
    com: tuple
    inertia: tuple


@dataclass(frozen=True)
class PlatformMechanism:
    """A validated platform mechanism (see the module docstring).

    ``home`` holds all six coordinates in SI (m, rad), canonical order; ``ranges`` the declared
    ``(low, high)`` (m, rad) of each free coordinate in the order of ``free``: the pose range the
    proofs and maps cover. ``home_of`` / ``range_of`` look them up by name.
    """

    kind = "platform_mechanism"  # class attribute, not a field: the [model] kind this parser reads
    name: str
    description: str
    source: str
    gravity: tuple
    free: tuple
    convention: str
    home: dict
    ranges: dict
    central_joint: str
    platform: RigidBody
    legs: tuple
    path: str

    def home_of(self, coordinate):
        """Home value of a pose coordinate (m or rad)."""
        return self.home[POSE_COORDINATES.index(coordinate)]

    def range_of(self, coordinate):
        """Declared ``(low, high)`` of a free coordinate (m or rad)."""
        return self.ranges[self.free.index(coordinate)]

    @property
    def dof(self):
        """Number of free pose coordinates (= number of legs)."""
        return len(self.free)


def _number(table, key, path, source, low=None, high=None, strict_low=False, default=None):
    if default is not None and key not in table:
        return default
    value = fields.number(fields.require(table, key, f"{path}.{key}", source), f"{path}.{key}", source=source)
    bad_low = low is not None and (value <= low if strict_low else value < low)
    if bad_low or (high is not None and value > high):
        lo = "-inf" if low is None else f"{low:g}"
        bracket = "(" if strict_low or low is None else "["
        raise ModelError(f"{path}.{key}", f"must be a finite number in {bracket}{lo}, "
                         f"{'inf' if high is None else f'{high:g}'}]", value, source)
    return value


def _vector(table, key, path, source, bound=MAX_LENGTH):
    return fields.vector(fields.require(table, key, f"{path}.{key}", source), f"{path}.{key}", 3, source,
                         maximum=bound)


def _table(document, key, path, source, optional=False):
    if optional and key not in document:
        return None
    value = fields.require(document, key, path, source)
    if not isinstance(value, dict):
        raise ModelError(path, "must be a table", value, source)
    return value


def _unit(vector, path, source):
    norm = math.sqrt(sum(v * v for v in vector))
    if not norm > 1e-9:
        raise ModelError(path, "must be a non-zero vector (it is normalised on load)", list(vector), source)
    return tuple(v / norm for v in vector)


def _friction(table, path, source):
    if table is None:
        return Friction(0.0, 0.0)
    _known(table, "legs[].friction", path, source)
    return Friction(_number(table, "coulomb", path, source, 0.0, 1e6),
                    _number(table, "viscous", path, source, 0.0, 1e6))


def _prismatic(table, path, source, kind):
    _known(table, "legs[] prismatic", path, source)
    stroke = fields.vector(fields.require(table, "stroke", f"{path}.stroke", source), f"{path}.stroke", 2, source)
    if not 0.0 < stroke[0] < stroke[1] <= MAX_LENGTH:
        raise ModelError(f"{path}.stroke", f"must be [l_min, l_max] metres with 0 < l_min < l_max <= {MAX_LENGTH:g}",
                         list(stroke), source)
    body = _table(table, "body", f"{path}.body", source, optional=True) or {}
    _known(body, "legs[].body prismatic", f"{path}.body", source)
    b = f"{path}.body"
    leg = PrismaticLeg(
        name=_name(table, path, source), type=kind,
        base=_vector(table, "base", path, source), platform=_vector(table, "platform", path, source),
        stroke=stroke,
        lower_mass=_number(body, "lower_mass", b, source, 0.0, MAX_MASS, default=0.0),
        lower_com=_number(body, "lower_com", b, source, 0.0, stroke[0], default=0.0),
        upper_mass=_number(body, "upper_mass", b, source, 0.0, MAX_MASS, default=0.0),
        upper_com=_number(body, "upper_com", b, source, 0.0, stroke[0], default=0.0),
        friction=_friction(_table(table, "friction", f"{path}.friction", source, optional=True),
                           f"{path}.friction", source),
        transmission=parse_transmission(_table(table, "transmission", f"{path}.transmission", source,
                                               optional=True), f"{path}.transmission", source))
    return leg


def _rotary(table, path, source):
    _known(table, "legs[] rotary", path, source)
    axis = _unit(_vector(table, "motor_axis", path, source), f"{path}.motor_axis", source)
    zero = _unit(_vector(table, "crank_zero", path, source), f"{path}.crank_zero", source)
    if abs(float(np.dot(axis, zero))) > ORTHOGONALITY:
        raise ModelError(f"{path}.crank_zero", f"must be perpendicular to motor_axis (|cos| <= {ORTHOGONALITY:g})",
                         list(zero), source)
    branch = fields.require(table, "branch", f"{path}.branch", source)
    if isinstance(branch, bool) or branch not in (1, -1):
        raise ModelError(f"{path}.branch", "must be 1 or -1 (sign of the acos term of the crank angle)", branch,
                         source)
    crank = _number(table, "crank_length", path, source, 0.0, MAX_LENGTH, strict_low=True)
    rod = _number(table, "rod_length", path, source, 0.0, MAX_LENGTH, strict_low=True)
    center = _number(table, "angle_center_deg", path, source, -360.0, 360.0, default=0.0)
    body = _table(table, "body", f"{path}.body", source, optional=True) or {}
    _known(body, "legs[].body rotary", f"{path}.body", source)
    b = f"{path}.body"
    crank_mass = _number(body, "crank_mass", b, source, 0.0, MAX_MASS, default=0.0)
    crank_com = _number(body, "crank_com", b, source, 0.0, crank, default=0.0)
    crank_inertia = _number(body, "crank_inertia", b, source, 0.0, 1e6, default=0.0)
    if crank_inertia < crank_mass * crank_com**2 * (1 - 1e-12):
        raise ModelError(f"{b}.crank_inertia", f"must be >= crank_mass * crank_com^2 = "
                         f"{crank_mass * crank_com**2:g} kg m^2 (it is about the motor axis)", crank_inertia, source)
    transmission = parse_transmission(_table(table, "transmission", f"{path}.transmission", source, optional=True),
                                      f"{path}.transmission", source)
    if transmission is None and not crank_inertia > 0.0:
        raise ModelError(f"{b}.crank_inertia", "must be > 0 for a direct drive (it includes the rotor)",
                         crank_inertia, source)
    return RotaryLeg(
        name=_name(table, path, source), type="RSS",
        base=_vector(table, "base", path, source), platform=_vector(table, "platform", path, source),
        motor_axis=axis, crank_zero=zero, crank_length=crank, rod_length=rod, branch=int(branch),
        angle_center=math.radians(center), angle_center_deg=center, crank_inertia=crank_inertia, crank_mass=crank_mass,
        crank_com=crank_com,
        rod_mass=_number(body, "rod_mass", b, source, 0.0, MAX_MASS, default=0.0),
        rod_com=_number(body, "rod_com", b, source, 0.0, rod, default=0.0),
        rod_inertia=_number(body, "rod_inertia", b, source, 0.0, 1e6, default=0.0),
        friction=_friction(_table(table, "friction", f"{path}.friction", source, optional=True),
                           f"{path}.friction", source),
        transmission=transmission)


def _name(table, path, source):
    # model and leg names become parts of C identifiers
    return fields.identifier(fields.require(table, "name", f"{path}.name", source), f"{path}.name", source)


def _leg(table, path, source):
    if not isinstance(table, dict):
        raise ModelError(path, "must be a table", table, source)
    kind = fields.require(table, "type", f"{path}.type", source)
    if not isinstance(kind, str) or kind not in LEG_TYPES:
        raise ModelError(f"{path}.type", f"must be one of {list(LEG_TYPES)}", kind, source)
    return _rotary(table, path, source) if kind == "RSS" else _prismatic(table, path, source, kind)


def _pose(document, source):
    pose = _table(document, "pose", "pose", source)
    _known(pose, "pose", "pose", source)
    free = fields.require(pose, "free", "pose.free", source)
    if (not isinstance(free, list) or not free or any(c not in POSE_COORDINATES for c in free)
            or len(set(free)) != len(free)):
        raise ModelError("pose.free", f"must be a non-empty list of distinct names from {list(POSE_COORDINATES)}",
                         free, source)
    free = tuple(c for c in POSE_COORDINATES if c in free)          # canonical order
    convention = fields.require(pose, "angle_convention", "pose.angle_convention", source)
    if not isinstance(convention, str) or convention not in CONVENTIONS:
        raise ModelError("pose.angle_convention", f"must be one of {sorted(CONVENTIONS)} ({CONVENTIONS})",
                         convention, source)
    home_keys = HOME_KEYS
    home_table = _table(pose, "home", "pose.home", source, optional=True) or {}
    _known(home_table, "pose.home", "pose.home", source)
    home = {}
    for coordinate, key in zip(POSE_COORDINATES, home_keys):
        if coordinate in ANGLES:
            home[coordinate] = math.radians(_number(home_table, key, "pose.home", source, -180.0, 180.0, default=0.0))
        else:
            home[coordinate] = _number(home_table, key, "pose.home", source, -MAX_LENGTH, MAX_LENGTH, default=0.0)
    range_table = _table(pose, "range", "pose.range", source)
    keys = {c: (f"{c}_deg" if c in ANGLES else c) for c in free}
    refuse_unknown(range_table, tuple(keys.values()), "pose.range", source, VOCABULARY + HOME_KEYS)
    ranges = {}
    for coordinate, key in keys.items():
        value = fields.vector(fields.require(range_table, key, f"pose.range.{key}", source), f"pose.range.{key}", 2,
                              source)
        limit = 90.0 if coordinate in ANGLES else MAX_LENGTH
        unit = "degrees" if coordinate in ANGLES else "metres"
        if not -limit < value[0] < value[1] < limit:
            rule = f"must be [low, high] {unit} with -{limit:g} < low < high < {limit:g}"
            raise ModelError(f"pose.range.{key}", rule, list(value), source)
        low, high = (math.radians(v) for v in value) if coordinate in ANGLES else value
        if not low <= home[coordinate] <= high:
            raise ModelError(f"pose.range.{key}", "must contain the home pose value", list(value), source)
        ranges[coordinate] = (low, high)
    return free, convention, home, ranges


def _central_joint(document, free, convention, home, source):
    central = _table(document, "central_joint", "central_joint", source, optional=True)
    if central is None:
        return None
    _known(central, "central_joint", "central_joint", source)
    joint = fields.require(central, "type", "central_joint.type", source)
    if not isinstance(joint, str) or joint not in CENTRAL_JOINTS:
        raise ModelError("central_joint.type", f"must be one of {sorted(CENTRAL_JOINTS)}", joint, source)
    if free is None:            # pose invalid (recorded): the cross-field rules cannot be checked
        return joint
    if free != CENTRAL_JOINTS[joint]:
        raise ModelError("pose.free", f"must be exactly {list(CENTRAL_JOINTS[joint])} with a {joint} central "
                         "joint (it fixes the other coordinates)", list(free), source)
    if joint == "universal" and (convention != "xyz" or home["yaw"] != 0.0):
        raise ModelError("pose.angle_convention", "must be 'xyz' with home yaw_deg = 0 for a universal joint "
                         "(axis x fixed, then axis y moving: R = R_x(roll) R_y(pitch))", convention, source)
    return joint


def _platform(document, source):
    platform_table = _table(document, "platform", "platform", source)
    _known(platform_table, "platform", "platform", source)
    problems = fields.Problems(source)
    mass = problems.attempt(_number, platform_table, "mass", "platform", source, 0.0, MAX_MASS, strict_low=True)
    com = problems.attempt(_vector, platform_table, "com", "platform", source)
    inertia = problems.get(platform_table, "inertia", "platform.inertia", fields.inertia_tensor)
    problems.raise_if_any()
    return RigidBody(mass=mass, com=com, inertia=inertia)


def _legs(problems, document, free, source):
    """The legs (None when any is invalid; every leg's first problem recorded)."""
    legs_table = problems.attempt(fields.require, document, "legs", "legs", source)
    if legs_table is None:
        return None
    count = len(free) if free is not None else None
    if not isinstance(legs_table, list) or (count is not None and len(legs_table) != count):
        expected = f"exactly {count}" if count is not None else "one per free pose coordinate:"
        problems.add(ModelError("legs", f"must be an array of {expected} tables ([[legs]]), one per free pose "
                                f"coordinate {list(free or ())}", legs_table if not isinstance(legs_table, list)
                                else f"{len(legs_table)} legs", source))
        return None
    legs = [problems.attempt(_leg, t, f"legs[{i}]", source) for i, t in enumerate(legs_table)]
    if any(leg is None for leg in legs):
        return None
    names = [leg.name for leg in legs]
    if len(set(names)) != len(names):
        problems.add(ModelError("legs[].name", "must be unique", names, source))
        return None
    return tuple(legs)


def parse_platform_mechanism(document, source):
    """Build a :class:`PlatformMechanism` from a parsed TOML document, validating every field.

    Each section (``model``, ``pose``, ``central_joint``, ``platform``, every leg) is validated on
    its own, so one load reports the first problem of each (within a section, the first).

    Raises
    ------
    ModelError
        Carrying every problem found (``errors``), up to :data:`symrep.models.fields.LIMIT`.
    """
    source = str(source)
    problems = fields.Problems(source)
    problems.keys(document, KEYS[""], "", VOCABULARY)
    model = problems.attempt(_table, document, "model", "model", source)
    name = description = origin = gravity = None
    if model is not None:
        problems.keys(model, KEYS["model"], "model", VOCABULARY)
        name = problems.attempt(_name, model, "model", source)
        description = problems.get(model, "description", "model.description", fields.text)
        origin = problems.get(model, "source", "model.source", fields.text)
        gravity = problems.attempt(_vector, model, "gravity", "model", source, bound=100.0)
    free, convention, home, ranges = problems.attempt(_pose, document, source) or (None,) * 4
    joint = problems.attempt(_central_joint, document, free, convention, home, source)
    platform = problems.attempt(_platform, document, source)
    legs = _legs(problems, document, free, source)
    problems.raise_if_any()
    return PlatformMechanism(
        name=name, description=description, source=origin, gravity=gravity,
        free=free, convention=convention, home=tuple(home[c] for c in POSE_COORDINATES),
        ranges=tuple(ranges[c] for c in free), central_joint=joint, platform=platform,
        legs=legs, path=source)
