"""Serial kinematic chain description (revolute, continuous and prismatic joints), from TOML.

The vocabulary follows pinocchio: each joint has a placement in its parent's frame (``origin_xyz``
and ``origin_rpy``, URDF's roll-pitch-yaw) and an axis; each joint carries one body (link) with
mass, centre of mass and rotational inertia about the centre of mass, both expressed in the joint
frame. A ``[[dh]]`` table (``[model] dh_convention``, see :mod:`symrep.models.dh`) may replace the
``[[joints]]`` list; it is converted to the same joints on load.

Physics, not convention, bounds the inertial data: masses >= 0 and inertias positive
semi-definite (a massless or a point-mass link is valid); the triangle inequality of principal
moments is only warned about (published tables such as the PUMA 560's violate it); what is refused
is a chain whose M(q) is singular (see :mod:`symrep.models.singular_inertia`).
"""

import warnings
from dataclasses import dataclass, field
from fractions import Fraction

import numpy as np

from symrep.errors import ModelError
from symrep.models import fields
from symrep.models.dh import CONVENTIONS, dh_placements
from symrep.models.placements import rotation_rpy, rpy_of

JOINT_TYPES = ("revolute", "continuous", "prismatic")


class ModelWarning(UserWarning):
    """A model value that is physically possible but suspicious (shown, never fatal)."""


@dataclass(frozen=True)
class Friction:
    """Joint friction ``tau_f = fc+ (v > 0) - fc- (v < 0) + viscous v`` (N m or N, per rad/s or m/s).

    ``coulomb`` is the level for positive velocity, ``coulomb_negative`` for negative velocity
    (equal unless the file gives ``coulomb_positive`` / ``coulomb_negative``).
    """

    coulomb: float
    viscous: float
    coulomb_negative: float = None

    def __post_init__(self):
        if self.coulomb_negative is None:
            object.__setattr__(self, "coulomb_negative", self.coulomb)

    @property
    def symmetric(self):
        """True when the Coulomb level is the same in both directions."""
        return self.coulomb == self.coulomb_negative


@dataclass(frozen=True)
class Link:
    """Rigid body attached to a joint: mass (kg), centre of mass (m), inertia about CoM (kg m^2)."""

    mass: float
    com: tuple
    inertia: tuple


@dataclass(frozen=True)
class RevoluteJoint:
    """A joint: placement ``origin_xyz`` (m) and ``origin_rotation`` in the parent frame, unit
    ``axis`` in its own frame, and the drive's reflected rotor inertia ``armature`` (kg m^2,
    rotor inertia times gear ratio squared). ``type`` is revolute, continuous or prismatic (the
    class name is historical)."""

    name: str
    origin_xyz: tuple
    axis: tuple
    link: Link
    friction: Friction
    type: str = "revolute"
    origin_rotation: tuple = ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0))
    armature: float = 0.0
    gear_ratio: float = 1.0

    @property
    def prismatic(self):
        return self.type == "prismatic"

    @property
    def world_aligned(self):
        """Identity placement rotation and a revolute joint (what the Lagrangian route handles)."""
        return self.origin_rotation == RevoluteJoint.origin_rotation and not self.prismatic

    @property
    def origin_rpy(self):
        return rpy_of(self.origin_rotation)


@dataclass(frozen=True)
class Frame:
    """A named frame fixed to joint ``joint``'s body (the end effector by default)."""

    name: str
    joint: int                 # index into SerialChain.joints
    origin_xyz: tuple
    origin_rotation: tuple


@dataclass(frozen=True)
class SerialChain:
    """A serial chain of joints under uniform gravity ``gravity`` (m/s^2, world frame)."""

    kind = "serial_chain"  # class attribute, not a field: the [model] kind this parser reads
    name: str
    description: str
    source: str
    gravity: tuple
    joints: tuple
    path: str
    frames: tuple = field(default=())

    @property
    def nq(self):
        """Number of joint coordinates."""
        return len(self.joints)

    @property
    def tip(self):
        """The end-effector frame: the last ``[[frames]]`` entry, else the last joint's frame."""
        if self.frames:
            return self.frames[-1]
        identity = RevoluteJoint.origin_rotation
        return Frame("tip", self.nq - 1, (0.0, 0.0, 0.0), identity)


def _friction(table, path, source):
    def value(key):
        return fields.number(fields.require(table, key, f"{path}.{key}", source), f"{path}.{key}",
                             minimum=0.0, source=source)

    viscous = value("viscous")
    if "coulomb_positive" in table or "coulomb_negative" in table:
        return Friction(coulomb=value("coulomb_positive"), viscous=viscous,
                        coulomb_negative=value("coulomb_negative"))
    return Friction(coulomb=value("coulomb"), viscous=viscous)


def exact_principal_minors(tensor):
    """Every principal minor of ``tensor`` computed exactly from its binary floats."""
    A = [[Fraction(x) for x in row] for row in tensor]
    det2 = [A[i][i] * A[j][j] - A[i][j] * A[j][i] for i, j in ((0, 1), (0, 2), (1, 2))]
    det3 = (A[0][0] * (A[1][1] * A[2][2] - A[1][2] * A[2][1])
            - A[0][1] * (A[1][0] * A[2][2] - A[1][2] * A[2][0])
            + A[0][2] * (A[1][0] * A[2][1] - A[1][1] * A[2][0]))
    return [A[0][0], A[1][1], A[2][2], *det2, det3]


def inertia_psd(value, path, source=None):
    """A rotational inertia about the centre of mass: 3x3, symmetric, positive semi-definite.

    PSD is decided exactly (every principal minor of the given binary numbers >= 0); the triangle
    inequality of principal moments is a :class:`ModelWarning` with the numbers.
    """
    rule = "must be a 3x3 list of finite numbers"
    if not isinstance(value, (list, tuple)) or len(value) != 3:
        raise ModelError(path, rule, value, source)
    rows = [fields.vector(row, f"{path}[{i}]", 3, source) for i, row in enumerate(value)]
    tensor = np.array(rows)
    if not np.array_equal(tensor, tensor.T):
        raise ModelError(path, "must be symmetric", rows, source)
    if any(minor < 0 for minor in exact_principal_minors(rows)):
        raise ModelError(path, "must be positive semi-definite (all principal moments >= 0)", rows, source)
    a, b, c = np.linalg.eigvalsh(tensor)
    if a + b < c * (1 - 1e-12):
        warnings.warn(f"{path}{' in ' + str(source) if source else ''}: principal moments "
                      f"{a:.6g}, {b:.6g}, {c:.6g} violate the triangle inequality "
                      f"({a:.6g} + {b:.6g} < {c:.6g}); no rigid body has them", ModelWarning, stacklevel=2)
    return tuple(tuple(r) for r in rows)


def _link(table, path, source):
    return Link(
        mass=fields.number(fields.require(table, "mass", f"{path}.mass", source),
                           f"{path}.mass", minimum=0.0, source=source),
        com=fields.vector(fields.require(table, "com", f"{path}.com", source), f"{path}.com", 3, source),
        inertia=inertia_psd(fields.require(table, "inertia", f"{path}.inertia", source),
                            f"{path}.inertia", source),
    )


def _drive(table, path, source):
    """``(armature, gear_ratio)``: rotor inertia reflected through the gear, ``J_m G^2``."""
    if table is None:
        return 0.0, 1.0
    if not isinstance(table, dict):
        raise ModelError(path, "must be a table", table, source)
    rotor = fields.number(table.get("rotor_inertia", 0.0), f"{path}.rotor_inertia", minimum=0.0, source=source)
    gear = fields.number(table.get("gear_ratio", 1.0), f"{path}.gear_ratio", source=source)
    if gear == 0.0:
        raise ModelError(f"{path}.gear_ratio", "must be a finite non-zero number", gear, source)
    return rotor * gear * gear, gear


def _axis(value, path, source):
    axis = fields.vector(value, path, 3, source)
    norm = sum(a * a for a in axis) ** 0.5
    if abs(norm - 1.0) > 1e-12:
        raise ModelError(path, "must be a unit vector (norm 1 within 1e-12)", list(axis), source)
    return axis


def _joint_type(jt, path, source):
    jtype = fields.text(fields.require(jt, "type", f"{path}.type", source), f"{path}.type", source)
    if jtype not in JOINT_TYPES:
        raise ModelError(f"{path}.type", f"must be one of {list(JOINT_TYPES)}", jtype, source)
    return jtype


def _rotation_tuple(R):
    return tuple(tuple(float(x) for x in row) for row in R)


def _joint(jt, path, source, placement=None, link_transform=None):
    """One joint from its table; ``placement`` / ``link_transform`` come from a DH row."""
    if not isinstance(jt, dict):
        raise ModelError(path, "must be a table", jt, source)
    jtype = _joint_type(jt, path, source)
    link = _link(fields.require(jt, "link", f"{path}.link", source), f"{path}.link", source)
    if placement is None:
        xyz = fields.vector(fields.require(jt, "origin_xyz", f"{path}.origin_xyz", source),
                            f"{path}.origin_xyz", 3, source)
        rpy = fields.vector(jt.get("origin_rpy", [0.0, 0.0, 0.0]), f"{path}.origin_rpy", 3, source)
        rotation, axis = rotation_rpy(*rpy), _axis(fields.require(jt, "axis", f"{path}.axis", source),
                                                    f"{path}.axis", source)
    else:
        rotation, xyz = placement
        axis = (0.0, 0.0, 1.0)
    if link_transform is not None:       # link data given in another frame (standard DH)
        R, p = link_transform[:3, :3], link_transform[:3, 3]
        rotated = R @ np.array(link.inertia) @ R.T
        link = Link(link.mass, tuple(float(x) for x in R @ np.array(link.com) + p),
                    _rotation_tuple((rotated + rotated.T) / 2))
    armature, gear = _drive(jt.get("drive"), f"{path}.drive", source)
    return RevoluteJoint(
        name=fields.text(fields.require(jt, "name", f"{path}.name", source), f"{path}.name", source),
        origin_xyz=tuple(float(x) for x in xyz), axis=axis, link=link,
        friction=_friction(fields.require(jt, "friction", f"{path}.friction", source),
                           f"{path}.friction", source),
        type=jtype, origin_rotation=_rotation_tuple(rotation), armature=armature, gear_ratio=gear)


def _dh_joints(document, model, source):
    convention = fields.text(model.get("dh_convention"), "model.dh_convention", source)
    if convention not in CONVENTIONS:
        raise ModelError("model.dh_convention", f"must be one of {list(CONVENTIONS)}", convention, source)
    table = document["dh"]
    if not isinstance(table, list) or not table:
        raise ModelError("dh", "must be a non-empty array of tables ([[dh]])", table, source)
    rows = []
    for i, row in enumerate(table):
        if not isinstance(row, dict):
            raise ModelError(f"dh[{i}]", "must be a table", row, source)
        rows.append({k: fields.number(fields.require(row, k, f"dh[{i}].{k}", source), f"dh[{i}].{k}", source=source)
                     for k in ("a", "alpha", "d", "theta")})
    placements, link_transforms, tip = dh_placements(rows, convention)
    joints = [_joint(row, f"dh[{i}]", source, placements[i], link_transforms[i])
              for i, row in enumerate(table)]
    frames = (Frame("tool", len(joints) - 1, tuple(float(x) for x in tip[:3, 3]),
                    _rotation_tuple(tip[:3, :3])),)
    return joints, frames


def _frames(document, joints, source):
    table = document.get("frames", [])
    if not isinstance(table, list):
        raise ModelError("frames", "must be an array of tables ([[frames]])", table, source)
    names = [j.name for j in joints]
    frames = []
    for i, ft in enumerate(table):
        path = f"frames[{i}]"
        if not isinstance(ft, dict):
            raise ModelError(path, "must be a table", ft, source)
        joint = fields.text(fields.require(ft, "joint", f"{path}.joint", source), f"{path}.joint", source)
        if joint not in names:
            raise ModelError(f"{path}.joint", f"must be one of the joint names {names}", joint, source)
        xyz = fields.vector(ft.get("origin_xyz", [0.0, 0.0, 0.0]), f"{path}.origin_xyz", 3, source)
        rpy = fields.vector(ft.get("origin_rpy", [0.0, 0.0, 0.0]), f"{path}.origin_rpy", 3, source)
        frames.append(Frame(fields.text(fields.require(ft, "name", f"{path}.name", source), f"{path}.name", source),
                            names.index(joint), xyz, _rotation_tuple(rotation_rpy(*rpy))))
    return frames


def parse_serial_chain(document, source):
    """Build a :class:`SerialChain` from a parsed TOML document, validating every field."""
    model = fields.require(document, "model", "model", source)
    if "dh" in document:
        joints, frames = _dh_joints(document, model, source)
        frames = list(frames) + _frames(document, joints, source)
    else:
        joints_table = fields.require(document, "joints", "joints", source)
        if not isinstance(joints_table, list) or not joints_table:
            raise ModelError("joints", "must be a non-empty array of tables ([[joints]])", joints_table, source)
        joints = [_joint(jt, f"joints[{i}]", source) for i, jt in enumerate(joints_table)]
        frames = _frames(document, joints, source)
    names = [j.name for j in joints]
    if len(set(names)) != len(names):
        raise ModelError("joints[].name", "must be unique", names, source)
    chain = SerialChain(
        name=fields.text(fields.require(model, "name", "model.name", source), "model.name", source),
        description=fields.text(fields.require(model, "description", "model.description", source),
                                "model.description", source),
        source=fields.text(fields.require(model, "source", "model.source", source), "model.source", source),
        gravity=fields.vector(fields.require(model, "gravity", "model.gravity", source), "model.gravity", 3, source),
        joints=tuple(joints),
        path=str(source),
        frames=tuple(frames),
    )
    from symrep.models.singular_inertia import refuse_singular_mass_matrix

    refuse_singular_mass_matrix(chain, source)
    return chain
