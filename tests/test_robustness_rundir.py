"""Nothing lost, ever: run folders the tool owns, honest status, signals (issue 14).

Each mechanism against a real ``sumo-platoon run`` (a subprocess: libsumo runs one
simulation per process) on the shipped corridor: a foreign folder survives, a failing rerun
keeps the earlier run, a second concurrent run is refused, SIGTERM and SIGHUP end the run
"failed", a file-size limit (``ulimit -f``) and a full tmpfs give "failed" naming the file
and the OS error, and an export never writes two inputs to one name. The table in
docs/robustness.md ("Faults and folders") is generated from ``FAULT_ROWS`` here:

    SUMO_PLATOON_REGENERATE_DOCS=1 python -m pytest tests/test_robustness_rundir.py
"""

from __future__ import annotations

import contextlib
import io
import json
import os
import re
import resource
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest
from conftest import check_doc_block, run_cli

from sumo_platoon.cli.main import main
from sumo_platoon.rundir import (
    RUN_MARKER,
    FolderError,
    FolderLock,
    build_folders,
    check_finished,
    unfinished,
)

ROOT = Path(__file__).resolve().parent.parent
DOCS = ROOT / "docs" / "robustness.md"
_START, _END = "<!-- faults-table:start -->", "<!-- faults-table:end -->"
SCENARIO = """name = "rd"
network = "corridor.net.xml"
start_position_m = 500.0
duration_s = 5.0

[[platoon]]
preset = "hybrid-5.2"

[leader]
kind = "profile"
profile = { name = "scenario2" }

[detectors]
positions_m = [600.0]
"""
# a run that lasts: at 2 m/s the platoon needs about 50 min of simulated time to reach the
# end of the corridor, so it is still running when the test signals it
SLOW = ("--set", "duration_s=3000", "--set", 'leader.profile={name="constant", speed=2.0}')
FAULT_ROWS: dict[str, tuple[str, str, int, str]] = {}  # id -> (fault, command, exit, message)


def _env() -> dict[str, str]:
    env = dict(os.environ)
    env["PYTHONPATH"] = str(ROOT) + os.pathsep + env.get("PYTHONPATH", "")
    return env


def _cli(ws: Path, *argv: str, **kw) -> subprocess.Popen:
    return subprocess.Popen([sys.executable, "-m", "sumo_platoon", *argv], cwd=ws, env=_env(),
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, **kw)


def _done(proc: subprocess.Popen, timeout: float = 120) -> tuple[int, str]:
    _out, err = proc.communicate(timeout=timeout)
    return proc.returncode, err


def _run(ws: Path, *argv: str) -> tuple[int, str]:
    """A run that is neither signalled nor limited: forked from conftest's warm server."""
    proc = run_cli(list(argv), cwd=ws)
    return proc.returncode, proc.stderr


def _snapshot(folder: Path) -> dict[str, bytes]:
    return {str(p.relative_to(folder)): p.read_bytes() for p in sorted(folder.rglob("*"))
            if p.is_file()}


def _manifest(folder: Path) -> dict:
    return json.loads((folder / "manifest.json").read_text())


def _record(key: str, fault: str, command: str, code: int, message: str, ws: Path) -> None:
    # the pre-check's stability warnings are not about the fault: left out of the table
    text = " / ".join(ln.strip() for ln in message.strip().splitlines()
                      if ln.strip() and not ln.startswith("warning: platoon"))
    FAULT_ROWS[key] = (fault, command, code, text.replace(str(ws) + "/", ""))


def _wait_building(ws: Path, name: str, proc: subprocess.Popen, timeout_s: float = 60) -> Path:
    """The build folder of the run into ``ws/name`` once its manifest says "running" and
    SUMO has written part of its FCD (the loop is under way)."""
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        for b in build_folders(ws / name):
            fcd = b / ".incomplete" / "fcd.parquet"
            if (b / "manifest.json").exists() and fcd.exists():
                return b
        if proc.poll() is not None:
            raise AssertionError(f"the run ended early: {proc.communicate()}")
        time.sleep(0.05)
    proc.kill()
    raise AssertionError("the run never got under way")


@pytest.fixture()
def ws(tmp_path) -> Path:
    shutil.copy(ROOT / "networks" / "corridor.net.xml", tmp_path)
    (tmp_path / "rd.toml").write_text(SCENARIO)
    return tmp_path


# --- 1. run folders the tool owns --------------------------------------------------------

def test_a_foreign_folder_is_refused_and_left_byte_for_byte(ws):
    foreign = ws / "thesis"
    foreign.mkdir()
    (foreign / "thesis.tex").write_text("\\chapter{Results}\n")
    # another tool's manifest listing the user's file: the old code deleted what it listed
    (foreign / "manifest.json").write_text(json.dumps({"files": ["thesis.tex"]}))
    before = _snapshot(foreign)
    err = io.StringIO()
    with contextlib.redirect_stderr(err):
        code = main(["run", str(ws / "rd.toml"), "--out", str(foreign), "--quiet"])
    assert code == 2
    # the pre-check's warnings may come first; the refusal is one line, the last
    line = err.getvalue().strip().splitlines()[-1]
    assert line.startswith("sumo-platoon run: error: ")
    for fragment in (str(foreign), "not a sumo-platoon run folder", RUN_MARKER,
                     "thesis.tex", "nothing was written or deleted"):
        assert fragment in line, line
    assert _snapshot(foreign) == before
    assert sorted(os.listdir(ws)) == ["corridor.net.xml", "rd.toml", "thesis"]  # no lock left
    _record("foreign", "`--out` a folder the tool did not make (a `thesis.tex` beside another "
            "tool's `manifest.json`)", "run rd.toml --out thesis", code, line, ws)


def test_a_failing_rerun_keeps_the_earlier_run_and_keeps_the_attempt_aside(ws):
    assert _run(ws, "run", "rd.toml", "--out", "run", "--quiet")[0] == 0
    run = ws / "run"
    (run / "notes.txt").write_text("my notes on this run\n")  # the user's, inside the folder
    before = _snapshot(run)
    code, err = _run(ws, "run", "rd.toml", "--out", "run", "--quiet",
                     "--set", 'sumo_args=["--default.carfollowmodel", "Nonsense"]')
    assert code == 1, err
    assert _snapshot(run) == before  # every byte of the earlier run, and the user's notes
    failed = sorted(ws.glob("run.failed-*"))
    assert len(failed) == 1, os.listdir(ws)
    m = _manifest(failed[0])
    assert m["status"] == "failed" and "Nonsense" in m["reason"]
    assert f"partial outputs kept in {failed[0].name}" in err
    assert "the earlier run in run is unchanged" in err
    assert not build_folders(run) and not (ws / ".run.lock").exists()
    _record("rerun", "a rerun SUMO refuses to start (`sumo_args=[\"--default.carfollowmodel\", "
            "\"Nonsense\"]`) into a good run folder", "run rd.toml --out run --set sumo_args=[...]",
            code,
            "\n".join(err.splitlines()[-2:]).replace(failed[0].name, "run.failed-<UTC time>"), ws)

    # a rerun that succeeds replaces the run, and carries the user's file over
    code, err = _run(ws, "run", "rd.toml", "--out", "run", "--quiet", "--set", "duration_s=6")
    assert code == 0, err
    assert _manifest(run)["status"] == "ok" and _manifest(run)["steps"] == 60
    assert (run / "notes.txt").read_text() == "my notes on this run\n"
    assert "kept from the earlier run folder (not outputs of this run): notes.txt" in err
    assert sorted(p.name for p in ws.iterdir() if p.name.startswith(".")) == []


def test_a_second_concurrent_run_is_refused_and_sigterm_ends_the_first_failed(ws):
    first = _cli(ws, "run", "rd.toml", "--out", "run", "--quiet", *SLOW)
    build = _wait_building(ws, "run", first)
    second_code, second_err = _run(ws, "run", "rd.toml", "--out", "run", "--quiet")
    assert second_code == 2, second_err
    line = second_err.strip().splitlines()[-1]  # after the pre-check's warnings, if any
    assert f"another run is writing into this folder (process {first.pid} on" in line, line
    assert line.startswith("sumo-platoon run: error: ")
    assert first.poll() is None  # the first run is not disturbed
    shown = re.sub(r"started [^)]*\)", "started <UTC time>)", line.replace(str(first.pid), "<pid>"))
    _record("concurrent", "a second run into a folder a run is writing", "run rd.toml --out run",
            second_code, shown.replace(f" on {os.uname().nodename},", " on <host>,"), ws)
    # a reader is told the run is under way, not that the folder is missing
    with pytest.raises(FolderError, match=f"under way \\(process {first.pid}"):
        check_finished(ws / "run")

    first.send_signal(signal.SIGTERM)
    code, err = _done(first, 60)
    assert code == 128 + signal.SIGTERM, err
    assert not build.exists()
    m = _manifest(ws / "run")  # the folder was new: the failed attempt is published there
    assert m["status"] == "failed" and m["reason"].startswith("interrupted (SIGTERM) at step")
    assert 0 < m["steps"] < m["steps_planned"]
    fcd = pd.read_parquet(ws / "run" / "fcd.parquet")  # SUMO was closed: a whole file
    assert fcd["timestep_time"].max() == pytest.approx(m["simulated_s"], abs=0.11)
    _record("sigterm", "SIGTERM mid-run (what `timeout` and schedulers send)",
            "run rd.toml --out run --set duration_s=3000 ...", code, err, ws)


def test_sighup_is_handled_like_ctrl_c(ws):
    proc = _cli(ws, "run", "rd.toml", "--out", "hup", "--quiet", *SLOW)
    _wait_building(ws, "hup", proc)
    proc.send_signal(signal.SIGHUP)
    code, err = _done(proc, 60)
    assert code == 128 + signal.SIGHUP, err
    m = _manifest(ws / "hup")
    assert m["status"] == "failed" and m["reason"].startswith("interrupted (SIGHUP)")
    assert "interrupted (SIGHUP)" in err and "partial outputs kept in hup" in err


# --- 2. honest status ----------------------------------------------------------------------

def _fsize_limit(limit: int):
    def apply() -> None:
        resource.setrlimit(resource.RLIMIT_FSIZE, (limit, resource.RLIM_INFINITY))
    return apply


@pytest.mark.parametrize("fmt", ["xml", "parquet"])
def test_a_file_size_limit_gives_failed_naming_the_file_and_the_os_error(ws, fmt):
    # 60 s of FCD are about 360 kB as XML and 125 kB as Parquet; the limit cuts both
    limit = 100_000 if fmt == "xml" else 60_000
    code, err = _done(_cli(ws, "run", "rd.toml", "--out", "lim", "--quiet", "--set",
                           "duration_s=60", "--set", f"outputs.fcd_format={fmt}",
                           preexec_fn=_fsize_limit(limit)))
    assert code == 1, err  # not killed by SIGXFSZ, not "ok"
    m = _manifest(ws / "lim")
    assert m["status"] == "failed", m["reason"]
    fcd = f"fcd.{fmt}"
    assert fcd in m["reason"] and "File too large" in m["reason"], m["reason"]
    assert f"ulimit -f, is {limit} bytes" in m["reason"]
    assert any(p.startswith(fcd) for p in m["incomplete_files"])
    # engine_log.csv passed the limit too: it stops mid-line
    assert any(p.startswith("engine_log.csv") for p in m["incomplete_files"]), m
    assert "FAILED" in err and "steps (" not in err  # no success line
    if fmt == "xml":
        _record("ulimit", "file-size limit (`ulimit -f 100` kB) mid-run",
                "run rd.toml --out lim --set duration_s=60 --set outputs.fcd_format=xml", code,
                # where lxml stops depends on the length of the paths in SUMO's header
                re.sub(r"is closed \(.*?\(fcd\.xml, line \d+\)\)", "is closed (lxml: where)",
                       next(ln for ln in err.splitlines() if "FAILED" in ln))[:400] + " ...", ws)


def test_a_full_disk_gives_failed_naming_the_file(ws):
    if shutil.which("unshare") is None:
        pytest.skip("no unshare to mount a private tmpfs")
    probe = subprocess.run(["unshare", "-rm", "sh", "-c", f"mount -t tmpfs -o size=64k tmpfs {ws}"],
                           capture_output=True)
    if probe.returncode != 0:
        pytest.skip(f"cannot mount a tmpfs here: {probe.stderr.decode().strip()}")
    mnt, keep = ws / "mnt", ws / "kept"
    mnt.mkdir()
    script = (f"mount -t tmpfs -o size=300k tmpfs {mnt} && {sys.executable} -m sumo_platoon run "
              f"rd.toml --out {mnt}/run --quiet --set duration_s=60 --set outputs.fcd_format=xml;"
              f" code=$?; cp -r {mnt}/run {keep}; exit $code")
    proc = subprocess.run(["unshare", "-rm", "sh", "-c", script], cwd=ws, env=_env(),
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 1, proc.stderr
    m = _manifest(keep)
    assert m["status"] == "failed", m
    assert "No space left on device" in m["reason"], m["reason"]
    assert "fcd.xml" in m["reason"], m["reason"]  # the cut FCD is named
    assert "fcd.xml" in proc.stderr and "No space left on device" in proc.stderr
    _record("full disk", "full disk (a 300 kB tmpfs) mid-run",
            "run rd.toml --out mnt/run --set duration_s=60 --set outputs.fcd_format=xml",
            proc.returncode, re.sub(r"incomplete: [^\n]*", "incomplete: <the cut files, among them "
                                    "fcd.xml>", proc.stderr.replace(str(mnt), "mnt")), ws)


def test_verify_finds_each_kind_of_cut_output_and_passes_whole_ones(tmp_path):
    from sumo_platoon.outputs.verify import check_output, check_run, os_error_for

    pd.DataFrame({"timestep_time": [0.0, 0.1], "vehicle_id": ["a", "a"]}).to_parquet(
        tmp_path / "fcd.parquet")
    log = "time_s,vehicle,command_mps2,spacing_error_m\n0,b,0,0\n0.1,b,0,0\n"
    (tmp_path / "engine_log.csv").write_text(log)
    (tmp_path / "e1.xml").write_text(_e1(0, 100))
    (tmp_path / "m.json").write_text("{}")
    names = ["fcd.parquet", "engine_log.csv", "e1.xml", "m.json"]
    assert check_run(tmp_path, names) == []
    # the other side of each check
    whole_parquet = (tmp_path / "fcd.parquet").read_bytes()
    (tmp_path / "fcd.parquet").write_bytes(whole_parquet[:-10])  # the footer's end cut off
    assert "no Parquet footer" in check_output(tmp_path / "fcd.parquet")
    (tmp_path / "engine_log.csv").write_text(log[:-3])
    assert "ends mid-line" in check_output(tmp_path / "engine_log.csv")
    (tmp_path / "engine_log.csv").write_text("")
    assert "empty (0 bytes)" in check_output(tmp_path / "engine_log.csv")
    assert "missing" in check_output(tmp_path / "nothing.csv")
    whole = (tmp_path / "e1.xml").read_bytes()
    (tmp_path / "e1.xml").write_bytes(whole[:-5])
    assert "truncated XML" in check_output(tmp_path / "e1.xml")
    (tmp_path / "e1.xml").write_bytes(whole)
    assert check_output(tmp_path / "e1.xml") is None
    (tmp_path / "m.json").write_text("{")
    assert check_output(tmp_path / "m.json") is not None
    # a file at the file-size limit is named with EFBIG; a limit above it is not blamed
    size = (tmp_path / "e1.xml").stat().st_size
    old = resource.getrlimit(resource.RLIMIT_FSIZE)
    # for the moment the limit is low, a write elsewhere (pytest's capture) fails, not kills
    old_handler = signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
    try:
        resource.setrlimit(resource.RLIMIT_FSIZE, (size, old[1]))
        at_limit = os_error_for(tmp_path / "e1.xml")
        resource.setrlimit(resource.RLIMIT_FSIZE, (size + 1, old[1]))
        below = os_error_for(tmp_path / "e1.xml")
    finally:
        resource.setrlimit(resource.RLIMIT_FSIZE, old)
        signal.signal(signal.SIGXFSZ, old_handler)
    assert at_limit.startswith("File too large") and f"is {size} bytes" in at_limit
    assert below is None or "No space" in below


def test_a_stale_running_manifest_is_named_as_such(tmp_path):
    gone = subprocess.Popen([sys.executable, "-c", "pass"])
    gone.wait()
    run = tmp_path / "run"
    run.mkdir()
    (run / RUN_MARKER).write_text("{}\n")
    (run / "manifest.json").write_text(json.dumps(
        {"status": "running", "process": {"pid": gone.pid, "host": os.uname().nodename}}))
    assert f"stale run (process {gone.pid} on" in unfinished(run)
    err = io.StringIO()
    with contextlib.redirect_stderr(err):
        assert main(["metrics", str(run)]) == 2
    assert f"stale run (process {gone.pid} on" in err.getvalue() and "gone" in err.getvalue()
    _record("stale", "`metrics` on a run whose manifest says \"running\" and whose process is gone",
            "metrics run", 2, err.getvalue().replace(str(gone.pid), "<pid>").replace(
                os.uname().nodename, "<host>"), tmp_path)
    # the same manifest with a live process is a run under way
    (run / "manifest.json").write_text(json.dumps(
        {"status": "running", "process": {"pid": os.getpid(), "host": os.uname().nodename}}))
    assert "under way" in unfinished(run)
    (run / "manifest.json").write_text(json.dumps({"status": "ok"}))
    assert unfinished(run) is None


def test_the_lock_refuses_a_second_holder_and_takes_over_a_dead_ones(tmp_path):
    path = tmp_path / ".run.lock"
    lock = FolderLock.acquire(path, "busy")
    with pytest.raises(FolderError, match=f"busy \\(process {os.getpid()} on"):
        FolderLock.acquire(path, "busy")  # flock: another open file, even in this process
    lock.release()
    assert not path.exists()
    gone = subprocess.Popen([sys.executable, "-c", "pass"])
    gone.wait()
    path.write_text(json.dumps({"pid": gone.pid, "host": "h"}))  # left by a killed run
    lock = FolderLock.acquire(path, "busy")
    assert lock.took_over == {"pid": gone.pid, "host": "h"}
    assert json.loads(path.read_text())["pid"] == os.getpid()
    lock.release()


# --- exports and sweeps ------------------------------------------------------------------

def _e1(begin: float, flow: float) -> str:
    return (f'<detector>\n    <interval begin="{begin:g}" end="{begin + 60:g}" id="e1" '
            f'nVehContrib="1" flow="{flow:g}" occupancy="1" speed="20" harmonicMeanSpeed="20" '
            f'length="5" nVehEntered="1"/>\n</detector>\n')


def test_export_never_writes_two_inputs_to_one_name_nor_over_the_index(tmp_path):
    import gzip

    src = tmp_path / "det"
    src.mkdir()
    (src / "e1_600.xml").write_text(_e1(0, 100))
    (src / "e1_600.xml.gz").write_bytes(gzip.compress(_e1(0, 200).encode()))
    (src / "index.xml").write_text(_e1(0, 300))
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        code = main(["export-detectors", str(src)])
    assert code == 0, err.getvalue()
    dest = src / "detectors_csv"
    flows = {p.name: pd.read_csv(p)["flow_veh_per_h"].tolist()
             for p in dest.glob("*.csv") if p.name != "index.csv"}
    assert flows == {"e1_600.xml.csv": [100.0], "e1_600.xml.gz.csv": [200.0],
                     "index.xml.csv": [300.0]}  # three inputs, three files, none lost
    index = pd.read_csv(dest / "index.csv")
    assert sorted(index["csv"]) == ["e1_600.xml.csv", "e1_600.xml.gz.csv", "index.xml.csv"]
    assert "e1_600.xml and e1_600.xml.gz would all be e1_600.csv" in err.getvalue()
    assert "index.xml would be index.csv, the index" in err.getvalue()
    _record("export", "`export-detectors` on `e1_600.xml`, `e1_600.xml.gz` and `index.xml`",
            "export-detectors det", code, err.getvalue(), tmp_path)

    # an export folder the tool did not make is refused, and left alone
    mine = tmp_path / "mine"
    mine.mkdir()
    (mine / "e1_600.csv").write_text("my own table\n")
    err = io.StringIO()
    with contextlib.redirect_stderr(err):
        assert main(["export-detectors", str(src), "--out", str(mine)]) == 2
    assert "not a sumo-platoon output folder" in err.getvalue()
    assert (mine / "e1_600.csv").read_text() == "my own table\n"
    assert sorted(os.listdir(mine)) == ["e1_600.csv"]
    # an earlier export's folder is reused
    assert main(["export-detectors", str(src)]) == 0


def test_a_sweep_into_a_foreign_folder_is_refused(tmp_path):
    shutil.copy(ROOT / "networks" / "corridor.net.xml", tmp_path)
    (tmp_path / "rd.toml").write_text(SCENARIO)
    (tmp_path / "s.toml").write_text('base = "rd.toml"\nbackend = "reference"\n'
                                     '[grid]\n"platoon.n" = [3]\n')
    data = tmp_path / "data"
    data.mkdir()
    (data / "results.csv").write_text("the user's own results\n")
    err = io.StringIO()
    with contextlib.redirect_stderr(err):
        code = main(["sweep", str(tmp_path / "s.toml"), "--out", str(data)])
    assert code == 2
    assert "not a sumo-platoon sweep folder" in err.getvalue() and "results.csv" in err.getvalue()
    assert (data / "results.csv").read_text() == "the user's own results\n"
    assert sorted(os.listdir(data)) == ["results.csv"]
    _record("sweep", "`sweep --out` a folder holding the user's `results.csv`",
            "sweep s.toml --out data", code, err.getvalue(), tmp_path)


# --- 4. the table --------------------------------------------------------------------------

ORDER = ["foreign", "rerun", "concurrent", "sigterm", "ulimit", "full disk", "stale", "export",
         "sweep"]


def render_table() -> str:
    rows = ["| fault | command | exit | message |", "|---|---|---|---|"]
    for key in ORDER:
        fault, command, code, message = FAULT_ROWS[key]
        cells = [fault, f"`sumo-platoon {command}`", str(code), f"`{message}`"]
        rows.append("| " + " | ".join(c.replace("|", "\\|") for c in cells) + " |")
    return "\n".join(rows)


def test_docs_faults_table_is_current():
    missing = [k for k in ORDER if k not in FAULT_ROWS]
    if missing:
        pytest.skip(f"rows not produced in this session (run the whole file): {missing}")
    table = render_table()
    check_doc_block(DOCS, _START, _END, table, "tests/test_robustness_rundir.py")
