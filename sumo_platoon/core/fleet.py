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

Its parts are mixins of ``Fleet``, each at one of its seams: the slots (admit, release,
resize: core/fleet_slots.py), the observation of who is ahead and the formation's
callbacks (core/fleet_formation.py), the roles (who runs which law, re-planned when that
changes: core/fleet_roles.py), the communication (links, modes and their events:
core/fleet_comm.py) and the safety bounds and road limits on the commands
(core/fleet_safety.py). The step, and what the engine takes from the fleet each step, are
here. The fleet imports nothing of SUMO; the engine feeds it.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from sumo_platoon.comm.fleet_links import CommEvent, FleetLinks
from sumo_platoon.comm.params import CommParams
from sumo_platoon.core.authority import Authority
from sumo_platoon.core.control import SlotController
from sumo_platoon.core.fleet_comm import FleetComm
from sumo_platoon.core.fleet_formation import FleetFormation
from sumo_platoon.core.fleet_roles import FleetRoles
from sumo_platoon.core.fleet_safety import FleetSafety
from sumo_platoon.core.fleet_slots import FleetSlots
from sumo_platoon.core.formation import Formation, role_of
from sumo_platoon.core.history import StateHistory
from sumo_platoon.core.jit import kernels
from sumo_platoon.core.transition import TransitionParams, Transitions
from sumo_platoon.core.vehicle import LagMethod
from sumo_platoon.errors import NumericsError
from sumo_platoon.params import PlatoonParams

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


class Fleet(FleetSlots, FleetFormation, FleetRoles, FleetComm, FleetSafety):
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
        self._urgent = np.zeros(0, dtype=bool)  # per slot, this step: closing fast
        self._in_transition = np.zeros(0, dtype=bool)  # per slot: scratch of the ceiling
        self._kernels = kernels()
        # compiled before the engine's timed loop, once per process
        self._kernels.warm(comm=self.comm is not None)
        self._resize(capacity)  # the slots, and the step's slot lists (_derive_controlled)
        self.steps = 0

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
            self._slot_table, self.step_s, authority.told_mps, authority.commanded,
            authority.off, history.buffer, history.advance(), history.capacity, known,
            known_accel_mps2)
        overruled = authority.record(n_sent, n_off, speed, self._prev_speed, self.step_s,
                                     self.max_decel)
        extra_age = None
        if self.comm is not None:
            self._comm_step()
            extra_age = self.comm.extra_age
        if self._new_roles.size:  # reads the history's new row, not the command
            self._begin_transitions(self._new_roles)
            self._new_roles = self._new_roles[:0]
        transitions = self.transitions
        active = transitions.any_active
        ctrl, told_sumo = self._controlled_slots, self._told_sumo
        # the laws' results, shaped in place by the limiters
        command, error = self.controller.command_mps2, self.controller.spacing_error_m
        cruising, has_ceiling, ceiling = self._cruising, False, _NO_VALUES
        run_law = self.comm is None  # then the laws and the limiters are one compiled call
        if not run_law:  # the braking ceiling between them, from the law's command
            self.controller(extra_age)  # into command and error
            if np.count_nonzero(self.comm.effective):
                # the ceiling counts what it lowers below the law's own pace
                kernels.cruise_pace(command, cruising)
                cruising, has_ceiling, ceiling = _NO_SLOTS, True, self._braking_ceiling(command)
        finite, collisions, stops = kernels.shape_and_actuate(
            run_law, *self.controller.law_inputs(), cruising, ctrl,
            bool(ctrl.size) and (self.collision_braking or active), self.collision_braking,
            self._urgent, self.ahead, self._slot_table, *transitions.state(), has_ceiling,
            ceiling, self._in_transition, self._stop_slots, self._stop_distance_m,
            self._stop_engaged, self.is_controlled, self._capped_for_merge,
            self._merge_cap_mps2, self._capped, authority.told_mps, told_sumo)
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
