"""The incident watch's compiled call (core/step_kernels.py: hard_braking) on hand numbers,
both sides of its threshold, and against the numpy expressions it replaced
(sumo/incidents.py before issue 24's fourth pass)."""

from __future__ import annotations

import numpy as np

from sumo_platoon.core import step_kernels as k

SLOT = np.intp


def test_hard_braking_gathers_and_lists_those_past_one_mps2():
    speed = np.array([9.0, 20.0, 19.0, 30.0, 5.0])
    slots = np.array([1, 3, 4, 2], dtype=SLOT)
    before = np.array([20.1, 30.0, 5.11, np.nan])  # 1.0, 0.0, 1.1 m/s^2 over 0.1 s; NaN
    now, decel, hard = np.empty(4), np.empty(4), np.empty(4, dtype=SLOT)
    n = k.hard_braking(speed, slots, before, 0.1, now, decel, hard)
    assert now.tolist() == [20.0, 30.0, 5.0, 19.0]
    assert decel[1] == 0.0 and np.isnan(decel[3])
    assert abs(decel[0] - 1.0) < 1e-9 and abs(decel[2] - 1.1) < 1e-9
    # 1.0000000000000142 (20.1 - 20.0 in doubles) is past 1; 0 and NaN are not
    assert decel[0] > 1.0
    assert n == 2 and hard[:n].tolist() == [0, 2]


def test_hard_braking_none_past_the_threshold():
    hard = np.empty(2, dtype=SLOT)
    n = k.hard_braking(np.array([10.0, 10.0]), np.array([0, 1], dtype=SLOT),
                       np.array([10.09, 9.0]), 0.1, np.empty(2), np.empty(2), hard)
    assert n == 0  # 0.9 m/s^2 and an acceleration


def test_hard_braking_equals_the_numpy_expressions():
    rng = np.random.default_rng(24)
    speed = rng.uniform(0.0, 35.0, 64)
    slots = rng.permutation(64)[:40].astype(SLOT)
    before = speed[slots] + rng.normal(0.0, 0.3, 40)
    before[::7] = np.nan
    dt = 0.1
    now, decel, hard = np.empty(40), np.empty(40), np.empty(40, dtype=SLOT)
    n = k.hard_braking(speed, slots, before, dt, now, decel, hard)
    speeds = speed[slots]
    expected = (before - speeds) / dt
    assert now.tobytes() == speeds.tobytes()
    assert decel.tobytes() == expected.tobytes()  # to the bit, NaNs where they were
    assert 0 < n < 40 and hard[:n].tolist() == (expected > 1.0).nonzero()[0].tolist()
