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


def _friction(table, path, source):
    return Friction(
        coulomb=fields.number(fields.require(table, "coulomb", f"{path}.coulomb", source),
                              f"{path}.coulomb", minimum=0.0, source=source),
        viscous=fields.number(fields.require(table, "viscous", f"{path}.viscous", source),
                              f"{path}.viscous", minimum=0.0, source=source),
    )


def _link(table, path, source):
    return Link(
        mass=fields.number(fields.require(table, "mass", f"{path}.mass", source),
                           f"{path}.mass", minimum=0.0, strict=True, source=source),
        com=fields.vector(fields.require(table, "com", f"{path}.com", source), f"{path}.com", 3, source),
        inertia=fields.inertia_tensor(fields.require(table, "inertia", f"{path}.inertia", source),
                                      f"{path}.inertia", source),
    )


def _axis(value, path, source):
    axis = fields.vector(value, path, 3, source)
    norm = sum(a * a for a in axis) ** 0.5
    if abs(norm - 1.0) > 1e-12:
        raise ModelError(path, "must be a unit vector (norm 1 within 1e-12)", list(axis), source)
    return axis


def parse_serial_chain(document, source):
    """Build a :class:`SerialChain` from a parsed TOML document, validating every field."""
    model = fields.require(document, "model", "model", source)
    joints_table = fields.require(document, "joints", "joints", source)
    if not isinstance(joints_table, list) or not joints_table:
        raise ModelError("joints", "must be a non-empty array of tables ([[joints]])", joints_table, source)
    joints = []
    for i, jt in enumerate(joints_table):
        path = f"joints[{i}]"
        if not isinstance(jt, dict):
            raise ModelError(path, "must be a table", jt, source)
        jtype = fields.text(fields.require(jt, "type", f"{path}.type", source), f"{path}.type", source)
        if jtype != "revolute":
            raise ModelError(f"{path}.type", "must be 'revolute' (the only joint type supported)", jtype, source)
        joints.append(RevoluteJoint(
            name=fields.text(fields.require(jt, "name", f"{path}.name", source), f"{path}.name", source),
            origin_xyz=fields.vector(fields.require(jt, "origin_xyz", f"{path}.origin_xyz", source),
                                     f"{path}.origin_xyz", 3, source),
            axis=_axis(fields.require(jt, "axis", f"{path}.axis", source), f"{path}.axis", source),
            link=_link(fields.require(jt, "link", f"{path}.link", source), f"{path}.link", source),
            friction=_friction(fields.require(jt, "friction", f"{path}.friction", source),
                               f"{path}.friction", source),
        ))
    names = [j.name for j in joints]
    if len(set(names)) != len(names):
        raise ModelError("joints[].name", "must be unique", names, source)
    return SerialChain(
        name=fields.text(fields.require(model, "name", "model.name", source), "model.name", source),
        description=fields.text(fields.require(model, "description", "model.description", source),
                                "model.description", source),
        source=fields.text(fields.require(model, "source", "model.source", source), "model.source", source),
        gravity=fields.vector(fields.require(model, "gravity", "model.gravity", source), "model.gravity", 3, source),
        joints=tuple(joints),
        path=str(source),
    )
