"""core/formation.py on hand-built chains: join, split at the maximum size, merge only when
both platoons fit, cut-in, leave, dissolve, a head that leaves, rings.

Slots below 50 are CAVs, 100 and up are human drivers."""

import pytest

from sumo_platoon.core.formation import NO_VEHICLE, Formation, Place, role_of

HUMAN, OTHER_HUMAN = 100, 200


def _formation(max_size=3, incompatible=()):
    return Formation(lambda f, a: a < 50 and (f, a) not in incompatible,
                     lambda head: max_size, lambda s: s < 50)


def _kinds(events):
    return sorted((e.slot, e.event) for e in events)


def _chain(f, place_of):
    """{slot: (platoon, member, head, exogenous)} of the given slots."""
    return {s: tuple(vars(f.place[s]).values()) for s in place_of}


def test_a_chain_joins_and_splits_at_the_maximum_size():
    f = _formation(max_size=3)
    events = f.update({0: HUMAN, 1: 0, 2: 1, 3: 2, 4: 3})
    assert _kinds(events) == [(0, "form"), (1, "join"), (2, "join"), (3, "form"), (4, "join")]
    a, b = f.place[0].platoon, f.place[3].platoon
    assert a != b
    assert _chain(f, range(5)) == {0: (a, 1, 0, HUMAN), 1: (a, 2, 0, HUMAN), 2: (a, 3, 0, HUMAN),
                                   3: (b, 1, 3, 2), 4: (b, 2, 3, 2)}
    assert f.size_of(a) == 3 and f.size_of(b) == 2 and f.size_of(99) == 0
    assert f.members == {a: {0, 1, 2}, b: {3, 4}}
    assert [e.role for e in events if e.slot in (0, 1)] == ["leader", "follower"]
    assert f.changed == {0, 1, 2, 3, 4}
    # nothing new ahead: no events
    assert f.update({0: HUMAN, 1: 0}) == []


def test_the_size_bound_is_the_heads():
    f = Formation(lambda fo, a: True, lambda head: 2 if head == 0 else 4, lambda s: True)
    f.update({0: NO_VEHICLE, 1: 0, 2: 1, 3: 2, 4: 3})
    assert [f.place[s].member for s in range(5)] == [1, 2, 1, 2, 3]
    assert role_of(f.place[0]) == "free" and role_of(f.place[2]) == "leader"
    assert role_of(None) == "none"


def test_an_incompatible_cav_heads_behind_the_other():
    f = _formation(max_size=5, incompatible={(1, 0)})
    events = f.update({0: HUMAN, 1: 0, 2: 1})
    assert _kinds(events) == [(0, "form"), (1, "form"), (2, "join")]
    assert f.place[1] == Place(f.place[1].platoon, 1, 1, 0)
    assert f.place[2].member == 2 and f.place[2].head == 1


@pytest.mark.parametrize("max_size, merges", [(3, False), (4, True)])
def test_platoons_merge_only_when_both_fit(max_size, merges):
    f = _formation(max_size)
    f.update({0: NO_VEHICLE, 1: 0, 5: HUMAN, 6: 5})
    front, back = f.place[0].platoon, f.place[5].platoon
    events = f.update({5: 1})  # the human between them left the lane
    if merges:
        assert _kinds(events) == [(5, "dissolve"), (5, "join"), (6, "join")]
        assert _chain(f, (5, 6)) == {5: (front, 3, 0, NO_VEHICLE), 6: (front, 4, 0, NO_VEHICLE)}
        assert f.size_of(front) == 4 and back not in f.members
        assert [e.platoon for e in events if e.event == "dissolve"] == [back]
    else:
        # 2 + 2 > 3: the platoon behind keeps its identity; only its head's exogenous changed
        assert _kinds(events) == [(5, "exogenous")]
        assert _chain(f, (5, 6)) == {5: (back, 1, 5, 1), 6: (back, 2, 5, 1)}


def test_a_single_cav_joins_a_platoon_that_fits_it():
    f = _formation(3)
    f.update({0: NO_VEHICLE, 1: 0, 5: HUMAN})
    alone = f.place[5].platoon
    events = f.update({5: 1})
    assert _kinds(events) == [(5, "dissolve"), (5, "join")]
    assert f.place[5].member == 3 and alone not in f.members


def test_cut_in_starts_a_platoon_behind_the_human():
    f = _formation(5)
    f.update({0: HUMAN, 1: 0, 2: 1, 3: 2})
    a = f.place[0].platoon
    events = f.update({2: OTHER_HUMAN})
    new = f.place[2].platoon
    assert new != a
    assert _kinds(events) == [(2, "cut-in"), (2, "form"), (3, "join")]
    assert _chain(f, (2, 3)) == {2: (new, 1, 2, OTHER_HUMAN), 3: (new, 2, 2, OTHER_HUMAN)}
    assert f.size_of(a) == 2 and f.size_of(new) == 2


def test_a_follower_that_can_no_longer_join_splits():
    compatible = {"ok": True}
    f = Formation(lambda fo, a: a < 50 and (compatible["ok"] or fo != 2), lambda h: 5,
                  lambda s: s < 50)
    f.update({0: HUMAN, 1: 0, 2: 1, 3: 2})
    compatible["ok"] = False
    events = f.update({2: 0})  # a lane change to behind the head, which it may not follow
    assert _kinds(events) == [(2, "form"), (2, "split"), (3, "join")]
    assert f.place[2].member == 1 and f.place[2].exogenous == 0
    assert f.place[3].head == 2 and f.place[3].member == 2


def test_leave_of_a_follower_and_of_the_head():
    f = _formation(5)
    f.update({0: HUMAN, 1: 0, 2: 1, 3: 2})
    a = f.place[0].platoon
    events = f.remove(2)
    assert _kinds(events) == [(2, "leave"), (3, "form"), (3, "split")]
    assert f.place[3] == Place(f.place[3].platoon, 1, 3, NO_VEHICLE)
    assert f.place[3].platoon != a and f.size_of(a) == 2 and 2 not in f.place
    # the head leaves: the next member carries the platoon on (same id), its follower reindexes
    events = f.remove(0)
    assert _kinds(events) == [(0, "leave"), (1, "reindex")]
    assert f.place[1] == Place(a, 1, 1, NO_VEHICLE)
    assert f.members[a] == {1}
    assert [e.role for e in events if e.slot == 0] == ["leader"]


def test_the_last_member_leaving_dissolves_the_platoon():
    f = _formation(5)
    f.update({4: HUMAN})
    p = f.place[4].platoon
    events = f.remove(4)
    assert [(e.slot, e.event, e.platoon, e.member) for e in events] == [
        (4, "leave", p, 1), (4, "dissolve", p, 0)]
    assert f.members == {} and f.size_of(p) == 0
    assert f.remove(4) == []  # not a member any more: nothing


def test_a_human_gone_from_ahead_frees_the_head():
    f = _formation(5)
    f.update({0: HUMAN, 1: 0})
    events = f.forget_vehicle(HUMAN)
    assert [(e.slot, e.event, e.role) for e in events] == [(0, "exogenous", "free")]
    assert f.place[0].exogenous == NO_VEHICLE and f.place[1].exogenous == NO_VEHICLE
    assert f.forget_vehicle(OTHER_HUMAN) == []


@pytest.mark.parametrize("order", [(0, 1, 2), (2, 0, 1), (1, 2, 0)])
def test_a_ring_is_cut_into_one_platoon(order):
    ahead = {0: 2, 1: 0, 2: 1}
    f = _formation(5)
    f.update({s: ahead[s] for s in order})
    heads = [s for s in ahead if f.place[s].member == 1]
    assert len(heads) == 1
    head = heads[0]
    # behind the head, each member is one more than the vehicle it follows
    assert sorted(f.place[s].member for s in ahead) == [1, 2, 3]
    for s in ahead:
        if s != head:
            assert f.place[s].member == f.place[ahead[s]].member + 1
            assert f.place[s].head == head
    assert f.place[head].exogenous == ahead[head]


def test_a_ring_is_cut_where_the_update_reaches_first():
    # the docstring's rule: whichever CAV the update settles first heads the ring
    f = _formation(5)
    f.update({2: 1, 0: 2, 1: 0})
    heads = [s for s in (0, 1, 2) if f.place[s].member == 1]
    assert heads == [2] and sorted(f.place[s].member for s in (0, 1, 2)) == [1, 2, 3]


def test_a_cut_in_behind_the_head_starts_a_new_platoon():
    # the head is still there: member 2 must not carry the head's platoon id away
    f = _formation(5)
    f.update({0: HUMAN, 1: 0, 2: 1})
    a = f.place[0].platoon
    events = f.update({1: OTHER_HUMAN})
    assert _kinds(events) == [(1, "cut-in"), (1, "form"), (2, "join")]
    assert f.place[1].platoon != a and f.place[0].platoon == a
    assert f.members[a] == {0} and f.size_of(f.place[1].platoon) == 2


def test_a_ring_with_room_for_all_does_not_close_on_itself():
    ahead = {0: 2, 1: 0, 2: 1}
    f = _formation(10)  # 3 + 3 would fit: only the ring guard keeps the head a head
    f.update(ahead)
    assert sorted(f.place[s].member for s in ahead) == [1, 2, 3]
    assert len({f.place[s].platoon for s in ahead}) == 1


def test_platoon_ids_count_from_0_in_the_order_platoons_form_and_are_never_reused():
    # platoons.csv's ids: never negative (the engine and measures/platoons.py read a platoon
    # < 0 as "no platoon"), one new id per episode. Chain 0..4 behind a human, size 2: the
    # update settles 0 first, so (0, 1) is platoon 0, (2, 3) platoon 1, (4) platoon 2
    f = _formation(max_size=2)
    events = f.update({0: HUMAN, 1: 0, 2: 1, 3: 2, 4: 3})
    assert [f.place[s].platoon for s in range(5)] == [0, 0, 1, 1, 2]
    assert [(e.slot, e.platoon) for e in events if e.event == "form"] == [(0, 0), (2, 1), (4, 2)]
    assert _kinds(f.remove(4)) == [(4, "dissolve"), (4, "leave")]  # platoon 2 is gone
    f.update({5: 3})  # a new CAV behind the full platoon 1: a new id, 3, not 2 again
    assert f.place[5].platoon == 3 and f.members == {0: {0, 1}, 1: {2, 3}, 3: {5}}


def test_a_cav_behind_the_same_vehicle_in_another_platoon_leaves_the_place_behind_it_free():
    # CAV 1 may not follow CAV 0 (it heads a platoon of its own behind it); CAV 2, which
    # also has 0 ahead (a merging lane), finds the place behind 0 in 0's platoon free
    f = _formation(max_size=10, incompatible={(1, 0)})
    f.update({0: HUMAN, 1: 0})
    assert f.place[1].platoon != f.place[0].platoon and f.place[1].member == 1
    f.update({2: 0})
    assert (f.place[2].platoon, f.place[2].member) == (f.place[0].platoon, 2)


@pytest.mark.parametrize("order", [(1, 2), (2, 1)])
def test_two_new_cavs_behind_one_vehicle_in_one_update_one_joins_and_one_heads(order):
    # the first settled finds the other not yet placed: the place behind 0 is free for it
    f = _formation(max_size=10)
    f.update({0: HUMAN, **{slot: 0 for slot in order}})
    joined = [s for s in order if (f.place[s].platoon, f.place[s].member) == (f.place[0].platoon, 2)]
    assert len(joined) == 1
    (heads,) = set(order) - set(joined)
    assert f.place[heads].platoon != f.place[0].platoon
    assert (f.place[heads].member, f.place[heads].head, f.place[heads].exogenous) == (1, heads, 0)
