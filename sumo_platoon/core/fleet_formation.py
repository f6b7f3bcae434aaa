"""The fleet's view of the road: who is ahead of each CAV (``observe``, from what SUMO
reports), the links re-measured where they drift, the formation (core/formation.py)
updated and the roles that changed re-planned; and the callbacks by which the formation
asks the fleet whether a CAV may join the platoon ahead.

A part of ``Fleet`` (core/fleet.py; a mixin over the fleet's slots and formation).
"""

from __future__ import annotations

import numpy as np

from sumo_platoon.core.formation import NO_VEHICLE, Event

# a link that moved more than this is measured again (two routes meeting at a merge, a
# junction's internal lanes): 1 cm of spacing error is nothing a law notices
LINK_DRIFT_TOLERANCE_M = 0.01
# A CAV joins the platoon ahead only within d + JOIN_TIME_GAP_S x speed + JOIN_STANDSTILL_M
# of its tail (bumper to bumper; d its own standstill gap); farther back it heads a platoon
# of its own and approaches under its head's CTG law at its own pace (simpla's catch-up,
# Plexe's ACC approach). Joined 90 m back, a follower closed the gap only at the
# transitions' 2 m/s and, behind a head slowed in a roundabout, drove its whole approach at
# that head's pace: CAV trips 21 % longer than SUMO's CACC there. Every head law's
# equilibrium, d + h v with h <= 1.4 s, lies inside, so an approaching head always joins.
JOIN_TIME_GAP_S = 2.0
JOIN_STANDSTILL_M = 10.0


class FleetFormation:
    """Observation and formation callbacks (see the module)."""

    # -- the formation's callbacks (core/formation.py asks them) -----------------------
    def _is_cav(self, slot: int) -> bool:
        return slot != NO_VEHICLE and bool(self.is_cav[slot])

    def _compatible(self, slot: int, ahead: int) -> bool:
        a, b = self.params.get(slot), self.params.get(ahead)
        if a is None or b is None or a.system != b.system:
            return False
        if self.max_decel[slot] < self.max_decel[ahead] - 1e-9:
            return False  # a weaker braker does not close to a platoon gap behind a stronger one
        return a.system != "ctg" or a.predecessors == b.predecessors

    def _close_enough(self, slot: int, ahead: int) -> bool:
        """Near enough to the vehicle ahead to join its platoon now (an unknown link, as at
        the corridor's insertion in formation, counts as near)."""
        gap = float(self._bumper_gap_m(np.array([slot]), np.array([ahead]))[0])
        return not gap > float(self._join_gap_m(np.array([slot]), np.array([ahead]))[0])

    def _join_gap_m(self, slots: np.ndarray, ahead: np.ndarray) -> np.ndarray:
        """The bumper gap within which ``slots`` join the platoon of the vehicles ahead."""
        standstill = np.array([self.params[int(s)].vehicle.standstill_gap_m for s in slots])
        speed = np.maximum(self.speed_mps[slots], self.speed_mps[ahead])
        return standstill + JOIN_TIME_GAP_S * speed + JOIN_STANDSTILL_M

    def _max_size(self, head: int) -> int:
        return self.params[head].size

    # -- who is ahead, as SUMO reports it ----------------------------------------------
    def observe(self, cav_slots: np.ndarray, ahead: np.ndarray,
                front_to_front_m: np.ndarray) -> tuple[list[Event], list[int]]:
        """The vehicle ahead of each CAV (slot, ``NO_VEHICLE`` when none is in range) and
        the front-to-front distance to it; re-forms and re-plans what changed. Returns the
        events and the non-members no CAV has ahead any more (the engine may let them go)."""
        events: list[Event] = []
        # one compiled call (core/step_kernels.py): NaN links where nothing is ahead
        link, moved = np.empty(cav_slots.size), np.empty(cav_slots.size, dtype=np.bool_)
        n_moved = self._kernels.links_moved(cav_slots, ahead, front_to_front_m,
                                            self.odometer_m, self.link_m, self.ahead,
                                            LINK_DRIFT_TOLERANCE_M, link, moved)
        near = self._now_near()
        if not n_moved and not self._unplaced and not near:  # the usual step
            return events, []
        changed = moved.nonzero()[0]
        slots = cav_slots[changed]
        old_ahead = self.ahead[slots].copy()
        self.ahead[slots] = ahead[changed]
        self.link_m[slots] = link[changed]
        new_ahead = {int(s): int(a) for s, a in zip(slots, ahead[changed], strict=True)}
        for s in self._unplaced:
            new_ahead.setdefault(s, int(self.ahead[s]))
        self._unplaced.clear()
        events += self.formation.update(new_ahead)
        near = [s for s in near if s in self.formation.waiting]  # update may have settled them
        if near:
            events += self.formation.resettle(near)
        replan = set(self.formation.changed) | {int(s) for s in slots}
        self.formation.changed.clear()
        touched = {self.formation.place[s].platoon for s in replan if s in self.formation.place}
        for platoon in touched:
            replan |= self.formation.members.get(platoon, set())
        self._replan(sorted(replan))
        orphans = [int(a) for a in set(old_ahead.tolist()) - {NO_VEHICLE}
                   if not self.is_cav[a] and not self.formation.followers.get(int(a))]
        return events, orphans

    def _now_near(self) -> list[int]:
        """The CAVs waiting to join the platoon ahead that are near enough now."""
        waiting = self.formation.waiting
        if not waiting:
            return []
        slots = np.fromiter(waiting, dtype=np.intp, count=len(waiting))
        ahead = self.ahead[slots]
        known = ahead >= 0
        slots, ahead = slots[known], ahead[known]
        gap = self._bumper_gap_m(slots, ahead)
        return slots[~(gap > self._join_gap_m(slots, ahead))].tolist()
