"""overrules.csv: every vehicle-step on which SUMO realised another speed than commanded.

The counting is core/authority.py's; this is the record a user reads: which CAV, when,
what it was told and what SUMO did, how hard it braked, and whether that was past the
vType's own deceleration (an emergency, with what SUMO's safe speed may have answered to:
the leader and its gap, the lane's end, the next light).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from sumo_platoon.sumo.csv_log import CsvLog

OVERRULES_CSV = "overrules.csv"
COLUMNS = ("time_s", "vehicle", "platoon", "member", "commanded_mps", "realised_mps",
           "accel_mps2", "emergency", "context")


class OverruleLog(CsvLog):
    def __init__(self, path: Path):
        super().__init__(path, COLUMNS)
        self.first_emergency: dict | None = None

    def add(self, time_s: float, fleet, slots: np.ndarray, authority, context_of) -> None:
        """The overruled ``slots`` of this step, with what ``authority`` (core/authority.py)
        found of each: what it was told at the last step, the acceleration SUMO realised,
        whether that braked past its vType's decel; ``context_of(vehicle)`` describes an
        emergency's surroundings."""
        for slot, told, accel, emergency in zip(
                slots.tolist(), authority.last_told_mps.tolist(),
                authority.last_accel_mps2.tolist(), authority.last_emergency.tolist(),
                strict=True):
            vid = fleet.ids[slot]
            platoon, member, _ = fleet.place_of(slot)
            context = context_of(vid) if emergency else ""
            if emergency and self.first_emergency is None:
                self.first_emergency = {"time_s": time_s, "vehicle": vid,
                                        "decel_mps2": -accel,
                                        "vtype_decel_mps2": float(fleet.max_decel[slot]),
                                        "context": context}
            self._row((f"{time_s:.6g}", vid, platoon, member, f"{told:.6g}",
                       f"{float(fleet.speed_mps[slot]):.6g}", f"{accel:.4g}", int(emergency),
                       context))
