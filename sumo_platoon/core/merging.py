"""Gap opening for a vehicle that must merge in ahead (an on-ramp, a lane that ends or closes).

SUMO's own drivers open a gap for a blocked merger through their lane-change model's speed
request, which a speed set over TraCI replaces: a controlled CAV would never let anyone in,
and the merger stops at its lane's end. Here the CAV directly behind the merger's place on
the target lane follows the merger as a virtual leader under a constant-time-gap law,

    u = k_gap (gap - h v) + k_speed (v_merger - v),   u >= -MERGE_DECEL_MPS2,

a cap on its command (the lower of the two), so a gap of h v opens at a bounded, comfortable
deceleration; once the merger is in, it is the CAV's leader like any other (a cut-in). A
merger whose front is already behind the CAV's front merges behind it: no cap. Behind a
merger at constant speed the loop's characteristic polynomial is
s^2 + (k_speed + k_gap h) s + k_gap (a lag-free follower), stable for any positive gains;
these are soft (poles at -0.375 +- 0.33i 1/s): the merger is a courtesy, not a collision.
"""

from __future__ import annotations

import numpy as np

MERGE_TIME_GAP_S = 1.0  # the gap a CAV opens for a merger: 1 s at its speed
MERGE_GAIN_GAP = 0.25  # 1/s^2
MERGE_GAIN_SPEED = 0.5  # 1/s
MERGE_DECEL_MPS2 = 2.0  # never brakes harder for a merger (an emergency is SUMO's)
MERGE_LOOKAHEAD_M = 250.0  # a merger this close to its lane's end is watched


def gap_opening_accel_mps2(gap_m: np.ndarray, speed_mps: np.ndarray,
                           merger_speed_mps: np.ndarray, merger_length_m: np.ndarray
                           ) -> np.ndarray:
    """The cap on the command of CAVs behind mergers: ``gap_m`` from the CAV's front to the
    merger's rear (negative while they overlap), +inf where the merger's front is behind
    the CAV's front."""
    gap = np.asarray(gap_m, dtype=float)
    v = np.asarray(speed_mps, dtype=float)
    law = (MERGE_GAIN_GAP * (gap - MERGE_TIME_GAP_S * v)
           + MERGE_GAIN_SPEED * (np.asarray(merger_speed_mps, dtype=float) - v))
    capped = np.maximum(law, -MERGE_DECEL_MPS2)
    return np.where(gap > -np.asarray(merger_length_m, dtype=float), capped, np.inf)
