"""A user's sumocfg runs as SUMO would run it (issue 12): sumo/options.py.

The configuration under tests/data/sumocfg_options/ has its own additional file (the route
the vehicles use lives there, plus an E1 detector and an edgeData of the user's), outputs
(FCD, tripinfo, summary, emissions), begin 10 / end 30, seed 5 and collision.action
teleport. SUMO itself runs the plan (plain ``sumo``, no platoon engine): every output lands
in the run folder, nothing beside the user's files, begin/end are SUMO's, and run.sumocfg
replays the run from its folder.
"""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import pytest
import sumolib
from lxml import etree

from sumo_platoon.errors import ScenarioError
from sumo_platoon.outputs.fcd import read_fcd
from sumo_platoon.run_files import RunFiles
from sumo_platoon.scenario.model import OutputSpec, Scenario
from sumo_platoon.scenario.option_catalog import parse_sumo_args, read_config_options
from sumo_platoon.sumo.options import (
    dry_check_config,
    plan_sumo_run,
    sumo_dry_check,
    write_run_files,
)

DATA = Path(__file__).resolve().parent / "data" / "sumocfg_options"
NET = Path(__file__).resolve().parent.parent / "networks" / "short.net.xml"


@pytest.fixture()
def user_dir(tmp_path) -> Path:
    """A copy of the user's folder (the net by absolute path), so that a stray output shows."""
    d = tmp_path / "user"
    shutil.copytree(DATA, d)
    cfg = d / "user.sumocfg"
    cfg.write_text(cfg.read_text().replace("../../../networks/short.net.xml", str(NET)))
    return d


def _scenario(cfg: Path, **kw) -> Scenario:
    base = {"name": "u", "source": cfg, "network": NET, "sumocfg": cfg, "duration_s": 20.0,
            "outputs": OutputSpec(fcd=True, fcd_format="xml")}
    base.update(kw)
    return Scenario(**base)


def _project_detectors(files: RunFiles) -> Path:
    add = files.staged("detectors.add.xml")
    add.write_text('<additional><inductionLoop id="e1_800" lane="short_a_0" pos="800" '
                   'period="10" file="e1_800.xml"/></additional>\n')
    return add


def _plan(tmp_path, user_dir, **kw):
    files = RunFiles(tmp_path / "run")
    files.prepare()
    add = _project_detectors(files)
    return files, plan_sumo_run(_scenario(user_dir / "user.sumocfg", **kw), files, None, add)


def _opts(plan) -> dict[str, str]:
    return dict(plan.options)


def test_the_cfg_is_read_with_sumos_option_names():
    names = dict(read_config_options(DATA / "user.sumocfg"))
    assert names["additional-files"] == "user.add.xml" and names["seed"] == "5"
    assert parse_sumo_args(["-a", "x.xml", "--no-step-log", "--seed=7", "--time-to-teleport", "-1"]) == [
        ("additional-files", "x.xml"), ("no-step-log", "true"), ("seed", "7"), ("time-to-teleport", "-1")]


@pytest.mark.parametrize(("args", "says"), [
    (["--sed", "7"], "did you mean '--seed'"),
    (["--seed", "seven"], "expected an integer"),
    (["--seed"], "no value given"),
    (["-c", "x.sumocfg"], "something else"),
    (["tripinfo.xml"], "expected an option"),
])
def test_bad_sumo_args_are_refused_naming_the_entry(args, says):
    with pytest.raises(ScenarioError, match=says) as err:
        parse_sumo_args(args, file="s.toml")
    assert "s.toml: sumo_args[0]" in str(err.value)


def test_project_detectors_are_appended_to_the_users_additional_files(tmp_path, user_dir):
    files, plan = _plan(tmp_path, user_dir)
    adds = _opts(plan)["additional-files"].split(",")
    # the user's file first (a copy whose outputs point into the run folder), then ours
    assert [Path(a).name for a in adds] == ["user-user.add.xml", "detectors.add.xml"]
    copy = dict(plan.copies)["user-user.add.xml"]
    assert 'id="routeRight"' in copy and 'file="user_e1.xml"' in copy


def test_every_output_is_redirected_and_listed(tmp_path, user_dir):
    files, plan = _plan(tmp_path, user_dir)
    opts = _opts(plan)
    for option, name in [("tripinfo-output", "trips.xml"), ("summary-output", "summary.xml"),
                         ("emission-output", "emissions.xml"), ("fcd-output", "fcd.xml"),
                         ("log", "sumo.log")]:
        assert opts[option] == str(files.staged(name)), option
    listed = {o.name: o for o in plan.outputs}
    assert {"trips.xml", "summary.xml", "emissions.xml", "fcd.xml", "sumo.log", "user_e1.xml",
            "user_edges.xml"} <= set(listed)
    assert listed["fcd.xml"].requested == str(user_dir / "myfcd.xml")
    text = " | ".join(plan.warnings)
    for option in ("tripinfo-output", "summary-output", "emission-output", "fcd-output"):
        assert f"{option} '" in text and "run folder" in text
    # the user's FCD attributes would be kept; the project's (odometer) are added
    assert "odometer" in opts["fcd-output.attributes"]


def test_begin_end_seed_collision_and_step_method(tmp_path, user_dir):
    _, plan = _plan(tmp_path, user_dir)
    opts = _opts(plan)
    assert (plan.begin_s, plan.end_s) == (10.0, 30.0) and opts["begin"] == "10"
    assert plan.seed == 5 and opts["seed"] == "5"  # the cfg's seed, honoured
    assert opts["collision.action"] == "teleport"
    notes = " | ".join(plan.notes)
    assert "collision.action teleport (sumocfg): honoured" in notes
    assert "step-method.ballistic (SUMO's default is Euler)" in notes
    assert not any("collision.action" in w for w in plan.warnings)
    _, seeded = _plan(tmp_path / "b", user_dir, seed=7)
    assert seeded.seed == 7 and "seed '5' (sumocfg) overridden by '7'" in " | ".join(seeded.warnings)


def test_a_cfg_without_end_is_stated(tmp_path, user_dir):
    cfg = user_dir / "user.sumocfg"
    cfg.write_text(cfg.read_text().replace('<end value="30"/>', ""))
    _, plan = _plan(tmp_path, user_dir)
    assert plan.end_s == 30.0  # begin + duration_s
    assert any("end: the sumocfg sets none" in n for n in plan.notes)


def test_a_step_length_that_contradicts_the_scenario_is_overridden_with_a_warning(tmp_path, user_dir):
    _, plan = _plan(tmp_path, user_dir, step_s=0.05)
    assert _opts(plan)["step-length"] == "0.05"
    assert any(w.startswith("step-length '0.1' (sumocfg) overridden by '0.05'") for w in plan.warnings)


def _listing(folder: Path) -> dict[str, int]:
    return {str(p.relative_to(folder)): p.stat().st_mtime_ns for p in folder.rglob("*")}


def test_sumo_runs_the_plan_everything_lands_in_the_run_folder_and_replays(tmp_path, user_dir):
    files, plan = _plan(tmp_path, user_dir)
    before = _listing(user_dir)
    config = write_run_files(plan)
    proc = subprocess.run([sumolib.checkBinary("sumo"), "-c", str(config)], capture_output=True,
                          text=True, timeout=60, cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    assert _listing(user_dir) == before  # nothing written beside the user's files
    published = files.publish()
    for name in ("trips.xml", "summary.xml", "emissions.xml", "fcd.xml", "user_e1.xml",
                 "user_edges.xml", "e1_800.xml", "sumo.log", "run.sumocfg"):
        assert name in published, name
    # begin and end: from the sumocfg's begin (10 s) to its end (30 s), the end step
    # included as in the engine's FCD (t = begin .. end), so run.sumocfg ends one step later
    steps = [float(s.get("time")) for s in etree.parse(str(files.final("summary.xml"))).getroot()]
    assert steps[0] == 10.0 and steps[-1] == pytest.approx(30.0) and len(steps) == 201
    trips = etree.parse(str(files.final("trips.xml"))).getroot().findall("tripinfo")
    assert trips and all(float(t.get("depart")) >= 10.0 for t in trips)  # the cfg's routes ran
    # the XML FCD is what SUMO's own Python tools read
    fcd_rows = list(sumolib.xml.parse_fast(str(files.final("fcd.xml")), "vehicle", ["id", "x", "odometer"]))
    assert len(fcd_rows) == len(read_fcd(files.final("fcd.xml"))) > 0
    # replay from the run folder with SUMO's own tool
    replay = subprocess.run([sumolib.checkBinary("sumo"), "-c", str(files.final("run.sumocfg")),
                             "--output-prefix", "replay-"], capture_output=True, text=True,
                            timeout=60, cwd=tmp_path)
    assert replay.returncode == 0, replay.stderr
    again = etree.parse(str(files.run_dir / "replay-trips.xml")).getroot().findall("tripinfo")
    assert [t.get("arrival") for t in again] == [t.get("arrival") for t in trips]
    assert plan.final_command[-1] == str(files.run_dir / "run.sumocfg")


def test_dry_check_writes_nothing_and_reports_sumos_refusal(tmp_path, user_dir, monkeypatch):
    monkeypatch.chdir(tmp_path)
    before = _listing(tmp_path)
    assert sumo_dry_check(_scenario(user_dir / "user.sumocfg")) is None
    bad = sumo_dry_check(_scenario(user_dir / "user.sumocfg", sumo_args=("--collision.action", "explode")))
    assert bad is not None and "explode" in bad
    assert _listing(tmp_path) == before  # no myfcd.xml, trips.xml, user_e1.xml anywhere


def test_dry_check_of_a_bare_sumocfg_writes_nothing_beside_it(tmp_path, user_dir, monkeypatch):
    # what the sumocfg loader's "does SUMO load it" check can call instead of
    # sumo -c FILE --end BEGIN, which leaves a one-step myfcd.xml, trips.xml, user_e1.xml
    monkeypatch.chdir(tmp_path)
    before = _listing(tmp_path)
    assert dry_check_config(user_dir / "user.sumocfg") is None
    assert _listing(tmp_path) == before
    rou = user_dir / "user.rou.xml"
    rou.write_text(rou.read_text().replace('route="routeRight"', 'route="nowhere"'))
    before = _listing(tmp_path)
    message = dry_check_config(user_dir / "user.sumocfg")
    assert message is not None and "nowhere" in message
    assert _listing(tmp_path) == before


def test_the_users_fcd_is_redirected_too_when_the_project_writes_none(tmp_path, user_dir):
    _, plan = _plan(tmp_path, user_dir, outputs=OutputSpec(fcd=False))
    assert _opts(plan)["fcd-output"] == str(tmp_path / "run" / ".incomplete" / "myfcd.xml")


def test_an_engine_run_folder_replays_with_sumo(tmp_path):
    from conftest import SCENARIOS, run_engine

    run = run_engine(SCENARIOS / "scenario2-hybrid.toml", tmp_path / "run",
                     overrides=["duration_s=5", "seed=3", "outputs.fcd_format=xml"])
    m = run.manifest
    assert m["sumo_command"] == ["sumo", "-c", str(run.run_dir / "run.sumocfg")]  # final paths
    assert "run.sumocfg" in m["files"] and ".incomplete" not in " ".join(m["sumo_command"])
    assert m["seed"] == 3 and m["scenario"]["seed"] == 3 and (m["begin_s"], m["end_s"]) == (0.0, 5.0)
    assert {o["file"] for o in m["sumo_outputs"]} >= {"fcd.xml", "sumo.log"}
    replay = subprocess.run([sumolib.checkBinary("sumo"), "-c", str(run.run_dir / "run.sumocfg"),
                             "--output-prefix", "replay-"], capture_output=True, text=True,
                            timeout=60, cwd=tmp_path)
    assert replay.returncode == 0, replay.stderr
    ran, again = read_fcd(run.run_dir / "fcd.xml"), read_fcd(run.run_dir / "replay-fcd.xml")
    # the same scene: vehicles, times, start positions (SUMO then drives them itself)
    assert set(ran["vehicle"]) == set(again["vehicle"])
    assert ran["time_s"].max() == again["time_s"].max() == pytest.approx(5.0)
    first = ran[ran["time_s"] == 0].set_index("vehicle")["x_m"]
    assert (again[again["time_s"] == 0].set_index("vehicle")["x_m"] - first).abs().max() < 1e-6
