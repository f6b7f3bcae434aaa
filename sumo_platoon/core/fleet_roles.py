"""The fleet's roles: the law each CAV runs now (its nominal role from the platoon's
spacing policy, ``PlatoonParams.member_law``, or the sensor-only CTG law while its links
are stale), its targets and anchors, and the re-plan that lays a changed role out as the
slot controller's column and starts its transition.

A part of ``Fleet`` (core/fleet.py; a mixin over the fleet's slots, formation and
controller). A role is (spec, target slots, anchors in m): spec the law's gains and
delays (core/roles.py), targets the slot itself then the vehicles its law reads, anchors
the front-to-front distance to each minus the odometer difference (sums of links along
the platoon).
"""

from __future__ import annotations

import functools

import numpy as np

from sumo_platoon.comm.fleet_links import degraded_time_gap_s
from sumo_platoon.core.formation import NO_VEHICLE, Place
from sumo_platoon.core.history import delay_in_steps
from sumo_platoon.core.roles import (
    RowSpec,
    cruise_spec,
    cs_spec,
    ctg_spec,
    row_layout,
    sensor_only_spec,
)
from sumo_platoon.params import PlatoonParams


@functools.lru_cache(maxsize=256)
def _delay_steps(delay_s: tuple[float, ...], step_s: float, interpolate: bool) -> list[float]:
    """A role's delays in steps (``delay_in_steps``), once per distinct role."""
    return delay_in_steps(delay_s, step_s, interpolate).tolist()


class FleetRoles:
    """Who runs which law, and its column and transition when that changes (see the
    module)."""

    def _chain(self, slot: int, place: Place, count: int) -> list[int]:
        """Up to ``count`` vehicles ahead of ``slot`` along its platoon, then its exogenous
        (beyond the vehicle directly ahead only if it broadcasts: radar sees one vehicle)."""
        out, s = [], slot
        while len(out) < count:
            s = int(self.ahead[s]) if self.is_cav[s] else NO_VEHICLE
            if s == NO_VEHICLE or (s == place.exogenous and out and not self._broadcasts(s)):
                break
            out.append(s)
            if s == place.exogenous or s == place.head and place.exogenous == NO_VEHICLE:
                break
        return out

    def _broadcasts(self, slot: int) -> bool:
        """A vehicle whose state others receive by radio: a CAV or a communicating one."""
        return slot != NO_VEHICLE and bool(self.is_cav[slot] or self.communicates[slot])

    def _weight(self, target: int, place: Place, params: PlatoonParams) -> float:
        if self.is_cav[target] and target != place.exogenous:
            return 1.0
        known = params.exogenous_acceleration_known
        return 1.0 if (known and (self.communicates[target] or self.is_cav[target])) else 0.0

    def role(self, slot: int) -> tuple[RowSpec, tuple[int, ...], tuple[float, ...]] | None:
        """(spec, target slots, anchors in m) of a CAV's law now, or None (SUMO drives it):
        its nominal role, or the sensor-only CTG law while it (or a vehicle ahead of it in
        its platoon) is degraded."""
        nominal = self.nominal_role(slot)
        if nominal is None or self.comm is None or not self.comm.effective[slot]:
            return nominal
        return self._sensor_only_role(slot, nominal)

    def _sensor_only_role(self, slot: int, nominal):
        """The degraded law: Eq. 6 on the predecessor's sensed position and speed (no
        communicated acceleration: accel weight 0), the CTG gains of the vehicle's own
        vType, and the smallest string-stable time gap of that law plus the margin."""
        spec, targets, anchors = nominal
        if spec.law == "cruise":
            return nominal
        params, comm = self.params[slot], self.comm.params
        h = degraded_time_gap_s(params.ctg, params.vehicle.actuation_lag_s,
                                comm.degraded_gap_margin_s, comm.degraded_time_gap_s)
        pred = targets[1]
        return (sensor_only_spec(params, h, float(self.length_m[pred])), (slot, pred),
                (0.0, anchors[1]))

    def nominal_role(self, slot: int) -> tuple[RowSpec, tuple[int, ...], tuple[float, ...]] | None:
        """The role the platoon's laws give a CAV with perfect communication."""
        place = self.formation.place.get(slot)
        if place is None:
            return None
        params = self.params[slot]
        ring = (place.member == 1 and place.exogenous != NO_VEHICLE
                and getattr(self.formation.place.get(place.exogenous), "platoon", None)
                == place.platoon)
        if ring:  # a ring of CAVs: the head would follow its own tail; it holds its speed
            if np.isfinite(self.max_speed[slot]):
                return cruise_spec(params, float(self.max_speed[slot])), (slot,), (0.0,)
            return None
        if place.member == 1 and place.exogenous == NO_VEHICLE:
            if self.free_road == "sumo" or not np.isfinite(self.max_speed[slot]):
                return None
            return cruise_spec(params, float(self.max_speed[slot])), (slot,), (0.0,)
        law = params.member_law(place.member)
        if law.law == "ctg":
            chain = self._chain(slot, place, law.predecessors)
            if not chain:
                return None
            spec = ctg_spec(params, place.member, tuple(float(self.length_m[t]) for t in chain),
                            tuple(self._weight(t, place, params) for t in chain))
            return spec, (slot, *chain), self._anchors(slot, chain)
        lead_member = law.leader
        if lead_member == 0 and place.member > 1 and not self._broadcasts(place.exogenous):
            # a follower knows the exogenous vehicle only by its broadcast: behind a human
            # (no radio), several vehicles ahead, its leader is the platoon's head
            lead_member = 1
        leader_hops = place.member - lead_member
        chain = self._chain(slot, place, leader_hops)
        if len(chain) < leader_hops:
            return None
        pred, leader = chain[0], chain[-1]
        spec = cs_spec(params, float(self.length_m[pred]),
                       tuple(float(self.length_m[t]) for t in chain),
                       self._weight(pred, place, params), self._weight(leader, place, params))
        anchors = self._anchors(slot, chain)
        return spec, (slot, pred, leader), (anchors[0], anchors[1], anchors[-1])

    def _anchors(self, slot: int, chain: list[int]) -> tuple[float, ...]:
        """Front-to-front distance to each target minus the odometer difference."""
        out, total, s = [0.0], 0.0, slot
        for t in chain:
            total += float(self.link_m[s])
            out.append(total)
            s = t
        return tuple(out)

    def _replan(self, slots: list[int]) -> None:
        started = []
        modes_changed: list[int] = []
        if self.comm is not None:
            modes_changed = self._propagate(slots)
        for slot in slots:
            if slot not in self.params:
                continue
            links = self._update_links(slot) if self.comm is not None else None
            role = self.role(slot)
            if role == self._roles.get(slot):
                continue
            was_controlled = bool(self.is_controlled[slot])
            if role is None:
                self._is_cruising[slot] = False
                self._roles.pop(slot, None)
                self.controller.clear(slot)
                self.transitions.end(np.array([slot]))
                self.is_controlled[slot] = False
                if was_controlled:
                    self.freed.append(slot)
                continue
            spec, targets, anchors = role
            # a follower may exceed its own top speed a little (simpla's follower
            # speedFactor): behind a head at the road's limit a gap closes only so
            member = self.formation.place[slot].member
            self._top_speed_factor[slot] = (
                self.transitions.params.catch_up_speed_factor if member > 1 else 1.0)
            layout = row_layout(spec, self.step_s, self.interpolate)
            term_links = None
            if links is not None:
                term_links = self._term_links(spec, targets, layout, links)
            self.controller.assign(slot, layout, np.array(targets), np.array(anchors),
                                   term_links)
            self._roles[slot] = role
            self._is_cruising[slot] = spec.law == "cruise"
            self.is_controlled[slot] = True
            if not was_controlled:
                self.taken.append(slot)
            started.append(slot)  # the transition decides by the new error whether it acts
        self._derive_controlled()
        self.controlled_changed = True
        # a degradation re-plans inside step(), after observe() re-planned: keep both
        self._new_roles = np.union1d(self._new_roles, np.array(started, dtype=np.intp))
        if modes_changed:
            self._log_modes(modes_changed)

    def _begin_transitions(self, slots: np.ndarray) -> None:
        """Each new role's spacing errors to its targets, now (the history holds this step):
        the roles' targets laid end to end, so that the look-ups and the errors are one
        numpy pass for every slot re-planned together (element for element the same sums)."""
        begun, cruising, ends = [], [], []
        targets, delays, anchors, spacing_m, time_gap_s, owners, ctg = [], [], [], [], [], [], []
        for slot in slots.tolist():
            spec, role_targets, role_anchors = self._roles[slot]
            if spec.law == "cruise":
                cruising.append(slot)
                continue
            begun.append(slot)
            n = len(role_targets) - 1
            targets += role_targets[1:]
            anchors += role_anchors[1:]
            delays += _delay_steps(spec.delay_s, self.step_s, self.interpolate)
            spacing_m += spec.spacing_m
            time_gap_s += spec.time_gap_s
            owners += [slot] * n
            ctg += [spec.law == "ctg"] * n
            ends.append(len(owners))
        if cruising:
            self.transitions.end(np.array(cruising, dtype=np.intp))
        if not begun:
            return
        owner = np.array(owners, dtype=np.intp)
        pos = self.history.positions_at(np.array(targets, dtype=np.intp), np.array(delays))
        # CTG: the same own-speed time gap the law uses; CS: none
        errors = (pos + np.array(anchors) - self.odometer_m[owner] - np.array(spacing_m)
                  - np.array(time_gap_s) * self.speed_mps[owner])
        # too far back (a positive error) is not hidden from a CTG law: it closes in at its
        # own pace, within the limiter's accel and jerk (overdamped: with the presets' gains
        # its poles are real), instead of at the hidden gap's 2 m/s, which held a head
        # formed 90 m back at its predecessor's speed for 36 s
        is_ctg = np.array(ctg)
        errors[is_ctg] = np.minimum(errors[is_ctg], 0.0)
        per_slot = [errors[a:b] for a, b in zip([0, *ends[:-1]], ends, strict=True)]
        layouts = [row_layout(self._roles[s][0], self.step_s, self.interpolate) for s in begun]
        self.transitions.begin_many(begun, per_slot, [layout.gap_sensitivity for layout in layouts],
                                    self._accel[begun].tolist())

    def _derive_controlled(self) -> None:
        """The slot lists the step works on, from the per-slot flags: every controlled
        slot, those with a top speed, those under the cruise law."""
        ctrl = self._controlled_slots = np.flatnonzero(self.is_controlled)
        self._told_sumo = np.empty(ctrl.size)  # the step's speeds for SUMO, in ctrl's order
        self._capped = ctrl[np.isfinite(self.max_speed[ctrl])]
        self._cruising = ctrl[self._is_cruising[ctrl]]
