"""Platoon episodes and corridor measures from formation events and FCD, by hand."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from sumo_platoon.measures.platoons import corridor_measures, episode_table, membership
from sumo_platoon.measures.vtmicro import rates


def _fcd(vehicles, times, speed=10.0, accel=0.0):
    rows = [(t, v, speed, accel, 10.0 * t) for v in vehicles for t in times]
    return pd.DataFrame(rows, columns=["time_s", "vehicle", "speed_mps", "accel_mps2", "x_m"])


EVENTS = pd.DataFrame(
    [(0.0, "A", 0, "leader", 1, "form"), (0.0, "B", 0, "follower", 2, "join"),
     (0.0, "C", 1, "leader", 1, "form"), (5.0, "B", 0, "follower", 2, "leave"),
     (9.0, "C", 1, "leader", 1, "exogenous")],
    columns=["time_s", "vehicle", "platoon", "role", "member", "event"])


def test_each_sample_carries_its_place_until_the_vehicle_leaves():
    m = membership(EVENTS, _fcd(["A", "B", "C", "H"], np.arange(10.0)))
    assert set(m["vehicle"]) == {"A", "B", "C"}  # H, a human, had no place
    assert sorted(m.loc[m["vehicle"] == "B", "time_s"]) == [0.0, 1.0, 2.0, 3.0, 4.0]
    size_a = m[m["vehicle"] == "A"].set_index("time_s")["size"]
    assert list(size_a) == [2] * 5 + [1] * 5
    assert m["step_km"].iloc[0] == pytest.approx(10.0 * 1.0 / 1000.0)


def test_corridor_measures_by_hand():
    m = membership(EVENTS, _fcd(["A", "B", "C"], np.arange(10.0)))
    c = corridor_measures(m, duration_s=9.0)
    # 10 + 5 + 10 samples of 10 m; A and B together for 5 samples each
    assert c["cav_km"] == pytest.approx(0.25)
    assert c["platooned_km"] == pytest.approx(0.10)
    assert c["platooned_share"] == pytest.approx(0.4)
    assert c["mean_platoon_size"] == pytest.approx((5 * 2 + 5 * 1 + 5 * 2 + 10 * 1) / 25)
    assert c["size_distribution"] == {1: pytest.approx(15 / 25), 2: pytest.approx(10 / 25)}
    assert c["episodes_per_hour"] == pytest.approx(3600 * 2 / 9.0)


def test_episodes_by_hand():
    fcd = _fcd(["A", "B", "C"], np.arange(10.0))
    fcd.loc[(fcd["vehicle"] == "A") & (fcd["time_s"] == 4.0), "accel_mps2"] = 2.0
    m = membership(EVENTS, fcd)
    ep = episode_table(EVENTS, m).set_index("platoon")
    assert list(ep.index) == [0, 1]
    assert ep.loc[0, "max_size"] == 2 and ep.loc[0, "mean_size"] == pytest.approx(1.5)
    assert ep.loc[0, "vehicles"] == 2 and ep.loc[0, "duration_s"] == pytest.approx(10.0)
    assert ep.loc[0, "member_km"] == pytest.approx(0.15)
    # A's acceleration jumps 0 -> 2 -> 0 m/s^2 in 1 s steps: |jerk| 2 m/s^3
    assert ep.loc[0, "max_jerk_mps3"] == pytest.approx(2.0)
    assert ep.loc[1, "max_jerk_mps3"] == pytest.approx(0.0)
    assert ep.loc[0, "joins"] == 1 and ep.loc[1, "joins"] == 0
    # C alone: 10 member-seconds at 36 km/h and a = 0, at the VT-Micro rate for that state
    rate = float(rates(np.array([10.0]), np.array([0.0]))["fuel"][0])
    assert 1e-4 < rate < 1e-3  # L/s: between idle (4.4e-4) and motorway rates
    assert ep.loc[1, "fuel_L"] == pytest.approx(10 * rate, rel=1e-12)
    assert ep.loc[0, "fuel_L"] > 15 * rate  # A's one accelerating second costs more
