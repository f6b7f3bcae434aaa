"""The control laws as pure arrays: hand-computed values of Eq. 6 and Eq. 10, and the
controller's gain layout against a direct evaluation of the laws on random histories."""

import numpy as np
import pytest

from sumo_platoon.core.affine import AffineTerms, affine_coefficients
from sumo_platoon.core.control import Controller, _require_translation_invariance
from sumo_platoon.core.history import POSITION, StateHistory, delay_in_steps
from sumo_platoon.core.integrator import integrate
from sumo_platoon.core.laws import cs_coefficients, cs_command_mps2, ctg_command_mps2
from sumo_platoon.core.profiles import ConstantSpeed
from sumo_platoon.core.topology import build_topology
from sumo_platoon.errors import ParameterError
from sumo_platoon.params import DelayParams
from sumo_platoon.presets import preset


def a(*values):
    return np.array(values, dtype=float)


def test_ctg_law_is_eq6_summed_over_the_active_predecessors():
    # row 0: one predecessor; row 1: two, the second with an unknown acceleration (w = 0);
    # column 2 is inactive and must not count whatever it holds
    pred_pos = np.array([[100.0, 0.0, 7.0], [100.0, 130.0, 9e9]])
    pred_speed = np.array([[22.0, 0.0, 1.0], [22.0, 21.0, 5.0]])
    pred_accel = np.array([[1.0, 0.0, 3.0], [1.0, 0.5, 4.0]])
    spacing = np.array([[5.0, 0.0, 0.0], [5.0, 10.0, 15.0]])
    time_gap = np.array([[0.6, 0.0, 0.0], [0.6, 1.2, 1.8]])
    weight = np.array([[1.0, 1.0, 1.0], [1.0, 0.0, 1.0]])
    active = np.array([[True, False, False], [True, True, False]])
    u, e = ctg_command_mps2(pred_pos, pred_speed, pred_accel, a(70, 70), a(20, 20), a(-0.5, -0.5),
                            spacing, time_gap, weight, active, a(0.5, 0.5), a(0.8, 0.8), a(0.2, 0.2))
    # e_1 = 100 - 70 - 5 - 0.6 * 20 = 13: 0.5 * 13 + 0.8 * 2 + 0.2 * (1 + 0.5) = 8.4
    # e_2 = 130 - 70 - 10 - 1.2 * 20 = 26: 0.5 * 26 + 0.8 * 1 + 0.2 * (0 * 0.5 + 0.5) = 13.9
    np.testing.assert_allclose(u, [8.4, 8.4 + 13.9], rtol=1e-14)
    np.testing.assert_allclose(e, [13.0, 13.0], rtol=1e-14)


def test_cs_law_is_eq10():
    q1, q3, q4, lam = a(0.3), a(0.5), a(0.4), a(0.2)
    c = cs_coefficients(q1, q3, q4, lam, a(1.0), a(1.0))
    u, e = cs_command_mps2(a(100), a(21), a(0.4), a(140), a(19), a(-0.2), a(90), a(20),
                           a(5), a(20), c)
    # Ds = 5, dDs = 1, Ds_1i = 30, dDs_1i = -1:
    # [0.4 + 0.5 (-0.2) + 0.5 * 1 + 0.06 * 5 + 0.5 (-1) + 0.08 * 30] / 1.5 = 3.0 / 1.5
    np.testing.assert_allclose(u, [2.0], rtol=1e-14)
    np.testing.assert_allclose(e, [5.0], rtol=1e-14)


def test_an_unknown_acceleration_drops_only_that_term():
    q = a(0.3), a(0.5), a(0.4), a(0.2)
    args = (a(100), a(21), a(0.4), a(140), a(19), a(-0.2), a(90), a(20), a(5), a(20))
    known, _ = cs_command_mps2(*args, cs_coefficients(*q, a(1.0), a(1.0)))
    unknown, _ = cs_command_mps2(*args, cs_coefficients(*q, a(0.0), a(1.0)))
    np.testing.assert_allclose(known - unknown, 0.4 / 1.5, rtol=1e-14)


def _direct(topology, history, step_s, interpolate):
    """Each law evaluated on its delayed states looked up one by one: the reference."""
    n = topology.n_vehicles
    command, error = np.full(n, np.nan), np.full(n, np.nan)
    now_pos, now_speed, now_accel = history.lookup(np.arange(n), np.zeros(n))
    ctg, cs = topology.ctg, topology.cs
    if ctg.vehicle.size:
        pred = history.lookup(ctg.pred, delay_in_steps(ctg.delay_s, step_s, interpolate))
        own = ctg.vehicle
        u, e = ctg_command_mps2(*pred, now_pos[own], now_speed[own], now_accel[own],
                                ctg.spacing_m, ctg.time_gap_s, ctg.accel_weight, ctg.active,
                                ctg.k_s, ctg.k_v, ctg.k_a)
        command[own], error[own] = u, e
    if cs.vehicle.size:
        pred = history.lookup(cs.pred, delay_in_steps(cs.pred_delay_s, step_s, interpolate))
        lead = history.lookup(cs.leader, delay_in_steps(cs.leader_delay_s, step_s, interpolate))
        own = cs.vehicle
        c = cs_coefficients(cs.q1, cs.q3, cs.q4, cs.lam, cs.pred_accel_weight,
                            cs.leader_accel_weight)
        u, e = cs_command_mps2(*pred, *lead, now_pos[own], now_speed[own],
                               cs.pred_spacing_m, cs.leader_spacing_m, c)
        command[own], error[own] = u, e
    return command, error


CORRIDORS = {
    "hybrid": ([preset("hybrid-5.2", size=10)], True),
    "ctg-r3": ([preset("ctg-r3-5.2", size=6)], True),
    "mixed-chained": ([preset("hybrid-5.2", size=4), preset("ctg-r2-5.2", size=5),
                       preset("cs-5.2", size=3), preset("ctg-r3-5.2", size=4)], True),
    "mixed-unchained": ([preset("cs-5.2", size=5), preset("hybrid-5.2", size=3)], False),
}


@pytest.mark.parametrize("corridor", sorted(CORRIDORS))
@pytest.mark.parametrize("step_s, interpolate", [(0.1, False), (0.04, True), (0.05, False)])
def test_controller_layout_equals_the_laws_on_random_histories(corridor, step_s, interpolate):
    platoons, chained = CORRIDORS[corridor]
    topology = build_topology(platoons, chained=chained)
    history = StateHistory(topology.n_vehicles, topology.max_delay_s, step_s, interpolate)
    controller = Controller(topology, history, step_s, interpolate)
    rng = np.random.default_rng(7)
    n = topology.n_vehicles
    for step in range(2 * history.capacity + 3):  # wraps the ring twice
        history.push(rng.uniform(0, 8000, n), rng.uniform(0, 40, n), rng.uniform(-5, 3, n))
        if step < history.capacity - 1:
            continue  # not yet as deep as the longest delay
        command, error = controller()
        want_command, want_error = _direct(topology, history, step_s, interpolate)
        np.testing.assert_allclose(command, want_command, rtol=1e-9, atol=1e-8)
        np.testing.assert_allclose(error, want_error, rtol=1e-9, atol=1e-8)
    assert np.isnan(command[topology.exogenous]).all()
    assert np.isfinite(command[topology.controlled]).all()


def test_fractional_delays_are_really_interpolated():
    """At step 0.04 s the delay g = 0.1 s is 2.5 steps: half of each neighbouring sample."""
    params = preset("cs-5.2", size=2).with_(delays=DelayParams())
    topology = build_topology([params])
    history = StateHistory(topology.n_vehicles, topology.max_delay_s, 0.04, interpolate=True)
    controller = Controller(topology, history, 0.04, interpolate_delays=True)
    for k in range(history.capacity):  # vehicle 0 advances 1 m per step, the others stand
        history.push(a(float(k), -100.0, -200.0), a(0, 0, 0), a(0, 0, 0))
    _, error = controller()
    newest = history.capacity - 1
    # vehicle 1 sees vehicle 0 at 2.5 steps ago: position newest - 2.5
    np.testing.assert_allclose(error[1], (newest - 2.5) - (-100.0) - 10.0, rtol=1e-12)


def test_a_law_that_is_not_affine_is_refused():
    def squared(x):
        return x * x, x

    with pytest.raises(ValueError, match="not affine"):
        affine_coefficients(squared, {"x": (3,)}, {})


def test_a_history_too_short_for_the_delays_is_refused():
    topology = build_topology([preset("hybrid-5.2", size=4)])
    history = StateHistory(topology.n_vehicles, 0.1, 0.1)
    with pytest.raises(ParameterError, match="exceeds the history"):
        Controller(topology, history, 0.1)


def test_one_gain_layout_serves_any_number_of_platoons():
    one = Controller(*_pair([preset("hybrid-5.2", size=10)]))
    many = Controller(*_pair([preset("hybrid-5.2", size=10)] * 50))
    assert one.n_slots == many.n_slots == 8  # CS: 3 of the predecessor, 3 of the leader, 2 own


def _pair(platoons):
    topology = build_topology(platoons)
    return topology, StateHistory(topology.n_vehicles, topology.max_delay_s, 0.1), 0.1


def test_an_equilibrium_far_down_the_corridor_stays_one():
    """Positions of 100 km: the layout weighs position differences, not absolute positions
    (weighing absolute positions let the spacing errors wander to 1e-9 m in 60 s)."""
    topology = build_topology([preset("hybrid-5.2", size=10)] * 20)
    out = integrate(topology, ConstantSpeed(speed=13.7), 60.0, 0.1, start_position_m=98_765.4)
    errors = out["spacing_error_m"][:, topology.controlled]
    speeds = out["speed_mps"][:, topology.controlled]
    assert np.abs(errors).max() < 1e-10
    assert np.abs(speeds - 13.7).max() < 1e-10


def test_a_law_of_absolute_positions_is_refused():
    terms = AffineTerms(row=np.array([0, 0]), vehicle=np.array([0, 1]),
                        quantity=np.array([POSITION, POSITION]), delay_steps=np.zeros(2),
                        command_weight=np.array([0.5, -0.4]), error_weight=np.zeros(2))
    with pytest.raises(ValueError, match="absolute positions"):
        _require_translation_invariance(terms, 2)


# Eq. 10 with the leader's acceleration unknown (its weight 0), by hand: the only test
# where ``lead_accel_weight`` is not 1, so ``q3 * weight`` and ``q3 / weight`` differ.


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
