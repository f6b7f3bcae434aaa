"""Lanes whose vehicles must change lanes to go on: where CAVs beside them open gaps.

- a lane that ends: a lane of a normal edge with no connection onwards while other lanes
  of its edge have one (an on-ramp's acceleration lane, a lane drop);
- a lane a rerouter may close (``<closingLaneReroute id="LANE"/>`` in an additional file
  of the configuration; ``<closingReroute>`` closes a whole edge and has no lane beside).

Read once per run from the network and the configuration's additional files (lxml, no
SUMO). The engine watches the vehicles on these lanes only, so that on a road with none
(the paper's corridor, a ring) gap opening costs nothing.
"""

from __future__ import annotations

import functools
from pathlib import Path

from lxml import etree

from sumo_platoon.errors import ScenarioError


def merge_lanes_of(net_file: str | Path, additional_files: tuple[Path, ...] = ()
                   ) -> tuple[frozenset[str], frozenset[str]]:
    """(lanes that end, lanes a rerouter may close)."""
    return _ending_lanes(str(Path(net_file).resolve())), _closable_lanes(
        tuple(str(Path(f).resolve()) for f in additional_files))


@functools.lru_cache(maxsize=32)
def _ending_lanes(net_file: str) -> frozenset[str]:
    try:
        root = etree.parse(net_file, etree.XMLParser(huge_tree=True)).getroot()
    except (OSError, etree.XMLSyntaxError) as exc:
        raise ScenarioError(f"cannot read the network: {exc}", file=net_file) from exc
    lanes: dict[str, list[str]] = {}
    for edge in root.iter("edge"):
        if edge.get("function") in ("internal", "walkingarea", "crossing"):
            continue
        lanes[edge.get("id")] = [lane.get("id") for lane in edge.iter("lane")]
    onwards: dict[str, set[int]] = {}
    for con in root.iter("connection"):
        source = con.get("from")
        if source in lanes and con.get("fromLane") is not None:
            onwards.setdefault(source, set()).add(int(con.get("fromLane")))
    out = set()
    for edge, ids in lanes.items():
        going = onwards.get(edge)
        if not going:  # a dead end: every lane ends, nobody can change to go on
            continue
        out.update(lane for k, lane in enumerate(ids) if k not in going)
    return frozenset(out)


@functools.lru_cache(maxsize=32)
def _closable_lanes(additional_files: tuple[str, ...]) -> frozenset[str]:
    out = set()
    for path in additional_files:
        try:
            root = etree.parse(path).getroot()
        except (OSError, etree.XMLSyntaxError):
            continue  # an unreadable file is SUMO's to refuse, with its own message
        out.update(el.get("id") for el in root.iter("closingLaneReroute") if el.get("id"))
    return frozenset(out)
