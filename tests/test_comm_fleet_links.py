"""comm/fleet_links.py's FleetLinks by hand: links that follow a receiver's senders (a pair
that stays keeps its slot and its age), the per-slot mode from the links' ages, the range
loss's distance along the platoon, mutes, the event detail, and the sensor-only time gap."""

from __future__ import annotations

import numpy as np
import pytest

from sumo_platoon.comm.fleet_links import FleetLinks, degraded_time_gap_s
from sumo_platoon.comm.params import CommParams
from sumo_platoon.errors import ParameterError
from sumo_platoon.presets import preset
from sumo_platoon.stability.comm import smallest_string_stable_gap_s

STEP_S = 0.1


def test_a_pair_that_stays_keeps_its_link_and_its_age():
    fl = FleetLinks(CommParams(), STEP_S, capacity=4)
    assert fl.links.capacity == 16 and fl.capacity == 4 and fl.own.size == 4  # at least 16
    first = fl.set_links(2, [0, 1])
    fl.muted[0] = True  # sender 0 silent from its link's opening (fresh): ages 0, 1, 2
    for _ in range(3):
        fl.advance()
    assert fl.extra_age[first[0]] == 2 and fl.extra_age[first[1]] == 0
    again = fl.set_links(2, [0, 3])  # 1 dropped, 3 added, 0 kept with its age
    assert again[0] == first[0] and set(again) == {0, 3}
    assert again[3] == first[1] and fl.links.active[again[3]]  # the freed slot, reused
    fl.advance()
    assert fl.extra_age[again[0]] == 3 and fl.extra_age[again[3]] == 0  # the new one is fresh
    assert fl.set_links(2, []) == {} and 2 not in fl.link_of and not fl.links.active.any()


def test_the_mode_follows_the_timeout_and_the_recovery():
    # timeout 0.5 s = 5 steps, recovery 0.3 s = 3 fresh steps in a row
    fl = FleetLinks(CommParams(timeout_s=0.5, recovery_s=0.3), STEP_S, capacity=3)
    fl.set_links(1, [0])
    fl.set_links(2, [1])
    fl.muted[0] = True
    entered = []
    for _ in range(7):
        e, r = fl.advance()
        entered.append(e.tolist())
        assert not r.any()
    # ages 0 .. 6: stale (> 5) at the 7th step, for slot 1 only
    assert entered[:6] == [[False] * 3] * 6 and entered[6] == [False, True, False]
    assert fl.own.tolist() == [False, True, False]
    fl.muted[0] = False
    recovered = [fl.advance()[1].tolist() for _ in range(3)]
    assert recovered == [[False] * 3, [False] * 3, [False, True, False]] and not fl.own.any()
    assert fl.history_steps == 5 + 2


def test_drop_closes_a_slot_s_links_and_resets_its_mode():
    fl = FleetLinks(CommParams(timeout_s=0.5), STEP_S, capacity=3)
    fl.set_links(1, [0])
    fl.muted[0] = True
    for _ in range(7):
        fl.advance()
    assert fl.own[1] and fl.fresh_run[1] == 0
    fl.muted[1] = True
    fl.drop(1)
    assert not fl.own[1] and not fl.effective[1] and not fl.muted[1] and fl.link_of == {}
    assert not fl.links.active.any()


def test_resize_keeps_the_modes_and_grows_with_false():
    fl = FleetLinks(CommParams(), STEP_S, capacity=2)
    fl.own[1] = True
    fl.fresh_run[1] = 4
    fl.resize(5)
    assert fl.own.tolist() == [False, True, False, False, False]
    assert fl.fresh_run.tolist() == [0, 4, 0, 0, 0] and fl.muted.size == fl.effective.size == 5


def test_range_loss_reads_odometer_difference_plus_anchor():
    # loss rises from 0 at 100 m to 1 at 101 m: a link 50 m long always delivers, 200 m never
    params = CommParams(range_loss_start_m=100.0, range_loss_end_m=101.0, timeout_s=1.0)
    fl = FleetLinks(params, STEP_S, capacity=4)
    near = fl.set_links(1, [0], anchors_m={0: 30.0})[0]
    far = fl.set_links(3, [2], anchors_m={2: -250.0})[2]
    odometer = np.array([1020.0, 1000.0, 100.0, 50.0])
    ages = []
    for _ in range(5):
        fl.advance(odometer)
        ages.append((int(fl.extra_age[near]), int(fl.extra_age[far])))
    # near: |1020 - 1000 + 30| = 50 m; far: |100 - 50 - 250| = 200 m
    assert ages == [(0, 0), (0, 1), (0, 2), (0, 3), (0, 4)]  # far: nothing after its opening
    assert fl.anchor_m[near] == 30.0 and fl.anchor_m[far] == -250.0
    with pytest.raises(ParameterError, match="distances"):  # the range loss needs them
        fl.advance()


def test_describe_links_names_each_sender_and_its_extra_age():
    fl = FleetLinks(CommParams(timeout_s=1.0), STEP_S, capacity=3)
    fl.set_links(2, [1, 0])
    fl.muted[1] = True
    for _ in range(4):
        fl.advance()
    assert fl.describe_links(2, ["a", "b", "c"]) == "from a extra age 0 s; from b extra age 0.3 s"
    assert fl.describe_links(0, ["a", "b", "c"]) == "no own links"


def test_degraded_time_gap_is_fixed_or_the_smallest_stable_one_plus_the_margin():
    p = preset("hybrid-5.2")
    assert degraded_time_gap_s(p.ctg, 0.5, 0.1, 1.7) == 1.7
    h = smallest_string_stable_gap_s(p.ctg, 0.5)
    assert 0.5 < h < 5.0
    assert degraded_time_gap_s(p.ctg, 0.5, 0.25, None) == pytest.approx(h + 0.25)


def test_an_empty_fleet_then_grown_and_the_link_table_twice_the_fleet():
    fl = FleetLinks(CommParams(), STEP_S, capacity=0)  # a fleet that starts with no slot
    assert fl.capacity == 0 and fl.own.size == fl.fresh_run.size == fl.muted.size == 0
    fl.resize(3)
    assert fl.own.tolist() == [False] * 3 and fl.fresh_run.tolist() == [0] * 3
    assert FleetLinks(CommParams(), STEP_S, capacity=10).links.capacity == 20  # 2 x 10 > 16


def test_recovery_counts_ages_up_to_one_beacon_less_a_step_plus_the_latency_as_fresh():
    # one beacon a step and a constant latency of one step: a perfect link's age is 1, so
    # the fresh window is 1 step; an age of 2 (one message not sent) breaks the fresh run
    params = CommParams(latency_min_s=0.1, latency_max_s=0.1, timeout_s=0.5, recovery_s=0.3)
    fl = FleetLinks(params, STEP_S, capacity=2)
    assert fl.fresh_steps == 1
    fl.set_links(1, [0])
    recovered_at = []
    for t in range(16):
        fl.muted[0] = t < 6 or t == 8  # silent at 0 .. 5 (stale at t = 6, age 6) and at 8
        entered, recovered = fl.advance()
        if entered[1]:
            assert t == 6
        if recovered[1]:
            recovered_at.append(t)
    # ages 1 at 7 and 8 (fresh run 1, 2), 2 at 9 (not fresh: run 0), 1 from 10: run 3 at 12
    assert recovered_at == [12]


def test_a_link_without_an_anchor_measures_the_odometer_difference_alone():
    # loss 0 at 100 m, 1 at 101 m: exactly 100 m apart always delivers (an anchor of 1 m
    # would make it 101 m: never)
    params = CommParams(range_loss_start_m=100.0, range_loss_end_m=101.0, timeout_s=1.0)
    fl = FleetLinks(params, STEP_S, capacity=2)
    link = fl.set_links(1, [0])[0]
    assert fl.anchor_m[link] == 0.0
    for _ in range(5):
        fl.advance(np.array([300.0, 200.0]))
        assert fl.extra_age[link] == 0


def test_drop_resets_the_fresh_run():
    fl = FleetLinks(CommParams(), STEP_S, capacity=3)
    for _ in range(4):
        fl.advance()
    assert fl.fresh_run.tolist() == [4, 4, 4]  # no links: fresh
    fl.drop(2)
    assert fl.fresh_run.tolist() == [4, 4, 0]
