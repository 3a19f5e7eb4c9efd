"""Kim, Kim & Ahn design chain: exact ZOH, perfect tracking / ZPETC, admissible k_r, proofs, zpetc CLI."""

import json

import control
import numpy as np
import pytest
import sympy as sp

from symrep.cli.main import main
from symrep.control.discretisation import (continuous_plant, discrete_plant, s, z, zoh_discretise,
                                           zoh_symbolic, T)
from symrep.control.feedforward import design_feedforward, tracking_response
from symrep.control.repetitive import (admissible_gain_range, design_repetitive_controller,
                                       zero_phase_lowpass)
from symrep.apps.fuzzy_repetitive.design import (PRINTED_24, error_dynamics, exact_feedforward,
                                           paper_plant, perturbed_feedforward)
from symrep.errors import DomainError, SymrepError
from symrep.proofs.obligation import PASSING, REFUTED_AS_EXPECTED, discharge
from symrep.apps.fuzzy_repetitive.obligations import obligations

PLANTS = [  # (G(s) descending num, den, dt)
    ([1], [1, 25.452, 324], 0.04),          # (23) with Kd = 25.452: complex poles
    ([1], [1, 3, 3, 1], 0.5),               # triple real pole
    ([-1, 1], [1, 3, 2], 0.1),              # right-half-plane zero
    ([1, 3], [1, 2, 1, 0], 0.2),            # pole at 0 and a double pole
    ([2, 1], [1, 5], 0.05),                 # proper, not strictly: direct feedthrough
]


def _z_inverse(tf):
    num, den = np.asarray(tf.num[0][0], float), np.asarray(tf.den[0][0], float)
    return num / den[0], den / den[0]


@pytest.mark.parametrize("num, den, dt", PLANTS)
def test_zoh_matches_python_control(num, den, dt):
    plant, _ = zoh_discretise(continuous_plant(num, den), dt)
    ours_num, ours_den = _z_inverse(plant.tf())
    ref_num, ref_den = _z_inverse(control.c2d(control.tf(num, den), dt, "zoh"))
    ref_num = np.trim_zeros(ref_num, "f")
    # 1e-12 relative to the largest coefficient: c2d uses a matrix exponential in doubles.
    assert ours_num.shape == ref_num.shape and ours_den.shape == ref_den.shape
    assert np.allclose(ours_num, ref_num, rtol=1e-12, atol=1e-12 * np.abs(ref_num).max())
    assert np.allclose(ours_den, ref_den, rtol=1e-12, atol=1e-12)


def test_zoh_of_paper_plant_prints_as_24():
    plant = paper_plant()
    num, den = plant.numeric()
    assert plant.delay == 1
    # (24) prints the numerator in units of 1e-3 and every coefficient to 4 digits.
    assert [f"{c * 1e3:.4f}" for c in num] == list(PRINTED_24["num"])
    assert [f"{c:.4f}" for c in den] == ["1.0000"] + list(PRINTED_24["den"][1:])


def test_symbolic_zoh_keeps_parameters_and_substitutes_to_the_same_plant():
    G, values = error_dynamics()
    symbolic = zoh_symbolic(G)
    assert {str(x) for x in symbolic.free_symbols} == {"z", "T", "K_d", "K_p"}
    point = sp.Rational(3, 2) + sp.I / 3
    at_values = complex(sp.N(symbolic.subs(values).subs({T: sp.Rational(1, 25), z: point}), 30))
    expected = complex(sp.N(paper_plant().expression().subs(z, point), 30))
    assert abs(at_values - expected) <= 1e-12 * abs(expected)


def test_discrete_plant_reads_delay_and_rejects_bad_input():
    plant = discrete_plant([0, 0, 2, 1], [2, -1], 0.1)
    assert plant.delay == 2 and plant.num == (1, sp.Rational(1, 2)) and plant.den[0] == 1
    with pytest.raises(SymrepError, match="den"):
        discrete_plant([1], [0, 1], 0.1)
    with pytest.raises(SymrepError, match="dt"):
        discrete_plant([1], [1], 0.0)
    with pytest.raises(SymrepError, match=r"num\[1\]"):
        discrete_plant([1, "x"], [1], 0.1)


def test_paper_uses_perfect_tracking_and_its_gain_range_is_theorem_2():
    ff = exact_feedforward()
    assert ff.method == "perfect-tracking" and ff.preview == 1
    omega = np.linspace(0, np.pi / 0.04, 257)
    assert np.allclose(tracking_response(ff, omega), 1.0, atol=1e-12)
    gain_range = admissible_gain_range(ff)
    # Theorem 2: (0, 2); the bound is found numerically from H = 1 +- rounding.
    assert gain_range.lo == 0.0 and abs(gain_range.hi - 2.0) < 1e-9


def _direct_response(num, den, delay, f_num, f_den, preview, omega, dt):
    """H = G_f G_s z^N2 by direct polynomial evaluation (independent of python-control)."""
    w = np.exp(-1j * omega * dt)
    poly = lambda c: np.polyval(np.asarray(c, float)[::-1], w)  # noqa: E731
    return poly(f_num) / poly(f_den) * w**delay * poly(num) / poly(den) * w**-preview


@pytest.mark.parametrize("which", ["printed", "consistent"])
def test_perturbed_feedforward_range_against_a_direct_evaluation(which):
    ff, plant = perturbed_feedforward(which), paper_plant()
    gain_range = admissible_gain_range(ff, plant)
    omega = np.linspace(0, np.pi / plant.dt, 20001)
    h = _direct_response(*plant.numeric(), plant.delay, *ff.numeric(), ff.preview, omega, plant.dt)
    inside = [gain_range.lo + f * (gain_range.hi - gain_range.lo) for f in (1e-6, 0.5, 1 - 1e-6)]
    for k in inside:
        assert np.all(np.abs(1 - k * h) < 1)
    assert np.any(np.abs(1 - gain_range.hi * 1.001 * h) > 1)
    assert abs(h[0] - 0.7) < 0.02   # 10 % errors on A and B: DC gain of H about 0.71, not 1


def test_zpetc_on_a_zero_on_the_positive_real_axis():
    plant = discrete_plant([0, 1, -1.5, -1], [1, -0.5], 0.01)   # B = (1 - 2 z^-1)(1 + 0.5 z^-1)
    ff = design_feedforward(plant)
    assert ff.method == "zpetc" and ff.preview == 2 and ff.unstable_zeros == (2,)
    omega = np.linspace(0, np.pi / plant.dt, 101)
    h = tracking_response(ff, omega)
    expected = np.abs(1 - 2 * np.exp(-1j * omega * plant.dt)) ** 2   # |B-|^2 / B-(1)^2, B-(1) = -1
    assert np.allclose(h, expected, atol=1e-12)
    gain_range = admissible_gain_range(ff)
    assert abs(gain_range.hi - 2 / 9) < 1e-9   # max |B-|^2 = 9 at Nyquist


def test_zpetc_on_zoh_sampling_zero_and_rhp_zero():
    for G, dt in [(1 / (s + 1) ** 3, 0.5), ((1 - s) / ((s + 1) * (s + 2)), 0.1)]:
        plant, _ = zoh_discretise(G, dt)
        ff = design_feedforward(plant)
        assert ff.method == "zpetc" and len(ff.unstable_zeros) == 1
        omega = np.linspace(0, np.pi / dt, 101)
        h = tracking_response(ff, omega)
        assert np.max(np.abs(h.imag)) < 1e-9 * np.max(np.abs(h))    # zero phase
        assert abs(h[0] - 1) < 1e-9                                  # unit DC gain
    # a radius below the stable zero's modulus moves it into B- as well
    assert design_feedforward(paper_plant(), radius=0.5).method == "zpetc"


def test_gain_outside_the_range_is_refused_with_the_range():
    with pytest.raises(DomainError, match=r"kr: must lie in the admissible range \(0, 2\)"):
        design_repetitive_controller(exact_feedforward(), 100, 2.5)
    design, _ = design_repetitive_controller(exact_feedforward(), 100, 0.3, q=zero_phase_lowpass(1))
    assert design.q == (0.25, 0.5, 0.25) and 0 < design.kr_min < design.kr_max < 2
    with pytest.raises(SymrepError, match="period"):
        design_repetitive_controller(exact_feedforward(), 1, 0.3, q=zero_phase_lowpass(1))


def test_fuzzy_repetitive_obligations_pass_and_the_27_erratum_is_confirmed():
    results = {o.name: discharge(o) for o in obligations()}
    assert all(r.status in PASSING for r in results.values()), {
        n: (r.status, r.detail, r.residual) for n, r in results.items() if r.status not in PASSING}
    assert results["eq27_numerator_is_10_percent_of_24"].status == REFUTED_AS_EXPECTED
    assert results["perfect_tracking_identity"].status == "proved"


def test_zpetc_cli_json(capsys):
    assert main(["zpetc", "--discrete", "--num", "0", "1", "-1.5", "-1", "--den", "1", "-0.5",
                 "--dt", "0.01", "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["plant"] == {"num": [1.0, -1.5, -1.0], "den": [1.0, -0.5], "delay": 1, "dt": 0.01}
    assert doc["feedforward"]["num"] == [-2.0, 2.0, -0.5] and doc["preview"] == 2
    assert doc["unstable_zeros"] == [2.0] and abs(doc["kr_range"][1] - 2 / 9) < 1e-9
    assert main(["zpetc", "--num", "1", "--den", "1", "25.452", "324", "--dt", "0.04", "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["preview"] == 1 and doc["unstable_zeros"] == [] and doc["plant"]["delay"] == 1


def test_zpetc_cli_bad_input_names_the_field(capsys):
    assert main(["zpetc", "--num", "1", "--den", "1", "2", "--dt", "-1"]) == 2
    assert "dt: must be a finite number > 0" in capsys.readouterr().err
