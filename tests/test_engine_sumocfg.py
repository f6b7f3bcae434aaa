"""The user-sumocfg path: controllers attach to the vehicles a user's SUMO files declare.

The shipped example (scenarios/user_sumocfg_example: two platoons of 3 declared by <param>
entries, SUMO-driven IDM leaders, general traffic on lane 1) runs with SUMO started from
the user's own .sumocfg. SUMO's FCD must then show every member moving exactly as the
engine's commands and the third-order model say, a[k+1] = alpha a[k] + (1 - alpha) u[k]
with alpha = exp(-dt / phi), while the leaders and the general traffic stay SUMO's.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
from conftest import SCENARIOS, run_engine

EXAMPLE = SCENARIOS / "user_sumocfg_example" / "example.sumocfg"
MEMBERS = ("a1", "a2", "a3", "b1", "b2", "b3")


def test_user_sumocfg_run(tmp_path):
    run = run_engine(EXAMPLE, tmp_path / "run", overrides=["detectors.positions_m=[900.0]"])
    m = run.manifest
    assert m["status"] == "ok", m["reason"]
    kinds = {v["id"]: v["kind"] for v in m["vehicles"]}
    assert {v for v, k in kinds.items() if k == "cav"} == set(MEMBERS)
    assert kinds["lead_a"] == "other"  # the SUMO-driven leader is sensed, never driven
    assert "-c" in m["sumo_command"]
    t0 = m["control_start_s"]
    assert 0 <= t0 < 10

    dt, phi = 0.1, 0.5  # the example's step; the presets' actuation lag
    alpha = math.exp(-dt / phi)
    log = pd.read_csv(run.run_dir / "engine_log.csv")
    assert set(log["vehicle"]) == set(MEMBERS)
    fcd = pd.read_parquet(run.run_dir / "fcd.parquet")
    fcd["k"] = ((fcd["timestep_time"] - t0) / dt).round().astype(int)
    log["k"] = ((log["time_s"] - t0) / dt).round().astype(int)
    worst = 0.0
    for vid in MEMBERS:
        f = fcd[(fcd["vehicle_id"] == vid) & (fcd["k"] >= 0)].set_index("k")["vehicle_speed"]
        u = log[log["vehicle"] == vid].set_index("k")["command_mps2"]
        a = f.diff() / dt  # SUMO's realised acceleration over step k-1 -> k
        ks = np.arange(2, int(u.index.max()))
        predicted = alpha * a.loc[ks].to_numpy() + (1 - alpha) * u.loc[ks].to_numpy()
        worst = max(worst, float(np.max(np.abs(a.loc[ks + 1].to_numpy() - predicted))))
    assert worst < 1e-6, worst
    # the leaders are not driven by the engine: their IDM keeps within its accel of 1.5
    lead = fcd[fcd["vehicle_id"] == "lead_a"]["vehicle_acceleration"]
    assert lead.abs().max() <= 3.0 + 1e-6
    # general traffic ran on lane 1, untouched
    assert fcd["vehicle_lane"].str.endswith("_1").any()
    assert (run.run_dir / "instant_900.xml").is_file()
