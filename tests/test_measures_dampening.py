"""Dampening ratio DR (Eq. 33)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from sumo_platoon.errors import ParameterError
from sumo_platoon.measures.dampening import dampening_ratio, l2_norm

NAN = math.nan


def test_by_hand():
    a0 = np.array([0.0, 3.0, -4.0, 0.0])  # ||a0|| = 5
    an = np.array([0.0, 1.0, 0.0, 0.0])  # ||an|| = 1
    assert dampening_ratio(an, a0) == pytest.approx(0.2)
    assert dampening_ratio(a0, an) == pytest.approx(5.0)


def test_parseval_sinusoid():
    # amplitude ratio of two sinusoids over whole periods, whatever the phase lag
    t = np.arange(0, 40, 0.1)
    a0 = 2.3 * np.sin(2 * np.pi * t / 20)
    an = 1.5 * np.sin(2 * np.pi * t / 20 - 0.7)
    assert dampening_ratio(an, a0) == pytest.approx(1.5 / 2.3, rel=1e-9)


def test_no_disturbance_is_nan():
    assert np.isnan(dampening_ratio(np.zeros(5), np.zeros(5)))
    assert np.isnan(dampening_ratio(np.ones(5), np.zeros(5)))


def test_nan_samples_skipped_pairwise():
    a0 = np.array([np.nan, 3.0, 4.0])
    an = np.array([7.0, 0.0, 5.0])
    assert dampening_ratio(an, a0) == pytest.approx(1.0)


def test_length_mismatch():
    with pytest.raises(ParameterError, match="lengths"):
        dampening_ratio(np.ones(3), np.ones(4))


def test_l2_norm_step():
    assert l2_norm(np.array([3.0, 4.0]), step_s=0.25) == pytest.approx(2.5)


def test_dampening_ratio_where_the_scaled_norms_are_exactly_one():
    from sumo_platoon.measures.dampening import dampening_ratio, l2_norm

    # the largest magnitude is exactly 1 (the scale), and a_0's scaled norm is exactly 1
    assert dampening_ratio(np.array([0.0, 1.0]), np.array([0.5, 0.5])) == pytest.approx(
        1 / math.sqrt(0.5), rel=1e-15)
    assert dampening_ratio(np.array([0.0, 1.0, 0.0]), np.array([0.0, 2.0, 0.0])) == pytest.approx(0.5)
    assert dampening_ratio(np.array([1e300, 0.0]), np.array([0.0, 2e300])) == pytest.approx(0.5)
    # an a_0 of rounding noise (<= 1e-6 m/s^2) is no disturbance; just above it is one
    assert math.isnan(dampening_ratio(np.array([0.0, 5e-7]), np.array([1e-6, 0.0])))
    assert dampening_ratio(np.array([0.0, 1e-6]), np.array([2e-6, 0.0])) == pytest.approx(0.5)
    assert dampening_ratio(np.array([0.0, 1.005e-6]), np.array([1.005e-6, 0.0])) == pytest.approx(1.0)
    assert dampening_ratio(np.array([0.0, 4e-6]), np.array([2e-6, 0.0])) == pytest.approx(2.0)
    assert l2_norm(np.array([3.0, NAN, 4.0])) == pytest.approx(5.0, rel=1e-15)  # step 1 by default
