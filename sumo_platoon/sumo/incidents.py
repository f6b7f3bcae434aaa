"""Physics as status: a run whose CAVs did what no vehicle does completes as ``incidents``.

Three kinds of event, on a CAV (a vehicle the engine drives):

- ``emergency_decel``: it slowed by more than its vType's ``emergencyDecel`` over one step
  (the speeds the engine senses, step after step). The engine writes the CAV vTypes of a
  generated corridor with ``emergencyDecel`` = 1000 m/s^2 (sumo/outputs_setup.py: a value
  no control law reaches, so sumo.log keeps only real problems); for those the bound is
  the vType's physical ``decel``, 9 m/s^2, SUMO's default emergencyDecel of a car.
- ``teleported`` / ``vanished``: it left the network other than by arriving: SUMO started
  a teleport, or SUMO says it arrived in a step it was told a speed beyond its acceleration
  (its vType's accel where the engine bounds it, else 9 m/s^2): told 2.6e6 m/s, it is
  moved past the end of its route in one step, which SUMO calls an arrival. (A CAV gone
  from SUMO without being in any of its lists fails the run already: the engine cannot
  sense it, docs/engine.md.)
- ``collision``: it was the collider or the victim of one of SUMO's collisions.

The data of such a run are valid (an unstable platoon is a legitimate study), so it is not
a failure: the manifest's status is ``incidents`` and ``incidents`` holds the counts and the
first event (time, vehicle, what); ``--strict`` (RunOptions.strict) makes it a failure.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from sumo_platoon.core.jit import kernels
from sumo_platoon.sumo.observers import StepObserver
from sumo_platoon.sumo.outputs_setup import CAV_DECEL_MPS2, CAV_EMERGENCY_DECEL_MPS2

INCIDENTS = "incidents"
KINDS = ("emergency_decel", "teleported", "vanished", "collision")


def emergency_bound_mps2(emergency_decel_mps2: float) -> float:
    """The deceleration past which a CAV's braking is an incident (see the docstring)."""
    if not np.isfinite(emergency_decel_mps2) or emergency_decel_mps2 >= CAV_EMERGENCY_DECEL_MPS2:
        return CAV_DECEL_MPS2
    return float(emergency_decel_mps2)


@dataclass
class IncidentWatch(StepObserver):
    """A step observer collecting the incidents of a run."""

    counts: dict[str, int] = field(default_factory=lambda: dict.fromkeys(KINDS, 0))
    first: dict | None = None
    _bound: dict[str, float] = field(default_factory=dict)
    _ids: list[str] | None = None
    _speeds: np.ndarray = field(default_factory=lambda: np.zeros(0))
    _spare: np.ndarray = field(default_factory=lambda: np.zeros(0))  # the speeds' next buffer
    _decel: np.ndarray = field(default_factory=lambda: np.zeros(0))
    _hard: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=np.intp))
    _time_s: float = float("nan")
    _kernels: object = None  # core/step_kernels.py, on the first comparison

    def _note(self, kind: str, time_s: float, vehicle: str, what: str) -> None:
        self.counts[kind] += 1
        if self.first is None or time_s < self.first["time_s"] - 1e-9:  # the earliest
            self.first = {"time_s": round(float(time_s), 9), "vehicle": vehicle, "kind": kind,
                          "what": what}

    # -- StepObserver -------------------------------------------------------------------
    def started(self, engine, state) -> None:
        pass

    def stepped(self, engine, state, step: int) -> None:
        t_next = state.start_time_s + (step + 1) * engine.scenario.step_s
        arrived, teleported, _parked = engine.adapter.gone_by_kind()
        # SUMO's lists of the step are short (usually empty): no loop over the fleet
        if teleported:
            for vid in sorted(set(teleported) & set(state.cav_ids)):
                self._note("teleported", t_next, vid, "SUMO teleported it")
        if arrived:
            fleet, dt = state.fleet, engine.scenario.step_s
            for vid in sorted(set(arrived) & set(state.cav_ids)):
                slot = fleet.slot_of.get(vid)
                if slot is None:
                    continue
                told, v = float(fleet.authority.told_mps[slot]), float(fleet.speed_mps[slot])
                bound = float(fleet.max_accel[slot])
                bound = bound if np.isfinite(bound) else CAV_DECEL_MPS2
                if np.isfinite(told) and told > v + bound * dt + 1e-6:
                    # told 1e6 m/s, SUMO moves it past its route's end in one step and
                    # calls that an arrival: it did not drive there
                    self._note("vanished", t_next, vid,
                               f"SUMO took it off the network as arrived after it was told "
                               f"{told:.4g} m/s (from {v:.4g} m/s) for one step")
        self._sense(engine, state, state.start_time_s + step * engine.scenario.step_s)

    def stopped(self, engine, state) -> None:
        self._sense(engine, state, state.start_time_s + state.steps_done * engine.scenario.step_s)

    def _sense(self, engine, state, time_s: float) -> None:
        """Compare the CAV speeds the engine sensed at ``time_s`` with the step before."""
        if time_s == self._time_s:
            return
        # every step, after SUMO's: a numpy call here costs 5-10 us on the caches SUMO's
        # step left cold, so one compiled call (core/step_kernels.py) does the gather, the
        # decelerations and the test; the speeds go into the buffer of two steps ago
        ids, slots = state.cav_ids, state.cav_slots
        n = len(ids)
        speeds = self._spare if self._spare.size == n else np.empty(n)
        if self._ids is not None and ids and self._time_s == self._time_s:  # not NaN
            dt = time_s - self._time_s
            if ids is self._ids:
                before = self._speeds
            else:
                old = dict(zip(self._ids, self._speeds.tolist(), strict=True))
                before = np.array([old.get(v, np.nan) for v in ids])
            if self._decel.size != n:
                self._decel, self._hard = np.empty(n), np.empty(n, dtype=np.intp)
            decel = self._decel
            if self._kernels is None:
                self._kernels = kernels()
            n_hard = self._kernels.hard_braking(state.fleet.speed_mps, slots, before, dt,
                                                speeds, decel, self._hard)
            for j in self._hard[:n_hard].tolist() if n_hard else ():  # the few: their bound
                vid = ids[j]
                if vid not in self._bound:
                    self._bound[vid] = emergency_bound_mps2(engine.adapter.emergency_decel_mps2(vid))
                if decel[j] > self._bound[vid] + 1e-9:
                    self._note("emergency_decel", time_s, vid,
                               f"braked at {decel[j]:.4g} m/s^2 (from {before[j]:.4g} to "
                               f"{speeds[j]:.4g} m/s in {dt:g} s), past its vType's "
                               f"{self._bound[vid]:g} m/s^2")
        else:
            np.take(state.fleet.speed_mps, slots, out=speeds)
        self._spare = self._speeds
        self._ids, self._speeds, self._time_s = ids, speeds, time_s

    def finished(self, engine, state) -> None:
        pass

    # -- the run's record ---------------------------------------------------------------
    def add_collisions(self, collisions, cavs: set[str]) -> None:
        for c in sorted(collisions, key=lambda c: c.time_s):
            who = [v for v in (c.collider, c.victim) if v in cavs]
            if who:
                self._note("collision", c.time_s, who[0],
                           f"{c.collider} ran into {c.victim} on {c.lane}")

    def summary(self) -> dict | None:
        """The manifest's ``incidents`` (None: none)."""
        total = sum(self.counts.values())
        if not total:
            return None
        return {"count": total, **{k: v for k, v in self.counts.items()}, "first": self.first}


def first_line(incidents: dict) -> str:
    """``incidents (N: first at t = .. s, vehicle: what)``: the status as the CLI says it."""
    f = incidents["first"]
    return (f"incidents ({incidents['count']}; first at t = {f['time_s']:g} s, {f['vehicle']}: "
            f"{f['kind'].replace('_', ' ')}, {f['what']})")
