"""Safe changes of role: a join, a split, a cut-in or a hand-over never makes a command jump.

When a vehicle's law changes (it joins a platoon from a CTG gap and must close to a CS gap,
a human cuts in and it must open a CTG gap, it takes over from SUMO), its new spacing error
can be tens of metres. The transition hides that error behind an extra desired gap
``offset_m`` equal to it at the switch (so the law first sees zero error), then walks the
offset to zero along a trapezoid of bounded rate and acceleration (``gap_rate_mps``,
``gap_accel_mps2``). While a transition lasts, the command is also rate-limited to
``max_jerk_mps3`` and held within [-``max_decel_mps2``, ``max_accel_mps2``]. The transition
ends when the offset is zero and the limiter no longer acts; from then on the law runs
untouched, so a platoon that starts in formation (the paper's runs) never sees one.

Default bounds come from the paper's own comfort figures: |a| <= 2.5 m/s^2 (Scenario 2's
largest acceleration), jerk <= 5.0 m/s^3 (Table 6's largest maximum jerk, the CS-based
platoon under Scenario 2). The braking bound is a vehicle's own deceleration where the
engine knows it (its vType's ``decel``), 4.5 m/s^2 (SUMO's default) otherwise.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields

import numpy as np

from sumo_platoon.errors import ParameterError


@dataclass(frozen=True)
class TransitionParams:
    max_accel_mps2: float = 2.5
    max_decel_mps2: float = 4.5
    max_jerk_mps3: float = 5.0
    gap_rate_mps: float = 2.0  # how fast the hidden gap error is handed to the law
    gap_accel_mps2: float = 0.5
    start_tolerance_m: float = 0.05  # smaller spacing errors at a switch need no transition

    def __post_init__(self) -> None:
        for f in fields(self):
            value = getattr(self, f.name)
            if not (isinstance(value, int | float) and math.isfinite(value) and value > 0):
                raise ParameterError(f"TransitionParams.{f.name} = {value!r}: must be finite and > 0")


class Transitions:
    """Offsets and limiter of every slot of a fleet; arrays of the fleet's capacity."""

    def __init__(self, capacity: int, step_s: float, params: TransitionParams | None = None):
        self.params = params or TransitionParams()
        self.step_s = float(step_s)
        self.offset_m = np.zeros(0)
        self.offset_rate_mps = np.zeros(0)
        self.active = np.zeros(0, dtype=bool)
        self.previous_command_mps2 = np.zeros(0)
        self.max_decel_mps2 = np.zeros(0)
        self.resize(capacity)

    def resize(self, capacity: int) -> None:
        def grown(a: np.ndarray, fill) -> np.ndarray:
            out = np.full(capacity, fill, dtype=a.dtype)
            out[: a.size] = a
            return out

        self.offset_m = grown(self.offset_m, 0.0)
        self.offset_rate_mps = grown(self.offset_rate_mps, 0.0)
        self.active = grown(self.active, False)
        self.previous_command_mps2 = grown(self.previous_command_mps2, 0.0)
        self.max_decel_mps2 = grown(self.max_decel_mps2, self.params.max_decel_mps2)

    @property
    def any_active(self) -> bool:
        return bool(self.active.any())

    def begin(self, slots: np.ndarray, spacing_error_m: np.ndarray,
              accel_mps2: np.ndarray) -> np.ndarray:
        """Start a transition on ``slots`` whose new law has ``spacing_error_m`` (raw, this
        step) and whose vehicles accelerate at ``accel_mps2``; returns the slots that did
        (a switch within ``start_tolerance_m`` of its new gap needs none)."""
        slots = np.asarray(slots, dtype=np.intp)
        error = np.asarray(spacing_error_m, dtype=float)
        needed = np.isfinite(error) & (np.abs(error) > self.params.start_tolerance_m)
        chosen = slots[needed]
        self.offset_m[chosen] = error[needed]
        self.offset_rate_mps[chosen] = 0.0
        self.active[chosen] = True
        self.previous_command_mps2[chosen] = np.asarray(accel_mps2, dtype=float)[needed]
        return chosen

    def end(self, slots: np.ndarray) -> None:
        self.offset_m[slots] = 0.0
        self.offset_rate_mps[slots] = 0.0
        self.active[slots] = False

    def apply(self, command_mps2: np.ndarray, spacing_error_m: np.ndarray,
              gap_sensitivity: np.ndarray) -> None:
        """Shape this step's raw command and error in place, then advance the offsets."""
        rows = np.flatnonzero(self.active)
        if rows.size == 0:
            return
        p, dt = self.params, self.step_s
        offset = self.offset_m[rows]
        wanted = command_mps2[rows] + gap_sensitivity[0, rows] * offset
        spacing_error_m[rows] -= offset
        previous = self.previous_command_mps2[rows]
        step = p.max_jerk_mps3 * dt
        limited = np.clip(wanted, previous - step, previous + step)
        limited = np.clip(limited, -self.max_decel_mps2[rows], p.max_accel_mps2)
        command_mps2[rows] = limited
        self.previous_command_mps2[rows] = limited
        # the hidden gap walks to zero: rate towards the braking curve sqrt(2 a |o|), capped
        rate = self.offset_rate_mps[rows]
        target = -np.sign(offset) * np.minimum(p.gap_rate_mps,
                                               np.sqrt(2.0 * p.gap_accel_mps2 * np.abs(offset)))
        rate = rate + np.clip(target - rate, -p.gap_accel_mps2 * dt, p.gap_accel_mps2 * dt)
        moved = offset + rate * dt
        crossed = np.sign(moved) != np.sign(offset)
        moved[crossed] = 0.0
        rate[crossed] = 0.0
        self.offset_m[rows] = moved
        self.offset_rate_mps[rows] = rate
        done = (moved == 0.0) & (np.abs(limited - wanted) < 1e-9)
        self.active[rows[done]] = False
