"""The formation step's compiled calls (core/step_kernels.py: leaders_ahead, front_to_front,
links_moved) on hand numbers, both sides of each condition, and against the numpy
expressions they replaced (sumo/membership.py, core/fleet_formation.py before issue 24's
second pass)."""

from __future__ import annotations

import numpy as np

from sumo_platoon.core import step_kernels as k

SLOT = np.intp


def test_leaders_ahead_beyond_range_is_none_and_unknown_listed():
    gaps = np.array([10.0, 150.0, 150.0001, -1.0, 20.0, 200.0])
    ahead = np.array([3, 4, 5, -2, -2, -2], dtype=SLOT)
    unknown = np.empty(6, dtype=SLOT)
    n = k.leaders_ahead(gaps, 150.0, ahead, unknown)
    # at the range it counts, past it it is none; a -2 beyond range is none, not unknown
    assert ahead.tolist() == [3, 4, -1, -2, -2, -1]
    assert n == 2 and unknown[:n].tolist() == [3, 4]


def test_leaders_ahead_none_unknown():
    ahead = np.array([0, 1], dtype=SLOT)
    assert k.leaders_ahead(np.array([1.0, 2.0]), 100.0, ahead, np.empty(2, dtype=SLOT)) == 0
    assert ahead.tolist() == [0, 1]


def test_front_to_front_adds_min_gap_and_the_length_ahead():
    length = np.array([4.0, 5.0, 12.0])
    min_gap = np.array([2.5, 2.0, 3.0])
    out = np.empty(3)
    k.front_to_front(np.array([10.0, 20.0, -1.0]), np.array([1, 2, -1], dtype=SLOT),
                     np.array([0, 1, 2], dtype=SLOT), min_gap, length, out)
    # nothing ahead: slot 0's length, as np.where(ahead >= 0, ahead, 0) gave
    assert out.tolist() == [10.0 + 2.5 + 5.0, 20.0 + 2.0 + 12.0, -1.0 + 3.0 + 4.0]


def _numpy_links_moved(cav, ahead, ftf, pos, link_before, ahead_before, tol):
    nothing = ahead == -1
    link = ftf - (pos[ahead] - pos[cav])
    link[nothing] = np.nan
    moved = ~(np.abs(link - link_before[cav]) <= tol)
    moved &= ~nothing
    moved |= ahead != ahead_before[cav]
    return link, moved


def test_links_moved_each_case():
    pos = np.array([100.0, 130.0, 160.0, 0.0])
    cav = np.array([0, 1, 2, 3], dtype=SLOT)
    ahead = np.array([1, 2, -1, 0], dtype=SLOT)
    ftf = np.array([30.0, 30.02, 0.0, 105.0])
    link_before = np.array([0.0, 0.0, 5.0, np.nan])
    ahead_before = np.array([1, 2, -1, 0], dtype=SLOT)
    link, moved = np.empty(4), np.empty(4, dtype=np.bool_)
    n = k.links_moved(cav, ahead, ftf, pos, link_before, ahead_before, 0.01, link, moved)
    # 0: link 0 as held; 1: 0.02 off, past 1 cm; 2: nothing ahead (NaN, not moved);
    # 3: a NaN link held, so moved
    assert link[0] == 0.0 and abs(link[1] - 0.02) < 1e-12 and np.isnan(link[2])
    assert link[3] == 5.0
    assert moved.tolist() == [False, True, False, True] and n == 2
    # within the tolerance: not moved; another vehicle ahead: moved whatever the link
    ahead_before2 = np.array([3, 2, 0, 0], dtype=SLOT)
    ftf[1] = 30.005
    n = k.links_moved(cav, ahead, ftf, pos, link_before, ahead_before2, 0.01, link, moved)
    assert moved.tolist() == [True, False, True, True] and n == 3


def test_links_moved_equals_the_numpy_expressions():
    rng = np.random.default_rng(24)
    for _ in range(50):
        n_slots = 12
        pos = rng.uniform(0, 500, n_slots)
        cav = rng.permutation(n_slots)[:8].astype(SLOT)
        ahead = rng.integers(-1, n_slots, 8).astype(SLOT)
        ftf = rng.uniform(5, 60, 8)
        link_before = np.where(rng.random(n_slots) < 0.2, np.nan, rng.uniform(-1, 1, n_slots))
        link_before[cav[:3]] = (ftf - (pos[ahead] - pos[cav]))[:3]  # some held exactly
        ahead_before = np.where(rng.random(n_slots) < 0.8, -1, 0).astype(SLOT)
        ahead_before[cav] = np.where(rng.random(8) < 0.7, ahead, -1)
        want_link, want_moved = _numpy_links_moved(cav, ahead, ftf, pos, link_before,
                                                   ahead_before, 0.01)
        link, moved = np.empty(8), np.empty(8, dtype=np.bool_)
        n = k.links_moved(cav, ahead, ftf, pos, link_before, ahead_before, 0.01, link, moved)
        np.testing.assert_array_equal(link, want_link)  # bit for bit, NaNs where none
        assert moved.tolist() == want_moved.tolist()
        assert n == int(np.count_nonzero(want_moved))
