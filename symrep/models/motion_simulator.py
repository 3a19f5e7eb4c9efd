"""The 2-DOF parallel motion simulator of Hong (2007), parsed and validated from TOML.

A moving frame (link 5) sits on a universal joint at O over the fixed frame and is driven by two
revolute-spherical-spherical legs. Leg ``i`` has its motor (revolute joint, axis parallel to y) at
``A_i`` (``a_i`` in the fixed frame alpha), a crank ``A_iB_i`` of length ``m``, a rod ``B_iC_i``
of length ``n`` and its upper spherical joint at ``C_i`` (``c_i`` in the moving frame beta).
Eqs. (1)-(5) of the paper; the branch (assembly mode) of each leg is the sign of theta_2i in (8).
"""

import math
from dataclasses import dataclass

from symrep.errors import ModelError
from symrep.models import fields
from symrep.models.friction import Friction


@dataclass(frozen=True)
class Crank:
    """Crank A_iB_i with the motor rotor: inertia about the motor axis (kg m^2, reflected rotor
    included), mass (kg) and centre of mass at ``com`` metres from A_i along the crank."""

    inertia: float
    mass: float
    com: float


@dataclass(frozen=True)
class Rod:
    """Rod B_iC_i (axisymmetric): mass (kg), centre of mass ``com`` metres from B_i along the rod,
    transverse inertia about the centre of mass (kg m^2) and axial inertia (kg m^2; the spin about
    the rod axis is decoupled and does not enter the reduced dynamics)."""

    mass: float
    com: float
    transverse_inertia: float
    axial_inertia: float


@dataclass(frozen=True)
class Leg:
    """One revolute-spherical-spherical leg: ``c`` in the moving frame, ``a`` in the fixed frame
    (m, eq. (20)), ``branch`` = +1 or -1 selects theta_2i = branch * acos(delta) in (8);
    the motor angle theta_1i of (11) is reported in (center - 180, center + 180] degrees, so that
    it is continuous over the workspace (the atan2 cut placed opposite the crank)."""

    name: str
    c: tuple
    a: tuple
    branch: int
    theta1_center_deg: float
    crank: Crank
    rod: Rod
    friction: Friction


@dataclass(frozen=True)
class Platform:
    """Moving frame with its payload as one rigid body: mass (kg), centre of mass (m, moving
    frame beta) and inertia about the centre of mass (kg m^2, beta axes)."""

    mass: float
    com: tuple
    inertia: tuple


@dataclass(frozen=True)
class Reference:
    """The reference motion of the platform (optional ``[reference]`` table): roll and pitch
    waypoints (rad) joined by quintic segments of ``segments`` seconds, then held until
    ``duration`` seconds (:mod:`symrep.kinematics.trajectories`)."""

    roll: tuple
    pitch: tuple
    segments: tuple
    duration: float


@dataclass(frozen=True)
class MotionSimulator:
    """The motion simulator: geometry (eq. (20)), crank length m, rod length n, two legs, the
    platform and the design workspace (roll and pitch ranges, radians)."""

    kind = "motion_simulator"  # class attribute, not a field: the [model] kind this parser reads
    name: str
    description: str
    source: str
    gravity: tuple
    m: float
    n: float
    legs: tuple
    platform: Platform
    roll_range: tuple
    pitch_range: tuple
    path: str
    reference: "Reference" = None


MAX_GRAVITY = 1e3        # m/s^2, |g_i|
MAX_LENGTH = 1e3         # m: crank and rod lengths, |a_i|, |c_i|, centres of mass

# table -> keys it may hold (refused otherwise, with a suggestion from VOCABULARY)
KEYS = {
    "": ("model", "geometry", "legs", "platform", "workspace", "reference"),
    "model": ("name", "kind", "description", "source", "gravity"),
    "geometry": ("crank_length", "rod_length"),
    "legs[]": ("name", "c", "a", "branch", "theta1_center_deg", "crank", "rod", "friction"),
    "legs[].crank": ("inertia", "mass", "com"),
    "legs[].rod": ("mass", "com", "transverse_inertia", "axial_inertia"),
    "legs[].friction": ("coulomb", "viscous"),
    "platform": ("mass", "com", "inertia"),
    "workspace": ("roll_deg", "pitch_deg"),
    "reference": ("roll_deg", "pitch_deg", "segments_s", "duration_s"),
}
MAX_SEGMENTS = 100       # quintic segments of a reference
MAX_DURATION = 1e4       # s, a reference's length
VOCABULARY = tuple(k for keys in KEYS.values() for k in keys)


def _branch(value, path, source):
    if isinstance(value, bool) or value not in (1, -1):
        raise ModelError(path, "must be 1 or -1 (sign of theta_2 = +-acos(delta), eq. (8))", value, source)
    return int(value)


def _leg(problems, table, path):
    """One [[legs]] entry, or None (its problems recorded)."""
    if not isinstance(table, dict):
        problems.add(ModelError(path, "must be a table", table, problems.source))
        return None
    problems.keys(table, KEYS["legs[]"], path, VOCABULARY)
    get, number = problems.get, fields.number
    crank = problems.table(table, "crank", f"{path}.crank", KEYS["legs[].crank"], VOCABULARY)
    rod = problems.table(table, "rod", f"{path}.rod", KEYS["legs[].rod"], VOCABULARY)
    friction = problems.table(table, "friction", f"{path}.friction", KEYS["legs[].friction"], VOCABULARY)
    p, r, f = f"{path}.crank", f"{path}.rod", f"{path}.friction"
    v = dict(
        name=get(table, "name", f"{path}.name", fields.text),
        c=get(table, "c", f"{path}.c", fields.vector, 3, maximum=MAX_LENGTH),
        a=get(table, "a", f"{path}.a", fields.vector, 3, maximum=MAX_LENGTH),
        branch=get(table, "branch", f"{path}.branch", _branch),
        theta1_center_deg=get(table, "theta1_center_deg", f"{path}.theta1_center_deg", number,
                              minimum=-360.0, maximum=360.0),
        crank_inertia=get(crank, "inertia", f"{p}.inertia", number, minimum=0.0, strict=True),
        crank_mass=get(crank, "mass", f"{p}.mass", number, minimum=0.0),
        crank_com=get(crank, "com", f"{p}.com", number, minimum=0.0, maximum=MAX_LENGTH),
        rod_mass=get(rod, "mass", f"{r}.mass", number, minimum=0.0),
        rod_com=get(rod, "com", f"{r}.com", number, minimum=0.0, maximum=MAX_LENGTH),
        transverse=get(rod, "transverse_inertia", f"{r}.transverse_inertia", number, minimum=0.0),
        axial=get(rod, "axial_inertia", f"{r}.axial_inertia", number, minimum=0.0, strict=True),
        coulomb=get(friction, "coulomb", f"{f}.coulomb", number, minimum=0.0),
        viscous=get(friction, "viscous", f"{f}.viscous", number, minimum=0.0),
    )
    if any(value is None for value in v.values()):
        return None
    return Leg(name=v["name"], c=v["c"], a=v["a"], branch=v["branch"],
               theta1_center_deg=v["theta1_center_deg"],
               crank=Crank(v["crank_inertia"], v["crank_mass"], v["crank_com"]),
               rod=Rod(v["rod_mass"], v["rod_com"], v["transverse"], v["axial"]),
               friction=Friction(v["coulomb"], v["viscous"]))


def _range_deg(value, path, source):
    value = fields.vector(value, path, 2, source)
    if not -90.0 < value[0] < value[1] < 90.0:
        raise ModelError(path, "must be [low, high] degrees with -90 < low < high < 90", list(value), source)
    return value


def _series(value, path, low, high, unit, length=None, source=None):
    """A list of 1..MAX_SEGMENTS + 1 numbers in (low, high) (``unit`` names them)."""
    sizes = f"{length}" if length is not None else f"1 to {MAX_SEGMENTS + 1}"
    if (not isinstance(value, list) or not 1 <= len(value) <= MAX_SEGMENTS + 1
            or (length is not None and len(value) != length)):
        raise ModelError(path, f"must be a list of {sizes} numbers ({unit})", value, source)
    return tuple(fields.number(x, f"{path}[{i}]", minimum=low, strict=True, maximum=high, source=source)
                 for i, x in enumerate(value))


def _reference(problems, document):
    """The optional ``[reference]`` table (None when absent)."""
    if "reference" not in document:
        return None
    table = problems.table(document, "reference", "reference", KEYS["reference"], VOCABULARY)
    segments = problems.get(table, "segments_s", "reference.segments_s", _series, 0.0, MAX_DURATION, "s")
    waypoints = None if segments is None else len(segments) + 1
    angles = [problems.get(table, key, f"reference.{key}", _series, -90.0, 90.0,
                           "degrees, |x| <= 90, one more than segments_s", waypoints)
              for key in ("roll_deg", "pitch_deg")]
    duration = problems.get(table, "duration_s", "reference.duration_s", fields.number, minimum=0.0,
                            strict=True, maximum=MAX_DURATION)
    if segments is not None and duration is not None and duration < sum(segments):
        problems.add(ModelError("reference.duration_s", f"must be >= the sum of segments_s ({sum(segments):g} s)",
                                duration, problems.source))
        return None
    if None in angles or segments is None or duration is None:
        return None
    return Reference(tuple(math.radians(x) for x in angles[0]), tuple(math.radians(x) for x in angles[1]),
                     segments, float(duration))


def _leg_on_links(problems, legs, crank_length, rod_length):
    """Cross-field rules of each leg: centres of mass on their links, inertia about the motor."""
    source = problems.source
    for i, leg in enumerate(legs):
        if crank_length is not None and leg.crank.com > crank_length:
            problems.add(ModelError(f"legs[{i}].crank.com", f"must lie on the crank: 0 <= com <= {crank_length:g}",
                                    leg.crank.com, source))
        if leg.crank.inertia < leg.crank.mass * leg.crank.com**2:
            problems.add(ModelError(f"legs[{i}].crank.inertia",
                                    f"must be >= mass * com^2 = {leg.crank.mass * leg.crank.com**2:g} kg m^2 "
                                    "(the inertia about the motor axis includes the crank's own)",
                                    leg.crank.inertia, source))
        if rod_length is not None and leg.rod.com > rod_length:
            problems.add(ModelError(f"legs[{i}].rod.com", f"must lie on the rod: 0 <= com <= {rod_length:g}",
                                    leg.rod.com, source))
    if len(legs) == 2 and legs[0].name == legs[1].name:
        problems.add(ModelError("legs[].name", "must be unique", [leg.name for leg in legs], source))


def parse_motion_simulator(document, source):
    """Build a :class:`MotionSimulator` from a parsed TOML document, validating every field.

    Raises
    ------
    ModelError
        Carrying every problem found (``errors``), up to :data:`symrep.models.fields.LIMIT`.
    """
    problems = fields.Problems(source)
    get, table = problems.get, problems.table
    problems.keys(document, KEYS[""], "", VOCABULARY)
    model = table(document, "model", "model", KEYS["model"], VOCABULARY)
    geometry = table(document, "geometry", "geometry", KEYS["geometry"], VOCABULARY)
    crank_length = get(geometry, "crank_length", "geometry.crank_length", fields.number,
                       minimum=0.0, strict=True, maximum=MAX_LENGTH)
    rod_length = get(geometry, "rod_length", "geometry.rod_length", fields.number,
                     minimum=0.0, strict=True, maximum=MAX_LENGTH)
    legs_table = problems.attempt(fields.require, document, "legs", "legs", source)
    legs = None
    if legs_table is not None:
        if not isinstance(legs_table, list) or len(legs_table) != 2:
            problems.add(ModelError("legs", "must be an array of exactly 2 tables ([[legs]]), one per motor",
                                    legs_table if not isinstance(legs_table, list)
                                    else f"{len(legs_table)} entries", source))
        else:
            legs = [_leg(problems, t, f"legs[{i}]") for i, t in enumerate(legs_table)]
    if legs is not None:
        _leg_on_links(problems, [leg for leg in legs if leg is not None], crank_length, rod_length)
    platform_table = table(document, "platform", "platform", KEYS["platform"], VOCABULARY)
    mass = get(platform_table, "mass", "platform.mass", fields.number, minimum=0.0, strict=True)
    com = get(platform_table, "com", "platform.com", fields.vector, 3, maximum=MAX_LENGTH)
    inertia = get(platform_table, "inertia", "platform.inertia", fields.inertia_tensor)
    workspace = table(document, "workspace", "workspace", KEYS["workspace"], VOCABULARY)
    roll = get(workspace, "roll_deg", "workspace.roll_deg", _range_deg)
    pitch = get(workspace, "pitch_deg", "workspace.pitch_deg", _range_deg)
    reference = _reference(problems, document)
    name = get(model, "name", "model.name", fields.identifier)
    description = get(model, "description", "model.description", fields.text)
    origin = get(model, "source", "model.source", fields.text)
    gravity = get(model, "gravity", "model.gravity", fields.vector, 3, maximum=MAX_GRAVITY)
    problems.raise_if_any()
    return MotionSimulator(
        name=name, description=description, source=origin, gravity=gravity,
        m=crank_length, n=rod_length, legs=tuple(legs), platform=Platform(mass, com, inertia),
        roll_range=tuple(math.radians(x) for x in roll),
        pitch_range=tuple(math.radians(x) for x in pitch),
        path=str(source), reference=reference,
    )
