"""Platoons formed from the road: who leads, who follows, from the vehicle ahead of each CAV.

Each step the engine reports, for every CAV, the vehicle directly ahead of it on its lane
within the formation range (SUMO's own leader, across edges and junction lanes). From that
alone:

- a CAV behind a communicating, compatible CAV (same system and, for CTG-based platoons,
  the same r) joins that CAV's platoon as the next member, up to the platoon head's maximum
  size (``PlatoonParams.size``), unless another CAV already follows that CAV in it (a
  platoon is a chain: at a merge the second chain heads a platoon of its own); past the
  size a new platoon starts. A head with followers joins
  the platoon ahead only if both platoons fit in one (a merge), so platoons keep their
  identity when the one ahead shrinks;
- any other CAV heads a platoon (member 1): behind whatever is ahead (a human driver, a
  profile leader, an incompatible or full platoon's tail: the exogenous vehicle 0), or
  behind nothing within range (free road: SUMO's own model drives it).

Only the CAVs whose vehicle ahead changed, and those behind them whose place changes in
turn, are looked at again (``update``), so a change costs in proportion to what changed.
A ring of CAVs that follow each other all round is cut at one of them (the one the update
reaches first heads; which one depends on the order of the update, not on the slots).

Events: ``form`` (a CAV heads a new platoon), ``join`` (it becomes a follower of a platoon
it was not in), ``split`` (a follower now heads a platoon or follows another one),
``cut-in`` (the vehicle ahead of a follower is now a non-platoon vehicle), ``reindex`` (same
platoon, other place), ``leave`` (out of control), ``dissolve`` (a platoon has no member
left), ``exogenous`` (the vehicle ahead of a head changed). ``platoon`` ids are integers, new for every platoon episode; a follower that takes
over from a head that left keeps the platoon's id.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from dataclasses import dataclass

NO_VEHICLE = -1


@dataclass(frozen=True)
class Place:
    """A CAV's place: platoon id, member index (1 = head), head slot, exogenous slot."""

    platoon: int
    member: int
    head: int
    exogenous: int  # the vehicle ahead of the head, NO_VEHICLE on a free road


@dataclass(frozen=True)
class Event:
    slot: int
    event: str
    platoon: int
    member: int
    role: str


def role_of(place: Place | None) -> str:
    if place is None:
        return "none"
    if place.member > 1:
        return "follower"
    return "leader" if place.exogenous != NO_VEHICLE else "free"


class Formation:
    """Membership of every CAV slot, kept up to date from the vehicles ahead."""

    def __init__(self, compatible: Callable[[int, int], bool],
                 max_size: Callable[[int], int], is_member: Callable[[int], bool],
                 close_enough: Callable[[int, int], bool] | None = None):
        self._compatible = compatible  # (follower slot, slot ahead) -> may join
        self._max_size = max_size  # head slot -> largest platoon it heads
        self._is_member = is_member  # slot -> is a CAV under formation
        # (slot, slot ahead) -> near enough to join now; a CAV kept out only by this waits
        # (``waiting``) and is settled again when the caller finds it near (``resettle``)
        self._close_enough = close_enough or (lambda slot, ahead: True)
        self.waiting: set[int] = set()
        self.ahead: dict[int, int] = {}
        self.followers: dict[int, set[int]] = {}
        self.place: dict[int, Place] = {}
        self._head_of_platoon: dict[int, int] = {}
        self._size: dict[int, int] = {}
        self.members: dict[int, set[int]] = {}  # platoon id -> its slots
        self._next_id = 0
        self.changed: set[int] = set()  # slots whose place changed since the caller cleared it

    def size_of(self, platoon: int) -> int:
        return self._size.get(platoon, 0)

    # -- changes --------------------------------------------------------------------
    def remove(self, slot: int) -> list[Event]:
        """A CAV out of formation (arrived, teleported, released); its followers re-form."""
        events = []
        place = self.place.pop(slot, None)
        self.changed.discard(slot)
        self.waiting.discard(slot)
        if place is not None:
            self._size[place.platoon] -= 1
            self.members.get(place.platoon, set()).discard(slot)
            events.append(Event(slot, "leave", place.platoon, place.member, role_of(place)))
            events += self._shrink(place.platoon)
        behind = self.followers.pop(slot, set())
        self._unlink(slot)
        self.ahead.pop(slot, None)
        for f in behind:
            self.ahead[f] = NO_VEHICLE
        return events + self._reform(behind)

    def forget_vehicle(self, slot: int) -> list[Event]:
        """A non-member vehicle gone: whoever had it ahead now has nothing ahead."""
        behind = self.followers.pop(slot, set())
        for f in behind:
            self.ahead[f] = NO_VEHICLE
        return self._reform(behind)

    def update(self, ahead: dict[int, int]) -> list[Event]:
        """New vehicles ahead of some CAVs (new CAVs included); returns the events."""
        changed = []
        for slot, new in ahead.items():
            if self.ahead.get(slot, None) == new and slot in self.place:
                continue
            old = self.ahead.get(slot, NO_VEHICLE)
            if old != NO_VEHICLE:  # the place it leaves may be one another CAV waits for
                changed.extend(f for f in self.followers.get(old, ()) if f != slot)
            self._unlink(slot)
            self.ahead[slot] = new
            if new != NO_VEHICLE:
                self.followers.setdefault(new, set()).add(slot)
            changed.append(slot)
        return self._reform(changed)

    def resettle(self, slots: Iterable[int]) -> list[Event]:
        """Settle these CAVs again with what they have ahead (a waiting CAV now near)."""
        return self._reform(list(slots))

    def _unlink(self, slot: int) -> None:
        old = self.ahead.get(slot, NO_VEHICLE)
        if old != NO_VEHICLE and old in self.followers:
            self.followers[old].discard(slot)

    # -- the places -----------------------------------------------------------------
    def _reform(self, slots: Iterable[int]) -> list[Event]:
        events: list[Event] = []
        queue = [s for s in slots if self._is_member(s)]
        seen_in_pass: set[int] = set()
        while queue:
            slot = queue.pop()
            order = self._chain_to_settle(slot, seen_in_pass)
            for s in order:
                changed, evs = self._settle(s)
                events += evs
                if changed:
                    queue.extend(f for f in self.followers.get(s, ()) if self._is_member(f))
        # a place settled twice in one pass says only where it ended
        last = {(e.slot, e.event): k for k, e in enumerate(events)}
        return [e for k, e in enumerate(events) if last[(e.slot, e.event)] == k]

    def _chain_to_settle(self, slot: int, seen: set[int]) -> list[int]:
        """``slot`` and the CAVs ahead of it whose place is not settled yet, front first."""
        chain, on_chain = [slot], {slot}
        s = self.ahead.get(slot, NO_VEHICLE)
        while s != NO_VEHICLE and self._is_member(s) and s not in self.place and s not in on_chain:
            chain.append(s)
            on_chain.add(s)
            s = self.ahead.get(s, NO_VEHICLE)
        seen.update(chain)
        return chain[::-1]

    def _settle(self, slot: int) -> tuple[bool, list[Event]]:
        old = self.place.get(slot)
        ahead = self.ahead.get(slot, NO_VEHICLE)
        front = self.place.get(ahead) if ahead != NO_VEHICLE else None
        # a head with followers brings its whole platoon along, or stays a head: platoons
        # merge only when both fit, so a leave at the front never re-chunks the corridor
        bringing = self.size_of(old.platoon) if old is not None and old.member == 1 else 1
        joins = (
            front is not None and self._compatible(slot, ahead)
            and front.member + bringing <= self._max_size(front.head)
            and not self._ahead_of_in_platoon(slot, front)
            and not self._place_behind_taken(slot, ahead, front)
        )
        # a CAV already right behind ``ahead`` in its platoon stays whatever the gap; one
        # that would join it now does so only when near (an approach at its own pace first)
        staying = (old is not None and front is not None and old.platoon == front.platoon
                   and old.member == front.member + 1)
        self.waiting.discard(slot)
        if joins and not staying and not self._close_enough(slot, ahead):
            joins = False
            self.waiting.add(slot)
        if joins:
            new = Place(front.platoon, front.member + 1, front.head, front.exogenous)
        else:
            platoon = self._platoon_for_head(slot, old)
            new = Place(platoon, 1, slot, ahead)
        if new == old:
            return False, []
        self.place[slot] = new
        self.changed.add(slot)
        events = self._events(slot, old, new, ahead)
        if old is not None and old.platoon != new.platoon:
            self._size[old.platoon] -= 1
            self.members.get(old.platoon, set()).discard(slot)
            events += self._shrink(old.platoon)
        if old is None or old.platoon != new.platoon:
            self._size[new.platoon] = self._size.get(new.platoon, 0) + 1
            self.members.setdefault(new.platoon, set()).add(slot)
        if new.member == 1:
            self._head_of_platoon[new.platoon] = slot
        return True, events

    def _place_behind_taken(self, slot: int, ahead: int, front: Place) -> bool:
        """Another CAV that has ``ahead`` ahead of it already follows it in its platoon.
        Two CAVs can report one vehicle ahead (two lanes merging, a lane change under way,
        sublanes): a platoon is a chain, so the one already there keeps the place and the
        other heads a platoon of its own behind that vehicle. Without this, two chains
        merged at an on-ramp counted as one platoon: 17 members with n = 10, and two of
        each member number."""
        for other in self.followers.get(ahead, ()):
            if other == slot:
                continue
            place = self.place.get(other)
            if place is not None and place.platoon == front.platoon \
                    and place.member == front.member + 1:
                return True
        return False

    def _ahead_of_in_platoon(self, slot: int, front: Place) -> bool:
        """Joining would close a ring: ``slot`` is already the head of the platoon ahead."""
        return front.head == slot

    def _platoon_for_head(self, slot: int, old: Place | None) -> int:
        if old is not None and old.member == 1:
            return old.platoon
        if old is not None:
            head = self._head_of_platoon.get(old.platoon)
            head_place = self.place.get(head) if head is not None else None
            head_gone = head_place is None or head_place.platoon != old.platoon
            if head_gone and old.member == 2:
                return old.platoon  # the head left: the next member carries the platoon on
        self._next_id += 1
        return self._next_id - 1

    def _events(self, slot: int, old: Place | None, new: Place, ahead: int) -> list[Event]:
        role = role_of(new)
        if old is None:
            kind = "form" if new.member == 1 else "join"
        elif old.platoon == new.platoon:
            kind = "reindex"
        elif new.member == 1:
            kind = "cut-in" if (old.member > 1 and ahead != NO_VEHICLE
                                and not self._is_member(ahead)) else "split"
        else:
            kind = "join"
        if kind == "reindex" and old.member == new.member:
            # only the vehicle ahead of the head changed: said once, by the head
            return [Event(slot, "exogenous", new.platoon, new.member, role)] if new.member == 1 else []
        events = [Event(slot, kind, new.platoon, new.member, role)]
        if kind in ("split", "cut-in") and self.size_of(new.platoon) == 0:
            events.append(Event(slot, "form", new.platoon, new.member, role))
        return events

    def _shrink(self, platoon: int) -> list[Event]:
        if self._size.get(platoon, 0) > 0:
            return []
        self._size.pop(platoon, None)
        self.members.pop(platoon, None)
        head = self._head_of_platoon.pop(platoon, NO_VEHICLE)
        return [Event(head, "dissolve", platoon, 0, "none")]
