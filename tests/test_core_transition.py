"""core/transition.py against hand numbers: the hidden gap's trapezoid, the limiter's jerk
and acceleration bounds, urgent braking, the ceiling and the end of a transition."""

from __future__ import annotations

import numpy as np
import pytest

from sumo_platoon.core.transition import TransitionParams, Transitions
from sumo_platoon.errors import ParameterError

DT = 0.1


def _walk(offset_m, steps=400, params=None):
    """Offsets of one slot with a zero-sensitivity law, step by step until it ends."""
    t = Transitions(3, DT, params)
    assert t.begin(1, np.array([offset_m]), np.array([0.0]), 0.0)
    offsets = [offset_m]
    for _ in range(steps):
        t.apply(np.zeros(3), np.zeros(3))
        offsets.append(float(t.offset_of(1)[0]))
        if not t.any_active:
            break
    return np.array(offsets), t


@pytest.mark.parametrize("sign", [1.0, -1.0])
def test_hidden_gap_walks_a_trapezoid_to_zero(sign):
    p = TransitionParams()
    offsets, t = _walk(sign * 10.0)
    assert not t.any_active and offsets[-1] == 0.0
    # first step: the rate grows by a dt = 0.05 m/s, the offset moves 0.005 m
    assert offsets[1] == pytest.approx(sign * (10.0 - 0.005), abs=1e-12)
    rate = np.diff(offsets) / DT
    assert np.all(sign * rate <= 1e-12)  # always towards zero, never past it
    assert np.max(np.abs(rate)) == pytest.approx(2.0, abs=1e-9)  # cruises at 2 m/s
    # braking starts on the curve sqrt(2 a |o|): the first slower step, from o = 3.9 m
    k = int(np.argmax(np.diff(np.abs(rate)) < -1e-12)) + 1
    assert abs(offsets[k]) == pytest.approx(3.9, abs=1e-9)
    assert abs(rate[k]) == pytest.approx(np.sqrt(2 * 0.5 * 3.9), abs=1e-9)
    # the rate changes by at most a dt per step, except the last step that lands on zero
    assert np.max(np.abs(np.diff(rate[:-1]))) <= p.gap_accel_mps2 * DT + 1e-9
    # trapezoid of 10 m at 2 m/s and 0.5 m/s^2: 4 s up, 1 s at 2 m/s, 4 s down = 9 s; the
    # discrete walk trails the braking curve sqrt(2 a |o|) and lands a few steps early
    duration = (offsets.size - 1) * DT
    assert 8.0 <= duration <= 9.2


def test_small_gap_walks_a_triangle():
    offsets, t = _walk(0.5)
    rate = np.abs(np.diff(offsets)) / DT
    # never reaches 2 m/s: peak sqrt(a d) = 0.5 m/s, over 2 sqrt(d / a) = 2 s
    assert rate.max() < 0.55
    assert 1.5 <= (offsets.size - 1) * DT <= 2.2
    assert not t.any_active


def test_gap_bounds_are_read_from_the_params():
    p = TransitionParams(gap_rate_mps=1.0, gap_accel_mps2=2.0)
    offsets, _ = _walk(10.0, params=p)
    assert offsets[1] == pytest.approx(10.0 - 0.02, abs=1e-12)  # 2 m/s^2 * 0.1 s * 0.1 s
    assert np.max(np.abs(np.diff(offsets))) / DT == pytest.approx(1.0, abs=1e-9)
    assert 10.0 <= (offsets.size - 1) * DT <= 10.8  # 0.5 s up, 9.5 s at 1 m/s, 0.5 s down


def test_begin_needs_an_error_above_the_tolerance():
    t = Transitions(4, DT)
    assert t.offset_of(0).tolist() == []  # no target known yet
    assert t.begin(0, np.array([0.05, -0.05]), np.zeros(2), 0.0) is False
    assert t.begin(0, np.array([np.nan, np.inf]), np.zeros(2), 0.0) is False  # unknown: none
    assert not t.any_active
    assert t.begin(0, np.array([0.0, -0.0501]), np.zeros(2), 0.0) is True
    assert t.active_slots.tolist() == [0]
    assert t.offset_of(0).tolist() == [0.0, -0.0501]
    assert t.offset_of(3).tolist() == [0.0, 0.0]  # not in transition: zeros, one per target
    # a slot with fewer targets is padded; a second begin on a slot replaces the first
    assert t.begin(2, np.array([4.0]), np.zeros(1), 0.0)
    assert t.offset_of(2).tolist() == [4.0, 0.0]
    assert t.begin(0, np.array([1.0, 2.0, 3.0]), np.zeros(3), 0.0)
    assert t.active_slots.tolist() == [2, 0]
    assert t.offset_of(0).tolist() == [1.0, 2.0, 3.0] and t.offset_of(2).tolist() == [4.0, 0.0, 0.0]
    t.end(np.array([2]))
    assert t.active_slots.tolist() == [0]
    t.end(np.array([0]))
    t.end(np.array([0]))  # nothing active: nothing to do
    assert not t.any_active


def test_hidden_gap_enters_the_command_and_the_error():
    t = Transitions(2, DT)
    t.begin(1, np.array([10.0, 30.0]), np.array([-0.1, -0.02]), 0.0)
    command, error = np.array([7.0, 0.2]), np.array([3.0, 10.0])
    t.apply(command, error)
    # wanted = 0.2 - 0.1 * 10 - 0.02 * 30 = -1.4, held to one jerk step: -0.5
    assert command[1] == pytest.approx(-0.5, abs=1e-12)
    assert error[1] == pytest.approx(0.0, abs=1e-12)  # the error to the first target is hidden
    assert command[0] == 7.0 and error[0] == 3.0  # slots not in transition are untouched


def test_limiter_bounds_jerk_then_acceleration():
    p = TransitionParams()
    t = Transitions(1, DT)
    t.begin(0, np.array([50.0]), np.array([0.0]), 0.0)
    out = []
    for _ in range(8):
        c = np.array([3.0])
        t.apply(c, np.zeros(1))
        out.append(float(c[0]))
    assert out == pytest.approx([0.5, 1.0, 1.5, 2.0, 2.5, 2.5, 2.5, 2.5])  # 5 m/s^3, 2.5 m/s^2
    assert p.max_jerk_mps3 * DT == 0.5
    # braking: per-slot deceleration bound, reached at the same jerk
    t.max_decel_mps2[0] = 1.2
    for expected in (2.0, 1.5, 1.0, 0.5, 0.0, -0.5, -1.0, -1.2, -1.2):
        c = np.array([-10.0])
        t.apply(c, np.zeros(1))
        assert c[0] == pytest.approx(expected)


def test_limiter_starts_from_the_acceleration_at_the_switch():
    t = Transitions(1, DT)
    t.begin(0, np.array([50.0]), np.array([0.0]), -2.0)
    c = np.array([1.0])
    t.apply(c, np.zeros(1))
    assert c[0] == pytest.approx(-1.5)


def test_urgent_slots_brake_at_once_but_not_accelerate():
    t = Transitions(3, DT)
    t.begin(0, np.array([50.0]), np.array([0.0]), 0.0)
    t.begin(2, np.array([50.0]), np.array([0.0]), 0.0)
    asked = []

    def urgent(rows):
        asked.append(rows.tolist())
        return rows == 2

    c = np.array([-8.0, 0.0, -8.0])
    t.apply(c, np.zeros(3), urgent=urgent)
    assert asked == [[0, 2]]
    assert c[0] == pytest.approx(-0.5) and c[2] == -8.0  # beyond the 4.5 m/s^2 bound too
    c = np.array([3.0, 0.0, 3.0])
    t.apply(c, np.zeros(3), urgent=urgent)
    # not urgent when the law wants more: one jerk step up from -8 (-7.5), held to -4.5
    assert c[2] == pytest.approx(-4.5)
    assert c[0] == pytest.approx(0.0)


def test_ceiling_caps_the_wanted_command_before_the_limiter():
    t = Transitions(2, DT)
    t.begin(1, np.array([50.0]), np.array([0.0]), 0.0)
    c = np.array([0.0, 2.0])
    t.apply(c, np.zeros(2), ceiling_mps2=np.array([9.0, -3.0]))
    assert c[1] == pytest.approx(-0.5)
    c = np.array([0.0, 2.0])
    t.apply(c, np.zeros(2), ceiling_mps2=np.array([9.0, 0.3]))
    assert c[1] == pytest.approx(0.0)  # min(2, 0.3) from -0.5: one jerk step up


def test_transition_ends_only_when_the_limiter_no_longer_acts():
    t = Transitions(1, DT)
    t.begin(0, np.array([0.06]), np.array([0.0]), -2.5)
    steps = 0
    while t.any_active:
        c = np.array([2.5])
        t.apply(c, np.zeros(1))
        steps += 1
        assert steps < 50
    # the offset is gone after about 0.7 s; the command needs 10 jerk steps from -2.5 to 2.5
    assert steps == 10 and c[0] == pytest.approx(2.5)


def test_resize_keeps_each_slots_braking_bound():
    t = Transitions(2, DT, TransitionParams(max_decel_mps2=3.0))
    t.max_decel_mps2[1] = 7.5
    t.resize(4)
    assert t.max_decel_mps2.tolist() == [3.0, 7.5, 3.0, 3.0]


@pytest.mark.parametrize("field", ["max_accel_mps2", "max_jerk_mps3", "gap_rate_mps",
                                   "catch_up_speed_factor"])
@pytest.mark.parametrize("value", [0.0, -1.0, float("nan"), float("inf"), "2"])
def test_params_refuse_bad_values(field, value):
    with pytest.raises(ParameterError, match=f"TransitionParams.{field} = .*must be finite and > 0"):
        TransitionParams(**{field: value})
    TransitionParams(**{field: 1e-3})


def test_more_targets_than_slots_in_transition_widen_the_columns():
    t = Transitions(6, DT)
    for slot in (0, 1, 2):
        t.begin(slot, np.array([1.0 + slot]), np.array([-0.1]), 0.0)
    t.begin(3, np.array([5.0, 6.0]), np.array([-0.1, -0.2]), 0.0)
    assert [t.offset_of(s).tolist() for s in (0, 3)] == [[1.0, 0.0], [5.0, 6.0]]
    c = np.zeros(6)
    t.apply(c, np.zeros(6))
    # wanted -0.1 o for the three; -0.1 * 5 - 0.2 * 6 = -1.7 for slot 3, held at one jerk step
    assert c[:4] == pytest.approx([-0.1, -0.2, -0.3, -0.5])


def test_defaults_are_the_documented_comfort_and_gap_figures():
    p = TransitionParams()
    assert (p.max_accel_mps2, p.max_decel_mps2, p.max_jerk_mps3) == (2.5, 4.5, 5.0)
    assert (p.gap_rate_mps, p.gap_accel_mps2, p.start_tolerance_m) == (2.0, 0.5, 0.05)
    assert p.catch_up_speed_factor == 1.0  # none unless asked (simpla's is 1.1)


# When a transition ends: its hidden gaps all zero and the limiter no longer binding, to
# 1e-9 m/s^2 (``Transitions.apply``'s done test), on both sides of that tolerance.
#
# Hand case: max jerk 5 m/s^3 at 0.1 s steps lets the command move 0.5 m/s^2 a step; from a
# last command of -0.5 the limiter allows at most 0.0, so a wanted command w > 0 is held at
# 0 and misses by exactly w. Zero sensitivity keeps w the raw command whatever the offsets.


STEP_S = 0.1


def _held_at_zero(wanted_mps2: float) -> Transitions:
    tr = Transitions(capacity=3, step_s=STEP_S, params=TransitionParams(max_jerk_mps3=5.0))
    assert tr.begin(1, np.array([1.0]), np.array([0.0]), accel_mps2=-0.5)
    tr._offset[:] = 0.0  # the hidden gap already walked to zero: only the limiter is left
    command = np.array([0.0, wanted_mps2, 0.0])
    tr.apply(command, np.zeros(3))
    assert command[1] == 0.0  # -0.5 + 5 x 0.1
    return tr


@pytest.mark.parametrize("missed_by, still_active", [
    (1e-9, True),        # exactly the tolerance: still limited, the transition goes on
    (1.005e-9, True),    # just above it
    (0.99e-9, False),    # below it: ended
    (0.0, False),
])
def test_a_transition_ends_once_the_limiter_misses_by_less_than_1e_9(missed_by, still_active):
    tr = _held_at_zero(missed_by)
    assert tr.any_active is still_active
    assert tr.active_slots.tolist() == ([1] if still_active else [])
