"""What the engine holds while a run is under way: the compiled plan, the fleet and the
views of it the step loop reads (rebuilt when its membership changes)."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from sumo_platoon.core.fleet import Fleet
from sumo_platoon.scenario.network_info import NetworkInfo
from sumo_platoon.sumo import outputs_setup as setup
from sumo_platoon.sumo.adapter import Collision
from sumo_platoon.sumo.plan import Plan


@dataclass
class RunState:
    """What the engine holds while a run is under way (the compiled plan and the fleet)."""

    plan: Plan
    net: NetworkInfo | None
    fleet: Fleet
    n_steps: int
    detectors: list[setup.Detector]
    command: list[str] = field(default_factory=list)
    start_time_s: float = 0.0  # SUMO time of loop step 0
    collisions: list[Collision] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)
    steps_done: int = 0
    records: dict[str, dict] = field(default_factory=dict)  # every vehicle the engine drove
    # cached views of the fleet, rebuilt when its membership changes
    sense_ids: list[str] = field(default_factory=list)
    sense_slots: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=np.intp))
    sense_slots_contiguous: bool = True  # sorted distinct slots ending at n - 1: 0..n-1
    cav_ids: list[str] = field(default_factory=list)
    cav_slots: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=np.intp))
    controlled_ids: list[str] = field(default_factory=list)
    controlled_slots: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=np.intp))
    actor_ids: list[str] = field(default_factory=list)  # profile-driven vehicles present
    actor_slots: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=np.intp))
    actor_speeds_mps: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))
    actor_accels_mps2: np.ndarray | None = None
    membership_changed: bool = True
    outside: set = field(default_factory=set)  # CAVs off the controlled lanes: SUMO's own
    checked: set = field(default_factory=set)  # (platoon id, size) already pre-checked
    found: dict = field(default_factory=dict)  # finding -> FindingCount (its warning line)
    stops: dict = field(default_factory=dict)  # CAV -> (edge, end m, start m) of its next stop
    stopping: set = field(default_factory=set)  # CAVs handed to SUMO until their stop ends
    # CAV -> the vehicle standing in that CAV's own stop ahead of it: the end of its stop,
    # not a leader for its laws (road_rules._approach_stops)
    stop_leaders: dict = field(default_factory=dict)
