"""The slot controller's side of the link model: which terms age, and the aged look-ups."""

import numpy as np
import pytest

from sumo_platoon.comm.surface import aged_offsets, communicated_terms
from sumo_platoon.core.history import ACCEL, POSITION, SPEED, StateHistory
from sumo_platoon.core.roles import cs_spec, ctg_spec, row_layout
from sumo_platoon.errors import ParameterError
from sumo_platoon.presets import preset

STEP = 0.1


def _history(n=5, steps=30, seed=0):
    history = StateHistory(n, 2.0, STEP)
    rng = np.random.default_rng(seed)
    for _ in range(steps):
        history.push(rng.normal(size=n), rng.normal(size=n), rng.normal(size=n))
    return history


def _quantity_of(samples_pva, quantity):
    return samples_pva[{POSITION: 0, SPEED: 1, ACCEL: 2}[int(quantity)]]


@pytest.mark.parametrize("role", ["ctg-r2", "cs-leader", "cs-pred-leader"])
def test_aged_look_ups_read_the_sample_of_the_message(role):
    if role == "ctg-r2":
        p = preset("ctg-r2-5.2")
        spec, targets, leader_is_pred = ctg_spec(p, 3, (5.0, 5.0), (1.0, 1.0)), np.array([4, 3, 2]), False
    elif role == "cs-leader":
        p = preset("hybrid-5.2")
        spec, targets, leader_is_pred = cs_spec(p, 5.0, (5.0, 5.0), 1.0, 1.0), np.array([4, 3, 1]), False
    else:  # hybrid vehicle 2: its leader is its predecessor
        p = preset("hybrid-5.2")
        spec, targets, leader_is_pred = cs_spec(p, 5.0, (5.0,), 1.0, 1.0), np.array([4, 3, 3]), True
    layout = row_layout(spec, STEP, False)
    comm = communicated_terms(layout.target, layout.quantity, spec.law, leader_is_pred)
    # sensed: own terms and the predecessor's position and speed; the rest is a message
    expected = (layout.target != 0) & ((layout.quantity == ACCEL) | ((layout.target >= 2) & (not leader_is_pred)))
    assert comm.tolist() == expected.tolist()
    assert comm.any() and (~comm).any()
    if role == "ctg-r2":
        assert comm[(layout.target == 2)].all()
    history = _history()
    planned = history.plan(targets[layout.target], layout.quantity, layout.delay_steps)
    # one link per communicating target: link slot = target index - 1; extra ages 3 and 7 steps
    link = np.where(comm, layout.target - 1, -1)
    extra = np.array([3, 7])
    offsets = aged_offsets(planned, layout.delay_steps, link, extra, 3 * history.n_vehicles, history.capacity)
    samples = history.take(offsets, out=np.empty(offsets.shape))
    for k in range(layout.target.size):
        age = layout.delay_steps[k] + (extra[link[k]] if link[k] >= 0 else 0)
        direct = history.lookup(np.array([targets[layout.target[k]]]), np.array([float(age)]))
        assert samples[k] == _quantity_of(direct, layout.quantity[k])[0]


def test_perfect_link_leaves_the_plan_as_it_is():
    planned = np.array([10, 20, 30])
    out = aged_offsets(planned, np.array([1, 2, 0]), np.array([0, -1, 1]), np.array([0, 0]), 15, 12)
    assert out.tolist() == planned.tolist()


def test_aged_look_up_is_held_at_the_oldest_sample():
    out = aged_offsets(np.array([100]), np.array([3]), np.array([0]), np.array([50]), 15, 12)
    assert out.tolist() == [100 - 8 * 15]  # 3 + 8 = capacity - 1
    with pytest.raises(ParameterError, match="exceeds"):
        aged_offsets(np.array([100]), np.array([13]), np.array([0]), np.array([0]), 15, 12)
    with pytest.raises(ParameterError, match="law"):
        communicated_terms(np.array([0]), np.array([0]), "acc")


# comm/surface.py's refusal of planned delays the history cannot hold, on both sides.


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
