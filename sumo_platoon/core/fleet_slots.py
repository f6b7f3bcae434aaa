"""The fleet's slots: every vehicle the engine looks at has one, CAV or not.

A part of ``Fleet`` (core/fleet.py; a mixin, as the per-slot arrays are the fleet's own
and the step reads them without indirection). Slots are reused when vehicles leave and
the arrays double when they run out, so nothing grows with the run; a vehicle's
authority counts outlive its slot (``authority_of``).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from sumo_platoon.core.formation import NO_VEHICLE, Event
from sumo_platoon.core.vehicle import lag_factor

if TYPE_CHECKING:
    from sumo_platoon.core.fleet import VehicleInfo
    from sumo_platoon.params import PlatoonParams


class FleetSlots:
    """Admit, release and resize (see the module); the arrays are set up by ``Fleet``."""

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
        # the arrays the compiled step reads, as rows of one table (a view each): its
        # pipelines take one argument for the thirteen (core/step_kernels.SLOT_ROWS)
        rows = self._kernels.SLOT_ROWS
        table = np.empty((len(rows), capacity))
        for row, name in enumerate(rows):
            table[row] = getattr(self, name)
            setattr(self, name, table[row])
        self._slot_table = table
        self._derive_controlled()  # the step's slot lists and buffer, on the new arrays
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

    def tracked(self) -> tuple[list[str], np.ndarray]:
        """Ids and slots of every vehicle with a slot (for sensing)."""
        slots = sorted(self.slot_of.values())
        return [self.ids[s] for s in slots], np.array(slots, dtype=np.intp)

    def sensed_views(self, n: int) -> tuple[np.ndarray, np.ndarray]:
        """The odometers and speeds of slots 0 .. n-1, to be filled in place with what SUMO
        reports this step (when the tracked slots are exactly those)."""
        return self.odometer_m[:n], self.speed_mps[:n]

    def set_sensed(self, slots: np.ndarray, odometer_m: np.ndarray,
                   speed_mps: np.ndarray) -> None:
        """What SUMO reports this step of the vehicles in ``slots``."""
        self.odometer_m[slots] = odometer_m
        self.speed_mps[slots] = speed_mps
