"""One compile of a corridor scenario, shared by the plan, the pre-check and the studies."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import pytest

from sumo_platoon import precheck
from sumo_platoon.scenario import load_scenario
from sumo_platoon.scenario.corridor import _compiled, corridor_of
from sumo_platoon.studies.backends import reference_moe

ROOT = Path(__file__).resolve().parents[1]


def _csv_scenario(tmp_path: Path, speed_mps: float):
    (tmp_path / "lead.csv").write_text(f"time_s,speed_mps\n0,{speed_mps}\n200,{speed_mps}\n")
    sc = load_scenario(ROOT / "scenarios" / "scenario2-hybrid.toml", ["duration_s=10"])
    leader = replace(sc.leader, profile={"name": "csv", "path": "lead.csv"})
    return replace(sc, leader=leader, source=tmp_path / "s.toml")


def test_one_compile_per_scenario_object_with_its_topology_and_profile():
    sc = load_scenario(ROOT / "scenarios" / "scenario2-hybrid.toml", ["platoon.n=7"])
    first = corridor_of(sc)
    assert corridor_of(sc) is first  # the same objects for every caller
    assert first.topology.n_vehicles == 8  # vehicle 0 and 7 members
    assert first.topology.vehicle_ids[0] == "p0.v0"
    # Scenario 2 starts at its cruise speed; the pre-check reads the same profile
    assert precheck.initial_speed_mps(sc) == first.profile.initial_speed_mps
    assert first.profile.initial_speed_mps == pytest.approx(sc.leader.profile.get(
        "initial_speed_mps", first.profile.speed_mps(0.0)))
    other = load_scenario(ROOT / "scenarios" / "scenario2-hybrid.toml", ["platoon.n=4"])
    assert corridor_of(other).topology.n_vehicles == 5  # another object, its own compile


def test_a_profile_file_is_found_in_base_dir_or_beside_the_scenario(tmp_path):
    here = tmp_path / "client"
    there = tmp_path / "worker"
    here.mkdir()
    there.mkdir()
    sc = _csv_scenario(here, 21.0)
    (there / "lead.csv").write_text("time_s,speed_mps\n0,17\n200,17\n")
    assert corridor_of(sc).profile.speed_mps(5.0) == pytest.approx(21.0)
    assert corridor_of(sc, there).profile.speed_mps(5.0) == pytest.approx(17.0)
    # the reference backend resolves against the folder it is given (a worker's bundle)
    out = reference_moe(sc, base_dir=there)
    assert out["profile"].initial_speed_mps == pytest.approx(17.0)
    assert out["trace"]["speed_mps"][0] == pytest.approx(17.0)


def test_no_declared_platoons_no_topology_and_the_cache_forgets_dead_scenarios(tmp_path):
    sc = _csv_scenario(tmp_path, 20.0)
    bare = replace(sc, platoons=())
    assert corridor_of(bare).topology is None
    assert corridor_of(bare).profile.speed_mps(0.0) == pytest.approx(20.0)
    key = (id(bare), tmp_path)
    assert key in _compiled
    del bare
    import gc

    gc.collect()
    assert key not in _compiled


# scenario/corridor.py: a SUMO-driven leader has no profile, whatever its (default)
# profile table says.


def test_a_sumo_driven_leader_has_no_profile():
    sc = load_scenario(ROOT / "scenarios" / "scenario2-hybrid.toml", ["duration_s=10"])
    assert sc.leader.kind == "profile" and corridor_of(sc).profile is not None
    sumo = replace(sc, leader=replace(sc.leader, kind="sumo"))
    assert sumo.leader.profile  # the default profile table is still there
    corridor = corridor_of(sumo)
    assert corridor.profile is None
    assert corridor.topology.n_vehicles == corridor_of(sc).topology.n_vehicles
