"""The V2V link model: one directed link per (sender, receiver), all advanced in one call.

What a receiver uses is the newest message it holds from a sender; its age in steps is
``planned delay + extra age``. The planned delay is what the law already looks up (g, or
sigma_i towards a CS leader): a message that arrives no later than that is buffered to it,
as the paper's delay compensation does, so a perfect link has extra age 0 at every step.
The extra age is what loss, latency and a slow beacon add:

    extra[t] = t - (send step of the newest message delivered by step t)

Per step, for every link at once (no Python loop over links):

1. a link whose sender beacons at t (every ``beacon`` steps, with a per-link phase) sends;
2. its Gilbert-Elliott chain takes one transition (per message, so burst lengths count
   messages); the message is lost with the loss of the new state, and with the range loss
   when distances are given;
3. a delivered message waits a latency drawn uniformly from whole steps
   [latency_min, latency_max] in a ring of ``latency_max + 1`` arrival slots;
4. the arrivals due at t update the newest send step.

Random numbers come from one ``numpy.random.Generator`` (PCG64) seeded by
``CommParams.seed``, drawn as one (k, capacity) float32 block per step (k <= 4: only the rows the model
uses; none for a perfect link), so a run is reproducible
from the seed and the sequence of adds and removes. Slots are reused: adding links fills
free slots first and doubles the arrays when none is left.
"""

from __future__ import annotations

import numpy as np

from sumo_platoon.comm.params import CommParams
from sumo_platoon.errors import ParameterError

NEVER = np.iinfo(np.int64).min // 4  # send step of "nothing received yet": a huge age


class LinkTable:
    def __init__(self, params: CommParams, step_s: float, capacity: int = 16):
        if not (isinstance(capacity, int) and capacity >= 1):
            raise ParameterError(f"LinkTable capacity = {capacity!r}: must be a whole number >= 1")
        self.params = params
        self.step_s = float(step_s)
        self.steps = params.steps(step_s)
        chain = params.chain()
        self._p_gb, self._p_bg = chain.p_good_bad, chain.p_bad_good
        self._loss_good, self._loss_bad = chain.loss_good, chain.loss_bad
        self._range = None
        if params.range_loss_start_m is not None:
            self._range = (params.range_loss_start_m, params.range_loss_end_m - params.range_loss_start_m)
        self._rng = np.random.Generator(np.random.PCG64(params.seed))
        self._window = self.steps.latency_max + 1
        # which uniform rows a step draws: chain and loss (2, or 1 for Bernoulli), range, latency
        draws = 2 if self._p_gb > 0.0 else (1 if self._loss_good > 0.0 else 0)
        self._range_row = draws
        draws += self._range is not None
        self._latency_row = draws
        draws += self.steps.latency_max > self.steps.latency_min
        self._draws = draws
        self.t = 0
        self._allocate(capacity)

    def _allocate(self, capacity: int) -> None:
        old = getattr(self, "active", None)
        n_old = 0 if old is None else old.size
        grow = {
            "active": (False, bool), "sender": (-1, np.intp), "receiver": (-1, np.intp),
            "bad": (False, bool), "newest_sent": (NEVER, np.int64), "phase": (0, np.int64),
        }
        for name, (fill, dtype) in grow.items():
            arr = np.full(capacity, fill, dtype=dtype)
            if n_old:
                arr[:n_old] = getattr(self, name)
            setattr(self, name, arr)
        pending = np.full((self._window, capacity), NEVER, dtype=np.int64)
        if n_old:
            pending[:, :n_old] = self.pending
        self.pending = pending
        self.extra_age = np.zeros(capacity, dtype=np.int64)
        self._cols = np.zeros(capacity, dtype=np.int64)
        self._u = np.zeros((max(self._draws, 1), capacity), dtype=np.float32)
        self._rows = np.arange(capacity)

    @property
    def capacity(self) -> int:
        return self.active.size

    def add(self, senders, receivers, fresh: bool = True, phase=None) -> np.ndarray:
        """Open links sender -> receiver; returns their slots.

        ``fresh``: the receiver holds a message sent now (a vehicle joining a platoon has
        just heard its new predecessor); otherwise it holds none until the first arrives.
        ``phase``: beacon phase per link in steps (default 0: all senders beacon together).
        """
        senders = np.atleast_1d(np.asarray(senders, dtype=np.intp))
        receivers = np.atleast_1d(np.asarray(receivers, dtype=np.intp))
        if senders.shape != receivers.shape:
            raise ParameterError("LinkTable.add: senders and receivers differ in length")
        free = np.flatnonzero(~self.active)
        if free.size < senders.size:
            self._allocate(max(2 * self.capacity, self.capacity + senders.size - free.size))
            free = np.flatnonzero(~self.active)
        slots = free[: senders.size]
        self.active[slots] = True
        self.sender[slots] = senders
        self.receiver[slots] = receivers
        self.bad[slots] = False
        self.newest_sent[slots] = self.t if fresh else NEVER
        self.pending[:, slots] = NEVER
        self.phase[slots] = 0 if phase is None else np.asarray(phase, dtype=np.int64) % self.steps.beacon_period
        return slots

    def remove(self, slots) -> None:
        slots = np.atleast_1d(np.asarray(slots, dtype=np.intp))
        if not np.all(self.active[slots]):
            raise ParameterError(f"LinkTable.remove: slot(s) {slots[~self.active[slots]].tolist()} not open")
        self.active[slots] = False
        self.sender[slots] = -1
        self.receiver[slots] = -1

    def advance(self, distance_m: np.ndarray | None = None, muted: np.ndarray | None = None) -> np.ndarray:
        """One step for every link; returns the extra age in steps per slot (valid where active).

        ``distance_m`` (per slot) is needed when the range loss is on; ``muted`` (bool per
        slot) silences those senders this step (a scripted outage). The returned array is
        reused by the next call.
        """
        t = self.t
        u = self._u
        if self._draws:  # only the rows this model uses, in float32 (2^-24 resolution is plenty)
            self._rng.random(out=u[: self._draws], dtype=np.float32)
        if self.steps.beacon_period == 1:
            sends = self.active.copy()
        else:
            sends = self.active & ((t + self.phase) % self.steps.beacon_period == 0)
        if muted is not None:
            sends &= ~np.asarray(muted, dtype=bool)
        # the chain moves once per message: Bad stays Bad unless u < p_bg, Good turns Bad if u < p_gb
        if self._p_gb > 0.0:
            moved = np.where(self.bad, u[0] >= self._p_bg, u[0] < self._p_gb)
            np.copyto(self.bad, moved, where=sends)
            sends &= u[1] >= np.where(self.bad, self._loss_bad, self._loss_good)
        elif self._loss_good > 0.0:  # Bernoulli: the chain never leaves Good
            sends &= u[0] >= self._loss_good
        if self._range is not None:
            if distance_m is None:
                raise ParameterError("LinkTable.advance: range loss is on, distances are needed")
            start, width = self._range
            sends &= u[self._range_row] >= np.clip((np.asarray(distance_m) - start) / width, 0.0, 1.0)
        if self._window == 1:  # no latency: what is delivered now is the newest
            np.copyto(self.newest_sent, t, where=sends)
        else:
            lo, hi = self.steps.latency_min, self.steps.latency_max
            cols = self._cols
            if hi == lo:
                cols.fill((t + lo) % self._window)
            else:
                lat = u[self._latency_row].astype(np.float64)
                lat *= hi - lo + 1
                lat += t + lo
                np.remainder(lat.astype(np.int64), self._window, out=cols)
            rows = np.flatnonzero(sends)
            # one message per link and step, so no slot is written twice here; the ring is
            # (window, capacity) so that the arrivals due now are one contiguous row
            c = cols[rows]
            self.pending[c, rows] = np.maximum(self.pending[c, rows], t)
            due = self.pending[t % self._window]
            np.maximum(self.newest_sent, due, out=self.newest_sent)
            due.fill(NEVER)
        np.subtract(t, self.newest_sent, out=self.extra_age)
        self.t = t + 1
        return self.extra_age
