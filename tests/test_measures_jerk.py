"""Maximum jerk J_max (Eq. 37)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from sumo_platoon.errors import ParameterError
from sumo_platoon.measures import jerk
from sumo_platoon.measures.jerk import jerk_mps3, max_jerk_mps3

NAN, INF = math.nan, math.inf


def test_by_hand():
    a = np.array([0.0, 0.5, 0.5, -0.2])
    np.testing.assert_allclose(jerk_mps3(a, 0.1), [5.0, 0.0, -7.0])
    assert max_jerk_mps3(a, 0.1) == pytest.approx(7.0)


def test_step_change_of_scenario2():
    # -2.5 m/s^2 applied from one 0.1 s step to the next: 25 m/s^3
    a = np.array([0.0, 0.0, -2.5, -2.5])
    assert max_jerk_mps3(a, 0.1) == pytest.approx(25.0)


def test_constant_and_short():
    assert max_jerk_mps3(np.full(10, 1.2), 0.1) == 0.0
    assert np.isnan(max_jerk_mps3(np.array([1.0]), 0.1))
    assert np.isnan(max_jerk_mps3(np.array([]), 0.1))


def test_bad_step():
    with pytest.raises(ParameterError):
        max_jerk_mps3(np.zeros(3), 0.0)


def test_the_lag_reading_factor_by_hand():
    import math

    from sumo_platoon.measures.jerk import lag_jerk_factor

    # ZOH: a[k+1] - a[k] = (1 - e^(-dt/phi)) (u - a), so dt / (phi (1 - e^(-dt/phi)))
    zoh = lag_jerk_factor(0.5, 0.1, "zoh")
    assert zoh == pytest.approx(0.2 / (1.0 - math.exp(-0.2)), rel=1e-12)
    assert zoh == pytest.approx(1.1033, abs=5e-5)
    assert lag_jerk_factor(0.2, 0.1, "zoh") == pytest.approx(0.5 / (1.0 - math.exp(-0.5)), rel=1e-12)
    # Euler: alpha = 1 - dt/phi, the difference is (dt/phi)(u - a): factor 1 exactly
    assert lag_jerk_factor(0.5, 0.1, "euler") == pytest.approx(1.0, rel=1e-12)


# J_max by hand: more time steps than vehicles, no difference across two vehicles, bad steps.


def test_max_jerk_by_column_has_one_value_per_vehicle():
    # five time steps, two vehicles; step 0.5 s
    a = np.array([[0.0, 1.0], [1.0, NAN], [0.5, 2.0], [0.5, 2.5], [2.0, 2.5]])
    jm = jerk.max_jerk_by_column_mps3(a, 0.5)
    # vehicle 0: |1 - 0|, |0.5 - 1|, 0, |2 - 0.5| over 0.5 s -> 3; vehicle 1 (NaN dropped):
    # 1 -> 2 -> 2.5 -> 2.5, largest |2 - 1| / 0.5 = 2
    assert jm.shape == (2,)
    np.testing.assert_allclose(jm, [3.0, 2.0], rtol=1e-15)
    assert jerk.max_jerk_mps3(a[:, 0], 0.5) == pytest.approx(3.0, rel=1e-15)
    np.testing.assert_allclose(jerk.jerk_mps3(a[:, 0], 0.5), [2.0, -1.0, 0.0, 3.0], rtol=1e-15)


def test_max_jerk_does_not_take_a_difference_across_two_vehicles():
    # vehicle 0 ends at 10, vehicle 1 starts at -10: a difference of 20 between them is no jerk
    a = np.array([[0.0, -10.0], [0.1, -10.0], [10.0, -10.1]])
    np.testing.assert_allclose(jerk.max_jerk_by_column_mps3(a, 0.1), [99.0, 1.0], rtol=1e-12)
    # a vehicle with one sample has no difference: NaN, the other keeps its value
    one = np.array([[1.0, 0.0], [NAN, 0.3], [NAN, 0.0]])
    out = jerk.max_jerk_by_column_mps3(one, 0.1)
    assert math.isnan(out[0]) and out[1] == pytest.approx(3.0, rel=1e-12)
    assert np.isnan(jerk.max_jerk_by_column_mps3(np.array([[1.0, 2.0]]), 0.1)).all()
    # two samples in all, both of one vehicle: one difference, |2 - 1| / 0.5
    two = jerk.max_jerk_by_column_mps3(np.array([[1.0, NAN], [2.0, NAN]]), 0.5)
    assert two[0] == pytest.approx(2.0, rel=1e-15) and math.isnan(two[1])
    # one sample in all, or none
    assert np.isnan(jerk.max_jerk_by_column_mps3(np.array([[NAN, 1.0]]), 0.1)).all()
    assert jerk.max_jerk_by_column_mps3(np.full((3, 2), NAN), 0.1).shape == (2,)
    assert math.isnan(jerk.max_jerk_mps3(np.array([1.0]), 0.1))


@pytest.mark.parametrize("bad", [0.0, -0.1, NAN, INF])
def test_jerk_refuses_a_bad_step(bad):
    with pytest.raises(ParameterError, match="step_s"):
        jerk.jerk_mps3(np.zeros(3), bad)
    with pytest.raises(ParameterError, match="step_s"):
        jerk.max_jerk_by_column_mps3(np.zeros((3, 2)), bad)
