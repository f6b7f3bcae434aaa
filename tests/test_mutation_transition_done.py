"""When a transition ends: its hidden gaps all zero and the limiter no longer binding, to
1e-9 m/s^2 (``Transitions.apply``'s done test), on both sides of that tolerance.

Hand case: max jerk 5 m/s^3 at 0.1 s steps lets the command move 0.5 m/s^2 a step; from a
last command of -0.5 the limiter allows at most 0.0, so a wanted command w > 0 is held at
0 and misses by exactly w. Zero sensitivity keeps w the raw command whatever the offsets.
"""

from __future__ import annotations

import numpy as np
import pytest

from sumo_platoon.core.transition import TransitionParams, Transitions

STEP_S = 0.1


def _held_at_zero(wanted_mps2: float) -> Transitions:
    tr = Transitions(capacity=3, step_s=STEP_S, params=TransitionParams(max_jerk_mps3=5.0))
    assert tr.begin(1, np.array([1.0]), np.array([0.0]), accel_mps2=-0.5)
    tr._offset[:] = 0.0  # the hidden gap already walked to zero: only the limiter is left
    command = np.array([0.0, wanted_mps2, 0.0])
    tr.apply(command, np.zeros(3))
    assert command[1] == 0.0  # -0.5 + 5 x 0.1
    return tr


@pytest.mark.parametrize("missed_by, still_active", [
    (1e-9, True),        # exactly the tolerance: still limited, the transition goes on
    (1.005e-9, True),    # just above it
    (0.99e-9, False),    # below it: ended
    (0.0, False),
])
def test_a_transition_ends_once_the_limiter_misses_by_less_than_1e_9(missed_by, still_active):
    tr = _held_at_zero(missed_by)
    assert tr.any_active is still_active
    assert tr.active_slots.tolist() == ([1] if still_active else [])
