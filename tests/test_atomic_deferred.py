"""Deferred fsyncs (atomic.deferred_sync) and a sweep point's done.json after its files' fsync.

A sweep point's worker writes its run folder's files without an fsync each and fsyncs them
together at the end of the point; ``done.json``, the marker that makes a resume skip the
point, must never be written before they are on disk, and a failed fsync must fail the
point. The point runs the reference backend (the worker's protocol, not the physics).
"""

from __future__ import annotations

import json
import os
from pathlib import Path

import pytest

from sumo_platoon import atomic
from sumo_platoon.atomic import deferred_sync, write_json_atomic, write_text_atomic
from sumo_platoon.errors import OutputWriteError
from sumo_platoon.manifest import MANIFEST_NAME
from sumo_platoon.rundir import MOE_CSV, MOE_PAPER_CSV
from sumo_platoon.studies.sweep import SweepPoint
from sumo_platoon.studies.worker import DONE_JSON, FAILED_JSON, POINT_JSON, run_one

REPO = Path(__file__).resolve().parents[1]
BASE = REPO / "scenarios" / "scenario1-hybrid.toml"


def _inode(path: Path) -> tuple[int, int]:
    st = os.stat(path)
    return st.st_dev, st.st_ino


@pytest.fixture
def fsyncs(monkeypatch):
    """Every os.fsync as the (device, inode) it was for, in order; with ``fail`` set, an
    fsync of a file whose path (as the kernel names it now) ends with it raises EIO."""
    log: list[tuple[int, int]] = []
    real = os.fsync
    state = {"fail": None}

    def fsync(fd):
        st = os.fstat(fd)
        key = (st.st_dev, st.st_ino)
        if state["fail"] and os.readlink(f"/proc/self/fd/{fd}").endswith(state["fail"]):
            raise OSError(5, "Input/output error")
        log.append(key)
        real(fd)

    monkeypatch.setattr(atomic.os, "fsync", fsync)
    return log, state


def _open_fds() -> int:
    return len(os.listdir("/proc/self/fd"))


def test_outside_a_block_each_file_is_fsynced_as_it_is_written(tmp_path, fsyncs):
    log, _ = fsyncs
    write_text_atomic(tmp_path / "a.txt", "a\n")
    assert log == [_inode(tmp_path / "a.txt")]
    write_json_atomic(tmp_path / "b.json", {"b": 1}, durable=False)  # no fsync at all
    assert log == [_inode(tmp_path / "a.txt")]
    assert json.loads((tmp_path / "b.json").read_text()) == {"b": 1}


def test_a_block_fsyncs_the_last_version_of_each_file_at_its_end(tmp_path, fsyncs):
    log, _ = fsyncs
    fds = _open_fds()
    with deferred_sync():
        write_text_atomic(tmp_path / "m.json", "first\n")
        write_text_atomic(tmp_path / "m.json", "second\n")  # replaced: only this one counts
        staging = tmp_path / "staging"
        staging.mkdir()
        write_text_atomic(staging / "r.xml", "<r/>\n")
        (staging / "r.xml").rename(tmp_path / "r.xml")  # published later, still the one synced
        write_text_atomic(tmp_path / "x.csv", "x\n", durable=False)
        assert log == []  # nothing synced inside the block
        assert (tmp_path / "m.json").read_text() == "second\n"  # but every file in place
    assert sorted(log) == sorted([_inode(tmp_path / "m.json"), _inode(tmp_path / "r.xml")])
    assert _open_fds() == fds  # the held descriptors are closed


def test_a_failed_fsync_at_the_end_of_a_block_names_the_file(tmp_path, fsyncs):
    log, state = fsyncs
    fds = _open_fds()
    with pytest.raises(OutputWriteError, match=r"moe\.csv: cannot write the file to disk: "
                                                r"Input/output error"):
        with deferred_sync():
            write_text_atomic(tmp_path / "moe.csv", "a\n")
            write_text_atomic(tmp_path / "ok.json", "{}\n")
            state["fail"] = "/moe.csv"
    assert log == [_inode(tmp_path / "ok.json")]  # the others were still tried
    assert _open_fds() == fds


def test_a_block_that_raises_syncs_nothing_and_leaks_nothing(tmp_path, fsyncs):
    log, _ = fsyncs
    fds = _open_fds()
    with pytest.raises(ValueError, match="boom"), deferred_sync():
        write_text_atomic(tmp_path / "a.txt", "a\n")
        raise ValueError("boom")
    assert log == []
    assert _open_fds() == fds
    write_text_atomic(tmp_path / "b.txt", "b\n")  # the block is closed: back to fsync at once
    assert log == [_inode(tmp_path / "b.txt")]


def test_another_threads_write_is_not_deferred_into_this_threads_block(tmp_path, fsyncs):
    """Points side by side in one process (a Dask worker's threads): a write outside any
    block is fsynced at once, not held for a block another thread has open."""
    import threading

    log, _ = fsyncs
    inside, written = threading.Event(), threading.Event()

    def other():
        inside.wait()
        write_text_atomic(tmp_path / "other.txt", "o\n")
        written.set()

    thread = threading.Thread(target=other)
    thread.start()
    with deferred_sync():
        write_text_atomic(tmp_path / "mine.txt", "m\n")
        inside.set()
        written.wait(10)
        assert log == [_inode(tmp_path / "other.txt")]  # synced at once, in its thread
    thread.join()
    assert log == [_inode(tmp_path / "other.txt"), _inode(tmp_path / "mine.txt")]


def _point_dir(tmp_path: Path) -> Path:
    point = SweepPoint(index=0, base=BASE, values={"platoon.n": 4},
                       overrides={"platoon.n": 4, "duration_s": 10.0}, backend="reference",
                       measures={})
    pdir = tmp_path / "runs" / point.point_id
    pdir.mkdir(parents=True)
    write_json_atomic(pdir / POINT_JSON, point.to_json())
    return pdir


def test_done_json_comes_after_the_fsync_of_the_points_files(tmp_path, fsyncs, monkeypatch):
    log, _ = fsyncs
    events: list[tuple[str, object]] = []
    real_replace = os.replace

    def replace(src, dst):
        real_replace(src, dst)
        events.append(("publish", Path(dst).name))
        if Path(dst).name == DONE_JSON:
            events.append(("fsynced before done.json", list(log)))

    monkeypatch.setattr(atomic.os, "replace", replace)
    pdir = _point_dir(tmp_path)
    log.clear()
    assert run_one(pdir) == 0
    run = pdir / "run"
    files = {name: _inode(run / name) for name in (MOE_CSV, MOE_PAPER_CSV, MANIFEST_NAME)}
    before_done = next(v for k, v in events if k == "fsynced before done.json")
    for name, key in files.items():
        assert key in before_done, f"{name} was not on disk before done.json"
    # and they were synced at the end of the point, not as each was written: none of them
    # is fsynced before the last of them is published
    published = [v for k, v in events if k == "publish"]
    last_write = max(published.index(n) for n in files)
    assert published[last_write + 1:] == [DONE_JSON]
    assert log[-1] == _inode(pdir / DONE_JSON)  # done.json itself durable
    assert json.loads((pdir / DONE_JSON).read_text())["status"] == "ok"


def test_a_failed_fsync_fails_the_point_without_done_json(tmp_path, fsyncs):
    log, state = fsyncs
    pdir = _point_dir(tmp_path)
    state["fail"] = "/run/" + MOE_PAPER_CSV
    assert run_one(pdir) == 1
    assert not (pdir / DONE_JSON).exists()  # a resume runs the point again
    failed = json.loads((pdir / FAILED_JSON).read_text())
    assert failed["status"] == "failed"
    assert failed["error"].startswith("OutputWriteError: ")
    assert failed["error"].endswith(f"run/{MOE_PAPER_CSV}: cannot write the file to disk: "
                                    "Input/output error")
    # the same point with a disk that works is done
    state["fail"] = None
    assert run_one(pdir) == 0
    assert json.loads((pdir / DONE_JSON).read_text())["status"] == "ok"
    assert not (pdir / FAILED_JSON).exists()


def test_ensure_dir_makes_the_folder_and_returns_it_as_a_path(tmp_path):
    target = tmp_path / "a" / "b"
    made = atomic.ensure_dir(str(target))
    assert made == target and isinstance(made, Path)
    assert target.is_dir()
    assert atomic.ensure_dir(target) == target  # already there: the same path back


def test_a_nested_block_fsyncs_its_own_files_at_its_own_end(tmp_path, fsyncs):
    log, _ = fsyncs
    with deferred_sync():
        write_text_atomic(tmp_path / "outer.txt", "o\n")
        with deferred_sync():
            write_text_atomic(tmp_path / "inner.txt", "i\n")
        # the inner block has ended: its file is on disk, the outer one's still waits
        assert log == [_inode(tmp_path / "inner.txt")]
    assert log == [_inode(tmp_path / "inner.txt"), _inode(tmp_path / "outer.txt")]


def _fsync_threads(monkeypatch, n_items: int, tmp_path: Path) -> tuple[set[str], int]:
    """(names of the threads that ran the fsyncs, most fsyncs in flight at once) of
    ``fsync_all`` over ``n_items`` files, each fsync taking 0.2 s."""
    import threading
    import time

    lock = threading.Lock()
    state = {"now": 0, "most": 0}
    names: set[str] = set()

    def fsync(fd):
        with lock:
            state["now"] += 1
            state["most"] = max(state["most"], state["now"])
            names.add(threading.current_thread().name)
        time.sleep(0.2)
        with lock:
            state["now"] -= 1

    monkeypatch.setattr(atomic.os, "fsync", fsync)
    items = []
    for k in range(n_items):
        fd = os.open(tmp_path / f"f{k}", os.O_WRONLY | os.O_CREAT, 0o600)
        items.append((fd, tmp_path / f"f{k}"))
    try:
        atomic.fsync_all(items)
    finally:
        for fd, _ in items:
            os.close(fd)
    return names, state["most"]


def test_fsync_all_runs_at_most_8_fsyncs_at_once(tmp_path, monkeypatch):
    names, most = _fsync_threads(monkeypatch, 20, tmp_path)
    assert most == 8  # 20 files: 8 threads, never 9
    names, most = _fsync_threads(monkeypatch, 3, tmp_path)
    assert most == 3 and len(names) == 3


def test_fsync_all_syncs_a_single_file_in_the_calling_thread(tmp_path, monkeypatch):
    import threading

    here = threading.current_thread().name
    names, most = _fsync_threads(monkeypatch, 1, tmp_path)
    assert names == {here} and most == 1  # no pool for one fsync
    names, most = _fsync_threads(monkeypatch, 2, tmp_path)
    assert here not in names and most == 2  # two: the pool's threads
    assert _fsync_threads(monkeypatch, 0, tmp_path) == (set(), 0)


def test_a_nested_block_that_raises_leaves_the_outer_block_its_own(tmp_path, fsyncs):
    log, _ = fsyncs
    with deferred_sync():
        with pytest.raises(RuntimeError), deferred_sync():
            write_text_atomic(tmp_path / "inner.txt", "i\n")
            raise RuntimeError("inner")
        assert log == []  # the failed block synced nothing
        write_text_atomic(tmp_path / "outer.txt", "o\n")  # held by the outer block again
        assert log == []
    assert log == [_inode(tmp_path / "outer.txt")]
    assert atomic._open_blocks() == []


def test_write_json_atomic_writes_json_indented_by_2_with_a_final_newline(tmp_path):
    path = tmp_path / "p.json"
    write_json_atomic(path, {"a": 1, "b": [2], "when": Path("x")}, durable=False)
    assert path.read_text() == '{\n  "a": 1,\n  "b": [\n    2\n  ],\n  "when": "x"\n}\n'
