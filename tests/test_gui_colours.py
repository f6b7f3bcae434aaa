"""CAVs coloured by platoon and role, read back from real SUMO (libsumo, headless).

tests/data/formation (c1-c3 behind a slow human, c4 and c5 a second platoon: platoon.n =
4 keeps them apart; a human cuts in at 30 s) copied with the CAV vType given its own
colour 10,20,30 and ``control_lanes = ["hw_a"]``: on hw_b (from 1500 m, about 70 s) each
CAV is released to SUMO and must show 10,20,30 again. What SUMO reports (getColor, after
every step) is compared with the legend of docs/engine.md written out by hand, not with
the module's own function.
"""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest
from conftest import run_python

from sumo_platoon.sumo.gui_colours import PALETTE, colour_of

DATA = Path(__file__).resolve().parent / "data" / "formation"
USER_COLOUR = [10, 20, 30, 255]
PROBE = """
import json
from pathlib import Path
from sumo_platoon.scenario import load_scenario
from sumo_platoon.sumo.engine import Engine, RunOptions, StepObserver
from sumo_platoon.sumo.gui_colours import PlatoonColours

class Record(StepObserver):
    rows = []
    def stepped(self, engine, state, step):
        if step % 5:
            return
        fleet, ad = state.fleet, engine.adapter
        t = state.start_time_s + step * 0.1
        inside = {{fleet.ids[s] for s in fleet.params}}
        for vid in ad.vehicle_ids():
            slot = fleet.slot_of.get(vid)
            p, m, _ = fleet.place_of(slot) if vid in inside else (-1, 0, "")
            ctrl = bool(fleet.is_controlled[slot]) if vid in inside else False
            moving = slot in set(fleet.transitions.active_slots.tolist()) if vid in inside else False
            self.rows.append([t, vid, vid in inside, p, m, ctrl, moving, list(ad.get_color(vid))])
        if abs(t - 30.0) < 1e-6:
            ad.force_lane_change("cutter", 0, 1.0)

sc = load_scenario({cfg!r}, ['control_lanes=["hw_a"]'])
rec = Record()
result = Engine(sc, Path({out!r}), RunOptions(compute_moe=False),
                observers=[PlatoonColours(), rec]).run()
Path({rows!r}).write_text(json.dumps(rec.rows))
print(result.manifest["status"])
"""


@pytest.fixture(scope="module")
def rows(tmp_path_factory):
    d = tmp_path_factory.mktemp("colours")
    shutil.copytree(DATA, d / "formation")
    (d / "formation" / "formation.sumocfg").write_text(
        (DATA / "formation.sumocfg").read_text().replace("../../../networks",
                                                         str(DATA.parents[2] / "networks")))
    rou = d / "formation" / "formation.rou.xml"
    rou.write_text(rou.read_text().replace('<vType id="cav" ', '<vType id="cav" color="10,20,30" '))
    out = d / "rows.json"
    proc = run_python(PROBE.format(cfg=str(d / "formation" / "formation.sumocfg"),
                                   out=str(d / "run"), rows=str(out)), timeout_s=300)
    assert proc.returncode == 0 and proc.stdout.strip().endswith("ok"), proc.stderr
    return json.loads(out.read_text())


def test_the_legend_by_hand():
    assert colour_of(0, "head") == (31, 119, 180, 255)
    assert colour_of(1, "head") == (255, 127, 14, 255)
    assert colour_of(8, "head") == colour_of(0, "head")  # the palette wraps at 8
    assert colour_of(0, "follower") == (143, 187, 218, 255)  # half-way to white
    assert colour_of(0, "transition") == (16, 60, 90, 255)  # half-way to black
    assert colour_of(3, "degraded") == (255, 0, 255, 255)
    assert colour_of(3, "sumo") == colour_of(-1, "head") == (128, 128, 128, 255)
    assert len(set(PALETTE)) == len(PALETTE) and (128, 128, 128) not in PALETTE
    with pytest.raises(ValueError, match="role 'boss'"):
        colour_of(0, "boss")


def test_two_platoons_differ_and_the_head_differs_from_its_followers(rows):
    steady = [r for r in rows if r[2] and r[5] and not r[6]]  # controlled, no transition
    heads = {(r[3], tuple(r[7])) for r in steady if r[4] == 1}
    followers = {(r[3], tuple(r[7])) for r in steady if r[4] > 1}
    platoons = {p for p, _ in heads}
    assert len(platoons) >= 2, heads
    # each platoon has one head colour: its palette entry, and one follower colour
    for p in platoons:
        assert {c for q, c in heads if q == p} == {(*PALETTE[p % 8], 255)}
        fc = {c for q, c in followers if q == p}
        assert len(fc) <= 1 and (*PALETTE[p % 8], 255) not in fc
    head_colours = {c for _, c in heads}
    assert len(head_colours) == len(platoons)  # ids 0..7 here: no two share a hue
    assert any(followers), "no follower seen"


def test_transition_and_sumo_driven_cavs_have_their_own_colours(rows):
    moving = [r for r in rows if r[2] and r[5] and r[6]]
    assert moving, "no CAV seen in a transition"
    for r in moving:
        base = PALETTE[r[3] % 8]
        assert r[7] == [round(c / 2) for c in base] + [255], r
    # this scenario has no CAV that SUMO drives while in the fleet: that role by hand below
    assert not [r for r in rows if r[2] and not r[5]]


def test_the_role_a_slot_shows_overrides_in_order():
    """Not controlled (SUMO drives) before degraded before in transition before the place."""
    from types import SimpleNamespace

    import numpy as np

    from sumo_platoon.sumo.gui_colours import role_of_slot

    places = {0: (4, 1, "leader"), 1: (4, 2, "follower"), 2: (4, 3, "follower"),
              3: (4, 4, "follower"), 4: (-1, 0, "none")}
    fleet = SimpleNamespace(place_of=places.__getitem__,
                            is_controlled=np.array([True, True, True, False, False]),
                            comm=SimpleNamespace(effective=np.array([False, True, True, True,
                                                                     False])))
    got = [role_of_slot(fleet, s, in_transition={2, 3}) for s in range(5)]
    assert got == [(4, "head"), (4, "degraded"), (4, "degraded"), (4, "sumo"), (-1, "sumo")]
    fleet.comm = None
    assert [role_of_slot(fleet, s, {2})[1] for s in range(4)] == [
        "head", "follower", "transition", "sumo"]


def test_released_cavs_get_their_own_colour_back_and_humans_are_never_painted(rows):
    released = [r for r in rows if r[1].startswith("c") and r[1] != "cutter" and not r[2]]
    assert {r[1] for r in released} >= {"c1", "c2", "c3"}, "no CAV was released on hw_b"
    for r in released:
        assert r[7] == USER_COLOUR, r
    painted = [r for r in rows if r[2]]
    assert all(r[7] != USER_COLOUR for r in painted)
    humans = {tuple(r[7]) for r in rows if r[1] in ("slow", "cutter")}
    assert humans == {(255, 255, 0, 255)}  # SUMO's default: no vType colour given
