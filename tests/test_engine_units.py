"""The engine's small parts, without SUMO: files, manifest encoding, progress bar, command."""

from __future__ import annotations

import io
import json
import math
from pathlib import Path

import numpy as np
import pytest
from conftest import NETWORKS, write_scenario
from lxml import etree

from sumo_platoon.atomic import write_text_atomic
from sumo_platoon.manifest import to_jsonable
from sumo_platoon.progress import ProgressBar
from sumo_platoon.run_files import RunFiles
from sumo_platoon.scenario import load_scenario
from sumo_platoon.scenario.network_info import read_network
from sumo_platoon.sumo import outputs_setup as setup
from sumo_platoon.sumo.options import plan_sumo_run

BODY = """
network = "{networks}/short.net.xml"
duration_s = 10.0
start_position_m = 300.0
step_method = "%s"

[[platoon]]
system = "hybrid"
preset = "hybrid-5.2"
n = 3

[detectors]
positions_m = [500.0, 1250.5]
"""


def test_write_atomic_replaces_whole_file_and_leaves_no_temp(tmp_path):
    target = tmp_path / "m.json"
    write_text_atomic(target, "old")
    write_text_atomic(target, "new")
    assert target.read_text() == "new"
    assert [p.name for p in tmp_path.iterdir()] == ["m.json"]
    assert target.stat().st_mode & 0o044  # readable by others, like any result file


def test_position_label():
    assert setup.position_label(3000.0) == "3000"
    assert setup.position_label(1250.5) == "1250.5"


def test_to_jsonable_handles_dataclasses_paths_numpy_and_nan(tmp_path):
    sc = load_scenario(write_scenario(tmp_path, "j", BODY % "ballistic"))
    doc = to_jsonable({"s": sc, "a": np.arange(2), "x": np.float64(1.5), "n": math.nan,
                       "p": Path("/x")})
    text = json.dumps(doc, allow_nan=False)
    back = json.loads(text)
    assert back["s"]["platoons"][0]["params"]["system"] == "hybrid"
    assert back["a"] == [0, 1] and back["x"] == 1.5 and back["n"] is None and back["p"] == "/x"


def test_detectors_on_the_cav_lane_of_the_right_edge(tmp_path):
    sc = load_scenario(write_scenario(tmp_path, "d", BODY % "ballistic"))
    net = read_network(sc.network)
    dets = setup.plan_detectors(sc, net)
    assert [(d.lane, d.lane_position_m) for d in dets] == [("short_a_0", 500.0),
                                                           ("short_b_0", 250.5)]
    root = etree.fromstring(setup.detectors_xml(dets, 10.0).encode())
    assert [e.tag for e in root] == ["inductionLoop", "instantInductionLoop"] * 2
    assert root[3].get("file") == "instant_1250.5.xml" and root[0].get("period") == "10.0"


def test_routes_put_each_vehicle_on_its_edge_and_the_cav_lane(tmp_path):
    sc = load_scenario(write_scenario(tmp_path, "r", BODY % "ballistic"))
    net = read_network(sc.network)
    deps = [setup.Departure("p0.v0", "cav_p0", 1100.0, 30.0),
            setup.Departure("p0.v1", "cav_p0", 990.0, 30.0)]
    vt = setup.cav_vtype("cav_p0", 5.0, 1.0, ssm=False, action_step_s=0.1)
    root = etree.fromstring(setup.routes_xml(sc, net, deps, [vt]).encode())
    vehicles = root.findall("vehicle")
    assert [(v.get("departEdge"), float(v.get("departPos"))) for v in vehicles] == [
        ("1", 100.0), ("0", 990.0)]
    assert {v.get("departLane") for v in vehicles} == {"0"}
    vtype = root.find("vType")
    assert vtype.get("vClass") == "custom1" and vtype.get("minGap") == "0"
    assert vtype.get("actionStepLength") == "0.1"
    with pytest.raises(Exception, match="off the corridor"):
        setup.routes_xml(sc, net, [setup.Departure("p0.v9", "cav_p0", -3.0, 30.0)], [vt])


def test_speed_factor_only_above_the_lane_limit():
    net = read_network(NETWORKS / "short.net.xml")  # 40 m/s lanes
    fast = [setup.Departure("a", "t", 10.0, 50.0)]
    assert setup.speed_factor_for([setup.Departure("a", "t", 10.0, 30.0)], net, 0) == 1.0
    assert setup.speed_factor_for(fast, net, 0) * 40.0 >= 50.0


@pytest.mark.parametrize("method", ["ballistic", "euler"])
def test_command_line_sets_what_the_model_needs(tmp_path, method):
    sc = load_scenario(write_scenario(tmp_path, "c", BODY % method))
    files = RunFiles(tmp_path / "run")
    cmd = plan_sumo_run(sc, files, tmp_path / "r.xml", tmp_path / "a.xml").command
    pairs = dict(zip(cmd[1::2], cmd[2::2], strict=False))
    assert cmd[0] == "sumo"
    assert ("--step-method.ballistic" in cmd) == (method == "ballistic")
    assert pairs["--collision.action"] == "warn" and pairs["--time-to-teleport"] == "-1"
    assert pairs["--collision.mingap-factor"] == "0"
    assert cmd[cmd.index("--fcd-output") + 1].endswith(".incomplete/fcd.parquet")
    assert cmd[cmd.index("--step-length") + 1] == "0.1"


def test_publish_moves_staged_files(tmp_path):
    files = RunFiles(tmp_path / "run")
    files.prepare()
    files.staged("fcd.parquet").write_bytes(b"x")
    assert files.publish() == ["fcd.parquet"]
    assert (tmp_path / "run" / "fcd.parquet").read_bytes() == b"x"
    assert not files.staging.exists()


def test_progress_bar_waits_then_draws_and_ends_its_line():
    out = io.StringIO()
    bar = ProgressBar(100, label="x", stream=out, delay_s=0.0, min_interval_s=0.0, force=True)
    bar.update(50)
    assert "50.0%" in out.getvalue() and out.getvalue().startswith("\r")
    bar.close()
    assert out.getvalue().endswith("100.0%     0 s left\n")
    quiet = io.StringIO()
    late = ProgressBar(100, stream=quiet, delay_s=60.0, force=True)
    late.update(50)
    late.close()
    assert quiet.getvalue() == ""  # a short run prints nothing
    assert not ProgressBar(10, stream=io.StringIO()).enabled  # not a terminal


def test_reused_run_folder_drops_the_earlier_runs_files_only(tmp_path):
    run = tmp_path / "run"
    run.mkdir()
    (run / "manifest.json").write_text(json.dumps({"files": ["ssm.xml", "../outside.txt"]}))
    for name in ("ssm.xml", "moe.json", "notes.txt"):
        (run / name).write_text("old")
    (tmp_path / "outside.txt").write_text("keep")
    # without the tool's marker the folder is not the tool's: refused, nothing touched
    from sumo_platoon.rundir import RUN_MARKER, FolderError

    before = sorted(p.name for p in run.iterdir())
    with pytest.raises(FolderError, match="no .sumo-platoon-run marker"):
        RunFiles(run).prepare()
    assert sorted(p.name for p in run.iterdir()) == before
    (run / RUN_MARKER).write_text("{}\n")
    RunFiles(run).prepare()
    assert sorted(p.name for p in run.iterdir()) == [".incomplete", RUN_MARKER, "notes.txt"]
    assert (tmp_path / "outside.txt").exists()
