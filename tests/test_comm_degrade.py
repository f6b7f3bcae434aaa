"""comm/degrade.py's pure functions by hand: who is stale or fresh, the mode's hysteresis,
the sensor-only law (Eq. 6 with no communicated acceleration), the blend, the jerk limit,
Krauss's braking bound and the gap's opening and closing, on both sides of every check."""

from __future__ import annotations

import math

import numpy as np
import pytest

from sumo_platoon.comm import degrade

T, F = True, False


def test_receivers_with_a_link_in_the_mask():
    got = degrade.receivers_where(np.array([T, F, T, T]), np.array([0, 1, 2, 0]), 4)
    assert got.tolist() == [T, F, T, F]  # receiver 3 has no link, 1 only an unmasked one
    assert degrade.receivers_where(np.array([F, F]), np.array([0, 1]), 3).tolist() == [F, F, F]


def test_stale_past_the_timeout_fresh_up_to_the_perfect_age():
    age = np.array([6, 5, 2, 3, 9])
    active = np.array([T, T, T, T, F])  # the last link is closed: its age counts for nothing
    receiver = np.array([0, 1, 2, 3, 4])
    stale, fresh = degrade.stale_and_fresh(age, active, receiver, 5, timeout_steps=5, fresh_steps=2)
    assert stale.tolist() == [T, F, F, F, F]  # 6 > 5; exactly 5 is not stale
    assert fresh.tolist() == [F, F, T, F, T]  # 2 is fresh, 3 is not; no link: fresh


def test_the_mode_enters_on_stale_and_leaves_after_recovery_fresh_steps():
    degraded = np.array([F, F, T, T, T, T])
    fresh_run = np.array([0, 4, 2, 1, 2, 7])
    stale = np.array([T, F, F, F, T, F])
    fresh = np.array([F, T, T, T, F, F])
    mode, run, entered, recovered = degrade.update_mode(degraded, fresh_run, stale, fresh, 3)
    assert run.tolist() == [0, 5, 3, 2, 0, 0]  # fresh: one more; not fresh: 0
    assert recovered.tolist() == [F, F, T, F, F, F]  # 3 fresh steps in a row; 2 are not enough
    assert entered.tolist() == [T, F, F, F, F, F]  # stale and not degraded before
    assert mode.tolist() == [T, F, F, T, T, T]


def test_present_gap_is_the_gap_with_zero_spacing_error_above_1_mps():
    pred = np.array([100.0, 100.0, 100.0])
    own = np.array([60.0, 60.0, 60.0])
    speed = np.array([20.0, 1.0, 0.999])
    got = degrade.present_gap_s(pred, own, speed, np.array([7.0, 7.0, 7.0]), np.array([1.5, 1.5, 1.5]))
    # (100 - 60 - 7) / v: 33 / 20 = 1.65 s; at exactly 1 m/s 33 s; below it the fall-back gap
    assert got.tolist() == [pytest.approx(1.65), pytest.approx(33.0), 1.5]


def test_sensor_only_command_is_eq_6_without_the_predecessor_s_acceleration():
    # e = 100 - 60 - 7 - 1.2 x 20 = 9 m; u = 0.2 x 9 + 0.7 x (18 - 20) + 0.3 x (0 - 0.5)
    got = degrade.sensor_only_command_mps2(
        np.array([100.0, 80.0]), np.array([18.0, 20.0]), np.array([60.0, 60.0]),
        np.array([20.0, 20.0]), np.array([0.5, -1.0]), np.array([7.0, 5.0]), np.array([1.2, 0.5]),
        np.array([0.2, 1.0]), np.array([0.7, 0.5]), np.array([0.3, 0.1]))
    # second: e = 80 - 60 - 5 - 0.5 x 20 = 5; u = 5 + 0 + 0.1 x (0 + 1)
    assert got.tolist() == [pytest.approx(0.2 * 9 + 0.7 * -2 + 0.3 * -0.5), pytest.approx(5.1)]


def test_blend_weight_moves_by_dt_over_blend_s_within_0_and_1():
    w = np.array([0.0, 0.95, 0.5, 0.05, 1.0])
    degraded = np.array([T, T, F, F, F])
    got = degrade.blend_weight(w, degraded, 0.1, 0.5)  # 0.2 a step
    assert got.tolist() == [pytest.approx(0.2), 1.0, pytest.approx(0.3), 0.0, pytest.approx(0.8)]


def test_transition_command_targets_blend_floor_and_rate_limit():
    prev = np.array([0.0, 0.0, 0.0, 0.0, 1.0])
    nominal = np.array([1.0, 1.0, 1.0, 1.0, 2.0])
    deg = np.array([-1.0, -1.0, -1.0, -1.0, -3.0])
    weight = np.array([0.0, 1.0, 0.25, 0.25, 0.5])
    weight_prev = np.array([0.0, 1.0, 0.0, 0.25, 0.5])
    limiting = np.array([F, F, F, T, T])
    floor = np.array([-9.0, 9.0, 9.0, 0.0, -0.6])  # an upper bound: row 0 would be -9 if applied
    cmd, lim = degrade.transition_command_mps2(prev, nominal, deg, weight, weight_prev, limiting, 0.3, floor)
    # row 0: weight 0, the nominal 1.0 exactly (the floor only acts where the degraded law has
    # weight); row 1: weight 1, the degraded -1.0; row 2: the weight moved, target
    # 0.75 - 0.25 = 0.5, limited to +0.3; row 3: limiting, target min(0.5, floor 0) = 0, a
    # change of 0 <= 0.3: caught up, not limiting any more; row 4: target min(-0.5, -0.6) =
    # -0.6, 1.6 from 1.0: 1.0 - 0.3
    assert cmd.tolist() == [1.0, -1.0, pytest.approx(0.3), 0.0, pytest.approx(0.7)]
    assert lim.tolist() == [F, F, T, F, T]
    # without a floor row 3 targets 0.5: 0.5 > 0.3 from 0, still limiting
    cmd, lim = degrade.transition_command_mps2(prev, nominal, deg, weight, weight_prev, limiting, 0.3)
    assert cmd[3] == pytest.approx(0.3) and lim[3]
    # a change of exactly the bound does not keep a row limiting
    cmd, lim = degrade.transition_command_mps2(np.array([0.2]), np.array([0.5]), np.array([0.0]),
                                               np.array([0.0]), np.array([0.0]), np.array([T]), 0.3)
    assert cmd.tolist() == [0.5] and lim.tolist() == [F]


def test_braking_bound_is_krauss_safe_speed_reached_in_one_response_time():
    b, tau, min_gap = 4.0, 0.5, 2.0
    gap = np.array([20.0, 2.0, 300.0, 0.0])
    v = np.array([25.0, 20.0, 10.0, 30.0])
    vp = np.array([20.0, 0.0, 10.0, 0.0])
    got = degrade.braking_bound_mps2(gap, v, vp, min_gap, b, np.array([tau] * 4), 8.0)
    want = []
    for g, vi, vpi in zip(gap, v, vp, strict=True):
        root = (b * tau) ** 2 + vpi ** 2 + 2 * b * (g - min_gap)
        v_safe = -b * tau + math.sqrt(max(root, 0.0))
        want.append(max((v_safe - vi) / tau, -8.0))
    # row 0: v_safe = -2 + sqrt(4 + 400 + 144) = 21.409; (21.409 - 25) / 0.5 = -7.18
    assert want[0] == pytest.approx((-2 + math.sqrt(548)) / 0.5 - 50)
    # row 1 at the minimum gap, predecessor stopped: v_safe = 0, -40 m/s^2 floored at -8;
    # row 3 below it: the root is clipped at 0, v_safe = -2, floored at -8 as well
    assert want[1] == -8.0 and want[3] == -8.0 and want[2] > 50
    assert got.tolist() == pytest.approx(want)


def test_first_rows_and_propagation_stay_within_a_platoon():
    platoon = np.array([0, 0, 0, 3, 3, 7])
    first = degrade.first_rows(platoon)
    assert first.tolist() == [0, 0, 0, 3, 3, 5]
    own = np.array([F, T, F, T, F, F])
    # row 1 degrades row 2 behind it, not row 0 ahead; row 3 degrades row 4; platoon 7 is free
    assert degrade.propagate_down(own, first).tolist() == [F, T, T, T, T, F]
    assert degrade.propagate_down(np.array([T, F, F, F, F, F]), first).tolist() == [T, T, T, F, F, F]


def test_step_fallback_opens_from_the_present_gap_and_closes_to_the_nominal():
    first = np.array([0, 0, 0, 3])
    nominal, degraded_gap = np.full(4, 1.0), np.full(4, 2.0)
    # step 1: row 0's links are stale; rows 0-2 enter at the present gap clipped to [1, 2]
    mode, gap, entered, left, closing = degrade.step_fallback(
        np.array([F, F, F, F]), np.full(4, np.nan), np.array([T, F, F, F]), first,
        np.array([1.5, 0.4, 3.0, 1.7]), degraded_gap, nominal, 0.1, 0.05)
    assert mode.tolist() == [T, T, T, F] and entered.tolist() == [T, T, T, F]
    assert gap[:3].tolist() == [1.5, 1.0, 2.0] and np.isnan(gap[3])
    assert not left.any() and not closing.any()
    # step 2: still stale: every gap opens by 0.1, up to 2.0
    mode, gap, entered, left, closing = degrade.step_fallback(
        mode, gap, np.array([T, F, F, F]), first, np.full(4, 1.7), degraded_gap, nominal, 0.1, 0.05)
    assert gap[:3].tolist() == [pytest.approx(1.6), pytest.approx(1.1), 2.0] and not entered.any()
    # step 3: fresh again: every gap closes by 0.05 towards 1.0; nobody has left
    mode, gap, entered, left, closing = degrade.step_fallback(
        mode, gap, np.array([F, F, F, F]), first, np.full(4, 1.7), degraded_gap, nominal, 0.1, 0.05)
    assert closing.tolist() == [T, T, T, F] and mode.tolist() == [T, T, T, F]
    assert gap[:3].tolist() == [pytest.approx(1.55), pytest.approx(1.05), pytest.approx(1.95)]
    # row 1 reaches 1.0 next, but it stays while row 0 ahead of it has not closed
    mode, gap, entered, left, closing = degrade.step_fallback(
        mode, gap, np.array([F, F, F, F]), first, np.full(4, 1.7), degraded_gap, nominal, 0.1, 0.05)
    assert gap[1] == 1.0 and mode.tolist() == [T, T, T, F] and not left.any()
    # rows that have all closed leave together; the gap of a row out of the law is NaN
    mode, gap, entered, left, closing = degrade.step_fallback(
        np.array([T, T, F, F]), np.array([1.0, 1.0, np.nan, np.nan]), np.array([F, F, F, F]), first,
        np.full(4, 1.7), degraded_gap, nominal, 0.1, 0.05)
    assert left.tolist() == [T, T, F, F] and not mode.any() and np.isnan(gap).all()


def test_a_row_out_of_transition_gets_its_law_exactly_even_if_the_other_is_nan():
    # weight 1: the degraded command, whatever the nominal law says (a NaN nominal command,
    # e.g. of a cleared column, must not leak in as 0 x NaN); weight 0: the nominal one
    cmd, lim = degrade.transition_command_mps2(
        np.array([0.0, 0.0]), np.array([np.nan, 0.7]), np.array([-1.5, np.nan]),
        np.array([1.0, 0.0]), np.array([1.0, 0.0]), np.array([F, F]), 0.3, np.array([5.0, 5.0]))
    assert cmd.tolist() == [-1.5, 0.7] and lim.tolist() == [F, F]


def test_a_steady_blend_is_the_weighted_sum_and_the_bound_at_a_standstill_near_contact():
    # weight 0.25 that did not move, not limiting: 0.75 x 2 + 0.25 x (-1) = 1.25 exactly
    cmd, lim = degrade.transition_command_mps2(np.array([0.0]), np.array([2.0]), np.array([-1.0]),
                                               np.array([0.25]), np.array([0.25]), np.array([F]), 0.3)
    assert cmd.tolist() == [1.25] and lim.tolist() == [F]
    # at rest, both stopped, 1.5625 m and 1 m apart (min gap 2 m, b = 4, tau = 0.5):
    # root 4 + 8 x (-0.4375) = 0.5: v_safe = -2 + sqrt(0.5), bound 2 v_safe = -2.586;
    # root 4 - 8 < 0, clipped at 0: v_safe = -2, bound -4 (both above the -8 floor)
    got = degrade.braking_bound_mps2(np.array([1.5625, 1.0]), np.zeros(2), np.zeros(2), 2.0, 4.0,
                                     np.array([0.5, 0.5]), 8.0)
    assert got.tolist() == pytest.approx([2 * (-2 + math.sqrt(0.5)), -4.0])
