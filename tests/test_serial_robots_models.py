"""Serial-robot model files: DH tables (two named conventions), drives, friction, PUMA 560 data."""

import math
import warnings

import numpy as np
import pinocchio as pin
import pytest

from symrep.errors import ModelError
from symrep.models import load_model
from symrep.models.serial_chain import parse_serial_chain
from symrep.oracles.pinocchio_serial_chain import PinocchioDynamics, pinocchio_model


def _rz(t):
    T = np.eye(4)
    T[:2, :2] = [[math.cos(t), -math.sin(t)], [math.sin(t), math.cos(t)]]
    return T


def _rx(t):
    T = np.eye(4)
    T[1:3, 1:3] = [[math.cos(t), -math.sin(t)], [math.sin(t), math.cos(t)]]
    return T


def _tz(d):
    T = np.eye(4)
    T[2, 3] = d
    return T


def _tx(a):
    T = np.eye(4)
    T[0, 3] = a
    return T


ROWS = [dict(a=0.1, alpha=0.7, d=0.2, theta=0.3), dict(a=-0.25, alpha=-1.2, d=0.05, theta=-0.4),
        dict(a=0.0, alpha=1.5707963267948966, d=0.3, theta=0.0), dict(a=0.12, alpha=0.0, d=-0.1, theta=1.0)]
TYPES = ["revolute", "prismatic", "revolute", "revolute"]


def dh_document(convention):
    rows = []
    for i, (row, jtype) in enumerate(zip(ROWS, TYPES)):
        rows.append({**row, "name": f"j{i}", "type": jtype,
                     "link": {"mass": 1.0 + i, "com": [0.01 * i, -0.02, 0.03 + 0.01 * i],
                              "inertia": [[0.02, 0.001, 0.0], [0.001, 0.03, 0.0], [0.0, 0.0, 0.025]]},
                     "friction": {"coulomb": 0.1, "viscous": 0.2}})
    return {"model": {"name": "dh", "kind": "serial_chain", "description": "d", "source": "s",
                      "gravity": [0.0, 0.0, -9.81], "dh_convention": convention}, "dh": rows}


def table_frames(convention, q):
    """World transforms of the table's link frames 1..n, straight from the convention's formula."""
    T, frames = np.eye(4), []
    for row, jtype, qi in zip(ROWS, TYPES, q):
        theta = row["theta"] + (qi if jtype == "revolute" else 0.0)
        d = row["d"] + (qi if jtype == "prismatic" else 0.0)
        if convention == "standard":       # Corke: Rz(theta) Tz(d) Tx(a) Rx(alpha)
            T = T @ _rz(theta) @ _tz(d) @ _tx(row["a"]) @ _rx(row["alpha"])
        else:                              # Craig: Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(theta_i) Tz(d_i)
            T = T @ _rx(row["alpha"]) @ _tx(row["a"]) @ _rz(theta) @ _tz(d)
        frames.append(T)
    return frames


@pytest.mark.parametrize("convention", ["standard", "modified"])
def test_dh_tables_place_joints_links_and_tool_as_the_convention_says(convention):
    model = parse_serial_chain(dh_document(convention), "dh.toml")
    pmodel = pinocchio_model(model)
    data = pmodel.createData()
    rng = np.random.default_rng(4)
    for _ in range(20):
        q = rng.uniform(-2, 2, 4)
        frames = table_frames(convention, q)
        pin.framesForwardKinematics(pmodel, data, q)
        tool = data.oMf[pmodel.getFrameId("tool")]
        np.testing.assert_allclose(tool.homogeneous, frames[-1], atol=1e-14)
        for i, link in enumerate(dh_document(convention)["dh"]):
            com_world = frames[i] @ np.array([*link["link"]["com"], 1.0])    # data given in frame i
            np.testing.assert_allclose(data.oMi[i + 1].act(pmodel.inertias[i + 1].lever), com_world[:3], atol=1e-14)


def test_puma560_is_corkes_model_with_drives_and_friction():
    with pytest.warns(UserWarning, match=r"dh\[2\].link.inertia.*0.0125 \+ 0.066 < 0.086"):
        model = load_model("puma560")
    first = model.joints[0]
    assert first.link.mass == 0.0 and first.armature == pytest.approx(200e-6 * 62.6111 ** 2, rel=1e-15)
    assert ((first.friction.coulomb, first.friction.coulomb_negative)
            == pytest.approx((62.6111 * 0.395, 62.6111 * 0.435)))
    # Corke's "qn" pose through the table's (d, a, alpha) columns, multiplied out here
    table = [(0, 0, math.pi / 2), (0, 0.4318, 0), (0.15005, 0.0203, -math.pi / 2), (0.4318, 0, math.pi / 2),
             (0, 0, -math.pi / 2), (0, 0, 0)]
    qn = [0, math.pi / 4, math.pi, 0, math.pi / 4, 0]
    T = np.eye(4)
    for (d, a, alpha), qi in zip(table, qn):
        T = T @ _rz(qi) @ _tz(d) @ _tx(a) @ _rx(alpha)
    R, p = PinocchioDynamics(model).tip_placement(qn)
    np.testing.assert_allclose(p, T[:3, 3], atol=1e-15)
    np.testing.assert_allclose(R, T[:3, :3], atol=1e-15)


def test_asymmetric_friction_and_armature_reach_the_oracle():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        model = load_model("puma560")
    oracle = PinocchioDynamics(model)
    q, a = np.zeros(6), np.zeros(6)
    up, down = oracle.inverse_dynamics(q, np.full(6, 1e-9), a), oracle.inverse_dynamics(q, np.full(6, -1e-9), a)
    assert up[0] - down[0] == pytest.approx(62.6111 * (0.395 + 0.435), rel=1e-6)
    assert oracle.model.armature[0] == model.joints[0].armature


@pytest.mark.parametrize("change, field, rule", [
    ({"dh_convention": "khalil"}, "model.dh_convention", "['standard', 'modified']"),
    ({"gear": 0.0}, "dh[0].drive.gear_ratio", "non-zero"),
    ({"rotor": -1.0}, "dh[0].drive.rotor_inertia", ">= 0"),
    ({"alpha": float("nan")}, "dh[0].alpha", "finite"),
])
def test_bad_dh_and_drive_fields_are_named(change, field, rule):
    document = dh_document("standard")
    if "dh_convention" in change:
        document["model"]["dh_convention"] = change["dh_convention"]
    if "gear" in change:
        document["dh"][0]["drive"] = {"rotor_inertia": 1e-4, "gear_ratio": change["gear"]}
    if "rotor" in change:
        document["dh"][0]["drive"] = {"rotor_inertia": change["rotor"]}
    if "alpha" in change:
        document["dh"][0]["alpha"] = change["alpha"]
    with pytest.raises(ModelError) as info:
        parse_serial_chain(document, "dh.toml")
    assert info.value.field == field and rule in str(info.value)
