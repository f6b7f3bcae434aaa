"""A new speed limit on the road, in real SUMO: tests/data/limits (written by hand), a
platoon of three CAVs at 30 m/s enters a 20 m/s zone. The engine reads each CAV's limit
once a second; the head, cruising on a free road, slows to the new limit at the cruise
law's comfortable 1.5 m/s^2, and its followers follow it down."""

from __future__ import annotations

import pandas as pd
import pytest
from conftest import built_network, run_engine, run_python


@pytest.fixture(scope="module")
def limits(tmp_path_factory):
    folder = built_network(tmp_path_factory.mktemp("limits"), "limits")
    run = run_engine(folder / "limits.sumocfg", folder / "run")
    assert run.manifest["status"] == "ok"
    return run, pd.read_parquet(run.run_dir / "fcd.parquet")


def test_the_head_is_at_the_new_limit_where_it_begins(limits):
    """SUMO's safe speed, which controlled CAVs keep, includes the next lane's limit: the
    head is slowed to 20 m/s by the zone's start (SUMO brakes late, within the vType's
    4.5 m/s^2), and every step it lowered the engine's command is in overrules.csv."""
    run, fcd = limits
    assert run.manifest["n_collisions"] == 0
    head = fcd[fcd["vehicle_id"] == "c1"].set_index("timestep_time")
    on_slow = head[head["vehicle_lane"].str.startswith("slow")]
    entered = on_slow.index.min()
    before = head.loc[: entered - 0.1]
    assert before["vehicle_speed"].max() == pytest.approx(30.0, abs=0.05)  # the old limit
    assert on_slow["vehicle_speed"].max() <= 20.0 + 1e-6  # never above the new one
    assert head["vehicle_acceleration"].min() == pytest.approx(-4.5, abs=1e-6)
    overrules = pd.read_csv(run.run_dir / "overrules.csv")
    mine = overrules[overrules["vehicle"] == "c1"]
    assert 3 <= len(mine) <= 40 and (mine["time_s"] <= entered + 2.0).all()
    assert (mine["emergency"] == 0).all() and mine["realised_mps"].min() >= 19.0
    assert run.manifest["authority"]["emergency_vehicle_steps"] == 0
    for vid in ("c2", "c3"):
        follower = fcd[fcd["vehicle_id"] == vid].set_index("timestep_time")
        assert follower["vehicle_acceleration"].min() >= -4.5 - 1e-9  # within its decel
        late = follower.loc[entered + 40.0:, "vehicle_speed"]
        assert late.to_numpy() == pytest.approx(20.0, abs=0.1)  # and settled behind it


def test_a_limit_is_read_with_the_speed_factor_sumo_holds_now(tmp_path):
    """SUMO's allowed speed is min(limit x factor, maxSpeed); the adapter divides it by the
    factor, which it reads once a vehicle and forgets when taking or giving back control
    changes it. c1: speedFactor 1.25, maxSpeed 40, on the 30 m/s edge: 37.5 / 1.25 = 30;
    taken with the factor scaled by 1.2, 40 (capped) / 1.5; given back, 30 again. A factor
    kept from before either change would give 40 / 1.25 = 32, then 37.5 / 1.5 = 25."""
    folder = built_network(tmp_path, "limits")
    routes = (folder / "limits.rou.xml").read_text()
    (folder / "limits.rou.xml").write_text(routes.replace('speedFactor="1"', 'speedFactor="1.25"'))
    code = f"""
from sumo_platoon.sumo.adapter import SumoAdapter
ad = SumoAdapter()
ad.start(["sumo", "-c", {str(folder / "limits.sumocfg")!r}, "--no-step-log", "true"], 0.1)
ad.step()
print("own", *ad.speed_limits(["c1"]))
ad.take_control(["c1"], speed_factor_scale=1.2)
print("taken", *ad.speed_limits(["c1"]))
ad.release_control(["c1"])
print("released", *ad.speed_limits(["c1"]))
ad.close()
"""
    proc = run_python(code)
    assert proc.returncode == 0, proc.stderr
    lines = {ln.split()[0]: [float(x) for x in ln.split()[1:]] for ln in proc.stdout.splitlines()
             if ln.split() and ln.split()[0] in ("own", "taken", "released")}
    assert lines["own"] == pytest.approx([30.0], abs=1e-9)
    assert lines["taken"] == pytest.approx([40.0 / 1.5], abs=1e-9)
    assert lines["released"] == pytest.approx([30.0], abs=1e-9)
