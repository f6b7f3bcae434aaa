"""Safe changes of role: a join, a split, a cut-in or a hand-over never makes a command jump.

When a vehicle's law changes (it joins a platoon from a CTG gap and must close to a CS gap,
a human cuts in and it must open a CTG gap, it takes over from SUMO), its new spacing errors
can be tens of metres. The transition hides each error behind an extra desired gap
``offset_m`` equal to it at the switch (so the law first sees zero errors), then walks each
offset to zero along a trapezoid of bounded rate and acceleration (``gap_rate_mps``,
``gap_accel_mps2``). While a transition lasts, the command is also rate-limited to
``max_jerk_mps3`` and held within [-``max_decel_mps2``, ``max_accel_mps2``]. The transition
ends when the offset is zero and the limiter no longer acts; from then on the law runs
untouched, so a platoon that starts in formation (the paper's runs) never sees one.

Default bounds come from the paper's own comfort figures: |a| <= 2.5 m/s^2 (Scenario 2's
largest acceleration), jerk <= 5.0 m/s^3 (Table 6's largest maximum jerk, the CS-based
platoon under Scenario 2). Safety comes first: a vehicle whose bumper gap would close
within 3 s (or is under 2 m) brakes as its law says, jerk and braking bound aside. The braking bound is a vehicle's own deceleration where the
engine knows it (its vType's ``decel``), 4.5 m/s^2 (SUMO's default) otherwise.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, fields

import numpy as np

from sumo_platoon.core.jit import kernels
from sumo_platoon.errors import ParameterError


@dataclass(frozen=True)
class TransitionParams:
    max_accel_mps2: float = 2.5
    max_decel_mps2: float = 4.5
    max_jerk_mps3: float = 5.0
    gap_rate_mps: float = 2.0  # how fast the hidden gap error is handed to the law
    gap_accel_mps2: float = 0.5
    start_tolerance_m: float = 0.05  # smaller spacing errors at a switch need no transition
    # a follower may exceed its top speed so (simpla's follower speedFactor is 1.1): behind
    # a head at the road's limit a gap closes only so; 1.0: within its own limit
    catch_up_speed_factor: float = 1.0

    def __post_init__(self) -> None:
        for f in fields(self):
            value = getattr(self, f.name)
            if not (isinstance(value, int | float) and math.isfinite(value) and value > 0):
                raise ParameterError(f"TransitionParams.{f.name} = {value!r}: must be finite and > 0")


_NO_CEILING = np.zeros(0)


class Transitions:
    """Hidden gaps and limiter of the slots of a fleet that are changing role.

    A law may look at several vehicles (a CS follower at its predecessor and its leader, a
    CTG-based follower at r predecessors); each of those spacing errors gets its own hidden
    gap, so a follower that joins in formation behind its predecessor but far from its new
    leader closes on neither. Only the slots in a transition are held, compactly: columns
    of (targets, m) arrays, m the number of slots in transition, so a step costs the same
    few numpy calls whether the fleet holds ten vehicles or two thousand.
    """

    def __init__(self, capacity: int, step_s: float, params: TransitionParams | None = None):
        self.params = params or TransitionParams()
        self.step_s = float(step_s)
        self.max_decel_mps2 = np.zeros(0)  # per slot of the fleet
        self._rows = np.zeros(0, dtype=np.intp)
        self._offset = np.zeros((0, 0))  # (targets, m): the hidden gap to each target
        self._rate = np.zeros((0, 0))
        self._sensitivity = np.zeros((0, 0))  # du / d(spacing of target j), 1/s^2
        self._previous = np.zeros(0)  # the last command of each slot in transition
        self._done = np.zeros(0, dtype=bool)  # per slot in transition: scratch of a step
        self._urgent = np.zeros(0, dtype=bool)
        p = self.params
        self.limits = np.array([p.max_jerk_mps3, p.max_accel_mps2, p.gap_rate_mps,
                                p.gap_accel_mps2, self.step_s])  # the kernel's scalars
        self._kernels = kernels()
        self.resize(capacity)

    def resize(self, capacity: int) -> None:
        grown = np.full(capacity, self.params.max_decel_mps2)
        grown[: self.max_decel_mps2.size] = self.max_decel_mps2
        self.max_decel_mps2 = grown

    @property
    def any_active(self) -> bool:
        return self._rows.size > 0

    @property
    def active_slots(self) -> np.ndarray:
        return self._rows.copy()

    def offset_of(self, slot: int) -> np.ndarray:
        """The hidden gaps (m) of one slot, one per target; zeros when not in transition."""
        at = np.flatnonzero(self._rows == slot)
        return self._offset[:, at[0]].copy() if at.size else np.zeros(self._offset.shape[0])

    def begin(self, slot: int, spacing_errors_m: np.ndarray, sensitivity: np.ndarray,
              accel_mps2: float) -> bool:
        """Start a transition on ``slot`` whose new law sees ``spacing_errors_m`` (one per
        target, this step) with command ``sensitivity`` to each desired spacing; returns
        whether it did (errors all within ``start_tolerance_m`` need none)."""
        return self.begin_many([slot], [spacing_errors_m], [sensitivity], [accel_mps2])[0]

    def begin_many(self, slots: list[int], spacing_errors_m: list[np.ndarray],
                   sensitivities: list[np.ndarray], accels_mps2) -> list[bool]:
        """``begin`` of several slots at once (each once), their columns appended in the
        given order: the fleet's re-plan starts a platoon's new roles together, and the
        columns' arrays are rebuilt once, not once per slot (a split re-plans up to ten)."""
        self.end(np.asarray(slots, dtype=np.intp))
        tolerance = self.params.start_tolerance_m
        started, columns = [], []
        for slot, errors, sensitivity, accel in zip(slots, spacing_errors_m, sensitivities,
                                                    accels_mps2, strict=True):
            errors = np.asarray(errors, dtype=float)
            errors = np.where(np.isfinite(errors), errors, 0.0)
            begins = bool(np.any(np.abs(errors) > tolerance))
            started.append(begins)
            if begins:
                columns.append((int(slot), errors, np.asarray(sensitivity, dtype=float),
                                float(accel)))
        if not columns:
            return started
        n = max(self._offset.shape[0], *(errors.size for _, errors, _, _ in columns))
        offset, sensitivity = np.zeros((n, len(columns))), np.zeros((n, len(columns)))
        for j, (_, errors, slot_sensitivity, _) in enumerate(columns):
            offset[: errors.size, j] = errors
            sensitivity[: slot_sensitivity.size, j] = slot_sensitivity

        def widened(a: np.ndarray) -> np.ndarray:
            return np.vstack([a, np.zeros((n - a.shape[0], a.shape[1]))]) if a.shape[0] < n else a

        self._rows = np.append(self._rows, np.array([c[0] for c in columns], dtype=np.intp))
        self._offset = np.hstack([widened(self._offset), offset])
        self._rate = np.hstack([widened(self._rate), np.zeros(offset.shape)])
        self._sensitivity = np.hstack([widened(self._sensitivity), sensitivity])
        self._previous = np.append(self._previous, [c[3] for c in columns])
        self._scratch()
        return started

    def end(self, slots: np.ndarray) -> None:
        if self._rows.size == 0:
            return
        # a mask by slot: np.isin sorts both arrays, ~100 us for the one slot usually ended
        ending = np.zeros(self.max_decel_mps2.size, dtype=bool)
        ending[slots] = True
        keep = ~ending[self._rows]
        if np.count_nonzero(keep) < keep.size:
            self._keep(keep)

    def _keep(self, keep: np.ndarray) -> None:
        self._rows = self._rows[keep]
        # contiguous: the kernel is compiled for C-ordered arrays
        self._offset = np.ascontiguousarray(self._offset[:, keep])
        self._rate = np.ascontiguousarray(self._rate[:, keep])
        self._sensitivity = np.ascontiguousarray(self._sensitivity[:, keep])
        self._previous = self._previous[keep]
        self._scratch()

    def _scratch(self) -> None:
        self._done = np.zeros(self._rows.size, dtype=bool)
        self._urgent = np.zeros(self._rows.size, dtype=bool)

    def state(self) -> tuple:
        """What ``core.step_kernels.transition`` works on, in its order (rows, offsets,
        rates, sensitivities, previous commands, braking bounds, limits, done, urgent):
        the fleet's compiled step runs the limiter on them, then calls ``finish``."""
        return (self._rows, self._offset, self._rate, self._sensitivity, self._previous,
                self.max_decel_mps2, self.limits, self._done, self._urgent)

    def finish(self) -> None:
        """The transitions the last limiter step found done end."""
        if np.count_nonzero(self._done):  # count_nonzero: a third of .any() on small arrays
            self._keep(~self._done)

    def apply(self, command_mps2: np.ndarray, spacing_error_m: np.ndarray,
              urgent: Callable[[np.ndarray], np.ndarray] | None = None,
              ceiling_mps2: np.ndarray | None = None) -> None:
        """Shape this step's raw command and error in place, then advance the offsets.

        ``urgent(rows)`` says which of the transitioning slots have a collision close ahead:
        those may brake at once (the limiter keeps only the acceleration bound for them).
        ``ceiling_mps2`` (per slot of the fleet): a bound on the wanted command (a braking
        floor), applied before the limiter so that it too is reached at bounded jerk."""
        rows = self._rows
        if rows.size == 0:
            return
        if urgent is not None:
            self._urgent[:] = urgent(rows)
        else:
            self._urgent[:] = False
        has_ceiling = ceiling_mps2 is not None
        lim = self.limits
        self._kernels.transition(
            command_mps2, spacing_error_m, rows, self._offset, self._rate, self._sensitivity,
            self._previous, self.max_decel_mps2, self._urgent, has_ceiling,
            ceiling_mps2 if has_ceiling else _NO_CEILING, lim[0], lim[1], lim[2], lim[3],
            lim[4], self._done)
        self.finish()
