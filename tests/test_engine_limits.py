"""A new speed limit on the road, in real SUMO: tests/data/limits (written by hand), a
platoon of three CAVs at 30 m/s enters a 20 m/s zone. The engine reads each CAV's limit
once a second; the head, cruising on a free road, slows to the new limit at the cruise
law's comfortable 1.5 m/s^2, and its followers follow it down."""

from __future__ import annotations

import pandas as pd
import pytest
from conftest import built_network, run_engine


@pytest.fixture(scope="module")
def limits(tmp_path_factory):
    folder = built_network(tmp_path_factory.mktemp("limits"), "limits")
    run = run_engine(folder / "limits.sumocfg", folder / "run")
    assert run.manifest["status"] == "ok"
    return run, pd.read_parquet(run.run_dir / "fcd.parquet")


def test_the_head_slows_to_the_new_limit_at_the_cruise_pace(limits):
    run, fcd = limits
    assert run.manifest["n_collisions"] == 0
    head = fcd[fcd["vehicle_id"] == "c1"].set_index("timestep_time")
    on_slow = head[head["vehicle_lane"].str.startswith("slow")]
    entered = on_slow.index.min()
    before = head.loc[: entered - 0.1]
    assert before["vehicle_speed"].iloc[-1] == pytest.approx(30.0, abs=0.05)  # the old limit
    # (30 - 20) / 1.5 = 6.7 s of braking, read within a second of entering: 20 m/s by +9 s
    assert head.loc[entered + 9.0:, "vehicle_speed"].max() == pytest.approx(20.0, abs=0.02)
    assert head["vehicle_acceleration"].min() == pytest.approx(-1.5, abs=0.05)
    for vid in ("c2", "c3"):
        follower = fcd[fcd["vehicle_id"] == vid].set_index("timestep_time")
        assert follower["vehicle_acceleration"].min() > -2.2  # followed at service braking
        late = follower.loc[entered + 40.0:, "vehicle_speed"]
        assert late.to_numpy() == pytest.approx(20.0, abs=0.1)  # and settled behind it
