"""The fleet's communication: each receiver's links (comm/fleet_links.py) opened and
closed as its role changes, a step of every link, the sensor-only law propagated down a
platoon from a vehicle whose links turned stale, and the ``degraded`` / ``recovered``
events the engine writes to platoons.csv.

A part of ``Fleet`` (core/fleet.py; a mixin over the fleet's slots and roles). Only used
when the scenario has a link model (``Fleet.comm`` not None).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from sumo_platoon.comm.fleet_links import CommEvent
from sumo_platoon.comm.surface import communicated_terms
from sumo_platoon.core.formation import role_of
from sumo_platoon.core.roles import row_layout

if TYPE_CHECKING:
    from sumo_platoon.core.roles import RowSpec


class FleetComm:
    """The links of the fleet's CAVs (see the module)."""

    def take_comm_events(self) -> list[CommEvent]:
        """The ``degraded`` / ``recovered`` events since the last call (the engine's
        platoons.csv rows), handed over once."""
        events = self.comm_events
        if events:
            self.comm_events = []
        return events

    def silence(self, slots) -> None:
        """The senders silent this step (scripted outages): those ``slots``, no others."""
        muted = self.comm.muted
        muted[:] = False
        muted[slots] = True

    def _update_links(self, slot: int) -> dict[int, int]:
        """The slot's links as receiver: one per sender its nominal role reads a message
        from (``communicated_terms``), opened and closed as that role changes."""
        nominal = self.nominal_role(slot)
        senders = []
        if nominal is not None:
            spec, targets, _ = nominal
            layout = row_layout(spec, self.step_s, self.interpolate)
            comm = communicated_terms(layout.target, layout.quantity, spec.law,
                                      leader_is_predecessor=len(targets) > 2
                                      and targets[2] == targets[1])
            wanted = sorted({int(t) for t in layout.target[comm]})
            senders = sorted(int(targets[t]) for t in wanted)
            anchors = {int(targets[t]): float(nominal[2][t]) for t in wanted}
            return self.comm.set_links(slot, senders, anchors)
        return self.comm.set_links(slot, senders)

    @staticmethod
    def _term_links(spec: RowSpec, targets, layout, links: dict[int, int]) -> np.ndarray:
        comm = communicated_terms(layout.target, layout.quantity, spec.law,
                                  leader_is_predecessor=len(targets) > 2
                                  and targets[2] == targets[1])
        by_target = np.array([links.get(int(t), -1) for t in targets], dtype=np.intp)
        return np.where(comm, by_target[layout.target], -1)

    def _members_in_order(self, platoons: set[int]) -> dict[int, list[int]]:
        place, members = self.formation.place, self.formation.members
        return {pid: sorted(members.get(pid, ()), key=lambda s: place[s].member)
                for pid in platoons}

    def _propagate(self, slots) -> list[int]:
        """The sensor-only law is in effect for a CAV whose own links are stale and for
        every CAV behind it in its platoon (``comm.degrade.propagate_down``: followed
        nominally, a degraded vehicle's wider gap drives the CS leader term into it);
        returns the slots whose mode in effect changed."""
        comm, place = self.comm, self.formation.place
        platoons = {place[s].platoon for s in slots if s in place}
        changed = []
        for members in self._members_in_order(platoons).values():
            ahead = False
            for s in members:
                ahead = ahead or bool(comm.own[s])
                if ahead != bool(comm.effective[s]):
                    comm.effective[s] = ahead
                    changed.append(s)
        outside = [s for s in slots if s not in place and comm.effective[s]]
        comm.effective[outside] = False
        return changed + outside

    def _comm_step(self) -> None:
        """Every link one step on; a receiver whose own links turned stale, or were fresh
        for ``recovery_s``, re-plans its platoon (its mode and those of the CAVs behind)."""
        comm = self.comm
        entered, recovered = comm.advance(self.odometer_m)
        if entered.any() or recovered.any():
            own_changed = np.flatnonzero(entered | recovered).tolist()
            place = self.formation.place
            platoons = {place[s].platoon for s in own_changed if s in place}
            members = [s for m in self._members_in_order(platoons).values() for s in m]
            self._replan(members)  # logs the modes that changed
        self.degraded_steps += int(np.count_nonzero(comm.effective[self._controlled_slots]))
        self.controlled_steps += self._controlled_slots.size

    def _log_modes(self, slots: list[int]) -> None:
        """A ``degraded`` / ``recovered`` event per slot whose mode in effect changed
        (a receiver's own links, or a change of who is ahead of it in its platoon)."""
        comm = self.comm
        for s in slots:
            p = self.formation.place.get(s)
            if p is None or s not in self._roles:
                continue
            if comm.effective[s]:
                cause = "own links" if comm.own[s] else "behind a degraded vehicle"
                spec = self._roles[s][0]
                detail = f"{cause}: {comm.describe_links(s, self.ids)}"
                if spec.law == "ctg" and spec.time_gap_s:
                    detail += f"; sensor-only CTG, time gap {spec.time_gap_s[0]:.4g} s"
            else:
                detail = f"fresh: {comm.describe_links(s, self.ids)}"
            self.comm_events.append(CommEvent(s, "degraded" if comm.effective[s] else "recovered",
                                              p.platoon, p.member, role_of(p), detail))
