"""Controller authority counted by hand, and the gap-opening law against its closed form.

Pure arrays, no SUMO (the real-SUMO side: tests/test_engine_safety.py)."""

import numpy as np
import pytest

from sumo_platoon.core.authority import OVERRULE_TOLERANCE_MPS, Authority, share
from sumo_platoon.core.merging import (
    MERGE_DECEL_MPS2,
    MERGE_GAIN_GAP,
    MERGE_GAIN_SPEED,
    MERGE_TIME_GAP_S,
    gap_opening_accel_mps2,
)


def test_authority_counts_what_sumo_changed_and_brakings_past_the_decel():
    a = Authority(4)
    told = np.array([10.0, 20.0, 30.0])
    a.sent(np.array([0, 1, 2]), told)
    previous = np.array([10.0, 20.0, 30.0, 5.0])
    # slot 0 applied exactly, slot 1 lowered by just under the tolerance (applied), slot 2
    # lowered by 0.6 m/s in 0.1 s (6 m/s^2 > its 4.5: an emergency); slot 3 was not told
    speed = np.array([10.0, 20.0 - 0.9 * OVERRULE_TOLERANCE_MPS, 29.4, 0.0])
    over = a.compare(speed, previous, 0.1, np.array([4.5, 4.5, 4.5, 4.5]))
    assert over.tolist() == [2]
    assert a.last_told_mps.tolist() == [30.0]
    assert a.last_accel_mps2 == pytest.approx([-6.0])
    assert (a.commanded.tolist(), a.overruled.tolist(), a.emergencies.tolist()) == (
        [1, 1, 1, 0], [0, 0, 1, 0], [0, 0, 1, 0])
    # a milder overrule is not an emergency: 0.3 m/s in 0.1 s is 3 m/s^2 < 4.5
    a.sent(np.array([2]), np.array([29.4]))
    over = a.compare(np.array([0, 0, 29.1, 0.0]), speed, 0.1, np.full(4, 4.5))
    assert over.tolist() == [2] and a.emergencies[2] == 1 and a.overruled[2] == 2
    assert (a.total_commanded, a.total_overruled, a.total_emergencies) == (4, 2, 1)
    assert a.reset(2) == (2, 2, 1) and a.commanded[2] == 0 and np.isnan(a.told_mps[2])
    assert a.compare(speed, previous, 0.1, np.full(4, 4.5)).size == 0  # nothing pending
    a.resize(6)
    assert a.commanded.size == 6 and a.commanded[:2].tolist() == [1, 1]
    assert share(0, 0) != share(0, 0) and share(200, 3) == pytest.approx(0.985)


def test_gap_opening_is_a_ctg_law_on_the_merger_bounded_below():
    # 20 m/s, merger 25 m ahead at 18 m/s: 0.25 (25 - 20) + 0.5 (18 - 20) = 0.25
    got = gap_opening_accel_mps2(np.array([25.0]), np.array([20.0]), np.array([18.0]),
                                 np.array([5.0]))
    assert got == pytest.approx([MERGE_GAIN_GAP * (25 - MERGE_TIME_GAP_S * 20)
                                 + MERGE_GAIN_SPEED * (18 - 20)]) and got[0] == pytest.approx(0.25)
    # alongside (gap -3 m with a 5 m merger: its front 2 m ahead), and 10 m behind one at
    # its own speed: both brake, at most 2 m/s^2
    got = gap_opening_accel_mps2(np.array([-3.0, 10.0]), np.array([20.0, 20.0]),
                                 np.array([20.0, 20.0]), np.array([5.0, 5.0]))
    assert got.tolist() == [-MERGE_DECEL_MPS2, -MERGE_DECEL_MPS2]  # 0.25 (10 - 20) = -2.5, bounded
    assert MERGE_DECEL_MPS2 == 2.0
    # the merger's front at or behind the CAV's front: it merges behind, no cap
    got = gap_opening_accel_mps2(np.array([-5.0, -7.0]), np.array([20.0, 20.0]),
                                 np.array([20.0, 20.0]), np.array([5.0, 5.0]))
    assert np.isinf(got).all()


def test_gap_opening_settles_at_the_time_gap_behind_a_steady_merger():
    # the closed loop s^2 + (k_v + k_s h) s + k_s: from 5 m behind a merger at 20 m/s the
    # gap opens to h v = 20 m and the speed returns to 20 m/s, never braking past 2 m/s^2
    dt, gap, v, a_min = 0.1, 5.0, 20.0, 0.0
    for _ in range(600):
        u = float(gap_opening_accel_mps2(np.array([gap]), np.array([v]), np.array([20.0]),
                                         np.array([5.0]))[0])
        a_min = min(a_min, u)
        gap += (20.0 - v) * dt
        v += u * dt
    assert gap == pytest.approx(MERGE_TIME_GAP_S * 20.0, abs=0.05)
    assert v == pytest.approx(20.0, abs=0.01) and a_min >= -MERGE_DECEL_MPS2


def test_after_an_overrule_the_model_continues_from_what_sumo_did():
    """The vehicle model's state is the sensed one: the next command's lag step starts from
    the acceleration SUMO realised, (v_real - v_before) / step, not the commanded one."""
    from sumo_platoon.core.fleet import Fleet, VehicleInfo
    from sumo_platoon.core.formation import NO_VEHICLE
    from sumo_platoon.presets import preset

    fleet = Fleet(0.1, free_road="cruise")
    slot = fleet.admit_cav("c", preset("hybrid-5.2"), VehicleInfo(length_m=5.0,
                           max_accel_mps2=2.6, max_decel_mps2=4.5, max_speed_mps=30.0),
                           20.0, 0.0)
    fleet.observe(np.array([slot]), np.array([NO_VEHICLE]), np.array([0.0]))
    told = float(fleet.step().next_speed_mps[slot])
    assert told > 20.0  # the cruise law speeds it up towards 30 m/s
    # SUMO realised 19.5 m/s instead (a lane's end ahead, say): -5 m/s^2, past its 4.5
    fleet.speed_mps[slot] = 19.5
    fleet.odometer_m[slot] = 1.95
    got = fleet.step()
    assert got.overruled.tolist() == [slot]
    assert got.accel_mps2[slot] == pytest.approx(-5.0)
    a = fleet.authority
    assert (a.commanded[slot], a.overruled[slot], a.emergencies[slot]) == (1, 1, 1)
    assert a.last_told_mps[0] == pytest.approx(told)
    expected = 19.5 + fleet._accel_to_speed[slot] * -5.0 + fleet._command_to_speed[slot] * \
        got.command_mps2[slot]
    assert got.next_speed_mps[slot] == pytest.approx(expected, rel=1e-12)
    assert fleet.authority_of("c") == (1, 1, 1)
    fleet.release("c")
    assert fleet.authority_of("c") == (1, 1, 1)  # kept for the vehicle's record


def test_a_vehicles_authority_counts_add_up_over_every_slot_it_held():
    """A CAV handed to SUMO and taken back (a bus at its stops) gets a new slot each time:
    its record is the sum of each count over all of them, each count in its own place."""
    from sumo_platoon.core.fleet import Fleet, VehicleInfo
    from sumo_platoon.presets import preset

    fleet = Fleet(0.1)
    a = fleet.authority
    slot = fleet.admit_cav("bus", preset("hybrid-5.2"), VehicleInfo(length_m=12.0), 10.0, 0.0)
    a.commanded[slot], a.overruled[slot], a.emergencies[slot] = 4, 0, 0  # never overruled
    fleet.release("bus")
    assert fleet.authority_of("bus") == (4, 0, 0)
    slot = fleet.admit_cav("bus", preset("hybrid-5.2"), VehicleInfo(length_m=12.0), 0.0, 50.0)
    a.commanded[slot], a.overruled[slot], a.emergencies[slot] = 7, 3, 1
    assert fleet.authority_of("bus") == (11, 3, 1)  # the slot held now included
    fleet.release("bus")
    slot = fleet.admit_cav("bus", preset("hybrid-5.2"), VehicleInfo(length_m=12.0), 0.0, 90.0)
    a.commanded[slot], a.overruled[slot], a.emergencies[slot] = 20, 5, 2
    assert fleet.authority_of("bus") == (31, 8, 3)
    assert fleet.authority_of("nobody") == (0, 0, 0)
