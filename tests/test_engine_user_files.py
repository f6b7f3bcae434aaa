"""A user's files read as SUMO reads them (issue 22, item 5), in real SUMO.

- Inputs named by ``file=`` stay inputs: a variable speed sign whose steps are in an
  external file (tests/data/vss_file) runs, and its speeds are applied; before, every
  ``file=`` was staged as an output and SUMO refused "Cannot read file .../vss.def.xml".
  Which attribute is which comes from SUMO's XSD (sumo/additional_files.py), checked here.
- The pre-run check keeps the files' meaning: a <flow> with begin="1" and no end (SUMO's
  CACC platoon test, tests/data/late_flow) runs; before, the check ran SUMO with
  end = begin + one step and refused it ("Flow 'flow' ends before its begin time").
"""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import pandas as pd
import pytest
import sumolib
from conftest import REPO, built_network, run_engine
from lxml import etree

from sumo_platoon.errors import ScenarioError
from sumo_platoon.scenario.sumocfg import load_sumocfg
from sumo_platoon.sumo.additional_files import (
    INPUT_ATTRIBUTES,
    OUTPUT_ATTRIBUTES,
    file_references,
    resolve_input,
)

DATA = REPO / "tests" / "data"
VSS = DATA / "vss_file" / "vss.sumocfg"
LATE = DATA / "late_flow" / "late_flow.sumocfg"
XS = "{http://www.w3.org/2001/XMLSchema}"


def _xsd_file_attributes() -> set[tuple[str, str]]:
    """(element, attribute) of every additional element whose type has a file-naming
    attribute, read from the installed SUMO's additional_file.xsd."""
    import sumo

    xsd = Path(sumo.SUMO_HOME) / "data" / "xsd"
    types: dict[str, set[str]] = {}
    for path in (xsd / "additional_file.xsd", xsd / "types" / "base.xsd"):
        for ct in etree.parse(str(path)).iter(f"{XS}complexType"):
            if ct.get("name"):
                names = {a.get("name") for a in ct.findall(f"{XS}attribute")}
                types[ct.get("name")] = names & {"file", "output", "dest", "href"}
    root = etree.parse(str(xsd / "additional_file.xsd")).getroot()
    out = set()
    for el in root.iter(f"{XS}element"):
        for attr in types.get(el.get("type", ""), ()):
            out.add((el.get("name"), attr))
    return out


def test_the_table_covers_every_file_attribute_of_sumos_xsd():
    found = _xsd_file_attributes()
    table = OUTPUT_ATTRIBUTES | INPUT_ATTRIBUTES
    assert OUTPUT_ATTRIBUTES.isdisjoint(INPUT_ATTRIBUTES)
    assert found - table == set()  # nothing the XSD names is left unclassified
    assert table - found == set()  # and the table names nothing the XSD does not
    assert ("variableSpeedSign", "file") in INPUT_ATTRIBUTES
    assert ("calibrator", "output") in OUTPUT_ATTRIBUTES


def test_outputs_and_inputs_of_an_additional_file(tmp_path):
    add = tmp_path / "sub" / "x.add.xml"
    add.parent.mkdir()
    add.write_text(
        '<additional><!-- a comment -->'
        '<variableSpeedSign id="v" lanes="e_0" file="../defs/v.xml"/>'
        '<calibrator id="c" edge="e" pos="1" file="cal.def.xml" output="cal_out.xml"/>'
        '<inductionLoop id="d" lane="e_0" pos="5" period="1" file="d.xml"/>'
        '<timedEvent type="SaveTLSStates" source="j" dest="tls.xml"/>'
        '<include href="more.add.xml"/>'
        '<rerouter id="r" edges="e" file="old.def.xml"/>'
        '</additional>')
    outputs, inputs = file_references(etree.parse(str(add)).getroot())
    assert [(el.tag, a) for el, a in outputs] == [
        ("calibrator", "output"), ("inductionLoop", "file"), ("timedEvent", "dest")]
    assert [(el.tag, a) for el, a in inputs] == [
        ("variableSpeedSign", "file"), ("calibrator", "file"), ("include", "href"),
        ("rerouter", "file")]  # a file the XSD does not know is left to SUMO to read
    assert resolve_input("../defs/v.xml", add) == str((tmp_path / "defs" / "v.xml").resolve())
    assert resolve_input("/abs/v.xml", add) == "/abs/v.xml"


@pytest.fixture(scope="module")
def vss_run(tmp_path_factory):
    folder = tmp_path_factory.mktemp("vss")
    shutil.copytree(VSS.parent, folder / "vss_file", ignore=shutil.ignore_patterns("loop_b.xml"))
    cfg = folder / "vss_file" / "vss.sumocfg"
    cfg.write_text(cfg.read_text().replace("../../../networks", str(REPO / "networks")))
    run = run_engine(cfg, folder / "run")
    fcd = pd.read_parquet(run.run_dir / "fcd.parquet")
    fcd["edge"] = fcd["vehicle_lane"].str.rsplit("_", n=1).str[0]
    return run, fcd, cfg.parent


def _speeds_on_hw_b(fcd, vid, t0, t1):
    rows = fcd[(fcd["vehicle_id"] == vid) & (fcd["edge"] == "hw_b")
               & fcd["timestep_time"].between(t0, t1)]
    assert len(rows) > 50  # it was under the sign then
    return rows["vehicle_speed"]


def test_a_sign_with_steps_in_its_own_file_runs_and_its_speeds_apply(vss_run):
    run, fcd, _ = vss_run
    assert run.manifest["status"] == "ok"
    assert run.manifest["n_collisions"] == 0
    # the human driver (SUMO's own model) holds exactly the sign's speed: 15 m/s until
    # t = 60 s, 25 m/s from then (defs/vss.def.xml); on hw_a the lane's 30 m/s cap
    h1 = _speeds_on_hw_b(fcd, "h1", 40.0, 59.9)
    assert h1.min() == pytest.approx(15.0, abs=1e-6) and h1.max() == pytest.approx(15.0, abs=1e-6)
    h1 = _speeds_on_hw_b(fcd, "h1", 80.0, 150.0)
    assert h1.min() == pytest.approx(25.0, abs=1e-6) and h1.max() == pytest.approx(25.0, abs=1e-6)
    # the platoon's head cruises at the sign's speed as the engine reads it
    c1 = _speeds_on_hw_b(fcd, "c1", 40.0, 59.9)
    assert c1.max() == pytest.approx(15.0, abs=0.05) and c1.min() > 14.9
    c1 = _speeds_on_hw_b(fcd, "c1", 80.0, 150.0)
    assert c1.max() == pytest.approx(25.0, abs=0.05) and c1.min() > 24.9
    on_a = fcd[(fcd["vehicle_id"] == "h1") & (fcd["edge"] == "hw_a")]["vehicle_speed"]
    assert on_a.max() == pytest.approx(30.0, abs=1e-6)  # the sign is on hw_b only


def test_the_signs_file_stays_an_input_and_the_detector_file_is_redirected(vss_run):
    run, _, user_folder = vss_run
    copy = etree.parse(str(run.run_dir / "user-vss.add.xml")).getroot()
    sign = copy.find("variableSpeedSign")
    assert sign.get("file") == str((user_folder / "defs" / "vss.def.xml").resolve())
    assert copy.find("inductionLoop").get("file") == "loop_b.xml"
    assert (run.run_dir / "loop_b.xml").is_file()
    assert not (user_folder / "loop_b.xml").exists()  # nothing beside the user's files
    outputs = {o["file"] for o in run.manifest["sumo_outputs"]}
    assert "loop_b.xml" in outputs and "vss.def.xml" not in outputs
    loops = etree.parse(str(run.run_dir / "loop_b.xml")).getroot().findall("interval")
    # every vehicle SUMO's FCD shows crossing 1000 m of hw_b_0 (c1-c3 at least)
    fcd = pd.read_parquet(run.run_dir / "fcd.parquet")
    on = fcd[fcd["vehicle_lane"] == "hw_b_0"]
    crossed = {v for v, g in on.groupby("vehicle_id")
               if g["vehicle_pos"].min() < 1000.0 <= g["vehicle_pos"].max()}
    assert {"c1", "c2", "c3"} <= crossed
    assert sum(int(i.get("nVehEntered")) for i in loops) == len(crossed)


def test_a_flow_with_a_late_begin_and_no_end_passes_the_check_and_runs(tmp_path):
    run = run_engine(LATE, tmp_path / "run")
    assert run.manifest["status"] == "ok"
    events = pd.read_csv(run.run_dir / "platoons.csv")
    firsts = events.groupby("vehicle")["time_s"].min()
    # SUMO inserts flow.k at 1 + 2k s (begin 1, period 2, number 4), as plain sumo does
    assert firsts.to_dict() == {"flow.0": 1.0, "flow.1": 3.0, "flow.2": 5.0, "flow.3": 7.0}
    assert run.manifest["vehicles_driven"] == 4
    plain = subprocess.run([sumolib.checkBinary("sumo"), "-c", str(LATE), "--no-step-log",
                            "--tripinfo-output", str(tmp_path / "trips.xml"),
                            "--tripinfo-output.write-unfinished"],
                           capture_output=True, text=True, cwd=tmp_path, timeout=60)
    assert plain.returncode == 0, plain.stderr
    departs = sorted(float(t.get("depart")) for t in
                     etree.parse(str(tmp_path / "trips.xml")).getroot().iter("tripinfo"))
    assert departs == [1.0, 3.0, 5.0, 7.0]


def test_the_same_flow_in_a_configuration_without_an_end_loads(tmp_path):
    folder = tmp_path / "late_flow"
    shutil.copytree(LATE.parent, folder)
    cfg = folder / "late_flow.sumocfg"
    text = cfg.read_text().replace("../../../networks", str(REPO / "networks"))
    cfg.write_text(text.replace('<end value="60"/>', ""))
    scenario = load_sumocfg(cfg)  # SUMO's check included
    assert scenario.duration_s == 3600.0
    assert scenario.description.startswith("the configuration has no end")


def test_a_configuration_without_an_end_stops_when_sumos_demand_is_exhausted(tmp_path):
    """tests/data/limits without its end: the plan runs up to an hour, the engine stops at
    the step after which SUMO expects no vehicle, and says so. The three CAVs drive from
    280-300 m to the end of the 3 km road, 900 m at 30 m/s then 1,800 m at 20: the head
    about 120 s, the last a few seconds more."""
    from sumo_platoon.sumo.engine import Engine, RunOptions

    folder = built_network(tmp_path, "limits")
    cfg = folder / "limits.sumocfg"
    cfg.write_text(cfg.read_text().replace('<end value="90"/>', ""))
    scenario = load_sumocfg(cfg)
    result = Engine(scenario, tmp_path / "run", RunOptions(compute_moe=False)).run()
    m = result.manifest
    assert m["status"] == "ok", m.get("reason")
    ended = [w for w in m["warnings"] if w.startswith("SUMO's demand ended at t = ")]
    assert len(ended) == 1 and ended[0].endswith("s, before the planned 36000 steps")
    t_end = float(ended[0].split("t = ")[1].split(" s")[0])
    assert 120.0 < t_end < 130.0
    # the steps done end there: one per 0.1 s up to the step after the last arrival
    assert m["steps"] == round(t_end / 0.1) and m["steps_planned"] == 36000
    assert m["simulated_s"] == pytest.approx(t_end, abs=1e-9)
    # SUMO's own statistics at its close: every vehicle arrived, none left on the road
    assert m["sumo_counts"]["arrived"] == 3 and m["sumo_counts"]["running"] == 0


def test_the_check_still_passes_on_sumos_own_refusals(tmp_path):
    folder = tmp_path / "late_flow"
    shutil.copytree(LATE.parent, folder)
    cfg = folder / "late_flow.sumocfg"
    cfg.write_text(cfg.read_text().replace("../../../networks", str(REPO / "networks")))
    routes = folder / "late_flow.rou.xml"
    routes.write_text(routes.read_text().replace('begin="1" number="4"', 'begin="1" end="30" number="4"'))
    with pytest.raises(ScenarioError) as err:
        load_sumocfg(cfg)
    assert "SUMO rejects the configuration" in str(err.value)
    assert "at most one of 'end' and 'number' are allowed in flow 'flow'" in str(err.value)
