"""Serial kinematic chain description (revolute joints), parsed and validated from TOML.

The vocabulary follows pinocchio: each joint has a placement in its parent's frame and an axis;
each joint carries one body (link) with mass, centre of mass and rotational inertia about the
centre of mass, both expressed in the joint frame.
"""

from dataclasses import dataclass

from symrep.errors import ModelError
from symrep.models import fields
from symrep.models.friction import Friction


@dataclass(frozen=True)
class Link:
    """Rigid body attached to a joint: mass (kg), centre of mass (m), inertia about CoM (kg m^2)."""

    mass: float
    com: tuple
    inertia: tuple


@dataclass(frozen=True)
class RevoluteJoint:
    """Revolute joint: placement ``origin_xyz`` (m) in the parent frame, unit ``axis``."""

    name: str
    origin_xyz: tuple
    axis: tuple
    link: Link
    friction: Friction


@dataclass(frozen=True)
class SerialChain:
    """A serial chain of revolute joints under uniform gravity ``gravity`` (m/s^2, world frame)."""

    kind = "serial_chain"  # class attribute, not a field: the [model] kind this parser reads
    name: str
    description: str
    source: str
    gravity: tuple
    joints: tuple
    path: str

    @property
    def nq(self):
        """Number of joint coordinates."""
        return len(self.joints)


MAX_JOINTS = 12           # joints of one chain (the symbolic dynamics grow fast with the count)
MAX_GRAVITY = 1e3        # m/s^2, |g_i| (SI bound of model.gravity)
MAX_LENGTH = 1e3         # m, |origin_xyz_i|, |com_i|

# table -> keys it may hold (refused otherwise, with a suggestion from VOCABULARY)
KEYS = {
    "": ("model", "joints"),
    "model": ("name", "kind", "description", "source", "gravity"),
    "joints[]": ("name", "type", "origin_xyz", "axis", "link", "friction"),
    "joints[].link": ("mass", "com", "inertia"),
    "joints[].friction": ("coulomb", "viscous"),
}
VOCABULARY = tuple(k for keys in KEYS.values() for k in keys)


def _axis(value, path, source):
    axis = fields.vector(value, path, 3, source)
    norm = sum(a * a for a in axis) ** 0.5
    if abs(norm - 1.0) > 1e-12:
        raise ModelError(path, "must be a unit vector (norm 1 within 1e-12)", list(axis), source)
    return axis


def _joint_type(value, path, source):
    fields.text(value, path, source)
    if value != "revolute":
        raise ModelError(path, "must be 'revolute' (the only joint type supported)", value, source)
    return value


def _joint(problems, jt, path):
    """One [[joints]] entry, or None (its problems recorded)."""
    if not isinstance(jt, dict):
        problems.add(ModelError(path, "must be a table", jt, problems.source))
        return None
    problems.keys(jt, KEYS["joints[]"], path, VOCABULARY)
    get = problems.get
    link = problems.table(jt, "link", f"{path}.link", KEYS["joints[].link"], VOCABULARY)
    friction = problems.table(jt, "friction", f"{path}.friction", KEYS["joints[].friction"], VOCABULARY)
    values = dict(
        name=get(jt, "name", f"{path}.name", fields.text),
        jtype=get(jt, "type", f"{path}.type", _joint_type),
        origin_xyz=get(jt, "origin_xyz", f"{path}.origin_xyz", fields.vector, 3, maximum=MAX_LENGTH),
        axis=get(jt, "axis", f"{path}.axis", _axis),
        mass=get(link, "mass", f"{path}.link.mass", fields.number, minimum=0.0, strict=True),
        com=get(link, "com", f"{path}.link.com", fields.vector, 3, maximum=MAX_LENGTH),
        inertia=get(link, "inertia", f"{path}.link.inertia", fields.inertia_tensor),
        coulomb=get(friction, "coulomb", f"{path}.friction.coulomb", fields.number, minimum=0.0),
        viscous=get(friction, "viscous", f"{path}.friction.viscous", fields.number, minimum=0.0),
    )
    if any(v is None for v in values.values()):
        return None
    return RevoluteJoint(name=values["name"], origin_xyz=values["origin_xyz"], axis=values["axis"],
                         link=Link(values["mass"], values["com"], values["inertia"]),
                         friction=Friction(values["coulomb"], values["viscous"]))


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
    joints_table = problems.attempt(fields.require, document, "joints", "joints", source)
    joints = None
    if joints_table is not None:
        if not isinstance(joints_table, list) or not 1 <= len(joints_table) <= MAX_JOINTS:
            problems.add(ModelError("joints", f"must be an array of 1 to {MAX_JOINTS} tables ([[joints]])",
                                    joints_table if not isinstance(joints_table, list)
                                    else f"{len(joints_table)} entries", source))
        else:
            joints = [_joint(problems, jt, f"joints[{i}]") for i, jt in enumerate(joints_table)]
    get = problems.get
    name = get(model, "name", "model.name", fields.identifier)
    description = get(model, "description", "model.description", fields.text)
    origin = get(model, "source", "model.source", fields.text)
    gravity = get(model, "gravity", "model.gravity", fields.vector, 3, maximum=MAX_GRAVITY)
    if joints is not None and None not in joints:
        names = [j.name for j in joints]
        if len(set(names)) != len(names):
            problems.add(ModelError("joints[].name", "must be unique", names, source))
    problems.raise_if_any()
    return SerialChain(name=name, description=description, source=origin, gravity=gravity,
                       joints=tuple(joints), path=str(source))
