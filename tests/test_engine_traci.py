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
from sumo_platoon.scenario.loader import load_scenario
from dataclasses import replace
from sumo_platoon.sumo import engine, outputs_setup as setup
gui_plan = setup.sumo_plan
def headless(*args, **kwargs):  # what --gui starts, with sumo in place of sumo-gui
    plan = gui_plan(*args, **kwargs)
    assert dict(plan.gui_options) == {{"start": "true", "quit-on-end": "true"}}
    return replace(plan, binary="sumo", gui_options=())
setup.sumo_plan = headless
sc = load_scenario({str(scenario)!r}, {overrides!r})
result = engine.run_scenario(sc, {str(out)!r}, engine.RunOptions(gui=True, compute_moe=False))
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
