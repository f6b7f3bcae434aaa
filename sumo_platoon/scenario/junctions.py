"""Whether a network makes vehicles yield: traffic lights, or junction links that wait for foes.

On a user's network the engine's default speed mode depends on it (``sumo/plan.py``): on a
road where no link ever yields (a corridor, a ring, a chain of edges) SUMO may apply the
laws' speeds exactly (speed mode 32); where links yield or lights turn red, SUMO keeps its
right of way, red lights and safe speed for the CAVs (25), as it does for every other
vehicle. Read from the ``.net.xml`` as a stream: a network of any size costs one pass and
no sumolib graph.
"""

from __future__ import annotations

import functools
import os
from dataclasses import dataclass
from pathlib import Path

from lxml import etree


@dataclass(frozen=True)
class Yielding:
    traffic_lights: int  # <tlLogic> programs
    yielding_links: int  # junction links whose <request> response names a foe
    junctions: tuple[str, ...]  # a few of the junctions concerned, for the message

    @property
    def any(self) -> bool:
        return bool(self.traffic_lights or self.yielding_links)

    def describe(self) -> str:
        parts = []
        if self.traffic_lights:
            parts.append(f"{self.traffic_lights} traffic light program(s)")
        if self.yielding_links:
            parts.append(f"{self.yielding_links} junction link(s) that yield")
        where = f" (e.g. junction {', '.join(self.junctions)})" if self.junctions else ""
        return " and ".join(parts) + where


def yielding_of(net_file: str | os.PathLike) -> Yielding:
    path = Path(net_file)
    return _scan(str(path.resolve()), path.stat().st_mtime_ns)


@functools.lru_cache(maxsize=16)
def _scan(path: str, mtime_ns: int) -> Yielding:
    del mtime_ns  # part of the cache key: an edited network is read again
    lights = links = 0
    junctions: list[str] = []
    junction_id = None
    for event, element in etree.iterparse(path, events=("start", "end"),
                                          tag=("junction", "request", "tlLogic")):
        if event == "start":
            if element.tag == "junction":
                junction_id = element.get("id")
            continue
        if element.tag == "tlLogic":
            lights += 1
        elif element.tag == "request" and "1" in element.get("response", ""):
            links += 1
            if junction_id and junction_id not in junctions and len(junctions) < 3:
                junctions.append(junction_id)
        element.clear()  # keep memory flat on a large network
    return Yielding(lights, links, tuple(junctions))
