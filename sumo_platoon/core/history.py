"""A ring buffer of every vehicle's past states, for the laws' delayed look-ups.

Its length is set by the longest delay, not by the run: a 120 s run and a 2 h run use the
same memory. Delays that are not a whole number of steps are interpolated linearly when
``interpolate`` is on and refused otherwise.

A time row holds position, speed and acceleration of every vehicle, (3, n), and every row
is written twice, at ``r`` and at ``r + capacity``: any sample up to ``capacity - 1`` steps
old then sits at a fixed distance below the newest copy, so a look-up whose vehicles,
quantities and delays never change is one offset array planned once (``plan``) and one
``np.take`` per step (``take``), with no wrap-around to mend.
"""

from __future__ import annotations

import math

import numpy as np

from sumo_platoon.errors import ParameterError

_WHOLE_STEP_TOLERANCE = 1e-9
POSITION, SPEED, ACCEL = 0, 1, 2  # the quantities of a time row, in order


def delay_in_steps(delay_s: np.ndarray, step_s: float, interpolate: bool) -> np.ndarray:
    """Delays in steps (float); refuses fractional ones unless ``interpolate``."""
    steps = np.asarray(delay_s, dtype=float) / step_s
    if np.any(steps < 0) or not np.all(np.isfinite(steps)):
        raise ParameterError("delays must be finite and >= 0")
    if not interpolate:
        rounded = np.round(steps)
        bad = np.abs(steps - rounded) > _WHOLE_STEP_TOLERANCE
        if np.any(bad):
            worst = float(np.asarray(delay_s, dtype=float)[bad].flat[0])
            raise ParameterError(
                f"delay {worst:g} s is not a whole number of steps of {step_s:g} s; "
                "choose the step or the delay to match, or turn on delay interpolation"
            )
        return rounded
    return steps


def split_delay(delay_steps: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """A delay of d steps as whole steps w and the weight f of the sample one step older:
    x(t - d) = (1 - f) x[k - w] + f x[k - w - 1] (linear interpolation; f = 0 when whole)."""
    delay_steps = np.asarray(delay_steps, dtype=float)
    whole = np.floor(delay_steps + _WHOLE_STEP_TOLERANCE)
    fraction = np.clip(delay_steps - whole, 0.0, None)
    return whole.astype(np.intp), fraction


class StateHistory:
    """Positions, speeds and accelerations of ``n_vehicles`` over the last steps."""

    def __init__(self, n_vehicles: int, max_delay_s: float, step_s: float, interpolate=False):
        if step_s <= 0:
            raise ParameterError(f"step_s = {step_s!r}: must be > 0")
        self.step_s = float(step_s)
        self.interpolate = bool(interpolate)
        self.capacity = int(math.ceil(max_delay_s / step_s - _WHOLE_STEP_TOLERANCE)) + 2
        self.n_vehicles = int(n_vehicles)
        self._rows = np.zeros((2 * self.capacity, 3, self.n_vehicles))
        self._flat = self._rows.reshape(-1)
        self._row_size = 3 * self.n_vehicles
        self._newest = -1  # row of the newest sample; -1: empty
        self._count = 0

    @property
    def count(self) -> int:
        """How many steps the buffer holds (at most ``capacity``)."""
        return self._count

    def fill_steady(self, position_m: np.ndarray, speed_mps: np.ndarray) -> None:
        """Fill the buffer with the past of vehicles that reach ``position_m`` now,
        cruising at constant speed."""
        # the newest filled sample is one step before now: the first push() is "now"
        ages = np.arange(self.capacity, 0, -1, dtype=float)[:, None]  # oldest first
        rows = self._rows[: self.capacity]
        rows[:, POSITION] = position_m[None, :] - ages * self.step_s * speed_mps[None, :]
        rows[:, SPEED] = speed_mps
        rows[:, ACCEL] = 0.0
        self._rows[self.capacity :] = rows
        self._newest = self.capacity - 1
        self._count = self.capacity

    def push(self, position_m: np.ndarray, speed_mps: np.ndarray, accel_mps2: np.ndarray) -> None:
        row = self.advance()
        sample = self._rows[row]
        sample[POSITION] = position_m
        sample[SPEED] = speed_mps
        sample[ACCEL] = accel_mps2
        self._rows[row + self.capacity] = sample

    def advance(self) -> int:
        """The row the coming sample goes to (and, ``capacity`` rows on, its copy): from
        now on the newest. ``push`` fills it; the fleet's compiled step writes it itself
        (``core.step_kernels.history_row`` into ``buffer``)."""
        row = (self._newest + 1) % self.capacity
        self._newest = row
        self._count = min(self._count + 1, self.capacity)
        return row

    @property
    def buffer(self) -> np.ndarray:
        """The (2 capacity, 3, n) rows themselves, for the compiled step."""
        return self._rows

    @property
    def flat(self) -> np.ndarray:
        """The rows as one flat array: ``plan``'s offsets index it from
        ``newest_base``."""
        return self._flat

    @property
    def newest_base(self) -> int:
        """Where the newest row starts in ``flat``."""
        return self._newest * self._row_size

    def newest(self, quantity: int) -> np.ndarray:
        """A view of ``quantity`` (POSITION, SPEED or ACCEL) of every vehicle, newest sample."""
        return self._rows[self._newest, quantity]

    def plan(self, indices: np.ndarray, quantity: np.ndarray | int,
             whole_steps: np.ndarray | int) -> np.ndarray:
        """Offsets of the samples of ``quantity`` of vehicles ``indices`` ``whole_steps``
        steps old (the newest sample is 0 steps old), for ``take``; arrays broadcast."""
        indices = np.asarray(indices, dtype=np.intp)
        quantity = np.asarray(quantity, dtype=np.intp)
        whole_steps = np.asarray(whole_steps, dtype=np.intp)
        if not (indices.shape == quantity.shape == whole_steps.shape):
            indices, quantity, whole_steps = np.broadcast_arrays(indices, quantity, whole_steps)
        if whole_steps.size and (whole_steps.min() < 0 or whole_steps.max() > self.capacity - 1):
            raise ParameterError(
                f"a delayed look-up of {int(whole_steps.max())} steps exceeds the history "
                f"of {self.capacity - 1}"
            )
        return (self.capacity - whole_steps) * self._row_size + quantity * self.n_vehicles + indices

    def take(self, offsets: np.ndarray, out: np.ndarray) -> np.ndarray:
        """The samples at planned ``offsets`` into ``out``."""
        # a view that starts at the newest row: the planned offsets index it directly, and
        # they are in range by construction (plan checks the delays), so mode="clip" skips
        # the bounds check (3-4 times faster than an add and a checked take, small fleets)
        return self._flat[self._newest * self._row_size:].take(offsets, out=out, mode="clip")

    def lookup(self, indices: np.ndarray, delay_steps: np.ndarray):
        """(position, speed, accel) of vehicles ``indices`` ``delay_steps`` steps ago, each
        shaped like ``indices``: a one-off look-up (the laws use ``plan`` and ``take``)."""
        indices = np.asarray(indices, dtype=np.intp)
        delay_steps = np.broadcast_to(np.asarray(delay_steps, dtype=float), indices.shape)
        whole, fraction = split_delay(delay_steps)
        if np.any(fraction > 0) and not self.interpolate:
            raise ParameterError("fractional delays need a history with interpolation on")
        deepest = int(np.max(whole + (fraction > 0), initial=0))
        if deepest > self._count - 1:
            raise ParameterError("a delayed look-up reaches past the start of the history")
        values = []
        for quantity in (POSITION, SPEED, ACCEL):
            newer = self._sample(self.plan(indices, quantity, whole))
            if np.any(fraction > 0):
                # whole entries may sit at the deepest row: their older sample has weight 0
                older = self._sample(self.plan(indices, quantity, np.minimum(
                    whole + 1, self.capacity - 1)))
                newer = (1.0 - fraction) * newer + fraction * older
            values.append(newer)
        return tuple(values)

    def positions_at(self, indices: np.ndarray, delay_steps: np.ndarray) -> np.ndarray:
        """Positions of vehicles ``indices`` ``delay_steps`` steps ago (whole or, with
        interpolation on, fractional): the one-off look-up of a transition's start."""
        whole, fraction = split_delay(np.asarray(delay_steps, dtype=float))
        if whole.size and whole.max() + (fraction > 0).any() > self.capacity - 1:
            raise ParameterError("a delayed look-up reaches past the start of the history")
        rows = self._rows
        newer = rows[self._newest - whole + self.capacity, POSITION, indices]
        if not np.any(fraction > 0):
            return newer
        older = rows[self._newest - whole - 1 + self.capacity, POSITION, indices]
        return (1.0 - fraction) * newer + fraction * older

    def _sample(self, offsets: np.ndarray) -> np.ndarray:
        return self._flat[offsets + self._newest * self._row_size]

    # -- a fleet whose vehicles come and go (the dynamic engine) ------------------------
    def resize(self, n_vehicles: int) -> None:
        """Room for ``n_vehicles`` (>= today's); stored samples keep their values. Offsets
        planned before are void: plan again."""
        if n_vehicles < self.n_vehicles:
            raise ValueError("a history does not shrink")
        rows = np.zeros((2 * self.capacity, 3, int(n_vehicles)))
        rows[:, :, : self.n_vehicles] = self._rows
        self._rows = rows
        self._flat = rows.reshape(-1)
        self.n_vehicles = int(n_vehicles)
        self._row_size = 3 * self.n_vehicles

    def fill_steady_columns(self, columns: np.ndarray, position_m: np.ndarray,
                            speed_mps: np.ndarray) -> None:
        """The steady past of vehicles that reach ``position_m`` at the coming push, for
        the given columns only (a vehicle taken over mid-run)."""
        if self._newest < 0:
            raise ValueError("fill_steady first: the history has no time base yet")
        ages = np.arange(1, self.capacity + 1, dtype=float)[:, None]  # row newest - j: age j+1
        rows = (self._newest - np.arange(self.capacity)) % self.capacity
        past = position_m[None, :] - ages * self.step_s * speed_mps[None, :]
        for copy in (rows, rows + self.capacity):
            self._rows[copy[:, None], POSITION, columns[None, :]] = past
            self._rows[copy[:, None], SPEED, columns[None, :]] = speed_mps[None, :]
            self._rows[copy[:, None], ACCEL, columns[None, :]] = 0.0

    def shift_positions(self, column: int, delta_m: float) -> None:
        """Every stored position of one vehicle moved by ``delta_m`` (its frame re-anchored)."""
        self._rows[:, POSITION, column] += delta_m
