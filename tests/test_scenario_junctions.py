"""Which networks make vehicles yield, and the user-file speed mode that follows from it."""

from __future__ import annotations

import os
from dataclasses import replace
from pathlib import Path

import pytest
from conftest import built_network

from sumo_platoon.scenario.junctions import Yielding, yielding_of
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


# scenario/junctions.py on hand-written network files (the elements it reads, nothing
# else): traffic-light programs and yielding links counted, the junctions named (each once,
# at most three, in file order), the description. No netconvert, no SUMO.


NET = """<?xml version="1.0" encoding="UTF-8"?>
<net version="1.20">
  <tlLogic id="L1" type="static" programID="0" offset="0"><phase duration="30" state="G"/></tlLogic>
  <tlLogic id="L2" type="static" programID="0" offset="0"><phase duration="30" state="G"/></tlLogic>
  <junction id="free" type="priority"><request index="0" response="00" foes="00"/></junction>
  <junction id="A" type="priority">
    <request index="0" response="00" foes="10"/><request index="1" response="01" foes="01"/>
  </junction>
  <junction id="B" type="priority">
    <request index="0" response="10" foes="10"/><request index="1" response="11" foes="11"/>
  </junction>
  <junction id="C" type="priority"><request index="0" response="1" foes="1"/></junction>
  <junction id="D" type="priority"><request index="0" response="100" foes="100"/></junction>
  <junction id="E" type="dead_end"/>
</net>
"""


def _written_net(tmp_path, text, name="n.net.xml"):
    path = tmp_path / name
    path.write_text(text)
    return path


def test_lights_and_yielding_links_counted_and_three_junctions_named(tmp_path):
    y = yielding_of(_written_net(tmp_path, NET))
    # 2 programs; links answering "1" somewhere: A's second, both of B's, C's, D's = 5;
    # the junctions A, B, C (D is the fourth: not named), B once for its two links
    assert (y.traffic_lights, y.yielding_links, y.junctions) == (2, 5, ("A", "B", "C"))
    assert y.any is True
    assert y.describe() == ("2 traffic light program(s) and 5 junction link(s) that yield "
                            "(e.g. junction A, B, C)")


def test_a_network_where_nothing_yields(tmp_path):
    free = NET.split("<tlLogic")[0] + '<junction id="free" type="priority">' \
        '<request index="0" response="00" foes="00"/><request index="1" foes="00"/></junction></net>'
    y = yielding_of(_written_net(tmp_path, free))
    assert (y.traffic_lights, y.yielding_links, y.junctions) == (0, 0, ())
    assert y.any is False
    assert y.describe() == ""


def test_lights_alone_and_links_alone(tmp_path):
    assert Yielding(1, 0, ()).any and Yielding(0, 1, ("J",)).any and not Yielding(0, 0, ()).any
    assert Yielding(1, 0, ()).describe() == "1 traffic light program(s)"
    assert Yielding(0, 2, ("J",)).describe() == "2 junction link(s) that yield (e.g. junction J)"
    # a request outside any junction counts, but names nothing
    loose = '<net><request index="0" response="1" foes="1"/><junction id="K"/></net>'
    y = yielding_of(_written_net(tmp_path, loose, "loose.net.xml"))
    assert (y.yielding_links, y.junctions) == (1, ())


def test_an_edited_network_is_read_again(tmp_path):
    path = _written_net(tmp_path, NET)
    assert yielding_of(path).traffic_lights == 2

    one_light = "\n".join(line for line in NET.splitlines() if 'id="L2"' not in line)
    path.write_text(one_light)
    stat = path.stat()
    os.utime(path, ns=(stat.st_atime_ns, stat.st_mtime_ns + 1_000_000_000))
    assert yielding_of(path).traffic_lights == 1
