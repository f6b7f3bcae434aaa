"""Controlled CAVs open gaps for vehicles that must merge in beside them (engine side).

Each step, for the vehicles on the run's merge lanes (scenario/merge_lanes.py: lanes that
end, lanes a rerouter may close) that want a strategic change (SUMO's lane-change state),
the vehicle right behind them on the target lane is looked up; where that is a controlled
CAV, its command is capped by the gap-opening law (core/merging.py) for this step. A CAV
on a merge lane that wants to leave it is a merger like any other: the CAVs beside it open
a gap, SUMO's lane-change model takes it when it is safe.
"""

from __future__ import annotations

import numpy as np

from sumo_platoon.core.merging import MERGE_LOOKAHEAD_M, gap_opening_accel_mps2


class GapOpening:
    def __init__(self, adapter, ending_lanes: frozenset[str], closable_lanes: frozenset[str]):
        self.adapter = adapter
        self.ending = sorted(ending_lanes)
        self.closable = sorted(closable_lanes - ending_lanes)
        self._length: dict[str, float] = {}
        self.yield_steps = 0  # vehicle-steps on which a CAV's command was capped for a merger
        self.mergers_helped: set[str] = set()

    def __bool__(self) -> bool:
        return bool(self.ending or self.closable)

    def caps(self, fleet) -> tuple[np.ndarray, np.ndarray]:
        """(controlled slots, their command caps in m/s^2) for this step."""
        ad = self.adapter
        rows: dict[int, tuple[float, float, float, str]] = {}
        for lane, anywhere in [(x, False) for x in self.ending] + [(x, True) for x in self.closable]:
            vehicles = ad.lane_vehicles(lane)
            if not vehicles:
                continue
            if not anywhere:
                length = self._length.get(lane)
                if length is None:
                    length = self._length[lane] = ad.lane_length_m(lane)
            for vid in vehicles:
                if not anywhere and length - ad.position_on_lane_m(vid) > MERGE_LOOKAHEAD_M:
                    continue
                direction = ad.strategic_wish(vid)
                if direction == 0:
                    continue
                behind = ad.follower_beside(vid, direction)
                if behind is None:
                    continue
                fid, gap = behind
                slot = fleet.slot_of.get(fid)
                if slot is None or not fleet.is_controlled[slot]:
                    continue
                speed, length_m = ad.speed_and_length(vid)
                if slot not in rows or gap < rows[slot][0]:  # the nearest merger binds
                    rows[slot] = (gap, speed, length_m, vid)
        if not rows:
            return np.zeros(0, dtype=np.intp), np.zeros(0)
        slots = np.fromiter(rows, dtype=np.intp, count=len(rows))
        gap, speed, length, _ = (np.array(c) for c in zip(*rows.values(), strict=True))
        caps = gap_opening_accel_mps2(gap.astype(float), fleet.speed_mps[slots],
                                      speed.astype(float), length.astype(float))
        binding = np.isfinite(caps)
        self.yield_steps += int(np.count_nonzero(binding))
        self.mergers_helped.update(r[3] for r, b in zip(rows.values(), binding, strict=True) if b)
        return slots[binding], caps[binding]
