"""scenario/junctions.py on hand-written network files (the elements it reads, nothing
else): traffic-light programs and yielding links counted, the junctions named (each once,
at most three, in file order), the description. No netconvert, no SUMO. Written to kill
the mutants of scenario/junctions.py (docs/testing.md)."""

from __future__ import annotations

import os

from sumo_platoon.scenario.junctions import Yielding, yielding_of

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


def _net(tmp_path, text, name="n.net.xml"):
    path = tmp_path / name
    path.write_text(text)
    return path


def test_lights_and_yielding_links_counted_and_three_junctions_named(tmp_path):
    y = yielding_of(_net(tmp_path, NET))
    # 2 programs; links answering "1" somewhere: A's second, both of B's, C's, D's = 5;
    # the junctions A, B, C (D is the fourth: not named), B once for its two links
    assert (y.traffic_lights, y.yielding_links, y.junctions) == (2, 5, ("A", "B", "C"))
    assert y.any is True
    assert y.describe() == ("2 traffic light program(s) and 5 junction link(s) that yield "
                            "(e.g. junction A, B, C)")


def test_a_network_where_nothing_yields(tmp_path):
    free = NET.split("<tlLogic")[0] + '<junction id="free" type="priority">' \
        '<request index="0" response="00" foes="00"/><request index="1" foes="00"/></junction></net>'
    y = yielding_of(_net(tmp_path, free))
    assert (y.traffic_lights, y.yielding_links, y.junctions) == (0, 0, ())
    assert y.any is False
    assert y.describe() == ""


def test_lights_alone_and_links_alone(tmp_path):
    assert Yielding(1, 0, ()).any and Yielding(0, 1, ("J",)).any and not Yielding(0, 0, ()).any
    assert Yielding(1, 0, ()).describe() == "1 traffic light program(s)"
    assert Yielding(0, 2, ("J",)).describe() == "2 junction link(s) that yield (e.g. junction J)"
    # a request outside any junction counts, but names nothing
    loose = '<net><request index="0" response="1" foes="1"/><junction id="K"/></net>'
    y = yielding_of(_net(tmp_path, loose, "loose.net.xml"))
    assert (y.yielding_links, y.junctions) == (1, ())


def test_an_edited_network_is_read_again(tmp_path):
    path = _net(tmp_path, NET)
    assert yielding_of(path).traffic_lights == 2

    one_light = "\n".join(line for line in NET.splitlines() if 'id="L2"' not in line)
    path.write_text(one_light)
    stat = path.stat()
    os.utime(path, ns=(stat.st_atime_ns, stat.st_mtime_ns + 1_000_000_000))
    assert yielding_of(path).traffic_lights == 1
