"""The run's summary states SUMO's own counts, read from its statistic output.

scenarios/flow_corridor for 120 s: CAVs, trucks and human drivers from flows; many humans
are never anyone's leader, so the vehicles the engine looked at (the manifest's list) are
fewer than SUMO inserted. The counts are checked against statistics.xml and, independently,
against SUMO's FCD: every inserted vehicle has rows, the running ones are those of the last
step.
"""

from __future__ import annotations

import re

import pandas as pd
import pytest
from conftest import SCENARIOS, run_engine

from sumo_platoon.errors import OutputReadError
from sumo_platoon.outputs.statistics import read_statistics, summary_text


@pytest.fixture(scope="module")
def flow(tmp_path_factory):
    out = tmp_path_factory.mktemp("counts") / "run"
    return run_engine(SCENARIOS / "flow_corridor" / "flow.sumocfg", out,
                      overrides=["duration_s=120"])


def test_the_summary_line_says_what_sumo_counted(flow):
    stats = read_statistics(flow.run_dir / "statistics.xml")
    assert flow.manifest["sumo_counts"] == stats
    line = flow.stdout.strip().splitlines()[-1]
    said = dict((w, int(n)) for n, w in re.findall(r"(\d+) (inserted|arrived|running|"
                                                   r"teleported|collision)", line))
    assert said == {"inserted": stats["inserted"], "arrived": stats["arrived"],
                    "running": stats["running"], "teleported": stats["teleported"],
                    "collision": stats["collisions"]}, line
    # the number the summary used to print is not SUMO's here
    assert len(flow.manifest["vehicles"]) < stats["inserted"]
    assert f"{stats['inserted']} inserted" in line


def test_sumo_counts_agree_with_its_trajectories(flow):
    stats = flow.manifest["sumo_counts"]
    fcd = pd.read_parquet(flow.run_dir / "fcd.parquet", columns=["timestep_time", "vehicle_id"])
    assert fcd["vehicle_id"].nunique() == stats["inserted"] > 50
    last = fcd[fcd["timestep_time"] == fcd["timestep_time"].max()]
    assert len(last) == stats["running"] > 0
    assert stats["arrived"] == stats["inserted"] - stats["running"] > 0
    assert stats["teleported"] == stats["collisions"] == 0


def test_statistics_reader_refuses_what_is_not_sumos(tmp_path):
    bad = tmp_path / "s.xml"
    bad.write_text("<routes/>")
    with pytest.raises(OutputReadError, match="expected <statistics>"):
        read_statistics(bad)
    bad.write_text('<statistics><vehicles inserted="x"/></statistics>')
    with pytest.raises(OutputReadError, match="not a count"):
        read_statistics(bad)
    bad.write_text('<statistics><vehicles loaded="3" inserted="3" running="1" waiting="0"/>'
                   '<teleports total="2"/><safety collisions="1"/></statistics>')
    counts = read_statistics(bad)
    assert "arrived" not in counts  # no vehicleTripStatistics: no arrived count invented
    assert summary_text(counts) == "3 inserted, 1 running, 2 teleported, 1 collision(s)"
