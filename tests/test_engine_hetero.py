"""A heterogeneous corridor in real SUMO (tests/data/hetero): cars (5 m, phi 0.5 s, decel
4.5) and trucks (12 m, phi 0.8 s, decel 4.0) as CAVs behind a steady human at 20 m/s.

Each vehicle's own length sets the gap behind it, each its own lag sets its response, and
a truck, which brakes less, does not close to a platoon gap behind a car.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest
from conftest import run_engine

from sumo_platoon.core.vehicle import lag_factor

CFG = __import__("pathlib").Path(__file__).resolve().parent / "data" / "hetero" / "hetero.sumocfg"
V, D, G, H = 20.0, 5.0, 0.1, 1.4  # speed, standstill gap, compensation delay, h_leader


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    r = run_engine(CFG, tmp_path_factory.mktemp("hetero") / "run")
    assert r.manifest["status"] == "ok" and r.manifest["n_collisions"] == 0
    fcd = pd.read_parquet(r.run_dir / "fcd.parquet")
    fcd["road_m"] = fcd["vehicle_pos"] + np.where(fcd["vehicle_lane"].str.startswith("hw_b"),
                                                  1500.0, 0.0)
    return r, fcd


def test_each_gap_is_set_by_the_length_ahead_and_the_braking_rule(run):
    r, fcd = run
    last = fcd[fcd["timestep_time"] == fcd["timestep_time"].max()].set_index("vehicle_id")
    pos = last["road_m"]
    ctg = lambda length_ahead: length_ahead + D + V * (H + G)  # noqa: E731
    assert pos["slow"] - pos["c1"] == pytest.approx(ctg(4.5), abs=0.01)  # 39.5 m
    assert pos["c1"] - pos["t2"] == pytest.approx(ctg(5.0), abs=0.01)  # truck heads: 40 m
    assert pos["t2"] - pos["c3"] == pytest.approx(12.0 + D + V * G, abs=0.01)  # CS: 19 m
    assert pos["c3"] - pos["t4"] == pytest.approx(ctg(5.0), abs=0.01)
    events = pd.read_csv(r.run_dir / "platoons.csv")
    joins = events[events["event"] == "join"]
    assert list(joins["vehicle"]) == ["c3"] and list(joins["member"]) == [2]


def test_each_vehicle_responds_with_its_own_actuation_lag(run):
    r, fcd = run
    log = pd.read_csv(r.run_dir / "engine_log.csv")
    dt = 0.1
    worst = {}
    for vid, phi in (("c1", 0.5), ("t2", 0.8), ("c3", 0.5)):
        alpha = float(lag_factor(phi, dt))
        assert alpha == pytest.approx(math.exp(-dt / phi))
        f = fcd[fcd["vehicle_id"] == vid].set_index("timestep_time")["vehicle_speed"]
        u = log[log["vehicle"] == vid].set_index("time_s")["command_mps2"]
        a = f.diff() / dt
        t = [x for x in u.index[2:-2] if x + dt in a.index]
        nxt = a.reindex([round(x + dt, 6) for x in t], method="nearest", tolerance=1e-6)
        predicted = alpha * a.reindex(t, method="nearest", tolerance=1e-6).to_numpy() \
            + (1 - alpha) * u.loc[t].to_numpy()
        worst[vid] = float(np.nanmax(np.abs(nxt.to_numpy() - predicted)))
        # the other vehicle's lag would not fit: the test tells the lags apart
        other = float(lag_factor(1.3 - phi, dt))
        wrong = other * a.reindex(t, method="nearest", tolerance=1e-6).to_numpy() \
            + (1 - other) * u.loc[t].to_numpy()
        assert np.nanmax(np.abs(nxt.to_numpy() - wrong)) > 100 * max(worst[vid], 1e-9), vid
    assert max(worst.values()) < 1e-6, worst


def test_the_truck_led_platoon_is_checked_once_per_parameter_set(run):
    r, _ = run
    events = pd.read_csv(r.run_dir / "platoons.csv")
    unstable = events[events["event"] == "unstable"]
    assert set(unstable["vehicle"]) == {"t2"} and (unstable["member"] == 2).all()
    lags = {d.split(":")[0] for d in unstable["detail"]}
    assert lags <= {"members with phi = 0.5 s", "members with phi = 0.8 s"} and lags
    assert unstable["detail"].str.contains("margin -").all()
