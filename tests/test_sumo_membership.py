"""The engine's membership and formation step (sumo/membership.py) without SUMO.

A stand-in adapter answers what SUMO would (departures, geometry, leaders, lanes) from a
small dictionary world, so the bookkeeping is checked number by number: who gets a slot,
with which limits, what is handed to SUMO and back, which rows platoons.csv gets. The same
code runs on real SUMO in tests/test_engine_dynamic.py and the safety set.
"""

from __future__ import annotations

import csv
from types import SimpleNamespace

import numpy as np
import pytest

from sumo_platoon.core.fleet import Fleet
from sumo_platoon.errors import ScenarioError
from sumo_platoon.presets import preset
from sumo_platoon.sumo.adapter import LANE_CHANGE_MODE_NONE
from sumo_platoon.sumo.membership import Membership
from sumo_platoon.sumo.plan import Plan, platoon_findings
from sumo_platoon.sumo.run_logs import PlatoonEventLog
from sumo_platoon.sumo.run_state import RunState

STEP_S = 0.1
HYBRID = preset("hybrid-5.2", size=5)


def _car(vtype="cav", odo=0.0, speed=20.0, length=5.0, min_gap=2.5, accel=2.6, decel=4.5,
         limit=25.0, factor=1.0, vmax=50.0, lane="e_0", stop=None, action_step=STEP_S):
    return dict(vtype=vtype, odo=odo, speed=speed, length=length, min_gap=min_gap,
                accel=accel, decel=decel, limit=limit, factor=factor, vmax=vmax, lane=lane,
                stop=stop, action_step=action_step)


class StandInAdapter:
    """SUMO's answers from ``cars`` (id -> _car); ``leader`` (id -> (leader, gap m));
    ``came``/``gone``: the next step's departures and arrivals. Records what it is told."""

    def __init__(self, cars):
        self.cars = dict(cars)
        self.leader: dict[str, tuple[str, float]] = {}
        self.came: tuple[str, ...] = ()
        self.gone: tuple[str, ...] = ()
        self.taken: list[tuple] = []
        self.released: list[str] = []
        self.forgotten: list[str] = []

    def left_and_entered(self):
        gone, came = self.gone, self.came
        self.gone, self.came = (), ()
        return gone, came

    def vehicle_type(self, vid):
        return self.cars[vid]["vtype"]

    def vehicle_geometry(self, vid):
        c = self.cars[vid]
        return c["length"], c["min_gap"], c["accel"], c["decel"]

    def sense(self, ids, odometer_m, speed_mps):
        odometer_m[:] = [self.cars[v]["odo"] for v in ids]
        speed_mps[:] = [self.cars[v]["speed"] for v in ids]

    def free_road_speed(self, vid):
        c = self.cars[vid]
        return c["limit"], c["factor"], c["vmax"]

    def next_stop(self, vid):
        return self.cars[vid]["stop"]

    def action_step_s(self, vid):
        return self.cars[vid]["action_step"]

    def take_control(self, vids, lane_change_mode=LANE_CHANGE_MODE_NONE, speed_mode=32,
                     tau_s=None, speed_factor_scale=1.0):
        self.taken.append((list(vids), lane_change_mode, speed_mode, tau_s, speed_factor_scale))

    def release_control(self, vids):
        self.released.extend(vids)

    def forget(self, vid):
        self.forgotten.append(vid)

    def lane_ids(self, ids):
        return [self.cars[v]["lane"] for v in ids]

    def leaders(self, ids, range_m):
        return [self.leader.get(v, ("", -1.0)) for v in ids]


def _world(cars, tmp_path, **plan_fields):
    plan = Plan(command=[], n_steps=100, cav_types={"cav": HYBRID}, **plan_fields)
    fleet = Fleet(STEP_S, max_delay_s=plan.max_delay_s, collision_braking=plan.saturate)
    state = RunState(plan=plan, net=None, fleet=fleet, n_steps=plan.n_steps, detectors=[])
    adapter = StandInAdapter(cars)
    scenario = SimpleNamespace(step_s=STEP_S, source="user.sumocfg")
    events = PlatoonEventLog(tmp_path / "platoons.csv")
    return Membership(adapter, scenario), adapter, state, events


def _rows(events):
    events.close()
    with open(events.path, newline="", encoding="utf-8") as fh:
        return list(csv.DictReader(fh))


def test_departed_cavs_get_slots_with_their_vtypes_limits_and_the_views_follow(tmp_path):
    cars = {"c1": _car(odo=120.0, speed=22.0, length=4.0, min_gap=2.0, accel=2.0, decel=3.0,
                       limit=25.0, factor=1.2, vmax=28.0),
            "c2": _car(odo=80.0, speed=21.0, limit=20.0, factor=1.1, vmax=30.0),
            "h": _car(vtype="human")}
    members, ad, state, events = _world(cars, tmp_path)
    ad.came = ("c1", "c2", "h")
    assert members.update(state, events, 0.0) is True
    fleet = state.fleet
    c1, c2 = fleet.slot_of["c1"], fleet.slot_of["c2"]
    assert "h" not in fleet.slot_of  # a human car gets a slot only when a CAV follows it
    assert (fleet.length_m[c1], fleet.min_gap_m[c1]) == (4.0, 2.0)
    assert (fleet.max_accel[c1], fleet.max_decel[c1]) == (2.0, 3.0)
    # free road: min(limit x factor, vType maxSpeed): 25 x 1.2 = 30 -> 28; 20 x 1.1 = 22
    assert fleet.max_speed[c1] == 28.0
    assert fleet.max_speed[c2] == pytest.approx(22.0, abs=1e-12)
    assert (fleet.odometer_m[c1], fleet.speed_mps[c1]) == (120.0, 22.0)
    assert (fleet.odometer_m[c2], fleet.speed_mps[c2]) == (80.0, 21.0)
    assert state.cav_ids == ["c1", "c2"] and state.cav_slots.tolist() == [c1, c2]
    assert state.sense_ids == ["c1", "c2"] and state.sense_slots.tolist() == [c1, c2]
    assert state.sense_slots_contiguous is True
    assert state.records["c1"] == {"id": "c1", "kind": "cav", "system": "hybrid",
                                   "length_m": 4.0}
    assert state.membership_changed is False
    assert ad.taken == []  # control is taken when the formation step places them
    assert members.update(state, events, 0.1) is False  # nothing came or went


def test_without_saturation_a_cav_keeps_no_vtype_limit(tmp_path):
    members, ad, state, events = _world({"c1": _car()}, tmp_path, saturate=False)
    ad.came = ("c1",)
    members.update(state, events, 0.0)
    s = state.fleet.slot_of["c1"]
    assert np.isinf([state.fleet.max_accel[s], state.fleet.max_decel[s],
                     state.fleet.max_speed[s]]).all()


@pytest.mark.parametrize(("action_step_s", "admitted"), [
    (STEP_S, True), (STEP_S + 5e-10, True), (STEP_S + 0.995e-9, True),
    (STEP_S + 1.005e-9, False), (STEP_S + 2e-9, False), (STEP_S - 2e-9, False), (1.0, False)])
def test_a_cav_must_act_every_step(tmp_path, action_step_s, admitted):
    # within 1e-9 s of the step is rounding: SUMO's step lengths are multiples of 1 ms
    members, ad, state, events = _world({"c1": _car(action_step=action_step_s)}, tmp_path)
    ad.came = ("c1",)
    if admitted:
        members.update(state, events, 0.0)
        assert "c1" in state.fleet.slot_of
        return
    with pytest.raises(ScenarioError, match=(
            rf"vehicle c1 has an action step of {action_step_s:g} s; a controlled vehicle "
            r"must act every step \(0.1 s\): drop its vType's actionStepLength")) as err:
        members.update(state, events, 0.0)
    assert err.value.file == "user.sumocfg"


def test_a_cav_with_a_stop_ahead_has_it_noted_and_loses_it_when_it_leaves(tmp_path):
    cars = {"bus": _car(stop=("e2", 100.0, 80.0)), "c2": _car()}
    members, ad, state, events = _world(cars, tmp_path)
    ad.came = ("bus", "c2")
    members.update(state, events, 0.0)
    assert state.stops == {"bus": ("e2", 100.0, 80.0)}
    members.form(state, events, 0.0)  # placed: the bus heads a platoon of its own
    state.outside.add("bus")
    ad.gone = ("bus",)
    assert members.update(state, events, 1.5) is True
    assert state.stops == {} and state.outside == set()
    assert "bus" not in state.fleet.slot_of and ad.forgotten == ["bus"]
    assert state.cav_ids == ["c2"]
    leave = [r for r in _rows(events) if r["event"] == "leave"]
    assert [(r["time_s"], r["vehicle"]) for r in leave] == [("1.5", "bus")]


def test_a_profile_leader_is_admitted_broadcasting_and_driven_by_its_table(tmp_path):
    speeds = np.array([20.0, 19.0, 18.0])
    cars = {"lead": _car(vtype="leader", length=6.0), "c1": _car()}
    members, ad, state, events = _world(cars, tmp_path, actor_speeds_mps={"lead": speeds})
    ad.came = ("lead", "c1")
    members.update(state, events, 0.0)
    fleet = state.fleet
    lead = fleet.slot_of["lead"]
    assert fleet.communicates[lead] and not fleet.is_cav[lead]
    assert np.isinf(fleet.max_accel[lead])  # the profile drives it, not a vType limit
    assert state.actor_ids == ["lead"] and state.actor_slots.tolist() == [lead]
    assert state.actor_speeds_mps.tolist() == [[20.0, 19.0, 18.0]]
    assert state.actor_accels_mps2 is None
    assert ad.taken == [(["lead"], LANE_CHANGE_MODE_NONE, 32, None, 1.0)]
    assert state.records["lead"] == {"id": "lead", "kind": "profile", "length_m": 6.0}
    ad.gone = ("lead",)
    members.update(state, events, 0.2)
    assert state.actor_ids == [] and state.actor_slots.size == 0
    assert state.actor_speeds_mps.size == 0


def test_a_profile_leaders_broadcast_accelerations_are_laid_out_like_its_speeds(tmp_path):
    cars = {"lead": _car(vtype="leader")}
    members, ad, state, events = _world(
        cars, tmp_path, actor_speeds_mps={"lead": np.array([20.0, 19.0])},
        actor_accels_mps2={"lead": np.array([-1.0, 0.5])})
    ad.came = ("lead",)
    members.update(state, events, 0.0)
    assert state.actor_accels_mps2.tolist() == [[-1.0, 0.5]]


def _two_cavs_behind(tmp_path, gap_m, range_m=100.0, **plan_fields):
    cars = {"c1": _car(odo=100.0, length=4.0), "c2": _car(odo=50.0, min_gap=2.5)}
    members, ad, state, events = _world(cars, tmp_path, range_m=range_m, **plan_fields)
    ad.came = ("c1", "c2")
    members.update(state, events, 0.0)
    ad.leader = {"c2": ("c1", gap_m)}
    return members, ad, state, events


def test_formation_links_a_follower_front_to_front_and_takes_both_from_sumo(tmp_path):
    members, ad, state, events = _two_cavs_behind(
        tmp_path, 10.0, lane_change_mode=512, speed_mode=25, control_tau_s=0.05,
        control_speed_factor_scale=1.1)
    members.form(state, events, 0.0)
    fleet = state.fleet
    c1, c2 = fleet.slot_of["c1"], fleet.slot_of["c2"]
    assert fleet.ahead[c2] == c1 and fleet.ahead[c1] == -1
    # SUMO's gap 10 m + c2's minGap 2.5 + c1's length 4 = 16.5 m front to front, less the
    # odometers' difference (100 - 50): the link the laws add to the odometers
    assert fleet.link_m[c2] == pytest.approx(16.5 - 50.0, abs=1e-12)
    # the head drives on SUMO's own model (free_road "sumo"): only the follower is taken
    assert ad.taken == [(["c2"], 512, 25, 0.05, 1.1)]
    assert state.controlled_ids == ["c2"] and state.controlled_slots.tolist() == [c2]
    pid = state.records["c1"]["platoon"]
    assert (state.records["c1"]["member"], state.records["c2"]["member"]) == (1, 2)
    assert state.records["c2"]["platoon"] == pid
    rows = _rows(events)
    assert [(r["vehicle"], r["member"], r["event"]) for r in rows] == [
        ("c1", "1", "form"), ("c2", "2", "join")]
    ad.taken.clear()
    members.form(state, events, 0.1)  # the same road: nothing handed over again
    assert ad.taken == [] and ad.released == []


@pytest.mark.parametrize(("gap_m", "follows"), [(100.0, True), (100.001, False)])
def test_a_leader_beyond_the_range_is_no_leader(tmp_path, gap_m, follows):
    members, ad, state, events = _two_cavs_behind(tmp_path, gap_m, range_m=100.0)
    members.form(state, events, 0.0)
    fleet = state.fleet
    ahead = fleet.ahead[fleet.slot_of["c2"]]
    assert ahead == (fleet.slot_of["c1"] if follows else -1)


@pytest.mark.parametrize(("vtype", "communicates"), [("human", False), ("v2v", True)])
def test_an_unknown_car_ahead_gets_a_slot_broadcasting_only_if_its_vtype_does(
        tmp_path, vtype, communicates):
    cars = {"c1": _car(odo=10.0), "h": _car(vtype=vtype, odo=500.0, length=7.5)}
    members, ad, state, events = _world(cars, tmp_path,
                                        communicating_types=frozenset({"v2v"}))
    ad.came = ("c1",)
    members.update(state, events, 0.0)
    ad.leader = {"c1": ("h", 20.0)}
    members.form(state, events, 0.0)
    fleet = state.fleet
    h = fleet.slot_of["h"]
    assert fleet.ahead[fleet.slot_of["c1"]] == h
    assert bool(fleet.communicates[h]) is communicates
    assert not fleet.is_cav[h] and fleet.length_m[h] == 7.5
    kind = "profile" if communicates else "other"
    assert state.records["h"] == {"id": "h", "kind": kind, "length_m": 7.5}
    assert state.sense_ids == ["c1", "h"]
    # front to front: 20 + c1's minGap 2.5 + h's length 7.5, less 500 - 10 of odometers
    assert fleet.link_m[fleet.slot_of["c1"]] == pytest.approx(30.0 - 490.0, abs=1e-12)
    ad.leader = {}  # h out of sight: no CAV has it ahead any more, it is let go
    members.form(state, events, 0.1)
    assert "h" not in fleet.slot_of and state.sense_ids == ["c1"]


def test_the_last_cav_gone_leaves_no_controlled_vehicle(tmp_path):
    members, ad, state, events = _two_cavs_behind(tmp_path, 10.0)
    members.form(state, events, 0.0)
    ad.gone = ("c1", "c2")
    members.update(state, events, 0.5)
    members.form(state, events, 0.6)
    assert state.cav_ids == [] and state.controlled_ids == []
    assert state.controlled_slots.size == 0


def _on_controlled_lanes(tmp_path):
    cars = {"c1": _car(odo=100.0, lane="main_1"), "c2": _car(odo=50.0, lane="main_0")}
    members, ad, state, events = _world(cars, tmp_path,
                                        control_lanes=frozenset({"main_0", "main_1"}))
    ad.came = ("c1", "c2")
    members.update(state, events, 0.0)
    ad.leader = {"c2": ("c1", 10.0)}
    members.form(state, events, 0.0)
    return members, ad, state, events


def test_off_the_controlled_lanes_a_cav_is_sumos_and_taken_back_when_it_returns(tmp_path):
    members, ad, state, events = _on_controlled_lanes(tmp_path)
    fleet = state.fleet
    ad.leader = {}
    ad.cars["c2"]["lane"] = "ramp_0"
    members.form(state, events, 1.0)
    assert "c2" not in fleet.slot_of and state.outside == {"c2"}
    assert ad.released == ["c2"]  # the follower was driven: handed back to SUMO
    assert state.cav_ids == ["c1"] and state.controlled_ids == []
    ad.cars["c2"]["lane"] = ":junction_0_0"  # inside a junction: it stays what it was
    members.form(state, events, 2.0)
    assert state.outside == {"c2"} and "c2" not in fleet.slot_of
    ad.cars["c2"]["lane"] = "main_0"
    ad.leader = {"c2": ("c1", 10.0)}
    members.form(state, events, 3.0)
    assert state.outside == set() and fleet.is_cav[fleet.slot_of["c2"]]
    assert state.cav_ids == ["c1", "c2"] and state.controlled_ids == ["c2"]
    assert fleet.ids.count("c2") == 1
    leave = [(r["time_s"], r["vehicle"]) for r in _rows(events) if r["event"] == "leave"]
    assert leave == [("1", "c2")]


def test_a_head_leaving_the_controlled_lanes_is_not_handed_back_twice(tmp_path):
    members, ad, state, events = _on_controlled_lanes(tmp_path)
    fleet = state.fleet
    ad.cars["c1"]["lane"] = "ramp_0"
    members.form(state, events, 1.0)
    assert ad.released == []  # SUMO drove the head all along
    # still c2's vehicle ahead: a slot as a non-member, no longer a CAV of the fleet
    assert state.outside == {"c1"} and not fleet.is_cav[fleet.slot_of["c1"]]
    assert state.cav_ids == ["c2"]


def test_a_head_back_on_the_controlled_lanes_is_a_cav_again_in_one_slot(tmp_path):
    """While off its lanes the head was its follower's vehicle ahead (a non-member's
    slot); back on them it is a CAV in a slot of its own, and the follower's. Before, the
    CAV's new slot shared the id with the old one, the orphan release freed the CAV's,
    and the next handover crashed on a slot without a vehicle."""
    members, ad, state, events = _on_controlled_lanes(tmp_path)
    fleet = state.fleet
    ad.cars["c1"]["lane"] = "ramp_0"
    members.form(state, events, 1.0)
    ad.cars["c1"]["lane"] = "main_1"
    members.form(state, events, 2.0)
    c1 = fleet.slot_of["c1"]
    assert fleet.is_cav[c1] and sorted(i for i in fleet.ids if i is not None) == ["c1", "c2"]
    assert fleet.ahead[fleet.slot_of["c2"]] == c1
    assert sorted(state.cav_ids) == ["c1", "c2"] and sorted(state.sense_ids) == ["c1", "c2"]
    forms = [(r["time_s"], r["vehicle"], r["event"]) for r in _rows(events)
             if r["vehicle"] == "c1" and r["event"] in ("form", "leave")]
    assert forms == [("0", "c1", "form"), ("1", "c1", "leave"), ("2", "c1", "form")]


def test_a_controlled_edge_covers_all_its_lanes(tmp_path):
    cars = {"c1": _car(lane="main_road_2")}  # an edge id with "_" of its own
    members, ad, state, events = _world(cars, tmp_path,
                                        control_lanes=frozenset({"main_road"}))
    ad.came = ("c1",)
    members.update(state, events, 0.0)
    members.form(state, events, 0.0)
    assert state.outside == set() and state.cav_ids == ["c1"]


def _unstable_world(tmp_path, check_stability, size=3):
    unstable = preset("unstable-5.1", size=5)
    cars = {f"c{k}": _car(odo=100.0 - 50.0 * k) for k in range(1, size + 1)}
    plan = dict(check_stability=check_stability)
    members, ad, state, events = _world(cars, tmp_path, **plan)
    state.plan = Plan(command=[], n_steps=100, cav_types={"cav": unstable}, **plan)
    ad.came = tuple(cars)
    members.update(state, events, 0.0)
    ad.leader = {f"c{k}": (f"c{k - 1}", 10.0) for k in range(2, size + 1)}
    return members, ad, state, events


@pytest.mark.parametrize("size", [2, 3])
def test_an_unstable_platoon_formed_on_the_road_is_reported_once_per_finding(tmp_path, size):
    members, ad, state, events = _unstable_world(tmp_path, check_stability=True, size=size)
    members.form(state, events, 0.0)
    findings = platoon_findings((preset("unstable-5.1", size=5),), size)
    assert findings  # the preset is unstable at this size: the check has something to say
    unstable = [r for r in _rows(events) if r["event"] == "unstable"]
    assert [(r["vehicle"], r["member"], r["detail"]) for r in unstable] == [
        ("c1", str(size), f) for f in findings]
    assert len(state.warnings) == len(findings)
    assert state.checked == {(state.records["c1"]["platoon"], size)}


def test_a_lone_cav_is_no_platoon_to_check(tmp_path):
    members, ad, state, events = _unstable_world(tmp_path, check_stability=True, size=1)
    members.form(state, events, 0.0)
    assert state.checked == set() and state.warnings == []


def test_stability_is_not_checked_when_the_plan_says_so(tmp_path):
    members, ad, state, events = _unstable_world(tmp_path, check_stability=False)
    members.form(state, events, 0.0)
    assert [r for r in _rows(events) if r["event"] == "unstable"] == []
    assert state.warnings == [] and state.checked == set()


@pytest.mark.parametrize(("stopping", "stops", "lights", "kept"), [
    (False, False, False, False), (True, False, False, True), (False, True, False, True),
    (False, False, True, True)])
def test_the_road_rules_run_only_with_a_stop_or_a_light_to_mind(tmp_path, stopping, stops,
                                                                 lights, kept):
    members, ad, state, events = _world({"c1": _car()}, tmp_path, brake_for_lights=lights)
    calls = []
    members.road.keep = lambda *args: calls.append(args)
    if stopping:
        state.stopping.add("c1")
    if stops:
        state.stops["c1"] = ("e", 100.0, 90.0)
    members.update(state, events, 0.0)
    assert len(calls) == (1 if kept else 0)


def test_the_bus_standing_in_a_cavs_stop_is_no_leader_and_other_unknowns_still_get_slots(
        tmp_path):
    cars = {"c1": _car(odo=0.0), "c2": _car(odo=500.0), "bus": _car(vtype="bus", odo=60.0),
            "h": _car(vtype="human", odo=900.0)}
    members, ad, state, events = _world(cars, tmp_path)
    ad.came = ("c1", "c2")
    members.update(state, events, 0.0)
    state.stops["c1"] = ("e", 80.0, 60.0)
    state.stop_leaders["c1"] = "bus"
    ad.leader = {"c1": ("bus", 50.0), "c2": ("h", 40.0)}
    members.form(state, events, 0.0)
    fleet = state.fleet
    assert "bus" not in fleet.slot_of and fleet.ahead[fleet.slot_of["c1"]] == -1
    assert fleet.ahead[fleet.slot_of["c2"]] == fleet.slot_of["h"]
    state.stop_leaders.clear()  # the bus left the stop: a leader like any other
    members.form(state, events, 0.1)
    assert fleet.ahead[fleet.slot_of["c1"]] == fleet.slot_of["bus"]


def test_a_vehicle_no_cav_has_ahead_any_more_is_let_go_unless_a_profile_drives_it(tmp_path):
    cars = {"lead": _car(vtype="leader", odo=200.0), "h": _car(vtype="human", odo=400.0),
            "c1": _car(odo=100.0), "c2": _car(odo=300.0)}
    members, ad, state, events = _world(cars, tmp_path,
                                        actor_speeds_mps={"lead": np.full(5, 20.0)})
    ad.came = ("lead", "c1", "c2")
    members.update(state, events, 0.0)
    ad.leader = {"c1": ("lead", 90.0), "c2": ("h", 90.0)}
    members.form(state, events, 0.0)
    assert {"lead", "h"} <= set(state.fleet.slot_of)
    ad.leader = {}  # both out of sight of their CAVs
    members.form(state, events, 0.1)
    # the profile drives the leader to the end: it stays; the human car is let go
    assert "lead" in state.fleet.slot_of and state.actor_ids == ["lead"]
    assert "h" not in state.fleet.slot_of and state.sense_ids == ["lead", "c1", "c2"]
