"""scenario/corridor.py: a SUMO-driven leader has no profile, whatever its (default)
profile table says. Written to kill the mutant of scenario/corridor.py the corridor tests
let through (docs/testing.md)."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

from sumo_platoon.scenario import load_scenario
from sumo_platoon.scenario.corridor import corridor_of

ROOT = Path(__file__).resolve().parents[1]


def test_a_sumo_driven_leader_has_no_profile():
    sc = load_scenario(ROOT / "scenarios" / "scenario2-hybrid.toml", ["duration_s=10"])
    assert sc.leader.kind == "profile" and corridor_of(sc).profile is not None
    sumo = replace(sc, leader=replace(sc.leader, kind="sumo"))
    assert sumo.leader.profile  # the default profile table is still there
    corridor = corridor_of(sumo)
    assert corridor.profile is None
    assert corridor.topology.n_vehicles == corridor_of(sc).topology.n_vehicles
