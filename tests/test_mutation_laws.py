"""Eq. 10 with the leader's acceleration unknown (its weight 0), by hand: the only test
where ``lead_accel_weight`` is not 1, so ``q3 * weight`` and ``q3 / weight`` differ."""

import numpy as np
import pytest

from sumo_platoon.core.laws import cs_coefficients, cs_command_mps2


def a(*values):
    return np.array(values, dtype=float)


def test_cs_law_without_the_leaders_acceleration():
    q = a(0.3), a(0.5), a(0.4), a(0.2)
    c = cs_coefficients(*q, a(1.0), a(0.0))
    np.testing.assert_array_equal(c.lead_accel, [0.0])
    np.testing.assert_allclose(c.pred_accel, [1 / 1.5], rtol=1e-15)
    u, e = cs_command_mps2(a(100), a(21), a(0.4), a(140), a(19), a(-0.2), a(90), a(20),
                           a(5), a(20), c)
    # test_core_laws's Eq. 10 case without q3 a_1 = 0.5 * (-0.2):
    # [0.4 + 0.5 * 1 + 0.06 * 5 + 0.5 * (-1) + 0.08 * 30] / 1.5 = 3.1 / 1.5
    np.testing.assert_allclose(u, [3.1 / 1.5], rtol=1e-14)
    np.testing.assert_allclose(e, [5.0], rtol=1e-14)
    # both unknown, one row each way: the weights act per row
    c = cs_coefficients(a(0.3, 0.3), a(0.5, 0.5), a(0.4, 0.4), a(0.2, 0.2), a(0.0, 1.0), a(0.0, 1.0))
    np.testing.assert_allclose(c.pred_accel, [0.0, 1 / 1.5], rtol=1e-15)
    np.testing.assert_allclose(c.lead_accel, [0.0, 0.5 / 1.5], rtol=1e-15)


def test_the_cruise_law_by_hand():
    from sumo_platoon.core.laws import cruise_command_mps2

    speed = np.array([20.0, 25.0, 31.0])
    command, error = cruise_command_mps2(speed, np.array([25.0, 25.0, 25.0]), np.array([0.5, 0.5, 0.2]))
    # u = k_v (v_desired - v): below, at and above the desired speed
    assert command.tolist() == pytest.approx([2.5, 0.0, -1.2])
    assert error.tolist() == [0.0, 0.0, 0.0] and error.shape == command.shape
