"""The V2V link model in real SUMO: the hybrid platoon of Scenario 2 (scenarios/
scenario2-hybrid.toml, shortened) with perfect links, a scripted outage of vehicle 1's
messages, and 20 % bursty loss. Gaps are read from SUMO's FCD (lane position + the lane's
corridor offset from the network file), collisions from SUMO's own collision check."""

from __future__ import annotations

import pandas as pd
import pytest
from conftest import NETWORKS, SCENARIOS, corridor_offsets_m, run_engine

SCENARIO = SCENARIOS / "scenario2-hybrid.toml"
LENGTH_M = 5.0  # hybrid-5.2's vehicles
FOLLOWERS = [f"p0.v{i}" for i in (2, 3, 4, 5)]


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    base = tmp_path_factory.mktemp("comm")
    specs = {
        "lossless": (["duration_s=60"], ()),
        "perfect": (["duration_s=60", "comm.loss_model=none", "comm.seed=5"], ()),
        "outage": (["duration_s=60", "comm.loss_model=none"], ("--comm-outage", "p0.v1:20:40")),
        "bursts": (["duration_s=120", "comm.loss_model=gilbert_elliott",
                    "comm.loss_probability=0.2", "comm.mean_burst_length=5", "comm.seed=3"], ()),
    }
    return {name: run_engine(SCENARIO, base / name, overrides, ("--no-moe", *args))
            for name, (overrides, args) in specs.items()}


def _positions(run) -> pd.DataFrame:
    fcd = pd.read_parquet(run.run_dir / "fcd.parquet")
    offsets = corridor_offsets_m(NETWORKS / "corridor.net.xml")
    fcd["x_m"] = fcd["vehicle_lane"].map(offsets) + fcd["vehicle_pos"]
    return fcd.pivot(index="timestep_time", columns="vehicle_id", values="x_m")


def _bumper_gaps(run) -> pd.DataFrame:
    x = _positions(run)
    return pd.DataFrame({f"p0.v{i}": x[f"p0.v{i - 1}"] - x[f"p0.v{i}"] - LENGTH_M
                         for i in range(1, 6)})


def _events(run) -> pd.DataFrame:
    events = pd.read_csv(run.run_dir / "platoons.csv", keep_default_na=False)
    return events[events.event.isin(["degraded", "recovered"])]


def test_perfect_links_give_the_lossless_run_exactly(runs):
    a = pd.read_parquet(runs["lossless"].run_dir / "fcd.parquet")
    b = pd.read_parquet(runs["perfect"].run_dir / "fcd.parquet")
    for column in ("vehicle_pos", "vehicle_speed", "vehicle_x", "vehicle_acceleration"):
        assert a[column].equals(b[column]), column
    assert (runs["lossless"].run_dir / "engine_log.csv").read_bytes() == \
        (runs["perfect"].run_dir / "engine_log.csv").read_bytes()
    assert "comm" not in runs["lossless"].manifest
    assert runs["perfect"].manifest["comm"]["degraded_vehicle_steps"] == 0
    assert _events(runs["perfect"]).empty


def test_silent_vehicle_1_degrades_its_followers_who_open_the_gap_and_recover(runs):
    run = runs["outage"]
    assert run.manifest["n_collisions"] == 0
    events = _events(run)
    degraded = events[events.event == "degraded"]
    recovered = events[events.event == "recovered"]
    # the last message of vehicle 1 left at 19.9 s: 0.6 s old at 20.5 s, past the 0.5 s
    # timeout: every follower (all hear vehicle 1, their CS leader) within timeout + 1 step
    assert sorted(degraded.vehicle) == FOLLOWERS
    assert degraded.time_s.max() <= 20.0 + 0.5 + 0.1 + 1e-9
    assert "p0.v1" not in set(events.vehicle)  # its own messages from vehicle 0 keep coming
    assert all("from p0.v1 extra age 0.6 s" in d for d in degraded.detail)
    # messages again from 40.0 s; 3 s (30 steps) of fresh ones release them
    assert sorted(recovered.vehicle) == FOLLOWERS
    assert recovered.time_s.min() >= 40.0 + 3.0 - 0.1 - 1e-9
    assert recovered.time_s.max() <= 40.0 + 3.0 + 0.1 + 1e-9
    gaps, nominal = _bumper_gaps(run), _bumper_gaps(runs["lossless"])
    # the gap opened while degraded (30 s, before the braking) beyond the nominal run's,
    # and never closed below a few metres
    assert (gaps.loc[30.0, FOLLOWERS] > nominal.loc[30.0, FOLLOWERS] + 3.0).all()
    assert gaps[FOLLOWERS].min().min() > 4.0
    share = run.manifest["comm"]["degraded_vehicle_steps"] / run.manifest["comm"][
        "controlled_vehicle_steps"]
    assert share == pytest.approx(4 * 224 / (5 * 601), abs=0.01)  # 4 vehicles, 20.5-42.9 s


def test_bursty_loss_degrades_and_recovers_without_collision(runs):
    run = runs["bursts"]
    assert run.manifest["n_collisions"] == 0
    events = _events(run)
    assert (events.event == "degraded").sum() >= 5 and (events.event == "recovered").sum() >= 3
    # bursts of 5 messages against a 5-step timeout: most of the time someone is degraded
    # (the reference loop's sweep: 0.85 of the vehicle-time at 10 % bursts of 5)
    assert 0.3 < run.manifest["comm"]["share_degraded"] < 0.99
    assert _bumper_gaps(run)[FOLLOWERS].min().min() > 4.0


def test_links_follow_platoons_formed_on_real_demand(tmp_path):
    # the flow corridor (scenarios/flow_corridor): CAVs depart, join, split and arrive; with
    # 10 % bursty loss every mode change is logged in order and nothing collides
    from conftest import REPO

    run = run_engine(REPO / "scenarios" / "flow_corridor" / "flow.sumocfg", tmp_path / "run",
                     ["duration_s=150", "comm.loss_model=gilbert_elliott",
                      "comm.loss_probability=0.1", "comm.mean_burst_length=5"])
    assert run.manifest["status"] == "ok" and run.manifest["n_collisions"] == 0
    events = pd.read_csv(run.run_dir / "platoons.csv", keep_default_na=False)
    assert (events.event == "degraded").sum() > 20 and (events.event == "recovered").sum() > 20
    for vehicle, own in events.groupby("vehicle"):
        degraded = False  # degraded and recovered alternate, a leave ends the episode
        for event in own.event:
            if event in ("degraded", "recovered"):
                assert degraded == (event == "recovered"), (vehicle, list(own.event))
                degraded = event == "degraded"
            elif event == "leave":
                degraded = False
    assert 0.1 < run.manifest["comm"]["share_degraded"] < 0.95
