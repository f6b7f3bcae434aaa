"""Nothing escapes the run folder, nothing stale is reused, numbers bounded (issue 25).

Each case through the real command line (``python -m sumo_platoon`` in a subprocess: libsumo
runs one simulation per process) on real files: the shipped user sumocfg example and the
corridor. For every run, every file that appeared anywhere in the scratch folder outside
the run folder is listed: the cases assert it is none. The table in docs/robustness.md
("Escapes, links, stale points") is generated from ``ROWS`` here:

    SUMO_PLATOON_REGENERATE_DOCS=1 python -m pytest tests/test_robustness_escapes.py
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest
from conftest import check_doc_block, run_cli, run_python

ROOT = Path(__file__).resolve().parent.parent
DOCS = ROOT / "docs" / "robustness.md"
_START, _END = "<!-- escapes-table:start -->", "<!-- escapes-table:end -->"
EXAMPLE = ROOT / "scenarios" / "user_sumocfg_example"
ROWS: dict[str, tuple[str, str, int, str]] = {}  # id -> (case, command, exit, message)
CORRIDOR = """name = "esc"
network = "corridor.net.xml"
start_position_m = 500.0
duration_s = 5.0

[[platoon]]
preset = "hybrid-5.2"

[leader]
kind = "profile"
profile = { name = "scenario2" }
"""


def _env() -> dict[str, str]:
    env = dict(os.environ)
    env["PYTHONPATH"] = str(ROOT) + os.pathsep + env.get("PYTHONPATH", "")
    return env


def cli(cwd: Path, *argv: str, code: str | None = None) -> tuple[int, str]:
    """``sumo-platoon ARGV`` in ``cwd`` (or the Python ``code`` there, as ``python -c CODE
    ARGV`` runs it, in a process forked from conftest's warm server: what it patches is
    looked up at run time); (exit, stderr)."""
    if code is None:
        proc = run_cli(list(argv), timeout_s=300, cwd=cwd)
        return proc.returncode, proc.stderr
    proc = run_python(f"import os, sys\nos.chdir({str(cwd)!r})\nsys.argv[1:] = {list(argv)!r}\n"
                      + code, timeout_s=300)
    return proc.returncode, proc.stderr


def files(root: Path) -> set[str]:
    return {str(p.relative_to(root)) for p in root.rglob("*") if p.is_file()}


def outside(root: Path, before: set[str], *run_dirs: str) -> list[str]:
    """Files new under ``root`` that are not inside one of ``run_dirs``."""
    return sorted(f for f in files(root) - before
                  if not any(f == d or f.startswith(d.rstrip("/") + "/") for d in run_dirs))


def last_line(err: str) -> str:
    lines = [ln for ln in err.strip().splitlines() if not ln.startswith(("warning: ", "note: "))]
    return lines[-1] if lines else ""


def record(key: str, case: str, command: str, code: int, message: str, ws: Path) -> None:
    ROWS[key] = (case, command, code, message.replace(str(ws) + "/", "").replace(str(ws), "."))


@pytest.fixture()
def ws(tmp_path) -> Path:
    """cfg/ holds the example sumocfg's network and routes; cwd/ is where the user stands."""
    cfg = tmp_path / "cfg"
    cfg.mkdir()
    for name in ("example.net.xml", "example.rou.xml"):
        shutil.copy(EXAMPLE / name, cfg)
    (tmp_path / "cwd").mkdir()
    shutil.copy(ROOT / "networks" / "corridor.net.xml", tmp_path / "cwd")
    (tmp_path / "cwd" / "esc.toml").write_text(CORRIDOR)
    return tmp_path


def sumocfg(ws: Path, inputs: str = "", outputs: str = "", end: float = 10.0) -> Path:
    path = ws / "cfg" / "x.sumocfg"
    path.write_text(
        "<configuration>\n"
        f' <input><net-file value="example.net.xml"/><route-files value="example.rou.xml"/>{inputs}</input>\n'
        f" <output>{outputs}</output>\n"
        f' <time><begin value="0"/><end value="{end:g}"/><step-length value="0.1"/></time>\n'
        "</configuration>\n")
    return path


def with_ssm_vtype(ws: Path, extra: str = "") -> None:
    rou = ws / "cfg" / "example.rou.xml"
    rou.write_text(rou.read_text().replace(
        '<vType id="car" vClass="passenger"/>',
        f'<vType id="car" vClass="passenger"><param key="has.ssm.device" value="true"/>{extra}</vType>'))


def run_ok(ws: Path, *argv: str) -> tuple[Path, dict, str]:
    before = files(ws)
    code, err = cli(ws / "cwd", "run", *argv, "--out", "run", "--quiet")
    run = ws / "cwd" / "run"
    assert code == 0, err
    assert outside(ws, before, "cwd/run") == []
    m = json.loads((run / "manifest.json").read_text())
    assert m["status"] == "ok", m.get("reason")
    assert (run / "moe.csv").is_file() and (run / "fcd.parquet").is_file()
    return run, m, err


def refused(ws: Path, *argv: str) -> tuple[int, str]:
    before = files(ws)
    code, err = cli(ws / "cwd", "run", *argv, "--out", "run", "--quiet")
    assert code == 2, err
    assert "Traceback" not in err
    line = last_line(err)
    assert line.startswith("sumo-platoon run: error: "), err
    assert sorted(files(ws) - before) == []  # no run folder, no file anywhere
    return code, line


# --- item 1: every output in the run folder ------------------------------------------------

def test_output_prefix_with_a_folder_in_a_sumocfg_is_refused_naming_it(ws):
    sumocfg(ws, outputs='<output-prefix value="../../"/><tripinfo-output value="trips.xml"/>')
    code, line = refused(ws, "../cfg/x.sumocfg")
    assert "output-prefix '../../' (sumocfg) names a folder" in line and "x.sumocfg" in line
    record("prefix", "`<output-prefix value=\"../../\"/>` in the sumocfg",
           "run ../cfg/x.sumocfg --out run", code, line, ws)


def test_output_prefix_in_sumo_args_is_refused_naming_it(ws, tmp_path):
    target = tmp_path / "elsewhere"
    code, line = refused(ws, "esc.toml", "--set", f'sumo_args=["--output-prefix", "{target}/"]')
    assert "output-prefix" in line and "(sumo_args) names a folder" in line and "esc.toml" in line
    assert not target.exists()
    record("prefix args", "`sumo_args = [\"--output-prefix\", \"/any/dir/\"]`",
           "run esc.toml --set sumo_args=[...]", code, line.replace(str(target), "/any/dir"), ws)


def test_prefix_and_suffix_apply_to_the_users_outputs_inside_the_run_folder(ws):
    sumocfg(ws, outputs='<output-prefix value="x_"/><output-suffix value=".bak"/>'
                        '<tripinfo-output value="trips.xml"/>')
    run, m, err = run_ok(ws, "../cfg/x.sumocfg")
    assert (run / "x_trips.bak.xml").is_file()
    assert {"sumo.log", "engine_log.csv", "platoons.csv"} <= set(m["files"])  # the engine's names
    assert "output-prefix 'x_' (sumocfg) applied by the run" in err
    record("affixes", "`output-prefix x_` with `output-suffix .bak`", "run ../cfg/x.sumocfg --out run",
           0, "ok: x_trips.bak.xml, fcd.parquet, moe.csv in run", ws)


def test_save_state_times_without_files_write_into_the_run_folder(ws):
    sumocfg(ws, outputs='<save-state.times value="5"/>')
    run, m, _ = run_ok(ws, "../cfg/x.sumocfg")
    assert (run / "state_5.000.xml.gz").is_file(), m["files"]
    record("save-state", "`<save-state.times value=\"5\"/>` without `save-state.files`",
           "run ../cfg/x.sumocfg --out run", 0, "ok: state_5.000.xml.gz in run", ws)


def test_a_vtypes_ssm_device_writes_into_the_run_folder(ws):
    with_ssm_vtype(ws)
    sumocfg(ws)
    run, m, _ = run_ok(ws, "../cfg/x.sumocfg")
    text = (run / "ssm_devices.xml").read_text()
    assert "<SSMLog" in text and text.rstrip().endswith("</SSMLog>")  # the devices' one file
    assert not any(n.startswith("ssm_cars") for n in m["files"])
    record("ssm device", "a vType `<param key=\"has.ssm.device\" value=\"true\"/>`",
           "run ../cfg/x.sumocfg --out run", 0, "ok: one ssm_devices.xml in run (SUMO: ssm_<vehicle>.xml "
           "in the working directory)", ws)


def test_a_vtypes_own_ssm_file_is_refused_naming_the_file_and_key(ws):
    with_ssm_vtype(ws, f'<param key="device.ssm.file" value="{ws}/vt_ssm.xml"/>')
    sumocfg(ws)
    code, line = refused(ws, "../cfg/x.sumocfg")
    assert "example.rou.xml: device.ssm.file: <vType id='car'>" in line
    record("ssm param", "a vType `<param key=\"device.ssm.file\" value=\"/abs/x.xml\"/>`",
           "run ../cfg/x.sumocfg --out run", code, line, ws)


def test_a_calibrators_absolute_output_lands_in_the_run_folder(ws):
    (ws / "cfg" / "cal.add.xml").write_text(
        f'<additional>\n    <calibrator id="cal" edge="road" pos="10" output="{ws}/cal_abs.xml"/>\n'
        "</additional>\n")
    sumocfg(ws, inputs='<additional-files value="cal.add.xml"/>')
    run, m, _ = run_ok(ws, "../cfg/x.sumocfg")
    assert (run / "cal_abs.xml").is_file() and not (ws / "cal_abs.xml").exists()
    record("calibrator", "`<calibrator ... output=\"/abs/x.xml\">`", "run ../cfg/x.sumocfg --out run",
           0, "ok: cal_abs.xml in run (the copy names it by path: SUMO resolves a calibrator's "
           "output against the working directory)", ws)


def test_the_check_of_a_refused_configuration_writes_nothing(ws):
    (ws / "cfg" / "cal.add.xml").write_text(
        f'<additional>\n    <calibrator id="cal" edge="road" pos="10" output="{ws}/cal_abs.xml"/>\n'
        "</additional>\n")
    sumocfg(ws, inputs='<additional-files value="cal.add.xml"/>',
            outputs='<collision.action value="explode"/>')
    before = files(ws)
    code, err = cli(ws / "cwd", "run", "../cfg/x.sumocfg", "--out", "run", "--quiet")
    assert code == 2, err
    assert sorted(files(ws) - before) == []


def test_detectors_in_an_included_file_write_into_the_run_folder(ws):
    (ws / "cfg" / "inc.add.xml").write_text('<additional>\n    <include href="sub/det.xml"/>\n</additional>\n')
    (ws / "cfg" / "sub").mkdir()
    (ws / "cfg" / "sub" / "det.xml").write_text(
        '<additional>\n    <inductionLoop id="d1" lane="road_0" pos="50" period="5" file="d1.xml"/>\n'
        f'    <edgeData id="ed" file="{ws}/ed_abs.xml"/>\n</additional>\n')
    sumocfg(ws, inputs='<additional-files value="inc.add.xml"/>')
    run, m, _ = run_ok(ws, "../cfg/x.sumocfg")
    assert {"d1.xml", "ed_abs.xml", "user-inc.add.xml", "user-det.xml"} <= set(m["files"])
    assert '<include href="user-det.xml"/>' in (run / "user-inc.add.xml").read_text()
    record("include", "detectors in a file pulled in by `<include href=\"sub/det.xml\">`",
           "run ../cfg/x.sumocfg --out run", 0, "ok: d1.xml, ed_abs.xml in run (the included file "
           "copied too)", ws)


def test_user_outputs_named_like_the_engines_files_are_renamed(ws):
    (ws / "cfg" / "ed.add.xml").write_text(
        '<additional>\n    <edgeData id="ed" file="platoons.csv" period="5"/>\n</additional>\n')
    sumocfg(ws, inputs='<additional-files value="ed.add.xml"/>',
            outputs='<tripinfo-output value="platoon_measures.json"/>')
    run, m, err = run_ok(ws, "../cfg/x.sumocfg")
    assert pd.read_csv(run / "platoons.csv").columns[0] == "time_s"  # the engine's
    json.loads((run / "platoon_measures.json").read_text())  # the engine's, JSON
    assert (run / "tripinfo-output-platoon_measures.json").read_text().lstrip().startswith("<")
    assert (run / "edgeData-ed-file-platoons.csv").is_file()
    assert "renamed: the engine writes a file of the name it asked for" in err
    record("engine names", "`<edgeData file=\"platoons.csv\">`, `tripinfo-output = "
           "platoon_measures.json`", "run ../cfg/x.sumocfg --out run", 0,
           "ok: edgeData-ed-file-platoons.csv, tripinfo-output-platoon_measures.json beside the "
           "engine's own", ws)


STRAY = """import sys
from sumo_platoon.sumo import options
options._stage_sumo_defaults = lambda m, scenario, stage: None  # an output the plan misses
from sumo_platoon.cli.main import main
sys.exit(main(sys.argv[1:]))
"""


def test_a_file_written_outside_the_run_folder_fails_the_run_naming_it(ws):
    with_ssm_vtype(ws)
    sumocfg(ws)
    code, err = cli(ws / "cwd", "run", "../cfg/x.sumocfg", "--out", "run", "--quiet", code=STRAY)
    assert code == 1, err
    m = json.loads((ws / "cwd" / "run" / "manifest.json").read_text())
    assert m["status"] == "failed"
    assert f"wrote outside the run folder: {ws}/cwd/ssm_cars.0.xml" in m["reason"]
    assert sorted(Path(p).name for p in m["stray_files"]) == [
        "ssm_cars.0.xml", "ssm_cars.1.xml", "ssm_cars.2.xml"]
    line = next(ln for ln in err.splitlines() if "FAILED" in ln)
    record("stray", "an output the plan misses (the SSM default removed from the plan)",
           "run ../cfg/x.sumocfg --out run", code,
           line.replace(f"{ws}/", "").split(" and ")[0].split(", cwd/ssm_cars.2")[0] + " ...", ws)


def test_the_scan_sees_new_and_changed_files_only(tmp_path):
    from sumo_platoon.sumo import strays

    (tmp_path / "keep.txt").write_text("a")
    (tmp_path / "edit.txt").write_text("a")
    before = strays.snapshot([tmp_path])
    assert strays.strays(before) == []
    (tmp_path / "new.xml").write_text("<a/>")
    (tmp_path / ".lock").write_text("")  # the tool's dot files are not strays
    (tmp_path / "sub").mkdir()
    os.utime(tmp_path / "edit.txt", ns=(1, 1))
    assert [p.name for p in strays.strays(before)] == ["edit.txt", "new.xml"]


# --- item 2: run folders through symlinks ------------------------------------------------

SLOW = ("--set", "duration_s=3000", "--set", 'leader.profile={name="constant", speed=2.0}')


def corridor_run(cwd: Path, out: str, *extra: str) -> tuple[int, str]:
    return cli(cwd, "run", "esc.toml", "--out", out, "--quiet", *extra)


def test_out_a_link_to_an_earlier_run_replaces_the_run_and_keeps_the_link(ws):
    cwd = ws / "cwd"
    assert corridor_run(cwd, "run")[0] == 0
    (cwd / "run" / "notes.txt").write_text("mine\n")
    (cwd / "LINK").symlink_to("run")
    for duration in (6, 7):  # a second rerun through the link works as well
        code, err = corridor_run(cwd, "LINK", "--set", f"duration_s={duration}")
        assert code == 0, err
        assert (cwd / "LINK").is_symlink() and os.readlink(cwd / "LINK") == "run"
        m = json.loads((cwd / "run" / "manifest.json").read_text())
        assert m["status"] == "ok" and m["steps"] == duration * 10
        assert (cwd / "run" / "notes.txt").read_text() == "mine\n"
    assert sorted(p.name for p in cwd.iterdir()) == ["LINK", "corridor.net.xml", "esc.toml", "run"]
    assert not [n for n in os.listdir(cwd / "run") if ".previous-run" in n]
    record("link", "`--out LINK`, LINK a symlink to an earlier run (holding the user's notes.txt)",
           "run esc.toml --out LINK", 0, "ok: the run replaced in run, LINK still a link to it, "
           "notes.txt kept", ws)


def test_run_and_a_link_to_it_at_once_share_one_lock(ws):
    cwd = ws / "cwd"
    (cwd / "LINK").symlink_to("run")
    first = subprocess.Popen([sys.executable, "-m", "sumo_platoon", "run", "esc.toml", "--out",
                              "run", "--quiet", *SLOW], cwd=cwd, env=_env(),
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        deadline = time.monotonic() + 60
        while not list(cwd.glob(".run.build-*/.incomplete/fcd.parquet")):
            assert first.poll() is None and time.monotonic() < deadline
            time.sleep(0.05)
        code, err = corridor_run(cwd, "LINK")
        assert code == 2, err
        line = last_line(err)
        assert line.startswith("sumo-platoon run: error: LINK: another run is writing into this "
                               f"folder (process {first.pid} on"), line
    finally:
        first.kill()
        first.communicate()
    record("link at once", "`run --out RUN` and `run --out LINK` (LINK -> RUN) at once",
           "run esc.toml --out LINK", code, line.split(" (process")[0] + " (process <pid> ...)", ws)


def test_out_a_link_to_an_empty_folder_runs_into_the_folder(ws):
    cwd = ws / "cwd"
    (cwd / "empty").mkdir()
    (cwd / "LE").symlink_to("empty")
    code, err = corridor_run(cwd, "LE")
    assert code == 0, err
    assert (cwd / "LE").is_symlink() and (cwd / "empty" / "manifest.json").is_file()
    record("link empty", "`--out LE`, LE a symlink to an empty folder", "run esc.toml --out LE", 0,
           "ok: the run in the folder, LE still a link to it", ws)


def test_out_dot_is_refused_in_one_line(ws):
    empty = ws / "cwd" / "e"
    empty.mkdir()
    shutil.copy(ws / "cwd" / "esc.toml", empty)
    shutil.copy(ws / "cwd" / "corridor.net.xml", empty)
    before = files(ws)
    code, err = corridor_run(empty, ".")
    assert code == 2, err
    line = last_line(err)
    assert "is the working directory or holds it" in line and "--out run" in line
    assert files(ws) == before
    record("dot", "`--out .` in a folder holding only the scenario", "run esc.toml --out .", code,
           line, ws)


def test_out_through_dot_dot_is_the_folder_itself(ws):
    cwd = ws / "cwd"
    assert corridor_run(cwd, "run")[0] == 0
    (cwd / "run" / "sub").mkdir()
    code, err = corridor_run(cwd, "run/sub/..", "--set", "duration_s=6")
    assert code == 0, err
    assert json.loads((cwd / "run" / "manifest.json").read_text())["steps"] == 60
    assert (cwd / "run" / "sub").is_dir()  # the user's folder carried over, nothing hidden
    assert sorted(p.name for p in cwd.iterdir()) == ["corridor.net.xml", "esc.toml", "run"]
    record("dotdot", "`--out run/sub/..`", "run esc.toml --out run/sub/..", 0,
           "ok: the run in run (the user's sub/ kept)", ws)


def test_reruns_pile_up_no_previous_run_files(ws):
    cwd = ws / "cwd"
    assert corridor_run(cwd, "run")[0] == 0
    # what earlier versions left: the engine's own files carried over, once per rerun
    for name in ("platoon_episodes.csv.previous-run", "platoon_episodes.csv.previous-run.previous-run",
                 "platoon_measures.json.previous-run-2"):
        (cwd / "run" / name).write_text("old\n")
    (cwd / "run" / "notes.txt.previous-run").write_text("the user's\n")
    for _ in range(2):
        code, err = corridor_run(cwd, "run")
        assert code == 0, err
    names = sorted(os.listdir(cwd / "run"))
    assert [n for n in names if "previous-run" in n] == ["notes.txt.previous-run"], names
    assert "platoon_episodes.csv" in names


def test_a_comma_in_the_folder_name_is_refused_before_anything_is_made(ws):
    before = files(ws)
    code, err = corridor_run(ws / "cwd", "a,b")
    assert code == 2, err
    line = last_line(err)
    assert "a,b: the run folder's path has a comma" in line
    assert files(ws) == before and not (ws / "cwd" / "a,b").exists()
    record("comma", "a comma in the folder name", "run esc.toml --out a,b", code, line, ws)


# --- item 3: sweeps keyed by content ------------------------------------------------------

def sweep(cwd: Path, name: str, grid: str, backend: str = "reference", *extra: str) -> tuple[int, str]:
    (cwd / f"{name}.toml").write_text(f'base = "esc.toml"\nbackend = "{backend}"\n[grid]\n{grid}\n')
    return cli(cwd, "sweep", f"{name}.toml", "--out", "out", "--no-plots", *extra)


def results(cwd: Path) -> pd.DataFrame:
    return pd.read_csv(cwd / "out" / "results.csv")


@pytest.mark.parametrize("what", ["base", "network"])
def test_a_resumed_sweep_whose_inputs_changed_computes_again_and_says_so(ws, what):
    cwd = ws / "cwd"
    code, err = sweep(cwd, "s", '"platoon.n" = [3, 4]')
    assert code == 0, err
    first = results(cwd)
    code, err = sweep(cwd, "s", '"platoon.n" = [3, 4]')
    assert code == 0 and "2 ok (2 from before)" in err, err  # unchanged: reused
    if what == "base":
        toml = cwd / "esc.toml"
        toml.write_text(toml.read_text().replace("duration_s = 5.0", "duration_s = 6.0"))
    else:  # the same network, other bytes: what the point computes may differ, so it runs again
        net = cwd / "corridor.net.xml"
        net.write_text(net.read_text() + "<!-- edited -->\n")
    code, err = sweep(cwd, "s", '"platoon.n" = [3, 4]')
    assert code == 0, err
    assert "2 ok (0 from before)" in err, err
    changed = "the scenario (esc.toml)" if what == "base" else "network (corridor.net.xml)"
    assert f"2 point(s) that had finished here are computed again: their inputs changed since: {changed}" in err
    again = results(cwd)
    assert set(again["point_id"]).isdisjoint(first["point_id"])
    if what == "base":
        for run_dir in again["run_dir"]:  # the new numbers: 6 s runs, not the 5 s ones
            assert json.loads((cwd / run_dir / "manifest.json").read_text())["duration_s"] == 6.0
        line = next(ln for ln in err.splitlines() if "computed again" in ln)
        record("resume", "a sweep resumed after `duration_s` in its base was edited",
               "sweep s.toml --out out", code, line, ws)


def test_repeated_grid_values_are_one_point(ws):
    cwd = ws / "cwd"
    code, err = sweep(cwd, "s", '"platoon.n" = [3, 3, 4]', "sumo", "--jobs", "2")
    assert code == 0, err
    table = results(cwd)
    assert sorted(table["platoon.n"]) == [3, 4] and (table["status"] == "ok").all()
    assert "grid.platoon.n: 3 given more than once: one point each" in err
    assert "2 ok (0 from before), 0 failed, of 2 points" in err
    record("repeated", "a grid with a repeated value (`platoon.n = [3, 3, 4]`, `--jobs 2`)",
           "sweep s.toml --out out --jobs 2", code,
           "note: grid.platoon.n: 3 given more than once: one point each / "
           "sweep s: 2 ok (0 from before), 0 failed, of 2 points ...", ws)


def test_another_sweep_into_a_filled_folder_is_refused(ws):
    cwd = ws / "cwd"
    assert sweep(cwd, "s", '"platoon.n" = [3]')[0] == 0
    before = (cwd / "out" / "results.csv").read_bytes()
    code, err = sweep(cwd, "other", '"platoon.n" = [5]')
    assert code == 2, err
    line = last_line(err)
    assert line.startswith("sumo-platoon sweep: error: out: holds the results of another sweep"), line
    assert (cwd / "out" / "results.csv").read_bytes() == before
    record("other sweep", "a different sweep into a folder holding a sweep's results",
           "sweep other.toml --out out", code, line, ws)


# --- item 5: bounded numbers ---------------------------------------------------------------

BOUNDS = [  # (row id, --set arguments, the key the line names, what it says)
    ("gain", ["platoon.ctg.k_s=1e308"], "platoon[0].ctg.k_s",
     "CTGGains.k_s = 1e+308: expected |k_s| <= 1,000,000 (limits.MAX_GAIN)"),
    ("cs gain", ["platoon.preset=cs-5.2", "platoon.cs.q1=-1e308"], "platoon[0].cs.q1",
     "expected |q1| <= 1,000,000 (limits.MAX_GAIN)"),
    ("recovery", ["comm.recovery_s=1e308"], "comm.recovery_s",
     "CommParams.recovery_s = 1e+308: expected |recovery_s| <= 3,600 (limits.MAX_TIME_CONSTANT_S)"),
    ("timeout", ["comm.timeout_s=1e308"], "comm.timeout_s", "(limits.MAX_TIME_CONSTANT_S)"),
    ("latency max", ["comm.latency_max_s=1e308"], "comm.latency_max_s", "(limits.MAX_TIME_CONSTANT_S)"),
    ("beacon", ["comm.beacon_period_s=1e308"], "comm.beacon_period_s", "(limits.MAX_TIME_CONSTANT_S)"),
    ("lag", ["platoon.vehicle.actuation_lag_s=1e308"], "platoon[0].vehicle.actuation_lag_s",
     "expected |actuation_lag_s| <= 3,600 (limits.MAX_TIME_CONSTANT_S)"),
    ("latency", ["comm.latency_max_s=1e5", "comm.timeout_s=1e5"], "comm.latency_max_s",
     "CommParams.latency_max_s = 100000.0: expected |latency_max_s| <= 3,600"),
    ("g", ["platoon.delays.compensation_delay_s=1e5"], "platoon[0].delays.compensation_delay_s",
     "DelayParams.compensation_delay_s = 100000.0: expected |compensation_delay_s| <= 3,600"),
    ("history", ["step_s=0.01", "platoon.delays.compensation_delay_s=3000"],
     "platoon[0].delays.compensation_delay_s",
     "the state history (look-ups of up to 15000 s) would hold 64 vehicles x 1,500,002 steps = "
     "96,000,128 cells in memory; expected at most 20,000,000 (limits.MAX_HISTORY_CELLS)"),
    ("ring", ["step_s=0.01", "platoon.delays.compensation_delay_s=0.1", "comm.latency_max_s=3000",
              "comm.timeout_s=3600"], "comm.latency_max_s",
     "the link model's ring of messages in flight would hold 128 links x 300,001 steps"),
]


@pytest.mark.parametrize("row", BOUNDS, ids=[b[0] for b in BOUNDS])
def test_a_number_beyond_its_limit_is_one_line_naming_the_key(ws, row):
    import contextlib
    import io

    from sumo_platoon.cli.main import main

    key, sets, named, says = row
    argv = ["run", str(ws / "cwd" / "esc.toml"), "--out", str(ws / "cwd" / "r"), "--quiet"]
    for item in sets:
        argv += ["--set", item]
    err = io.StringIO()
    with contextlib.redirect_stderr(err):
        code = main(argv)
    assert code == 2, err.getvalue()
    assert "Traceback" not in err.getvalue()
    line = last_line(err.getvalue())
    assert line.startswith(f"sumo-platoon run: error: {ws}/cwd/esc.toml: {named}: "), line
    assert says in line, line
    assert not (ws / "cwd" / "r").exists()
    shown = " ".join(f"--set {x}" for x in sets)
    record(f"bound {key}", f"`{' '.join(sets)}`", f"run esc.toml {shown}", code,
           line.replace(f"{ws}/cwd/", ""), ws)


def test_the_limits_are_inclusive_and_hold_for_the_python_api(ws):
    from sumo_platoon.errors import ParameterError
    from sumo_platoon.params import CTGGains, DelayParams, VehicleParams
    from sumo_platoon.scenario import load_scenario

    # at the limit: loads (an unstable platoon is a study, not a typo)
    sc = load_scenario(ws / "cwd" / "esc.toml", ["platoon.ctg.k_s=1e6",
                                                   "platoon.vehicle.actuation_lag_s=3600"])
    assert sc.platoons[0].params.ctg.k_s == 1e6
    with pytest.raises(ParameterError, match=r"limits\.MAX_GAIN"):
        CTGGains(k_v=-1.0000001e6)
    assert CTGGains(k_v=-1e6).k_v == -1e6
    with pytest.raises(ParameterError, match=r"limits\.MAX_TIME_CONSTANT_S"):
        DelayParams(compensation_delay_s=3600.5)
    with pytest.raises(ParameterError, match=r"limits\.MAX_LENGTH_M"):
        VehicleParams(length_m=1e5)


# --- the table ----------------------------------------------------------------------------

ORDER = ["prefix", "prefix args", "affixes", "save-state", "ssm device", "ssm param",
         "calibrator", "include", "engine names", "stray", "link", "link at once", "link empty",
         "dot", "dotdot", "comma", "resume", "repeated", "other sweep",
         *(f"bound {b[0]}" for b in BOUNDS)]


def render_table() -> str:
    rows = ["| case | command | exit | message or outcome |", "|---|---|---|---|"]
    for key in ORDER:
        case, command, code, message = ROWS[key]
        cells = [case, f"`sumo-platoon {command}`", str(code), f"`{message}`"]
        rows.append("| " + " | ".join(c.replace("|", "\\|") for c in cells) + " |")
    return "\n".join(rows)


def test_docs_escapes_table_is_current():
    missing = [k for k in ORDER if k not in ROWS]
    if missing:
        pytest.skip(f"rows not produced in this session (run the whole file): {missing}")
    table = render_table()
    check_doc_block(DOCS, _START, _END, table, "tests/test_robustness_escapes.py")
