"""A deliberately unsafe platoon collides, and the collision is reported, never hidden.

A CS platoon with a 1 m standstill gap and a 1 s actuation lag behind a leader that brakes
at 6 m/s^2 from 30 to 5 m/s: the reference integrator says vehicle 1's front passes the
leader's rear at a known step. SUMO must report that collision (manifest, sumo.log, the
CLI's summary) at that very step, keep both vehicles (no teleport) and go on to the end;
with --fail-on-collision the run stops there, marked failed, its outputs kept.
"""

from __future__ import annotations

import pandas as pd
import pytest
from conftest import run_engine, write_scenario

from sumo_platoon.core.integrator import simulate
from sumo_platoon.core.profiles import profile_from_dict
from sumo_platoon.scenario import load_scenario

BODY = """
network = "{networks}/short.net.xml"
duration_s = 15.0
start_position_m = 300.0

[[platoon]]
system = "cs"
preset = "cs-5.2"
n = 4
vehicle = { length_m = 5.0, standstill_gap_m = 1.0, actuation_lag_s = 1.0 }

[leader]
kind = "profile"

[leader.profile]
name = "scenario2"
cruise_s = 3.0
braking_mps2 = 6.0
low_speed = 5.0

[detectors]
positions_m = [600.0]
"""


@pytest.fixture(scope="module")
def unsafe(tmp_path_factory):
    d = tmp_path_factory.mktemp("unsafe")
    path = write_scenario(d, "unsafe", BODY)
    sc = load_scenario(path)
    ref = simulate([p.params for p in sc.platoons], profile_from_dict(sc.leader.profile),
                   sc.duration_s, sc.step_s, sc.lag_method, sc.step_method, sc.chained,
                   sc.start_position_m)
    first = ref[ref["gap_m"] < 0].sort_values("time_s").iloc[0]
    return path, d, first


def test_collision_is_reported_at_the_step_it_happens(unsafe):
    path, d, first = unsafe
    run = run_engine(path, d / "warn")
    m = run.manifest
    # warn: the run goes on to its end, its data valid, its status "incidents" (issue 25)
    assert m["status"] == "incidents" and m["steps"] == 150
    assert m["incidents"]["first"]["kind"] in ("collision", "emergency_decel")
    assert m["incidents"]["collision"] == m["n_collisions"]
    assert m["n_collisions"] >= 1
    c = min(m["collisions"], key=lambda c: c["time_s"])
    assert c["time_s"] == pytest.approx(first["time_s"], abs=1e-9)
    assert c["collider"] == first["vehicle"] == "p0.v1" and c["victim"] == "p0.v0"
    # each collision once, no duplicates from SUMO repeating its last list
    keys = [(c["collider"], c["victim"]) for c in m["collisions"]]
    assert len(keys) == len(set(keys))
    log = (run.run_dir / "sumo.log").read_text()
    assert "collision with vehicle 'p0.v0'" in log
    assert "teleport" not in log.lower().replace("teleports: 0", "")
    assert "COLLISION" in run.stderr and "p0.v1 ran into p0.v0" in run.stderr
    # the colliding vehicles stay in the simulation to the end
    fcd = pd.read_parquet(run.run_dir / "fcd.parquet")
    last = fcd[fcd["timestep_time"] == fcd["timestep_time"].max()]
    assert set(last["vehicle_id"]) == {f"p0.v{i}" for i in range(5)}


def test_fail_on_collision_stops_and_keeps_outputs(unsafe):
    path, d, first = unsafe
    run = run_engine(path, d / "fail", args=("--no-moe", "--fail-on-collision"), check=False)
    assert run.returncode == 1
    m = run.manifest
    assert m["status"] == "failed"
    assert "collision" in m["reason"] and "p0.v1" in m["reason"]
    assert m["n_collisions"] >= 1
    assert "FAILED" in run.stderr
    fcd = pd.read_parquet(run.run_dir / "fcd.parquet")  # closed by SUMO, readable
    assert fcd["timestep_time"].max() == pytest.approx(first["time_s"], abs=1e-9)
    assert not (run.run_dir / ".incomplete").exists()
    assert (run.run_dir / "engine_log.csv").stat().st_size > 0
