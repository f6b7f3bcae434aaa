"""The engine's road rules decided by hand, without SUMO: which CAVs brake for a light or a
stop, how far the stop line is, and when a stopping CAV goes to SUMO
(``sumo/road_rules.py``; the real-SUMO behaviour is in test_engine_stops and
test_engine_lights). A fake adapter answers what SUMO would (the engine's port), and a
minimal engine stands in for the mixin's host.

Hand numbers: a CAV at 20 m/s needs v^2 / (2 d) = 400 / (2 d) to stop in d metres, so a
yellow light is a stop up to 3 m/s^2, i.e. down to d = 66.667 m from the halt point,
which is 1 m short of the light's distance.
"""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pytest

from sumo_platoon.sumo.road_rules import (
    LIGHT_HALT_SHORT_M,
    STOP_HANDOVER_M,
    STOP_STANDING_MPS,
    YELLOW_STOP_DECEL_MPS2,
    RoadRules,
)


class FakeAdapter:
    def __init__(self, lights=(), distances=None, starting=(), leader=("", -1.0),
                 leader_speed_mps=0.0):
        self.lights, self.distances, self.starting = list(lights), distances or {}, starting
        self.leader, self.leader_speed_mps = leader, leader_speed_mps
        self.released = []

    def leaders(self, vehicle_ids, range_m):
        return [self.leader for _ in vehicle_ids]

    def speed_and_length(self, vehicle_id):
        return self.leader_speed_mps, 12.0

    def next_lights(self, vehicle_ids):
        return self.lights

    def stop_starting_ids(self):
        return self.starting

    def driving_distance_m(self, vid, edge, position_m):
        return self.distances.get(vid)

    def release_control(self, vids):
        self.released += list(vids)


class Host(RoadRules):
    def __init__(self, adapter):
        self.adapter = adapter
        self.handed = []

    def _refresh_controlled(self, state):
        pass

    def _release(self, state, vid, events, t, detail=""):
        self.handed.append((vid, detail))


def _light_state(speeds):
    n = len(speeds)
    fleet = SimpleNamespace(speed_mps=np.array(speeds, dtype=float))
    return SimpleNamespace(fleet=fleet, controlled_ids=[f"c{i}" for i in range(n)],
                           controlled_slots=np.arange(n))


def test_the_light_rule_constants():
    assert (LIGHT_HALT_SHORT_M, YELLOW_STOP_DECEL_MPS2) == (1.0, 3.0)
    assert (STOP_HANDOVER_M, STOP_STANDING_MPS) == (1.5, 0.1)


def test_red_stops_whatever_it_needs_green_never_and_the_line_is_1_m_short():
    lights = [(("t", 0, 50.0, "r"),), (("t", 0, 11.0, "R"),), (("t", 0, 30.0, "G"),),
              (), (("t", 0, 40.0, "u"),)]
    host = Host(FakeAdapter(lights))
    slots, distances = host._red_lights(_light_state([20.0] * 5), [], [])
    # the red at 11 m needs 400 / 20 = 20 m/s^2 and is still a stop
    assert dict(zip(slots, distances, strict=True)) == {0: 49.0, 1: 10.0, 4: 39.0}


@pytest.mark.parametrize("light_m, stops", [
    (101.0, True),                                   # 400 / 200 = 2.0 m/s^2
    (1.0 + 400.0 / 6.0, True),                       # exactly 3.0 m/s^2: still a stop
    (1.0 + 400.0 / (2 * 3.015), False),              # 3.015 > 3: through on yellow
    (66.0, False),                                   # 400 / 130 = 3.08
])
def test_yellow_is_a_stop_only_up_to_3_mps2(light_m, stops):
    host = Host(FakeAdapter([(("t", 0, light_m, "y"),)]))
    slots, distances = host._red_lights(_light_state([20.0]), [], [])
    assert slots == ([0] if stops else [])
    if stops:
        assert distances == [pytest.approx(light_m - 1.0, rel=1e-12)]


@pytest.mark.parametrize("speed_mps, stops", [(0.776, False), (0.77, True)])
def test_yellow_at_the_line_divides_by_0_1_m_at_least(speed_mps, stops):
    # 0.05 m left: the divisor floor 0.1 m; 0.776^2 / 0.2 = 3.01 > 3, 0.77^2 / 0.2 = 2.96
    host = Host(FakeAdapter([(("t", 0, 1.05, "Y"),)]))
    slots, _ = host._red_lights(_light_state([speed_mps]), [], [])
    assert slots == ([0] if stops else [])


def test_a_light_and_a_stop_ahead_keep_the_nearer():
    host = Host(FakeAdapter([(("t", 0, 50.0, "r"),), (("t", 0, 50.0, "r"),)]))
    slots, distances = host._red_lights(_light_state([10.0, 10.0]), [0, 1], [30.0, 80.0])
    assert dict(zip(slots, distances, strict=True)) == {0: 30.0, 1: 49.0}


def _stop_state(speed_mps, vids=("c",), start_m=299.8):
    fleet = SimpleNamespace(slot_of={"c": 0}, is_cav=np.array([True]),
                            is_controlled=np.array([True]),
                            speed_mps=np.array([speed_mps]))
    return SimpleNamespace(fleet=fleet, stops={v: ("e", 300.0, start_m) for v in vids},
                           warnings=[], stopping=set(), stop_leaders={})


@pytest.mark.parametrize("speed_mps, distance_m, handed", [
    (0.1, 1.5, True),        # standing (0.1 m/s) and within 1.5 m: SUMO makes the stop
    (0.1001, 1.0, False),    # still rolling: the engine brakes it on
    (0.05, 1.5001, False),   # too far short
    (0.0, 0.0, True),
])
def test_a_stopping_cav_goes_to_sumo_standing_just_short_of_its_stop(speed_mps, distance_m,
                                                                     handed):
    ad = FakeAdapter(distances={"c": distance_m})
    host = Host(ad)
    # a vehicle with a stop the fleet no longer tracks is skipped, not an error
    state = _stop_state(speed_mps, vids=("c", "gone"))
    slots, distances = host._approach_stops(state, None, 10.0)
    if handed:
        assert (slots, distances) == ([], [])
        assert ad.released == ["c"] and state.stopping == {"c"} and "c" not in state.stops
        assert host.handed == [("c", "stop at e 300 m: SUMO holds it there")]
    else:
        assert (slots, distances) == ([0], [distance_m])
        assert ad.released == [] and "c" in state.stops and not state.stopping
    assert "gone" in state.stops and state.warnings == []


@pytest.mark.parametrize("distance_m, handed", [(30.0, True), (30.01, False), (1.5, True)])
def test_a_cav_standing_in_its_bus_stops_stretch_goes_to_sumo(distance_m, handed):
    # a bus stop from 270 to 300 m: standing 30 m short of its end is standing inside it
    # (behind a bus at the stop); SUMO stops it at its last free place
    ad = FakeAdapter(distances={"c": distance_m})
    host = Host(ad)
    state = _stop_state(0.0, start_m=270.0)
    slots, _ = host._approach_stops(state, None, 10.0)
    assert (ad.released == ["c"]) is handed and (slots == []) is handed


def test_a_stop_sumo_has_begun_is_handed_over_and_one_off_the_route_is_dropped():
    ad = FakeAdapter(distances={}, starting=("c",))
    host = Host(ad)
    state = _stop_state(12.0)
    assert host._approach_stops(state, None, 5.0) == ([], [])
    assert ad.released == ["c"] and state.stopping == {"c"}
    host = Host(FakeAdapter(distances={}))  # no driving distance: passed it, or rerouted
    state = _stop_state(12.0)
    assert host._approach_stops(state, None, 7.5) == ([], [])
    assert state.stops == {} and state.warnings == [
        "t = 7.5 s: c did not stop at e 300 m (its route no longer reaches it)"]


@pytest.mark.parametrize("gap_m, leader_speed_mps, place", [
    (40.0, 0.0, 40.0),     # the place 40 m ahead, at 285 m: inside the stop
    (25.0, 0.0, 25.0),     # at the stretch's start (270 m): still inside
    (24.99, 0.0, None),    # short of the stretch: a queue behind the stop, not a place in it
    (55.0, 0.0, None),     # at the stop's end (300 m) or beyond: not one in the stop
    (40.0, 0.1, 40.0),     # 0.1 m/s is standing
    (40.0, 0.1001, None),  # still moving: the laws follow it
])
def test_the_last_free_place_behind_a_bus_standing_in_the_stop(gap_m, leader_speed_mps, place):
    # the CAV 55 m short of the end of a bus stop from 270 to 300 m (its stretch starts
    # 25 m ahead), getLeader's gap to a bus ahead (bumper to bumper minus the CAV's minGap)
    ad = FakeAdapter(distances={"c": 55.0}, leader=("bus", gap_m),
                     leader_speed_mps=leader_speed_mps)
    host = Host(ad)
    state = _stop_state(10.0, start_m=270.0)
    slots, distances = host._approach_stops(state, None, 10.0)
    assert slots == [0] and ad.released == []
    if place is None:
        assert distances == [55.0] and state.stop_leaders == {}
    else:
        assert distances == [place] and state.stop_leaders == {"c": "bus"}


def test_no_last_free_place_at_a_plain_stop_or_with_no_one_ahead():
    host = Host(FakeAdapter(distances={"c": 55.0}, leader=("bus", 40.0)))
    state = _stop_state(10.0)  # a plain stop: SUMO's 0.2 m window
    assert host._approach_stops(state, None, 10.0) == ([0], [55.0])
    host = Host(FakeAdapter(distances={"c": 55.0}))  # ('', -1): no leader
    state = _stop_state(10.0, start_m=270.0)
    assert host._approach_stops(state, None, 10.0) == ([0], [55.0])
    assert state.stop_leaders == {}


def test_a_cav_behind_the_bus_in_its_stop_has_no_vehicle_ahead_for_its_laws():
    host = Host(FakeAdapter())
    state = SimpleNamespace(cav_ids=["a", "c", "d"], stops={"c": ("e", 300.0, 270.0)},
                            stop_leaders={"c": "bus", "d": "bus"})
    ahead = np.array([5, 7, 7])
    host.mask_stop_leaders(state, ("x", "bus", "bus"), ahead)
    # c: masked; d: no stop ahead any more (made, or dropped); a: not behind a bus
    assert ahead.tolist() == [5, -1, 7]
    ahead = np.array([5, 7, 7])
    host.mask_stop_leaders(state, ("x", "car", "bus"), ahead)  # another leader now
    assert ahead.tolist() == [5, 7, 7]
