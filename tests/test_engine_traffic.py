"""SUMO-driven vehicles next to the platoons: a SUMO leader, and general traffic.

- Leader kind "sumo": an IDM car drives vehicle 0 and the platoon only senses it. Its speed
  trajectory, taken from SUMO's FCD and handed to the reference integrator as a CSV
  profile, must give the followers' SUMO trajectories again: the engine did not touch the
  leader and drove the members by the laws alone.
- Background traffic on the general lanes never enters the CAV lane, and the platoon on
  its dedicated lane moves exactly as without it.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
from conftest import NETWORKS, SCENARIOS, fcd_positions, run_engine, write_scenario

from sumo_platoon.core.integrator import simulate
from sumo_platoon.core.profiles import profile_from_dict
from sumo_platoon.scenario import load_scenario

BOUND_M = 1e-3


def _against_integrator(sc, profile, fcd) -> float:
    ref = simulate([p.params for p in sc.platoons], profile, sc.duration_s, sc.step_s,
                   sc.lag_method, sc.step_method, sc.chained, sc.start_position_m)
    ref["k"] = (ref["time_s"] / sc.step_s).round().astype(int)
    both = ref.merge(fcd, on=["k", "vehicle"], suffixes=("_ref", "_sumo"))
    assert len(both) == len(ref)
    return float(np.max(np.abs(both["x_m"] - both["position_m"])))


def test_sumo_leader_is_only_sensed(tmp_path):
    overrides = ["duration_s=40"]
    path = SCENARIOS / "sumo-leader.toml"
    run = run_engine(path, tmp_path / "run", overrides=overrides)
    m = run.manifest
    assert m["status"] == "ok" and m["n_collisions"] == 0
    assert m["vehicles"][0]["role"] == "leader-sumo"
    sc = load_scenario(path, overrides)
    fcd = fcd_positions(run.run_dir, sc.network, sc.step_s)
    lead = fcd[fcd["vehicle"] == "p0.v0"].sort_values("k")
    # the IDM car accelerates from 25 towards 30 m/s within its accel of 1.5 m/s^2
    assert lead["speed_mps"].iloc[0] == 25.0 and lead["speed_mps"].iloc[-1] > 27.0
    assert np.max(np.diff(lead["speed_mps"].to_numpy())) / sc.step_s <= 1.5 + 1e-9
    csv = tmp_path / "leader.csv"
    pd.DataFrame({"time_s": lead["k"].to_numpy() * sc.step_s,
                  "speed_mps": lead["speed_mps"].to_numpy()}).to_csv(csv, index=False,
                                                                     float_format="%.17g")
    worst = _against_integrator(sc, profile_from_dict({"name": "csv", "path": str(csv)}), fcd)
    assert worst < BOUND_M, worst
    print(f"max |dx| = {worst:.3g} m")


BACKGROUND = """
network = "{networks}/corridor.net.xml"
duration_s = 60.0
start_position_m = 500.0

[[platoon]]
system = "hybrid"
preset = "hybrid-5.2"
n = 5

[leader]
kind = "profile"

[leader.profile]
name = "scenario2"

[background]
vehicles_per_hour_per_lane = 1800.0
speed_mps = 33.0

[detectors]
positions_m = [2000.0]
"""


def test_background_traffic_stays_off_the_cav_lane(tmp_path):
    path = write_scenario(tmp_path, "bg", BACKGROUND)
    run = run_engine(path, tmp_path / "run")
    assert run.manifest["status"] == "ok" and run.manifest["n_collisions"] == 0
    sc = load_scenario(path)
    fcd = fcd_positions(run.run_dir, NETWORKS / "corridor.net.xml", sc.step_s)
    cav = fcd["vehicle"].str.startswith("p0.")
    background = fcd[~cav]
    assert background["vehicle"].nunique() > 20  # a real flow on two lanes
    assert set(background["lane"].str[-1]) == {"1", "2"}
    assert set(fcd.loc[cav, "lane"]) == {"corridor_0"}
    worst = _against_integrator(sc, profile_from_dict(sc.leader.profile), fcd[cav])
    assert worst < BOUND_M, worst
    print(f"max |dx| = {worst:.3g} m")
