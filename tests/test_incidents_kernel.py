"""The incident watch's compiled call (core/step_kernels.py: hard_braking) on hand numbers,
both sides of its threshold, and against the numpy expressions it replaced
(sumo/incidents.py before issue 24's fourth pass)."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np

from sumo_platoon.core import step_kernels as k
from sumo_platoon.sumo.incidents import IncidentWatch, first_line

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


def test_hard_braking_exactly_one_mps2_is_not_hard_the_next_double_is():
    # over dt = 1 s to 0 m/s the deceleration is the speed before, bit for bit
    hard = np.empty(2, dtype=SLOT)
    n = k.hard_braking(np.zeros(2), np.array([0, 1], dtype=SLOT),
                       np.array([1.0, np.nextafter(1.0, 2.0)]), 1.0, np.empty(2),
                       np.empty(2), hard)
    assert n == 1 and hard[0] == 1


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


# -- the watch around the call (sumo/incidents.py: IncidentWatch), on stand-ins ----------

def _engine(bound_mps2=8.0, step_s=0.1, arrived=(), teleported=()):
    adapter = SimpleNamespace(emergency_decel_mps2=lambda vid: bound_mps2,
                              gone_by_kind=lambda: (list(arrived), list(teleported), []))
    return SimpleNamespace(adapter=adapter, scenario=SimpleNamespace(step_s=step_s))


def _state(ids, speeds, slots=None, start_s=0.0, **fleet):
    fleet = SimpleNamespace(speed_mps=np.asarray(speeds, dtype=float), **fleet)
    slots = np.arange(len(ids)) if slots is None else np.asarray(slots, dtype=SLOT)
    return SimpleNamespace(cav_ids=ids, cav_slots=slots, fleet=fleet, start_time_s=start_s,
                           steps_done=0)


def test_braking_exactly_1e_9_past_the_bound_is_not_noted_1_005e_9_is():
    # over dt = 1 s to 0 m/s the deceleration is the speed before, bit for bit
    engine, ids = _engine(bound_mps2=8.0), ["on", "past", "at", "under"]
    watch = IncidentWatch()
    watch._sense(engine, _state(ids, [8.0 + 1e-9, 8.0 + 1.005e-9, 8.0, 8.0 - 0.5e-9]), 0.0)
    watch._sense(engine, _state(ids, [0.0, 0.0, 0.0, 0.0]), 1.0)
    assert watch.counts["emergency_decel"] == 1 and watch.first["vehicle"] == "past"
    assert watch.first["time_s"] == 1.0
    assert "braked at 8 m/s^2 (from 8 to 0 m/s in 1 s), past its vType's 8 m/s^2" \
        in watch.first["what"]


def test_one_cav_braking_hard_gets_its_own_buffers():
    # the watch's arrays start empty and are sized on the first comparison (one CAV: 1)
    engine, watch = _engine(bound_mps2=5.0), IncidentWatch()
    watch._sense(engine, _state(["a"], [20.0]), 0.0)
    watch._sense(engine, _state(["a"], [19.0]), 0.1)  # 10 m/s^2
    watch._sense(engine, _state(["a"], [18.0]), 0.2)
    assert watch.counts["emergency_decel"] == 2 and watch.first["time_s"] == 0.1
    assert watch._speeds.tolist() == [18.0] and watch._spare.tolist() == [19.0]


def test_the_watch_reads_each_cavs_slot_and_matches_ids_that_changed():
    engine, watch = _engine(bound_mps2=9.0), IncidentWatch()
    watch._sense(engine, _state(["a", "b"], [0.0, 30.0, 20.0], slots=[2, 1]), 0.0)
    # b left, c came: a's 20 -> 18 m/s is 20 m/s^2; c has nothing before (NaN: not hard)
    watch._sense(engine, _state(["c", "a"], [18.0, 0.0, 5.0], slots=[1, 0]), 0.1)
    assert watch.counts["emergency_decel"] == 1 and watch.first["vehicle"] == "a"
    assert np.isnan(watch._decel[0]) and abs(watch._decel[1] - 20.0) < 1e-9
    # the same time again is no step: nothing compared, nothing kept
    watch._sense(engine, _state(["c", "a"], [0.0, 0.0, 0.0], slots=[1, 0]), 0.1)
    assert watch.counts["emergency_decel"] == 1 and watch._speeds.tolist() == [0.0, 18.0]


def test_the_earliest_incident_is_first_within_1e_9_s():
    watch = IncidentWatch()
    watch._note("collision", 2.0000000004, "a", "x")
    assert watch.first["time_s"] == 2.0  # rounded to 1e-9 s
    watch._note("collision", 2.0 - 1e-9, "b", "x")  # not earlier than 1e-9 s before
    assert watch.first["vehicle"] == "a"
    watch._note("collision", 2.0 - 1.005e-9, "c", "x")
    assert watch.first["vehicle"] == "c" and watch.first["time_s"] == 1.999999999
    watch._note("teleported", 1.5, "d", "y")
    assert watch.first == {"time_s": 1.5, "vehicle": "d", "kind": "teleported", "what": "y"}
    assert watch.counts == {"emergency_decel": 0, "teleported": 1, "vanished": 0,
                            "collision": 3}


def test_told_more_than_its_accel_allows_and_arrived_is_vanished():
    # told 12 from 10 m/s with 20 m/s^2 over 0.1 s: 12 > 10 + 2 + 1e-6 only past 1e-6
    told = np.array([12.0 + 1.005e-6, 12.0 + 1e-6, 50.0, np.nan, 50.0])
    fleet = dict(slot_of={"a": 0, "b": 1, "c": 2, "d": 3, "e": 4},
                 authority=SimpleNamespace(told_mps=told),
                 max_accel=np.array([20.0, 20.0, 20.0, 20.0, np.nan]))
    state = _state(["a", "b", "c", "d", "e", "x"], [10.0] * 5, slots=[0, 1, 2, 3, 4, 0],
                   start_s=100.0, **fleet)
    # e, no accel bound: 9 m/s^2, 50 > 49.05 + 0.9
    state.fleet.speed_mps = np.array([10.0, 10.0, 10.0, 10.0, 49.05])
    engine = _engine(step_s=0.1, arrived=["a", "b", "c", "d", "e", "gone"],
                     teleported=["x", "y"])
    watch = IncidentWatch()
    watch.stepped(engine, state, 4)
    assert watch.counts["vanished"] == 3 and watch.counts["teleported"] == 1
    # at one time the first noted stays: the teleport (noted before the arrivals)
    assert watch.first["time_s"] == 100.5 and watch.first["vehicle"] == "x"
    assert watch._time_s == 100.4  # sensed at the step's own time
    watch.stopped(engine, SimpleNamespace(**{**vars(state), "steps_done": 7}))
    assert watch._time_s == 100.7


def test_a_collision_names_the_cav_in_it_and_the_status_line():
    watch = IncidentWatch()
    crash = SimpleNamespace(time_s=3.0, collider="car", victim="cav", lane="e_0")
    watch.add_collisions([crash, SimpleNamespace(time_s=1.0, collider="p", victim="q",
                                                 lane="e_0")], {"cav"})
    found = watch.summary()
    assert found == {"count": 1, "emergency_decel": 0, "teleported": 0, "vanished": 0,
                     "collision": 1, "first": {"time_s": 3.0, "vehicle": "cav",
                                               "kind": "collision",
                                               "what": "car ran into cav on e_0"}}
    assert first_line(found) == ("incidents (1; first at t = 3 s, cav: collision, "
                                 "car ran into cav on e_0)")
    assert IncidentWatch().summary() is None
