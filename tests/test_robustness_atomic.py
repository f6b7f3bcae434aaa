"""An interrupted run never leaves a truncated file that looks complete.

The engine writes every output into RUN_DIR/.incomplete/ and renames it into RUN_DIR only
after SUMO closed (flushed) it; the manifest says "running" until the final one is written.
Here a real ``sumo-platoon run`` is killed with SIGKILL (no handler can run) while SUMO is
writing its FCD, and the folder is inspected file by file.
"""

from __future__ import annotations

import contextlib
import io
import json
import os
import shutil
import signal
import stat
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pyarrow.parquet as pq
import pytest
from conftest import run_cli
from lxml import etree

from sumo_platoon.atomic import write_text_atomic as write_atomic
from sumo_platoon.cli.main import main
from sumo_platoon.manifest import write_manifest
from sumo_platoon.rundir import STAGING as STAGING_DIR

ROOT = Path(__file__).resolve().parent.parent
SCENARIO = """name = "atomic"
network = "corridor.net.xml"
start_position_m = 500.0
duration_s = 5.0

[[platoon]]
preset = "hybrid-5.2"

[leader]
kind = "profile"
profile = { name = "scenario2" }

[detectors]
positions_m = [600.0, 1500.0]
"""


def _cli(ws: Path, *argv: str, **kw) -> subprocess.Popen:
    return subprocess.Popen([sys.executable, "-m", "sumo_platoon", *argv], cwd=ws,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, **kw)


def _complete(path: Path) -> str | None:
    """None if ``path`` is a whole file of its kind, else what is wrong with it."""
    try:
        if path.suffix == ".xml":
            etree.parse(str(path))  # a truncated file fails: its root is never closed
        elif path.suffix == ".parquet":
            pq.read_table(path)
        elif path.suffix == ".json":
            json.loads(path.read_text())
        elif path.suffix == ".csv":
            text = path.read_text()
            if text and not text.endswith("\n"):
                return "CSV does not end with a newline"
    except Exception as exc:  # noqa: BLE001 - any failure to read is the finding
        return f"{type(exc).__name__}: {exc}"
    return None


def _final_files(run_dir: Path) -> list[Path]:
    return sorted(p for p in run_dir.iterdir() if p.is_file() and not p.name.startswith("."))


def _wait_for(condition, timeout_s: float, proc: subprocess.Popen) -> None:
    deadline = time.monotonic() + timeout_s
    while not condition():
        if proc.poll() is not None:
            raise AssertionError(f"the run ended before the kill: {proc.communicate()}")
        if time.monotonic() > deadline:
            proc.kill()
            raise AssertionError("the run never got far enough to be killed mid-way")
        time.sleep(0.02)


@pytest.fixture()
def ws(tmp_path) -> Path:
    shutil.copy(ROOT / "networks" / "corridor.net.xml", tmp_path)
    (tmp_path / "atomic.toml").write_text(SCENARIO)
    return tmp_path


def test_sigkill_mid_run_keeps_the_earlier_run_and_the_next_run_names_the_stale_one(ws):
    run_dir = ws / "run"
    # a completed run first: a killed rerun must neither spoil it nor pass for it
    first = run_cli(["run", "atomic.toml", "--out", "run", "--quiet"], cwd=ws)
    assert first.returncode == 0, first.stderr
    assert json.loads((run_dir / "manifest.json").read_text())["status"] == "ok"
    before = {p.name: p.read_bytes() for p in _final_files(run_dir)}
    assert "fcd.parquet" in before

    proc = _cli(ws, "run", "atomic.toml", "--out", "run", "--quiet", "--set", "duration_s=3000",
                "--set", "outputs.fcd_format=xml")
    build = ws / f".run.build-{proc.pid}"  # the rerun is built beside the run folder
    staged_fcd = build / STAGING_DIR / "fcd.xml"
    # SIGKILL while SUMO is writing: the staged FCD has grown past 100 kB (about 4 s of run)
    _wait_for(lambda: staged_fcd.is_file() and staged_fcd.stat().st_size > 100_000, 60, proc)
    os.kill(proc.pid, signal.SIGKILL)
    assert proc.wait(timeout=30) == -signal.SIGKILL

    # the FCD really was cut mid-way, and it sits in the build folder, not in the run folder
    assert not staged_fcd.read_bytes().rstrip().endswith(b"</fcd-export>")
    assert _complete(staged_fcd) is not None
    manifest = json.loads((build / "manifest.json").read_text())
    assert manifest["status"] == "running" and "files" not in manifest
    assert manifest["process"]["pid"] == proc.pid
    # the earlier run is exactly as it was, byte for byte, and every file of it whole
    assert {p.name: p.read_bytes() for p in _final_files(run_dir)} == before
    for p in _final_files(run_dir):
        assert _complete(p) is None, (p.name, _complete(p))
    assert main(["metrics", str(run_dir)]) == 0
    # the dead attempt is named as such by a command that reads it
    err = io.StringIO()
    with contextlib.redirect_stderr(err):
        assert main(["metrics", str(build)]) == 2
    assert f"stale run (process {proc.pid} on" in err.getvalue() and "gone" in err.getvalue()

    # the next run into the folder marks the dead attempt failed, moves it aside, and
    # publishes whole files
    again = run_cli(["run", "atomic.toml", "--out", "run", "--quiet"], cwd=ws)
    assert again.returncode == 0, again.stderr
    assert f"stale run (process {proc.pid} gone)" in again.stderr, again.stderr
    failed = sorted(ws.glob("run.failed-*"))
    assert len(failed) == 1 and not build.exists()
    stale = json.loads((failed[0] / "manifest.json").read_text())
    assert stale["status"] == "failed" and f"stale run (process {proc.pid}" in stale["reason"]
    manifest = json.loads((run_dir / "manifest.json").read_text())
    assert manifest["status"] == "ok"
    assert not (run_dir / STAGING_DIR).exists()
    names = {p.name for p in _final_files(run_dir)}
    assert set(manifest["files"]) <= names
    assert {"fcd.parquet", "e1_600.xml", "instant_1500.xml", "moe.csv", "moe.json"} <= names
    assert not any(n.endswith(".tmp") for n in os.listdir(run_dir))
    for p in _final_files(run_dir):
        assert _complete(p) is None, (p.name, _complete(p))


def test_sigkill_right_after_start_leaves_no_ok_manifest(ws):
    # killed as soon as its build folder exists: in preparation or at SUMO's start
    run_dir = ws / "early"
    proc = _cli(ws, "run", "atomic.toml", "--out", "early", "--quiet", "--set", "duration_s=3000")
    build = ws / f".early.build-{proc.pid}"
    _wait_for(lambda: build.is_dir(), 60, proc)
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait(timeout=30)
    assert not run_dir.exists()  # nothing was published under the name the user gave
    manifest = build / "manifest.json"
    if manifest.exists():
        assert json.loads(manifest.read_text())["status"] == "running"
    for p in _final_files(build):
        assert p.name == "manifest.json" and _complete(p) is None


def test_write_atomic_that_fails_leaves_the_old_file_and_no_temporary(tmp_path):
    target = tmp_path / "routes.rou.xml"
    write_atomic(target, "<routes/>\n")
    with pytest.raises(UnicodeEncodeError):
        write_atomic(target, "<routes>\ud800</routes>\n")  # fails half-way through the write
    assert target.read_text() == "<routes/>\n"
    assert os.listdir(tmp_path) == ["routes.rou.xml"]
    write_manifest(tmp_path, {"status": "ok"})
    with pytest.raises(TypeError):  # not JSON: refused before a byte is written
        write_manifest(tmp_path, {"status": "failed", "reason": object()})
    assert json.loads((tmp_path / "manifest.json").read_text()) == {"status": "ok"}
    assert sorted(os.listdir(tmp_path)) == ["manifest.json", "routes.rou.xml"]


def test_moe_files_are_as_readable_as_the_other_outputs(ws):
    proc = run_cli(["run", "atomic.toml", "--out", "perm", "--quiet"], cwd=ws)
    assert proc.returncode == 0, proc.stderr
    run_dir = ws / "perm"
    mode = {p.name: stat.S_IMODE(p.stat().st_mode) for p in _final_files(run_dir)}
    reference = mode["manifest.json"]  # written by write_atomic, which makes it 0644
    assert mode["fcd.parquet"] == reference
    # measures/run.py _atomic_write keeps mkstemp's private 0600 on moe.csv and moe.json
    assert mode["moe.csv"] == reference and mode["moe.json"] == reference, mode


def test_atomic_helpers_publish_readable_files_and_name_the_path_they_cannot_write(tmp_path):
    from sumo_platoon.atomic import atomic_path, ensure_dir, write_bytes_atomic, write_text_atomic
    from sumo_platoon.errors import OutputWriteError

    write_text_atomic(tmp_path / "sub" / "a.csv", "x\n")  # makes the folder
    write_bytes_atomic(tmp_path / "b.bin", b"\x00\x01")
    with atomic_path(tmp_path / "c.parquet") as tmp:
        pd.DataFrame({"v": [1.0]}).to_parquet(tmp)
    for p in (tmp_path / "sub" / "a.csv", tmp_path / "b.bin", tmp_path / "c.parquet"):
        assert stat.S_IMODE(p.stat().st_mode) == 0o644, p
    assert (tmp_path / "b.bin").read_bytes() == b"\x00\x01"
    assert pq.read_table(tmp_path / "c.parquet").num_rows == 1

    blocker = tmp_path / "blocker.txt"
    blocker.write_text("keep\n")
    with pytest.raises(OutputWriteError, match=r"blocker\.txt.*File exists"):
        ensure_dir(blocker)
    with pytest.raises(OutputWriteError, match=r"blocker\.txt/x\.csv.*its folder"):
        write_text_atomic(blocker / "x.csv", "y\n")
    with pytest.raises(RuntimeError), atomic_path(tmp_path / "b.bin") as tmp:
        tmp.write_bytes(b"half")
        raise RuntimeError("the writer failed")
    assert (tmp_path / "b.bin").read_bytes() == b"\x00\x01"  # the old file, untouched
    assert blocker.read_text() == "keep\n"
    assert sorted(os.listdir(tmp_path)) == ["b.bin", "blocker.txt", "c.parquet", "sub"]
