"""comm/surface.py's refusal of planned delays the history cannot hold, on both sides."""

import numpy as np
import pytest

from sumo_platoon.comm.surface import aged_offsets
from sumo_platoon.errors import ParameterError

CAPACITY, ROW = 12, 15  # samples up to 11 steps old


@pytest.mark.parametrize("link", [0, -1])  # a communicated term, a sensed one
def test_a_planned_delay_of_capacity_minus_one_steps_is_held(link):
    # an 11-step look-up reads the oldest sample; a message 4 steps late is held there (no room)
    out = aged_offsets(np.array([200]), np.array([CAPACITY - 1]), np.array([link]), np.array([4]),
                       ROW, CAPACITY)
    assert out.tolist() == [200]
    # 10 steps planned: room for one step of extra age on the communicated term only
    out = aged_offsets(np.array([200]), np.array([CAPACITY - 2]), np.array([link]), np.array([4]),
                       ROW, CAPACITY)
    assert out.tolist() == [200 - ROW if link == 0 else 200]


@pytest.mark.parametrize("link", [0, -1])
def test_a_planned_delay_of_capacity_steps_is_refused(link):
    with pytest.raises(ParameterError, match="a planned delay already exceeds the history"):
        aged_offsets(np.array([200, 300]), np.array([3, CAPACITY]), np.array([0, link]),
                     np.array([0]), ROW, CAPACITY)
