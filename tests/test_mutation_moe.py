"""The helpers of measures/moe.py by hand: the step inferred from the times, the position
column, the row of each sample, the groups, and a run whose lane positions differ from x.
Written to kill the mutants of measures/moe.py the whole-table tests let through
(docs/testing.md)."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from sumo_platoon.errors import OutputReadError, ParameterError
from sumo_platoon.measures.moe import (
    MoeConventions,
    _groups,
    _time_rows,
    along_road_column,
    compute_moe,
    infer_step_s,
    moe_column,
)
from tests.test_measures_moe import VEHICLES, fcd_frame


def test_infer_step_is_the_median_spacing_of_the_distinct_times():
    assert infer_step_s(np.array([0.0, 0.1, 0.1, 0.2, 0.4])) == pytest.approx(0.1)
    assert infer_step_s(np.array([3.0, 3.5])) == pytest.approx(0.5)  # two times are enough
    with pytest.raises(ParameterError, match="fewer than two"):
        infer_step_s(np.array([2.0, 2.0]))


def test_time_rows_sorted_unsorted_and_nan():
    times, rows, step = _time_rows(np.array([0.0, 0.0, 0.1, 0.1, 0.3]))
    np.testing.assert_array_equal(times, [0.0, 0.1, 0.3])
    np.testing.assert_array_equal(rows, [0, 0, 1, 1, 2])
    assert step == pytest.approx(0.15)  # median of 0.1 and 0.2
    times, rows, _ = _time_rows(np.array([0.2, 0.0, 0.2, 0.1]))
    np.testing.assert_array_equal(times, [0.0, 0.1, 0.2])
    np.testing.assert_array_equal(rows, [2, 0, 2, 1])
    times, rows, step = _time_rows(np.array([0.0, np.nan, 0.5]))
    np.testing.assert_array_equal(times, [0.0, 0.5])
    np.testing.assert_array_equal(rows, [0, -1, 1])
    assert step == 0.5
    # and compute_moe infers its step past a sample without a time
    fcd = fcd_frame().astype({"time_s": float})
    fcd.loc[3, "time_s"] = np.nan
    assert compute_moe(fcd, VEHICLES).iloc[0]["step_s"] == pytest.approx(0.1)
    # not sorted although every time is >= the first one
    times, rows, _ = _time_rows(np.array([0.0, 0.2, 0.1]))
    np.testing.assert_array_equal(rows, [0, 2, 1])
    times, rows, step = _time_rows(np.array([0.0, 0.5]))
    assert step == 0.5
    times, rows, step = _time_rows(np.array([4.0]))
    np.testing.assert_array_equal(times, [4.0])
    np.testing.assert_array_equal(rows, [0])
    assert math.isnan(step)
    times, rows, step = _time_rows(np.array([4.0, 4.0]))
    np.testing.assert_array_equal(rows, [0, 0])
    assert math.isnan(step)


def test_along_road_column():
    one_lane = pd.DataFrame({"pos_m": [1.0], "lane": ["e_0"], "x_m": [2.0]})
    assert along_road_column(one_lane) == "pos_m"
    two_lanes = pd.DataFrame({"pos_m": [1.0, 2.0], "lane": ["e_0", "f_0"], "x_m": [2.0, 3.0]})
    assert along_road_column(two_lanes) == "x_m"
    assert along_road_column(one_lane.drop(columns="lane")) == "x_m"
    with pytest.raises(OutputReadError, match="neither"):
        along_road_column(two_lanes.drop(columns="x_m"))


def test_groups_by_hand():
    vehicles = [{"id": "a", "platoon": 0, "member": 0}, {"id": "b", "platoon": 0, "member": 1},
                {"id": "c", "platoon": 0, "member": 2}, {"id": "d", "platoon": 1, "member": 1}]
    g = _groups(vehicles)
    assert [(x.scope, x.platoon, x.members, x.vehicle0, x.last) for x in g] == [
        ("platoon", 0, ["b", "c"], "a", "c"), ("platoon", 1, ["d"], "c", "d"),
        ("system", None, ["b", "c", "d"], "a", "d")]
    # a member first in road order has no vehicle 0
    g = _groups([{"id": "b", "platoon": 0, "member": 1}, {"id": "c", "platoon": 0, "member": 2}])
    assert g[0].vehicle0 is None and g[1].vehicle0 is None
    assert _groups([{"id": "a", "platoon": 0, "member": 0}]) == []
    # a vehicle without a member number is no member
    g = _groups([{"id": "z", "platoon": 0}, {"id": "b", "platoon": 0, "member": 1}])
    assert g[0].members == ["b"] and g[0].vehicle0 == "z"


def test_gaps_come_from_the_lane_position_on_one_lane():
    # x_m all zero: gaps from x would be -5 m (overlap: TTC 0, never exposed); the lane
    # positions give the hand values of test_measures_moe (TET 0.5 s)
    fcd = fcd_frame().assign(x_m=0.0)
    row = compute_moe(fcd, VEHICLES).iloc[0]
    assert row["TET_s"] == pytest.approx(0.5) and row["min_ttc_s"] == pytest.approx(1.0)
    on_x = compute_moe(fcd, VEHICLES, position_column="x_m").iloc[0]
    assert on_x["TET_s"] == 0.0 and on_x["min_ttc_s"] == 0.0


def test_acceleration_from_the_speeds_when_the_fcd_has_none():
    fcd = fcd_frame().astype({"speed_mps": float})
    fcd.loc[fcd["vehicle"] == "p0.v2", "speed_mps"] = [9.0, 9.2, 9.0, 9.0, 9.3]
    row = compute_moe(fcd.drop(columns="accel_mps2"), VEHICLES, step_s=0.1).iloc[0]
    # p0.v2's accelerations (v[k] - v[k-1]) / 0.1 = 2, -2, 0, 3: jerk (|-2 - 2|) / 0.1 = 40
    assert row["Jmax_mps3"] == pytest.approx(40.0)
    assert row["step_s"] == 0.1


def test_moe_column_names():
    paper = MoeConventions(vtmicro_convention="paper", tit_form="minderhoud")
    assert [moe_column(n) for n in ("Q", "DR", "TET", "TIT", "Jmax", "Fuel", "NOx", "co2")] == [
        "Q_vehps", "DR", "TET_s", "TIT", "Jmax_mps3", "fuel_L", "NOx_g", "CO2_g"]
    assert [moe_column(n, paper) for n in ("TIT", "Fuel", "HC")] == ["TIT_s2", "fuel_paper", "HC_paper"]
    with pytest.raises(ParameterError, match="unknown measure 'speed'"):
        moe_column("speed")
    with pytest.raises(ParameterError, match="TTC"):
        MoeConventions(ttc_star_s=0.0)
    assert MoeConventions(ttc_star_s=0.5).ttc_star_s == 0.5  # a TTC* under 1 s is one
    with pytest.raises(ParameterError, match="TIT form"):
        MoeConventions(tit_form="x")


def test_the_step_two_time_steps_and_bad_steps():
    fcd = fcd_frame()
    two = fcd[fcd["time_s"] < 0.15]  # 0.0 and 0.1
    assert compute_moe(two, VEHICLES).iloc[0]["step_s"] == pytest.approx(0.1)
    with pytest.raises(ParameterError, match="fewer than two"):
        compute_moe(fcd[fcd["time_s"] == 0.0], VEHICLES)
    for bad in (0.0, -0.1, math.nan, math.inf):
        with pytest.raises(ParameterError, match="step_s"):
            compute_moe(fcd, VEHICLES, step_s=bad)


def test_a_sample_without_a_vehicle_id_counts_for_nobody():
    # read_fcd's categorical ids: a sample whose id is NaN (code -1) belongs to no column
    fcd = fcd_frame().astype({"speed_mps": float})
    stray = fcd.iloc[[0]].assign(vehicle=np.nan, speed_mps=99.0, pos_m=500.0, x_m=500.0)
    with_stray = pd.concat([stray, fcd], ignore_index=True)  # first: it would win a duplicate
    with_stray["vehicle"] = with_stray["vehicle"].astype("category")
    got = compute_moe(with_stray, VEHICLES).iloc[0]
    want = compute_moe(fcd.assign(vehicle=fcd["vehicle"].astype("category")), VEHICLES).iloc[0]
    for col in ("TET_s", "fuel_L", "distance_km", "Jmax_mps3", "DR", "min_ttc_s"):
        assert got[col] == pytest.approx(want[col], rel=1e-12), col
    assert want["distance_km"] == pytest.approx((12 + 9) * 5 * 0.1 / 1000)


def test_a_platoon_with_no_vehicle_ahead_and_one_that_stands_still():
    fcd = fcd_frame().astype({"speed_mps": float, "pos_m": float, "x_m": float})
    # p0.v0 listed as a member: nobody opens the outflow interval or is a = a_0 for DR
    members = [dict(v, member=k + 1) for k, v in enumerate(VEHICLES)]
    row = compute_moe(fcd, members, passing_times_s={"p0.v0": 1.0, "p0.v1": 2.0, "p0.v2": 3.0}).iloc[0]
    assert math.isnan(row["Q_vehps"]) and math.isnan(row["DR"]) and row["n_members"] == 3
    # members standing still: no distance, so no per-km figures (not inf)
    still = fcd.copy()
    still.loc[still["vehicle"] != "p0.v0", ["speed_mps", "accel_mps2"]] = 0.0
    row = compute_moe(still, VEHICLES).iloc[0]
    assert row["distance_km"] == 0.0 and math.isnan(row["fuel_L_per_km"]) and row["fuel_L"] > 0


def test_which_column_is_the_position_along_the_road():
    from sumo_platoon.measures.moe import ROUTE_POSITION, along_road_column

    def frame(**cols):
        return pd.DataFrame({k: np.asarray(v, dtype=object if k == "lane" else float)
                             for k, v in cols.items()})

    assert along_road_column(frame(odometer_m=[0, 1], pos_m=[0, 1], lane=["a", "b"])) == ROUTE_POSITION
    assert along_road_column(frame(pos_m=[0, 1], lane=["a_0", "a_0"], x_m=[5, 6])) == "pos_m"
    # two lanes: pos_m restarts on each; x along a straight road is used instead
    assert along_road_column(frame(pos_m=[0, 1], lane=["a_0", "b_0"], x_m=[5, 6])) == "x_m"
    assert along_road_column(frame(x_m=[5, 6])) == "x_m"  # no y at all
    assert along_road_column(frame(x_m=[5, 6], y_m=[np.nan, np.nan])) == "x_m"  # no finite y
    assert along_road_column(frame(x_m=[5, 6], y_m=[0.0, 1e-6])) == "x_m"  # straight: ptp 1e-6
    for bent in (1.005e-6, 2e-6):  # just past the 1e-6 m of a straight road
        with pytest.raises(OutputReadError, match="not straight along x"):
            along_road_column(frame(x_m=[5, 6], y_m=[0.0, bent]))
    with pytest.raises(OutputReadError, match="neither odometer_m"):
        along_road_column(frame(y_m=[0.0, 1.0]))
