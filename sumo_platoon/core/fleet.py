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

import math
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from sumo_platoon.comm.degrade import braking_bound_mps2
from sumo_platoon.comm.fleet_links import CommEvent, FleetLinks, degraded_time_gap_s
from sumo_platoon.comm.params import CommParams
from sumo_platoon.comm.surface import communicated_terms
from sumo_platoon.core.authority import Authority
from sumo_platoon.core.control import SlotController
from sumo_platoon.core.formation import NO_VEHICLE, Event, Formation, Place, role_of
from sumo_platoon.core.history import StateHistory, delay_in_steps
from sumo_platoon.core.roles import (
    RowSpec,
    cruise_spec,
    cs_spec,
    ctg_spec,
    row_layout,
    sensor_only_spec,
)
from sumo_platoon.core.transition import TransitionParams, Transitions
from sumo_platoon.core.vehicle import LagMethod, lag_factor
from sumo_platoon.errors import NumericsError
from sumo_platoon.params import PlatoonParams

# a link that moved more than this is measured again (two routes meeting at a merge, a
# junction's internal lanes): 1 cm of spacing error is nothing a law notices
LINK_DRIFT_TOLERANCE_M = 0.01
EMERGENCY_TTC_S = 3.0  # a transition never delays braking when a collision is this close
EMERGENCY_GAP_M = 2.0
# A CAV with a stop ahead (a <stop> of the user's route) brakes for it at a constant
# deceleration once stopping there needs STOP_DECEL_MPS2 (1.5 m/s^2, a comfortable service
# braking), aiming STOP_SHORT_M before the stop's end (inside SUMO's stop window, so SUMO
# registers the stop when it stands); the laws of the CAVs behind follow
# it as they follow any braking of theirs.
STOP_DECEL_MPS2 = 1.5
STOP_SHORT_M = 0.1
STOP_TARGET_MOVED_M = 1.0  # a stop target this much farther than a step ago is a new one
TOP_SPEED_TOLERANCE_MPS = 0.01  # a free-road speed that moves less is not a new one
# A head on a free road (the cruise law, k_v (v_des - v)) slows at most this fast: a new,
# lower speed limit 11 m/s below would otherwise ask k_v x 11 m/s^2 at once. It speeds up
# as its law says, within its vType's accel, as SUMO's own drivers do.
CRUISE_ACCEL_MPS2 = 1.5
OVERSPEED_DECEL_MPS2 = 1.0
# A CAV joins the platoon ahead only within d + JOIN_TIME_GAP_S x speed + JOIN_STANDSTILL_M
# of its tail (bumper to bumper; d its own standstill gap); farther back it heads a platoon
# of its own and approaches under its head's CTG law at its own pace (simpla's catch-up,
# Plexe's ACC approach). Joined 90 m back, a follower closed the gap only at the
# transitions' 2 m/s and, behind a head slowed in a roundabout, drove its whole approach at
# that head's pace: CAV trips 21 % longer than SUMO's CACC there. Every head law's
# equilibrium, d + h v with h <= 1.4 s, lies inside, so an approaching head always joins.
JOIN_TIME_GAP_S = 2.0
JOIN_STANDSTILL_M = 10.0
# a head with nothing ahead within range: SUMO's own model drives it, or it holds its
# free-road speed under the cruise law
FREE_ROAD = ("sumo", "cruise")


@dataclass(frozen=True)
class VehicleInfo:
    """What the fleet must know of a vehicle when it gets a slot (from its vType)."""

    length_m: float
    min_gap_m: float = 0.0
    max_accel_mps2: float = np.inf
    max_decel_mps2: float = np.inf
    max_speed_mps: float = np.inf  # the vehicle's own top speed (vType maxSpeed, road limit)
    communicates: bool = False  # non-members: broadcasts its acceleration (a profile leader)
    speed_factor: float = 1.0  # its share of a speed limit (SUMO's speedFactor)
    vtype_max_speed_mps: float = np.inf  # its top speed on any road


class FleetStep(NamedTuple):  # a tuple: built every step, cheaper than a dataclass
    """This step's decisions, over the fleet's slots (arrays reused by the next step)."""

    accel_mps2: np.ndarray
    command_mps2: np.ndarray
    spacing_error_m: np.ndarray
    next_speed_mps: np.ndarray
    controlled: np.ndarray  # slots whose next speed the engine sets
    controlled_next_speed_mps: np.ndarray  # next_speed_mps[controlled], what SUMO is told
    overruled: np.ndarray  # slots whose last command SUMO did not apply (core/authority.py)


class Fleet:
    def __init__(self, step_s: float, lag_method: LagMethod = "zoh", interpolate: bool = False,
                 max_delay_s: float = 1.0, transition: TransitionParams | None = None,
                 capacity: int = 64, free_road: str = "sumo", comm: CommParams | None = None,
                 collision_braking: bool = False):
        self.collision_braking = bool(collision_braking)
        self.collision_brakings = 0  # vehicle-steps on which that braking acted
        self.stop_brakings = 0  # vehicle-steps on which a CAV braked for its stop
        self._stop_slots = np.zeros(0, dtype=np.intp)  # CAVs with a stop ahead (engine's)
        self._stop_distance_m = np.zeros(0)  # along their routes, this step
        self._capped_for_merge = np.zeros(0, dtype=np.intp)  # CAVs opening a gap, this step
        self._merge_cap_mps2 = np.zeros(0)
        if free_road not in FREE_ROAD:
            raise ValueError(f"free_road {free_road!r}: must be one of {', '.join(FREE_ROAD)}")
        self.free_road = free_road
        self.step_s = float(step_s)
        self.lag_method = lag_method
        self.interpolate = bool(interpolate)
        # the link model (None: every message arrives at its planned delay, nobody degrades)
        self.comm = FleetLinks(comm, step_s, capacity) if comm is not None else None
        if self.comm is not None:
            max_delay_s += self.comm.history_steps * self.step_s
        self.comm_events: list[CommEvent] = []  # degraded / recovered since the engine looked
        self.degraded_steps = 0  # vehicle-steps in the sensor-only law
        self.controlled_steps = 0  # vehicle-steps under any law (with a link model)
        self.floored_steps = 0  # vehicle-steps the braking floor lowered the command
        self.history = StateHistory(capacity, max_delay_s, step_s, interpolate)
        self.authority = Authority(capacity)
        # vehicle id -> [commanded, overruled, emergencies] of its slots already freed
        self._authority_before: dict[str, list[int]] = {}
        self.history.fill_steady(np.zeros(capacity), np.zeros(capacity))
        # rows grow to what the roles laid out need (8 for a hybrid platoon, 12 for CTG
        # r = 3): each row is gathered and weighed for every slot, every step
        self.controller = SlotController(self.history, n_positions=1, n_others=0)
        self.transitions = Transitions(capacity, step_s, transition)
        self.formation = Formation(self._compatible, self._max_size, self._is_cav,
                                   self._close_enough)
        self.capacity = 0
        self._free: list[int] = []
        self.ids: list[str | None] = []
        self.slot_of: dict[str, int] = {}
        self.params: dict[int, PlatoonParams] = {}  # CAV slots only
        self._roles: dict[int, tuple] = {}  # slot -> (spec, targets, anchors) it runs
        self._unplaced: set[int] = set()  # CAVs admitted since the last observe
        self._new_roles = np.zeros(0, dtype=np.intp)
        self.taken: list[int] = []  # slots the engine must take from SUMO / give back
        self.freed: list[int] = []
        self.controlled_changed = False
        self._capped = np.zeros(0, dtype=np.intp)
        self._cruising = np.zeros(0, dtype=np.intp)  # controlled slots under the cruise law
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
        self._neg_max_decel = -self.max_decel
        self.max_speed = grown(g(self, "max_speed", None), np.inf)
        self._top_speed_factor = grown(g(self, "_top_speed_factor", None), 1.0)
        self.communicates = grown(g(self, "communicates", None), False, bool)
        self.is_cav = grown(g(self, "is_cav", None), False, bool)
        self.is_controlled = grown(g(self, "is_controlled", None), False, bool)
        self._accel_to_speed = grown(g(self, "_accel_to_speed", None), 0.0)
        self._command_to_speed = grown(g(self, "_command_to_speed", None), 0.0)
        self._prev_speed = grown(g(self, "_prev_speed", None), 0.0)
        self._stop_engaged = grown(g(self, "_stop_engaged", None), False, bool)
        self._is_cruising = grown(g(self, "_is_cruising", None), False, bool)
        self._speed_factor = grown(g(self, "_speed_factor", None), 1.0)
        self._vtype_max_speed = grown(g(self, "_vtype_max_speed", None), np.inf)
        self.lag_s = grown(g(self, "lag_s", None), 0.0)
        self._accel = np.zeros(capacity)
        self._next = np.full(capacity, np.nan)
        self._part = np.zeros(capacity)
        self._controlled_slots = np.flatnonzero(self.is_controlled)
        self._closing_plan = None
        self.ids.extend([None] * (capacity - old))
        self._free.extend(range(capacity - 1, old - 1, -1))
        if old:
            self.history.resize(capacity)
            self.controller.grow()
            self.transitions.resize(capacity)
            self.authority.resize(capacity)
            if self.comm is not None:
                self.comm.resize(capacity)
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
        self._neg_max_decel[slot] = -info.max_decel_mps2
        self.max_speed[slot] = info.max_speed_mps
        self._speed_factor[slot] = info.speed_factor
        self._vtype_max_speed[slot] = info.vtype_max_speed_mps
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
        self.authority.reset(slot)
        if self.comm is not None:
            self.comm.drop(slot)
        decel = info.max_decel_mps2 if np.isfinite(info.max_decel_mps2) else None
        if decel is not None:
            self.transitions.max_decel_mps2[slot] = decel
        return slot

    def admit_cav(self, vehicle_id: str, params: PlatoonParams, info: VehicleInfo,
                  speed_mps: float, odometer_m: float) -> int:
        slot = self._take_slot(vehicle_id, info, speed_mps, odometer_m)
        self.is_cav[slot] = True
        self.params[slot] = params
        self._unplaced.add(slot)
        alpha = float(lag_factor(params.vehicle.actuation_lag_s, self.step_s, self.lag_method))
        self.lag_s[slot] = params.vehicle.actuation_lag_s
        self._accel_to_speed[slot] = self.step_s * alpha
        self._command_to_speed[slot] = self.step_s * (1.0 - alpha)
        return slot

    def admit_other(self, vehicle_id: str, info: VehicleInfo, speed_mps: float,
                    odometer_m: float) -> int:
        return self._take_slot(vehicle_id, info, speed_mps, odometer_m)

    def release(self, vehicle_id: str) -> list[Event]:
        """A vehicle out of the fleet (arrived, teleported, parked, out of control); the
        events of the vehicle and of the CAVs behind it that re-form."""
        slot = self.slot_of.pop(vehicle_id, None)
        if slot is None:
            return []
        if self.is_cav[slot]:
            events = self.formation.remove(slot)
        else:
            events = self.formation.forget_vehicle(slot)
        self._unplaced.discard(slot)
        self._stop_engaged[slot] = False
        self._is_cruising[slot] = False
        if self._stop_slots.size:
            keep = self._stop_slots != slot
            self._stop_slots, self._stop_distance_m = self._stop_slots[keep], self._stop_distance_m[keep]
        # whoever had it ahead has nothing known ahead now, and is placed again at the next
        # observation whatever it sees: a slot is reused at once, and the next vehicle in it
        # (the same vehicle, no longer a CAV, or another) is not the one they followed
        behind = self.ahead == slot
        self.ahead[behind] = NO_VEHICLE
        self.link_m[behind] = np.nan
        self._unplaced.update(int(s) for s in np.flatnonzero(behind & self.is_cav) if s != slot)
        self.is_cav[slot] = False
        self.is_controlled[slot] = False
        self._derive_controlled()
        self.controlled_changed = True
        self.params.pop(slot, None)
        self._roles.pop(slot, None)
        self.controller.clear(slot)
        self.transitions.end(np.array([slot]))
        counts = self.authority.reset(slot)
        if counts[0]:
            before = self._authority_before.setdefault(vehicle_id, [0, 0, 0])
            for k, c in enumerate(counts):
                before[k] += c
        if self.comm is not None:
            self.comm.drop(slot)
        self.ids[slot] = None
        self._free.append(slot)
        return events

    def authority_of(self, vehicle_id: str) -> tuple[int, int, int]:
        """(commanded, overruled, emergency) steps of a vehicle over the whole run so far,
        its present slot included."""
        out = list(self._authority_before.get(vehicle_id, (0, 0, 0)))
        slot = self.slot_of.get(vehicle_id)
        if slot is not None:
            a = self.authority
            out = [out[0] + int(a.commanded[slot]), out[1] + int(a.overruled[slot]),
                   out[2] + int(a.emergencies[slot])]
        return out[0], out[1], out[2]

    # -- formation callbacks ----------------------------------------------------------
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
        events: list[Event] = []
        # finite odometers: the NaNs below (no vehicle ahead) raise no floating-point warning
        nothing = ahead == NO_VEHICLE
        link = front_to_front_m - (self.odometer_m[ahead] - self.odometer_m[cav_slots])
        link[nothing] = np.nan
        moved = ~(np.abs(link - self.link_m[cav_slots]) <= LINK_DRIFT_TOLERANCE_M)  # NaN: moved
        moved &= ~nothing
        moved |= ahead != self.ahead[cav_slots]
        near = self._now_near()
        if not np.count_nonzero(moved) and not self._unplaced and not near:  # the usual step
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

    # -- roles ------------------------------------------------------------------------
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

    # -- communication ----------------------------------------------------------------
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

    def _braking_ceiling(self, command: np.ndarray) -> np.ndarray:
        """Krauss's safe speed as a ceiling on the command of every CAV in the sensor-only
        law (``comm.degrade.braking_bound_mps2``, on the radar gap and the present speeds;
        +inf elsewhere). Needed: the sensor-only law reacts to a braking predecessor only
        through speed and spacing, and while the transition still hides most of the wider
        gap it brakes too late (measured: collisions, bumper gaps down to -15 m, in Scenario
        2's braking with a 20 s outage of vehicle 1, without it). In a transition the
        limiter reaches it at bounded jerk unless a collision is close (urgent)."""
        ceiling = np.full(self.capacity, np.inf)
        slots = np.flatnonzero(self.comm.effective & self.is_controlled)
        slots = slots[self.ahead[slots] >= 0]
        if slots.size == 0:
            return ceiling
        ahead = self.ahead[slots]
        p = self.comm.params
        gap = self._bumper_gap_m(slots, ahead)
        bound = braking_bound_mps2(gap, self.speed_mps[slots], self.speed_mps[ahead],
                                   p.safety_gap_m, p.safety_decel_mps2,
                                   np.maximum(self.lag_s[slots], self.step_s), p.max_decel_mps2)
        ceiling[slots] = bound
        self.floored_steps += int(np.count_nonzero(bound < command[slots]))
        return ceiling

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

    # -- decide -----------------------------------------------------------------------
    def step(self, known_accel_mps2: np.ndarray | None = None,
             known: np.ndarray | None = None) -> FleetStep:
        """Remember this step's state, then the command and next speed of every controlled
        slot (the engine has set ``odometer_m`` and ``speed_mps`` of every tracked slot).
        ``known`` (slots) with ``known_accel_mps2``: accelerations the laws receive as
        communicated state (a profile leader's own) instead of the sensed ones."""
        speed = self.speed_mps
        overruled = self.authority.compare(speed, self._prev_speed, self.step_s,
                                           self.max_decel)
        np.subtract(speed, self._prev_speed, out=self._accel)
        self._accel /= self.step_s
        told = self._accel
        if known is not None:
            told = self._accel.copy()
            told[known] = known_accel_mps2
        self.history.push(self.odometer_m, speed, told)
        if self.comm is not None:
            self._comm_step()
            command, error = self.controller(self.comm.extra_age)
        else:
            command, error = self.controller()
        if self._new_roles.size:
            self._begin_transitions(self._new_roles)
            self._new_roles = self._new_roles[:0]
        if self._cruising.size:  # the law's own pace on a free road; braking below stays free
            c = self._cruising
            command[c] = np.maximum(command[c], -CRUISE_ACCEL_MPS2)
        ceiling = None
        if self.comm is not None and np.count_nonzero(self.comm.effective):
            ceiling = self._braking_ceiling(command)
        urgent = None  # one evaluation a step, for the limiter and the collision braking
        if self._controlled_slots.size and (self.collision_braking
                                            or self.transitions.any_active):
            urgent = self._closing_fast(self._controlled_slots)
        if self.transitions.any_active:
            by_slot = np.zeros(self.capacity, dtype=bool)
            by_slot[self._controlled_slots] = urgent
            self.transitions.apply(command, error, by_slot.__getitem__, ceiling)
        if ceiling is not None:
            # in a transition the ceiling went through the limiter; elsewhere it binds now
            free = np.ones(self.capacity, dtype=bool)
            free[self.transitions.active_slots] = False
            np.minimum(command, np.where(free, ceiling, np.inf), out=command)
        if self.collision_braking and urgent is not None and np.count_nonzero(urgent):
            self._brake_before_collision(command, self._controlled_slots[urgent])
        if self._stop_slots.size:
            self._brake_for_stops(command)
        if self._capped_for_merge.size:
            c = self._capped_for_merge
            command[c] = np.minimum(command[c], self._merge_cap_mps2)
        np.maximum(command, self._neg_max_decel, out=command)  # two ufuncs: np.clip's
        np.minimum(command, self.max_accel, out=command)  # wrapper costs more than both
        if self._capped.size:
            # the top speed as a bound on the command, so the lag relation still holds
            c = self._capped
            top = self.max_speed[c] * self._top_speed_factor[c]
            room = (top - speed[c] - self._accel_to_speed[c] * self._accel[c])
            # above the top speed (a vehicle inserted at the lane's limit) it eases down at
            # OVERSPEED_DECEL_MPS2 rather than in one step
            bound = np.maximum(room / self._command_to_speed[c], -OVERSPEED_DECEL_MPS2)
            command[c] = np.minimum(command[c], bound)
        nxt = self._next
        np.multiply(self._accel_to_speed, self._accel, out=nxt)
        np.multiply(self._command_to_speed, command, out=self._part)
        nxt += self._part
        nxt += speed
        np.maximum(nxt, 0.0, out=nxt)
        ctrl = self._controlled_slots
        told_sumo = nxt[ctrl]
        # one reduction (NaN and inf propagate); the ufunc's own, not ndarray.sum's wrapper
        if not math.isfinite(np.add.reduce(told_sumo)):
            self._raise_non_finite(ctrl, command)
        self._prev_speed[:] = speed
        self.authority.sent(ctrl, told_sumo)
        self.steps += 1
        return FleetStep(self._accel, command, error, nxt, ctrl, told_sumo, overruled)

    def _raise_non_finite(self, ctrl: np.ndarray, command: np.ndarray) -> None:
        for name, values in (("position_m", self.odometer_m), ("speed_mps", self.speed_mps),
                             ("accel_mps2", self._accel), ("command_mps2", command),
                             ("next_speed_mps", self._next)):
            bad = ctrl[~np.isfinite(values[ctrl])]
            if bad.size:
                raise NumericsError(
                    f"non-finite {name} = {values[bad[0]]!r} for vehicle {self.ids[bad[0]]} at "
                    f"step {self.steps} (t = {self.steps * self.step_s:g} s after control "
                    f"began); nothing was sent to SUMO")

    def _begin_transitions(self, slots: np.ndarray) -> None:
        """Each new role's spacing errors to its targets, now (the history holds this step)."""
        for slot in slots.tolist():
            spec, targets, anchors = self._roles[slot]
            if spec.law == "cruise":
                self.transitions.end(np.array([slot]))
                continue
            delays = delay_in_steps(spec.delay_s, self.step_s, self.interpolate)
            pos = self.history.positions_at(np.array(targets[1:]), delays)
            # CTG: the same own-speed time gap the law uses; CS: none
            errors = (pos + np.array(anchors[1:]) - self.odometer_m[slot]
                      - np.array(spec.spacing_m) - np.array(spec.time_gap_s) * self.speed_mps[slot])
            if spec.law == "ctg":
                # too far back (a positive error) is not hidden from a CTG law: it closes in
                # at its own pace, within the limiter's accel and jerk (overdamped: with the
                # presets' gains its poles are real), instead of at the hidden gap's 2 m/s,
                # which held a head formed 90 m back at its predecessor's speed for 36 s
                errors = np.minimum(errors, 0.0)
            layout = row_layout(spec, self.step_s, self.interpolate)
            self.transitions.begin(slot, errors, layout.gap_sensitivity, float(self._accel[slot]))

    def _brake_before_collision(self, command: np.ndarray, rows: np.ndarray) -> None:
        """A CAV closing on the vehicle ahead within EMERGENCY_TTC_S brakes at least at the
        constant deceleration that matches its speed before the gap falls to EMERGENCY_GAP_M
        (v_rel^2 / (2 (gap - EMERGENCY_GAP_M))), whatever its law says: a platoon whose
        leader term pulls a follower forward (the platoon ahead stretched by a slower
        member) must not run it into its predecessor. User scenarios only: the paper's
        corridor keeps its laws untouched, unsafe platoons included. ``rows``: the
        controlled slots ``_closing_fast`` found this step."""
        ahead = self.ahead[rows]
        gap = self._bumper_gap_m(rows, ahead)
        closing = np.maximum(self.speed_mps[rows] - self.speed_mps[ahead], 0.0)
        needed = closing ** 2 / (2.0 * np.maximum(gap - EMERGENCY_GAP_M, 0.1))
        command[rows] = np.minimum(command[rows], -needed)
        self.collision_brakings += int(rows.size)

    def _derive_controlled(self) -> None:
        """The slot lists the step works on, from the per-slot flags: every controlled
        slot, those with a top speed, those under the cruise law."""
        ctrl = self._controlled_slots = np.flatnonzero(self.is_controlled)
        self._closing_plan = None
        self._capped = ctrl[np.isfinite(self.max_speed[ctrl])]
        self._cruising = ctrl[self._is_cruising[ctrl]]

    def update_speed_limits(self, slots: np.ndarray, limit_mps: np.ndarray) -> list[int]:
        """The speed limits where ``slots`` drive now: their free-road speed is the limit
        times their speed factor, capped by their vType's top speed (``update_top_speeds``)."""
        slots = np.asarray(slots, dtype=np.intp)
        top = np.minimum(np.asarray(limit_mps, dtype=float) * self._speed_factor[slots],
                         self._vtype_max_speed[slots])
        finite = np.isfinite(self.max_speed[slots])  # the corridor's CAVs have no top speed
        return self.update_top_speeds(slots[finite], top[finite])

    def update_top_speeds(self, slots: np.ndarray, top_speed_mps: np.ndarray) -> list[int]:
        """New free-road speeds of CAVs (a new speed limit where they drive now): the top
        speed bounds their commands, and a head cruising at the old one is re-planned to
        cruise at the new one. Returns the slots whose speed changed."""
        slots = np.asarray(slots, dtype=np.intp)
        top = np.asarray(top_speed_mps, dtype=float)
        changed = np.abs(top - self.max_speed[slots]) > TOP_SPEED_TOLERANCE_MPS
        if not np.count_nonzero(changed):
            return []
        moved = slots[changed]
        self.max_speed[moved] = top[changed]
        self._derive_controlled()
        heads = [int(s) for s in moved if getattr(self.formation.place.get(int(s)), "member", 0) == 1]
        if heads:  # only a head's role holds its top speed (the cruise law)
            self._replan(heads)
        return moved.tolist()

    def set_stop_distances(self, slots: np.ndarray, distance_m: np.ndarray) -> None:
        """The CAVs that have a stop ahead on their route (or a red light) and how far it
        is, this step; a CAV no longer in the set is no longer braking for one."""
        slots = np.asarray(slots, dtype=np.intp)
        distance_m = np.asarray(distance_m, dtype=float)
        if self._stop_slots.size:
            self._stop_engaged[self._stop_slots[~np.isin(self._stop_slots, slots)]] = False
            # a target farther than the last one (a light turned green before the CAV's own
            # stop further on) is a new one: braking for it starts again when needed.
            # Without this a bus held at a red light stood there for good, its bound 0
            before = np.full(self.capacity, np.inf)
            before[self._stop_slots] = self._stop_distance_m
            self._stop_engaged[slots[distance_m > before[slots] + STOP_TARGET_MOVED_M]] = False
        self._stop_slots = slots
        self._stop_distance_m = distance_m

    def set_merge_caps(self, slots: np.ndarray, cap_mps2: np.ndarray) -> None:
        """This step's caps on the commands of CAVs opening a gap for a merger
        (core/merging.py); a CAV not in ``slots`` has none."""
        self._capped_for_merge = np.asarray(slots, dtype=np.intp)
        self._merge_cap_mps2 = np.asarray(cap_mps2, dtype=float)

    def _brake_for_stops(self, command: np.ndarray) -> None:
        """Each CAV with a stop ahead brakes at the constant deceleration
        v^2 / (2 (d - STOP_SHORT_M)) from when that reaches STOP_DECEL_MPS2 until it stands
        (then it holds: the bound is 0), whatever its law says; the followers' laws see it
        brake as any braking of theirs."""
        slots = self._stop_slots
        v = self.speed_mps[slots]
        needed = v * v / (2.0 * np.maximum(self._stop_distance_m - STOP_SHORT_M, 0.1))
        self._stop_engaged[slots] |= needed >= STOP_DECEL_MPS2
        brake = self.is_controlled[slots] & self._stop_engaged[slots] & (-needed < command[slots])
        command[slots[brake]] = -needed[brake]
        self.stop_brakings += int(np.count_nonzero(brake))

    def _bumper_gap_m(self, slots: np.ndarray, ahead: np.ndarray) -> np.ndarray:
        """Bumper gap of ``slots`` to the vehicles ``ahead`` of them: their link plus the
        odometer difference (the front-to-front distance) minus the length ahead."""
        return (self.odometer_m[ahead] - self.odometer_m[slots] + self.link_m[slots]
                - self.length_m[ahead])

    def _closing_fast(self, slots: np.ndarray) -> np.ndarray:
        """Which of the controlled ``slots`` would close their bumper gap to the vehicle
        ahead within ``EMERGENCY_TTC_S`` at the present speeds, or are within
        ``EMERGENCY_GAP_M``."""
        if self._closing_plan is None or self._closing_plan[0] is not slots:
            # who is ahead and the links change only where the controlled slots are derived
            # again (observe re-plans what it changed, release re-derives)
            ahead = self.ahead[slots]
            has = ahead >= 0
            safe = np.where(has, ahead, 0)
            self._closing_plan = (slots, has, safe, self.link_m[slots] - self.length_m[safe])
        _, has, safe, link_less_length = self._closing_plan
        odometer, speed = self.odometer_m, self.speed_mps
        gap = odometer[safe] - odometer[slots] + link_less_length  # as _bumper_gap_m
        closing = speed[slots] - speed[safe]
        # no errstate needed: comparisons with the NaN link of a slot with nothing ahead
        # are silently False
        return has & ((gap < closing * EMERGENCY_TTC_S) | (gap < EMERGENCY_GAP_M))

    @property
    def controlled_slots(self) -> np.ndarray:
        return self._controlled_slots

    def place_of(self, slot: int) -> tuple[int, int, str]:
        """(platoon id, member, role) of a slot; (-1, 0, "none") for a non-member."""
        place = self.formation.place.get(slot)
        if place is None:
            return -1, 0, "none"
        return place.platoon, place.member, role_of(place)
