"""A platoon is a chain: two CAVs that report the same vehicle ahead (two lanes merging at an
on-ramp, a lane change under way, sublanes) cannot both follow it in its platoon.

Before the check, the second chain joined too: at an on-ramp merge a platoon of 17 formed
with n = 10 and duplicate member numbers. Slots below 50 are CAVs, 100 a human driver."""

from sumo_platoon.core.formation import Formation

HUMAN = 100


def _formation(max_size=10):
    return Formation(lambda f, a: a < 50, lambda head: max_size, lambda s: s < 50)


def _members(f, platoon):
    return sorted(p.member for s, p in f.place.items() if p.platoon == platoon)


def test_a_second_chain_behind_one_vehicle_heads_its_own_platoon():
    f = _formation(max_size=10)
    # main lane: 0 <- 1 <- 2 <- 3 <- 4; ramp: 10 <- 11 <- 12 <- 13 <- 14 <- 15, and 10 sees 1
    f.update({0: HUMAN, 1: 0, 2: 1, 3: 2, 4: 3})
    main = f.place[0].platoon
    f.update({10: 1, 11: 10, 12: 11, 13: 12, 14: 13, 15: 14})
    assert _members(f, main) == [1, 2, 3, 4, 5]  # unique, contiguous, <= n
    assert f.size_of(main) == 5
    ramp = f.place[10].platoon
    assert ramp != main
    assert (f.place[10].member, f.place[10].exogenous) == (1, 1)  # heads, behind CAV 1
    assert _members(f, ramp) == [1, 2, 3, 4, 5, 6]


def test_the_place_frees_when_the_incumbent_changes_lanes():
    f = _formation(max_size=10)
    f.update({0: HUMAN, 1: 0, 2: 1})
    f.update({10: 1})
    assert f.place[10].member == 1
    # CAV 2 changes lanes: it now sees CAV 10 ahead, and 10 takes the place behind 1
    events = f.update({2: 10})
    main = f.place[0].platoon
    assert (f.place[10].platoon, f.place[10].member) == (main, 3)
    assert (f.place[2].platoon, f.place[2].member) == (main, 4)
    assert _members(f, main) == [1, 2, 3, 4]
    # 10's own platoon of one dissolves (its last word said by its head's slot)
    assert [(e.slot, e.event, e.member) for e in events] == [
        (10, "join", 3), (2, "join", 4), (10, "dissolve", 0)]


def test_merged_chains_never_exceed_the_size():
    f = _formation(max_size=10)
    f.update({k: (HUMAN if k == 0 else k - 1) for k in range(8)})  # 0..7: one platoon of 8
    f.update({20 + k: (3 if k == 0 else 20 + k - 1) for k in range(9)})  # 9 more behind 3
    for platoon in {p.platoon for p in f.place.values()}:
        members = _members(f, platoon)
        assert len(members) <= 10 and members == list(range(1, len(members) + 1))


def test_a_cav_far_behind_waits_and_joins_when_near():
    near = {"ok": False}
    f = Formation(lambda fo, a: a < 50, lambda head: 10, lambda s: s < 50,
                  close_enough=lambda slot, ahead: near["ok"] or slot != 2)
    f.update({0: HUMAN, 1: 0, 2: 1})
    main = f.place[0].platoon
    assert f.place[2].member == 1 and f.place[2].platoon != main  # too far: heads
    assert f.waiting == {2}
    near["ok"] = True
    events = f.resettle([2])
    assert (f.place[2].platoon, f.place[2].member) == (main, 3) and f.waiting == set()
    assert [(e.slot, e.event) for e in events][0] == (2, "join")
    # once in, it stays whatever the gap (no flapping at the threshold)
    near["ok"] = False
    f.resettle([2])
    assert (f.place[2].platoon, f.place[2].member) == (main, 3)


def test_the_fleet_joins_within_its_standstill_gap_two_seconds_and_ten_metres():
    import numpy as np

    from sumo_platoon.core.fleet import Fleet, VehicleInfo
    from sumo_platoon.core.fleet_formation import JOIN_STANDSTILL_M, JOIN_TIME_GAP_S
    from sumo_platoon.presets import preset

    assert (JOIN_TIME_GAP_S, JOIN_STANDSTILL_M) == (2.0, 10.0)
    info = VehicleInfo(length_m=5.0)
    d = preset("hybrid-5.2").vehicle.standstill_gap_m
    assert d == 5.0
    # front to front = length 5 + bumper gap; the threshold d + 2 s x 10 m/s + 10 m = 35 m
    for ftf, joined in ((5.0 + 35.0 - 0.01, True), (5.0 + 35.0 + 0.01, False)):
        fleet = Fleet(0.1)
        head = fleet.admit_cav("a", preset("hybrid-5.2"), info, 10.0, 100.0)
        tail = fleet.admit_cav("b", preset("hybrid-5.2"), info, 10.0, 100.0 - ftf)
        fleet.observe(np.array([head, tail]), np.array([-1, head]), np.array([0.0, ftf]))
        assert (fleet.place_of(tail)[1] == 2) is joined, ftf
        if not joined:  # it closes in: near at the next look, it joins
            fleet.odometer_m[tail] += 1.0
            fleet.observe(np.array([head, tail]), np.array([-1, head]), np.array([0.0, ftf - 1.0]))
            assert fleet.place_of(tail)[1] == 2


def test_a_cav_exactly_at_the_join_gap_joins_at_once_or_when_it_closes_to_it():
    import numpy as np

    from sumo_platoon.core.fleet import Fleet, VehicleInfo
    from sumo_platoon.presets import preset

    info = VehicleInfo(length_m=5.0)
    # 10 m/s, d = 5 m: the join gap is 5 + 2 x 10 + 10 = 35 m bumper to bumper, and a
    # front-to-front distance of 40 m (odometers 100 and 60, link 0) is exactly that
    fleet = Fleet(0.1)
    head = fleet.admit_cav("a", preset("hybrid-5.2"), info, 10.0, 100.0)
    tail = fleet.admit_cav("b", preset("hybrid-5.2"), info, 10.0, 60.0)
    fleet.observe(np.array([head, tail]), np.array([-1, head]), np.array([0.0, 40.0]))
    assert fleet.place_of(tail)[1] == 2  # at the gap is within it
    # 36 m back it waits; closed to exactly 35 m, it joins at that look
    fleet = Fleet(0.1)
    head = fleet.admit_cav("a", preset("hybrid-5.2"), info, 10.0, 100.0)
    tail = fleet.admit_cav("b", preset("hybrid-5.2"), info, 10.0, 59.0)
    fleet.observe(np.array([head, tail]), np.array([-1, head]), np.array([0.0, 41.0]))
    assert fleet.place_of(tail)[1] == 1 and fleet.link_m[tail] == 0.0
    fleet.odometer_m[tail] = 60.0
    fleet.observe(np.array([head, tail]), np.array([-1, head]), np.array([0.0, 40.0]))
    assert fleet.place_of(tail)[1] == 2
