"""Maximum jerk J_max (Eq. 37)."""

from __future__ import annotations

import numpy as np
import pytest

from sumo_platoon.errors import ParameterError
from sumo_platoon.measures.jerk import jerk_mps3, max_jerk_mps3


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
