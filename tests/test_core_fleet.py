"""The fleet (slots, formation from the vehicles ahead, re-planned columns) without SUMO.

A platoon that the fleet forms from "who is ahead of whom" must be driven exactly as the
static corridor of ``core.topology`` drives the declared platoon: the reference integrator
is the oracle. Positions are fed as odometers with arbitrary offsets per vehicle, as SUMO
reports them, so the links (front-to-front distance minus odometer difference) are used.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from sumo_platoon.comm.params import CommParams
from sumo_platoon.core.fleet import Fleet, VehicleInfo
from sumo_platoon.core.fleet_formation import LINK_DRIFT_TOLERANCE_M
from sumo_platoon.core.fleet_safety import (
    EMERGENCY_GAP_M,
    EMERGENCY_TTC_S,
    OVERSPEED_DECEL_MPS2,
    TOP_SPEED_TOLERANCE_MPS,
)
from sumo_platoon.core.formation import NO_VEHICLE
from sumo_platoon.core.integrator import integrate
from sumo_platoon.core.profiles import LargeDecelAccel
from sumo_platoon.core.topology import build_topology
from sumo_platoon.core.transition import TransitionParams
from sumo_platoon.core.vehicle import next_position_m
from sumo_platoon.errors import NumericsError
from sumo_platoon.params import DelayParams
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
    from sumo_platoon.core.fleet_safety import STOP_DECEL_MPS2, STOP_SHORT_M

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


def test_a_stop_target_at_most_1_m_farther_than_a_step_ago_keeps_the_braking_engaged():
    from sumo_platoon.core.fleet_safety import STOP_TARGET_MOVED_M

    assert STOP_TARGET_MOVED_M == 1.0
    for moved_m, engaged in ((-0.5, True),  # approaching, as every step does
                             (0.9, True),  # a stop position re-read a little farther
                             (1.0, True),  # exactly the tolerance: still the same target
                             (1.01, False)):  # a new target further on: braking released
        fleet, cav = _cruising_pair()
        head = cav[0]
        fleet.set_stop_distances(np.array([head]), np.array([200.0]))  # needs 1.563 >= 1.5
        fleet.step()
        assert fleet._stop_engaged[head], moved_m
        fleet.set_stop_distances(np.array([head]), np.array([200.0 + moved_m]))
        assert bool(fleet._stop_engaged[head]) is engaged, moved_m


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
    from sumo_platoon.core.fleet_safety import CRUISE_ACCEL_MPS2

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


# core/fleet.py by hand, without SUMO: a human ahead of CAVs standing on a straight road,
# with zero delays, so every command is Eq. 6 (or Eq. 10) on the present state and every
# bound a hand number: the slots and their growth, the braking floor after a growth, the
# counters the engine reports, the collision braking's TTC and gap thresholds, the link's
# drift tolerance, the top speed's tolerance and the overspeed easing, the history depth a
# link model needs.


STEP_S = 0.1
NO_DELAYS = DelayParams(0.0, 0.0, 0.0)
# hybrid-5.2: member 1 runs CTG (k_s 0.1, k_v 0.7, k_a 0.84, h 1.4 s), L = s0 = 5 m
HYBRID = preset("hybrid-5.2", size=5).with_(delays=NO_DELAYS)
NO_TRANSITION = TransitionParams(start_tolerance_m=1e9)  # every switch of law at once
ZOH = math.exp(-STEP_S / 0.5)  # alpha of the 0.5 s lag


def _ctg_member1_mps2(ftf_m, v_mps, v_pred_mps, pred_length_m=5.0):
    """Eq. 6 of member 1 with no delay and no acceleration anywhere (the first step)."""
    return 0.1 * (ftf_m - pred_length_m - 5.0 - 1.4 * v_mps) + 0.7 * (v_pred_mps - v_mps)


def _line(fleet, human_speed_mps, cavs, info=None, human_odometer_m=500.0):
    """A human at ``human_odometer_m`` and CAVs behind it: ``cavs`` = [(front-to-front
    distance to the vehicle ahead, speed)]; returns (human slot, CAV slots)."""
    human = fleet.admit_other("h", VehicleInfo(length_m=5.0), human_speed_mps, human_odometer_m)
    slots, odo = [], human_odometer_m
    for i, (ftf, v) in enumerate(cavs):
        odo -= ftf
        slots.append(fleet.admit_cav(f"c{i}", HYBRID, info or VehicleInfo(length_m=5.0), v, odo))
    slots = np.array(slots, dtype=np.intp)
    fleet.observe(slots, np.r_[human, slots[:-1]], np.array([ftf for ftf, _ in cavs], dtype=float))
    return human, slots


def test_slots_count_from_0_and_double_when_they_run_out():
    fleet = Fleet(STEP_S, capacity=2)
    info = VehicleInfo(length_m=5.0)
    assert [fleet.admit_other(v, info, 10.0, 0.0) for v in "ab"] == [0, 1]
    assert fleet.capacity == 2 and fleet.ids == ["a", "b"]
    assert fleet.admit_other("c", info, 10.0, 0.0) == 2
    assert fleet.capacity == 4 and fleet.ids == ["a", "b", "c", None]
    assert fleet.odometer_m.size == fleet.speed_mps.size == fleet.history.n_vehicles == 4
    fleet.release("b")
    assert fleet.ids[1] is None and "b" not in fleet.slot_of
    assert fleet.admit_other("d", info, 10.0, 0.0) == 1  # the freed slot, at once
    assert fleet.admit_other("e", info, 10.0, 0.0) == 3
    assert fleet.release("nobody") == []


def test_the_braking_floor_holds_after_the_slots_doubled():
    # c0 30 m/s, 20 m front to front behind a human at 30 m/s: Eq. 6 asks
    # 0.1 (20 - 10 - 42) = -3.2 m/s^2, floored at its 3 m/s^2 braking; the third vehicle
    # doubled the two slots before the step
    fleet = Fleet(STEP_S, capacity=2, transition=NO_TRANSITION)
    info = VehicleInfo(length_m=5.0, max_decel_mps2=3.0, max_accel_mps2=2.0)
    human, cav = _line(fleet, 30.0, [(20.0, 30.0), (40.0, 30.0)], info)
    assert fleet.capacity == 4
    assert _ctg_member1_mps2(20.0, 30.0, 30.0) == pytest.approx(-3.2)
    got = fleet.step()
    assert got.command_mps2[cav[0]] == -3.0
    assert got.next_speed_mps[cav[0]] == pytest.approx(30.0 - 3.0 * STEP_S * (1 - ZOH), rel=1e-12)
    # and the acceleration bound: 200 m ahead, Eq. 6 asks 0.1 (200 - 10 - 42) = 14.8
    fleet2 = Fleet(STEP_S, capacity=2, transition=NO_TRANSITION)
    _, cav2 = _line(fleet2, 30.0, [(200.0, 30.0)], info)
    assert fleet2.step().command_mps2[cav2[0]] == 2.0


def test_the_step_counter_names_the_step_in_a_numerics_error():
    fleet = Fleet(STEP_S, transition=NO_TRANSITION)
    _, cav = _line(fleet, 20.0, [(40.0, 20.0)])
    fleet.step()
    fleet.step()
    assert fleet.steps == 2
    fleet.speed_mps[cav[0]] = math.nan
    with pytest.raises(NumericsError, match=r"non-finite speed_mps = \S*nan\S* for vehicle c0 at step 2 "
                                            r"\(t = 0.2 s after control began\)"):
        fleet.step()


def _closing(ftf_m, v_mps, v_pred_mps):
    fleet = Fleet(STEP_S, transition=NO_TRANSITION, collision_braking=True)
    human, cav = _line(fleet, v_pred_mps, [(ftf_m, v_mps)])
    return fleet, cav


def test_closing_fast_below_the_ttc_or_the_gap_by_hand():
    assert (EMERGENCY_TTC_S, EMERGENCY_GAP_M) == (3.0, 2.0)  # docs/engine's values
    # closing at 10 m/s: a bumper gap of 29.8 m is 2.98 s away, 30.2 m 3.02 s
    for gap, urgent in ((29.8, True), (30.2, False)):
        fleet, cav = _closing(gap + 5.0, 20.0, 10.0)
        assert fleet._bumper_gap_m(cav, fleet.ahead[cav])[0] == pytest.approx(gap)
        assert fleet._closing_fast(cav).tolist() == [urgent]
    # not closing (same speed): only the 2 m gap counts; 1.99 m yes, 2.01 m no
    for gap, urgent in ((1.99, True), (2.01, False)):
        fleet, cav = _closing(gap + 5.0, 10.0, 10.0)
        assert fleet._closing_fast(cav).tolist() == [urgent]
    # nothing ahead: never
    fleet, cav = _closing(30.0, 20.0, 10.0)
    fleet.observe(cav, np.array([NO_VEHICLE]), np.array([0.0]))
    assert fleet._closing_fast(cav).tolist() == [False]


def test_collision_braking_by_hand():
    # bumper gap 12 m, closing at 4 m/s (3 s TTC boundary: 12 < 12.0? no -> 11.9 m)
    fleet, cav = _closing(11.9 + 5.0, 14.0, 10.0)
    assert fleet._closing_fast(cav).tolist() == [True]
    command = np.zeros(fleet.capacity)
    fleet._brake_before_collision(command, cav)
    # v_rel^2 / (2 (gap - 2 m)) = 16 / (2 x 9.9)
    assert command[cav[0]] == pytest.approx(-16.0 / 19.8, rel=1e-12)
    assert fleet.collision_brakings == 1
    # already braking harder: kept
    command[cav[0]] = -5.0
    fleet._brake_before_collision(command, cav)
    assert command[cav[0]] == -5.0 and fleet.collision_brakings == 2
    # within 2.1 m: the divisor floor 0.1 m, v_rel^2 / 0.2
    fleet, cav = _closing(2.05 + 5.0, 11.0, 10.0)
    command = np.zeros(fleet.capacity)
    fleet._brake_before_collision(command, cav)
    assert command[cav[0]] == pytest.approx(-1.0 / 0.2, rel=1e-12)
    # opening (slower than the vehicle ahead) but within 2 m: no braking needed
    fleet, cav = _closing(1.5 + 5.0, 9.0, 10.0)
    command = np.zeros(fleet.capacity)
    fleet._brake_before_collision(command, cav)
    assert command[cav[0]] == 0.0


def test_collision_braking_in_the_step_and_its_count():
    # an Eq. 6 that pulls forward into a slow vehicle ahead: h = 0.1 s, s0 = 0 m; 7 m front
    # to front (bumper gap 2 m + ... ) closing at 1 m/s: the law asks
    # 0.1 (7 - 5 - 0 - 0.1 x 11) + 0.7 (10 - 11) = -0.61; the collision braking
    # 1 / (2 max(2 - 2, 0.1)) = 5 m/s^2
    from dataclasses import replace

    params = HYBRID.with_(ctg=replace(HYBRID.ctg, time_gap_s=0.1),
                          vehicle=replace(HYBRID.vehicle, standstill_gap_m=0.0))
    for braking, expected in ((True, -5.0), (False, 0.1 * (7 - 5 - 1.1) + 0.7 * -1.0)):
        fleet = Fleet(STEP_S, transition=NO_TRANSITION, collision_braking=braking)
        human = fleet.admit_other("h", VehicleInfo(length_m=5.0), 10.0, 107.0)
        cav = np.array([fleet.admit_cav("c", params, VehicleInfo(length_m=5.0), 11.0, 100.0)])
        fleet.observe(cav, np.array([human]), np.array([7.0]))
        assert fleet.step().command_mps2[cav[0]] == pytest.approx(expected, rel=1e-12)
        assert fleet.collision_brakings == (1 if braking else 0)
        fleet.step()
        assert fleet.collision_brakings == (2 if braking else 0)


def test_a_link_is_measured_again_only_beyond_1_cm_of_drift():
    assert LINK_DRIFT_TOLERANCE_M == 0.01
    for drift, again in ((0.00995, False), (0.01005, True), (-0.01005, True)):
        fleet = Fleet(STEP_S, transition=NO_TRANSITION)
        human, cav = _line(fleet, 20.0, [(40.0, 20.0)])
        link = fleet.link_m[cav[0]]
        assert link == pytest.approx(40.0 - (500.0 - 460.0))  # ftf - odometer difference = 0
        fleet.taken.clear()
        fleet.observe(cav, np.array([human]), np.array([40.0 + drift]))
        assert fleet.link_m[cav[0]] == pytest.approx(link + drift if again else link, abs=1e-12)


def test_a_new_top_speed_needs_more_than_1_cm_per_s():
    assert TOP_SPEED_TOLERANCE_MPS == 0.01
    fleet = Fleet(STEP_S, transition=NO_TRANSITION)
    _, cav = _line(fleet, 20.0, [(40.0, 20.0)], VehicleInfo(length_m=5.0, max_speed_mps=25.0))
    assert fleet.update_top_speeds(cav, np.array([25.00995])) == []
    assert fleet.max_speed[cav[0]] == 25.0
    assert fleet.update_top_speeds(cav, np.array([25.01005])) == [int(cav[0])]
    assert fleet.max_speed[cav[0]] == 25.01005
    # a speed limit times the default speed factor (1): the limit itself
    assert fleet.update_speed_limits(cav, np.array([22.0])) == [int(cav[0])]
    assert fleet.max_speed[cav[0]] == 22.0


def test_above_its_top_speed_a_cav_eases_down_at_1_mps2():
    assert OVERSPEED_DECEL_MPS2 == 1.0
    # 25 m/s with a top speed of 20 m/s; member 1 far behind the human (the law asks
    # +14.4): the bound (20 - 25) / (0.1 (1 - alpha)) = -275 is eased to -1 m/s^2
    fleet = Fleet(STEP_S, transition=NO_TRANSITION)
    _, cav = _line(fleet, 25.0, [(200.0, 25.0)], VehicleInfo(length_m=5.0, max_speed_mps=20.0))
    assert fleet.step().command_mps2[cav[0]] == -1.0
    # just below it, the room is the bound: (20 - 19.99) / (0.1 (1 - alpha))
    fleet = Fleet(STEP_S, transition=NO_TRANSITION)
    _, cav = _line(fleet, 19.99, [(200.0, 19.99)], VehicleInfo(length_m=5.0, max_speed_mps=20.0))
    got = fleet.step()
    assert got.command_mps2[cav[0]] == pytest.approx(0.01 / (STEP_S * (1 - ZOH)), rel=1e-9)
    assert got.next_speed_mps[cav[0]] == pytest.approx(20.0, rel=1e-12)


def test_a_link_model_deepens_the_history_by_the_timeout_and_two_steps():
    # timeout 0.5 s = 5 steps: 5 + 2 = 7 steps beyond the 1 s of planned delay; the history
    # holds ceil(17 steps) + 2 samples
    fleet = Fleet(STEP_S, max_delay_s=1.0, comm=CommParams())
    assert fleet.comm.history_steps == 7
    assert fleet.history.capacity == 17 + 2
    assert Fleet(STEP_S, max_delay_s=1.0).history.capacity == 10 + 2


def _radio_platoon(comm, gap_m=30.0):
    """A profile leader (broadcasts) and two CAVs behind it, 20 m/s, ``gap_m`` front to
    front each; nobody moves (the fleet only reads what it is told)."""
    fleet = Fleet(STEP_S, max_delay_s=1.0, transition=NO_TRANSITION, comm=comm)
    lead = fleet.admit_other("p", VehicleInfo(length_m=5.0, communicates=True), 20.0, 500.0)
    cav = np.array([fleet.admit_cav(f"c{i}", HYBRID, VehicleInfo(length_m=5.0), 20.0,
                                    500.0 - gap_m * (i + 1)) for i in range(2)])
    ahead, ftf = np.r_[lead, cav[:-1]], np.full(2, gap_m)
    fleet.observe(cav, ahead, ftf)
    return fleet, lead, cav, ahead, ftf


def test_the_comm_counters_by_hand():
    fleet, lead, cav, ahead, ftf = _radio_platoon(CommParams())
    for _ in range(4):
        fleet.observe(cav, ahead, ftf)
        fleet.step()
    assert fleet.controlled_steps == 2 * 4 and fleet.degraded_steps == 0
    assert fleet.floored_steps == 0 and fleet.collision_brakings == fleet.stop_brakings == 0
    # the leader falls silent: its last message was sent at step 3; at step k its age is
    # k - 3, degraded from 6 > the 5-step timeout, i.e. at step 9 (c0 by its own link, c1
    # behind it): steps 9..11 count twice
    fleet.comm.muted[lead] = True
    for _ in range(8):
        fleet.observe(cav, ahead, ftf)
        fleet.step()
    assert fleet.controlled_steps == 2 * 12
    assert fleet.comm.effective[cav].all()
    assert fleet.degraded_steps == 2 * 3


def test_the_braking_ceiling_of_a_degraded_cav_by_hand():
    # Krauss's safe speed on the radar gap, b = 4 m/s^2, tau = the 0.5 s lag:
    # v_safe = -2 + sqrt(4 + 20^2 + 8 (gap - 2)); the bound (v_safe - 20) / 0.5
    def bound(gap):
        return (-2.0 + math.sqrt(4.0 + 400.0 + 8.0 * (gap - 2.0)) - 20.0) / 0.5

    fleet, lead, cav, _, _ = _radio_platoon(CommParams(), gap_m=8.0)  # bumper gaps 3 m
    assert not fleet.comm.effective.any()
    assert np.all(fleet._braking_ceiling(np.zeros(fleet.capacity)) == np.inf)  # nominal: none
    fleet.comm.effective[cav[0]] = True
    ceiling = fleet._braking_ceiling(np.zeros(fleet.capacity))
    assert ceiling[cav[0]] == pytest.approx(bound(3.0), rel=1e-12)
    assert bound(3.0) == pytest.approx(-3.4044, abs=1e-4)
    assert ceiling[cav[1]] == np.inf and ceiling[lead] == np.inf
    assert fleet.floored_steps == 1  # -3.40 < 0: the command was lowered
    command = np.full(fleet.capacity, -5.0)  # braking harder already: not floored
    fleet._braking_ceiling(command)
    assert fleet.floored_steps == 1
    # a CAV with nothing ahead has no ceiling
    fleet.observe(cav[:1], np.array([NO_VEHICLE]), np.array([0.0]))
    fleet.comm.effective[cav[0]] = True
    assert fleet._braking_ceiling(np.zeros(fleet.capacity))[cav[0]] == np.inf


def test_a_weaker_braker_does_not_close_up_behind_a_stronger_one():
    # c1 brakes at 3 m/s^2 behind c0's 6: its own platoon (the head of it), a platoon gap
    # behind a vehicle that can stop shorter is not safe; 6 - 1e-9 is as strong as 6 (a 1e-9 tolerance), 6 - 1.005e-9 is not
    for decel1, joins in ((3.0, False), (6.0, True), (6.0 - 0.5e-9, True), (6.0 - 1e-9, True),
                          (6.0 - 1.005e-9, False),
                          (8.0, True)):
        fleet = Fleet(STEP_S, transition=NO_TRANSITION)
        human = fleet.admit_other("h", VehicleInfo(length_m=5.0), 20.0, 500.0)
        cav = np.array([fleet.admit_cav(f"c{i}", HYBRID, VehicleInfo(length_m=5.0, max_decel_mps2=d),
                                        20.0, 460.0 - 40.0 * i) for i, d in enumerate((6.0, decel1))])
        fleet.observe(cav, np.array([human, cav[0]]), np.array([40.0, 40.0]))
        assert fleet.max_decel[cav].tolist() == [6.0, decel1]
        assert fleet.max_decel[human] == np.inf
        (p0, m0, _), (p1, m1, _) = fleet.place_of(cav[0]), fleet.place_of(cav[1])
        assert (p1 == p0, m1) == ((True, 2) if joins else (False, 1)), decel1
        assert m0 == 1


@pytest.mark.parametrize("behind, ahead_params, joins", [
    ("cs-5.2", "hybrid-5.2", False),  # another system
    ("ctg-r2-5.2", "ctg-r3-5.2", False),  # CTG over another number of predecessors
    ("ctg-r2-5.2", "ctg-r2-5.2", True),
    ("hybrid-5.2", "hybrid-5.2", True),
])
def test_only_the_same_system_and_r_close_up(behind, ahead_params, joins):
    fleet = Fleet(STEP_S, transition=NO_TRANSITION)
    human = fleet.admit_other("h", VehicleInfo(length_m=5.0), 20.0, 500.0)
    cav = np.array([fleet.admit_cav(f"c{i}", preset(name, size=5).with_(delays=NO_DELAYS),
                                    VehicleInfo(length_m=5.0), 20.0, 460.0 - 40.0 * i)
                    for i, name in enumerate((ahead_params, behind))])
    fleet.observe(cav, np.array([human, cav[0]]), np.array([40.0, 40.0]))
    (p0, _, _), (p1, m1, _) = fleet.place_of(cav[0]), fleet.place_of(cav[1])
    assert (p1 == p0, m1) == ((True, 2) if joins else (False, 1))


def test_release_returns_the_leave_and_drops_only_that_vehicle_s_stop():
    fleet = Fleet(STEP_S, transition=NO_TRANSITION)
    human, cav = _line(fleet, 20.0, [(40.0, 20.0), (40.0, 20.0)])
    fleet.set_stop_distances(cav, np.array([500.0, 100.0]))
    events = fleet.release("c0")
    assert [(e.slot, e.event, e.member) for e in events][:1] == [(int(cav[0]), "leave", 1)]
    assert fleet._stop_slots.tolist() == [int(cav[1])]
    assert fleet._stop_distance_m.tolist() == [100.0]
    assert fleet.release("nobody") == []


def test_tracked_lists_every_slot_in_slot_order():
    fleet = Fleet(STEP_S, transition=NO_TRANSITION)
    human, cav = _line(fleet, 20.0, [(40.0, 20.0), (40.0, 20.0)])
    fleet.release("c0")
    ids, slots = fleet.tracked()
    assert ids == ["h", "c1"] and slots.tolist() == [int(human), int(cav[1])]


def test_a_drift_of_exactly_1_cm_is_no_drift_and_an_unchanged_road_changes_nothing():
    # equal odometers and 0 m front to front: link 0 exactly; then 0.01 m: |0.01 - 0| = 0.01
    fleet = Fleet(STEP_S, transition=NO_TRANSITION)
    human = fleet.admit_other("h", VehicleInfo(length_m=5.0), 20.0, 100.0)
    cav = np.array([fleet.admit_cav("c", HYBRID, VehicleInfo(length_m=5.0), 20.0, 100.0)])
    fleet.observe(cav, np.array([human]), np.array([0.0]))
    assert fleet.link_m[cav[0]] == 0.0
    assert fleet.observe(cav, np.array([human]), np.array([0.01])) == ([], [])
    assert fleet.link_m[cav[0]] == 0.0
    assert fleet.observe(cav, np.array([human]), np.array([0.0])) == ([], [])


def test_orphans_are_the_non_members_nobody_follows_any_more():
    fleet = Fleet(STEP_S, transition=NO_TRANSITION)
    human, cav = _line(fleet, 20.0, [(40.0, 20.0), (40.0, 20.0)])
    # c1 loses sight of c0 (a CAV): no orphan; c0 loses the human: the human is one
    assert fleet.observe(cav[1:], np.array([NO_VEHICLE]), np.array([0.0]))[1] == []
    assert fleet.observe(cav[:1], np.array([NO_VEHICLE]), np.array([0.0]))[1] == [int(human)]
    # a human that another CAV still follows is no orphan
    fleet = Fleet(STEP_S, transition=NO_TRANSITION)
    human, cav = _line(fleet, 20.0, [(40.0, 20.0), (40.0, 20.0)])
    fleet.observe(cav, np.array([human, human]), np.array([40.0, 80.0]))
    assert fleet.observe(cav[:1], np.array([NO_VEHICLE]), np.array([0.0]))[1] == []


@pytest.mark.parametrize("known", [True, False])
def test_acceleration_weights_of_members_and_of_the_exogenous(known):
    # two hybrid platoons of maximum size 2, chained: a (h) b | c d. c's exogenous is b, a
    # CAV; its CTG law receives b's acceleration only if the platoon is told to use the
    # exogenous vehicle's (exogenous_acceleration_known); inside a platoon always (d's
    # predecessor c, CS weights 1 for predecessor and leader)
    params = HYBRID.with_(size=2, exogenous_acceleration_known=known)
    fleet = Fleet(STEP_S, transition=NO_TRANSITION)
    human = fleet.admit_other("h", VehicleInfo(length_m=5.0), 20.0, 500.0)
    cav = np.array([fleet.admit_cav(v, params, VehicleInfo(length_m=5.0), 20.0, 460.0 - 40.0 * i)
                    for i, v in enumerate("abcd")])
    fleet.observe(cav, np.r_[human, cav[:-1]], np.full(4, 40.0))
    assert [fleet.place_of(s)[1] for s in cav] == [1, 2, 1, 2]
    a, b, c, d = (fleet.nominal_role(s) for s in cav)
    assert a[0].law == c[0].law == "ctg" and b[0].law == d[0].law == "cs"
    assert a[0].accel_weight == (0.0,)  # a human ahead broadcasts nothing
    assert c[1] == (int(cav[2]), int(cav[1])) and c[0].accel_weight == ((1.0,) if known else (0.0,))
    assert d[1] == (int(cav[3]), int(cav[2]), int(cav[2]))  # predecessor and leader: c
    assert d[0].accel_weight == (1.0, 1.0)


@pytest.mark.parametrize("name", ["hybrid-5.2", "ctg-r2-5.2"])
def test_the_sensor_only_role_by_hand(name):
    # degraded with a fixed 2 s time gap: Eq. 6 over the predecessor alone, its sensed
    # position and speed (acceleration weight 0), spacing = its length + s0, the
    # member-1 time gap whatever the member (a CTG platoon's followers otherwise take
    # h_follower = 0.262 s), the delay one g, the anchor the link to the predecessor
    params = preset(name, size=5)
    comm = CommParams(degraded_time_gap_s=2.0, timeout_s=5.0)
    fleet = Fleet(STEP_S, max_delay_s=1.0, transition=NO_TRANSITION, comm=comm)
    lead = fleet.admit_other("p", VehicleInfo(length_m=5.0, communicates=True), 20.0, 500.0)
    lengths = (4.0, 6.0, 5.0)
    # odometers 3, 12, 27 m off the road positions: links 40 - 37 = 3, 40 - 31 = 9, 40 - 25 = 15 m
    cav = np.array([fleet.admit_cav(f"c{i}", params, VehicleInfo(length_m=lengths[i]), 20.0,
                                    460.0 - 40.0 * i + 3.0 * (i + 1) ** 2) for i in range(3)])
    fleet.observe(cav, np.r_[lead, cav[:-1]], np.full(3, 40.0))
    assert fleet.link_m[cav].tolist() == pytest.approx([3.0, 9.0, 15.0])
    for member, slot in ((2, cav[1]), (3, cav[2])):
        pred = cav[member - 2]
        nominal = fleet.nominal_role(slot)
        assert fleet.role(slot) == nominal  # nominal until degraded
        fleet.comm.effective[slot] = True
        spec, targets, anchors = fleet.role(slot)
        assert spec.law == "ctg" and targets == (int(slot), int(pred))
        assert spec.time_gap_s == (2.0,)
        assert spec.spacing_m == (lengths[member - 2] + 5.0,)
        assert spec.accel_weight == (0.0,)
        assert spec.delay_s == pytest.approx((params.delays.g_s,))
        assert anchors == (0.0, pytest.approx(3.0 + 6.0 * (member - 1)))
        assert anchors[1] == pytest.approx(nominal[2][1])
        fleet.comm.effective[slot] = False


def test_a_degraded_head_keeps_cruising():
    comm = CommParams(timeout_s=5.0)
    fleet = Fleet(STEP_S, max_delay_s=1.0, transition=NO_TRANSITION, comm=comm, free_road="cruise")
    cav = np.array([fleet.admit_cav("c0", HYBRID, VehicleInfo(length_m=5.0, max_speed_mps=25.0),
                                    20.0, 100.0)])
    fleet.observe(cav, np.array([NO_VEHICLE]), np.array([0.0]))
    nominal = fleet.nominal_role(cav[0])
    assert nominal[0].law == "cruise" and nominal[0].desired_speed_mps == 25.0
    fleet.comm.effective[cav[0]] = True
    assert fleet.role(cav[0]) == nominal


@pytest.mark.parametrize("free_road, max_speed, law", [
    ("sumo", 25.0, None), ("sumo", math.inf, None), ("cruise", math.inf, None),
    ("cruise", 25.0, "cruise")])
def test_a_free_head_is_sumo_s_unless_it_cruises_at_a_finite_speed(free_road, max_speed, law):
    fleet = Fleet(STEP_S, transition=NO_TRANSITION, free_road=free_road)
    cav = np.array([fleet.admit_cav("c0", HYBRID, VehicleInfo(length_m=5.0, max_speed_mps=max_speed),
                                    20.0, 100.0)])
    fleet.observe(cav, np.array([NO_VEHICLE]), np.array([0.0]))
    role = fleet.nominal_role(cav[0])
    assert (None if role is None else role[0].law) == law
    assert bool(fleet.is_controlled[cav[0]]) == (law is not None)


@pytest.mark.parametrize("max_speed, law", [(25.0, "cruise"), (math.inf, None)])
def test_the_head_of_a_ring_holds_its_speed(max_speed, law):
    # three CAVs each behind the next (a ring road): the head would follow its own tail
    fleet = Fleet(STEP_S, transition=NO_TRANSITION)
    info = VehicleInfo(length_m=5.0, max_speed_mps=max_speed)
    cav = np.array([fleet.admit_cav(f"c{i}", HYBRID, info, 20.0, 100.0 - 40.0 * i) for i in range(3)])
    fleet.observe(cav, np.array([cav[2], cav[0], cav[1]]), np.full(3, 40.0))
    places = [fleet.place_of(s) for s in cav]
    assert len({p for p, _, _ in places}) == 1 and sorted(m for _, m, _ in places) == [1, 2, 3]
    head = next(s for s, (_, m, _) in zip(cav, places, strict=True) if m == 1)
    role = fleet.nominal_role(head)
    assert (None if role is None else role[0].law) == law
    if role is not None:
        assert role[0].desired_speed_mps == 25.0 and role[1] == (int(head),)
    # the members behind the head follow it (member 2: CS on the head, as predecessor and leader)
    second = next(s for s, (_, m, _) in zip(cav, places, strict=True) if m == 2)
    assert fleet.nominal_role(second)[1] == (int(second), int(head), int(head))


def test_a_follower_may_exceed_its_top_speed_by_the_catch_up_factor():
    # top speed 22 m/s; member 2 (CS) 60 m behind member 1 at 21.99 m/s: its law asks
    # more than the room allows, so its next speed is its top speed times 1.1 (simpla's
    # follower speedFactor, asked for here) = 24.2 m/s when it drives at 24.19; the head
    # (member 1) at 21.99 behind a human far ahead stops at 22 exactly
    assert TransitionParams().catch_up_speed_factor == 1.0  # none unless asked
    fleet = Fleet(STEP_S, transition=dataclasses.replace(NO_TRANSITION,
                                                         catch_up_speed_factor=1.1))
    info = VehicleInfo(length_m=5.0, max_speed_mps=22.0)
    human, cav = _line(fleet, 25.0, [(300.0, 21.99), (60.0, 24.19)], info)
    assert fleet.place_of(cav[1])[1] == 2  # near enough to join: 55 m <= 2 s x 24.19 + 10
    got = fleet.step()
    assert got.next_speed_mps[cav[0]] == pytest.approx(22.0, rel=1e-12)
    assert got.next_speed_mps[cav[1]] == pytest.approx(24.2, rel=1e-12)


def test_links_open_for_what_each_role_reads_from_a_message():
    # a CS platoon behind a broadcasting profile leader p whose acceleration the platoon
    # does not use (exogenous_acceleration_known False): member 1's predecessor and leader
    # are p, sensed by radar, nothing received: no link. Members 2 and 3 receive their
    # predecessor's acceleration and p's position and speed (the leader, not the
    # predecessor, so communicated): links to both
    params = preset("cs-5.2", size=5).with_(exogenous_acceleration_known=False)
    fleet = Fleet(STEP_S, max_delay_s=1.0, transition=NO_TRANSITION, comm=CommParams(timeout_s=5.0))
    lead = fleet.admit_other("p", VehicleInfo(length_m=5.0, communicates=True), 20.0, 500.0)
    cav = np.array([fleet.admit_cav(f"c{i}", params, VehicleInfo(length_m=5.0), 20.0,
                                    470.0 - 30.0 * i + 5.0 * (i == 2)) for i in range(3)])
    fleet.observe(cav, np.r_[lead, cav[:-1]], np.full(3, 30.0))
    assert [fleet.nominal_role(s)[1] for s in cav] == [
        (int(cav[0]), int(lead), int(lead)), (int(cav[1]), int(cav[0]), int(lead)),
        (int(cav[2]), int(cav[1]), int(lead))]
    senders = [set(fleet.comm.link_of.get(int(s), {})) for s in cav]
    assert senders == [set(), {int(cav[0]), int(lead)}, {int(cav[1]), int(lead)}]
    # the leader's link measures the distance along the platoon: c2's odometer is 5 m off
    # its road position, so its anchor to p (90 m ahead, odometers 500 and 415) is 5 m
    link = fleet.comm.link_of[int(cav[2])][int(lead)]
    assert fleet.comm.anchor_m[link] == pytest.approx(90.0 - (500.0 - 415.0))


def test_a_late_message_ages_only_the_communicated_terms():
    # member 1 at 18 m/s behind a broadcasting profile leader at 20 m/s (both steady, no
    # acceleration): the radar reads the leader's position and speed now, only its
    # acceleration comes by message. With the leader silent from step 2 that message ages
    # (3 steps at step 4), but the command stays Eq. 6 on the present gap,
    # 0.1 (gap - 10 - 1.4 x 18) + 0.7 (20 - 18): sensed terms are never aged
    fleet = Fleet(STEP_S, max_delay_s=1.0, transition=NO_TRANSITION, comm=CommParams(timeout_s=5.0))
    lead = fleet.admit_other("p", VehicleInfo(length_m=5.0, communicates=True), 20.0, 500.0)
    cav = np.array([fleet.admit_cav("c0", HYBRID, VehicleInfo(length_m=5.0), 18.0, 460.0)])
    slots = np.r_[lead, cav]
    ages = []
    for k in range(5):
        odo = np.array([500.0 + 2.0 * k, 460.0 + 1.8 * k])
        fleet.odometer_m[slots] = odo
        fleet.observe(cav, np.array([lead]), np.array([odo[0] - odo[1]]))
        fleet.comm.muted[lead] = k >= 2
        got = fleet.step()
        ages.append(int(fleet.comm.extra_age[fleet.comm.link_of[int(cav[0])][int(lead)]]))
        gap = odo[0] - odo[1]
        assert got.command_mps2[cav[0]] == pytest.approx(0.1 * (gap - 10.0 - 1.4 * 18.0) + 0.7 * 2.0,
                                                         rel=1e-12, abs=1e-12), k
    assert ages == [0, 0, 1, 2, 3]


def test_next_speeds_stop_at_0_and_at_the_top_speed_with_the_lag_s_own_share():
    # 0.001 m/s, 8 m front to front behind a standing human: Eq. 6 asks
    # 0.1 (8 - 10 - 1.4 x 0.001) + 0.7 (0 - 0.001) = -0.2008 m/s^2, which would take the
    # speed below 0 within the step: it stops at 0
    fleet = Fleet(STEP_S, transition=NO_TRANSITION)
    human, cav = _line(fleet, 0.0, [(8.0, 0.001)])
    got = fleet.step()
    u = 0.1 * (8.0 - 10.0 - 1.4 * 0.001) + 0.7 * (0.0 - 0.001)
    assert got.command_mps2[cav[0]] == pytest.approx(u, rel=1e-12)
    assert 0.001 + u * STEP_S * (1 - ZOH) < 0 and got.next_speed_mps[cav[0]] == 0.0
    # accelerating at 0.5 m/s^2 (21.9 -> 21.95 m/s in the step) under a 22 m/s top speed:
    # the lag carries alpha dt a = 0.0409 m/s of it, the command gets only the rest of the
    # room, and the next speed is 22 exactly
    fleet = Fleet(STEP_S, transition=NO_TRANSITION)
    _, cav = _line(fleet, 25.0, [(300.0, 21.9)], VehicleInfo(length_m=5.0, max_speed_mps=22.0))
    fleet.speed_mps[cav[0]] = 21.95
    got = fleet.step()
    assert got.accel_mps2[cav[0]] == pytest.approx(0.5, rel=1e-9)
    room = 22.0 - 21.95 - STEP_S * ZOH * 0.5
    assert got.command_mps2[cav[0]] == pytest.approx(room / (STEP_S * (1 - ZOH)), rel=1e-9)
    assert got.next_speed_mps[cav[0]] == pytest.approx(22.0, rel=1e-12)


@pytest.mark.parametrize("braking", [False, True])
def test_the_collision_rule_acts_only_when_enabled_even_in_an_urgent_transition(braking):
    # 8 m front to front (3 m bumper gap) at 10 m/s behind a human at 6 m/s: a new role
    # with a spacing error starts a transition, and the slot is urgent (3 m < 4 m/s x 3 s);
    # the collision rule (16 / (2 x max(3 - 2, 0.1)) = 8 m/s^2) acts only if enabled
    fleet = Fleet(STEP_S, collision_braking=braking)
    human, cav = _line(fleet, 6.0, [(8.0, 10.0)])
    got = fleet.step()
    assert fleet.transitions.any_active and fleet._closing_fast(cav).tolist() == [True]
    assert fleet.collision_brakings == (1 if braking else 0)
    if braking:
        assert got.command_mps2[cav[0]] <= -8.0
    else:
        assert got.command_mps2[cav[0]] > -8.0


def test_a_command_equal_to_the_braking_ceiling_is_not_counted_as_floored():
    fleet, lead, cav, _, _ = _radio_platoon(CommParams(), gap_m=8.0)
    fleet.comm.effective[cav[0]] = True
    ceiling = fleet._braking_ceiling(np.full(fleet.capacity, -10.0))
    assert fleet.floored_steps == 0  # -3.40 is not below -10
    fleet._braking_ceiling(np.where(np.isfinite(ceiling), ceiling, 0.0))
    assert fleet.floored_steps == 0  # equal: the ceiling did not lower it
    fleet._braking_ceiling(np.where(np.isfinite(ceiling), ceiling + 1e-9, 0.0))
    assert fleet.floored_steps == 1


def test_mode_events_only_for_cavs_with_a_role():
    # a head SUMO drives (free road, no role) logs nothing; a follower logs its mode
    fleet = Fleet(STEP_S, max_delay_s=1.0, transition=NO_TRANSITION, comm=CommParams())
    cav = np.array([fleet.admit_cav(f"c{i}", HYBRID, VehicleInfo(length_m=5.0), 20.0,
                                    500.0 - 40.0 * i) for i in range(2)])
    fleet.observe(cav, np.array([NO_VEHICLE, cav[0]]), np.array([0.0, 40.0]))
    assert fleet.nominal_role(cav[0]) is None and int(cav[0]) not in fleet._roles
    fleet.comm_events.clear()
    fleet._log_modes([int(cav[0]), int(cav[1])])
    assert [(e.slot, e.event, e.member) for e in fleet.comm_events] == [(int(cav[1]), "recovered", 2)]
    assert fleet.comm_events[0].detail.startswith("fresh: ")
    # a slot without a place (released) logs nothing either
    fleet.release("c1")
    fleet.comm_events.clear()
    fleet._log_modes([int(cav[1])])
    assert fleet.comm_events == []


def test_a_top_speed_change_of_exactly_the_tolerance_is_none():
    # 0.02 - 0.01 is 0.01 exactly in binary floating point
    fleet = Fleet(STEP_S, transition=NO_TRANSITION)
    _, cav = _line(fleet, 20.0, [(40.0, 0.0)], VehicleInfo(length_m=5.0, max_speed_mps=0.01))
    assert 0.02 - 0.01 == TOP_SPEED_TOLERANCE_MPS
    assert fleet.update_top_speeds(cav, np.array([0.02])) == []


def test_stop_braking_engages_at_exactly_1_5_and_floors_the_divisor_at_0_1_m():
    from sumo_platoon.core.fleet_safety import STOP_DECEL_MPS2, STOP_SHORT_M

    assert (STOP_DECEL_MPS2, STOP_SHORT_M) == (1.5, 0.1)
    # a standing human 10 m front to front ahead (member 1's equilibrium at v = 0), the CAV
    # at 3 m/s with its stop 3.1 m ahead: 9 / (2 x (3.1 - 0.1)) = 1.5 exactly engages it
    fleet = Fleet(STEP_S, transition=NO_TRANSITION)
    human, cav = _line(fleet, 0.0, [(10.0, 3.0)])
    fleet.set_stop_distances(cav, np.array([3.1]))
    u = 0.1 * (10.0 - 10.0 - 1.4 * 3.0) + 0.7 * (0.0 - 3.0)  # -2.52: brakes harder already
    assert fleet.step().command_mps2[cav[0]] == pytest.approx(u, rel=1e-12)
    assert fleet._stop_engaged[cav[0]] and fleet.stop_brakings == 0
    # 1 m/s and 0.15 m to go: the divisor's floor 0.1 m, 1 / 0.2 = 5 m/s^2 (the law, with
    # the 20 m/s^2 of deceleration it sees, asks more than -5)
    fleet.speed_mps[cav[0]] = 1.0
    fleet.set_stop_distances(cav, np.array([0.15]))
    assert fleet.step().command_mps2[cav[0]] == pytest.approx(-5.0, rel=1e-12)
    assert fleet.stop_brakings == 1


def test_bumper_gaps_from_odometers_on_other_origins_and_the_ttc_boundary():
    # odometers 100 m apart from the road positions: the link (front-to-front distance
    # minus odometer difference) carries the difference; 35 m front to front, 5 m long
    fleet = Fleet(STEP_S, transition=NO_TRANSITION, collision_braking=True)
    human = fleet.admit_other("h", VehicleInfo(length_m=5.0), 10.0, 1000.0)
    cav = np.array([fleet.admit_cav("c", HYBRID, VehicleInfo(length_m=5.0), 20.0, 1065.0)])
    fleet.observe(cav, np.array([human]), np.array([35.0]))
    assert fleet.link_m[cav[0]] == 35.0 - (1000.0 - 1065.0)
    assert fleet._bumper_gap_m(cav, np.array([human]))[0] == 30.0
    # 30 m closing at 10 m/s is exactly 3 s: not urgent (strictly below)
    assert fleet._closing_fast(cav).tolist() == [False]
    fleet.odometer_m[human] -= 0.5  # 29.5 m: urgent
    assert fleet._closing_fast(cav).tolist() == [True]


def test_a_lone_cruising_cav_in_a_one_slot_fleet():
    fleet = Fleet(STEP_S, capacity=1, free_road="cruise", collision_braking=True)
    cav = np.array([fleet.admit_cav("c", HYBRID, VehicleInfo(length_m=5.0, max_speed_mps=25.0),
                                    20.0, 0.0)])
    fleet.observe(cav, np.array([NO_VEHICLE]), np.array([0.0]))
    got = fleet.step()
    assert got.controlled.tolist() == [0]
    # k_v (25 - 20) = 3.5: a free head speeds up as its law says (its vType's accel, here
    # none, bounds it); only its slowing is held to the cruise pace of 1.5 m/s^2
    assert got.command_mps2[0] == pytest.approx(0.7 * 5.0)
    assert fleet.collision_brakings == 0


def test_controlled_slots_and_the_place_of_a_non_member():
    fleet = Fleet(STEP_S, transition=NO_TRANSITION)
    human, cav = _line(fleet, 20.0, [(40.0, 20.0), (40.0, 20.0)])
    assert fleet.controlled_slots.tolist() == cav.tolist()  # the human is SUMO's
    assert fleet.place_of(human) == (-1, 0, "none")
    assert fleet.place_of(cav[1])[1:] == (2, "follower")


def test_a_bumper_gap_of_exactly_2_m_is_not_urgent():
    fleet = Fleet(STEP_S, transition=NO_TRANSITION)
    human, cav = _line(fleet, 10.0, [(7.0, 10.0)])  # 7 - 5 = 2 m, not closing
    assert fleet._bumper_gap_m(cav, fleet.ahead[cav])[0] == EMERGENCY_GAP_M
    assert fleet._closing_fast(cav).tolist() == [False]


def test_a_command_already_at_the_stop_braking_is_not_a_stop_braking():
    # a cruising head at 3 m/s with a free-road speed of 0.5 m/s: the cruise law asks
    # 0.7 (0.5 - 3) = -1.75, held at -1.5 m/s^2 on a free road; its stop 3.1 m ahead needs
    # 9 / (2 x 3.0) = 1.5 exactly: engaged, but the command is already -1.5, not counted
    fleet = Fleet(STEP_S, transition=NO_TRANSITION, free_road="cruise")
    cav = np.array([fleet.admit_cav("c", HYBRID, VehicleInfo(length_m=5.0, max_speed_mps=0.5),
                                    3.0, 0.0)])
    fleet.observe(cav, np.array([NO_VEHICLE]), np.array([0.0]))
    fleet.set_stop_distances(cav, np.array([3.1]))
    assert fleet.step().command_mps2[cav[0]] == -1.5
    assert fleet._stop_engaged[cav[0]] and fleet.stop_brakings == 0


@pytest.mark.parametrize("ftf_m, hidden", [(38.5, False), (37.5, True)])
def test_a_new_ctg_role_hides_a_too_close_spacing_error_but_never_a_too_far_one(ftf_m, hidden):
    # member 1 (CTG) at 20 m/s behind a human at 20 m/s: its spacing error is
    # ftf - 5 - 5 - 1.4 x 20 = ftf - 38, so +0.5 m (too far back) and -0.5 m (too close)
    fleet = Fleet(STEP_S)  # the default transitions: errors above 0.05 m start one
    _, cav = _line(fleet, 20.0, [(ftf_m, 20.0)])
    got = fleet.step()
    law = _ctg_member1_mps2(ftf_m, 20.0, 20.0)
    assert law == pytest.approx(0.1 * (ftf_m - 38.0))
    assert fleet.transitions.any_active is hidden
    if hidden:  # too close: handed to the law at the gap's rate, the law sees less of it
        assert -0.5 < fleet.transitions.offset_of(cav[0])[0] < -0.3  # one target: the human
        assert abs(got.command_mps2[cav[0]]) < abs(law)
    else:  # too far back: the law closes it at its own pace from the first step
        assert got.command_mps2[cav[0]] == pytest.approx(law, rel=1e-9)
