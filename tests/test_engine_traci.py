"""The --gui path runs the engine over TraCI; here with the plain sumo binary (CI has no
display): the same scenario over TraCI and over libsumo writes the same FCD."""

from __future__ import annotations

import pandas as pd
from conftest import SCENARIOS, run_engine, run_python


def test_traci_path_gives_the_libsumo_trajectories(tmp_path):
    scenario = SCENARIOS / "scenario2-hybrid.toml"
    overrides = ["duration_s=40"]
    out = tmp_path / "traci"
    code = f"""
from sumo_platoon.scenario import load_scenario
from dataclasses import replace
from sumo_platoon.sumo import engine, run_entry, options
gui_plan = options.plan_sumo_run
def headless(*args, **kwargs):  # what --gui starts, with sumo in place of sumo-gui
    plan = gui_plan(*args, **kwargs)
    assert dict(plan.gui_options) == {{"start": "true", "quit-on-end": "true"}}
    return replace(plan, binary="sumo", gui_options=())
options.plan_sumo_run = headless
sc = load_scenario({str(scenario)!r}, {overrides!r})
result = run_entry.run_scenario(sc, {str(out)!r}, engine.RunOptions(gui=True, compute_moe=False))
print(result.manifest["status"], result.manifest["reason"])
"""
    proc = run_python(code)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.strip().splitlines()[-1] == "ok None"
    ref = run_engine(scenario, tmp_path / "libsumo", overrides=overrides)
    a = pd.read_parquet(out / "fcd.parquet")
    b = pd.read_parquet(ref.run_dir / "fcd.parquet")
    assert len(a) == len(b) == 401 * 6
    assert (a["vehicle_pos"] - b["vehicle_pos"]).abs().max() == 0.0
    assert (a["vehicle_speed"] - b["vehicle_speed"]).abs().max() == 0.0


def test_traci_path_on_a_user_sumocfg_with_free_road_cavs_and_colours(tmp_path):
    """scenarios/flow_corridor: the first CAV has no leader in range (TraCI's getLeader
    says None there, libsumo ('', -1): the GUI path failed at its first step); with
    gui=True the platoon colours are set over TraCI too. Same FCD as the libsumo run."""
    cfg = SCENARIOS / "flow_corridor" / "flow.sumocfg"
    out = tmp_path / "traci"
    code = f"""
from dataclasses import replace
from sumo_platoon.scenario import load_scenario
from sumo_platoon.sumo import engine, options
gui_plan = options.plan_sumo_run
options.plan_sumo_run = lambda *a, **k: replace(gui_plan(*a, **k), binary="sumo", gui_options=())
sc = load_scenario({str(cfg)!r}, ["duration_s=30"])
e = engine.Engine(sc, {str(out)!r}, engine.RunOptions(gui=True, compute_moe=False))
print(type(e.observers[-1]).__name__)
result = e.run()
print(result.manifest["status"], result.manifest["reason"])
"""
    proc = run_python(code, timeout_s=300)
    assert proc.returncode == 0, proc.stderr
    lines = proc.stdout.strip().splitlines()  # TraCI's "Retrying in 1 seconds" between
    assert lines[0] == "PlatoonColours" and lines[-1] == "ok None", proc.stdout
    ref = run_engine(cfg, tmp_path / "libsumo", overrides=["duration_s=30"])
    a = pd.read_parquet(out / "fcd.parquet").sort_values(["timestep_time", "vehicle_id"])
    b = pd.read_parquet(ref.run_dir / "fcd.parquet").sort_values(["timestep_time", "vehicle_id"])
    assert len(a) == len(b) > 300 * 5
    assert (a["vehicle_pos"].to_numpy() == b["vehicle_pos"].to_numpy()).all()
