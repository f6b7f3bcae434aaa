"""Who is in the fleet and who follows whom: the engine's membership and formation step.

    update : SUMO's departed / arrived / teleported / parking lists: CAVs admitted into the
             fleet (core/fleet.py) or released ("leave", never a failure); the road rules
             (sumo/road_rules.py: stops, red lights) hand CAVs to SUMO and take them back
    form   : SUMO's leader of each CAV -> ``Fleet.observe`` (formation, the roles that
             changed re-laid); the CAVs whose control changed taken from SUMO or given
             back; the events -> platoons.csv; props 1-5 of each platoon formed

A collaborator of ``Engine`` (sumo/engine.py), on the run's state (sumo/run_state.py): it
keeps the state's views of the fleet (the ids and slots the loop senses, drives and
logs) up to date whenever the fleet's membership or control changes.
"""

from __future__ import annotations

from itertools import repeat

import numpy as np

from sumo_platoon.core.fleet import VehicleInfo
from sumo_platoon.core.jit import kernels as compiled
from sumo_platoon.errors import ScenarioError
from sumo_platoon.scenario.model import Scenario
from sumo_platoon.sumo.adapter import LANE_CHANGE_MODE_NONE, SumoAdapter
from sumo_platoon.sumo.plan import checked_size, platoon_findings
from sumo_platoon.sumo.road_rules import RoadRules
from sumo_platoon.sumo.run_logs import PlatoonEventLog
from sumo_platoon.sumo.run_state import RunState
from sumo_platoon.sumo.run_summary import FindingCount


def _first_places(fleet, events):
    for e in events:
        if e.event in ("form", "join") and e.slot >= 0 and fleet.ids[e.slot] is not None:
            yield e.slot, e.platoon, e.member


class Membership:
    """The fleet's members and their platoons, step by step (see the module)."""

    def __init__(self, adapter: SumoAdapter, scenario: Scenario):
        self.adapter = adapter
        self.scenario = scenario
        self.road = RoadRules(adapter, self)
        self._kernels = None  # core/step_kernels.py, on the first formation step

    # -- who is in the fleet ----------------------------------------------------------
    def update(self, state: RunState, events: PlatoonEventLog, t: float) -> bool:
        """Departures and arrivals of the last step; True if the fleet changed."""
        ad, plan, fleet = self.adapter, state.plan, state.fleet
        gone, came = ad.left_and_entered()
        if gone:
            state.outside.difference_update(gone)
            state.stopping.difference_update(gone)
        for vid in gone:
            state.stops.pop(vid, None)
            if vid in fleet.slot_of:
                self.release(state, vid, events, t)
        if state.stopping or state.stops or state.plan.brake_for_lights:
            self.road.keep(state, events, t)
        for vid in came:
            if vid in fleet.slot_of:
                continue
            params = plan.cav_params(vid, ad.vehicle_type(vid))
            if params is not None:
                self.admit(state, vid, params)
            elif vid in plan.actor_speeds_mps:
                self.admit(state, vid, None, communicates=True)
                state.actor_ids.append(vid)
                ad.take_control([vid], LANE_CHANGE_MODE_NONE)
        changed = state.membership_changed
        if changed:
            self._refresh_views(state)
        return changed

    def admit(self, state: RunState, vid: str, params, communicates: bool = False) -> None:
        ad, fleet = self.adapter, state.fleet
        step_s = self.scenario.step_s
        length, min_gap, accel, decel = ad.vehicle_geometry(vid)
        odo, spd = np.zeros(1), np.zeros(1)
        ad.sense([vid], odo, spd)
        if params is not None:
            limit, factor, vtype_max = ad.free_road_speed(vid)
            info = VehicleInfo(length, min_gap, state.plan.max_accel(accel),
                               state.plan.max_decel(decel),
                               state.plan.max_speed(min(limit * factor, vtype_max)),
                               speed_factor=factor, vtype_max_speed_mps=vtype_max)
            fleet.admit_cav(vid, params, info, float(spd[0]), float(odo[0]))
            stop = ad.next_stop(vid)
            if stop is not None:
                state.stops[vid] = stop
            if abs(ad.action_step_s(vid) - step_s) > 1e-9:
                raise ScenarioError(
                    f"vehicle {vid} has an action step of {ad.action_step_s(vid):g} s; a "
                    f"controlled vehicle must act every step ({step_s:g} s): "
                    f"drop its vType's actionStepLength", file=str(self.scenario.source))
            state.records.setdefault(vid, {"id": vid, "kind": "cav", "system": params.system,
                                           "length_m": length})
        else:
            info = VehicleInfo(length, min_gap, communicates=communicates)
            fleet.admit_other(vid, info, float(spd[0]), float(odo[0]))
            state.records.setdefault(vid, {"id": vid, "kind": "profile" if communicates
                                           else "other", "length_m": length})
        state.membership_changed = True

    def release(self, state: RunState, vid: str, events: PlatoonEventLog, t: float,
                detail: str = "") -> None:
        fleet = state.fleet
        slot = fleet.slot_of[vid]
        events.add(t, fleet, fleet.release(vid), names={slot: vid}, details={slot: detail})
        if vid in state.actor_ids:
            state.actor_ids.remove(vid)
        self.adapter.forget(vid)
        state.membership_changed = True

    def refresh_controlled(self, state: RunState) -> None:
        """The state's controlled ids and slots, when the fleet's changed."""
        fleet = state.fleet
        slots = fleet.controlled_change()
        if slots is not None:
            state.controlled_slots = slots
            state.controlled_ids = [fleet.ids[s] for s in slots]

    def _refresh_views(self, state: RunState) -> None:
        fleet = state.fleet
        state.sense_ids, state.sense_slots = fleet.tracked()
        n = state.sense_slots.size
        state.sense_slots_contiguous = bool(n == 0 or state.sense_slots[-1] == n - 1)
        cav = sorted(fleet.params)
        state.cav_slots, state.cav_ids = np.array(cav, dtype=np.intp), [fleet.ids[s] for s in cav]
        # the profile leaders' speeds (and broadcast accelerations) as (actor, step) tables
        plan, actors = state.plan, state.actor_ids
        state.actor_slots = np.array([fleet.slot_of[v] for v in actors], dtype=np.intp)
        state.actor_speeds_mps = np.array([plan.actor_speeds_mps[v] for v in actors])
        told = plan.actor_accels_mps2
        state.actor_accels_mps2 = (np.array([told[v] for v in actors])
                                   if told and actors else None)
        state.membership_changed = False

    # -- formation: who follows whom ----------------------------------------------------
    def _keep_to_controlled_lanes(self, state: RunState, events: PlatoonEventLog,
                                  t: float) -> None:
        """``control_lanes``: a CAV is the engine's only on those lanes (or edges); off them
        it is released to SUMO ("leave") and taken over again when it comes back. On a
        junction's internal lane it keeps what it was."""
        ad, fleet, plan = self.adapter, state.fleet, state.plan
        allowed = plan.control_lanes

        def inside(lane: str) -> bool | None:
            if lane.startswith(":"):
                return None
            return lane in allowed or lane.rsplit("_", 1)[0] in allowed

        for vid, lane in zip(state.cav_ids, ad.lane_ids(state.cav_ids), strict=True):
            if inside(lane) is False:
                if fleet.is_controlled[fleet.slot_of[vid]]:
                    ad.release_control([vid])
                self.release(state, vid, events, t)
                state.outside.add(vid)
        back = [v for v, lane in zip(sorted(state.outside), ad.lane_ids(sorted(state.outside)),
                                     strict=True) if inside(lane)]
        for vid in back:
            state.outside.discard(vid)
            if vid in fleet.slot_of:
                # a CAV behind it had it ahead meanwhile, so it holds a non-member's slot:
                # freed first, else the CAV's slot would share its id and the orphan
                # release below would free the CAV's instead (a crash at the next handover)
                self.release(state, vid, events, t)
            self.admit(state, vid, plan.cav_params(vid, ad.vehicle_type(vid)))
        if state.membership_changed:
            self._refresh_views(state)

    def form(self, state: RunState, events: PlatoonEventLog, t: float) -> None:
        ad, fleet, plan = self.adapter, state.fleet, state.plan
        if plan.control_lanes:
            self._keep_to_controlled_lanes(state, events, t)
        if not state.cav_ids:
            self.refresh_controlled(state)  # the last CAV may just have left
            return
        found = ad.leaders(state.cav_ids, plan.range_m)
        kernels = self._kernels or compiled()
        self._kernels = kernels
        slot_of = fleet.slot_of
        # C-level passes only (map, zip): no Python line runs per CAV here
        leader_ids, gap_list = zip(*found, strict=True)
        gaps = np.array(gap_list, dtype=float)
        n = len(found)
        ahead = np.fromiter(map(slot_of.get, leader_ids, repeat(-2, n)), np.intp, n)
        # one compiled call: those beyond range none (-1), the rest still -2 counted
        unknown = np.empty(n, dtype=np.intp)
        unknown = unknown[:kernels.leaders_ahead(gaps, plan.range_m, ahead, unknown)]
        if state.stop_leaders:
            self.road.mask_stop_leaders(state, leader_ids, ahead)
            unknown = (ahead == -2).nonzero()[0]
        # no leader (''), or one not tracked yet
        unknown = unknown.tolist()
        for j in unknown:
            vid = leader_ids[j]
            if not vid:
                ahead[j] = -1
                continue
            if vid not in slot_of:
                communicates = ad.vehicle_type(vid) in plan.communicating_types
                self.admit(state, vid, None, communicates=communicates)
            ahead[j] = slot_of[vid]
        if state.membership_changed:
            self._refresh_views(state)
        ftf = np.empty(n)
        kernels.front_to_front(gaps, ahead, state.cav_slots, fleet.min_gap_m, fleet.length_m,
                               ftf)
        new_events, orphans = fleet.observe(state.cav_slots, ahead, ftf)
        for slot in orphans:
            vid = fleet.ids[slot]
            if vid is not None and vid not in state.actor_ids:
                fleet.release(vid)
                state.membership_changed = True
        if state.membership_changed:
            self._refresh_views(state)
        taken, freed = fleet.take_handovers()
        if taken or freed:
            ad.take_control([fleet.ids[s] for s in taken], plan.lane_change_mode,
                            plan.speed_mode, plan.control_tau_s,
                            plan.control_speed_factor_scale)
            ad.release_control([fleet.ids[s] for s in freed])
        self.refresh_controlled(state)
        if new_events:
            events.add(t, fleet, new_events)
            for slot, pid, member in _first_places(fleet, new_events):
                state.records.get(fleet.ids[slot], {}).setdefault("platoon", pid)
                state.records.get(fleet.ids[slot], {}).setdefault("member", member)
            self._check_platoons(state, new_events, events, t)

    def _check_platoons(self, state: RunState, new_events, events: PlatoonEventLog,
                        t: float) -> None:
        """Props 1-5 of every platoon whose composition changed (cached by composition)."""
        if not state.plan.check_stability:
            return
        fleet = state.fleet
        for pid in {e.platoon for e in new_events if e.platoon >= 0}:
            members = fleet.formation.members.get(pid, ())
            size = len(members)
            if size < 2 or (pid, size) in state.checked:
                continue
            state.checked.add((pid, size))
            classes = tuple({fleet.params[s] for s in members})
            checked_n = max(checked_size(c, size) for c in classes)
            for finding in platoon_findings(classes, size):
                events.add_check(t, fleet.ids[min(members)], pid, size, finding)
                # the data keeps every platoon; the warnings, one line per finding
                seen = state.found.setdefault(finding, FindingCount(len(state.warnings), t, pid))
                if seen.index == len(state.warnings):
                    state.warnings.append("")
                seen.platoons.add(pid)
                seen.sizes.add(checked_n)
                state.warnings[seen.index] = seen.message(finding)
