"""The fleet (slots, formation from the vehicles ahead, re-planned columns) without SUMO.

A platoon that the fleet forms from "who is ahead of whom" must be driven exactly as the
static corridor of ``core.topology`` drives the declared platoon: the reference integrator
is the oracle. Positions are fed as odometers with arbitrary offsets per vehicle, as SUMO
reports them, so the links (front-to-front distance minus odometer difference) are used.
"""

from __future__ import annotations

import numpy as np
import pytest

from sumo_platoon.core.fleet import Fleet, VehicleInfo
from sumo_platoon.core.formation import NO_VEHICLE
from sumo_platoon.core.integrator import integrate
from sumo_platoon.core.profiles import LargeDecelAccel
from sumo_platoon.core.topology import build_topology
from sumo_platoon.core.vehicle import next_position_m
from sumo_platoon.presets import preset


def _drive(platoons, duration_s=40.0, step_s=0.1, odometer_offsets=None):
    """The fleet behind the Scenario 2 profile, in a world moved by the ballistic rule."""
    topo = build_topology(platoons, chained=True)
    profile = LargeDecelAccel()
    n_steps = int(round(duration_s / step_s))
    v_lead = profile.speed_mps(np.arange(n_steps + 1) * step_s)
    pos = topo.equilibrium_positions_m(1000.0, float(v_lead[0]))
    speed = np.full(topo.n_vehicles, float(v_lead[0]))
    offsets = np.zeros(topo.n_vehicles) if odometer_offsets is None else odometer_offsets
    fleet = Fleet(step_s, max_delay_s=topo.max_delay_s)
    max_size = {p: params.size for p, params in enumerate(platoons)}
    slots = []
    for k, vid in enumerate(topo.vehicle_ids):
        info = VehicleInfo(length_m=float(topo.length_m[k]), communicates=True)
        odo = pos[k] + offsets[k]
        if topo.member[k] == 0:
            slots.append(fleet.admit_other(vid, info, speed[k], odo))
        else:
            params = platoons[int(topo.platoon[k])].with_(size=max_size[int(topo.platoon[k])])
            slots.append(fleet.admit_cav(vid, params, info, speed[k], odo))
    slots = np.array(slots)
    cav = np.flatnonzero(topo.member > 0)
    positions = np.empty((n_steps + 1, topo.n_vehicles))
    for k in range(n_steps + 1):
        positions[k] = pos
        fleet.odometer_m[slots] = pos + offsets
        fleet.speed_mps[slots] = speed
        ahead = slots[topo.predecessor[cav]]
        ftf = pos[topo.predecessor[cav]] - pos[cav]
        fleet.observe(slots[cav], ahead, ftf)
        result = fleet.step()
        if k == n_steps:
            break
        new_speed = speed.copy()
        new_speed[cav] = result.next_speed_mps[slots[cav]]
        new_speed[topo.exogenous] = v_lead[k + 1]
        pos = next_position_m(pos, speed, new_speed, step_s, "ballistic")
        speed = new_speed
    return topo, positions, fleet


@pytest.mark.parametrize("name", ["hybrid-5.2", "cs-5.2", "ctg-r2-5.2", "ctg-r3-5.2"])
def test_a_platoon_formed_from_the_road_is_driven_as_the_declared_one(name):
    platoons = [preset(name, size=5)]
    rng = np.random.default_rng(3)
    topo, positions, _ = _drive(platoons, odometer_offsets=rng.uniform(-500, 500, 6))
    reference = integrate(topo, LargeDecelAccel(), 40.0, start_position_m=1000.0)
    assert np.max(np.abs(positions - reference["position_m"])) < 1e-9


def test_chained_platoons_split_at_the_head_s_maximum_size():
    platoons = [preset("hybrid-5.2", size=3), preset("hybrid-5.2", size=4)]
    topo, positions, fleet = _drive(platoons, duration_s=20.0)
    reference = integrate(topo, LargeDecelAccel(), 20.0, start_position_m=1000.0)
    assert np.max(np.abs(positions - reference["position_m"])) < 1e-9
    places = [fleet.place_of(fleet.slot_of[v]) for v in topo.vehicle_ids[1:]]
    assert [m for _, m, _ in places] == [1, 2, 3, 1, 2, 3, 4]
    assert len({p for p, _, _ in places[:3]}) == 1 and places[3][0] != places[0][0]


def test_free_road_hands_the_head_back_and_a_cut_in_splits():
    p = preset("hybrid-5.2", size=5)
    fleet = Fleet(0.1, max_delay_s=1.0)
    info = VehicleInfo(length_m=5.0)
    cav = np.array([fleet.admit_cav(f"c{i}", p, info, 20.0, 0.0) for i in range(3)])
    events, _ = fleet.observe(cav, np.array([NO_VEHICLE, cav[0], cav[1]]), np.array([0, 20.0, 20.0]))
    assert [fleet.place_of(s)[1:] for s in cav] == [(1, "free"), (2, "follower"), (3, "follower")]
    assert not fleet.is_controlled[cav[0]] and fleet.is_controlled[cav[1:]].all()
    assert sorted(e.event for e in events) == ["form", "join", "join"]
    human = fleet.admit_other("h", VehicleInfo(length_m=4.0), 20.0, 0.0)
    events, _ = fleet.observe(cav, np.array([NO_VEHICLE, human, cav[1]]), np.array([0, 8.0, 20.0]))
    kinds = {(fleet.ids[e.slot], e.event) for e in events}
    assert ("c1", "cut-in") in kinds and ("c1", "form") in kinds and ("c2", "split") not in kinds
    assert [fleet.place_of(s)[1:] for s in cav[1:]] == [(1, "leader"), (2, "follower")]
    assert fleet.place_of(cav[2])[0] == fleet.place_of(cav[1])[0] != fleet.place_of(cav[0])[0]


def _cruising_pair(max_speed_mps=30.0):
    """A head cruising at 25 m/s (free road, cruise law) with one follower 20 m behind."""
    p = preset("hybrid-5.2", size=5)
    fleet = Fleet(0.1, max_delay_s=1.0, free_road="cruise")
    info = VehicleInfo(length_m=5.0, max_speed_mps=max_speed_mps)
    cav = np.array([fleet.admit_cav(f"c{i}", p, info, 25.0, 100.0 - 20.0 * i) for i in range(2)])
    fleet.observe(cav, np.array([NO_VEHICLE, cav[0]]), np.array([0.0, 20.0]))
    return fleet, cav


def test_a_cav_brakes_for_its_stop_at_a_constant_deceleration_once_it_needs_1_5():
    from sumo_platoon.core.fleet import STOP_DECEL_MPS2, STOP_SHORT_M

    fleet, cav = _cruising_pair()
    head = cav[0]
    free = fleet.step().command_mps2[head]  # the cruise law alone, below its top speed
    assert free > 0
    # 300 m ahead at 25 m/s: stopping there needs 625 / (2 x 299.9) = 1.04 m/s^2 < 1.5
    fleet.set_stop_distances(np.array([head]), np.array([300.0]))
    assert fleet.step().command_mps2[head] == pytest.approx(free, abs=0.05)
    assert fleet.stop_brakings == 0
    # 200 m: 625 / (2 x 199.9) = 1.563 m/s^2 >= 1.5, so it brakes at exactly that
    fleet.set_stop_distances(np.array([head]), np.array([200.0]))
    got = fleet.step().command_mps2[head]
    assert got == pytest.approx(-25.0 ** 2 / (2 * (200.0 - STOP_SHORT_M)), rel=1e-12)
    assert STOP_DECEL_MPS2 == 1.5 and fleet.stop_brakings == 1
    # once engaged it stays engaged, even where the bound falls below 1.5 (a gentle tail:
    # slower, nearly as far): 15^2 / (2 x 198.9) = 0.566 m/s^2
    fleet.speed_mps[head] = 15.0
    fleet.set_stop_distances(np.array([head]), np.array([199.0]))
    assert fleet.step().command_mps2[head] == pytest.approx(-225.0 / (2 * 198.9), rel=1e-12)
    # standing at the stop: the bound is 0, it holds
    fleet.speed_mps[head] = 0.0
    fleet.set_stop_distances(np.array([head]), np.array([0.05]))
    assert fleet.step().command_mps2[head] == 0.0
    assert fleet.stop_brakings == 3
    # a target more than 1 m farther than a step ago (a light turned green before the CAV's
    # own stop further on) is a new one: not engaged, the law drives it off again
    fleet.set_stop_distances(np.array([head]), np.array([1.06]))
    assert fleet.step().command_mps2[head] > 0 and fleet.stop_brakings == 3
    # the follower keeps its own law (the stop is not its)
    fleet.set_stop_distances(np.zeros(0, dtype=np.intp), np.zeros(0))
    assert fleet.stop_brakings == 3


def test_a_released_slot_reused_by_the_same_vehicle_is_a_change_for_those_behind():
    fleet, cav = _cruising_pair()
    head, follower = cav
    fleet.release("c0")  # e.g. handed to SUMO for its stop
    assert fleet.ahead[follower] == NO_VEHICLE and np.isnan(fleet.link_m[follower])
    again = fleet.admit_other("c0", VehicleInfo(length_m=5.0), 25.0, 100.0)
    assert again == head  # the freed slot is reused at once
    events, _ = fleet.observe(np.array([follower]), np.array([again]), np.array([20.0]))
    assert ("c1", "exogenous") in {(fleet.ids[e.slot], e.event) for e in events}
    assert fleet.place_of(follower) == (fleet.place_of(follower)[0], 1, "leader")
    assert fleet.nominal_role(follower)[0].law == "ctg"  # behind a vehicle it does not lead
    # and with nothing ahead after the release, it is re-planned as a free head (cruise)
    fleet2, (h2, f2) = _cruising_pair()
    fleet2.release("c0")
    fleet2.observe(np.array([f2]), np.array([NO_VEHICLE]), np.array([0.0]))
    assert fleet2.nominal_role(f2)[0].law == "cruise"
    assert fleet2._roles[f2][0].law == "cruise"  # the laid-out role, not the stale CS one


def test_a_new_speed_limit_re_plans_a_cruising_head_and_bounds_its_followers():
    from sumo_platoon.core.fleet import CRUISE_ACCEL_MPS2

    fleet, cav = _cruising_pair(max_speed_mps=25.0)
    head, follower = cav
    fleet._speed_factor[cav] = [1.1, 1.0]  # as SUMO's speedFactor would set them
    assert fleet.nominal_role(head)[0].desired_speed_mps == 25.0
    # a limit that moves less than 0.01 m/s is not a new one: nothing re-planned
    assert fleet.update_speed_limits(cav, np.array([25.0 / 1.1 + 0.005, 25.004])) == []
    # a 20 m/s zone: the head's top speed is 1.1 x 20 = 22, the follower's 20
    assert fleet.update_speed_limits(cav, np.array([20.0, 20.0])) == [int(head), int(follower)]
    assert fleet.max_speed[cav].tolist() == pytest.approx([22.0, 20.0])
    assert fleet._roles[head][0].desired_speed_mps == pytest.approx(22.0)
    # the cruise law asks k_v (22 - 25) but a free head changes speed at most 1.5 m/s^2
    params = fleet.params[head]
    assert params.ctg.k_v * 3.0 > CRUISE_ACCEL_MPS2 == 1.5
    assert fleet.step().command_mps2[head] == pytest.approx(-1.5)
    # the vType's own top speed caps whatever the limit
    fleet._vtype_max_speed[head] = 30.0
    fleet.update_speed_limits(cav[:1], np.array([40.0]))
    assert fleet.max_speed[head] == pytest.approx(30.0)
    # a small speed error is the law's own: k_v (v_des - v) below the bound is untouched
    fleet.update_speed_limits(cav[:1], np.array([25.2 / 1.1]))
    assert fleet.step().command_mps2[head] == pytest.approx(params.ctg.k_v * (25.2 - 25.0), rel=1e-9)


@pytest.mark.parametrize("radio", [False, True])
def test_cs_followers_take_the_exogenous_vehicle_as_leader_only_if_it_broadcasts(radio):
    p = preset("cs-5.2", size=5)
    assert p.system == "cs" and p.cs_leader != "first"  # the paper's CS: vehicle 0 leads
    fleet = Fleet(0.1, max_delay_s=1.0)
    ahead = fleet.admit_other("x", VehicleInfo(length_m=4.5, communicates=radio), 25.0, 200.0)
    cav = np.array([fleet.admit_cav(f"c{i}", p, VehicleInfo(length_m=5.0), 25.0,
                                    190.0 - 10.0 * i) for i in range(3)])
    fleet.observe(cav, np.array([ahead, cav[0], cav[1]]), np.array([10.0, 10.0, 10.0]))
    assert [fleet.place_of(s)[1] for s in cav] == [1, 2, 3]
    _, targets, _ = fleet.nominal_role(cav[2])  # (itself, predecessor, leader)
    assert targets[1] == cav[1]
    # with a radio the leader is the exogenous vehicle (the paper's vehicle 0); a human two
    # vehicles ahead it cannot know, so then the platoon's head leads
    assert targets[2] == (ahead if radio else cav[0])
    head_targets = fleet.nominal_role(cav[0])[1]
    assert head_targets[1] == head_targets[2] == ahead  # member 1 follows it either way
    # member 2: the exogenous vehicle two gaps ahead with a radio, else its head is both
    # predecessor and leader (and it still has a role)
    assert fleet.nominal_role(cav[1])[1] == ((cav[1], cav[0], ahead) if radio
                                             else (cav[1], cav[0], cav[0]))


@pytest.mark.parametrize("radio", [False, True])
def test_a_ctg_follower_looks_past_its_head_only_at_a_vehicle_that_broadcasts(radio):
    p = preset("ctg-r2-5.2", size=5)
    assert p.system == "ctg" and p.predecessors == 2
    fleet = Fleet(0.1, max_delay_s=1.0)
    ahead = fleet.admit_other("x", VehicleInfo(length_m=4.5, communicates=radio), 25.0, 200.0)
    cav = np.array([fleet.admit_cav(f"c{i}", p, VehicleInfo(length_m=5.0), 25.0,
                                    170.0 - 30.0 * i) for i in range(3)])
    fleet.observe(cav, np.array([ahead, cav[0], cav[1]]), np.array([30.0, 30.0, 30.0]))
    # member 2's r = 2 predecessors: its head, then the exogenous vehicle if it broadcasts
    spec, targets, _ = fleet.nominal_role(cav[1])
    assert targets[1:] == ((cav[0], ahead) if radio else (cav[0],))
    assert len(spec.delay_s) == (2 if radio else 1)
    # member 3 looks at members 2 and 1 either way; the head at what it senses
    assert fleet.nominal_role(cav[2])[1][1:] == (cav[1], cav[0])
    assert fleet.nominal_role(cav[0])[1][1:] == (ahead,)
