"""Real SUMO sweep points (each its own process), the reference backend beside them, and a
sweep on a Dask LocalCluster."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from sumo_platoon.studies.runner import point_dir, run_points
from sumo_platoon.studies.sweep import SweepPoint

REPO = Path(__file__).resolve().parents[1]
BASE2 = REPO / "scenarios" / "scenario2-hybrid.toml"


def _points(backend: str, duration_s: float = 70.0) -> list[SweepPoint]:
    # Scenario 2 at 70 s: cruise, the braking to 10 m/s and part of the hold, so DR, J_max
    # and the fuel totals have something to measure; a detector the platoon reaches.
    out = []
    for k, (preset, platoons) in enumerate([("cs-5.2", 1), ("hybrid-5.2", 2)]):
        out.append(SweepPoint(
            index=k, base=BASE2, values={"preset": preset, "platoons": platoons},
            overrides={"duration_s": duration_s, "platoon.preset": preset, "platoon.n": 4,
                       "platoons": platoons, "detectors.positions_m": [1000.0],
                       "outputs.engine_log": False},
            backend=backend))
    return out


def test_sumo_points_run_in_their_own_processes_and_agree_with_the_reference(tmp_path):
    sumo = run_points(_points("sumo"), tmp_path / "sumo", jobs=2)
    ref = run_points(_points("reference"), tmp_path / "ref", jobs=2)
    assert sumo.n_ok == 2 and ref.n_ok == 2, sumo.results["error"].tolist()
    for p in _points("sumo"):
        run = point_dir(tmp_path / "sumo", p) / "run"
        assert (run / "fcd.parquet").exists() and (run / "manifest.json").exists()
    s = sumo.results.set_index("preset")
    r = ref.results.set_index("preset")
    # two platoons: a row per platoon and the system
    assert {"p0.DR", "p1.DR", "DR"} <= set(s.columns)
    assert s.loc["hybrid-5.2", "n_members"] == 8
    # SUMO (its own FCD, its instantInductionLoop passings) against the pure-numpy integrator
    for col, tol in (("DR", 0.02), ("Jmax_mps3", 0.05), ("fuel_L", 0.01), ("Q_vehps", 0.02)):
        np.testing.assert_allclose(s[col].astype(float), r[col].astype(float), rtol=tol, err_msg=col)
    # the chained second platoon is measured from the tail of the first
    assert np.isfinite(s.loc["hybrid-5.2", "p1.DR"])


def test_a_sweep_on_a_dask_local_cluster(tmp_path):
    distributed = pytest.importorskip("dask.distributed")
    points = _points("reference", duration_s=30.0)
    with distributed.LocalCluster(processes=True, n_workers=2, threads_per_worker=1,
                                  dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        outcome = run_points(points, tmp_path / "dask", dask_client=client)
    assert outcome.n_ok == 2 and not outcome.interrupted
    table = pd.read_csv(tmp_path / "dask" / "results.csv")
    assert (table["status"] == "ok").all()
    # the same points run locally give the same numbers (the point folder is the protocol)
    local = run_points(points, tmp_path / "local", jobs=2)
    np.testing.assert_allclose(table["DR"], local.results["DR"].astype(float), rtol=1e-12)


def test_the_reference_backend_refuses_a_comm_table():
    # the core integrator has no link model: a [comm] key must not be silently ignored
    from sumo_platoon.errors import ScenarioError
    from sumo_platoon.scenario import load_scenario
    from sumo_platoon.studies.backends import reference_moe

    root = Path(__file__).resolve().parents[1]
    scenario = load_scenario(root / "scenarios" / "scenario2-hybrid.toml",
                             ["duration_s=5", "comm.loss_probability=0.1"])
    with pytest.raises(ScenarioError) as info:
        reference_moe(scenario)
    assert info.value.key == "comm" and 'backend = "sumo"' in str(info.value)
    plain = load_scenario(root / "scenarios" / "scenario2-hybrid.toml", ["duration_s=5"])
    assert reference_moe(plain)["moe"] is not None
