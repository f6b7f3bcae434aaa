"""A platoon started at equilibrium under a constant leader speed stays there in SUMO.

Three unchained platoons (hybrid, CS, CTG r = 2), each behind its own exogenous vehicle at
30 m/s, for 60 s on the 8 km corridor, with the FCD written as XML at --precision 6.

The bounds, from how SUMO represents positions:

- Inside SUMO, and so for the engine, positions are doubles. At constant speed every step
  adds v dt to each position; one addition rounds by at most half an ulp of the position,
  and positions stay below 2^12 m here, where an ulp is 2^-40 m (9.1e-13 m). Over N = 600
  steps a spacing (a difference of two positions) drifts by at most N ulp = 5.5e-10 m. The
  laws feed such errors back with gains below 1 and a stable closed loop, so the spacing
  errors the engine logs stay within ENGINE_BOUND_M = 1e-8 m (about 20 times that drift).
- SUMO writes each position to the XML FCD rounded to 10^-p m (p = --precision = 6), an
  error of at most 0.5e-6 m each; a gap read from the file combines two positions:
  FCD_BOUND_M = 1e-6 m + ENGINE_BOUND_M.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
from conftest import NETWORKS, fcd_positions, run_engine, write_scenario

from sumo_platoon.core.topology import build_topology
from sumo_platoon.scenario import load_scenario

PRECISION = 6
STEPS = 600
ULP_M = 2.0**-40  # spacing of doubles in [2^11, 2^12) m
ENGINE_BOUND_M = 1e-8
FCD_BOUND_M = 10.0**-PRECISION + ENGINE_BOUND_M

BODY = f"""
network = "{{networks}}/corridor.net.xml"
duration_s = {STEPS * 0.1}
start_position_m = 1500.0
chained = false

[[platoon]]
system = "hybrid"
preset = "hybrid-5.2"
n = 5

[[platoon]]
system = "cs"
preset = "cs-5.2"
n = 5

[[platoon]]
system = "ctg"
preset = "ctg-r2-5.2"
n = 5

[leader]
kind = "profile"

[leader.profile]
name = "constant"
speed = 30.0

[detectors]
positions_m = [3000.0]

[outputs]
fcd_format = "xml"
precision = {PRECISION}
"""


def test_bound_covers_the_rounding_drift():
    assert STEPS * ULP_M * 10 < ENGINE_BOUND_M


def test_platoons_stay_at_equilibrium(tmp_path):
    path = write_scenario(tmp_path, "equilibrium", BODY)
    run = run_engine(path, tmp_path / "run")
    m = run.manifest
    assert m["status"] == "ok" and m["n_collisions"] == 0 and m["steps"] == STEPS

    log = pd.read_csv(run.run_dir / "engine_log.csv")
    assert len(log) == (STEPS + 1) * 15  # every controlled vehicle at every step
    worst_engine = log["spacing_error_m"].abs().max()
    assert worst_engine <= ENGINE_BOUND_M, worst_engine
    assert log["command_mps2"].abs().max() <= 1e-8

    sc = load_scenario(path)
    topo = build_topology([p.params for p in sc.platoons], chained=sc.chained)
    eq_gap = topo.equilibrium_gaps_m(30.0)  # front-to-front, NaN at a head
    fcd = fcd_positions(run.run_dir, NETWORKS / "corridor.net.xml", sc.step_s)
    x = fcd.pivot(index="k", columns="vehicle", values="x_m")[list(topo.vehicle_ids)].to_numpy()
    assert x.shape == (STEPS + 1, topo.n_vehicles)
    has_pred = topo.predecessor >= 0
    gaps = x[:, topo.predecessor[has_pred]] - x[:, has_pred]
    deviation = np.abs(gaps - eq_gap[has_pred])
    assert deviation.max() <= FCD_BOUND_M, deviation.max()
    # and the platoon really moved: 60 s at 30 m/s
    assert np.allclose(x[-1] - x[0], 30.0 * STEPS * 0.1, atol=1e-5)
    print(f"max |engine spacing error| = {worst_engine:.3g} m, "
          f"max |FCD gap - equilibrium| = {deviation.max():.3g} m")
