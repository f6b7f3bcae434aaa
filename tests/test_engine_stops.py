"""Stops in a user's route file, in real SUMO (tests/data/stops, written by hand).

A CAV's own <stop>: the engine brakes it for the stop at a constant 1.5 m/s^2 while its
followers' laws follow it down; standing inside the stop, SUMO registers the stop and holds
it for its duration; then the engine takes it back. Without this, under speed mode 32, it
drove past its stop to the end of the edge and its followers ran into it. A human bus with a
stop ahead of two CAVs: SUMO stops the bus, the CAVs behind it brake and nobody collides.
Two CAV buses at one bus stop (tests/data/busstop_queue): the second arrives while the first
stands there and makes its stop at once behind it (SUMO's last free place), as SUMO's own
CACC buses do on the same files; it used to creep up to the first under its CTG law and make
its stop only once the first had left, 21 s late.
"""

from __future__ import annotations

import json
import subprocess
from pathlib import Path

import pandas as pd
import pytest
from conftest import run_engine

CFG = Path(__file__).resolve().parent / "data" / "stops" / "stops.sumocfg"
QUEUE = Path(__file__).resolve().parent / "data" / "busstop_queue"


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


def _standing(track) -> list[tuple[float, float, float]]:
    """(first, last time, position) of each spell standing (speed < 0.01 m/s)."""
    still = track[track["vehicle_speed"] < 0.01]
    spells: list[list[float]] = []
    for t, pos in zip(still.index, still["vehicle_pos"], strict=True):
        if not spells or t - spells[-1][1] > 0.15:
            spells.append([t, t, pos])
        spells[-1][1] = t
    return [tuple(spell) for spell in spells]


@pytest.fixture(scope="module")
def bus_queue(tmp_path_factory):
    """The two-bus stop with the plugin, and with plain SUMO, the buses on its CACC model
    (the safety bench's baseline, tools/safety_bench.py)."""
    import sumolib
    from test_safety_set import bench

    out = tmp_path_factory.mktemp("bus_queue")
    run = run_engine(QUEUE / "busstop_queue.sumocfg", out / "run")
    assert run.manifest["status"] == "ok"
    routes = out / "cacc.rou.xml"
    assert bench.write_cacc_copy(QUEUE / "busstop_queue.rou.xml", routes, {"bus"}) == 1
    subprocess.run([sumolib.checkBinary("sumo"), "-c", str(QUEUE / "busstop_queue.sumocfg"),
                    "--route-files", str(routes), *bench.BASELINE_OPTIONS,
                    "--fcd-output", str(out / "cacc-fcd.parquet")], check=True,
                   capture_output=True)
    cacc = pd.read_parquet(out / "cacc-fcd.parquet")
    fcd = pd.read_parquet(run.run_dir / "fcd.parquet")
    engine_log = pd.read_csv(run.run_dir / "engine_log.csv")
    events = pd.read_csv(run.run_dir / "platoons.csv")
    return run, fcd, engine_log, events, cacc


def test_a_second_bus_stops_behind_the_first_while_it_stands(bus_queue):
    run, fcd, _, events, _ = bus_queue
    assert run.manifest["n_collisions"] == 0
    (b1_from, b1_to, b1_pos), = _standing(_track(fcd, "b1"))
    (b2_from, b2_to, b2_pos), = _standing(_track(fcd, "b2"))
    # the first at the stop's end (no one ahead), as before: SUMO's window [599.8, 600]
    assert 599.8 - 1e-6 <= b1_pos <= 600.0 + 1e-6
    assert b1_to - b1_from == pytest.approx(30.0, abs=0.25)
    # the second at the last free place, 600 - 12 m (the first) - 3 m (its minGap) = 585,
    # from while the first still stands, for its own 10 s
    assert 584.5 <= b2_pos <= 585.0
    assert b1_from < b2_from < b1_to - 15.0
    assert b2_to - b2_from == pytest.approx(10.0, abs=0.25)
    leave = events[(events["vehicle"] == "b2") & (events["event"] == "leave")].iloc[0]
    assert leave["detail"] == "stop at hw_a 600 m: SUMO holds it there"
    assert leave["time_s"] == pytest.approx(b2_from, abs=0.15)


def test_the_second_bus_brakes_gently_is_driven_and_stops_when_sumos_cacc_bus_does(bus_queue):
    _, fcd, engine_log, _, cacc = bus_queue
    b2 = _track(fcd, "b2")
    (b2_from, _, _), = _standing(b2)
    approach = b2.loc[:b2_from]
    # within the service braking of the stop rule and well inside the vType's decel (4)
    assert approach["vehicle_acceleration"].min() > -2.2
    # the engine drove it at every moving step up to its stop (no hand-over while moving)
    moving = approach[approach["vehicle_speed"] > 0.1].index
    driven = set(engine_log.loc[engine_log["vehicle"] == "b2", "time_s"].round(1))
    assert set(moving.round(1)) <= driven
    # SUMO's own CACC bus on the same files stands there at 48.7 s (the plugin: 49.7 s;
    # before, creeping behind the first: 70.0 s)
    (cacc_from, _, cacc_pos), = _standing(_track(cacc, "b2"))
    assert cacc_pos == pytest.approx(b2.loc[b2_from, "vehicle_pos"], abs=0.5)
    assert abs(b2_from - cacc_from) <= 1.5
