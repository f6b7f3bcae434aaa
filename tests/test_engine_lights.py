"""A platoon at a red light, in real SUMO: tests/data/junction with a traffic light set at
its centre by netconvert (--tls.set c; phases of 42 s green, 3 s yellow, the minor road's
left turn, link 8, green from 45 s to 87 s).

The network has a light, so the CAVs run with speed mode 25 (SUMO keeps red lights and
right of way) and the engine brakes them for a red stop line as for a stop, at about
1.5 m/s^2, where SUMO's own red-light braking comes late at the full 4.5 m/s^2 (and a
follower's at 6.0, measured before this).
"""

from __future__ import annotations

import pandas as pd
import pytest
from conftest import built_network, run_engine


@pytest.fixture(scope="module")
def lights(tmp_path_factory):
    folder = built_network(tmp_path_factory.mktemp("lights"), "junction", "--tls.set", "c")
    run = run_engine(folder / "junction.sumocfg", folder / "run")
    assert run.manifest["status"] == "ok"
    return run, pd.read_parquet(run.run_dir / "fcd.parquet")


def test_the_head_brakes_gently_for_the_red_light_and_waits_for_green(lights):
    run, fcd = lights
    assert run.manifest["n_collisions"] == 0
    formation = run.manifest["formation"]
    assert formation["speed_mode"] == 25 and formation["brake_for_lights"] is True
    c1 = fcd[fcd["vehicle_id"] == "c1"]
    approach = c1[c1["vehicle_lane"] == "s_in_0"]
    waiting = approach[approach["vehicle_speed"] < 0.1]
    # it stands about 1 m before the end of the 242.8 m lane, where SUMO halts at a red
    assert waiting["vehicle_pos"].max() == pytest.approx(241.8, abs=0.25)
    assert len(waiting) * 0.1 > 25.0
    # at the engine's 1.5 m/s^2 (the lag adds a little), not SUMO's late 4.5
    assert -2.0 < approach["vehicle_acceleration"].min() < -1.4
    # no CAV enters the junction before its link turns green at 45 s
    for vid in ("c1", "c2", "c3", "c4"):
        track = fcd[fcd["vehicle_id"] == vid]
        assert track.loc[track["vehicle_lane"].str.startswith(":c"), "timestep_time"].min() >= 45.0
