"""Controller authority: where SUMO realised another speed than the engine commanded.

On a user's network the controlled CAVs keep SUMO's safe speed (speed mode 25): the engine
commands what the controller wants and SUMO may lower it (a lane's end, a closed lane, a
junction, a red light, a leader closer than its own reaction time allows). The laws then
continue from what SUMO did: the next step senses the realised speed, and the acceleration
the vehicle model carries on from is the realised one, ``(v[k+1] - v[k]) / step``, not the
one commanded. This module only counts, per slot: the steps whose command was sent
(``commanded``) and those SUMO changed by more than ``OVERRULE_TOLERANCE_MPS``
(``overruled``), and says which slots were overruled at this step, and which of those SUMO
braked harder than their own deceleration limit (an emergency, ``emergency``).

Authority = 1 - overruled / commanded: the share of a vehicle's driven steps whose command
SUMO applied. On the paper's corridor (speed mode 32, nothing checked) it is 1 by
construction, and measured so.
"""

from __future__ import annotations

import numpy as np

from sumo_platoon.core.jit import kernels

# A command SUMO applied moves the vehicle to exactly that speed (a double); 1 mm/s is far
# above rounding and far below anything SUMO's safe speed takes away (the check itself is
# compiled: core/step_kernels.py holds the same constant)
OVERRULE_TOLERANCE_MPS = 1e-3

_NO_SLOTS = np.zeros(0, dtype=np.intp)


class Authority:
    """Per-slot counters of commanded and overruled steps (slots reused by the fleet)."""

    def __init__(self, capacity: int):
        self._kernels = kernels()
        self.commanded = np.zeros(capacity, dtype=np.int64)
        self.overruled = np.zeros(capacity, dtype=np.int64)
        self.emergencies = np.zeros(capacity, dtype=np.int64)
        self.told_mps = np.full(capacity, np.nan)  # the speed sent at the last step, per slot
        self.off = np.zeros(capacity, dtype=bool)  # per slot: overruled at this step's check
        # this step's overruled slots: what each was told and the acceleration SUMO realised
        self.last_told_mps = np.zeros(0)
        self.last_accel_mps2 = np.zeros(0)
        self.last_emergency = np.zeros(0, dtype=bool)
        self.total_commanded = 0
        self.total_overruled = 0
        self.total_emergencies = 0

    def resize(self, capacity: int) -> None:
        old = self.commanded.size
        for name, fill in (("commanded", 0), ("overruled", 0), ("emergencies", 0),
                           ("told_mps", np.nan), ("off", False)):
            a = getattr(self, name)
            grown = np.full(capacity, fill, dtype=a.dtype)
            grown[:old] = a
            setattr(self, name, grown)

    def reset(self, slot: int) -> tuple[int, int, int]:
        """A slot taken or freed: its counts so far (commanded, overruled, emergencies),
        then zero; nothing told is pending for it."""
        counts = (int(self.commanded[slot]), int(self.overruled[slot]),
                  int(self.emergencies[slot]))
        self.commanded[slot] = self.overruled[slot] = self.emergencies[slot] = 0
        self.told_mps[slot] = np.nan
        return counts

    def compare(self, speed_mps: np.ndarray, previous_speed_mps: np.ndarray,
                step_s: float, max_decel_mps2: np.ndarray) -> np.ndarray:
        """The sensed speeds against what was told at the last step: the slots SUMO
        overruled (realised speed off the command by more than the tolerance), counted;
        those it braked harder than ``max_decel_mps2`` are counted as emergencies.
        (The fleet's step runs the same check inside its compiled ``remember``, then
        ``record``.)"""
        n_sent, n_off = self._kernels.overrule_check(speed_mps, self.told_mps,
                                                     self.commanded, self.off)
        return self.record(n_sent, n_off, speed_mps, previous_speed_mps, step_s,
                           max_decel_mps2)

    def record(self, n_sent: int, n_off: int, speed_mps: np.ndarray,
               previous_speed_mps: np.ndarray, step_s: float,
               max_decel_mps2: np.ndarray) -> np.ndarray:
        """The totals of one check (``core.step_kernels.overrule_check`` counted the slots
        told and marked those overruled in ``off``); returns the overruled slots."""
        self.total_commanded += n_sent
        if not n_off:
            return _NO_SLOTS
        overruled = np.empty(n_off, dtype=np.intp)
        self.last_told_mps, self.last_accel_mps2 = np.empty(n_off), np.empty(n_off)
        self.last_emergency = np.empty(n_off, dtype=bool)
        self._kernels.overruled_slots(self.off, speed_mps, previous_speed_mps, float(step_s),
                                      self.told_mps, max_decel_mps2, self.overruled,
                                      self.emergencies, overruled, self.last_told_mps,
                                      self.last_accel_mps2, self.last_emergency)
        self.total_overruled += overruled.size
        self.total_emergencies += int(np.count_nonzero(self.last_emergency))
        return overruled

    def sent(self, slots: np.ndarray, speed_mps: np.ndarray) -> None:
        """The speeds the engine tells SUMO for ``slots`` now (every other slot: nothing)."""
        self.told_mps.fill(np.nan)
        self.told_mps[slots] = speed_mps


def share(commanded: int, overruled: int) -> float:
    """Authority of ``commanded`` steps of which ``overruled`` were changed by SUMO (NaN:
    nothing commanded)."""
    return float("nan") if commanded == 0 else 1.0 - overruled / commanded
