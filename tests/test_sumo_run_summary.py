"""The manifest's summary of a run (sumo/run_summary.py), on a hand-made run state: no SUMO.

The state, fleet, options and gap opening are stand-ins holding just what the summary
reads, so every count, share and rate is checked against numbers worked out by hand.
"""

from __future__ import annotations

import math
from types import SimpleNamespace as NS

import pytest

from sumo_platoon.sumo.run_summary import (
    FindingCount,
    _ranges,
    run_summary,
    vehicle_records,
)


def test_ranges_join_runs_of_three_or_more():
    assert _ranges([2, 3, 4, 7]) == "2-4, 7"
    assert _ranges([2, 3]) == "2, 3"  # a run of two stays two numbers
    assert _ranges([2, 4]) == "2, 4"
    assert _ranges([1, 2, 3, 5, 6, 7, 8, 10]) == "1-3, 5-8, 10"
    assert _ranges([5]) == "5"
    assert _ranges([]) == ""


def test_a_findings_warning_counts_its_platoons_and_sizes():
    one = FindingCount(index=0, first_time_s=12.5, first_platoon=3, platoons={3}, sizes={4})
    assert one.message("prop 3 violated") == (
        "prop 3 violated: 1 platoon formed so (n = 4 as checked), the first, platoon 3, at "
        "t = 12.5 s (platoons.csv has an 'unstable' row for each)")
    two = FindingCount(index=1, first_time_s=2.0, first_platoon=0, platoons={0, 5},
                       sizes={6, 2, 3, 4})
    assert two.message("x").startswith(
        "x: 2 platoons formed so (n = 2-4, 6 as checked), the first, platoon 0, at t = 2 s")


class _Fleet:
    """authority_of and the run's counters, as the engine's fleet gives them."""

    def __init__(self, per_vehicle, comm=None):
        self.per_vehicle = per_vehicle
        commanded = sum(v[0] for v in per_vehicle.values())
        overruled = sum(v[1] for v in per_vehicle.values())
        emergencies = sum(v[2] for v in per_vehicle.values())
        self.authority = NS(total_commanded=commanded, total_overruled=overruled,
                            total_emergencies=emergencies)
        self.collision_brakings = 7
        self.comm = comm
        self.degraded_steps = 30
        self.floored_steps = 4
        self.controlled_steps = 120

    def authority_of(self, vid):
        return self.per_vehicle.get(vid, (0, 0, 0))


def _state(declared=None, comm=None, controlled=("a", "b")):
    records = {
        "a": {"id": "a", "kind": "cav", "system": "hybrid", "platoon": 0, "member": 1},
        "b": {"id": "b", "kind": "cav", "system": "hybrid"},
        "h": {"id": "h", "kind": "other"},
        "c": {"id": "c", "kind": "cav", "system": "cs"},  # never commanded: NaN authority
    }
    fleet = _Fleet({"a": (100, 10, 1), "b": (50, 0, 0), "c": (0, 0, 0)}, comm)
    return NS(plan=NS(declared_records=declared), records=records, fleet=fleet,
              steps_done=200, n_steps=300, start_time_s=1.5, controlled_ids=list(controlled),
              collisions=[NS(time_s=3.0, follower="b")], warnings=["w"])


def test_the_vehicle_records_of_a_user_scenario_carry_each_cavs_authority():
    rows = vehicle_records(_state())
    by_id = {r["id"]: r for r in rows}
    assert by_id["a"]["platoon"] == 0 and by_id["a"]["member"] == 1  # its own place kept
    assert by_id["b"]["platoon"] == -1 and by_id["b"]["member"] == 0  # never in a platoon
    assert by_id["a"]["commanded_steps"] == 100 and by_id["a"]["overruled_steps"] == 10
    assert by_id["a"]["emergency_steps"] == 1 and by_id["a"]["authority"] == 0.9
    assert by_id["b"]["authority"] == 1.0
    assert math.isnan(by_id["c"]["authority"])
    assert "authority" not in by_id["h"]  # not a CAV


def test_the_vehicle_records_of_a_corridor_are_its_declared_ones():
    declared = [{"id": "a", "role": "member", "platoon": 0, "member": 1},
                {"id": "p0.v0", "role": "leader", "platoon": 0, "member": 0}]
    rows = vehicle_records(_state(declared=declared))
    assert [r["id"] for r in rows] == ["a", "p0.v0"]
    assert rows[0]["authority"] == 0.9 and rows[0]["commanded_steps"] == 100
    assert "authority" not in rows[1]


def _summary(state, wall_s=2.0, comm_outages=()):
    options = NS(sense_method="getters", io_only=False, comm_outages=comm_outages)
    gaps = NS(yield_steps=11, mergers_helped={"m1", "m2"})
    return run_summary(state, "ok", None, wall_s, step_s=0.1, options=options, gaps=gaps,
                       first_emergency={"t": 1.0}, timing_s={"step": 0.5, "sense": 0.25})


def test_the_run_summary_counts_and_rates_by_hand():
    s = _summary(_state())
    assert (s["status"], s["reason"], s["steps"], s["steps_planned"]) == ("ok", None, 200, 300)
    assert s["simulated_s"] == pytest.approx(20.0)  # 200 steps of 0.1 s
    assert s["control_start_s"] == 1.5 and s["wall_time_s"] == 2.0
    assert s["vehicles_driven"] == 3  # the CAVs a, b, c; not h
    assert s["collision_braking_vehicle_steps"] == 7
    assert s["gap_opening"] == {"vehicle_steps": 11, "mergers_helped": 2}
    # 2 s over 200 steps x 2 controlled vehicles: 5,000 us a vehicle-step
    assert s["us_per_vehicle_step"] == pytest.approx(5000.0)
    assert s["timing_us_per_vehicle_step"] == pytest.approx({"step": 1250.0, "sense": 625.0})
    assert s["timing_s"] == {"step": 0.5, "sense": 0.25}
    assert s["n_collisions"] == 1 and s["collisions"] == [{"time_s": 3.0, "follower": "b"}]
    assert s["warnings"] == ["w"] and "comm" not in s
    assert (s["sense_method"], s["io_only"]) == ("getters", False)


def test_the_run_summary_rates_with_nothing_controlled_count_one_vehicle():
    s = _summary(_state(controlled=()))
    assert s["us_per_vehicle_step"] == pytest.approx(1e6 * 2.0 / 200)  # 10,000 us
    empty = _state(controlled=())
    empty.steps_done = 0
    s = _summary(empty)  # no step at all: divided by 1, not 0
    assert s["us_per_vehicle_step"] == pytest.approx(2e6)
    assert s["timing_us_per_vehicle_step"] == pytest.approx({"step": 5e5, "sense": 2.5e5})
    assert s["simulated_s"] == 0.0


def test_the_authority_summary_is_the_runs_share_and_the_lowest_vehicles():
    a = _summary(_state())["authority"]
    # 150 commanded steps, 10 overruled: 1 - 10 / 150
    assert a["run"] == pytest.approx(1 - 10 / 150)
    assert a["lowest_vehicle"] == 0.9  # a's 0.9, b's 1.0; c's NaN left out
    assert (a["commanded_vehicle_steps"], a["overruled_vehicle_steps"],
            a["emergency_vehicle_steps"]) == (150, 10, 1)
    assert a["first_emergency"] == {"t": 1.0}
    none = _state()
    none.records = {"h": {"id": "h", "kind": "other"}, "c": {"id": "c", "kind": "cav"}}
    assert math.isnan(_summary(none)["authority"]["lowest_vehicle"])  # only NaN shares


def test_the_comm_summary_shares_the_degraded_vehicle_steps():
    comm = NS(params=NS(loss_model="bernoulli", loss_probability=0.1))
    s = _summary(_state(comm=comm), comm_outages=[("a", 1.0, 2.0)])["comm"]
    assert s["params"] == {"loss_model": "bernoulli", "loss_probability": 0.1}
    assert (s["degraded_vehicle_steps"], s["floored_vehicle_steps"]) == (30, 4)
    assert s["controlled_vehicle_steps"] == 120
    assert s["share_degraded"] == pytest.approx(0.25)  # 30 / 120
    assert s["outages"] == [["a", 1.0, 2.0]]
    state = _state(comm=comm)
    state.fleet.controlled_steps = 0
    state.fleet.degraded_steps = 0
    s = _summary(state)["comm"]
    assert s["controlled_vehicle_steps"] == 1 and s["share_degraded"] == 0.0
