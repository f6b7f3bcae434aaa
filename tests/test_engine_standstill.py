"""CS-based CAVs from a depot, in real SUMO (tests/data/standstill, written by hand): a flow
departing from standstill every 3 s among dawdling humans, SUMO's speedFactor spread on.

Found here: a CS-based platoon's followers took a human two or more vehicles ahead as
their CS leader (the paper's vehicle 0), whose position no follower could know; behind a
head held to its own lower top speed they closed on it and two collided. Now a follower's
leader is the exogenous vehicle only if it broadcasts (a CAV or a communicating vehicle),
else the platoon's head.
"""

from __future__ import annotations

from pathlib import Path

import pandas as pd
import pytest
from conftest import run_engine

from sumo_platoon.measures.platoons import platoon_measures_for_run

CFG = Path(__file__).resolve().parent / "data" / "standstill" / "standstill.sumocfg"


@pytest.fixture(scope="module")
def depot(tmp_path_factory):
    run = run_engine(CFG, tmp_path_factory.mktemp("standstill") / "run")
    assert run.manifest["status"] == "ok"
    return run


def test_cs_platoons_from_standstill_among_humans_do_not_collide(depot):
    m = depot.manifest
    assert m["n_collisions"] == 0
    assert m["collision_braking_vehicle_steps"] == 0  # not even the safety net was needed
    fcd = pd.read_parquet(depot.run_dir / "fcd.parquet")
    cavs = fcd[fcd["vehicle_id"].str.startswith("cavs.")]
    assert cavs["vehicle_id"].nunique() == 14  # 0..39 s every 3 s
    first = cavs.groupby("vehicle_id")["vehicle_speed"].first()
    assert (first == 0.0).all()  # they did leave from standstill
    assert cavs["vehicle_acceleration"].max() <= 2.6 + 1e-9  # the vType's accel
    measures = platoon_measures_for_run(depot.run_dir)
    assert measures["platooned_share"] > 0.9
    assert 2.0 < measures["mean_platoon_size"] <= 5.0  # platoon.n = 5
