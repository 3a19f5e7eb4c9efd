"""Tuning-law predictions (41), (46): computed for any grid; the paper's columns as targets."""

import math

import pytest

from symrep.apps.hinf_pid import tuning
from symrep.errors import SymrepError

# The paper prints the predicted ratios to 4 decimals: agreement to half a unit of the last digit.
PRINT_TOLERANCE = 0.5e-4


def test_table1_predicted_column_matches_the_paper():
    predicted = tuning.table1_predictions()
    assert [(k, g) for k, g, _ in predicted] == [(r.k, r.gamma) for r in tuning.PAPER_TABLE1]
    for (_, _, ours), paper in zip(predicted, tuning.PAPER_TABLE1):
        if paper.predicted_ratio is None:
            assert ours is None
        else:
            assert abs(ours - paper.predicted_ratio) <= PRINT_TOLERANCE


def test_prediction_41_is_the_ratio_of_the_composite_gain():
    k, gu, gc = 7.5, 0.3, 0.1
    f = lambda g: g**2 / math.sqrt(2 * k * g**2 + 1)  # noqa: E731
    assert tuning.predicted_ratio_41(k, gu, gc) == pytest.approx(f(gu) / f(gc), rel=1e-14)


def test_table2_prediction_scales_with_a_common_factor_only():
    rows = tuning.table2_predictions()
    assert rows[1][2] == pytest.approx(1.5, rel=1e-15)          # the paper's printed 1.5
    assert rows[2][2] == pytest.approx(4 / 3, rel=1e-15)        # 60/45, not the text's "1.5 each"
    assert tuning.predicted_ratio_46(30, 120, 60, 200) is None  # not a common factor: (46) is silent


def test_bad_grid_values_are_rejected_with_the_field_name():
    with pytest.raises(SymrepError, match="gamma"):
        tuning.predicted_ratio_41(2, 0.28, -0.14)
    with pytest.raises(SymrepError, match="k"):
        tuning.composite_gain(float("nan"), 0.1)
