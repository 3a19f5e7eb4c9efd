"""The platform_mechanism model kind: shipped files load; every bad field is refused with its
name and valid range (and unknown keys with a suggestion)."""

import copy
import tomllib

import pytest

from symrep.errors import ModelError
from symrep.models import load_model
from symrep.models.loading import resolve_model_path
from symrep.models.platform_mechanism import parse_platform_mechanism

SHIPPED = ("hong_simulator", "hong_simulator_geared", "stewart_6ups", "rotary_hexapod_6rss")


def document(name):
    with open(resolve_model_path(name), "rb") as handle:
        return tomllib.load(handle)


@pytest.mark.parametrize("name", SHIPPED)
def test_shipped_models_load(name):
    model = load_model(name)
    assert model.kind == "platform_mechanism"
    assert len(model.legs) == model.dof
    for coordinate in model.free:
        low, high = model.range_of(coordinate)
        assert low <= model.home_of(coordinate) <= high


def test_hong_geometry_is_the_motion_simulator_file():
    platform, old = load_model("hong_simulator"), load_model("motion_simulator")
    assert platform.free == ("roll", "pitch") and platform.central_joint == "universal"
    for new, leg in zip(platform.legs, old.legs):
        assert new.base == leg.a and new.platform == leg.c
        assert (new.crank_length, new.rod_length) == (old.m, old.n)
        assert new.angle_center_deg == leg.theta1_center_deg


def _mutate(path, value, base="stewart_6ups"):
    doc = copy.deepcopy(document(base))
    target = doc
    for key in path[:-1]:
        target = target[key]
    if value is KeyError:
        del target[path[-1]]
    else:
        target[path[-1]] = value
    return doc


@pytest.mark.parametrize("path, value, field, words", [
    (("model", "gravty"), [0, 0, -9.81], "model.gravty", "did you mean 'gravity'"),
    (("pose", "free"), ["x", "q"], "pose.free", "distinct names"),
    (("pose", "angle_convention"), "xzy", "pose.angle_convention", "one of"),
    (("pose", "range", "roll_deg"), [5.0, -5.0], "pose.range.roll_deg", "low < high"),
    (("pose", "range", "z"), [1.2, 1.3], "pose.range.z", "home"),
    (("pose", "range", "yaw_deg"), KeyError, "pose.range.yaw_deg", "required"),
    (("platform", "mass"), -1.0, "platform.mass", "(0, 1e+06]"),
    (("legs", 0, "stroke"), [1.4, 1.2], "legs[0].stroke", "l_min < l_max"),
    (("legs", 0, "type"), "PRS", "legs[0].type", "one of"),
    (("legs", 0, "base"), [0.0, 1e9, 0.0], "legs[0].base[1]", "|x| <= 100"),
    (("legs", 0, "name"), "leg 1; x", "legs[0].name", "identifier"),
    (("legs", 1, "name"), "leg1", "legs[].name", "unique"),
    (("legs", 0, "strok"), [1, 2], "legs[0].strok", "did you mean 'stroke'"),
])
def test_bad_fields_are_refused_by_name(path, value, field, words):
    with pytest.raises(ModelError) as error:
        parse_platform_mechanism(_mutate(path, value), "test.toml")
    assert error.value.field == field
    assert words in str(error.value)


def test_leg_count_must_match_the_free_coordinates():
    doc = document("stewart_6ups")
    doc["legs"] = doc["legs"][:5]
    with pytest.raises(ModelError, match="exactly 6"):
        parse_platform_mechanism(doc, "test.toml")


@pytest.mark.parametrize("path, value, field, words", [
    (("legs", 0, "branch"), 0, "legs[0].branch", "1 or -1"),
    (("legs", 0, "crank_zero"), [0.0, 1.0, 0.0], "legs[0].crank_zero", "perpendicular"),
    (("legs", 0, "motor_axis"), [0.0, 0.0, 0.0], "legs[0].motor_axis", "non-zero"),
    (("legs", 0, "body", "crank_inertia"), 0.1, "legs[0].body.crank_inertia", ">= crank_mass * crank_com^2"),
    (("legs", 0, "rod_length"), 0.0, "legs[0].rod_length", "(0, 100]"),
    (("central_joint", "type"), "spherical", "pose.free", "exactly ['roll', 'pitch', 'yaw']"),
    (("central_joint", "type"), "prismatic", "central_joint.type", "one of"),
])
def test_rotary_and_central_joint_fields(path, value, field, words):
    with pytest.raises(ModelError) as error:
        parse_platform_mechanism(_mutate(path, value, "hong_simulator"), "test.toml")
    assert error.value.field == field
    assert words in str(error.value)


@pytest.mark.parametrize("key, value, words", [
    ("ratio", 0.0, "ratio"), ("efficiency", 1.5, "(0, 1]"), ("torque_limit", -2.0, "torque_limit"),
    ("ratoi", 3.0, "did you mean .ratio."),
])
def test_transmission_fields(key, value, words):
    doc = copy.deepcopy(document("hong_simulator_geared"))
    doc["legs"][0]["transmission"][key] = value
    with pytest.raises(ModelError, match=words.replace("(", r"\(").replace("]", r"\]")):
        parse_platform_mechanism(doc, "test.toml")
