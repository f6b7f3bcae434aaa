"""Who is ahead of each CAV, for the formation: SUMO's leader, asked only where it can have
changed.

``vehicle.getLeader`` is the dearest call of the step loop (about 3 µs each, measured as
0.36× SUMO's native CACC per vehicle-step on the dynamic corridor, against 0.12× for
getSpeed, getDistance and setSpeed together). The lanes' own vehicle lists tell most of
it at a fraction of the cost: a lane lists the vehicles whose front is on it, upstream
first, so the vehicle after a CAV in its lane's list is the one directly ahead of it on
that lane. Where that is the vehicle the fleet already has ahead of the CAV, with a known
link, nothing changed: the gap follows from the odometers, as the laws' own does. Only
the CAVs where it is not (a cut-in, a lane change, a new CAV, a vehicle ahead that left)
and those first on their lane (their leader is on a lane further along their route, or
none is) ask SUMO's getLeader, which sees across edges and junctions. The answer is the
one getLeader gives for every CAV under SUMO's default lane-changing model, where a
vehicle is on one lane at a time; the sublane model's partial lane occupation is
getLeader's alone, so ``plan.leaders_from_lanes`` is off there.
"""

from __future__ import annotations

from collections.abc import Sequence
from itertools import repeat

import numpy as np

from sumo_platoon.core.fleet import Fleet


class LaneLeaders:
    """Who is ahead of each CAV, formation after formation (see the module). It keeps the
    lane each CAV was on at the last formation: a CAV that has changed lanes or crossed
    onto the next one since asks getLeader again, because its link (front-to-front minus
    the odometers' difference) holds only while both drove the same path; two paths of a
    junction's internal lanes or a merge differ by millimetres (measured: 1.2 mm at the
    test junction), and getLeader measures it again there, as it did every step before."""

    def __init__(self) -> None:
        self._lane_of: dict[str, str] = {}

    def find(self, adapter, fleet: Fleet, cav_ids: Sequence[str], cav_slots: np.ndarray,
             range_m: float) -> tuple[list[str], np.ndarray]:
        """(leader id, gap) of each CAV as ``adapter.leaders`` gives them (gap: bumper to
        bumper minus the CAV's minGap; '' and -1 when none within ``range_m``), asking
        getLeader only for the CAVs whose vehicle directly ahead on their lane is not the
        one known, or whose lane is not the one of the last formation."""
        n = len(cav_ids)
        lanes = adapter.lane_ids(cav_ids)
        same_lane = np.fromiter(map(str.__eq__, lanes, map(self._lane_of.get, cav_ids,
                                                              repeat("", n))), bool, count=n)
        self._lane_of = dict(zip(cav_ids, lanes, strict=True))
        ahead_on_lane: dict[str, str] = {}
        for listed in map(adapter.lane_vehicles, set(lanes)):
            ahead_on_lane.update(zip(listed, listed[1:], strict=False))  # each with the next
        seen = list(map(ahead_on_lane.get, cav_ids))  # None: first on its lane
        seen_slot = np.fromiter(map(fleet.slot_of.get, seen, repeat(-2, n)), np.intp, count=n)
        known = fleet.ahead[cav_slots]
        safe = np.where(known >= 0, known, 0)
        odometer = fleet.odometer_m
        gaps = (odometer[safe] - odometer[cav_slots] + fleet.link_m[cav_slots]
                - fleet.length_m[safe] - fleet.min_gap_m[cav_slots])
        confirmed = same_lane & (seen_slot == known) & (known >= 0) & np.isfinite(gaps)
        leader_ids = list(map(fleet.ids.__getitem__, safe.tolist()))
        ask = np.flatnonzero(~confirmed).tolist()
        if ask:
            asked = adapter.leaders([cav_ids[j] for j in ask], range_m)
            for j, (vid, gap) in zip(ask, asked, strict=True):
                leader_ids[j] = vid
                gaps[j] = gap
        return leader_ids, gaps
