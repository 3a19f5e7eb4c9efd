"""Hong (2007) geometry is validated TOML data: defaults, the printed c2, and clear errors."""

import pytest

from symrep.errors import ModelError
from symrep.models import load_model
from symrep.models.loading import resolve_model_path

TEXT = resolve_model_path("motion_simulator").read_text()


def variant(tmp_path, old, new):
    assert old in TEXT, old
    path = tmp_path / "variant.toml"
    path.write_text(TEXT.replace(old, new, 1))
    return path


def test_default_geometry_is_eq20_with_the_mirrored_c2():
    model = load_model("motion_simulator")
    assert model.kind == "motion_simulator"
    assert model.legs[0].c == (0.34, -0.502, 0.107) and model.legs[1].c == (-0.34, -0.502, 0.107)
    assert model.legs[0].a == (0.34, -0.441, -0.615) and model.legs[1].a == (-0.34, -0.441, -0.615)
    assert (model.m, model.n, model.platform.mass) == (0.3, 0.7, 750.0)
    assert [leg.branch for leg in model.legs] == [1, -1]


def test_printed_c2_loads():
    assert load_model("motion_simulator_printed_c2").legs[1].c == (-0.34, 0.502, 0.107)


@pytest.mark.parametrize("old, new, field, rule", [
    ("branch = 1 ", "branch = 2 ", "legs[0].branch", "1 or -1"),
    ("branch = -1 ", "branch = true ", "legs[1].branch", "1 or -1"),
    ("rod_length = 0.7", "rod_length = -0.7", "geometry.rod_length", "> 0"),
    ("crank_length = 0.3", "crank_length = nan", "geometry.crank_length", "finite"),
    ("c = [0.34, -0.502, 0.107]", "c = [0.34, -0.502]", "legs[0].c", "list of 3"),
    ("com = 0.15 ", "com = 0.45 ", "legs[0].crank.com", "on the crank"),
    ("mass = 750.0", "mass = 0.0", "platform.mass", "> 0"),
    ("axial_inertia = 0.002 ", "axial_inertia = 0.0 ", "legs[0].rod.axial_inertia", "> 0"),
    ("roll_deg = [-20.0, 20.0]", "roll_deg = [20.0, -20.0]", "workspace.roll_deg", "-90 < low < high < 90"),
    ("coulomb = 8.0 ", "coulomb = -8.0 ", "legs[0].friction.coulomb", ">= 0"),
    ("segments_s = [2.0, 3.0, 2.0]", "segments_s = [2.0, 0.0, 2.0]", "reference.segments_s[1]", "> 0"),
    ("segments_s = [2.0, 3.0, 2.0]", "segments_s = 2.0", "reference.segments_s", "list of 1 to 101"),
    ("roll_deg = [0.0, 15.0, -15.0, 0.0]", "roll_deg = [0.0, 15.0, 0.0]", "reference.roll_deg", "list of 4"),
    ("pitch_deg = [0.0, -10.0, 10.0, 0.0]", "pitch_deg = [0.0, -100.0, 10.0, 0.0]", "reference.pitch_deg[1]",
     "<= 90"),
    ("duration_s = 8.0", "duration_s = 6.0", "reference.duration_s", ">= the sum of segments_s (7 s)"),
    ("duration_s = 8.0", "durations = 8.0", "reference.durations", "unknown key"),
])
def test_bad_fields_name_the_field_and_the_valid_range(tmp_path, old, new, field, rule):
    with pytest.raises(ModelError) as error:
        load_model(variant(tmp_path, old, new))
    assert error.value.field == field and rule in str(error.value)


def test_exactly_two_legs_are_required(tmp_path):
    cut = TEXT[:TEXT.index('[[legs]]\nname = "leg2"')] + TEXT[TEXT.index("[platform]"):]
    path = tmp_path / "one_leg.toml"
    path.write_text(cut)
    with pytest.raises(ModelError, match="exactly 2"):
        load_model(path)


def test_the_reference_is_data_of_the_model():
    from symrep.kinematics.trajectories import reference_pose, reference_profiles
    import numpy as np

    model = load_model("motion_simulator")
    roll, pitch, duration = reference_profiles(model)
    assert duration == 8.0 and roll.durations == (2.0, 3.0, 2.0)
    x, xd, xdd = reference_pose(model, np.array([0.0, 2.0, 5.0, 7.0]))
    assert np.allclose(np.degrees(x), [[0, 0], [15, -10], [-15, 10], [0, 0]], rtol=0, atol=1e-12)
    assert not np.any(xd) and not np.any(xdd)


def test_a_model_without_reference_says_so():
    from symrep.errors import SymrepError
    from symrep.kinematics.trajectories import reference_pose

    model = load_model("motion_simulator_printed_c2")
    assert model.reference is None
    with pytest.raises(SymrepError, match=r"has no \[reference\] table"):
        reference_pose(model, [0.0])
