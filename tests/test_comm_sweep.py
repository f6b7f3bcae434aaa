"""The loss sweep's MOEs of one run against direct computations, and the sweep's shape."""

import numpy as np
import pytest

from sumo_platoon.comm.params import CommParams
from sumo_platoon.comm.sim import simulate_comm
from sumo_platoon.core.profiles import profile_from_dict
from sumo_platoon.errors import ParameterError
from sumo_platoon.presets import preset
from sumo_platoon.studies.comm_sweep import SweepPoint, comm_sweep, run_moe, summarise


def test_run_moe_by_hand():
    run = simulate_comm(preset("hybrid-5.2"), profile_from_dict({"name": "scenario2"}), 60.0)
    moe = run_moe(run, 0.1, q_at_m=800.0)
    a = run.accel_mps2
    # J_max per vehicle over time, never across vehicles
    assert moe["Jmax_mps3"] == pytest.approx(np.max(np.abs(np.diff(a[:, 1:], axis=0))) / 0.1)
    assert moe["DR"] == pytest.approx(np.sqrt(np.sum(a[:, -1] ** 2) / np.sum(a[:, 0] ** 2)))
    gap = run.gap_m()[:, 1:]
    assert moe["min_gap_m"] == pytest.approx(np.nanmin(gap)) and moe["collisions"] == 0
    assert moe["degraded_share"] == 0.0
    # outflow, reading "exogenous": n members over the interval opened by vehicle 0
    t = [np.interp(800.0, run.position_m[:, k], run.time_s) for k in range(6)]
    assert moe["Q_vehps"] == pytest.approx(5 / (t[5] - t[0]), rel=1e-6)


def test_sweep_points_and_summary():
    table = comm_sweep(["hybrid-5.2"], [0.0, 0.3], ["independent", 5.0], [0], duration_s=20.0)
    assert table[["loss", "burst"]].values.tolist() == [[0.0, "none"], [0.3, "independent"], [0.3, "5.0"]]
    summary = summarise(table)
    assert len(summary) == 4  # the loss-0 row under each burst
    assert SweepPoint("cs-5.2", 0.2, 5.0, 1).comm(CommParams()).chain().stationary_loss == pytest.approx(0.2)
    with pytest.raises(ParameterError, match="loss"):
        comm_sweep(["hybrid-5.2"], [1.0])
