"""Which networks make vehicles yield, and the user-file speed mode that follows from it."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import pytest
from conftest import built_network

from sumo_platoon.scenario.junctions import yielding_of
from sumo_platoon.scenario.sumocfg import load_sumocfg
from sumo_platoon.sumo.plan import SAFE_SPEED_MODE, _user_speed_mode

ROOT = Path(__file__).resolve().parents[1]


def _net(tmp_path: Path, name: str, *extra: str) -> Path:
    return built_network(tmp_path, name, *extra) / f"{name}.net.xml"


def test_a_ring_and_a_straight_road_never_yield(tmp_path):
    ring = yielding_of(_net(tmp_path, "ring"))
    assert (ring.traffic_lights, ring.yielding_links, ring.any) == (0, 0, False)
    highway = yielding_of(ROOT / "networks" / "highway.net.xml")
    assert (highway.traffic_lights, highway.yielding_links) == (0, 0)


def test_a_priority_junction_yields_and_a_signalised_one_has_a_light(tmp_path):
    priority = yielding_of(_net(tmp_path, "junction"))
    # 4 arms x 3 movements (no turnarounds) = 12 links at "c": the 6 of the two minor arms
    # wait for the main road, and so do the main road's 2 left turns (for the opposite
    # straight): 8 that yield, 4 that never do
    assert (priority.traffic_lights, priority.yielding_links, priority.junctions) == (0, 8, ("c",))
    assert priority.describe() == "8 junction link(s) that yield (e.g. junction c)"
    lights = yielding_of(_net(tmp_path / "tls", "junction", "--tls.set", "c"))
    assert lights.traffic_lights == 1 and lights.any
    assert lights.describe().startswith("1 traffic light program(s)")


def test_the_user_speed_mode_keeps_sumos_safe_speed_unless_the_scenario_says_otherwise(tmp_path):
    net = _net(tmp_path, "junction")
    sc = load_sumocfg(net.parent / "junction.sumocfg")
    assert _user_speed_mode(sc) == (SAFE_SPEED_MODE, ()) and SAFE_SPEED_MODE == 25
    mode, why = _user_speed_mode(replace(sc, speed_mode=32))
    assert mode == 32 and "SUMO's safe speed is off" in why[0] and "(unset: 25)" in why[0]
    assert _user_speed_mode(replace(sc, speed_mode=31)) == (31, ())  # safe-speed bit on
    # a ring where nothing yields: still 25 (lanes end, leaders brake there too)
    ring = load_sumocfg(_net(tmp_path, "ring").parent / "ring.sumocfg")
    assert _user_speed_mode(ring) == (25, ())
    with pytest.raises(FileNotFoundError):
        yielding_of(tmp_path / "missing.net.xml")
