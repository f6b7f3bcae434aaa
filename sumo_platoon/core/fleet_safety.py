"""The fleet's safety bounds and the road's limits on its commands: the braking ceiling
under the sensor-only law, braking before a collision and for a stop, the caps of a CAV
opening a gap for a merger, and the speed limits and top speeds where the CAVs drive.

A part of ``Fleet`` (core/fleet.py; a mixin over the fleet's slots). The engine sets the
stops, caps and limits each step (sumo/road_rules.py, core/merging.py); the step's
compiled limiters (core/step_kernels.py, ``LIMITERS``) apply them, with these constants
(copied there: tests/test_core_step_kernels.py checks that they agree).
"""

from __future__ import annotations

import numpy as np

from sumo_platoon.comm.degrade import braking_bound_mps2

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


class FleetSafety:
    """Bounds on the commands, and the limits the engine sets (see the module)."""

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
