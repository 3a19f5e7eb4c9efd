"""Kim, Kim & Ahn controller: fuzzy tuner vs scikit-fuzzy, Python controller (7), generated C controller
vs Python (SIL), bad input, and a short closed-loop run through ``symrep simulate``."""

import ctypes
import dataclasses
import json
import math

import numpy as np
import pytest
import skfuzzy

from symrep.cli.main import main
from symrep.control.fuzzy_tuner import FuzzyTuner
from symrep.control.repetitive_controller import DiscreteRepetitiveController
from symrep.apps.fuzzy_repetitive.design import controller_designs
from symrep.errors import DomainError, SymrepError
from symrep.apps.fuzzy_repetitive.reproduction import run_native, run_python_controller
from symrep.apps.fuzzy_repetitive.native import NativeFuzzyRepetitive, builtin_config, structures


def _skfuzzy_exponent(tuner, E, dE):
    """Table 1 by scikit-fuzzy: memberships on fine universes, fmin/fmax, defuzz centroid."""
    x_e, x_de = np.linspace(0, 1, 101), np.linspace(-1, 1, 201)
    lo, hi, points = tuner.universe
    x_out = np.linspace(lo, hi, points)
    mu_e = [skfuzzy.interp_membership(x_e, skfuzzy.trimf(x_e, list(t)), E) for t in tuner.e_sets]
    mu_de = [skfuzzy.interp_membership(x_de, skfuzzy.trimf(x_de, list(t)), dE) for t in tuner.de_sets]
    aggregate = np.zeros_like(x_out)
    for i, row in enumerate(tuner.rule_indices()):
        for j, out in enumerate(row):
            clipped = np.fmin(min(mu_de[i], mu_e[j]), skfuzzy.trimf(x_out, list(tuner.out_sets[out])))
            aggregate = np.fmax(aggregate, clipped)
    return skfuzzy.defuzz(x_out, aggregate, "centroid") if aggregate.any() else 0.0


def test_fuzzy_tuner_matches_scikit_fuzzy_on_a_grid():
    tuner = FuzzyTuner()
    worst = 0.0
    for E in np.linspace(0, 1, 21):
        for dE in np.linspace(-1, 1, 21):
            worst = max(worst, abs(tuner.exponent(E, dE) - _skfuzzy_exponent(tuner, E, dE)))
    # Same quantity, different summation order and grid arithmetic: agreement to rounding level.
    assert worst < 1e-9


def test_fuzzy_tuner_follows_table_1():
    tuner = FuzzyTuner()
    assert abs(tuner.exponent(0.0, 0.0)) < 1e-15                # ZR, ZO -> NC (centroid of NC = 0)
    assert tuner.exponent(1.0, 0.0) > 0.6                        # VL, ZO -> MB
    assert tuner.exponent(1.0, 1.0) < -0.6                       # VL, PM -> DB
    assert tuner.exponent(0.6, -0.5) > 0                         # MD, NS -> MC: multiply
    with pytest.raises(SymrepError, match="base"):
        FuzzyTuner(base=1.0)
    with pytest.raises(SymrepError, match="e_sets"):
        FuzzyTuner(e_sets=((0, 1, 0.5),) * 6)


def _design(tuning="fuzzy", gf="exact"):
    return controller_designs()[(gf, tuning)]


def test_python_controller_implements_7():
    design, _ = _design("fixed")
    controller = DiscreteRepetitiveController(design)
    rng = np.random.default_rng(0)
    e = rng.normal(size=3 * design.period)
    u = np.array([controller.step(x) for x in e])
    # f = G_f e by direct recursion, then (7): u(k + N) = u(k) + k_r f(k + N2)
    b, a = design.gf_num, design.gf_den
    f = np.zeros_like(e)
    for k in range(len(e)):
        f[k] = sum(b[i] * e[k - i] for i in range(len(b)) if k - i >= 0) - sum(
            a[i] * f[k - i] for i in range(1, len(a)) if k - i >= 0)
    N, N2 = design.period, design.preview
    expected = np.zeros_like(e)
    for k in range(N - N2, len(e)):   # u_r(k) = 0 for k < 0
        expected[k] = (expected[k - N] if k >= N else 0.0) + design.kr * f[k - N + N2]
    assert np.allclose(u, expected, rtol=1e-12, atol=1e-12 * np.abs(expected).max())
    with pytest.raises(DomainError, match="e: must be finite"):
        controller.step(math.nan)


def test_tuned_gain_is_clamped():
    design, tuner = _design("fuzzy")
    design = dataclasses.replace(design, kr_max=0.35)
    controller = DiscreteRepetitiveController(design, tuner)
    for p in range(6):   # error shrinking slowly from a large value: the rules multiply k_r
        for k in range(design.period):
            controller.step((0.9 ** p) * math.sin(2 * math.pi * k / design.period))
    assert controller.kr == 0.35 and max(controller.gains) == 0.35


def _error_sequence(periods, period):
    k = np.arange(periods * period)
    return 0.3 * np.exp(-k / (2.5 * period)) * np.sin(2 * np.pi * k / period) + 0.01 * np.cos(0.7 * k)


@pytest.mark.parametrize("gf, tuning", [("exact", "fuzzy"), ("perturbed", "fixed")])
def test_generated_controller_matches_python(gf, tuning):
    design, tuner = _design(tuning, gf)
    native = NativeFuzzyRepetitive(builtin_config(f"{gf}_{tuning}"))
    python = DiscreteRepetitiveController(design, tuner)
    worst = 0.0
    for e in _error_sequence(8, design.period):
        u_c, status = native.step(e)
        assert status == "SYMREP_OK"
        worst = max(worst, abs(u_c - python.step(e)), abs(native.gain - python.kr))
    assert worst <= 1e-12       # same operations in the same order
    if tuning == "fuzzy":
        assert python.kr != design.kr   # the tuner did act
    native.reset()
    assert native.step(0.1)[0] == 0.0 and native.gain == design.kr


def test_generated_controller_rejects_nonfinite_input_and_bad_config():
    native = NativeFuzzyRepetitive(builtin_config("exact_fuzzy"))
    for e in _error_sequence(1, 100)[:50]:
        native.step(e)
    before = ctypes.string_at(ctypes.addressof(native.state), ctypes.sizeof(native.state))
    for bad in (math.nan, math.inf, -math.inf):
        assert native.step(bad)[1] == "SYMREP_ERR_NONFINITE_INPUT"
    assert ctypes.string_at(ctypes.addressof(native.state), ctypes.sizeof(native.state)) == before
    Config = structures()[0]
    config = Config.from_buffer_copy(builtin_config("exact_fixed"))
    config.period = 0
    with pytest.raises(SymrepError, match="SYMREP_ERR_ARGUMENT"):
        NativeFuzzyRepetitive(config)
    config = Config.from_buffer_copy(builtin_config("exact_fixed"))
    config.kr = config.kr_max * 2
    with pytest.raises(SymrepError, match="SYMREP_ERR_ARGUMENT"):
        NativeFuzzyRepetitive(config)


def test_closed_loop_sil_generated_equals_python_controller():
    native = run_native("perturbed", "fuzzy", 4, 10)
    python = run_python_controller("perturbed", "fuzzy", 4, 10)
    for key in ("e", "ur", "gain", "e_fine"):
        assert np.max(np.abs(native[key] - python[key])) <= 1e-9, key
    assert np.all(np.isfinite(native["e_fine"]))


def test_simulate_cli_json_shape(capsys, tmp_path):
    assert main(["simulate", "fuzzy-repetitive", "--json", "--out", str(tmp_path), "--param", "periods=3",
                 "--param", "substeps=10", "--param", "sil=0", "--param", "halving_check=0"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert [(c["gf"], c["tuning"]) for c in doc["cases"]] == [
        ("exact", "fixed"), ("exact", "fuzzy"), ("perturbed", "fixed"), ("perturbed", "fuzzy")]
    for case in doc["cases"]:
        assert len(case["convergence_time_s"]) == 2 and len(case["final_gain"]) == 2
    assert len(doc["plots"]) == 5 and all((tmp_path / p).exists() for p in doc["plots"])
    assert main(["simulate", "fuzzy-repetitive", "--param", "periods=1"]) == 2
    assert "periods: must be an integer in [3, 200]" in capsys.readouterr().err


def test_generated_controller_with_a_q_filter_matches_python():
    design, tuner = _design("fuzzy", "perturbed")
    q = (0.0625, 0.25, 0.375, 0.25, 0.0625)          # binomial order 2: nq = 2
    python = DiscreteRepetitiveController(dataclasses.replace(design, q=q), tuner)
    config = structures()[0].from_buffer_copy(builtin_config("perturbed_fuzzy"))
    config.nq = 2
    for i, tap in enumerate(q):
        config.q[i] = tap
    native = NativeFuzzyRepetitive(config)
    worst = 0.0
    for e in _error_sequence(6, design.period):
        u_c, status = native.step(e)
        assert status == "SYMREP_OK"
        worst = max(worst, abs(u_c - python.step(e)), abs(native.gain - python.kr))
    assert worst <= 1e-12 and python.kr != design.kr
