"""Platoons on real demand, in real SUMO: CAVs from flows that depart and arrive at any
time on a shared three-lane road (scenarios/flow_corridor), formed from SUMO's leaders."""

from __future__ import annotations

import json
from pathlib import Path

import pandas as pd
import pytest
from conftest import built_network, run_engine

ROOT = Path(__file__).resolve().parents[1]
CFG = ROOT / "scenarios" / "flow_corridor" / "flow.sumocfg"


@pytest.fixture(scope="module")
def flow_run(flow_corridor_150):
    """The corridor run for 150 s (conftest: shared with test_measures_streaming.py)."""
    return flow_corridor_150, flow_corridor_150.run_dir


def test_a_flow_of_cavs_runs_to_the_end_and_every_arrival_is_a_leave(flow_run):
    proc, out = flow_run
    assert proc.returncode == 0, proc.stderr
    manifest = json.loads((out / "manifest.json").read_text())
    assert manifest["status"] == "ok" and manifest["steps"] == 1500
    events = pd.read_csv(out / "platoons.csv")
    assert list(events.columns) == ["time_s", "vehicle", "platoon", "role", "member", "event",
                                    "detail"]
    cavs = {r["id"] for r in manifest["vehicles"] if r["kind"] == "cav"}
    # a flow of 900 + 120 CAVs/h over 150 s: about 42 CAVs, from both flows
    assert 30 < len(cavs) < 60
    assert any(v.startswith("trucks.") for v in cavs) and any(v.startswith("cavs.") for v in cavs)
    assert not any(v.startswith("humans.") for v in cavs)
    # the 3 km road takes about 100 s: the CAVs that departed before t = 25 s have arrived
    leaves = set(events.loc[events["event"] == "leave", "vehicle"])
    early = set(events.loc[(events["time_s"] < 25) & events["event"].isin(["form", "join"]),
                           "vehicle"])
    assert early and early <= leaves
    # platoons form on the road, never past the head's size (cav: platoon.n = 6; trucks: the default 10)
    joins = events[events["event"] == "join"]
    assert len(joins) >= 5
    assert events["member"].max() <= 10 and (events["member"] >= 2).any()


def test_each_formed_platoon_is_checked_and_a_violation_is_an_event(flow_run):
    _, out = flow_run
    events = pd.read_csv(out / "platoons.csv")
    unstable = events[events["event"] == "unstable"]
    # the trucks' parameters (hybrid-5.2 with a 0.8 s lag) fail Prop. 4 (Eq. 18) by the same
    # margin whatever the size (`sumo-platoon stability --preset hybrid-5.2 --set
    # vehicle.actuation_lag_s=0.8`: -0.4878 at 0.6343 rad/s), and Prop. 5 with it; the cars'
    # (hybrid-5.2 as published) hold. So every unstable platoon has a truck in it, and the
    # platoons of cars alone have no unstable row.
    assert len(unstable) >= 4
    members = events[events["event"].isin(["form", "join"])].groupby("platoon")["vehicle"]
    with_truck = {p for p, v in members if v.str.startswith("trucks.").any()}
    cars_only = set(members.groups) - with_truck
    assert cars_only and set(unstable["platoon"]) <= with_truck
    assert unstable["detail"].str.contains("Eq. 18 \\(Prop. 4", regex=True).any()
    assert unstable["detail"].str.contains("margin -0.488 at w = 0.634 rad/s").all()
    assert (unstable["member"] >= 2).all()
    checked = unstable.groupby(["platoon", "member"]).size()
    assert (checked == 2).all()  # once per platoon and size: Eq. 18 and Eq. 14 + 18
    # the warnings name each distinct finding once, with the number of platoons it
    # concerns and the sizes checked (those formed: no default the user never set)
    warnings = json.loads((out / "manifest.json").read_text())["warnings"]
    found = [w for w in warnings if "formed so" in w]
    assert len(found) == len(set(unstable["detail"])) < len(unstable)
    for detail, rows in unstable.groupby("detail"):
        line = next(w for w in found if w.startswith(detail + ": "))
        k = rows["platoon"].nunique()
        assert f": {k} platoon{'s' if k > 1 else ''} formed so (n = " in line, line
        sizes = sorted(rows["member"].unique())
        assert f"n = {sizes[0]}" in line and (len(sizes) == 1 or str(sizes[-1]) in line)
        first = rows.sort_values("time_s").iloc[0]
        assert f"the first, platoon {first['platoon']}, at t = {first['time_s']:g} s" in line


def test_the_run_reports_its_platoon_episodes_and_corridor_measures(flow_run):
    _, out = flow_run
    manifest = json.loads((out / "manifest.json").read_text())
    corridor = manifest["platoon_measures"]
    episodes = pd.read_csv(out / "platoon_episodes.csv")
    assert corridor["episodes"] == len(episodes) >= 3
    assert 0.5 < corridor["platooned_share"] <= 1.0  # one lane of CAVs at 1,020 per hour
    assert 1.0 < corridor["mean_platoon_size"] <= 10.0
    assert sum(corridor["size_distribution"].values()) == pytest.approx(1.0)
    assert (episodes["max_size"] <= 10).all() and (episodes["mean_size"] <= episodes["max_size"]).all()
    assert corridor["events"]["join"] == int((pd.read_csv(out / "platoons.csv")["event"]
                                              == "join").sum())


def test_cavs_a_calibrator_inserts_are_taken_over_until_the_configuration_s_end(tmp_path):
    """SUMO does not count a calibrator's vehicles as expected: a run that stopped when
    SUMO's demand looked exhausted ended at t = 0.1 s (measured before the fix)."""
    cfg = ROOT / "tests" / "data" / "calibrator" / "calib.sumocfg"
    proc = run_engine(cfg, tmp_path / "run", timeout_s=300, check=False)
    assert proc.returncode == 0, proc.stderr
    manifest = json.loads((tmp_path / "run" / "manifest.json").read_text())
    assert manifest["steps"] == 1500 and manifest["n_collisions"] == 0
    # 1,200 veh/h for 100 s: about 33 CAVs, every one a calibrator's (cal.0.N)
    cavs = [r["id"] for r in manifest["vehicles"] if r["kind"] == "cav"]
    assert 25 <= len(cavs) <= 40 and all(v.startswith("cal.0.") for v in cavs)
    events = pd.read_csv(tmp_path / "run" / "platoons.csv")
    assert set(events.loc[events["event"] == "form", "vehicle"]) == set(cavs)


def test_control_lanes_keep_the_engine_to_its_lanes(tmp_path):
    """control_lanes = lane 0: a CAV is the engine's only there. CAVs of the lane-1 flow are
    SUMO's until their own lane changes bring them to lane 0, then they are taken over; a
    lane-1 CAV that moved in ahead of a platoon head became its head; SUMO's safe speed
    (speed mode 25) and the engine's collision braking keep everyone apart, and where
    SUMO lowered a command the run's authority says how often."""
    cfg = ROOT / "tests" / "data" / "lanes" / "lanes.sumocfg"
    out = tmp_path / "run"
    proc = run_engine(cfg, out, overrides=['control_lanes=["hw_a_0", "hw_b_0"]'], timeout_s=300,
                      check=False)
    assert proc.returncode == 0, proc.stderr
    manifest = json.loads((out / "manifest.json").read_text())
    assert manifest["n_collisions"] == 0
    fcd = pd.read_parquet(out / "fcd.parquet")
    log = pd.read_csv(out / "engine_log.csv")
    # the state a command is computed from is the FCD row of the same time label
    lanes = log.merge(fcd[["timestep_time", "vehicle_id", "vehicle_lane"]],
                      left_on=["time_s", "vehicle"], right_on=["timestep_time", "vehicle_id"])
    assert len(lanes) > 0.5 * len(log)
    on_edges = lanes[~lanes["vehicle_lane"].str.startswith(":")]
    assert on_edges["vehicle_lane"].isin(["hw_a_0", "hw_b_0"]).all()
    # lane-1 CAVs that never reach lane 0 are never commanded; those that do, are
    mid_lanes = fcd[fcd["vehicle_id"].str.startswith("mid.")].groupby("vehicle_id")["vehicle_lane"]
    reached = {v for v, s in mid_lanes if s.str.endswith("_0").any()}
    commanded = {v for v in log["vehicle"] if v.startswith("mid.")}
    assert commanded and commanded <= reached
    authority = manifest["authority"]
    assert authority["commanded_vehicle_steps"] > 0.9 * len(log)
    assert authority["run"] == pytest.approx(
        1 - authority["overruled_vehicle_steps"] / authority["commanded_vehicle_steps"])
    assert 0.9 < authority["run"] <= 1.0


def test_a_head_back_on_the_controlled_edges_leads_its_platoon_again(tmp_path):
    """control_lanes = e_a, e_c with 50 m of e_gap between: the head is SUMO's on e_gap
    while its follower, still on e_a, has it ahead; back on e_c it is the engine's again,
    forms a platoon, and the follower joins it there. Before, its return crashed the run
    (a handover of a slot without a vehicle, libsumo's "invalid null reference")."""
    folder = built_network(tmp_path, "gap_edge")
    out = tmp_path / "run"
    run_engine(folder / "gap_edge.sumocfg", out, overrides=['control_lanes=["e_a", "e_c"]'])
    manifest = json.loads((out / "manifest.json").read_text())
    assert manifest["n_collisions"] == 0
    events = pd.read_csv(out / "platoons.csv")
    head = events[events["vehicle"] == "c1"]
    assert head["event"].tolist() == ["form", "leave", "form", "leave"]
    # SUMO's for the 50 m of e_gap at 30 m/s: 1.7 s
    left, back = head["time_s"].iloc[1], head["time_s"].iloc[2]
    assert back - left == pytest.approx(50.0 / 30.0, abs=0.15)
    again = head["platoon"].iloc[2]
    joined = events[(events["vehicle"] == "c2") & (events["event"] == "join")
                    & (events["platoon"] == again)]
    assert len(joined) >= 1 and back <= joined["time_s"].min() < back + 5.0
    driven = {r["id"]: r["commanded_steps"] for r in manifest["vehicles"]}
    # c1 on e_a and e_c (2 km of its 2.05 at 30 m/s), less its 1.7 s on e_gap
    assert driven["c1"] > 600


def test_the_stage_clock_times_each_stage_of_the_loop_and_no_more_than_the_run(flow_run):
    _, out = flow_run
    manifest = json.loads((out / "manifest.json").read_text())
    timing = manifest["timing_s"]
    assert list(timing) == ["sense", "form", "decide", "actuate", "sumo_step", "after_step"]
    # every stage ran on each of the 1,500 steps (SUMO's step alone is well over 1 ms here)
    assert all(seconds > 0 for seconds in timing.values()), timing
    assert timing["sumo_step"] > 1500 * 1e-4
    # the stages are parts of the loop: together less than the run's wall time, and most of it
    assert 0.5 * manifest["wall_time_s"] < sum(timing.values()) < manifest["wall_time_s"]
