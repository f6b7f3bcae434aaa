"""Join, split by size, cut-in and re-forming in real SUMO, against the equilibrium gaps.

tests/data/formation (written by hand, on the shared highway net): a human driver at a
steady 20 m/s on lane 0; three CAVs (hybrid-5.2, d = 15 m, platoon.n = 4) behind it; c4
departs 8 s later 190 m behind and catches up, c5 after it; the two cannot merge into the
platoon ahead (3 + 2 > 4); at t = 30 s a probe forces the human on lane 1 into the gap
between c1 and c2, and the platoons behind the cut-in re-form.

Independent answers: the CTG equilibrium front-to-front distance L_ahead + d + v (h + g)
= 4.5 + 15 + 20 (1.4 + 0.1) = 49.5 m, the CS one L + d + v g = 5 + 15 + 20 (0.1) = 22 m,
SUMO's own collision detection, and the bounds of core/transition.py (|jerk| <= 5 m/s^3)
and of the vTypes (accel 2.6, decel 4.5 m/s^2).
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from conftest import run_python

CFG = Path(__file__).resolve().parent / "data" / "formation" / "formation.sumocfg"
CTG_GAP_M = 4.5 + 15 + 20 * (1.4 + 0.1)
CS_GAP_M = 5 + 15 + 20 * 0.1
PROBE = """
from pathlib import Path
from sumo_platoon.scenario import load_scenario
from sumo_platoon.sumo.engine import Engine, RunOptions, StepObserver

class CutIn(StepObserver):
    def stepped(self, engine, state, step):
        if abs(state.start_time_s + step * 0.1 - 30.0) < 1e-6:
            engine.adapter.force_lane_change("cutter", 0, 1.0)

sc = load_scenario({cfg!r})
result = Engine(sc, Path({out!r}), RunOptions(compute_moe=False), observers=[CutIn()]).run()
print(result.manifest["status"])
"""


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    out = tmp_path_factory.mktemp("formation") / "run"
    proc = run_python(PROBE.format(cfg=str(CFG), out=str(out)), timeout_s=300)
    assert proc.returncode == 0 and proc.stdout.strip().endswith("ok"), proc.stderr
    fcd = pd.read_parquet(out / "fcd.parquet")
    fcd["road_m"] = fcd["vehicle_pos"] + np.where(fcd["vehicle_lane"].str.startswith("hw_b"),
                                                  1500.0, 0.0)
    return out, fcd, pd.read_csv(out / "platoons.csv")


def _events(events, vehicle):
    rows = events[(events["vehicle"] == vehicle) & (events["event"] != "reindex")]
    return [(r.event, r.member) for r in rows.itertuples()]


def test_join_split_by_size_and_cut_in_are_logged_as_they_happen(run):
    _, fcd, events = run
    assert _events(events, "c1") == [("form", 1)]
    # c4 departs 190 m behind and heads a platoon of its own; it joins the platoon ahead
    # as its 4th member (3 + 1 <= platoon.n = 4) only once within d + 2 s x v + 10 m of
    # c3's rear (v the faster of the two: 15 + 2 x 30 + 10 = 85 m while it catches up at
    # its 30 m/s); c5, 80 m behind c4, waits the same way
    assert _events(events, "c4")[0] == ("form", 1)
    assert _events(events, "c5")[0] == ("form", 1)
    exo = events[(events["vehicle"] == "c4") & (events["event"] == "exogenous")]["time_s"]
    assert 9 < exo.iloc[0] < 16  # 190 m behind at 20 m/s, cruising at 30 m/s into range
    joined = events[(events["vehicle"] == "c4") & (events["event"] == "join")].iloc[0]
    assert joined["member"] == 4 and joined["time_s"] < 30.0
    at = fcd[fcd["timestep_time"].round(1) == round(joined["time_s"], 1)].set_index("vehicle_id")
    bumper = at.loc["c3", "road_m"] - 5.0 - at.loc["c4", "road_m"]
    join_gap = 15.0 + 2.0 * at.loc[["c3", "c4"], "vehicle_speed"].max() + 10.0
    assert join_gap - 4.0 < bumper <= join_gap + 0.1  # it joined as it came within it
    before = events[events["time_s"] < 30]
    assert before.loc[before["vehicle"] == "c5", "member"].max() == 1
    cut = events[events["event"] == "cut-in"]
    assert list(cut["vehicle"]) == ["c2"] and 30.0 <= cut["time_s"].iloc[0] <= 31.0
    new = cut["platoon"].iloc[0]
    # the cut-in splits c1 off; c2 heads, c3 follows, and c4 and c5 (4 in all) end behind
    soon = events[(events["time_s"] >= cut["time_s"].iloc[0]) & (events["time_s"] < 40.0)
                  & (events["event"] != "dissolve")]
    last = soon.groupby("vehicle").tail(1).set_index("vehicle")
    assert [(v, last.loc[v, "platoon"], last.loc[v, "member"]) for v in ("c3", "c4", "c5")] == [
        ("c3", new, 2), ("c4", new, 3), ("c5", new, 4)]
    assert (events["event"] == "dissolve").sum() >= 1


def test_every_platoon_settles_at_its_equilibrium_gap(run):
    _, fcd, _ = run
    last = fcd[fcd["timestep_time"] == fcd["timestep_time"].max()].set_index("vehicle_id")
    pos = last["road_m"]
    assert pos["slow"] - pos["c1"] == pytest.approx(CTG_GAP_M, abs=0.05)
    assert pos["cutter"] - pos["c2"] == pytest.approx(CTG_GAP_M, abs=0.05)
    assert pos["c2"] - pos["c3"] == pytest.approx(CS_GAP_M, abs=0.05)
    # c4 and c5 joined from far behind: their hidden gaps are spent and the CS law's own
    # slow mode (lambda = 0.1 1/s) finishes the approach, from above, never below 22 m
    by_time = fcd.pivot(index="timestep_time", columns="vehicle_id", values="road_m")
    for ahead, behind in (("c3", "c4"), ("c4", "c5")):
        gap = (by_time[ahead] - by_time[behind]).dropna()
        assert 0 < gap.iloc[-1] - CS_GAP_M < 5.0
        assert gap.iloc[-1] - CS_GAP_M < 0.6 * (gap.loc[110.0] - CS_GAP_M)
        assert gap.loc[35.0:].min() > CS_GAP_M - 0.1
    # c4 joined 60 m back: it closes the rest at the hidden gap's rate (gap_rate_mps =
    # 2 m/s) at most, never faster
    catch_up = by_time["c3"] - by_time["c4"]
    closing_mps = -np.diff(catch_up.loc[35.0:].to_numpy()) / 0.1
    assert 0.3 < closing_mps.max() <= 2.0 + 0.05
    # the cut-in left c1 with the human in a 27.5 m gap: not a platoon gap, c1 holds 49.5 m
    assert pos["c1"] - pos["cutter"] > 20.0


def test_transitions_stay_within_their_bounds_and_nobody_collides(run):
    out, fcd, _ = run
    manifest = json.loads((out / "manifest.json").read_text())
    assert manifest["n_collisions"] == 0
    overrules = pd.read_csv(out / "overrules.csv")
    emergencies = overrules[overrules["emergency"] == 1]
    for vid in ("c1", "c2", "c3", "c4", "c5"):
        track = fcd[fcd["vehicle_id"] == vid].sort_values("timestep_time")
        a = track["vehicle_acceleration"]
        # the engine commands within the vType's decel; SUMO's safe speed may brake harder
        # (speed mode 25), up to its emergencyDecel (9 m/s^2), and every such step is an
        # emergency row of overrules.csv
        hard = track.loc[a < -4.5 - 1e-9, "timestep_time"].round(1)
        mine = emergencies.loc[emergencies["vehicle"] == vid, "time_s"].round(1)
        assert set(hard) == set(mine), vid
        assert a.max() <= 2.6 + 1e-9 and a.min() >= -9.0, vid
        # the jerk bound is the transitions' on the commands: after a step SUMO overruled,
        # the lag model carries on from the realised acceleration and the first second of
        # that recovery is SUMO's doing, not a transition's
        times = track["timestep_time"].to_numpy()
        overruled = overrules.loc[overrules["vehicle"] == vid, "time_s"].to_numpy()
        recovering = np.array([np.any((t - overruled >= -1e-6) & (t - overruled < 1.05))
                               for t in times])
        jerk = np.abs(np.diff(a.to_numpy()) / 0.1)
        assert jerk[~recovering[1:]].max() <= 5.0 + 1e-6, vid
        if vid == "c2":  # the cutter: SUMO braked c2 past 4.5 m/s^2 and said so
            assert 0 < len(mine) < 20 and recovering.sum() > len(mine)
    # the human forced into the platoon 13.7 m ahead of c2 then brakes at 5.3 m/s^2 (SUMO's
    # own reaction to its 13 m gap to c1): c2 brakes as hard as needed, the gap stays > 2 m
    after = fcd[fcd["timestep_time"] >= 30.5].pivot(index="timestep_time", columns="vehicle_id",
                                                    values="road_m")
    bumper = after["cutter"] - 4.5 - after["c2"]
    assert 2.0 < bumper.min() < 13.0 and bumper.iloc[-1] == pytest.approx(CTG_GAP_M - 4.5,
                                                                          abs=0.05)
