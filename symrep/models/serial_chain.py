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
from symrep.models.friction import Friction
from symrep.models.dh import CONVENTIONS, dh_placements
from symrep.models.placements import rotation_rpy, rpy_of

JOINT_TYPES = ("revolute", "continuous", "prismatic")


class ModelWarning(UserWarning):
    """A model value that is physically possible but suspicious (shown, never fatal)."""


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


MAX_JOINTS = 12           # joints of one chain
MAX_GRAVITY = 1e3        # m/s^2, |g_i| (SI bound of model.gravity)
MAX_LENGTH = 1e3         # m, |origin_xyz_i|, |com_i|, DH a and d
MAX_ANGLE = 1e3          # rad, |origin_rpy_i|, DH alpha and theta

# table -> keys it may hold (refused otherwise, with a suggestion from VOCABULARY)
_JOINT_BODY = ("name", "type", "link", "friction", "drive")
KEYS = {
    "": ("model", "joints", "dh", "frames"),
    "model": ("name", "kind", "description", "source", "gravity", "dh_convention"),
    "joints[]": _JOINT_BODY + ("origin_xyz", "origin_rpy", "axis"),
    "dh[]": _JOINT_BODY + ("a", "alpha", "d", "theta"),
    "joints[].link": ("mass", "com", "inertia"),
    "joints[].friction": ("coulomb", "coulomb_positive", "coulomb_negative", "viscous"),
    "joints[].drive": ("rotor_inertia", "gear_ratio"),
    "frames[]": ("name", "joint", "origin_xyz", "origin_rpy"),
}
VOCABULARY = tuple(k for keys in KEYS.values() for k in keys)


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
    problems = fields.Problems(source)
    rows = [problems.attempt(fields.vector, row, f"{path}[{i}]", 3, source) for i, row in enumerate(value)]
    problems.raise_if_any()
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


def _axis(value, path, source=None):
    axis = fields.vector(value, path, 3, source)
    norm = sum(a * a for a in axis) ** 0.5
    if abs(norm - 1.0) > 1e-12:
        raise ModelError(path, "must be a unit vector (norm 1 within 1e-12)", list(axis), source)
    return axis


def _joint_type(value, path, source=None):
    fields.text(value, path, source)
    if value not in JOINT_TYPES:
        raise ModelError(path, f"must be one of {list(JOINT_TYPES)}", value, source)
    return value


def _optional(problems, table, key, path, default, validate, *args, **kwargs):
    """``table[key]`` validated, ``default`` when absent, None when invalid (recorded)."""
    if table is None:
        return None
    if key not in table:
        return default
    return problems.get(table, key, path, validate, *args, **kwargs)


def _friction(problems, jt, path):
    """The ``friction`` table: ``coulomb`` or both ``coulomb_positive`` / ``coulomb_negative``."""
    table = problems.table(jt, "friction", path, KEYS["joints[].friction"], VOCABULARY)
    if table is None:
        return None
    get = problems.get
    viscous = get(table, "viscous", f"{path}.viscous", fields.number, minimum=0.0)
    asymmetric = "coulomb_positive" in table or "coulomb_negative" in table
    if asymmetric and "coulomb" in table:
        problems.add(ModelError(f"{path}.coulomb", "must not be given with coulomb_positive / "
                                "coulomb_negative (give one level or both directions)", None, problems.source))
        return None
    if asymmetric:
        levels = [get(table, key, f"{path}.{key}", fields.number, minimum=0.0)
                  for key in ("coulomb_positive", "coulomb_negative")]
    else:
        levels = [get(table, "coulomb", f"{path}.coulomb", fields.number, minimum=0.0)] * 2
    if viscous is None or None in levels:
        return None
    return Friction(coulomb=levels[0], viscous=viscous, coulomb_negative=levels[1])


def _drive(problems, jt, path):
    """``(armature, gear_ratio)``: rotor inertia reflected through the gear, ``J_m G^2``."""
    if "drive" not in jt:
        return 0.0, 1.0
    table = problems.table(jt, "drive", path, KEYS["joints[].drive"], VOCABULARY)
    rotor = _optional(problems, table, "rotor_inertia", f"{path}.rotor_inertia", 0.0, fields.number, minimum=0.0)
    gear = _optional(problems, table, "gear_ratio", f"{path}.gear_ratio", 1.0, fields.number)
    if gear == 0.0:
        problems.add(ModelError(f"{path}.gear_ratio", "must be a finite non-zero number", gear, problems.source))
        return None
    if rotor is None or gear is None:
        return None
    return rotor * gear * gear, gear


def _link(problems, jt, path):
    table = problems.table(jt, "link", path, KEYS["joints[].link"], VOCABULARY)
    get = problems.get
    mass = get(table, "mass", f"{path}.mass", fields.number, minimum=0.0)
    com = get(table, "com", f"{path}.com", fields.vector, 3, maximum=MAX_LENGTH)
    inertia = get(table, "inertia", f"{path}.inertia", inertia_psd)
    if None in (mass, com, inertia):
        return None
    return Link(mass, com, inertia)


def _rotation_tuple(R):
    return tuple(tuple(float(x) for x in row) for row in R)


def _joint(problems, jt, path, placement=None, link_transform=None):
    """One ``[[joints]]`` entry, or one ``[[dh]]`` row given its ``placement`` and
    ``link_transform``; None when invalid (its problems recorded)."""
    if not isinstance(jt, dict):
        problems.add(ModelError(path, "must be a table", jt, problems.source))
        return None
    problems.keys(jt, KEYS["joints[]" if placement is None else "dh[]"], path, VOCABULARY)
    get = problems.get
    name = get(jt, "name", f"{path}.name", fields.text)
    jtype = get(jt, "type", f"{path}.type", _joint_type)
    link = _link(problems, jt, f"{path}.link")
    friction = _friction(problems, jt, f"{path}.friction")
    drive = _drive(problems, jt, f"{path}.drive")
    if placement is None:
        xyz = get(jt, "origin_xyz", f"{path}.origin_xyz", fields.vector, 3, maximum=MAX_LENGTH)
        rpy = _optional(problems, jt, "origin_rpy", f"{path}.origin_rpy", (0.0, 0.0, 0.0),
                        fields.vector, 3, maximum=MAX_ANGLE)
        axis = get(jt, "axis", f"{path}.axis", _axis)
        rotation = None if rpy is None else rotation_rpy(*rpy)
    else:
        (rotation, xyz), axis = placement, (0.0, 0.0, 1.0)
    if any(x is None for x in (name, jtype, link, friction, drive, xyz, axis, rotation)):
        return None
    if link_transform is not None:       # link data given in another frame (standard DH)
        R, p = link_transform[:3, :3], link_transform[:3, 3]
        rotated = R @ np.array(link.inertia) @ R.T
        link = Link(link.mass, tuple(float(x) for x in R @ np.array(link.com) + p),
                    _rotation_tuple((rotated + rotated.T) / 2))
    armature, gear = drive
    return RevoluteJoint(name=name, origin_xyz=tuple(float(x) for x in xyz), axis=axis, link=link,
                         friction=friction, type=jtype, origin_rotation=_rotation_tuple(rotation),
                         armature=armature, gear_ratio=gear)


def _table_array(problems, document, key, what):
    """``document[key]`` as a list of 1 to :data:`MAX_JOINTS` entries, or None (recorded)."""
    table = problems.attempt(fields.require, document, key, key, problems.source)
    if table is not None and (not isinstance(table, list) or not 1 <= len(table) <= MAX_JOINTS):
        problems.add(ModelError(key, f"must be an array of 1 to {MAX_JOINTS} tables ({what})",
                                table if not isinstance(table, list) else f"{len(table)} entries",
                                problems.source))
        return None
    return table


def _dh_joints(problems, document, model):
    """Joints and the tool frame of a ``[[dh]]`` table, or ``(None, ())`` (problems recorded)."""
    convention = _optional(problems, model, "dh_convention", "model.dh_convention", None, fields.text)
    if model is not None and convention is None and "dh_convention" not in model:
        problems.add(ModelError("model.dh_convention", f"is required with [[dh]]: one of {list(CONVENTIONS)}",
                                None, problems.source))
    elif convention is not None and convention not in CONVENTIONS:
        problems.add(ModelError("model.dh_convention", f"must be one of {list(CONVENTIONS)}", convention,
                                problems.source))
        convention = None
    table = _table_array(problems, document, "dh", "[[dh]]")
    if table is None:
        return None, ()
    rows = []
    for i, row in enumerate(table):
        if not isinstance(row, dict):
            rows.append(None)       # reported by _joint below
            continue
        bounds = {"a": MAX_LENGTH, "d": MAX_LENGTH, "alpha": MAX_ANGLE, "theta": MAX_ANGLE}
        values = {k: problems.get(row, k, f"dh[{i}].{k}", fields.number, maximum=bound)
                  for k, bound in bounds.items()}
        rows.append(None if None in values.values() else values)
    if convention is None or None in rows:
        for i, row in enumerate(table):     # still report the joint fields of every row
            _joint(problems, row, f"dh[{i}]", (np.eye(3), np.zeros(3)))
        return None, ()
    placements, link_transforms, tip = dh_placements(rows, convention)
    joints = [_joint(problems, row, f"dh[{i}]", placements[i], link_transforms[i]) for i, row in enumerate(table)]
    tool = Frame("tool", len(joints) - 1, tuple(float(x) for x in tip[:3, 3]), _rotation_tuple(tip[:3, :3]))
    return joints, (tool,)


def _frames(problems, document, names):
    """The ``[[frames]]`` entries (names: the joint names, or None when they are not known)."""
    table = document.get("frames", [])
    if not isinstance(table, list):
        problems.add(ModelError("frames", "must be an array of tables ([[frames]])", table, problems.source))
        return []
    frames = []
    for i, ft in enumerate(table):
        path = f"frames[{i}]"
        if not isinstance(ft, dict):
            problems.add(ModelError(path, "must be a table", ft, problems.source))
            continue
        problems.keys(ft, KEYS["frames[]"], path, VOCABULARY)
        name = problems.get(ft, "name", f"{path}.name", fields.text)
        joint = problems.get(ft, "joint", f"{path}.joint", fields.text)
        xyz = _optional(problems, ft, "origin_xyz", f"{path}.origin_xyz", (0.0, 0.0, 0.0),
                        fields.vector, 3, maximum=MAX_LENGTH)
        rpy = _optional(problems, ft, "origin_rpy", f"{path}.origin_rpy", (0.0, 0.0, 0.0),
                        fields.vector, 3, maximum=MAX_ANGLE)
        if names is not None and joint is not None and joint not in names:
            problems.add(ModelError(f"{path}.joint", f"must be one of the joint names {names}", joint,
                                    problems.source))
            continue
        if names is not None and None not in (name, joint, xyz, rpy):
            frames.append(Frame(name, names.index(joint), xyz, _rotation_tuple(rotation_rpy(*rpy))))
    return frames


def parse_serial_chain(document, source):
    """Build a :class:`SerialChain` from a parsed TOML document, validating every field.

    Raises
    ------
    ModelError
        Carrying every problem found (``errors``), up to :data:`symrep.models.fields.LIMIT`.
    """
    problems = fields.Problems(source)
    problems.keys(document, KEYS[""], "", VOCABULARY)
    model = problems.table(document, "model", "model", KEYS["model"], VOCABULARY)
    frames = ()
    if "dh" in document and "joints" in document:
        problems.add(ModelError("dh", "must not be given with [[joints]] (describe the chain one way)", None, source))
        joints = None
    elif "dh" in document:
        joints, frames = _dh_joints(problems, document, model)
    else:
        if model is not None and "dh_convention" in model:
            problems.add(ModelError("model.dh_convention", "is only used with a [[dh]] table", None, source))
        table = _table_array(problems, document, "joints", "[[joints]]")
        joints = None if table is None else [_joint(problems, jt, f"joints[{i}]") for i, jt in enumerate(table)]
    get = problems.get
    name = get(model, "name", "model.name", fields.identifier)
    description = get(model, "description", "model.description", fields.text)
    origin = get(model, "source", "model.source", fields.text)
    gravity = get(model, "gravity", "model.gravity", fields.vector, 3, maximum=MAX_GRAVITY)
    complete = joints is not None and None not in joints
    names = [j.name for j in joints] if complete else None
    if complete and len(set(names)) != len(names):
        problems.add(ModelError("joints[].name", "must be unique", names, source))
    frames = tuple(frames) + tuple(_frames(problems, document, names))
    problems.raise_if_any()
    chain = SerialChain(name=name, description=description, source=origin, gravity=gravity,
                        joints=tuple(joints), path=str(source), frames=frames)
    from symrep.models.singular_inertia import refuse_singular_mass_matrix

    refuse_singular_mass_matrix(chain, source)
    return chain
