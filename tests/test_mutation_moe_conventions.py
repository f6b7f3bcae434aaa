"""compute_moe under the paper's conventions, by hand: the "lag" jerk reading (Eq. 3's
(u - a) / phi, measured as the difference reading times dt / (phi (1 - alpha))), J_max over
member 1 alone ("leader"), and route positions from the odometer alone when the FCD has a
lane but no lane position (or the reverse). Written to kill the mutants of measures/moe.py
that the whole-table tests let through (docs/testing.md)."""

from __future__ import annotations

import math

import pytest

from sumo_platoon.errors import ParameterError
from sumo_platoon.measures.moe import compute_moe
from tests.test_measures_moe import SERIES, VEHICLES, fcd_frame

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
