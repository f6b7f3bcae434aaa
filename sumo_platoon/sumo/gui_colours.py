"""CAVs coloured by platoon and role in sumo-gui (``--gui``), the user's colours given back.

A ``StepObserver``: after each step it reads the fleet's formation and paints every CAV
the engine holds, one ``vehicle.setColor`` per vehicle whose colour changed:

- the hue is the platoon's: ``PALETTE[platoon id % 8]``, so a platoon keeps its colour as
  long as it keeps its id, and two platoons with consecutive ids never share one;
- the head (member 1) is the full hue, a follower the hue mixed half with white, a CAV
  whose transition (core/transition.py) is still closing its gap the hue mixed with black;
- fixed colours say what overrides the platoon's law: magenta for a CAV in the
  sensor-only law (its V2V links, or those of a CAV ahead of it, stale: comm), grey for a
  CAV of the fleet that SUMO drives (no platoon role: a free road with ``free_road =
  "sumo"``, a stop, a red light);
- a vehicle the engine lets go (it left the controlled lanes, or its platoon) gets back
  the colour it had before it was first painted: its own ``color``, or its vType's when it
  has none (a vehicle whose own colour is SUMO's default yellow gets its vType's).

Human drivers and profile leaders are never painted. The palette has no grey and no
magenta, so a role colour cannot be read as a platoon's. docs/engine.md has the legend.
"""

from __future__ import annotations

from collections.abc import Iterable

from sumo_platoon.sumo.observers import StepObserver

Colour = tuple[int, int, int, int]
# matplotlib's tab10 without its grey and pink (too near the role colours)
PALETTE: tuple[tuple[int, int, int], ...] = (
    (31, 119, 180), (255, 127, 14), (44, 160, 44), (214, 39, 40),
    (148, 103, 189), (140, 86, 75), (188, 189, 34), (23, 190, 207),
)
DEGRADED: Colour = (255, 0, 255, 255)
HANDED_TO_SUMO: Colour = (128, 128, 128, 255)
SUMO_DEFAULT: Colour = (255, 255, 0, 255)  # getColor of a vehicle given no colour
ROLES = ("head", "follower", "transition", "degraded", "sumo")


def _mix(rgb: tuple[int, int, int], other: tuple[int, int, int], share: float) -> Colour:
    r, g, b = (round(c + share * (o - c)) for c, o in zip(rgb, other, strict=True))
    return (int(r), int(g), int(b), 255)


def colour_of(platoon: int, role: str) -> Colour:
    """The colour of a CAV of platoon ``platoon`` (>= 0) in ``role`` (one of ``ROLES``)."""
    if role == "degraded":
        return DEGRADED
    if role == "sumo" or platoon < 0:
        return HANDED_TO_SUMO
    hue = PALETTE[platoon % len(PALETTE)]
    if role == "head":
        return (*hue, 255)
    if role == "follower":
        return _mix(hue, (255, 255, 255), 0.5)
    if role == "transition":
        return _mix(hue, (0, 0, 0), 0.5)
    raise ValueError(f"role {role!r}: expected one of {', '.join(ROLES)}")


def role_of_slot(fleet, slot: int, in_transition: set[int]) -> tuple[int, str]:
    """(platoon id, role for the colour) of one CAV slot of ``fleet`` (core/fleet.py)."""
    platoon, member, _ = fleet.place_of(slot)
    if platoon < 0 or not fleet.is_controlled[slot]:
        return platoon, "sumo"
    if fleet.comm is not None and fleet.comm.effective[slot]:
        return platoon, "degraded"
    if slot in in_transition:
        return platoon, "transition"
    return platoon, "head" if member == 1 else "follower"


def _shown_colour(ad, vehicle_id: str) -> Colour | None:
    """The colour sumo-gui shows: the vehicle's own, or its vType's when it has none
    (getColor then says SUMO's default yellow; once painted, the vehicle's own colour is
    what the GUI shows, so giving the default back would not bring the vType's back)."""
    own = ad.get_color(vehicle_id)
    if own is None or own != SUMO_DEFAULT:
        return own
    return ad.get_type_color(vehicle_id) or own


class PlatoonColours(StepObserver):
    """Paints the fleet's CAVs after every step; gives released ones their colour back.

    ``painted``: vehicle -> the colour last set; ``original``: vehicle -> its colour before.
    """

    def __init__(self) -> None:
        self.painted: dict[str, Colour] = {}
        self.original: dict[str, Colour] = {}

    def started(self, engine, state) -> None:
        self._paint(engine, state)

    def stepped(self, engine, state, step: int) -> None:
        self._paint(engine, state)

    def _paint(self, engine, state) -> None:
        fleet, ad = state.fleet, engine.adapter
        in_transition = set(fleet.transitions.active_slots.tolist())
        now: dict[str, Colour] = {}
        for slot in fleet.params:  # the CAVs the engine holds (profile leaders have none)
            vid = fleet.ids[slot]
            if vid is None:
                continue
            platoon, role = role_of_slot(fleet, slot, in_transition)
            now[vid] = colour_of(platoon, role)
        self._restore(ad, [v for v in self.painted if v not in now])
        for vid, colour in now.items():
            if self.painted.get(vid) == colour:
                continue
            if vid not in self.original:
                got = _shown_colour(ad, vid)
                if got is None:  # not in the network (a teleport): try again next step
                    continue
                self.original[vid] = got
            if ad.set_color(vid, colour):
                self.painted[vid] = colour

    def _restore(self, ad, released: Iterable[str]) -> None:
        for vid in released:
            self.painted.pop(vid, None)
            colour = self.original.pop(vid, None)
            if colour is not None:
                ad.set_color(vid, colour)  # False if it arrived: nothing left to paint
