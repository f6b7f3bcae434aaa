"""What a user's file says about the road and the laws know nothing of: stops, red lights
and speed limits (user scenarios; the paper's corridor has none of them).

A collaborator of the engine's membership step (sumo/membership.py), which calls ``keep``
every step (stops and lights) and hands it the admit and release of a CAV; the engine's
loop calls ``refresh_speed_limits`` once a second. The braking itself is the fleet's
(``Fleet._brake_for_stops``, no SUMO there): a CAV with a stop or a red light ahead
brakes for it at a comfortable constant deceleration while the laws of the CAVs behind it
follow it down.
"""

from __future__ import annotations

import numpy as np

# A CAV with a <stop> brakes for it under the engine (core/fleet_safety.py, STOP_DECEL_MPS2) down
# to a standstill inside the stop, where SUMO registers the stop (its stop-starting list)
# and holds it; then the engine lets it go until the stop ends. The laws know nothing of
# stops, and under speed mode 32 SUMO lets a CAV drive past its stop (measured: it ran on
# to the end of the edge and its two followers hit it); handed to SUMO 370 m ahead
# instead, it braked at its full 4.5 m/s^2 (Krauss approaches a stop late) and its
# followers, 5.7 m behind, hit it.
STOP_HANDOVER_M = 1.5  # standing this close short of the stop: SUMO crawls the rest
STOP_STANDING_MPS = 0.1
SPEED_LIMIT_REFRESH_S = 1.0  # how often the CAVs' speed limits are read again (user files)
# Lights: red (r, R) and red-yellow (u) are a stop at the stop line; yellow (y, Y) is one
# only if stopping there needs no more than YELLOW_STOP_DECEL_MPS2.
RED_OR_YELLOW = frozenset("rRuyY")
YELLOW_STOP_DECEL_MPS2 = 3.0
LIGHT_HALT_SHORT_M = 1.0  # SUMO halts a vehicle at a red light 1 m before the lane's end
# (measured: 241.8 m on a 242.8 m lane); aimed at the lane's end, SUMO's own red-light
# braking took over for the last metre at 4.5 m/s^2


class RoadRules:
    """Stops, red lights and speed limits of the CAVs the engine drives (see the module).
    ``members``: the membership step (``admit``, ``release``, ``refresh_controlled``)."""

    def __init__(self, adapter, members):
        self.adapter = adapter
        self.members = members

    # the three seams to the membership step, one method each, so that a test can stand in
    # for it (tests/test_mutation_road_rules.py)
    def _release(self, state, vid: str, events, t: float, detail: str = "") -> None:
        self.members.release(state, vid, events, t, detail)

    def _admit(self, state, vid: str, params) -> None:
        self.members.admit(state, vid, params)

    def _refresh_controlled(self, state) -> None:
        self.members.refresh_controlled(state)

    def keep(self, state, events, t: float) -> None:
        """This step's stops and red lights for the fleet; a CAV whose stop ended is taken
        back."""
        if state.stopping:
            for vid in self.adapter.stop_ending_ids():
                if vid in state.stopping:
                    self._resume_after_stop(state, vid, events, t)
        before, state.stop_leaders = state.stop_leaders, {}
        slots, distances = self._approach_stops(state, events, t) if state.stops else ([], [])
        if state.stop_leaders != before:  # re-formed this step, whatever the formation interval
            state.membership_changed = True
        if state.plan.brake_for_lights:
            slots, distances = self._red_lights(state, slots, distances)
        state.fleet.set_stop_distances(np.array(slots, dtype=np.intp), np.array(distances))

    def refresh_speed_limits(self, state) -> None:
        """Each controlled CAV's free-road speed from the limit of the edge it is on now
        (a head cruises at it, every CAV's command is bounded by it). A junction's internal
        lane is left out: its limit is the corner's (3.9 m/s on a 90-degree corner of the
        test ring, 2.6 m long), and read once a second it would be caught at random."""
        ids, slots = state.controlled_ids, state.controlled_slots
        on_edge = np.array([not lane.startswith(":") for lane in self.adapter.lane_ids(ids)])
        if not on_edge.any():
            return
        keep = [vid for vid, ok in zip(ids, on_edge, strict=True) if ok]
        state.fleet.update_speed_limits(slots[on_edge], self.adapter.speed_limits(keep))

    def _approach_stops(self, state, events, t: float) -> tuple[list, list]:
        """Each CAV with a stop ahead on its route: how far it is this step, for the fleet,
        which brakes it for the stop at a comfortable constant deceleration while the laws
        of the CAVs behind follow it (``Fleet._brake_for_stops``). At a crawl just short of
        the stop it goes to SUMO, which makes the stop as the user's file says; the engine
        takes it back when the stop ends (``_resume_after_stop``)."""
        ad, fleet = self.adapter, state.fleet
        slots, distances = [], []
        started = ad.stop_starting_ids()
        for vid, (edge, position_m, start_m) in list(state.stops.items()):
            slot = fleet.slot_of.get(vid)
            if slot is None or not fleet.is_cav[slot]:
                continue
            distance = None if vid in started else ad.driving_distance_m(vid, edge, position_m)
            if distance is None and vid not in started:  # passed, or off its route
                del state.stops[vid]
                state.warnings.append(f"t = {t:g} s: {vid} did not stop at {edge} "
                                      f"{position_m:g} m (its route no longer reaches it)")
                continue
            # standing just short of the stop's end, or anywhere in its stretch (a bus stop
            # with a bus ahead in it: SUMO stops a vehicle at its last free place, so the
            # second bus need not wait for the first to leave)
            within = max(STOP_HANDOVER_M, position_m - start_m)
            if vid in started or (fleet.speed_mps[slot] <= STOP_STANDING_MPS
                                  and distance <= within):  # at its stop, or just short
                if fleet.is_controlled[slot]:
                    ad.release_control([vid])
                self._release(state, vid, events, t,
                              detail=f"stop at {edge} {position_m:g} m: SUMO holds it there")
                del state.stops[vid]
                state.stopping.add(vid)
                continue
            place = self._last_free_place(vid, distance, within)
            if place is not None:  # the place behind the vehicle standing in its stop
                state.stop_leaders[vid], distance = place
            slots.append(slot)
            distances.append(distance)
        return slots, distances

    def _last_free_place(self, vid: str, distance_m: float,
                         stretch_m: float) -> tuple[str, float] | None:
        """(id, distance in m) of the vehicle standing in the CAV's own stop ahead of it
        and of the place behind it, its minGap short (SUMO's getLeader gap), where SUMO
        holds a second vehicle at a bus stop (its last free place); None if there is none.
        The CAV brakes for that place as for its stop, and its laws do not follow the
        standing vehicle (``mask_stop_leaders``): followed, the CTG law crept up to it
        (measured: a bus 7.5 m short of its place still at 0.5 m/s after 15 s, its stop
        made only after the first bus had left, 21 s later than SUMO's own bus)."""
        if stretch_m <= STOP_HANDOVER_M:  # a plain stop: one vehicle's place
            return None
        leader, gap_m = self.adapter.leaders([vid], distance_m)[0]
        if not leader or not (distance_m - stretch_m <= gap_m < distance_m):
            return None  # none ahead in the stop, or its place is short of the stretch
        if self.adapter.speed_and_length(leader)[0] > STOP_STANDING_MPS:
            return None  # still moving: followed by the laws as any vehicle
        return leader, gap_m

    def mask_stop_leaders(self, state, leader_ids: tuple, ahead: np.ndarray) -> None:
        """No vehicle ahead (-1 in ``ahead``, SUMO's leaders of ``state.cav_ids``) of a
        CAV whose leader stands in its stop (``_last_free_place``): a free head that
        brakes for the place behind it."""
        index = {vid: j for j, vid in enumerate(state.cav_ids) if vid in state.stop_leaders}
        for vid, j in index.items():
            if vid in state.stops and leader_ids[j] == state.stop_leaders[vid]:
                ahead[j] = -1

    def _red_lights(self, state, slots: list, distances: list) -> tuple[list, list]:
        """Controlled CAVs facing a red light (or a yellow one they can stop for at
        YELLOW_STOP_DECEL_MPS2) brake for its stop line as for a stop (``_approach_stops``);
        a green light ends it. SUMO's own red-light braking (speed mode 25) comes late, at
        the vehicle's full deceleration, and a platoon's followers then brake harder still
        (measured: 4.5 and 6.0 m/s^2)."""
        fleet = state.fleet
        taken = dict(zip(slots, distances, strict=True))
        self._refresh_controlled(state)  # without the CAVs released this step
        lights = self.adapter.next_lights(state.controlled_ids)
        for slot, ahead in zip(state.controlled_slots.tolist(), lights, strict=True):
            if not ahead or ahead[0][3] not in RED_OR_YELLOW:
                continue
            distance = float(ahead[0][2]) - LIGHT_HALT_SHORT_M
            v = float(fleet.speed_mps[slot])
            if ahead[0][3] in "yY" and v * v / (2.0 * max(distance, 0.1)) > YELLOW_STOP_DECEL_MPS2:
                continue  # too close to stop comfortably: it goes through on yellow
            taken[slot] = min(distance, taken.get(slot, np.inf))
        return list(taken), list(taken.values())

    def _resume_after_stop(self, state, vid: str, events,
                           t: float) -> None:
        """The stop ended: the vehicle is a CAV again (and its next stop is looked up)."""
        state.stopping.discard(vid)
        fleet = state.fleet
        if vid in fleet.slot_of:
            if fleet.is_cav[fleet.slot_of[vid]]:
                return
            self._release(state, vid, events, t)  # its slot as a vehicle others followed
        params = state.plan.cav_params(vid, self.adapter.vehicle_type(vid))
        if params is not None:
            self._admit(state, vid, params)
