"""Model files are validated field by field; every rule names the field and the valid range."""

import re

import pytest

from symrep.errors import ModelError
from symrep.models import available_models, load_model
from symrep.models.loading import resolve_model_path

SCARA_TEXT = resolve_model_path("scara").read_text()


def write_variant(tmp_path, old, new, count=1):
    assert old in SCARA_TEXT, old
    path = tmp_path / "variant.toml"
    path.write_text(SCARA_TEXT.replace(old, new, count))
    return path


def test_shipped_scara_loads_with_the_documented_pelican_values():
    model = load_model("scara")
    assert "scara" in available_models()
    assert model.kind == "serial_chain" and model.nq == 2
    link1, link2 = model.joints[0].link, model.joints[1].link
    assert (link1.mass, link1.com[0], link1.inertia[2][2]) == (6.5225, 0.0983, 0.1213)
    assert (link2.mass, link2.com[0], model.joints[1].origin_xyz[0]) == (2.0458, 0.0229, 0.26)
    assert model.gravity == (0.0, 0.0, 0.0)


def test_a_user_path_loads_like_a_shipped_name(tmp_path):
    path = tmp_path / "mine.toml"
    path.write_text(SCARA_TEXT.replace('name = "scara"', 'name = "mine"'))
    assert load_model(path).name == "mine"
    assert load_model(str(path)).joints == load_model("scara").joints


@pytest.mark.parametrize("old, new, field, rule", [
    ("mass = 6.5225", "mass = -6.5225", "joints[0].link.mass", ">= 0"),
    ("mass = 2.0458", "mass = nan", "joints[1].link.mass", "finite"),
    ("mass = 2.0458", "mass = inf", "joints[1].link.mass", "finite"),
    ("mass = 2.0458", 'mass = "heavy"', "joints[1].link.mass", "finite number"),
    ("mass = 2.0458", "mass = true", "joints[1].link.mass", "finite number"),
    ("coulomb = 7.17", "coulomb = -7.17", "joints[0].friction.coulomb", ">= 0"),
    ("viscous = 0.175", "viscous = -1", "joints[1].friction.viscous", ">= 0"),
    ("com = [0.0983, 0.0, 0.0]", "com = [0.0983, 0.0]", "joints[0].link.com", "list of 3"),
    ("origin_xyz = [0.26, 0.0, 0.0]", "origin_xyz = [0.26, nan, 0.0]", "joints[1].origin_xyz[1]", "finite"),
    ("[[0.0058, 0.0, 0.0], [0.0, 0.0058, 0.0], [0.0, 0.0, 0.0116]]",
     "[[0.0058, 0.001, 0.0], [0.0, 0.0058, 0.0], [0.0, 0.0, 0.0116]]", "joints[1].link.inertia", "symmetric"),
    ("[[0.0058, 0.0, 0.0], [0.0, 0.0058, 0.0], [0.0, 0.0, 0.0116]]",
     "[[0.0058, 0.0, 0.0], [0.0, -0.0058, 0.0], [0.0, 0.0, 0.0116]]", "joints[1].link.inertia",
     "positive semi-definite"),
    ('axis = [0.0, 0.0, 1.0]\n  [joints.link]\n  mass = 2.0458',
     'axis = [0.0, 0.0, 2.0]\n  [joints.link]\n  mass = 2.0458', "joints[1].axis", "unit vector"),
    ('type = "revolute"', 'type = "spherical"', "joints[0].type", "'prismatic'"),
    ('name = "theta2"', 'name = "theta1"', "joints[].name", "unique"),
    ('kind = "serial_chain"', 'kind = "tensegrity"', "model.kind", "must be one of"),
    ("gravity = [0.0, 0.0, 0.0]", "gravity = [0.0, 0.0]", "model.gravity", "list of 3"),
])
def test_each_invalid_field_is_named_with_its_rule(tmp_path, old, new, field, rule):
    path = write_variant(tmp_path, old, new)
    with pytest.raises(ModelError) as info:
        load_model(path)
    message = str(info.value)
    assert info.value.field == field, message
    assert rule in message and str(path) in message


def test_what_physics_allows_is_accepted_and_the_triangle_inequality_only_warned(tmp_path):
    """Zero mass, a PSD (singular) inertia: valid; principal moments violating the triangle
    inequality: a warning with the numbers, not a refusal."""
    massless = write_variant(tmp_path, "mass = 6.5225", "mass = 0.0")
    assert load_model(massless).joints[0].link.mass == 0.0
    thin = write_variant(tmp_path, "[[0.0058, 0.0, 0.0], [0.0, 0.0058, 0.0], [0.0, 0.0, 0.0116]]",
                         "[[0.0, 0.0, 0.0], [0.0, 0.0, 0.0], [0.0, 0.0, 0.0116]]")
    with pytest.warns(UserWarning, match=r"triangle inequality \(0 \+ 0 < 0.0116\)"):
        assert load_model(thin).joints[1].link.inertia[2][2] == 0.0116


def test_only_a_singular_mass_matrix_is_refused_naming_the_joint(tmp_path):
    """The last link massless and without inertia about its (vertical) axis: M(q) is singular."""
    text = SCARA_TEXT.replace("mass = 2.0458", "mass = 0.0").replace(
        "[[0.0058, 0.0, 0.0], [0.0, 0.0058, 0.0], [0.0, 0.0, 0.0116]]",
        "[[0.0058, 0.0, 0.0], [0.0, 0.0058, 0.0], [0.0, 0.0, 0.0]]")
    path = tmp_path / "singular.toml"
    path.write_text(text)
    with pytest.raises(ModelError) as info:
        load_model(path)
    assert info.value.field == "joints[1]" and "'theta2'" in str(info.value) and "singular" in str(info.value)


@pytest.mark.parametrize("removed, field", [
    ("  mass = 6.5225                # kg, m1\n", "joints[0].link.mass"),
    ("  [joints.friction]\n  coulomb = 1.734              # N m, fc2\n  viscous = 0.175              # N m s/rad, fv2\n",
     "joints[1].friction"),
    ('source = "Kelly, Santibanez, Loria (2005), Control of Robot Manipulators in Joint Space, Table 5.1"\n',
     "model.source"),
])
def test_missing_fields_are_named(tmp_path, removed, field):
    path = write_variant(tmp_path, removed, "")
    with pytest.raises(ModelError, match=re.escape(field) + ".*required"):
        load_model(path)


def test_unknown_model_lists_the_shipped_ones():
    with pytest.raises(ModelError, match=r"must be one of \[.*'scara'.*\] or a path"):
        load_model("no_such_model")


def test_invalid_toml_syntax_is_reported_with_the_file(tmp_path):
    path = tmp_path / "broken.toml"
    path.write_text("[model\nname = 1")
    with pytest.raises(ModelError, match="valid TOML"):
        load_model(path)


def test_nan_is_not_silently_accepted_anywhere_numeric(tmp_path):
    # Every numeric literal of the joint tables (comments excluded), replaced by nan one at a time,
    # must be refused with a "finite" rule.
    lines = SCARA_TEXT.splitlines(keepends=True)
    start = next(i for i, line in enumerate(lines) if line.startswith("[[joints]]"))
    replaced = 0
    for index in range(start, len(lines)):
        code = lines[index].split("#", 1)[0]
        for match in re.finditer(r"(?<![\w.])-?\d+\.\d+(?![\w.])", code):
            variant = lines[:index] + [code[:match.start()] + "nan" + code[match.end():] + "\n"] + lines[index + 1:]
            path = tmp_path / "nan.toml"
            path.write_text("".join(variant))
            with pytest.raises(ModelError, match="finite"):
                load_model(path)
            replaced += 1
    assert replaced == 2 * (3 + 3 + 1 + 3 + 9 + 2)  # per joint: origin, axis, mass, com, inertia, friction


def test_issue_11_tables_report_every_problem_in_one_load(tmp_path):
    puma = resolve_model_path("puma560").read_text()
    assert 'dh_convention = "standard"' in puma and "coulomb_negative" in puma and "[dh.drive]" in puma
    bad = (puma.replace('dh_convention = "standard"', 'dh_convention = "craig"')
               .replace("[dh.drive]", "[dh.drive]\ngear_ration = 2.0", 1)
               .replace("  coulomb_negative =", "  coulomb = 1.0\n  coulomb_negative =", 1))
    path = tmp_path / "puma.toml"
    path.write_text(bad)
    with pytest.raises(ModelError) as caught:
        load_model(path)
    lines = [str(e) for e in caught.value.errors]
    assert any(line.startswith("model.dh_convention") and "['standard', 'modified']" in line for line in lines)
    assert any("unknown key 'gear_ration'" in line and "did you mean 'gear_ratio'?" in line for line in lines)
    assert any(".friction.coulomb" in line and "coulomb_positive" in line for line in lines)
