"""URDF import through pinocchio's parser: shipped models reproduce, chains only, locks, rounding."""

import sysconfig
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

from symrep.cli.import_robot import import_text
from symrep.cli.main import main
from symrep.errors import ModelError
from symrep.models import load_model
from symrep.models.loading import DATA_DIR
from symrep.oracles.pinocchio_serial_chain import PinocchioDynamics

# example-robot-data (a test dependency) ships its URDFs in the cmeel prefix of the environment
ROBOTS = Path(sysconfig.get_paths()["purelib"]) / "cmeel.prefix" / "share" / "example-robot-data" / "robots"
PANDA = ROBOTS / "panda_description" / "urdf" / "panda.urdf"
UR5 = ROBOTS / "ur_description" / "urdf" / "ur5_robot.urdf"

TILTED_URDF = (Path(__file__).resolve().parent / "data" / "tilted_arm.urdf").read_text()


def _body(path):
    """A shipped file without its citation header (the lines before the import's own header)."""
    text = path.read_text()
    return text[text.index("# Imported by `symrep import`"):]


def test_shipped_panda_and_ur5_are_reproduced_by_reimport():
    assert _body(DATA_DIR / "panda.toml") == import_text(PANDA, tip="panda_hand_tcp")
    assert _body(DATA_DIR / "ur5.toml") == import_text(UR5)


def test_a_urdf_path_is_accepted_wherever_a_model_is():
    assert load_model(UR5).joints == load_model("ur5").joints
    assert load_model(UR5).tip == load_model("ur5").tip


def test_rounded_angles_change_the_dynamics_by_less_than_1e_10():
    """URDF pi/2 printed to 11 digits (4.9e-12 rad short) is rounded on import; measure the effect."""
    urdf = pin.buildModelFromUrdf(str(UR5))
    urdf_data = urdf.createData()
    ours = PinocchioDynamics(load_model("ur5"))
    rng = np.random.default_rng(0)
    for _ in range(100):
        q, v, a = rng.uniform(-3, 3, (3, 6))
        M_urdf = pin.crba(urdf, urdf_data, q)
        M_urdf = np.triu(M_urdf) + np.triu(M_urdf, 1).T
        assert np.max(np.abs(ours.M(q) - M_urdf)) <= 1e-10 * np.max(np.abs(M_urdf))
        tau = pin.rnea(urdf, urdf_data, q, v, a)
        assert np.max(np.abs(ours.inverse_dynamics(q, v, a) - tau)) <= 1e-10 * np.max(np.abs(tau))


def test_tilted_prismatic_continuous_and_massless_links_import_exactly(tmp_path):
    path = tmp_path / "tilted.urdf"
    path.write_text(TILTED_URDF)
    model = load_model(path)
    assert model.name == "tilted_test" and [j.type for j in model.joints] == ["revolute", "prismatic", "continuous"]
    assert model.joints[1].link.mass == 0.0 and model.tip.name == "tool"   # l2 is massless
    assert (model.joints[0].friction.coulomb, model.joints[0].friction.viscous) == (0.4, 0.2)
    urdf = pin.buildModelFromUrdf(str(path))
    data = urdf.createData()
    ours = PinocchioDynamics(model)
    rng = np.random.default_rng(1)
    for _ in range(50):
        q, v, a = rng.uniform(-2, 2, (3, 3))
        q_urdf = np.array([q[0], q[1], np.cos(q[2]), np.sin(q[2])])   # continuous: (cos, sin)
        tau = pin.rnea(urdf, data, q_urdf, v, a) + np.array([0.4 * np.sign(v[0]) + 0.2 * v[0], 0, 0])
        assert np.max(np.abs(ours.inverse_dynamics(q, v, a) - tau)) <= 1e-12 * np.max(np.abs(tau))


def test_branching_trees_are_refused_and_sub_chains_chosen(tmp_path, capsys):
    with pytest.raises(ModelError, match=r"'panda_finger_joint1', 'panda_finger_joint2'\] branch from 'panda_joint7'"):
        load_model(PANDA)
    out = tmp_path / "p.toml"
    assert main(["import", str(PANDA), "-o", str(out)]) == 2 and not out.exists()
    assert "--tip FRAME" in capsys.readouterr().err
    locked = tmp_path / "locked.toml"
    assert main(["import", str(PANDA), "--lock", "panda_finger_joint1=0.02", "--lock",
                 "panda_finger_joint2=0.02", "-o", str(locked)]) == 0
    hand = load_model(locked).joints[6].link
    assert hand.mass == pytest.approx(load_model("panda").joints[6].link.mass, rel=1e-15)   # fingers merged
    assert hand.com != load_model("panda").joints[6].link.com                               # at 2 cm, not 0


@pytest.mark.parametrize("args, message", [
    (["--tip", "no_such_frame"], "--tip"), (["--lock", "panda_joint9=0"], "--lock"),
    (["--lock", "panda_joint1"], "JOINT=VALUE"), (["--lock", "panda_joint1=nan"], "finite"),
])
def test_bad_import_arguments_are_one_line_errors(capsys, args, message):
    assert main(["import", str(PANDA), *args]) == 2
    err = capsys.readouterr().err
    assert message in err and "Traceback" not in err and err.count("\n") == 1
