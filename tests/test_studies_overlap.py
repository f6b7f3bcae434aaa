"""The reproduction's parent overlapping its own work with the workers'.

- a worker that finished a point gets its next point before the scheduler records the
  finished one (recording reads both MOE tables back: 10-40 ms the worker waited);
- ``parallel.in_background``: one call in a forked child started at once (Figure 2 while
  the sweep starts), its value or its error back in the parent;
- ``parallel.start_all``: the figures drawing while the parent writes the tables.
"""

from __future__ import annotations

import os
import signal
import time
from pathlib import Path

import pytest

from sumo_platoon.studies import runner
from sumo_platoon.studies.parallel import in_background, start_all
from sumo_platoon.studies.runner import run_points
from sumo_platoon.studies.sweep import SweepPoint

REPO = Path(__file__).resolve().parents[1]
BASE = REPO / "scenarios" / "scenario1-hybrid.toml"


def _points(k: int) -> list[SweepPoint]:
    return [SweepPoint(index=i, base=BASE, values={"platoon.n": 3 + i},
                       overrides={"platoon.n": 3 + i, "duration_s": 5.0},
                       backend="reference", measures={}) for i in range(k)]


def test_the_next_point_starts_before_the_finished_one_is_recorded(tmp_path, monkeypatch):
    events: list[tuple[str, str]] = []
    real_start, real_record = runner._start, runner._Results.record

    def start(pdir, *args):
        events.append(("start", Path(pdir).name))
        return real_start(pdir, *args)

    def record(self, point, status):
        events.append(("record", point.point_id))
        return real_record(self, point, status)

    monkeypatch.setattr(runner, "_start", start)
    monkeypatch.setattr(runner._Results, "record", record)
    points = _points(4)
    outcome = run_points(points, tmp_path / "sweep", jobs=1)
    assert outcome.n_ok == 4
    ids = [p.point_id for p in points]
    # one job: point k+1 is handed to the slot before point k is recorded, the last alone
    assert events == [("start", ids[0]), ("start", ids[1]), ("record", ids[0]),
                      ("start", ids[2]), ("record", ids[1]), ("start", ids[3]),
                      ("record", ids[2]), ("record", ids[3])]
    assert list(outcome.results["status"]) == ["ok"] * 4


def _pid_and(value: int) -> tuple[int, int]:
    if value < 0:
        raise ValueError(f"negative: {value}")
    return os.getpid(), value * value


def _slow_pid(seconds: float) -> int:
    time.sleep(seconds)
    return os.getpid()


def test_in_background_runs_in_a_child_and_brings_back_value_and_error():
    call = in_background(_pid_and, (3,), jobs=2)
    pid, value = call.result()
    assert value == 9
    assert pid != os.getpid()
    with pytest.raises(ValueError, match="negative: -2"):
        in_background(_pid_and, (-2,), jobs=2).result()
    # one job: nothing forked, the call runs here when its result is asked for
    pid, value = in_background(_pid_and, (4,), jobs=1).result()
    assert (pid, value) == (os.getpid(), 16)


def _slow_unless_in(pid: int) -> int:
    if os.getpid() != pid:
        time.sleep(30.0)
    return os.getpid()


def test_a_background_child_that_was_killed_has_its_call_run_here():
    call = in_background(_slow_unless_in, (os.getpid(),), jobs=2)
    os.kill(call._process.pid, signal.SIGKILL)
    t0 = time.monotonic()
    assert call.result() == os.getpid()  # no answer from the child: computed here
    assert time.monotonic() - t0 < 10


def test_a_background_call_ignores_ctrl_c_and_close_stops_it():
    call = in_background(_slow_pid, (0.5,), jobs=2)
    os.kill(call._process.pid, signal.SIGINT)  # the parent decides what Ctrl-C means
    assert call.result() != os.getpid()
    slow = in_background(_slow_pid, (30.0,), jobs=2)
    process = slow._process
    t0 = time.monotonic()
    slow.close()
    assert time.monotonic() - t0 < 10
    assert process.exitcode == -signal.SIGKILL


def _touch_then_pid(path: str) -> int:
    Path(path).write_text("drawn\n")
    return os.getpid()


def test_start_all_runs_while_the_parent_works_and_keeps_the_order(tmp_path):
    files = [tmp_path / f"{k}.txt" for k in range(3)]
    calls = start_all([(_touch_then_pid, (str(f),)) for f in files], jobs=2)
    deadline = time.monotonic() + 20
    while not all(f.exists() for f in files) and time.monotonic() < deadline:
        time.sleep(0.02)  # the parent's own work; the calls run meanwhile
    assert all(f.exists() for f in files)  # before results() was asked
    pids = calls.results()
    assert len(pids) == 3 and os.getpid() not in pids
    here = start_all([(_touch_then_pid, (str(f),)) for f in files], jobs=1).results()
    assert here == [os.getpid()] * 3
