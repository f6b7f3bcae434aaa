"""Stops in a user's route file, in real SUMO (tests/data/stops, written by hand).

A CAV's own <stop>: the engine brakes it for the stop at a constant 1.5 m/s^2 while its
followers' laws follow it down; standing inside the stop, SUMO registers the stop and holds
it for its duration; then the engine takes it back. Without this, under speed mode 32, it
drove past its stop to the end of the edge and its followers ran into it. A human bus with a
stop ahead of two CAVs: SUMO stops the bus, the CAVs behind it brake and nobody collides.
"""

from __future__ import annotations

import json
from pathlib import Path

import pandas as pd
import pytest
from conftest import run_engine

CFG = Path(__file__).resolve().parent / "data" / "stops" / "stops.sumocfg"


@pytest.fixture(scope="module")
def stops(tmp_path_factory):
    run = run_engine(CFG, tmp_path_factory.mktemp("stops") / "run")
    assert run.manifest["status"] == "ok"
    fcd = pd.read_parquet(run.run_dir / "fcd.parquet")
    events = pd.read_csv(run.run_dir / "platoons.csv")
    return run, fcd, events


def _track(fcd, vid):
    return fcd[fcd["vehicle_id"] == vid].set_index("timestep_time")


def test_a_cav_makes_its_own_stop_where_and_as_long_as_the_file_says(stops):
    run, fcd, events = stops
    assert run.manifest["n_collisions"] == 0
    c1 = _track(fcd, "c1")
    standing = c1[c1["vehicle_speed"] < 0.01]
    # SUMO's stop window is [endPos - 0.2, endPos] = [599.8, 600] on hw_b_0; 10 s there
    assert set(standing["vehicle_lane"]) == {"hw_b_0"}
    assert standing["vehicle_pos"].between(599.8 - 1e-6, 600.0 + 1e-6).all()
    assert len(standing) * 0.1 == pytest.approx(10.0, abs=0.25)
    # braked for it by the engine at about 1.5 m/s^2 (the lag adds a little), never harder
    approach = c1.loc[40.0:standing.index.min()]
    assert approach["vehicle_acceleration"].min() == pytest.approx(-1.5, abs=0.1)
    leave = events[(events["vehicle"] == "c1") & (events["event"] == "leave")].iloc[0]
    assert leave["detail"] == "stop at hw_b 600 m: SUMO holds it there"
    assert leave["time_s"] == pytest.approx(standing.index.min(), abs=0.15)
    # taken back when the stop ends, and driven on to the end of the road
    back = events[(events["vehicle"] == "c1") & (events["event"] == "form")]["time_s"]
    assert back.max() == pytest.approx(standing.index.max() + 0.1, abs=0.15)
    assert c1["vehicle_speed"].iloc[-10:].min() > 15.0 or c1.index.max() < 199.0


def test_the_platoon_behind_the_stopping_cav_brakes_with_it_and_nobody_hits_it(stops):
    _, fcd, _ = stops
    c1 = _track(fcd, "c1")
    t_stop = c1[c1["vehicle_speed"] < 0.01].index.min()
    for vid in ("c2", "c3"):
        follower = _track(fcd, vid)
        during = follower.loc[60.0:t_stop]
        assert during["vehicle_speed"].min() < 1.0  # followed it down to a crawl
        assert during["vehicle_acceleration"].min() > -2.2  # at service braking, not hard
        # the stop is c1's: a follower never stands longer than a moment
        assert (follower["vehicle_speed"] < 0.01).sum() * 0.1 < 1.0


def test_cavs_behind_a_human_bus_at_its_stop(stops):
    run, fcd, _ = stops
    bus = _track(fcd, "bus")
    standing = bus[bus["vehicle_speed"] < 0.01]
    assert len(standing) * 0.1 == pytest.approx(10.0, abs=0.25)  # SUMO's own stop
    assert standing["vehicle_pos"].between(799.8 - 1e-6, 800.0 + 1e-6).all()
    for vid in ("d1", "d2"):
        assert _track(fcd, vid)["vehicle_speed"].min() < 10.0  # they slowed for it
    manifest = json.loads((run.run_dir / "manifest.json").read_text())
    assert manifest["n_collisions"] == 0
