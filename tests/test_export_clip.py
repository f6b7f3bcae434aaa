"""Exported intervals end at the run's last step, not one step past it.

A user's sumocfg (the flow corridor) ending at 100 s with laneData, edgeData and an E1
detector every 60 s: the engine's last step is labelled 100 s (its FCD has that row) and
SUMO, closed after it, writes the last interval as ending at 100.1 s. The export says
[60, 100], with a note in the index; the same file outside a run folder is left as SUMO
wrote it.
"""

from __future__ import annotations

import shutil

import pandas as pd
import pytest
from conftest import REPO, SCENARIOS, run_engine

from sumo_platoon.outputs.export import clip_to_run, export_detectors

ADD = """<additional>
    <laneData id="ld" file="lanedata.xml" period="60"/>
    <edgeData id="ed" file="edgedata.xml" period="60"/>
    <e1Detector id="e1" lane="hw_a_0" pos="500" period="60" file="e1.xml"/>
</additional>
"""
CFG = f"""<configuration>
    <input>
        <net-file value="{REPO / 'networks' / 'highway.net.xml'}"/>
        <route-files value="flow.rou.xml"/>
        <additional-files value="ld.add.xml"/>
    </input>
    <time><begin value="0"/><end value="100"/><step-length value="0.1"/></time>
</configuration>
"""


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    d = tmp_path_factory.mktemp("clip")
    shutil.copy(SCENARIOS / "flow_corridor" / "flow.rou.xml", d)
    (d / "ld.add.xml").write_text(ADD)
    (d / "flow.sumocfg").write_text(CFG)
    return run_engine(d / "flow.sumocfg", d / "run")


def test_the_last_interval_ends_at_the_run_s_last_step(run, tmp_path):
    raw = (run.run_dir / "lanedata.xml").read_text()
    assert 'end="100.100"' in raw  # what SUMO writes
    fcd = pd.read_parquet(run.run_dir / "fcd.parquet", columns=["timestep_time"])
    assert fcd["timestep_time"].max() == pytest.approx(100.0)
    index = export_detectors(run.run_dir, tmp_path / "csv").set_index("source")
    for name in ("lanedata.xml", "edgedata.xml", "e1.xml"):
        frame = pd.read_csv(tmp_path / "csv" / index.loc[name, "csv"])
        assert sorted(frame["end_s"].unique()) == [60.0, 100.0], name
        assert frame["begin_s"].max() == 60.0
        assert "clipped to the run's last step, 100 s" in index.loc[name, "note"]
        assert "100.1" in index.loc[name, "note"]


def test_outside_a_run_folder_sumo_s_ends_are_kept(run, tmp_path):
    plain = tmp_path / "plain"
    plain.mkdir()
    shutil.copy(run.run_dir / "lanedata.xml", plain)
    index = export_detectors(plain, tmp_path / "csv").set_index("source")
    frame = pd.read_csv(tmp_path / "csv" / index.loc["lanedata.xml", "csv"])
    assert frame["end_s"].max() == pytest.approx(100.1)
    assert pd.isna(index.loc["lanedata.xml", "note"]) or not index.loc["lanedata.xml", "note"]


def test_clip_to_run_touches_only_ends_past_the_run():
    f = pd.DataFrame({"begin_s": [0.0, 60.0], "end_s": [60.0, 100.1], "x": [1, 2]})
    out, note = clip_to_run(f, 100.0)
    assert out["end_s"].tolist() == [60.0, 100.0] and out["x"].tolist() == [1, 2]
    assert f["end_s"].tolist() == [60.0, 100.1]  # the input is not changed
    assert note.startswith("1 interval end(s) at 100.1 s")
    same, none = clip_to_run(f, 100.1)
    assert same is f and none == ""
    assert clip_to_run(f, None) == (f, "")
    assert clip_to_run(pd.DataFrame({"time_s": [100.1]}), 100.0)[1] == ""
