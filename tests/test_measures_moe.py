"""compute_moe and moe_for_run on a hand-written three-vehicle run (five 0.1 s steps)."""

from __future__ import annotations

import json
import math

import numpy as np
import pandas as pd
import pytest

from sumo_platoon.errors import OutputReadError, ParameterError
from sumo_platoon.measures import vtmicro
from sumo_platoon.measures.moe import (
    MoeConventions,
    _groups,
    _time_rows,
    along_road_column,
    compute_moe,
    infer_step_s,
    moe_column,
)
from sumo_platoon.measures.run import moe_for_run

T = np.arange(5) * 0.1
VEHICLES = [
    {"id": "p0.v0", "platoon": 0, "member": 0, "role": "exogenous"},
    {"id": "p0.v1", "platoon": 0, "member": 1, "role": "ctg"},
    {"id": "p0.v2", "platoon": 0, "member": 2, "role": "cs"},
]
SERIES = {
    # position (front bumper, m), speed (m/s), acceleration (m/s^2) per step
    "p0.v0": ([100, 101, 102, 103, 104], [10] * 5, [0, 1, -1, 1, 0]),
    # gap to p0.v0: 2, 2.5, 3, 3.5, 4 m, closing at 2 m/s: TTC 1, 1.25, 1.5, 1.75, 2 s
    "p0.v1": ([93, 93.5, 94, 94.5, 95], [12] * 5, [0] * 5),
    # slower than p0.v1: TTC infinite
    "p0.v2": ([80, 81, 82, 83, 84], [9] * 5, [0, 0.5, -0.5, 0, 0]),
}


def fcd_frame() -> pd.DataFrame:
    rows = []
    for vid, (pos, speed, acc) in SERIES.items():
        for k, t in enumerate(T):
            rows.append({"time_s": t, "vehicle": vid, "pos_m": pos[k], "x_m": pos[k],
                         "speed_mps": speed[k], "accel_mps2": acc[k], "lane": "e_0"})
    return pd.DataFrame(rows)


def _exp_poly(species, regime, v_kmh, a_kmhps):
    e = vtmicro.coefficients()[(species, regime)]
    return np.exp(sum(e[i, j] * v_kmh**i * a_kmhps**j for i in range(4) for j in range(4)))


def test_hand_computed_platoon_row():
    table = compute_moe(fcd_frame(), VEHICLES,
                        passing_times_s={"p0.v0": 10.0, "p0.v1": 12.0, "p0.v2": 13.5})
    assert list(table["scope"]) == ["platoon", "system"]
    row = table.iloc[0]
    assert row["n_members"] == 2
    assert row["Q_vehps"] == pytest.approx(2 / 3.5)
    assert row["DR"] == pytest.approx(np.sqrt(0.5 / 3.0))
    assert row["TET_s"] == pytest.approx(0.5)
    assert row["TIT"] == pytest.approx(0.1 * (1 + 0.8 + 1 / 1.5 + 1 / 1.75 + 0.5 - 5 * 0.5))
    assert row["Jmax_mps3"] == pytest.approx(10.0)  # p0.v2: 0 -> 0.5 -> -0.5 in 0.1 s steps
    assert row["min_ttc_s"] == pytest.approx(1.0)
    fuel_v1 = 5 * _exp_poly("fuel", "L", 12 * 3.6, 0.0) * 0.1
    fuel_v2 = 0.1 * sum(
        _exp_poly("fuel", "L" if a >= 0 else "M", 9 * 3.6, a * 3.6) for a in SERIES["p0.v2"][2]
    )
    assert row["fuel_L"] == pytest.approx(fuel_v1 + fuel_v2, rel=1e-12)
    assert row["fuel_L_per_veh"] == pytest.approx((fuel_v1 + fuel_v2) / 2, rel=1e-12)
    distance_km = (12 + 9) * 5 * 0.1 / 1000
    assert row["distance_km"] == pytest.approx(distance_km)
    assert row["fuel_L_per_km"] == pytest.approx((fuel_v1 + fuel_v2) / distance_km)
    # one platoon: the system row is the same
    for col in ("Q_vehps", "DR", "fuel_L", "TET_s", "TIT", "Jmax_mps3"):
        assert table.iloc[1][col] == pytest.approx(row[col])


def test_conventions_change_columns():
    conv = MoeConventions(vtmicro_convention="paper", tit_form="minderhoud", ttc_star_s=1.5,
                          outflow_reading="paper")
    table = compute_moe(fcd_frame(), VEHICLES, conventions=conv,
                        passing_times_s={"p0.v0": 10.0, "p0.v1": 12.0, "p0.v2": 13.5})
    row = table.iloc[0]
    assert row["Q_vehps"] == pytest.approx(2 / 1.5)
    assert row["TIT_s2"] == pytest.approx(0.1 * ((1.5 - 1) + (1.5 - 1.25) + (1.5 - 1.5)))
    assert row["TET_s"] == pytest.approx(0.3)
    assert row["fuel_paper"] == pytest.approx(
        5 * _exp_poly("fuel", "L", 12, 0.0)
        + sum(_exp_poly("fuel", "L" if a >= 0 else "M", 9, a) for a in SERIES["p0.v2"][2])
    )
    assert "fuel_L" not in table.columns
    assert moe_column("Fuel", conv) == "fuel_paper" and moe_column("TIT", conv) == "TIT_s2"


def test_passing_from_fcd_and_no_vehicle_passed():
    # at 102.5 m only p0.v0 passes (at 0.25 s); the members never get there: Q undefined
    table = compute_moe(fcd_frame(), VEHICLES, detector_position_m=102.5)
    assert np.isnan(table.iloc[0]["Q_vehps"])
    # at 120 m nobody passes; at 50 m everybody is beyond from the start: no passing either
    for where in (120.0, 50.0):
        assert np.isnan(compute_moe(fcd_frame(), VEHICLES, detector_position_m=where).iloc[0]["Q_vehps"])
    assert np.isnan(compute_moe(fcd_frame(), VEHICLES).iloc[0]["Q_vehps"])  # no detector
    # all three pass 100.5 m: at 0.05, 0.10 and 0.15 s (1 m per 0.1 s step, 0.5 m apart)
    fcd = fcd_frame()
    for vid, start in (("p0.v0", 100.0), ("p0.v1", 99.5), ("p0.v2", 99.0)):
        sel = fcd["vehicle"] == vid
        fcd.loc[sel, "pos_m"] = start + np.arange(5.0)
    table = compute_moe(fcd, VEHICLES, detector_position_m=100.5)
    assert table.iloc[0]["Q_vehps"] == pytest.approx(2 / 0.10)


def test_chained_two_platoons():
    fcd = fcd_frame()
    extra = fcd[fcd["vehicle"] == "p0.v2"].copy()
    extra["vehicle"] = "p1.v1"
    extra["pos_m"] = extra["x_m"] = extra["pos_m"] - 20
    fcd = pd.concat([fcd, extra], ignore_index=True)
    vehicles = VEHICLES + [{"id": "p1.v1", "platoon": 1, "member": 1, "role": "ctg"}]
    table = compute_moe(fcd, vehicles, passing_times_s={"p0.v0": 0, "p0.v1": 1, "p0.v2": 2, "p1.v1": 4})
    assert list(table["scope"]) == ["platoon", "platoon", "system"]
    p1 = table.iloc[1]
    assert p1["platoon"] == 1 and p1["n_members"] == 1
    assert p1["Q_vehps"] == pytest.approx(1 / 2)  # vehicle 0 of platoon 1 is p0.v2
    assert p1["DR"] == pytest.approx(1.0)  # same acceleration as its vehicle 0
    system = table.iloc[2]
    assert system["n_members"] == 3 and system["Q_vehps"] == pytest.approx(3 / 4)
    assert pd.isna(system["platoon"])


def test_errors():
    with pytest.raises(ParameterError):
        compute_moe(fcd_frame(), [])
    with pytest.raises(OutputReadError, match="none of the run"):
        compute_moe(fcd_frame(), [{"id": "x", "platoon": 0, "member": 1}])
    with pytest.raises(ParameterError, match="reading"):
        compute_moe(fcd_frame(), VEHICLES, outflow_reading="nope")


def _write_run(run_dir):
    run_dir.mkdir()
    (run_dir / "manifest.json").write_text(json.dumps({
        "vehicles": VEHICLES, "detectors": {"positions_m": [50.0, 3000.0]}, "step_s": 0.1,
        "status": "ok"}))
    lines = ['<fcd-export>']
    for k, t in enumerate(T):
        lines.append(f'<timestep time="{t:.2f}">')
        for vid, (pos, speed, acc) in SERIES.items():
            lines.append(f'<vehicle id="{vid}" x="{pos[k]}" y="0" pos="{pos[k]}" lane="e_0" '
                         f'speed="{speed[k]}" acceleration="{acc[k]}"/>')
        lines.append('</timestep>')
    lines.append('</fcd-export>')
    (run_dir / "fcd.xml").write_text("\n".join(lines))
    events = "".join(
        f'<instantOut id="d" time="{t}" state="enter" vehID="{vid}" speed="10" length="5"/>'
        for vid, t in (("p0.v0", 10.0), ("p0.v1", 12.0), ("p0.v2", 13.5)))
    (run_dir / "instant_3000.xml").write_text(f"<instantE1>{events}</instantE1>")


def test_moe_for_run_writes_csv_and_json(tmp_path):
    run = tmp_path / "run"
    _write_run(run)
    table = moe_for_run(run)
    assert table.iloc[0]["Q_vehps"] == pytest.approx(2 / 3.5)  # from instant_3000.xml
    csv = pd.read_csv(run / "moe.csv")
    assert csv.iloc[0]["TET_s"] == pytest.approx(0.5)
    doc = json.loads((run / "moe.json").read_text())
    assert doc["conventions"]["outflow_reading"] == "exogenous"
    assert doc["columns"]["Fuel"] == "fuel_L"
    assert doc["rows"][0]["DR"] == pytest.approx(np.sqrt(0.5 / 3.0))
    assert doc["rows"][1]["platoon"] is None
    assert sorted(p.name for p in run.iterdir()) == [
        "fcd.xml", "instant_3000.xml", "manifest.json", "moe.csv", "moe.json"]
    moe_for_run(run, vtmicro_convention="paper")
    assert "fuel_paper" in pd.read_csv(run / "moe.csv").columns


def test_moe_for_run_needs_a_run_folder(tmp_path):
    with pytest.raises(OutputReadError, match="manifest.json"):
        moe_for_run(tmp_path)
    (tmp_path / "manifest.json").write_text(json.dumps({"vehicles": VEHICLES}))
    with pytest.raises(OutputReadError, match="no FCD"):
        moe_for_run(tmp_path)


def test_one_member_and_no_member():
    two = VEHICLES[:2]
    fcd = fcd_frame()
    table = compute_moe(fcd, two, passing_times_s={"p0.v0": 10.0, "p0.v1": 11.25})
    row = table.iloc[0]
    assert row["n_members"] == 1 and row["Q_vehps"] == pytest.approx(1 / 1.25)
    assert row["DR"] == 0.0  # p0.v1 never accelerates while p0.v0 does
    assert row["TET_s"] == pytest.approx(0.5) and row["Jmax_mps3"] == 0.0
    with pytest.raises(ParameterError, match="no platoon member"):
        compute_moe(fcd, VEHICLES[:1])


# The helpers of measures/moe.py by hand: the step inferred from the times, the position
# column, the row of each sample, the groups, and a run whose lane positions differ from x.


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


# compute_moe under the paper's conventions, by hand: the "lag" jerk reading (Eq. 3's
# (u - a) / phi, measured as the difference reading times dt / (phi (1 - alpha))), J_max over
# member 1 alone ("leader"), and route positions from the odometer alone when the FCD has a
# lane but no lane position (or the reverse).


# the hand-written run of test_measures_moe: J_max by differences is p0.v2's
# |(-0.5) - 0.5| / 0.1 = 10 m/s^3; p0.v1 never changes its acceleration (0 m/s^3)
JMAX_DIFFERENCE = 10.0
LAGS = {"p0.v0": 0.5, "p0.v1": 0.5, "p0.v2": 0.5}


def test_lag_reading_scales_the_difference_jerk_by_the_zoh_factor():
    # ZOH: alpha = exp(-dt/phi) = exp(-0.2); dt / (phi (1 - alpha)) = 0.2 / (1 - e^-0.2)
    zoh = 0.2 / (1.0 - math.exp(-0.2))
    assert zoh == pytest.approx(1.1033311, rel=1e-7)
    table = compute_moe(fcd_frame(), VEHICLES, jerk_reading="lag", actuation_lag_s=LAGS,
                        lag_method="zoh")
    assert table.iloc[0]["Jmax_mps3"] == pytest.approx(JMAX_DIFFERENCE * zoh, rel=1e-12)
    assert table.iloc[0]["Jmax_mps3"] == pytest.approx(11.033311, rel=1e-7)
    # Euler: alpha = 1 - dt/phi = 0.8, dt / (phi * 0.2) = 1: the difference reading itself
    euler = compute_moe(fcd_frame(), VEHICLES, jerk_reading="lag", actuation_lag_s=LAGS,
                        lag_method="euler")
    assert euler.iloc[0]["Jmax_mps3"] == pytest.approx(JMAX_DIFFERENCE, rel=1e-12)
    plain = compute_moe(fcd_frame(), VEHICLES)
    assert plain.iloc[0]["Jmax_mps3"] == pytest.approx(JMAX_DIFFERENCE, rel=1e-12)


def test_lag_reading_of_a_vehicle_without_a_lag_is_unknown():
    # only p0.v1 has a lag: p0.v2's jerk is then unknown (NaN, left out of the maximum),
    # and J_max is p0.v1's 0 m/s^3, not p0.v2's 11.03
    table = compute_moe(fcd_frame(), VEHICLES, jerk_reading="lag",
                        actuation_lag_s={"p0.v1": 0.5}, lag_method="zoh")
    assert table.iloc[0]["Jmax_mps3"] == 0.0
    # no member with a lag: no J_max at all
    none = compute_moe(fcd_frame(), VEHICLES, jerk_reading="lag",
                       actuation_lag_s={"p0.v0": 0.5}, lag_method="zoh")
    assert math.isnan(none.iloc[0]["Jmax_mps3"])


@pytest.mark.parametrize("lags, method", [(LAGS, None), (None, "zoh"), (None, None)])
def test_lag_reading_needs_both_the_lags_and_the_method(lags, method):
    with pytest.raises(ParameterError, match="jerk_reading 'lag' needs each vehicle's "
                                             "actuation_lag_s and the run's lag_method"):
        compute_moe(fcd_frame(), VEHICLES, jerk_reading="lag", actuation_lag_s=lags,
                    lag_method=method)
    # the difference reading needs neither
    assert compute_moe(fcd_frame(), VEHICLES, actuation_lag_s=lags, lag_method=method
                       ).iloc[0]["Jmax_mps3"] == pytest.approx(JMAX_DIFFERENCE)


def test_leader_scope_takes_member_1_of_each_platoon():
    # member 1 (p0.v1) has J_max 0, member 2 (p0.v2) 10: "leader" reads 0, "members" 10
    leader = compute_moe(fcd_frame(), VEHICLES, jmax_scope="leader")
    assert list(leader["Jmax_mps3"]) == [0.0, 0.0]  # the platoon and the system row
    members = compute_moe(fcd_frame(), VEHICLES, jmax_scope="members")
    assert list(members["Jmax_mps3"]) == pytest.approx([JMAX_DIFFERENCE, JMAX_DIFFERENCE])
    # p0.v2 made member 1 of a second platoon (behind p0.v1, its vehicle 0): the leader
    # scope reads its 10 in its own row and in the system row, p0.v1's 0 in platoon 0's
    two = [VEHICLES[0], VEHICLES[1], {"id": "p0.v2", "platoon": 1, "member": 1}]
    rows = compute_moe(fcd_frame(), two, jmax_scope="leader")
    assert list(rows["scope"]) == ["platoon", "platoon", "system"]
    assert list(rows["Jmax_mps3"]) == pytest.approx([0.0, JMAX_DIFFERENCE, JMAX_DIFFERENCE])


def _odometer_frame(drop: str):
    fcd = fcd_frame()
    first = fcd.groupby("vehicle")["pos_m"].transform("first")
    fcd["odometer_m"] = fcd["pos_m"] - first
    # x_m zero everywhere: a gap from x would be -5 m (TTC 0)
    return fcd.assign(x_m=0.0).drop(columns=drop)


@pytest.mark.parametrize("drop", ["pos_m", "lane"])
def test_route_positions_from_the_odometer_without_lane_data(drop):
    # the manifest's starts plus the odometer give back the hand-written positions, whose
    # gaps (2 ... 4 m closing at 2 m/s) make TTC 1, 1.25, ... 2 s: TET below 1.5 s is 0.5 s
    vehicles = [dict(v, start_position_m=float(SERIES[v["id"]][0][0])) for v in VEHICLES]
    row = compute_moe(_odometer_frame(drop), vehicles).iloc[0]
    assert row["min_ttc_s"] == pytest.approx(1.0)
    assert row["TET_s"] == pytest.approx(0.5)
    # without starts every start is 0: p0.v1 then is 0 - 5 - 0 = -5 m "behind" p0.v0's
    # rear bumper, overlapping: TTC 0 at every step, never inside (0, TTC*) exposed
    row = compute_moe(_odometer_frame(drop), VEHICLES).iloc[0]
    assert row["min_ttc_s"] == 0.0
    assert row["TET_s"] == 0.0


def test_a_vehicle_first_seen_on_another_lane_is_placed_where_it_shares_one():
    # no starts: p0.v1 is first seen on lane z_0 (lane position 50 m there, another origin)
    # and then on e_0 with p0.v0, where it is placed: start = (100 + 1) - (101 - 93.5) -
    # 0.5 = 93 m, the hand-written positions again (TTC 1 ... 2 s, TET 0.5 s). e_0 is lane
    # code 0 (categories sorted): a lane code 0 read as "no lane" would place p0.v1 by its
    # first sample, 50 - 0 = 50 m, 45 m behind p0.v0's rear bumper (TTC 0)
    fcd = fcd_frame()
    first = fcd.groupby("vehicle")["pos_m"].transform("first")
    fcd["odometer_m"] = fcd["pos_m"] - first
    fcd = fcd.assign(x_m=0.0).astype({"pos_m": float})
    at0 = (fcd["vehicle"] == "p0.v1") & (fcd["time_s"] == 0.0)
    fcd.loc[at0, ["lane", "pos_m"]] = ["z_0", 50.0]
    row = compute_moe(fcd, VEHICLES).iloc[0]
    assert row["min_ttc_s"] == pytest.approx(1.0)
    assert row["TET_s"] == pytest.approx(0.5)
