"""The link model inside the dynamic fleet: links that follow the roles, modes per slot.

``core.fleet.Fleet`` owns one ``FleetLinks`` when the scenario has a ``[comm]`` table. It
keeps one link per (sender slot, receiver slot) for the communicated terms of each CAV's
*nominal* role (``comm.surface.communicated_terms``): opened and closed as roles change
(``set_links``, in ``Fleet._replan``; a pair that stays keeps its link, so a re-plan in an
outage does not make stale links fresh), and advanced once per step for all links at once
(``advance``: ``LinkTable.advance``, then ``stale_and_fresh`` and the hysteresis of
``update_mode``, array calls over every slot: no Python loop over links or vehicles).

A degraded slot keeps its nominal role's links open although its sensor-only law reads
none of them: they are how it learns that messages resume.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np

from sumo_platoon.comm.degrade import stale_and_fresh, update_mode
from sumo_platoon.comm.links import LinkTable
from sumo_platoon.comm.params import CommParams
from sumo_platoon.params import CTGGains


@dataclass(frozen=True)
class CommEvent:
    """A ``degraded`` / ``recovered`` row of platoons.csv (the formation's Event + detail)."""

    slot: int
    event: str
    platoon: int
    member: int
    role: str
    detail: str = ""


@functools.lru_cache(maxsize=256)
def degraded_time_gap_s(gains: CTGGains, actuation_lag_s: float, margin_s: float,
                        fixed_s: float | None) -> float:
    """The sensor-only law's time gap: ``fixed_s``, or the smallest string-stable gap of
    the sensor-only CTG law with these gains and lag (``stability.comm``) plus ``margin_s``;
    one bisection per parameter set and run, cached."""
    if fixed_s is not None:
        return float(fixed_s)
    from sumo_platoon.stability.comm import smallest_string_stable_gap_s

    return smallest_string_stable_gap_s(gains, actuation_lag_s) + float(margin_s)


class FleetLinks:
    """Links, extra ages and the per-slot mode of a fleet's receivers."""

    def __init__(self, params: CommParams, step_s: float, capacity: int):
        self.params = params
        self.step_s = float(step_s)
        self.steps = params.steps(step_s)
        self.links = LinkTable(params, step_s, capacity=max(16, 2 * capacity))
        # no older than a perfect link allows: one beacon period less a step, plus latency
        self.fresh_steps = self.steps.beacon_period - 1 + self.steps.latency_max
        self.link_of: dict[int, dict[int, int]] = {}  # receiver -> {sender: link slot}
        self.capacity = 0
        self.own = np.zeros(0, dtype=bool)  # stale by its own links (with hysteresis)
        self.fresh_run = np.zeros(0, dtype=np.int64)
        self.effective = np.zeros(0, dtype=bool)  # in the sensor-only law (own or ahead)
        self.muted = np.zeros(0, dtype=bool)  # per sender slot: a scripted outage
        self.extra_age = self.links.extra_age
        # per link: front-to-front distance minus the odometer difference (the role's
        # anchor to the sender), for the range loss
        self.anchor_m = np.zeros(self.links.capacity)
        self.resize(capacity)

    @property
    def history_steps(self) -> int:
        """Steps the state history needs beyond the largest planned delay: a nominal law
        reads a message at most ``timeout`` steps older than planned (one step more and the
        receiver is in the sensor-only law before the gather), plus one step of margin."""
        return self.steps.timeout + 2

    def resize(self, capacity: int) -> None:
        def grown(a: np.ndarray, fill, dtype) -> np.ndarray:
            out = np.full(capacity, fill, dtype=dtype)
            out[: a.size] = a
            return out

        self.own = grown(self.own, False, bool)
        self.fresh_run = grown(self.fresh_run, 0, np.int64)
        self.effective = grown(self.effective, False, bool)
        self.muted = grown(self.muted, False, bool)
        self.capacity = capacity

    def set_links(self, receiver: int, senders: list[int],
                  anchors_m: dict[int, float] | None = None) -> dict[int, int]:
        """Open the links ``receiver`` needs from ``senders``, close the others; returns
        {sender: link slot}. A pair already open keeps its link and its age. ``anchors_m``:
        per sender, front-to-front distance minus odometer difference (range loss)."""
        have = self.link_of.get(receiver, {})
        wanted = set(senders)
        gone = [link for s, link in have.items() if s not in wanted]
        if gone:
            self.links.remove(np.array(gone))
        keep = {s: link for s, link in have.items() if s in wanted}
        new = sorted(wanted - set(keep))
        if new:
            slots = self.links.add(np.array(new), np.full(len(new), receiver))
            self.extra_age = self.links.extra_age  # the table may have grown
            keep.update(zip(new, slots.tolist(), strict=True))
        if self.anchor_m.size < self.links.capacity:
            grown = np.zeros(self.links.capacity)
            grown[: self.anchor_m.size] = self.anchor_m
            self.anchor_m = grown
        for s, link in keep.items():
            self.anchor_m[link] = (anchors_m or {}).get(s, 0.0)
        if keep:
            self.link_of[receiver] = keep
        else:
            self.link_of.pop(receiver, None)
        return keep

    def drop(self, slot: int) -> None:
        """A slot that leaves: its links as receiver closed, its mode and mute reset."""
        self.set_links(slot, [])
        self.own[slot] = False
        self.fresh_run[slot] = 0
        self.effective[slot] = False
        self.muted[slot] = False

    def advance(self, odometer_m: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
        """One step of every link and of the hysteresis; returns (entered, recovered): the
        receivers whose own links turned stale, and those released after ``recovery_s``.
        ``odometer_m`` (per fleet slot) gives the links' distances for the range loss."""
        links = self.links
        muted = self.muted[links.sender] if self.muted.any() else None  # inactive: ignored
        distance = None
        if self.params.range_loss_start_m is not None and odometer_m is not None:
            # inactive links read slot -1 of the odometers: their distance is never used
            distance = np.abs(odometer_m[links.sender] - odometer_m[links.receiver]
                              + self.anchor_m)
        x = links.advance(distance_m=distance, muted=muted)
        self.extra_age = x
        stale, fresh = stale_and_fresh(x, links.active, links.receiver, self.capacity,
                                       self.steps.timeout, self.fresh_steps)
        self.own, self.fresh_run, entered, recovered = update_mode(
            self.own, self.fresh_run, stale, fresh, self.steps.recovery)
        return entered, recovered

    def describe_links(self, slot: int, ids: list) -> str:
        """``from <sender> extra age <x> s`` for each of the slot's own links (event detail)."""
        parts = []
        for sender, link in sorted(self.link_of.get(slot, {}).items()):
            age = int(self.extra_age[link]) * self.step_s
            parts.append(f"from {ids[sender]} extra age {age:.3g} s")
        return "; ".join(parts) if parts else "no own links"
