"""Route positions (measures/route_position.py) by hand on small arrays, without SUMO.

tests/test_measures_geometry.py checks the same function against SUMO's SSM device on a
ring and a junction; these cases pin each rule of the start with numbers worked out below:
which sample places a vehicle (the first one where both are on one lane and all four
readings exist), the vehicle-0 rule, given starts, and the frame built from an FCD.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from sumo_platoon.measures.route_position import (
    route_position_frame,
    route_positions_m,
    start_positions_from_manifest,
)

nan = np.nan
# 8 samples (rows) of 3 vehicles in road order (columns). Vehicle 0 is on lane 2 at t0,
# vehicle 1 on lane 1 then; from t1 on all three are on lane 0. The lane positions are
# deliberately not consistent with the odometers (vehicle 0 gains 1 m a sample from t2,
# vehicle 2 from t4), so the sample chosen shows in the start.
LANE = np.array([[2, 1, 0]] + [[0, 0, 0]] * 7, dtype=float)
ODO = np.array([[0, 0, 0], [10, 10, 5], [20, nan, 10], [30, 30, 15],
                [nan, 40, 20], [50, 50, 25], [60, 60, 30], [70, 70, 35]], dtype=float)
POS = np.array([[40, 5, 0], [50, nan, 5], [61, 20, 10], [nan, 30, 15],
                [83, 40, 21], [94, 50, 26], [105, 60, 31], [116, 70, 36]], dtype=float)
# vehicle 0: its first sample, t0: 40 - 0 = 40 (t1 would give 50 - 10 = 40 too, but t0's
#   lane position with t1's odometer 30, t1's with t0's 50).
# vehicle 1: on vehicle 0's lane from t1, but t1 lacks its lane position, t2 its odometer,
#   t3 vehicle 0's lane position, t4 vehicle 0's odometer: placed at t5,
#   40 + 50 - (94 - 50) - 50 = -4 (t6 would give 40 + 60 - (105 - 60) - 60 = -5, t0 on
#   different lanes 40 + 0 - (40 - 5) - 0 = 5).
# vehicle 2: behind vehicle 1 at t3 (t1 and t2 lack vehicle 1's readings):
#   -4 + 30 - (30 - 15) - 15 = -4 (t4 would give -4 + 40 - (40 - 21) - 20 = -3).
STARTS = np.array([40.0, -4.0, -4.0])


def test_each_start_from_the_first_sample_on_one_lane_with_all_four_readings():
    got = route_positions_m(ODO, POS, LANE)
    np.testing.assert_array_equal(got, ODO + STARTS)  # NaN where the odometer is NaN


def test_given_starts_are_used_as_is_and_the_next_vehicle_placed_behind_them():
    # vehicle 1 given 7: vehicle 2 behind it at t3, 7 + 30 - (30 - 15) - 15 = 7
    got = route_positions_m(ODO, POS, LANE, np.array([nan, 7.0, nan]))
    np.testing.assert_array_equal(got, ODO + np.array([40.0, 7.0, 7.0]))
    # the last vehicle given: vehicle 0 still takes its own first sample (no one ahead of it)
    got = route_positions_m(ODO, POS, LANE, np.array([nan, nan, 100.0]))
    np.testing.assert_array_equal(got, ODO + np.array([40.0, -4.0, 100.0]))


def test_a_vehicle_behind_one_without_a_start_takes_its_own_first_sample():
    pos = POS.copy()
    pos[:, 0] = nan  # vehicle 0 never has a lane position: no start (NaN)
    got = route_positions_m(ODO, pos, LANE)
    # vehicle 1: its first sample with both readings is t0, 5 - 0 = 5; vehicle 2 behind it
    # at t3: 5 + 30 - (30 - 15) - 15 = 5
    assert np.isnan(got[:, 0]).all()
    np.testing.assert_array_equal(got[:, 1:], ODO[:, 1:] + np.array([5.0, 5.0]))


def test_vehicles_never_on_one_lane_each_keep_the_vehicle_0_rule():
    lane = np.tile(np.array([0.0, 1.0, 2.0]), (8, 1))
    # vehicle 1's first sample with both readings is t0: 5 - 0; vehicle 2's t0: 0 - 0
    np.testing.assert_array_equal(route_positions_m(ODO, POS, lane),
                                  ODO + np.array([40.0, 5.0, 0.0]))


def test_without_lane_data_unknown_starts_are_zero():
    start = np.array([nan, 12.5, nan])
    np.testing.assert_array_equal(route_positions_m(ODO, None, None, start),
                                  ODO + np.array([0.0, 12.5, 0.0]))
    # lane positions without lane codes (or the reverse) are no lane data either
    np.testing.assert_array_equal(route_positions_m(ODO, POS, None), ODO)
    np.testing.assert_array_equal(route_positions_m(ODO, None, LANE), ODO)
    np.testing.assert_array_equal(start, [nan, 12.5, nan])  # the caller's array is left alone


def test_bad_shapes_are_refused_with_the_shape():
    with pytest.raises(ValueError, match=r"odometer_m must be \(time x vehicle\), got shape \(8,\)"):
        route_positions_m(ODO[:, 0])
    with pytest.raises(ValueError, match=r"one value per vehicle \(3\), got \(2,\)"):
        route_positions_m(ODO, start_m=np.zeros(2))


def test_manifest_starts_finite_numbers_only():
    vehicles = [{"start_position_m": 12.5}, {}, {"start_position_m": float("inf")},
                {"start_position_m": "3"}, {"start_position_m": 4}, {"start_position_m": None}]
    np.testing.assert_array_equal(start_positions_from_manifest(vehicles),
                                  [12.5, nan, nan, nan, 4.0, nan])


def _fcd(with_lanes=True):
    # "lead" on a_0 throughout; "back" on b_0 at t0, then on a_0 (lane codes: a_0 0, b_0 1)
    rows = [(0.0, "lead", 0.0, 30.0, "a_0"), (1.0, "lead", 10.0, 40.0, "a_0"),
            (2.0, "lead", 20.0, 50.0, "a_0"),
            (0.0, "back", 0.0, 5.0, "b_0"), (1.0, "back", 10.0, 12.0, "a_0"),
            (2.0, "back", 21.0, 23.0, "a_0")]
    fcd = pd.DataFrame(rows, columns=["time_s", "vehicle", "odometer_m", "pos_m", "lane"])
    return fcd if with_lanes else fcd.drop(columns=["lane"])


def test_frame_places_the_follower_on_the_first_shared_lane():
    frame = route_position_frame(_fcd(), [{"id": "lead"}, {"id": "back"}])
    assert list(frame.columns) == ["lead", "back"] and list(frame.index) == [0.0, 1.0, 2.0]
    # lead: 30 - 0 = 30; back, on a_0 with lead at t1: 30 + 10 - (40 - 12) - 10 = 2
    np.testing.assert_array_equal(frame["lead"], [30.0, 40.0, 50.0])
    np.testing.assert_array_equal(frame["back"], [2.0, 12.0, 23.0])
    # a manifest start wins, and columns follow the manifest's order
    frame = route_position_frame(_fcd(), [{"id": "lead"}, {"id": "back", "start_position_m": 100}])
    np.testing.assert_array_equal(frame["back"], [100.0, 110.0, 121.0])


def test_frame_without_lanes_is_the_odometer_plus_the_manifest_start():
    frame = route_position_frame(_fcd(with_lanes=False),
                                 [{"id": "lead", "start_position_m": 3.0}, {"id": "back"}])
    np.testing.assert_array_equal(frame.to_numpy(), [[3.0, 0.0], [13.0, 10.0], [23.0, 21.0]])


def test_frame_samples_without_a_lane_share_no_lane():
    fcd = _fcd()
    fcd["lane"] = fcd["lane"].astype(object)
    fcd.loc[fcd["time_s"] == 1.0, "lane"] = None  # neither has a lane at t1 (code -1)
    fcd.loc[(fcd["vehicle"] == "back") & (fcd["time_s"] == 2.0), "pos_m"] = 24.0
    # back is placed at t2, 30 + 20 - (50 - 24) - 21 = 3; two missing lanes taken as one
    # lane would place it at t1: 30 + 10 - (40 - 12) - 10 = 2
    frame = route_position_frame(fcd, [{"id": "lead"}, {"id": "back"}])
    np.testing.assert_array_equal(frame["back"], [3.0, 13.0, 24.0])


def test_vehicle_0_seen_first_after_driving_starts_behind_its_first_lane_position():
    odo, pos = ODO.copy(), POS.copy()
    odo[0, 0] = pos[0, 0] = nan  # vehicle 0 first seen at t1, 10 m driven: 50 - 10 = 40
    got = route_positions_m(odo, pos, LANE)
    np.testing.assert_array_equal(got, odo + STARTS)
    odo[:, 0] += 7.0  # 7 m more on the odometer, the same lane positions: 7 m further back
    np.testing.assert_array_equal(route_positions_m(odo, pos, LANE)[:, 0], pos[1, 0] - 17.0 + odo[:, 0])
