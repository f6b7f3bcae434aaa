"""The fleet: vehicles that come and go, in slots, and the laws that drive them.

Every vehicle the engine looks at has a slot: the CAVs (members of platoons formed on the
road) and the non-members whose state a law reads (a human driver or a profile leader
ahead of a platoon head). Per slot the fleet keeps the sensed odometer and speed, the
state history, the controller column and the transition state; slots are reused when
vehicles leave and the arrays double when they run out, so nothing grows with the run.

Positions are odometers (distance driven since departure, along the route). A law sees
positions only as differences, so each CAV keeps one *link*: the front-to-front distance
to the vehicle ahead minus their odometer difference, measured when that vehicle became
its vehicle ahead (SUMO's leader gap + the follower's minGap + the leader's length) and
re-measured whenever it drifts (two routes that meet at a merge). A role's anchors to its
targets are sums of links along the platoon, folded into the column's constant.

    step:  observe (vehicles ahead -> formation -> re-plan the columns that changed)
        -> decide (history push, controller, transitions, limits, actuation lag)

The fleet imports nothing of SUMO; the engine feeds it.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from sumo_platoon.core.control import SlotController
from sumo_platoon.core.formation import NO_VEHICLE, Event, Formation, Place, role_of
from sumo_platoon.core.history import StateHistory
from sumo_platoon.core.roles import RowSpec, cs_spec, ctg_spec, law_of_member, row_layout
from sumo_platoon.core.transition import TransitionParams, Transitions
from sumo_platoon.core.vehicle import LagMethod, lag_factor
from sumo_platoon.errors import NumericsError
from sumo_platoon.params import PlatoonParams

LINK_DRIFT_TOLERANCE_M = 1e-6  # a link that moved more than this is measured again


@dataclass(frozen=True)
class VehicleInfo:
    """What the fleet must know of a vehicle when it gets a slot (from its vType)."""

    length_m: float
    min_gap_m: float = 0.0
    max_accel_mps2: float = np.inf
    max_decel_mps2: float = np.inf
    communicates: bool = False  # non-members: broadcasts its acceleration (a profile leader)


@dataclass
class FleetStep:
    """This step's decisions, over the fleet's slots (arrays reused by the next step)."""

    accel_mps2: np.ndarray
    command_mps2: np.ndarray
    spacing_error_m: np.ndarray
    next_speed_mps: np.ndarray
    controlled: np.ndarray  # slots whose next speed the engine sets
    events: list[Event] = field(default_factory=list)


class Fleet:
    def __init__(self, step_s: float, lag_method: LagMethod = "zoh", interpolate: bool = False,
                 max_delay_s: float = 1.0, transition: TransitionParams | None = None,
                 capacity: int = 64):
        self.step_s = float(step_s)
        self.lag_method = lag_method
        self.interpolate = bool(interpolate)
        self.history = StateHistory(capacity, max_delay_s, step_s, interpolate)
        self.history.fill_steady(np.zeros(capacity), np.zeros(capacity))
        self.controller = SlotController(self.history)
        self.transitions = Transitions(capacity, step_s, transition)
        self.formation = Formation(self._compatible, self._max_size, self._is_cav)
        self.capacity = 0
        self._free: list[int] = []
        self.ids: list[str | None] = []
        self.slot_of: dict[str, int] = {}
        self.params: dict[int, PlatoonParams] = {}  # CAV slots only
        self._roles: dict[int, tuple] = {}  # slot -> (spec, targets, anchors) it runs
        self._pending_events: list[Event] = []  # from releases, reported by the next observe
        self._unplaced: set[int] = set()  # CAVs admitted since the last observe
        self._new_roles = np.zeros(0, dtype=np.intp)
        self.taken: list[int] = []  # slots the engine must take from SUMO / give back
        self.freed: list[int] = []
        self.controlled_changed = False
        self.id_array = np.array([], dtype=object)  # ids by slot, for logs (the engine's)
        self._resize(capacity)
        self.steps = 0

    # -- slots ------------------------------------------------------------------------
    def _resize(self, capacity: int) -> None:
        def grown(a: np.ndarray | None, fill, dtype=float) -> np.ndarray:
            out = np.full(capacity, fill, dtype=dtype)
            if a is not None:
                out[: a.size] = a
            return out

        old = self.capacity
        g = getattr
        self.odometer_m = grown(g(self, "odometer_m", None), 0.0)
        self.speed_mps = grown(g(self, "speed_mps", None), 0.0)
        self.link_m = grown(g(self, "link_m", None), np.nan)
        self.ahead = grown(g(self, "ahead", None), NO_VEHICLE, np.intp)
        self.length_m = grown(g(self, "length_m", None), 0.0)
        self.min_gap_m = grown(g(self, "min_gap_m", None), 0.0)
        self.max_accel = grown(g(self, "max_accel", None), np.inf)
        self.max_decel = grown(g(self, "max_decel", None), np.inf)
        self.communicates = grown(g(self, "communicates", None), False, bool)
        self.is_cav = grown(g(self, "is_cav", None), False, bool)
        self.is_controlled = grown(g(self, "is_controlled", None), False, bool)
        self._accel_to_speed = grown(g(self, "_accel_to_speed", None), 0.0)
        self._command_to_speed = grown(g(self, "_command_to_speed", None), 0.0)
        self._prev_speed = grown(g(self, "_prev_speed", None), 0.0)
        self._accel = np.zeros(capacity)
        self._next = np.full(capacity, np.nan)
        self._part = np.zeros(capacity)
        self._controlled_slots = np.flatnonzero(self.is_controlled)
        self.ids.extend([None] * (capacity - old))
        self._free.extend(range(capacity - 1, old - 1, -1))
        if old:
            self.history.resize(capacity)
            self.controller.grow()
            self.transitions.resize(capacity)
        self.capacity = capacity

    def _take_slot(self, vehicle_id: str, info: VehicleInfo, speed_mps: float,
                   odometer_m: float) -> int:
        if not self._free:
            self._resize(2 * self.capacity)
        slot = self._free.pop()
        self.ids[slot] = vehicle_id
        self.slot_of[vehicle_id] = slot
        self.length_m[slot] = info.length_m
        self.min_gap_m[slot] = info.min_gap_m
        self.max_accel[slot] = info.max_accel_mps2
        self.max_decel[slot] = info.max_decel_mps2
        self.communicates[slot] = info.communicates
        self.odometer_m[slot] = odometer_m
        self.speed_mps[slot] = speed_mps
        self._prev_speed[slot] = speed_mps
        self.link_m[slot] = np.nan
        self.ahead[slot] = NO_VEHICLE
        s = np.array([slot])
        self.history.fill_steady_columns(s, np.array([odometer_m]), np.array([speed_mps]))
        self.controller.clear(slot)
        self.transitions.end(s)
        decel = info.max_decel_mps2 if np.isfinite(info.max_decel_mps2) else None
        if decel is not None:
            self.transitions.max_decel_mps2[slot] = min(decel, 1e9)
        return slot

    def admit_cav(self, vehicle_id: str, params: PlatoonParams, info: VehicleInfo,
                  speed_mps: float, odometer_m: float) -> int:
        slot = self._take_slot(vehicle_id, info, speed_mps, odometer_m)
        self.is_cav[slot] = True
        self.params[slot] = params
        self._unplaced.add(slot)
        alpha = float(lag_factor(params.vehicle.actuation_lag_s, self.step_s, self.lag_method))
        self._accel_to_speed[slot] = self.step_s * alpha
        self._command_to_speed[slot] = self.step_s * (1.0 - alpha)
        return slot

    def admit_other(self, vehicle_id: str, info: VehicleInfo, speed_mps: float,
                    odometer_m: float) -> int:
        return self._take_slot(vehicle_id, info, speed_mps, odometer_m)

    def release(self, vehicle_id: str) -> list[Event]:
        """A vehicle out of the fleet (arrived, teleported, parked, out of control)."""
        slot = self.slot_of.pop(vehicle_id, None)
        if slot is None:
            return []
        if self.is_cav[slot]:
            events = self.formation.remove(slot)
        else:
            events = self.formation.forget_vehicle(slot)
        self._unplaced.discard(slot)
        self.is_cav[slot] = False
        self.is_controlled[slot] = False
        self._controlled_slots = np.flatnonzero(self.is_controlled)
        self.controlled_changed = True
        self.params.pop(slot, None)
        self._roles.pop(slot, None)
        self.controller.clear(slot)
        self.transitions.end(np.array([slot]))
        self.ids[slot] = None
        self._free.append(slot)
        self._pending_events.extend(events)
        return events

    # -- formation callbacks ----------------------------------------------------------
    def _is_cav(self, slot: int) -> bool:
        return slot != NO_VEHICLE and bool(self.is_cav[slot])

    def _compatible(self, slot: int, ahead: int) -> bool:
        a, b = self.params.get(slot), self.params.get(ahead)
        if a is None or b is None or a.system != b.system:
            return False
        return a.system != "ctg" or a.predecessors == b.predecessors

    def _max_size(self, head: int) -> int:
        return self.params[head].size

    # -- the state SUMO reports -------------------------------------------------------
    def tracked(self) -> tuple[list[str], np.ndarray]:
        """Ids and slots of every vehicle with a slot (for sensing)."""
        slots = np.array(sorted(self.slot_of.values()), dtype=np.intp)
        return [self.ids[s] for s in slots], slots

    def observe(self, cav_slots: np.ndarray, ahead: np.ndarray,
                front_to_front_m: np.ndarray) -> tuple[list[Event], list[int]]:
        """The vehicle ahead of each CAV (slot, ``NO_VEHICLE`` when none is in range) and
        the front-to-front distance to it; re-forms and re-plans what changed. Returns the
        events and the non-members no CAV has ahead any more (the engine may let them go)."""
        events, self._pending_events = self._pending_events, []
        with np.errstate(invalid="ignore"):
            link = front_to_front_m - (self.odometer_m[ahead] - self.odometer_m[cav_slots])
            link[ahead == NO_VEHICLE] = np.nan
            moved = ~(np.abs(link - self.link_m[cav_slots]) <= LINK_DRIFT_TOLERANCE_M)
        moved &= ahead != NO_VEHICLE
        other = ahead != self.ahead[cav_slots]
        changed = np.flatnonzero(other | moved)
        if changed.size == 0 and not self._unplaced:
            return events, []
        slots = cav_slots[changed]
        old_ahead = self.ahead[slots].copy()
        self.ahead[slots] = ahead[changed]
        self.link_m[slots] = link[changed]
        new_ahead = {int(s): int(a) for s, a in zip(slots, ahead[changed], strict=True)}
        for s in self._unplaced:
            new_ahead.setdefault(s, int(self.ahead[s]))
        self._unplaced.clear()
        events += self.formation.update(new_ahead)
        replan = set(self.formation.changed) | {int(s) for s in slots}
        self.formation.changed.clear()
        touched = {self.formation.place[s].platoon for s in replan if s in self.formation.place}
        if touched:
            replan |= {s for s, p in self.formation.place.items() if p.platoon in touched}
        self._replan(sorted(replan))
        orphans = [int(a) for a in set(old_ahead.tolist()) - {NO_VEHICLE}
                   if not self.is_cav[a] and not self.formation.followers.get(int(a))]
        return events, orphans

    # -- roles ------------------------------------------------------------------------
    def _chain(self, slot: int, place: Place, count: int) -> list[int]:
        """Up to ``count`` vehicles ahead of ``slot`` along its platoon, then its exogenous."""
        out, s = [], slot
        while len(out) < count:
            s = int(self.ahead[s]) if self.is_cav[s] else NO_VEHICLE
            if s == NO_VEHICLE:
                break
            out.append(s)
            if s == place.exogenous or s == place.head and place.exogenous == NO_VEHICLE:
                break
        return out

    def _weight(self, target: int, place: Place, params: PlatoonParams) -> float:
        if self.is_cav[target] and target != place.exogenous:
            return 1.0
        known = params.exogenous_acceleration_known
        return 1.0 if (known and (self.communicates[target] or self.is_cav[target])) else 0.0

    def role(self, slot: int) -> tuple[RowSpec, tuple[int, ...], tuple[float, ...]] | None:
        """(spec, target slots, anchors in m) of a CAV's law now, or None (SUMO drives it)."""
        place = self.formation.place.get(slot)
        if place is None or (place.member == 1 and place.exogenous == NO_VEHICLE):
            return None
        params = self.params[slot]
        law = law_of_member(params, place.member)
        if law == "ctg":
            r = params.predecessors if params.system == "ctg" else 1
            chain = self._chain(slot, place, min(r, place.member))
            if not chain:
                return None
            spec = ctg_spec(params, place.member, tuple(float(self.length_m[t]) for t in chain),
                            tuple(self._weight(t, place, params) for t in chain))
            return spec, (slot, *chain), self._anchors(slot, chain)
        if place.member == 1:
            leader_hops = 1
        elif params.system == "hybrid" or params.cs_leader == "first" \
                or place.exogenous == NO_VEHICLE:
            leader_hops = place.member - 1
        else:
            leader_hops = place.member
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
        for slot in slots:
            if slot not in self.params:
                continue
            role = self.role(slot)
            if role == self._roles.get(slot):
                continue
            was_controlled = bool(self.is_controlled[slot])
            if role is None:
                self._roles.pop(slot, None)
                self.controller.clear(slot)
                self.transitions.end(np.array([slot]))
                self.is_controlled[slot] = False
                if was_controlled:
                    self.freed.append(slot)
                continue
            spec, targets, anchors = role
            layout = row_layout(spec, self.step_s, self.interpolate)
            self.controller.assign(slot, layout, np.array(targets), np.array(anchors))
            self._roles[slot] = role
            self.is_controlled[slot] = True
            if not was_controlled:
                self.taken.append(slot)
            started.append(slot)  # the transition decides by the new error whether it acts
        self._controlled_slots = np.flatnonzero(self.is_controlled)
        self.controlled_changed = True
        self._new_roles = np.array(started, dtype=np.intp)

    # -- decide -----------------------------------------------------------------------
    def step(self) -> FleetStep:
        """Remember this step's state, then the command and next speed of every controlled
        slot (the engine has set ``odometer_m`` and ``speed_mps`` of every tracked slot)."""
        speed = self.speed_mps
        np.subtract(speed, self._prev_speed, out=self._accel)
        self._accel /= self.step_s
        self.history.push(self.odometer_m, speed, self._accel)
        command, error = self.controller()
        new_roles = self._new_roles
        if new_roles.size:
            self.transitions.begin(new_roles, error[new_roles], self._accel[new_roles])
            self._new_roles = new_roles[:0]
        self.transitions.apply(command, error, self.controller.gap_sensitivity)
        np.clip(command, -self.max_decel, self.max_accel, out=command)
        nxt = self._next
        np.multiply(self._accel_to_speed, self._accel, out=nxt)
        np.multiply(self._command_to_speed, command, out=self._part)
        nxt += self._part
        nxt += speed
        np.maximum(nxt, 0.0, out=nxt)
        ctrl = self._controlled_slots
        if not np.all(np.isfinite(nxt[ctrl])):
            bad = int(ctrl[~np.isfinite(nxt[ctrl])][0])
            raise NumericsError(
                f"non-finite next speed for vehicle {self.ids[bad]} at fleet step {self.steps}; "
                f"nothing was sent to SUMO")
        self._prev_speed[:] = speed
        self.steps += 1
        return FleetStep(self._accel, command, error, nxt, ctrl)

    @property
    def controlled_slots(self) -> np.ndarray:
        return self._controlled_slots

    def place_of(self, slot: int) -> tuple[int, int, str]:
        """(platoon id, member, role) of a slot; (-1, 0, "none") for a non-member."""
        place = self.formation.place.get(slot)
        if place is None:
            return -1, 0, "none"
        return place.platoon, place.member, role_of(place)
