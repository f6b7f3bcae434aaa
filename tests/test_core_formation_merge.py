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
