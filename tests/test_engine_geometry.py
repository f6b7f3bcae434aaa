"""Platoons on a ring and through a junction, in real SUMO (networks built here by
netconvert from the plain-XML sources in tests/data/ring and tests/data/junction).

Ring: eight CAVs 30 m apart on a 600 m single-lane ring form one platoon whose head has its
own tail ahead; the head holds the lane's speed and the followers close up, across the
ring's four junction corners, to the CS equilibrium L + d + v g = 5 + 5 + 13.89 (0.1) m.

Junction: a platoon of four CAVs turns left from a minor road at a priority junction while
humans cross on the main road; with speed_mode = 25 SUMO keeps its right of way for the
controlled CAVs (the default on every user network), a human that merges in splits the platoon, every CAV arrives, nobody
collides.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from conftest import built_network, run_engine

V_LIMIT = 13.89
CS_GAP_M = 5 + 5 + V_LIMIT * 0.1


def _built(tmp_path: Path, name: str, *netconvert_args: str) -> Path:
    return built_network(tmp_path, name, *netconvert_args) / f"{name}.sumocfg"


@pytest.fixture(scope="module")
def ring(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("ring")
    # the square ring stands for a round one: its corners keep the edges' speed (netconvert
    # would limit a 90-degree corner to 3.9 m/s, and SUMO's safe speed, which controlled CAVs
    # keep, would then slow every vehicle there)
    # the followers start 75 m apart behind a head at the limit: they close up only with
    # a catch-up allowance above their own limit, which the scenario asks for here
    run = run_engine(_built(tmp, "ring", "--junctions.limit-turn-speed", "-1"), tmp / "run",
                     overrides=["catch_up_speed_factor=1.1"])
    assert run.manifest["status"] == "ok"
    return run


@pytest.fixture(scope="module")
def junction(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("junction")
    # no speed_mode given: 25, SUMO's safe speed and right of way kept
    run = run_engine(_built(tmp, "junction"), tmp / "run")
    assert run.manifest["status"] == "ok"
    return run


def test_a_ring_of_cavs_is_one_platoon_that_closes_up_to_the_cs_gap(ring):
    events = pd.read_csv(ring.run_dir / "platoons.csv")
    start = events[events["time_s"] == 0]
    assert sorted(zip(start["vehicle"], start["member"], strict=True)) == [
        (f"c{i}", i + 1) for i in range(8)]
    assert not events["event"].isin(["split", "cut-in", "leave", "dissolve"]).any()
    assert ring.manifest["n_collisions"] == 0
    # SUMO's safe speed kept (25) although nothing yields on the ring
    assert ring.manifest["formation"]["speed_mode"] == 25
    fcd = pd.read_parquet(ring.run_dir / "fcd.parquet")
    # the last step at which no CAV is on a corner's internal lane
    on_edges = fcd.groupby("timestep_time")["vehicle_lane"].apply(
        lambda lanes: not lanes.str.startswith(":").any())
    t = on_edges[on_edges].index.max()
    assert t > 440.0
    last = fcd[fcd["timestep_time"] == t].set_index("vehicle_id")
    offset = {"r0_0": 0.0, "r1_0": 150.0, "r2_0": 300.0, "r3_0": 450.0}
    around = {v: offset[r.vehicle_lane] + r.vehicle_pos for v, r in last.iterrows()}
    gaps = [(around[f"c{i - 1}"] - around[f"c{i}"]) % 600.0 for i in range(1, 8)]
    assert gaps == pytest.approx([CS_GAP_M] * 7, abs=0.02)
    assert last["vehicle_speed"].to_numpy() == pytest.approx([V_LIMIT] * 8, abs=0.01)
    # the head's vehicle ahead is its own tail, 600 - 7 x 11.39 m away: it is not chased
    assert (around["c7"] - around["c0"]) % 600.0 == pytest.approx(600 - 7 * CS_GAP_M, abs=0.2)


def test_a_platoon_turning_at_a_priority_junction_yields_and_arrives(junction):
    fcd = pd.read_parquet(junction.run_dir / "fcd.parquet")
    events = pd.read_csv(junction.run_dir / "platoons.csv")
    assert junction.manifest["n_collisions"] == 0
    speed = fcd.groupby("vehicle_id")["vehicle_speed"].min()
    priority = [v for v in speed.index if not v.startswith("c")]
    assert len(priority) >= 5 and (speed[priority] >= V_LIMIT - 0.01).all()  # never impeded
    assert speed["c1"] < 5.0  # the head yielded to h0 on the main road
    assert sorted(events.loc[events["event"] == "leave", "vehicle"]) == ["c1", "c2", "c3", "c4"]
    # a human merging in after the turn splits the platoon once: the CAV it cut in ahead
    # of leads a new platoon, and every CAV behind that one joins it, in order
    cut = events[events["event"] == "cut-in"]
    assert len(cut) == 1 and cut["vehicle"].iloc[0] != "c1"
    order = ["c1", "c2", "c3", "c4"]
    who, t_cut = cut["vehicle"].iloc[0], cut["time_s"].iloc[0]
    behind = order[order.index(who) + 1:]
    joined = events[(events["time_s"] == t_cut) & (events["event"] == "join")]
    assert list(joined["vehicle"]) == behind
    assert list(joined["member"]) == list(range(2, 2 + len(behind)))
    assert set(joined["platoon"]) == {cut["platoon"].iloc[0]}
    # the platoon crossed the junction's internal lane together: c2 followed c1 through it
    c2 = fcd[fcd["vehicle_id"] == "c2"]
    assert c2["vehicle_lane"].str.startswith(":c").any()
    manifest = json.loads((junction.run_dir / "manifest.json").read_text())
    assert manifest["formation"]["speed_mode"] == 25  # the default on every user network
    assert not any("speed_mode" in w for w in manifest["warnings"])
    assert np.isfinite(speed.to_numpy()).all()
