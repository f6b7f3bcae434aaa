"""comm/fallback.py's Fallback.step on a two-row platoon, fed link ages and sensed values by
hand: the fresh window (one beacon period - 1 + the largest latency), the gap's opening
rate, the blend after leaving the sensor-only law (time gap 0 once the gap is gone), the
braking floor on the radar gap, the floored flag on both sides, and the event log."""

from __future__ import annotations

import math

import numpy as np
import pytest

from sumo_platoon.comm.fallback import Fallback
from sumo_platoon.comm.params import CommParams
from sumo_platoon.core.topology import build_topology
from sumo_platoon.presets import preset

STEP_S = 0.1
K_S, K_V, K_A = 0.1, 0.7, 0.84  # hybrid-5.2's CTG gains, used by the sensor-only law


def _fallback(**comm):
    # p0.v0 (profile) <- p0.v1 (row 0, CTG head) <- p0.v2 (row 1, CS): one link into each row
    topo = build_topology([preset("hybrid-5.2").with_(size=2)])
    params = CommParams(**comm)
    return Fallback(topo, params, params.steps(STEP_S), STEP_S)


def _sensed(pred_now_m=(200.0, 160.0)):
    # both rows 40 m behind their (delayed) predecessor at 20 m/s: present gap (40 - 10) / 20
    return {"pred_pos_m": np.array([200.0, 160.0]), "pred_speed_mps": np.array([20.0, 20.0]),
            "own_pos_m": np.array([160.0, 120.0]), "own_speed_mps": np.array([20.0, 20.0]),
            "own_accel_mps2": np.array([0.5, 0.0]), "pred_now_pos_m": np.array(pred_now_m),
            "pred_now_speed_mps": np.array([20.0, 20.0])}


def _step(fb, k, ages, nominal=(1.0, 1.0), sensed=None):
    return fb.step(k * STEP_S, np.array(ages), np.array([True, True]), np.array([0, 1]),
                   np.array(nominal, dtype=float), sensed or _sensed())


def _krauss_bound(gap_m, v, vp, b=4.0, tau=0.5, min_gap=2.0, max_decel=8.0):
    v_safe = -b * tau + math.sqrt(max((b * tau) ** 2 + vp ** 2 + 2 * b * (gap_m - min_gap), 0.0))
    return max((v_safe - v) / tau, -max_decel)


@pytest.mark.parametrize("age, recovers", [(3, True), (4, False)])
def test_recovery_needs_ages_within_a_beacon_period_minus_one_plus_the_latency(age, recovers):
    # beacon 3 steps, latency up to 1 step: a perfect link's messages are up to 3 steps old
    fb = _fallback(beacon_period_s=0.3, latency_max_s=0.1, timeout_s=0.5, recovery_s=0.3)
    _step(fb, 0, [6, 0])  # 6 > 5 steps: row 0's own links are stale
    assert fb.own.tolist() == [True, False] and fb.degraded.tolist() == [True, True]
    for k in range(1, 4):
        _step(fb, k, [age, 0])
    assert fb.own.tolist() == [not recovers, False]


def test_the_gap_opens_at_the_opening_rate_from_the_present_gap():
    fb = _fallback(gap_opening_rate=0.2)  # 0.2 s per s: 0.02 s a step
    gaps = []
    for k in range(3):
        _step(fb, k, [9, 9])
        gaps.append(fb.gap_s.copy())
    np.testing.assert_allclose(np.array(gaps)[:, 0], [1.5, 1.52, 1.54])
    np.testing.assert_allclose(np.array(gaps)[:, 1], [1.5, 1.52, 1.54])
    kinds = [(e["event"], e["vehicle"], e["time_gap_s"]) for e in fb.events]
    assert kinds == [("degraded", "p0.v1", 1.5), ("degraded", "p0.v2", 1.5)]
    assert all(e["own_links"] for e in fb.events)  # both links stale


def test_after_leaving_the_blend_uses_time_gap_0_and_the_floor_acts_only_with_weight():
    # blend in 2 steps, gaps close at once, no jerk limit in the way, recovery after 3 steps
    fb = _fallback(blend_s=0.2, gap_closing_rate=100.0, transition_jerk_mps3=1e6, recovery_s=0.3)
    # step 0, nominal: a close predecessor (radar gap 3 m) does not floor a weight-0 command
    cmd = _step(fb, 0, [0, 0], sensed=_sensed(pred_now_m=(168.0, 128.0)))
    assert cmd.tolist() == [1.0, 1.0] and fb.floored.tolist() == [False, False]
    _step(fb, 1, [9, 0])  # row 0 stale: both rows degrade, weight 0.5
    for k in (2, 3):
        _step(fb, k, [0, 0])
    assert fb.degraded.tolist() == [True, True] and fb.weight.tolist() == [1.0, 1.0]
    # step 4: 3 fresh steps, row 0 recovers, the gaps close at once and both leave (gap NaN);
    # the weight falls to 0.5 and the sensor-only law blended in runs at time gap 0:
    # a = 0.1 x (200 - 160 - 10 - 0 x 20) + 0.7 x 0 + 0.84 x (0 - a_own)
    cmd = _step(fb, 4, [0, 0], nominal=(2.0, -1.0))
    assert np.isnan(fb.gap_s).all() and fb.weight.tolist() == [0.5, 0.5]
    acc = np.array([K_S * 30.0 - K_A * 0.5, K_S * 30.0])
    np.testing.assert_allclose(cmd, 0.5 * np.array([2.0, -1.0]) + 0.5 * acc)
    assert fb.floored.tolist() == [False, False]  # the radar gaps are 35 m: bound 7.7 m/s^2
    assert [e["event"] for e in fb.events] == ["degraded"] * 2 + ["closing"] * 2 + ["recovered"] * 2
    assert [e["time_gap_s"] for e in fb.events] == [1.5, 1.5, None, None, None, None]
    assert [e["own_links"] for e in fb.events] == [True, False, False, False, False, False]
    assert [e["target_time_gap_s"] for e in fb.events] == [pytest.approx(fb.h_deg[0])] * 6


def test_the_braking_floor_reads_the_radar_gap_and_sets_floored():
    fb = _fallback(blend_s=0.1, transition_jerk_mps3=1e6)
    # row 0: radar gap 170 - 160 - 5 = 5 m; row 1: 300 - 120 - 5 = 175 m (no floor)
    sensed = _sensed(pred_now_m=(170.0, 300.0))
    cmd = _step(fb, 0, [9, 9], nominal=(3.0, 3.0), sensed=sensed)  # weight 1 at once
    bound = _krauss_bound(5.0, 20.0, 20.0)
    assert bound == pytest.approx((-2 + math.sqrt(4 + 400 + 8 * 3)) / 0.5 - 40.0)  # -2.62
    law = K_S * (200.0 - 160.0 - 10.0 - 1.5 * 20.0) - K_A * 0.5  # at the present gap 1.5 s
    assert law > bound  # so the floor binds on row 0
    assert cmd[0] == pytest.approx(bound) and fb.floored.tolist() == [True, False]
    assert cmd[1] == pytest.approx(K_S * (160.0 - 120.0 - 10.0 - 1.5 * 20.0))


@pytest.mark.parametrize("nominal, floored", [(-3.0, True), ("tie", False), (-3.6, False)])
def test_floored_means_the_bound_is_below_the_blended_command(nominal, floored):
    # radar gap 6.625 m: v_safe = -2 + sqrt(4 + 400 + 8 x 4.625) = -2 + 21 = 19 m/s, so the
    # bound is (19 - 20) / 0.5 = -2 m/s^2 exactly; half blended after one step (blend 0.2 s)
    # with the sensor-only law's -0.84 x 0.5 = -0.42 (zero spacing error at 1.5 s)
    assert _krauss_bound(6.625, 20.0, 20.0) == -2.0
    acc = -K_A * 0.5
    if nominal == "tie":  # the blend lands on the bound itself: not below it, not floored
        nominal = (-2.0 - 0.5 * acc) / 0.5
        assert (1.0 - 0.5) * nominal + 0.5 * acc == -2.0
    fb = _fallback(blend_s=0.2, transition_jerk_mps3=1e6)
    cmd = _step(fb, 0, [9, 9], nominal=(nominal, 0.0), sensed=_sensed(pred_now_m=(171.625, 300.0)))
    assert fb.weight[0] == 0.5
    blended = 0.5 * nominal + 0.5 * acc
    assert cmd[0] == pytest.approx(min(blended, -2.0)) and bool(fb.floored[0]) is floored
