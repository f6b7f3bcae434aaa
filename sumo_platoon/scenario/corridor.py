"""A corridor scenario compiled once: its vehicles' roles and its exogenous leader's profile.

The engine's plan (``sumo/plan.py``), the pre-check, the reference backend of the studies
and ``initial_speed_mps`` all start from the same two things a corridor scenario defines:
the topology of its declared platoons and, for a profile leader, the profile resolved
against the scenario's folder. ``corridor_of`` builds them once per Scenario object and
hands every caller the same objects, so none of them re-derives either (and none can
derive it differently). No SUMO here.
"""

from __future__ import annotations

import weakref
from dataclasses import dataclass
from pathlib import Path

from sumo_platoon.core.profiles import profile_from_dict
from sumo_platoon.core.topology import Topology, build_topology
from sumo_platoon.scenario.model import Scenario


@dataclass(frozen=True)
class Corridor:
    topology: Topology | None  # None: no declared platoons (a user's own SUMO files)
    profile: object | None  # core.profiles profile of a profile leader, else None


_compiled: dict[tuple[int, Path | None], Corridor] = {}


def corridor_of(scenario: Scenario, base_dir: Path | None = None) -> Corridor:
    """The corridor of ``scenario`` (its declared platoons; the user-sumocfg path declares
    none), built on the first call for this Scenario object and reused after. A profile's
    file is found in ``base_dir`` if given (a worker's unpacked bundle), else beside the
    scenario's own file."""
    if base_dir is None and scenario.source is not None:
        base_dir = scenario.source.parent
    key = (id(scenario), base_dir)
    corridor = _compiled.get(key)
    if corridor is None:
        corridor = _compile(scenario, base_dir)
        _compiled[key] = corridor
        weakref.finalize(scenario, _compiled.pop, key, None)  # ids are reused after death
    return corridor


def _compile(scenario: Scenario, base_dir: Path | None) -> Corridor:
    topology = (build_topology([p.params for p in scenario.platoons], chained=scenario.chained)
                if scenario.platoons else None)
    profile = None
    if scenario.leader.kind == "profile" and scenario.leader.profile is not None:
        profile = profile_from_dict(dict(scenario.leader.profile), base_dir)
    return Corridor(topology, profile)
