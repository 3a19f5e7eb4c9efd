"""Dynamics of the platform kind (symrep.mechanics.platform_dynamics) against pinocchio's
closed-loop constraintDynamics (symrep.oracles.pinocchio_platform), per shipped platform model."""

import numpy as np
import pytest

from symrep.codegen.casadi_backend import casadi_function
from symrep.codegen.units.platform_mechanism import platform_dynamics_functions
from symrep.models import load_model
from symrep.oracles.pinocchio_platform import PinocchioPlatform

MODELS = ("hong_simulator", "stewart_6ups", "rotary_hexapod_6rss", "hong_simulator_geared")
TOLERANCE = 1e-10          # relative, issue 13 item 3


def _functions(name):
    model = load_model(name)
    specs = platform_dynamics_functions(model)
    return model, {key[len(model.name) + 1:]: casadi_function(spec) for key, spec in specs.items()}


def _states(model, count, seed):
    rng = np.random.default_rng(seed)
    low, high = (np.array([r[k] for r in model.ranges]) for k in (0, 1))
    for _ in range(count):
        span = high - low
        yield rng.uniform(low, high), rng.uniform(-2, 2, model.dof) * span, rng.uniform(-20, 20, model.dof) * span


def _relative(value, reference):
    return float(np.max(np.abs(value - reference)) / np.max(np.abs(reference)))


@pytest.mark.parametrize("name", MODELS)
def test_forward_dynamics_matches_pinocchio_constraint_dynamics(name):
    """x'' of symrep's forward dynamics = pinocchio's at random states in the declared pose range."""
    model, f = _functions(name)
    oracle = PinocchioPlatform(model)
    worst = 0.0
    for x, xd, a in _states(model, 5, 13):
        position, velocity = oracle.constraint_residual(x, xd)
        assert position < 1e-12 and velocity < 1e-12        # the oracle's state closes the loops
        tau = np.array(f["inverse_dynamics"](x, xd, a)).ravel()      # friction included
        a_symrep = np.array(f["forward_dynamics"](x, xd, tau)).ravel()
        assert _relative(a_symrep, a) < 1e-11           # forward(inverse(a)) = a
        q_dot = np.array(f["actuator_rates"](x, xd)[0]).ravel()
        tau_f = [leg.friction.coulomb * np.sign(w) + leg.friction.viscous * w for leg, w in zip(model.legs, q_dot)]
        a_pin = oracle.pose_accelerations(x, xd, tau - np.array(tau_f))  # pinocchio has no friction
        worst = max(worst, _relative(a_symrep, a_pin))
    assert worst < TOLERANCE, worst


def test_stewart_dynamics_obligations_are_proved():
    from symrep.proofs.obligation import PROVED, discharge
    from symrep.proofs.platform_mechanism import obligations

    results = {o.name: discharge(o) for o in obligations("stewart_6ups") if o.name.startswith("dynamics_")}
    assert set(results) == {"dynamics_M_symmetric_psd", "dynamics_Mdot_minus_2C_skew", "dynamics_actuator_space_skew"}
    for name, result in results.items():
        assert result.status == PROVED, (name, result.detail)


def test_the_rational_point_check_refutes_a_wrong_coriolis_matrix(monkeypatch):
    """C_x doubled: N + N^T = M_x' - 2 (C + C^T) != 0, found exactly and printed."""
    import copy

    import symrep.proofs.platform_dynamics as module
    from symrep.mechanics.platform_dynamics import derive_platform_dynamics

    model = load_model("hong_simulator")
    wrong = copy.copy(derive_platform_dynamics(model, closed_form=False))
    wrong.C = [[2 * e for e in row] for row in wrong.C]
    monkeypatch.setattr(module, "derive_platform_dynamics", lambda m, closed_form=True: wrong)
    verdict = module.check_skew(model)
    assert not verdict.holds and verdict.decided
    assert verdict.residual.startswith("(N + N^T) entry") and "at roll: tan/2=" in verdict.detail



def test_hong_platform_file_has_the_motion_simulator_kinds_dynamics():
    """hong_simulator (platform kind) reduced to the cranks: M_q = K^T M_x K, C_q v = K^T (C_x x' -
    M_x K J_ik' x'), g_q = K^T g_x equal the motion_simulator kind's structured M, C v, g (its emitted
    CasADi functions) at the same (q, v), 1e-12 relative."""
    from pathlib import Path

    import casadi as ca

    from symrep.kinematics.platform_ik import ik
    from symrep.runtime.native import GENERATED

    def load(name):
        return ca.Function.load(str(Path(GENERATED) / "casadi" / f"{name}.casadi"))

    model, f = _functions("hong_simulator")
    old = {k: load(f"motion_simulator_{k}") for k in ("mass_matrix", "coriolis_matrix", "gravity")}
    rng = np.random.default_rng(3)
    for _ in range(5):
        x, v = rng.uniform(-0.3, 0.3, 2), rng.uniform(-2, 2, 2)        # pose (rad) in the range, crank rates
        q = ik(model, x).values
        K = np.linalg.inv(np.array(f["actuator_rates"](x, np.zeros(2))[1]))
        xd = K @ v
        M, C, g = (np.array(a) for a in f["dynamics"](x, xd))
        bias = np.array(f["actuator_rates"](x, xd)[2]).ravel()
        M_q, Cv_q, g_q = K.T @ M @ K, K.T @ (C @ xd - M @ K @ bias), K.T @ g.ravel()
        assert _relative(M_q, np.array(old["mass_matrix"](q, x))) < 1e-12
        assert _relative(Cv_q, np.array(old["coriolis_matrix"](q, x, v)) @ v) < 1e-12
        assert _relative(g_q, np.array(old["gravity"](q, x)).ravel()) < 1e-12


def test_reflected_screw_inertia_of_ups_legs_matches_pinocchio_armature(tmp_path):
    """A UPS leg with a transmission (ball screw, N = 1000 rad/m, J_m = 2e-4 kg m^2: 200 kg reflected on
    the length) against pinocchio's armature on the prismatic joint."""
    from pathlib import Path

    import symrep.models

    text = (Path(symrep.models.__file__).parent / "data" / "stewart_6ups.toml").read_text()
    text = text.replace('name = "stewart_6ups"', 'name = "stewart_screw"').replace(
        "  [legs.friction]", "  [legs.transmission]\n  ratio = 1000.0\n  rotor_inertia = 2.0e-4\n  [legs.friction]")
    path = tmp_path / "stewart_screw.toml"
    path.write_text(text)
    model, f = _functions(str(path))
    assert all(leg.transmission.reflected_inertia == pytest.approx(200.0) for leg in model.legs)
    oracle = PinocchioPlatform(model)
    for x, xd, a in _states(model, 3, 5):
        M, C, g = (np.array(v) for v in f["dynamics"](x, xd))
        J = np.array(f["actuator_rates"](x, xd)[1])
        tau = np.linalg.solve(J.T, M @ a + C @ xd + g.ravel())       # friction-free actuator forces
        assert _relative(oracle.pose_accelerations(x, xd, tau), a) < TOLERANCE
