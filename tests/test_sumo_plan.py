"""sumo/plan.py without running SUMO: the plans of the corridor scenarios and of the user
.sumocfg example, compiled into a temporary run folder, against the scenario files, SUMO's
documented mode bits and hand values."""

from __future__ import annotations

import dataclasses
import math
import shutil
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

from sumo_platoon.core.profiles import profile_from_dict
from sumo_platoon.core.topology import build_topology
from sumo_platoon.core.transition import TransitionParams
from sumo_platoon.presets import preset
from sumo_platoon.run_files import RunFiles
from sumo_platoon.scenario import load_scenario
from sumo_platoon.sumo.plan import Plan, compile_corridor, compile_sumocfg, platoon_findings

ROOT = Path(__file__).resolve().parents[1]
SCENARIOS = ROOT / "scenarios"
SUMOCFG = SCENARIOS / "user_sumocfg_example" / "example.sumocfg"


def _compile(tmp_path, sc, name="run"):
    files = RunFiles(tmp_path / name)
    files.prepare()
    compile_fn = compile_sumocfg if sc.sumocfg is not None else compile_corridor
    plan, _, _ = compile_fn(sc, files)
    return plan, files


def _vtypes(files):
    return [v.get("id") for v in ET.parse(files.staged("routes.rou.xml")).getroot().iter("vType")]


def _lane_change_bits(mode):
    # SUMO's lane change mode: 2 bits each for strategic, cooperative, speed gain, keep right
    # (bits 0-7), then 2 bits for how others' gaps are respected (bits 8-9)
    return [(mode >> s) & 0b11 for s in (0, 2, 4, 6, 8)]


def test_corridor_plan_of_two_chained_platoons_behind_a_profile(tmp_path):
    sc = load_scenario(SCENARIOS / "two-platoon-hybrid.toml")
    plan, files = _compile(tmp_path, sc)
    assert plan.n_steps == round(sc.duration_s / sc.step_s) == 1200  # 120 s at 0.1 s
    # the profile leader's speeds at k * dt for k = 0 .. n_steps, from the profile itself
    profile = profile_from_dict(dict(sc.leader.profile), None)
    speeds = profile.speed_mps(np.arange(1201) * 0.1)
    assert list(plan.actor_speeds_mps) == ["p0.v0"]  # chained: one exogenous vehicle
    np.testing.assert_array_equal(plan.actor_speeds_mps["p0.v0"], speeds)
    assert plan.actor_accels_mps2 == {}  # the leader's acceleration is sensed
    # vTypes: each platoon's CAV type; the profile leader's only for the first (chained)
    assert sorted(_vtypes(files)) == ["cav_p0", "cav_p1", "profile_p0"]
    assert plan.communicating_types == frozenset()
    records = {r["id"]: r for r in plan.declared_records}
    assert records["p0.v0"]["role"] == "leader-profile" and records["p0.v1"]["role"] == "member"
    assert "p1.v0" not in records and records["p1.v1"]["role"] == "member"  # behind p0.v5
    assert records["p0.v0"]["start_speed_mps"] == float(speeds[0]) == 30.0
    assert plan.expected_at_start == tuple(r["id"] for r in plan.declared_records)
    # hybrid, 5 members, g = 0.1 s: the deepest look-up is a CS leader 5 gaps ahead
    assert plan.max_delay_s == pytest.approx(5 * 0.1)
    # SUMO's leaders asked once a second (10 steps); no lane changes; every speed check off
    # (bits 0-4 of the speed mode: safe speed, accel, decel, right of way, red light)
    assert plan.formation_every_steps == 10
    assert plan.lane_change_mode == 0 and plan.speed_mode & 0b11111 == 0
    assert plan.control_speed_factor_scale == 1.0 and plan.control_tau_s is None
    assert not plan.saturate and not plan.check_stability and not plan.stop_when_empty
    assert plan.warnings == ()
    # at 40 m/s (the range's floor speed) the widest equilibrium gap is below 75 m: 150 m
    topo = build_topology([p.params for p in sc.platoons], chained=True)
    assert np.nanmax(topo.equilibrium_gaps_m(40.0)) < 75.0 and plan.range_m == 150.0


def test_corridor_plan_with_the_profile_acceleration_and_unchained_platoons(tmp_path):
    sc = load_scenario(SCENARIOS / "two-platoon-hybrid.toml",
                       {"chained": False, "leader.acceleration": "profile",
                        "formation_interval_s": 0.3})
    plan, files = _compile(tmp_path, sc)
    profile = profile_from_dict(dict(sc.leader.profile), None)
    accels = profile.accel_mps2(np.arange(1201) * 0.1)
    assert sorted(plan.actor_accels_mps2) == ["p0.v0", "p1.v0"]  # each platoon its own leader
    for vid in ("p0.v0", "p1.v0"):
        np.testing.assert_array_equal(plan.actor_accels_mps2[vid], accels)
    assert sorted(_vtypes(files)) == ["cav_p0", "cav_p1", "profile_p0", "profile_p1"]
    assert plan.formation_every_steps == 3  # 0.3 s at 0.1 s


def test_corridor_plan_behind_a_sumo_car_above_the_lane_limit(tmp_path):
    sc = load_scenario(SCENARIOS / "sumo-leader.toml", {"leader.initial_speed_mps": 50.0})
    plan, files = _compile(tmp_path, sc)
    assert plan.actor_speeds_mps == {} and plan.communicating_types == frozenset({"leader_p0"})
    assert sorted(_vtypes(files)) == ["cav_p0", "leader_p0"]
    records = {r["id"]: r for r in plan.declared_records}
    assert records["p0.v0"]["role"] == "leader-sumo" and records["p0.v0"]["start_speed_mps"] == 50.0
    assert any("above the CAV lane's speed limit" in w for w in plan.warnings)
    # at 50 m/s the widest gap is more than 75 m: the range is twice it
    topo = build_topology([p.params for p in sc.platoons], chained=sc.chained)
    widest = float(np.nanmax(topo.equilibrium_gaps_m(50.0)))
    assert widest > 75.0 and plan.range_m == pytest.approx(2.0 * widest)


def test_corridor_plan_at_the_lane_limit_has_no_speed_factor_warning(tmp_path):
    sc = load_scenario(SCENARIOS / "sumo-leader.toml")  # 25 m/s, below the limit
    plan, _ = _compile(tmp_path, sc)
    assert not any("speed limit" in w for w in plan.warnings)
    assert {r["id"]: r for r in plan.declared_records}["p0.v0"]["start_speed_mps"] == 25.0


def _sumocfg_end_steps():
    time = ET.parse(SUMOCFG).getroot().find("time")
    begin, end, step = (float(time.find(k).get("value")) for k in ("begin", "end", "step-length"))
    return round((end - begin) / step)


def test_sumocfg_plan_defaults(tmp_path):
    sc = load_scenario(SUMOCFG)
    plan, _ = _compile(tmp_path, sc)
    assert plan.n_steps == _sumocfg_end_steps() == 400
    assert plan.formation_every_steps == 1  # SUMO's leaders every step
    # strategic changes only (1), respecting others' speed and brake gaps (2 in bits 8-9)
    assert _lane_change_bits(plan.lane_change_mode) == [1, 0, 0, 0, 2]
    # speed mode 25: SUMO's safe speed (bit 0), right of way (3) and red lights (4) kept,
    # its acceleration bounds (1, 2) left to the engine; SUMO's safe speed assumes 0.05 s
    assert plan.speed_mode == 25 and [(25 >> b) & 1 for b in range(5)] == [1, 0, 0, 1, 1]
    assert plan.control_tau_s == 0.05
    assert plan.control_speed_factor_scale == 1.0  # no catch-up unless the scenario asks
    assert plan.saturate and plan.check_stability and not plan.stop_when_empty
    assert plan.brake_for_lights is False and plan.notes == ()  # no light, nothing yields
    assert plan.cav_types == dict(sc.cav_types) and plan.cav_vehicles == dict(sc.cav_vehicles)
    assert plan.range_m == sc.formation_range_m == 150.0


def test_sumocfg_plan_with_right_of_way_kept(tmp_path):
    sc = dataclasses.replace(load_scenario(SUMOCFG), speed_mode=25, lane_change_mode=0,
                             formation_interval_s=0.04)
    plan, _ = _compile(tmp_path, sc)
    assert plan.speed_mode == 25 and plan.lane_change_mode == 0
    # with SUMO's safe speed on (bit 0) its Krauss rule caps the CAVs with a reaction time of
    # 0.05 s: behind a leader at 30 m/s, 7.5 m ahead, decel 4.5 m/s^2, it allows 30.9 m/s
    tau, b = plan.control_tau_s, 4.5
    assert tau == 0.05
    assert -tau * b + math.sqrt((tau * b) ** 2 + 30.0 ** 2 + 2 * b * 7.5) == pytest.approx(30.88, abs=0.01)
    assert plan.control_speed_factor_scale == TransitionParams().catch_up_speed_factor == 1.0
    assert plan.formation_every_steps == 1  # 0.04 s is less than a step: every step
    asked = dataclasses.replace(sc, catch_up_speed_factor=1.1)
    plan, _ = _compile(tmp_path, asked, "asked")
    assert plan.control_speed_factor_scale == plan.transition.catch_up_speed_factor == 1.1
    off = dataclasses.replace(sc, speed_mode=32)
    plan, _ = _compile(tmp_path, off, "off")
    assert plan.control_tau_s is None and len(plan.notes) == 1
    assert plan.notes[0].startswith("speed_mode 32 for the CAVs (the scenario's)")


def test_plan_queries(tmp_path):
    p1, p2, p3, p4 = (preset(n) for n in ("hybrid-5.2", "cs-5.2", "ctg-r2-5.2", "ctg-r3-5.2"))
    plan = Plan(command=[], n_steps=1, cav_types={"t": p1},
                cav_vehicles={"a1": p2, "g.x": p3, "f": p2, "f.3": p4})
    assert plan.cav_params("a1", "t") is p2  # a vehicle's own params win
    assert plan.cav_params("f.3", "t") is p4  # the vehicle itself before its flow
    assert plan.cav_params("f.7", "t") is p2  # a flow's vehicle: the flow id before the last dot
    assert plan.cav_params("g.x.7", "t") is p3
    assert plan.cav_params("h.1", "t") is p1 and plan.cav_params("h.1", "u") is None
    assert Plan(command=[], n_steps=1, cav_types={"t": p1}).cav_params("a1", "t") is p1
    # the deepest look-up: a CS leader size gaps ahead, over every class (5 x 0.1 s; 7 x 0.1 s)
    assert plan.max_delay_s == pytest.approx(0.5)
    wide = dataclasses.replace(plan, cav_types={"t": p1.with_(size=7)})
    assert wide.max_delay_s == pytest.approx(0.7)
    assert Plan(command=[], n_steps=1, cav_types={}).max_delay_s == 0.0
    assert (plan.max_accel(2.6), plan.max_decel(4.5), plan.max_speed(33.3)) == (2.6, 4.5, 33.3)
    loose = dataclasses.replace(plan, saturate=False)
    assert (loose.max_accel(2.6), loose.max_decel(4.5), loose.max_speed(33.3)) == (np.inf,) * 3
    d = plan.describe()
    assert d["cav_types"] == ["t"] and d["cav_vehicles"] == ["a1", "f", "f.3", "g.x"]
    assert d["range_m"] == 150.0 and d["every_steps"] == 1 and d["speed_mode"] == 32  # Plan's
    assert d["transition"] == TransitionParams().__dict__ and d["saturate"] is True
    assert d["notes"] == [] and d["brake_for_lights"] is False


def test_platoon_findings_name_the_violated_conditions():
    from sumo_platoon.precheck import DEFAULT_GRID, _stability_findings

    unstable = preset("unstable-5.1")  # hybrid, lambda = 0.3: Eq. 18 fails (section 5.1)
    found = platoon_findings((unstable,), 5)
    expected = [f"members with phi = 0.5 s: {f.equation} ({f.label}) violated, margin {f.margin:.3g} "
                f"at w = {f.worst_frequency_rad_s:.3g} rad/s"
                for f in _stability_findings(0, unstable.with_(size=5), DEFAULT_GRID)]
    assert list(found) == expected and len(found) == 2 and "Eq. 18" in found[0]
    assert platoon_findings((preset("hybrid-5.2"),), 5) == ()
    # a CTG platoon is judged with at least r members, any other with its own size
    r3 = preset("ctg-r3-5.2")
    assert platoon_findings((r3,), 2) == tuple(platoon_findings((r3,), 3))
    one = platoon_findings((unstable,), 1)
    assert list(one) == [f"members with phi = 0.5 s: {f.equation} ({f.label}) violated, margin "
                         f"{f.margin:.3g}" + ("" if f.worst_frequency_rad_s is None else
                                              f" at w = {f.worst_frequency_rad_s:.3g} rad/s")
                         for f in _stability_findings(0, unstable.with_(size=1), DEFAULT_GRID)]


def _vehicle_types(files):
    root = ET.parse(files.staged("routes.rou.xml")).getroot()
    return {v.get("id"): v.get("type") for v in root.iter("vehicle")}


def test_the_leaders_depart_in_their_own_vtype_at_the_profile_s_first_speed(tmp_path):
    # scenario 1 from t = 0: its speed moves from the first step, so speeds[0] is not speeds[1]
    sc = load_scenario(SCENARIOS / "two-platoon-hybrid.toml",
                       {"leader.profile.name": "scenario1", "leader.profile.start_s": 0.0})
    plan, files = _compile(tmp_path, sc)
    speeds = plan.actor_speeds_mps["p0.v0"]
    assert speeds[0] == 30.0 and speeds[1] != speeds[0]
    assert {r["start_speed_mps"] for r in plan.declared_records} == {30.0}
    types = _vehicle_types(files)
    assert types["p0.v0"] == "profile_p0" and types["p0.v1"] == "cav_p0" and types["p1.v1"] == "cav_p1"
    sc = load_scenario(SCENARIOS / "sumo-leader.toml")
    _, files = _compile(tmp_path, sc, "sumo")
    assert _vehicle_types(files)["p0.v0"] == "leader_p0"


def test_the_range_covers_twice_the_widest_gap_at_40_mps_at_least(tmp_path):
    # h = 1.8 s: at 40 m/s (the floor speed; the platoons depart at 30) the widest gap is
    # over 75 m, so the range is twice the gap at 40 m/s, not at 30
    sc = load_scenario(SCENARIOS / "two-platoon-hybrid.toml",
                       {"platoon[0].ctg.time_gap_s": 1.8, "platoon[1].ctg.time_gap_s": 1.8})
    plan, _ = _compile(tmp_path, sc)
    topo = build_topology([p.params for p in sc.platoons], chained=True)
    widest = float(np.nanmax(topo.equilibrium_gaps_m(40.0)))
    assert widest > 75.0 and plan.range_m == pytest.approx(2.0 * widest, rel=1e-12)


def test_sumocfg_steps_run_from_its_begin_to_its_end_and_no_network_means_no_yielding(tmp_path):
    folder = tmp_path / "cfg"
    shutil.copytree(SUMOCFG.parent, folder)
    cfg = folder / SUMOCFG.name
    cfg.write_text(cfg.read_text().replace('<begin value="0"/>', '<begin value="10"/>'))
    plan, _ = _compile(tmp_path, load_scenario(cfg))
    assert plan.n_steps == 300  # (40 - 10) s / 0.1 s
    plan, _ = _compile(tmp_path, dataclasses.replace(load_scenario(SUMOCFG), network=None), "none")
    assert plan.speed_mode == 25 and not any("speed_mode" in w for w in plan.warnings)
    assert plan.brake_for_lights is False and plan.notes == ()
    assert plan.merge_lanes == (frozenset(), frozenset())  # no network, no lane that ends


def test_sumocfg_plan_on_a_network_with_one_traffic_light(tmp_path):
    import subprocess

    import sumolib

    # the repository's test junction with a light at its centre (netconvert, about a second)
    folder = tmp_path / "junction"
    shutil.copytree(ROOT / "tests" / "data" / "junction", folder)
    subprocess.run([sumolib.checkBinary("netconvert"), "-n", "junction.nod.xml", "-e",
                    "junction.edg.xml", "-o", "junction.net.xml", "--no-turnarounds",
                    "--tls.set", "c"], cwd=folder, check=True, capture_output=True)
    plan, _ = _compile(tmp_path, load_scenario(folder / "junction.sumocfg"))
    assert plan.brake_for_lights is True  # one light is a light
    assert plan.speed_mode == 25 and plan.control_tau_s == 0.05
    assert plan.notes == () and plan.describe()["notes"] == []
