"""TTC, TET (Eq. 35) and TIT (Eq. 36, and Minderhoud and Bovy's form)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from sumo_platoon.errors import ParameterError
from sumo_platoon.measures import ttc
from sumo_platoon.measures.ttc import tet_s, tit, ttc_s

NAN, INF = math.nan, math.inf


def test_ttc_by_hand():
    gap = np.array([20.0, 20.0, 20.0, 3.0, -1.0])
    v_f = np.array([30.0, 25.0, 20.0, 31.5, 30.0])
    v_l = np.array([25.0, 25.0, 25.0, 30.0, 25.0])
    np.testing.assert_allclose(ttc_s(gap, v_f, v_l), [4.0, np.inf, np.inf, 2.0, 0.0])


def test_follower_slower_is_infinite():
    assert ttc_s(np.array([1.0]), np.array([10.0]), np.array([10.5]))[0] == np.inf


def test_tet_tit_by_hand():
    # two followers, three steps of 0.1 s; TTC* = 2 s
    ttc = np.array([[1.0, np.inf],
                    [2.0, 0.5],
                    [2.5, 0.0]])  # 2.5 > TTC*, 0 excluded (0 < TTC), inf excluded
    assert tet_s(ttc, 0.1) == pytest.approx(0.3)  # samples 1.0, 2.0, 0.5
    expected_paper = ((1 / 1.0 - 0.5) + (1 / 2.0 - 0.5) + (1 / 0.5 - 0.5)) * 0.1
    assert tit(ttc, 0.1) == pytest.approx(expected_paper)  # 0.2
    expected_mb = ((2 - 1.0) + (2 - 2.0) + (2 - 0.5)) * 0.1
    assert tit(ttc, 0.1, form="minderhoud") == pytest.approx(expected_mb)  # 0.25


def test_threshold_option():
    ttc = np.array([2.5, 2.9])
    assert tet_s(ttc, 0.1) == 0.0
    assert tet_s(ttc, 0.1, ttc_star_s=3.0) == pytest.approx(0.2)


def test_no_exposure_is_zero():
    assert tet_s(np.full((10, 3), np.inf), 0.1) == 0.0
    assert tit(np.full((10, 3), np.inf), 0.1) == 0.0
    assert tit(np.array([]), 0.1) == 0.0


def test_bad_options():
    with pytest.raises(ParameterError, match="minderhoud"):
        tit(np.ones(2), 0.1, form="other")
    with pytest.raises(ParameterError, match="TTC"):
        tet_s(np.ones(2), 0.1, ttc_star_s=0.0)


# TTC, TET and TIT against hand computations, on inputs chosen so that a wrong operator,
# comparison or constant changes the number: closing speeds below 1 m/s, a TTC exactly at TTC*.


def test_ttc_by_hand_with_slow_closing_speeds():
    gap = np.array([10.0, 10.0, 3.0, -1.0, 5.0, NAN, 5.0, 5.0])
    follower = np.array([20.5, 20.25, 21.0, 22.0, 19.0, 20.0, NAN, 20.0])
    leader = np.array([20.0, 20.0, 20.0, 20.0, 20.0, 19.0, 19.0, 20.0])
    # 10 / 0.5, 10 / 0.25, 3 / 1, overlapping and closing: 0, opening: inf, NaN, NaN, equal: inf
    np.testing.assert_array_equal(ttc.ttc_s(gap, follower, leader),
                                  [20.0, 40.0, 3.0, 0.0, INF, NAN, NAN, INF])


def test_tet_and_both_tit_forms_by_hand():
    # TTC* = 2 s, step 0.1 s; exposed: 0 < TTC <= 2, so 0.5, 1, 2 (at the bound) but not
    # 0 (an overlap), 2.5, inf or NaN
    t = np.array([[0.5, 2.5], [1.0, INF], [2.0, 0.0], [NAN, 4.0]])
    assert ttc.tet_s(t, 0.1) == pytest.approx(0.3, rel=1e-15)
    assert ttc.tet_s(t, 0.1, ttc_star_s=3.0) == pytest.approx(0.4, rel=1e-15)  # 2.5 joins
    # paper: (1/0.5 - 1/2) + (1/1 - 1/2) + (1/2 - 1/2) = 1.5 + 0.5 + 0 = 2, times 0.1
    assert ttc.tit(t, 0.1) == pytest.approx(0.2, rel=1e-14)
    # Minderhoud: (2 - 0.5) + (2 - 1) + (2 - 2) = 2.5, times 0.1 s
    assert ttc.tit(t, 0.1, form="minderhoud") == pytest.approx(0.25, rel=1e-14)
    # per column, before the step: column 0 holds the three exposed samples
    np.testing.assert_array_equal(ttc.exposed_counts_by_column(t), [3, 0])
    np.testing.assert_allclose(ttc.tit_sums_by_column(t), [2.0, 0.0], rtol=1e-14)
    np.testing.assert_allclose(ttc.tit_sums_by_column(t, form="minderhoud"), [2.5, 0.0], rtol=1e-14)
    # TTC* = 3 s: column 1's 2.5 adds 1/2.5 - 1/3 = 1/15 (paper) or 0.5 (Minderhoud)
    np.testing.assert_allclose(ttc.tit_sums_by_column(t, 3.0),
                               [(2 - 1 / 3) + (1 - 1 / 3) + (0.5 - 1 / 3), 1 / 15], rtol=1e-14)
    np.testing.assert_allclose(ttc.tit_sums_by_column(t, 3.0, "minderhoud"), [2.5 + 2.0 + 1.0, 0.5],
                               rtol=1e-14)
    # a TTC* below 1 s is a TTC* too: 1/0.25 - 1/0.5 = 2 and 0.5 - 0.25
    short = np.array([[0.25], [0.75]])
    np.testing.assert_allclose(ttc.tit_sums_by_column(short, 0.5), [2.0], rtol=1e-15)
    np.testing.assert_allclose(ttc.tit_sums_by_column(short, 0.5, "minderhoud"), [0.25], rtol=1e-15)
    assert ttc.tit(short, 0.1, 0.5) == pytest.approx(0.2, rel=1e-14)


@pytest.mark.parametrize("bad", [0.0, -0.1, NAN, INF])
def test_ttc_measures_refuse_a_bad_step_or_ttc_star(bad):
    t = np.array([1.0])
    with pytest.raises(ParameterError, match="step_s"):
        ttc.tet_s(t, bad)
    with pytest.raises(ParameterError, match="step_s"):
        ttc.tit(t, bad)
    with pytest.raises(ParameterError, match="TTC\\*"):
        ttc.tet_s(t, 0.1, bad)
    with pytest.raises(ParameterError, match="TTC\\*"):
        ttc.tit_sums_by_column(t, bad)
    with pytest.raises(ParameterError, match="TIT form"):
        ttc.tit(t, 0.1, form="zheng")
    with pytest.raises(ParameterError, match="TIT form"):
        ttc.tit_sums_by_column(t, form="zheng")
