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
        -> remember (overrules, history) -> decide (the laws) -> shape (the limiters)
        -> actuate (actuation lag): compiled stages, core/step_kernels.py

Its parts: the slots (admit, release, resize: core/fleet_slots.py), the observation of
who is ahead and the formation's callbacks (core/fleet_formation.py) and the
communication (links, modes and their events: core/fleet_comm.py) are mixins of
``Fleet``; the roles and the step are here. The fleet imports nothing of SUMO; the engine
feeds it.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from sumo_platoon.comm.degrade import braking_bound_mps2
from sumo_platoon.comm.fleet_links import CommEvent, FleetLinks, degraded_time_gap_s
from sumo_platoon.comm.params import CommParams
from sumo_platoon.core.authority import Authority
from sumo_platoon.core.control import SlotController
from sumo_platoon.core.fleet_comm import FleetComm
from sumo_platoon.core.fleet_formation import FleetFormation
from sumo_platoon.core.fleet_slots import FleetSlots
from sumo_platoon.core.formation import NO_VEHICLE, Formation, Place, role_of
from sumo_platoon.core.history import StateHistory, delay_in_steps
from sumo_platoon.core.jit import kernels
from sumo_platoon.core.roles import (
    RowSpec,
    cruise_spec,
    cs_spec,
    ctg_spec,
    row_layout,
    sensor_only_spec,
)
from sumo_platoon.core.transition import TransitionParams, Transitions
from sumo_platoon.core.vehicle import LagMethod
from sumo_platoon.errors import NumericsError
from sumo_platoon.params import PlatoonParams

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
# a head with nothing ahead within range: SUMO's own model drives it, or it holds its
# free-road speed under the cruise law
FREE_ROAD = ("sumo", "cruise")

_NO_SLOTS = np.zeros(0, dtype=np.intp)
_NO_VALUES = np.zeros(0)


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


class Fleet(FleetSlots, FleetFormation, FleetComm):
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
        self._urgent = np.zeros(0, dtype=bool)  # per slot, this step: closing fast
        self._in_transition = np.zeros(0, dtype=bool)  # per slot: scratch of the ceiling
        self._kernels = kernels()
        # compiled before the engine's timed loop, once per process
        self._kernels.warm(comm=self.comm is not None)
        self._resize(capacity)
        self.steps = 0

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

    # -- decide -----------------------------------------------------------------------
    def step(self, known_accel_mps2: np.ndarray | None = None,
             known: np.ndarray | None = None) -> FleetStep:
        """Remember this step's state, then the command and next speed of every controlled
        slot (the engine has set ``odometer_m`` and ``speed_mps`` of every tracked slot).
        ``known`` (slots) with ``known_accel_mps2``: accelerations the laws receive as
        communicated state (a profile leader's own) instead of the sensed ones.

        The stages, in order (``core/step_kernels.py``, compiled): *remember* (SUMO's
        overrules, the sensed accelerations, the history's new row), *decide* (the laws),
        *shape* (the limiters of ``step_kernels.LIMITERS``), *actuate* (the lag, what
        SUMO is told). Python only gathers the arrays and runs what changes the fleet's
        make-up: the link model's step and the transitions of new roles."""
        kernels = self._kernels
        if self._urgent.size != self.capacity:  # the fleet grew
            self._urgent = np.zeros(self.capacity, dtype=bool)
            self._in_transition = np.zeros(self.capacity, dtype=bool)
        speed = self.speed_mps
        history, authority = self.history, self.authority
        if known is None:
            known, known_accel_mps2 = _NO_SLOTS, _NO_VALUES
        else:  # one compiled signature: contiguous intp slots and float values
            known = np.ascontiguousarray(known, dtype=np.intp)
            known_accel_mps2 = np.ascontiguousarray(known_accel_mps2, dtype=float)
        n_sent, n_off = kernels.remember(
            speed, self._prev_speed, self.step_s, authority.told_mps, authority.commanded,
            authority.off, self._accel, history.buffer, history.advance(), history.capacity,
            self.odometer_m, known, known_accel_mps2)
        overruled = authority.record(n_sent, n_off, speed, self._prev_speed, self.step_s,
                                     self.max_decel)
        extra_age = None
        if self.comm is not None:
            self._comm_step()
            extra_age = self.comm.extra_age
        if self._new_roles.size:  # reads the history's new row, not the command
            self._begin_transitions(self._new_roles)
            self._new_roles = self._new_roles[:0]
        command, error = self.controller(extra_age)
        cruising, ceiling = self._cruising, None
        if self.comm is not None and np.count_nonzero(self.comm.effective):
            # the ceiling counts what it lowers below the law's own pace
            kernels.cruise_pace(command, cruising)
            cruising, ceiling = _NO_SLOTS, self._braking_ceiling(command)
        transitions = self.transitions
        active = transitions.any_active
        ctrl = self._controlled_slots
        told_sumo, finite, collisions, stops = kernels.shape_and_actuate(
            command, error, cruising, ctrl,
            bool(ctrl.size) and (self.collision_braking or active),
            self.collision_braking, self._urgent, self.ahead, self.odometer_m, self.link_m,
            self.length_m, speed, *transitions.state(), ceiling is not None,
            _NO_VALUES if ceiling is None else ceiling, self._in_transition,
            self._stop_slots, self._stop_distance_m, self._stop_engaged, self.is_controlled,
            self._capped_for_merge, self._merge_cap_mps2, self._neg_max_decel, self.max_accel,
            self._capped, self.max_speed, self._top_speed_factor, self._accel_to_speed,
            self._accel, self._command_to_speed, self._next, self._prev_speed,
            authority.told_mps)
        if active:
            transitions.finish()
        self.collision_brakings += collisions
        self.stop_brakings += stops
        if not finite:
            self._raise_non_finite(ctrl, command)
        self.steps += 1
        return FleetStep(self._accel, command, error, self._next, ctrl, told_sumo, overruled)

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
        corridor keeps its laws untouched, unsafe platoons included. ``rows``: slots found
        closing fast (the step runs ``step_kernels.collision_braking`` on its own check)."""
        rows = np.ascontiguousarray(rows, dtype=np.intp)
        urgent = np.zeros(self.capacity, dtype=bool)
        urgent[rows] = True
        self.collision_brakings += self._kernels.collision_braking(
            command, rows, urgent, self.ahead, self.odometer_m, self.link_m, self.length_m,
            self.speed_mps)

    def _derive_controlled(self) -> None:
        """The slot lists the step works on, from the per-slot flags: every controlled
        slot, those with a top speed, those under the cruise law."""
        ctrl = self._controlled_slots = np.flatnonzero(self.is_controlled)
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

    def _bumper_gap_m(self, slots: np.ndarray, ahead: np.ndarray) -> np.ndarray:
        """Bumper gap of ``slots`` to the vehicles ``ahead`` of them: their link plus the
        odometer difference (the front-to-front distance) minus the length ahead."""
        return (self.odometer_m[ahead] - self.odometer_m[slots] + self.link_m[slots]
                - self.length_m[ahead])

    def _closing_fast(self, slots: np.ndarray) -> np.ndarray:
        """Which of the controlled ``slots`` would close their bumper gap to the vehicle
        ahead within ``EMERGENCY_TTC_S`` at the present speeds, or are within
        ``EMERGENCY_GAP_M`` (``step_kernels.closing_fast``, as the step checks them)."""
        slots = np.ascontiguousarray(slots, dtype=np.intp)
        urgent = np.zeros(self.capacity, dtype=bool)
        self._kernels.closing_fast(slots, self.ahead, self.odometer_m, self.link_m,
                                   self.length_m, self.speed_mps, urgent)
        return urgent[slots]

    @property
    def controlled_slots(self) -> np.ndarray:
        return self._controlled_slots

    def controlled_change(self) -> np.ndarray | None:
        """The controlled slots (a copy) if they changed since the last call, else None."""
        if not self.controlled_changed:
            return None
        self.controlled_changed = False
        return self._controlled_slots.copy()

    def take_handovers(self) -> tuple[list[int], list[int]]:
        """The slots whose control changed since the last call, handed over once: (to take
        from SUMO, to give back to it)."""
        taken, freed = self.taken, self.freed
        if taken or freed:
            self.taken, self.freed = [], []
        return taken, freed

    def place_of(self, slot: int) -> tuple[int, int, str]:
        """(platoon id, member, role) of a slot; (-1, 0, "none") for a non-member."""
        place = self.formation.place.get(slot)
        if place is None:
            return -1, 0, "none"
        return place.platoon, place.member, role_of(place)
