"""Delayed look-ups of the state history against hand-built histories."""

from __future__ import annotations

import numpy as np
import pytest

from sumo_platoon.core.history import ACCEL, POSITION, SPEED, StateHistory, delay_in_steps
from sumo_platoon.errors import ParameterError


def test_lookup_returns_the_sample_of_the_asked_age():
    hist = StateHistory(n_vehicles=3, max_delay_s=0.3, step_s=0.1)
    # vehicle j at step k: position 100 j + k, speed 10 j + k, accel k / 10
    for k in range(10):
        j = np.arange(3)
        hist.push(100.0 * j + k, 10.0 * j + k, np.full(3, k / 10))
    idx = np.array([[0, 1], [2, 2]])
    delays = np.array([[0, 1], [3, 2]], dtype=float)
    pos, speed, accel = hist.lookup(idx, delays)
    np.testing.assert_array_equal(pos, [[9.0, 108.0], [206.0, 207.0]])
    np.testing.assert_array_equal(speed, [[9.0, 18.0], [26.0, 27.0]])
    np.testing.assert_allclose(accel, [[0.9, 0.8], [0.6, 0.7]])


def test_capacity_is_set_by_the_longest_delay_not_the_run():
    hist = StateHistory(n_vehicles=2, max_delay_s=0.5, step_s=0.1)
    for k in range(10_000):
        hist.push(np.full(2, float(k)), np.zeros(2), np.zeros(2))
    assert hist.capacity == 7
    pos, _, _ = hist.lookup(np.array([0, 1]), np.array([5.0, 0.0]))
    np.testing.assert_array_equal(pos, [9994.0, 9999.0])


def test_steady_fill_is_the_constant_speed_past():
    hist = StateHistory(n_vehicles=2, max_delay_s=0.2, step_s=0.1)
    hist.fill_steady(np.array([50.0, 10.0]), np.array([20.0, 0.0]))
    hist.push(np.array([50.0, 10.0]), np.array([20.0, 0.0]), np.zeros(2))
    pos, speed, _ = hist.lookup(np.array([0, 0, 1]), np.array([0.0, 2.0, 2.0]))
    np.testing.assert_allclose(pos, [50.0, 46.0, 10.0])
    np.testing.assert_allclose(speed, [20.0, 20.0, 0.0])


def test_fractional_delay_is_refused_without_interpolation():
    with pytest.raises(ParameterError, match="not a whole number of steps"):
        delay_in_steps(np.array([0.15]), 0.1, interpolate=False)


def test_fractional_delay_is_interpolated_when_asked():
    hist = StateHistory(n_vehicles=1, max_delay_s=0.2, step_s=0.1, interpolate=True)
    for k in range(5):
        hist.push(np.array([2.0 * k]), np.array([1.0 * k]), np.array([0.0]))
    steps = delay_in_steps(np.array([0.15]), 0.1, interpolate=True)
    pos, speed, _ = hist.lookup(np.array([0]), steps)
    np.testing.assert_allclose(pos, [8.0 - 3.0])
    np.testing.assert_allclose(speed, [4.0 - 1.5])


def test_lookup_past_the_buffer_is_an_error():
    hist = StateHistory(n_vehicles=1, max_delay_s=0.1, step_s=0.1)
    hist.push(np.zeros(1), np.zeros(1), np.zeros(1))
    with pytest.raises(ParameterError):
        hist.lookup(np.array([0]), np.array([1.0]))


# core/history.py by hand: the whole-step tolerance on both sides, the refusals, an empty
# history's first pushes, the steady past, look-ups that reach exactly to the start or one
# step past it, plans of no vehicle, and a whole delay that never reads the older sample.


def test_whole_steps_within_1e_9_and_refusals():
    # 0.1 + 0.5e-10 s is 1 + 0.5e-9 steps of 0.1 s: one step; 0.1 + 1.005e-10 s is
    # 1 + 1.005e-9 steps: refused; a 1 ns delay at a 1 s step is exactly 1e-9 steps: 0
    assert delay_in_steps(np.array([0.1 + 0.5e-10]), 0.1, False).tolist() == [1.0]
    with pytest.raises(ParameterError, match=r"delay 0.1 s is not a whole number of steps of 0.1 s"):
        delay_in_steps(np.array([0.0, 0.1 + 1.005e-10]), 0.1, False)
    assert delay_in_steps(np.array([1e-9]), 1.0, False).tolist() == [0.0]
    assert delay_in_steps(np.array([0.15]), 0.1, True).tolist() == pytest.approx([1.5])
    for bad in (-0.1, np.nan, np.inf):
        with pytest.raises(ParameterError, match="delays must be finite and >= 0"):
            delay_in_steps(np.array([0.1, bad]), 0.1, True)
    for bad in (0.0, -0.1):
        with pytest.raises(ParameterError, match=r"step_s = .*: must be > 0"):
            StateHistory(2, 1.0, bad)


def test_the_first_pushes_of_an_empty_history():
    h = StateHistory(2, 0.3, 0.1)  # capacity ceil(3) + 2 = 5 samples
    assert h.capacity == 5 and h.count == 0
    with pytest.raises(ValueError, match="fill_steady first"):
        h.fill_steady_columns(np.array([0]), np.array([1.0]), np.array([1.0]))
    h.push(np.array([1.0, 2.0]), np.array([10.0, 20.0]), np.array([0.5, -0.5]))
    assert h.count == 1
    assert [v.tolist() for v in h.lookup(np.array([0, 1]), 0)] == [[1.0, 2.0], [10.0, 20.0], [0.5, -0.5]]
    # one sample: a look-up one step back reaches past the start
    with pytest.raises(ParameterError, match="reaches past the start of the history"):
        h.lookup(np.array([0]), 1)
    h.push(np.array([3.0, 4.0]), np.array([11.0, 21.0]), np.array([1.0, -1.0]))
    assert h.count == 2
    assert h.lookup(np.array([1]), 1)[POSITION].tolist() == [2.0]
    for _ in range(6):
        h.push(np.zeros(2), np.zeros(2), np.zeros(2))
    assert h.count == 5  # at most the capacity


def test_an_interpolated_look_up_needs_both_samples():
    h = StateHistory(1, 0.3, 0.1, interpolate=True)
    h.push(np.array([1.0]), np.array([0.0]), np.array([0.0]))
    h.push(np.array([2.0]), np.array([0.0]), np.array([0.0]))
    # 0.5 steps back: between the two samples, 1.5 by hand
    assert h.lookup(np.array([0]), 0.5)[POSITION].tolist() == [1.5]
    # 1.5 steps back needs a sample 2 steps back: there is none yet
    with pytest.raises(ParameterError, match="reaches past the start"):
        h.lookup(np.array([0]), 1.5)
    plain = StateHistory(1, 0.3, 0.1)
    plain.fill_steady(np.array([0.0]), np.array([1.0]))
    with pytest.raises(ParameterError, match="fractional delays need a history with interpolation on"):
        plain.lookup(np.array([0]), 0.5)


def test_a_whole_delay_never_reads_the_older_sample():
    # a NaN sample one step older than the one read: a whole delay returns its own sample
    h = StateHistory(1, 0.3, 0.1, interpolate=True)
    h.fill_steady(np.array([0.0]), np.array([1.0]))
    h.push(np.array([np.nan]), np.array([np.nan]), np.array([np.nan]))
    h.push(np.array([5.0]), np.array([2.0]), np.array([0.5]))
    assert [v.tolist() for v in h.lookup(np.array([0]), 0)] == [[5.0], [2.0], [0.5]]
    assert h.positions_at(np.array([0]), np.array([0.0])).tolist() == [5.0]


def test_the_steady_past_by_hand():
    # vehicles reaching 100 m and 50 m at 10 and 0 m/s at the coming push: k steps older
    # they were at 100 - 10 x 0.1 k, 50; no acceleration
    h = StateHistory(2, 0.3, 0.1)
    h.fill_steady(np.array([100.0, 50.0]), np.array([10.0, 0.0]))
    assert h.count == 5
    x, v, a = h.lookup(np.array([0, 1, 0]), np.array([0, 4, 4]))
    assert x.tolist() == pytest.approx([99.0, 50.0, 95.0])
    assert v.tolist() == [10.0, 0.0, 10.0] and a.tolist() == [0.0, 0.0, 0.0]
    assert h.newest(ACCEL).tolist() == [0.0, 0.0] and h.newest(SPEED).tolist() == [10.0, 0.0]


def test_plans_of_no_vehicle_are_empty_whatever_the_delay():
    h = StateHistory(2, 0.3, 0.1)
    h.fill_steady(np.zeros(2), np.zeros(2))
    assert h.plan(np.zeros(0, dtype=np.intp), 0, 99).size == 0
    assert h.plan(np.zeros(0, dtype=np.intp), np.zeros(0, dtype=np.intp), 99).size == 0
    with pytest.raises(ParameterError, match="a delayed look-up of 5 steps exceeds the history of 4"):
        h.plan(np.array([0]), 0, 5)
    assert h.plan(np.array([1]), SPEED, 4).tolist() == [(5 - 4) * 6 + 1 * 2 + 1]


def test_an_interpolated_look_up_down_to_the_oldest_sample():
    # capacity 5: samples 0..4 steps old, 100 - 1 x k m (10 m/s, 0.1 s); a whole 4 steps
    # sits at the oldest row (its older neighbour, weight 0, is not there), 3.5 steps
    # reads rows 3 and 4: 96.5
    h = StateHistory(1, 0.3, 0.1, interpolate=True)
    h.fill_steady(np.array([100.0]), np.array([10.0]))
    h.push(np.array([100.0]), np.array([10.0]), np.array([0.0]))
    x, v, _ = h.lookup(np.array([0, 0, 0]), np.array([4.0, 3.5, 0.5]))
    assert x.tolist() == pytest.approx([96.0, 96.5, 99.5], abs=1e-12)
    assert v.tolist() == [10.0, 10.0, 10.0]
    # positions_at takes the deepest whole delay plus one when any delay is fractional
    assert h.positions_at(np.array([0, 0]), np.array([3.0, 3.5])).tolist() == pytest.approx(
        [97.0, 96.5], abs=1e-12)
    with pytest.raises(ParameterError, match="reaches past the start"):
        h.positions_at(np.array([0, 0]), np.array([4.0, 3.5]))
    assert h.positions_at(np.array([0]), np.array([4.0])).tolist() == pytest.approx([96.0])


def test_resize_keeps_samples_and_new_columns_get_their_steady_past():
    h = StateHistory(1, 0.2, 0.1)  # capacity 4
    h.fill_steady(np.array([10.0]), np.array([1.0]))
    h.push(np.array([10.0]), np.array([1.0]), np.array([0.25]))
    with pytest.raises(ValueError, match="does not shrink"):
        h.resize(0)
    h.resize(3)
    assert (h.n_vehicles, h.capacity) == (3, 4)
    # vehicle 0 kept: 10, 9.9, 9.8, 9.7 m at 0 ... 3 steps back; the new ones are 0
    x, v, a = h.lookup(np.array([0, 0, 0, 0, 2]), np.array([0, 1, 2, 3, 3]))
    assert x.tolist() == pytest.approx([10.0, 9.9, 9.8, 9.7, 0.0]) and a.tolist()[0] == 0.25
    # vehicle 2 taken over: it reaches 50 m at 5 m/s at the coming push
    h.fill_steady_columns(np.array([2]), np.array([50.0]), np.array([5.0]))
    h.push(np.array([10.1, 0.0, 50.0]), np.array([1.0, 0.0, 5.0]), np.zeros(3))
    x, v, a = h.lookup(np.array([2, 2, 2, 2, 0]), np.array([0, 1, 2, 3, 1]))
    assert x.tolist() == pytest.approx([50.0, 49.5, 49.0, 48.5, 10.0])
    assert v.tolist() == [5.0, 5.0, 5.0, 5.0, 1.0] and a.tolist()[:4] == [0.0] * 4
    # both copies of every row hold it: planned offsets (a view from the newest copy) agree
    out = np.empty(4)
    h.take(h.plan(np.array([2, 2, 2, 2]), POSITION, np.array([0, 1, 2, 3])), out)
    assert out.tolist() == pytest.approx([50.0, 49.5, 49.0, 48.5])
    # a frame re-anchored: every stored position of vehicle 2 moved by -40 m, nobody else's
    h.shift_positions(2, -40.0)
    x, _, _ = h.lookup(np.array([2, 2, 0]), np.array([0, 3, 0]))
    assert x.tolist() == pytest.approx([10.0, 8.5, 10.1])
    h.push(np.zeros(3), np.zeros(3), np.zeros(3))
    assert h.lookup(np.array([2]), np.array([3]))[POSITION].tolist() == pytest.approx([9.0])


def test_resize_to_the_same_size_keeps_everything():
    h = StateHistory(2, 0.2, 0.1)
    h.fill_steady(np.array([1.0, 2.0]), np.array([0.0, 0.0]))
    h.resize(2)
    assert h.n_vehicles == 2 and h.lookup(np.array([0, 1]), 3)[POSITION].tolist() == [1.0, 2.0]
