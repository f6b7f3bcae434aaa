"""The vehicle model (Eq. 1-3 discretised) against hand computations: the two lag
factors, the step response of each (the forward-Euler lag simulated too), the two
position rules, and the refusals of step 0, lag 0 and non-finite steps."""

import math

import numpy as np
import pytest

from sumo_platoon.core.integrator import integrate
from sumo_platoon.core.profiles import Sinusoid
from sumo_platoon.core.topology import build_topology
from sumo_platoon.core.vehicle import lag_factor, next_position_m
from sumo_platoon.errors import ParameterError
from sumo_platoon.presets import preset


def test_zoh_lag_factor_is_the_exact_decay_over_one_step():
    # exp(-0.1 / 0.5) = exp(-0.2) = 0.818730753...; exp(-0.1 / 0.25) = exp(-0.4) = 0.670320046...
    alpha = lag_factor(np.array([0.5, 0.25]), 0.1, "zoh")
    np.testing.assert_allclose(alpha, [0.8187307530779818, 0.6703200460356393], rtol=1e-15)
    assert lag_factor(0.5, 0.1) == pytest.approx(0.8187307530779818, rel=1e-15)  # zoh by default


def test_euler_lag_factor_is_one_minus_step_over_lag():
    np.testing.assert_allclose(lag_factor(np.array([0.5, 0.25, 1.0]), 0.1, "euler"),
                               [0.8, 0.6, 0.9], rtol=1e-15)
    # dt = phi is still allowed (alpha = 0: the command is reached in one step) ...
    assert lag_factor(0.1, 0.1, "euler") == 0.0
    # ... dt > phi is not: alpha < 0 would make the acceleration ring with a growing sign flip
    with pytest.raises(ParameterError, match="unstable"):
        lag_factor(0.09, 0.1, "euler")


@pytest.mark.parametrize("method, by_hand", [
    # a[k] = 1 - alpha^k for u = 1 from rest: Euler alpha = 0.8 gives 0.2, 0.36, 0.488, 0.5904
    ("euler", [0.0, 0.2, 0.36, 0.488, 0.5904]),
    # the first-order lag sampled exactly: 1 - exp(-k dt / phi)
    ("zoh", [1.0 - math.exp(-0.2 * k) for k in range(5)]),
])
def test_step_response_of_the_lag(method, by_hand):
    alpha = lag_factor(0.5, 0.1, method)
    a, out = 0.0, []
    for _ in range(5):
        out.append(a)
        a = alpha * a + (1.0 - alpha) * 1.0
    np.testing.assert_allclose(out, by_hand, rtol=1e-14, atol=1e-16)


@pytest.mark.parametrize("step", [0.0, -0.1, math.nan, math.inf])
def test_a_step_that_is_not_finite_and_positive_is_refused(step):
    for method in ("zoh", "euler"):
        with pytest.raises(ParameterError, match="step_s"):
            lag_factor(0.5, step, method)


@pytest.mark.parametrize("lag", [0.0, -0.5, np.array([0.5, 0.0])])
def test_a_lag_that_is_not_positive_is_refused(lag):
    with pytest.raises(ParameterError, match="lag phi must be > 0"):
        lag_factor(lag, 0.1, "zoh")


def test_an_unknown_lag_or_step_method_is_refused():
    with pytest.raises(ParameterError, match="lag_method 'exact'"):
        lag_factor(0.5, 0.1, "exact")
    with pytest.raises(ParameterError, match="step_method 'rk4'"):
        next_position_m(np.zeros(1), np.zeros(1), np.zeros(1), 0.1, "rk4")


def test_position_rules_by_hand():
    x, v, v_new = np.array([10.0, -3.0]), np.array([2.0, 20.0]), np.array([4.0, 19.0])
    # ballistic: x + (v + v') / 2 dt = 10 + 3 * 0.5, -3 + 19.5 * 0.5
    np.testing.assert_allclose(next_position_m(x, v, v_new, 0.5, "ballistic"), [11.5, 6.75],
                               rtol=1e-15)
    # euler: x + v' dt = 10 + 4 * 0.5, -3 + 19 * 0.5
    np.testing.assert_allclose(next_position_m(x, v, v_new, 0.5, "euler"), [12.0, 6.5], rtol=1e-15)
    out = np.full(2, np.nan)
    got = next_position_m(x, v, v_new, 0.5, out=out)
    assert got is out
    np.testing.assert_allclose(out, [11.5, 6.75], rtol=1e-15)
    np.testing.assert_array_equal(x, [10.0, -3.0])  # the inputs stay as they were


@pytest.mark.parametrize("lag_method", ["euler", "zoh"])
@pytest.mark.parametrize("step_method", ["euler", "ballistic"])
def test_a_simulated_platoon_moves_by_the_lag_and_step_rules(lag_method, step_method):
    """The integrator's realised accelerations, speeds and positions satisfy Eq. 1-3 as
    discretised, with alpha computed here by hand (Table 1's phi = 0.5 s, dt = 0.1 s)."""
    dt, phi = 0.1, 0.5
    alpha = 0.8 if lag_method == "euler" else math.exp(-dt / phi)
    topology = build_topology([preset("hybrid-5.2", size=3)])
    out = integrate(topology, Sinusoid(amplitude_mps2=1.0, angular_frequency_rad_s=0.8,
                                       initial_speed=20.0), 8.0, dt, lag_method, step_method)
    c = topology.controlled
    a, u = out["accel_mps2"][:, c], out["command_mps2"][:, c]
    v, x = out["speed_mps"][:, c], out["position_m"][:, c]
    assert np.abs(u).max() > 0.3  # the followers do respond: the check below is not 0 = 0
    np.testing.assert_allclose(a[1:], alpha * a[:-1] + (1 - alpha) * u[:-1], rtol=0, atol=1e-12)
    np.testing.assert_allclose(v[1:] - v[:-1], a[1:] * dt, rtol=0, atol=1e-11)
    step = v[1:] if step_method == "euler" else (v[1:] + v[:-1]) / 2
    np.testing.assert_allclose(x[1:] - x[:-1], step * dt, rtol=0, atol=1e-9)
