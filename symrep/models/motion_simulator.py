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


def _number(table, key, path, source, **bounds):
    return fields.number(fields.require(table, key, f"{path}.{key}", source), f"{path}.{key}",
                         source=source, **bounds)


def _table(document, key, path, source):
    value = fields.require(document, key, path, source)
    if not isinstance(value, dict):
        raise ModelError(path, "must be a table", value, source)
    return value


def _leg(table, path, source):
    if not isinstance(table, dict):
        raise ModelError(path, "must be a table", table, source)
    branch = fields.require(table, "branch", f"{path}.branch", source)
    if isinstance(branch, bool) or branch not in (1, -1):
        raise ModelError(f"{path}.branch", "must be 1 or -1 (sign of theta_2 = +-acos(delta), eq. (8))",
                         branch, source)
    crank = _table(table, "crank", f"{path}.crank", source)
    rod = _table(table, "rod", f"{path}.rod", source)
    friction = _table(table, "friction", f"{path}.friction", source)
    p = f"{path}.crank"
    r = f"{path}.rod"
    f = f"{path}.friction"
    return Leg(
        name=fields.text(fields.require(table, "name", f"{path}.name", source), f"{path}.name", source),
        c=fields.vector(fields.require(table, "c", f"{path}.c", source), f"{path}.c", 3, source),
        a=fields.vector(fields.require(table, "a", f"{path}.a", source), f"{path}.a", 3, source),
        branch=int(branch),
        theta1_center_deg=_number(table, "theta1_center_deg", path, source),
        crank=Crank(inertia=_number(crank, "inertia", p, source, minimum=0.0, strict=True),
                    mass=_number(crank, "mass", p, source, minimum=0.0),
                    com=_number(crank, "com", p, source, minimum=0.0)),
        rod=Rod(mass=_number(rod, "mass", r, source, minimum=0.0),
                com=_number(rod, "com", r, source, minimum=0.0),
                transverse_inertia=_number(rod, "transverse_inertia", r, source, minimum=0.0),
                axial_inertia=_number(rod, "axial_inertia", r, source, minimum=0.0, strict=True)),
        friction=Friction(coulomb=_number(friction, "coulomb", f, source, minimum=0.0),
                          viscous=_number(friction, "viscous", f, source, minimum=0.0)),
    )


def _range_deg(table, key, path, source):
    value = fields.vector(fields.require(table, key, f"{path}.{key}", source), f"{path}.{key}", 2, source)
    if not -90.0 < value[0] < value[1] < 90.0:
        raise ModelError(f"{path}.{key}", "must be [low, high] degrees with -90 < low < high < 90",
                         list(value), source)
    return value


def parse_motion_simulator(document, source):
    """Build a :class:`MotionSimulator` from a parsed TOML document, validating every field."""
    model = _table(document, "model", "model", source)
    geometry = _table(document, "geometry", "geometry", source)
    crank_length = _number(geometry, "crank_length", "geometry", source, minimum=0.0, strict=True)
    rod_length = _number(geometry, "rod_length", "geometry", source, minimum=0.0, strict=True)
    legs_table = fields.require(document, "legs", "legs", source)
    if not isinstance(legs_table, list) or len(legs_table) != 2:
        raise ModelError("legs", "must be an array of exactly 2 tables ([[legs]]), one per motor",
                         legs_table, source)
    legs = tuple(_leg(t, f"legs[{i}]", source) for i, t in enumerate(legs_table))
    for i, leg in enumerate(legs):
        if leg.crank.com > crank_length:
            raise ModelError(f"legs[{i}].crank.com", f"must lie on the crank: 0 <= com <= {crank_length:g}",
                             leg.crank.com, source)
        if leg.crank.inertia < leg.crank.mass * leg.crank.com**2:
            raise ModelError(f"legs[{i}].crank.inertia",
                             f"must be >= mass * com^2 = {leg.crank.mass * leg.crank.com**2:g} kg m^2 "
                             "(the inertia about the motor axis includes the crank's own)",
                             leg.crank.inertia, source)
        if leg.rod.com > rod_length:
            raise ModelError(f"legs[{i}].rod.com", f"must lie on the rod: 0 <= com <= {rod_length:g}",
                             leg.rod.com, source)
    if legs[0].name == legs[1].name:
        raise ModelError("legs[].name", "must be unique", [leg.name for leg in legs], source)
    platform_table = _table(document, "platform", "platform", source)
    platform = Platform(
        mass=_number(platform_table, "mass", "platform", source, minimum=0.0, strict=True),
        com=fields.vector(fields.require(platform_table, "com", "platform.com", source),
                          "platform.com", 3, source),
        inertia=fields.inertia_tensor(fields.require(platform_table, "inertia", "platform.inertia", source),
                                      "platform.inertia", source),
    )
    workspace = _table(document, "workspace", "workspace", source)
    roll = _range_deg(workspace, "roll_deg", "workspace", source)
    pitch = _range_deg(workspace, "pitch_deg", "workspace", source)
    return MotionSimulator(
        name=fields.text(fields.require(model, "name", "model.name", source), "model.name", source),
        description=fields.text(fields.require(model, "description", "model.description", source),
                                "model.description", source),
        source=fields.text(fields.require(model, "source", "model.source", source), "model.source", source),
        gravity=fields.vector(fields.require(model, "gravity", "model.gravity", source), "model.gravity", 3, source),
        m=crank_length, n=rod_length, legs=legs, platform=platform,
        roll_range=tuple(math.radians(x) for x in roll),
        pitch_range=tuple(math.radians(x) for x in pitch),
        path=str(source),
    )
