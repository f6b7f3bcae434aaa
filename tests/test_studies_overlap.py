"""The reproduction's parent overlapping its own work with the workers'.

- a worker that finished a point gets its next point before the scheduler records the
  finished one (recording reads both MOE tables back: 10-40 ms the worker waited);
- ``parallel.Painters``: the figures' processes forked before the sweep (Figure 2 drawn
  while the sweep starts), the other figures drawing while the parent writes the tables,
  each call's value or error back in the parent.
"""

from __future__ import annotations

import os
import signal
import time
from pathlib import Path

import pytest

from sumo_platoon.studies import runner
from sumo_platoon.studies.parallel import Painters, call_all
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


def _slow_unless_in(pid: int) -> int:
    if os.getpid() != pid:
        time.sleep(30.0)
    return os.getpid()


def _touch_then_pid(path: str) -> int:
    Path(path).write_text("drawn\n")
    return os.getpid()


def _imported(name: str) -> bool:
    import sys

    return name in sys.modules


def test_painters_run_calls_in_their_processes_in_order_while_the_parent_works(tmp_path):
    files = [tmp_path / f"{k}.txt" for k in range(5)]
    with Painters(2, warm=("email.mime.text",)) as painters:
        # forked at once: they import what they are told before any call comes
        assert painters.results() == []
        painters.submit(_imported, ("email.mime.text",))
        assert painters.results() == [True]
        for f in files:
            painters.submit(_touch_then_pid, (str(f),))
        deadline = time.monotonic() + 20
        while not all(f.exists() for f in files[:2]) and time.monotonic() < deadline:
            time.sleep(0.02)  # the parent's own work; the calls run meanwhile
        # one call per painter started at once, before results() was asked; the others
        # wait for a free painter (handed out by submit and results)
        assert all(f.exists() for f in files[:2])
        pids = painters.results()
        assert len(pids) == 5 and os.getpid() not in pids and len(set(pids)) <= 2
        painters.submit(_pid_and, (3,))
        painters.submit(_pid_and, (4,))
        assert [v for _, v in painters.results()] == [9, 16]  # in submission order
        processes = [p for p, _ in painters._processes]
    assert all(p.exitcode == 0 for p in processes)  # asked to end, and ended


def test_a_painters_error_is_raised_here_and_one_job_runs_here(tmp_path):
    with Painters(2) as painters:
        painters.submit(_pid_and, (-2,))
        with pytest.raises(ValueError, match="negative: -2"):
            painters.results()
    with Painters(1) as painters:  # one job: nothing forked, the calls run in results()
        painters.submit(_pid_and, (5,))
        assert painters._processes == []
        assert painters.results() == [(os.getpid(), 25)]


def test_a_killed_painter_has_its_call_run_here_and_close_stops_a_busy_one():
    with Painters(2) as painters:
        painters.submit(_slow_unless_in, (os.getpid(),))
        (victim, conn), = [(p, c) for p, c in painters._processes if c in painters._busy]
        os.kill(victim.pid, signal.SIGKILL)
        t0 = time.monotonic()
        assert painters.results() == [os.getpid()]  # no answer from it: computed here
        assert time.monotonic() - t0 < 10
        painters.submit(_pid_and, (2,))  # the other painter still works
        assert painters.results()[0][1] == 4
    busy = Painters(2)
    busy.submit(_slow_unless_in, (os.getpid(),))
    process = next(p for p, c in busy._processes if c in busy._busy)
    os.kill(process.pid, signal.SIGINT)  # Ctrl-C is the parent's: the painter goes on
    time.sleep(0.3)
    assert process.is_alive()
    t0 = time.monotonic()
    busy.close()  # nobody waits for its call any more: killed, not waited for 30 s
    assert time.monotonic() - t0 < 10
    assert process.exitcode == -signal.SIGKILL


def test_records_are_to_dict_records_value_for_value_and_type_for_type():
    import numpy as np
    import pandas as pd

    table = pd.DataFrame({
        "scope": ["platoon", "platoon", "system"],
        "platoon": pd.array([0, 1, None], dtype="Int64"),
        "n_members": [4, 4, 8],
        "Q_vehps": [1.25, np.nan, 0.1 + 0.2],
        "ok": [True, False, True],
        "note": ["a", None, "c"],
    })
    # what read_csv gives (numpy and string columns), and a nullable integer column
    for frame in (table.drop(columns="platoon"), table):
        expected = frame.to_dict("records")
        got = runner._records(frame)
        assert [list(r) for r in got] == [list(r) for r in expected]  # the columns' order
        for g, e in zip(got, expected, strict=True):
            for key in e:
                assert type(g[key]) is type(e[key]), key
                assert g[key] is e[key] or g[key] == e[key] or (g[key] != g[key] and e[key] != e[key])
        assert got[2]["Q_vehps"] == 0.1 + 0.2 and type(got[0]["n_members"]) is int
        assert runner._records(frame.iloc[:0]) == []
    assert runner._records(table)[2]["platoon"] is None  # as pandas boxes Int64's NA


def test_call_all_forks_for_two_calls_and_two_jobs_and_runs_one_call_or_one_job_here():
    here = os.getpid()
    calls = [(_pid_and, (2,)), (_pid_and, (3,)), (_pid_and, (4,))]
    forked = call_all(calls, 2, warm=("email.mime.text",))
    assert [v for _, v in forked] == [4, 9, 16]  # in the given order
    assert here not in {pid for pid, _ in forked}
    assert call_all(calls, 1) == [(here, 4), (here, 9), (here, 16)]  # one job: here
    assert call_all(calls[:1], 2) == [(here, 4)]  # one call: no pool for it
    assert call_all([], 2) == []
    with pytest.raises(ValueError, match="negative: -1"):
        call_all([(_pid_and, (1,)), (_pid_and, (-1,))], 2)


def test_records_take_pandas_own_path_only_for_extension_columns_other_than_strings(monkeypatch):
    import pandas as pd

    calls = []
    real = pd.DataFrame.to_dict

    def to_dict(self, *args, **kwargs):
        calls.append(list(self.columns))
        return real(self, *args, **kwargs)
    monkeypatch.setattr(pd.DataFrame, "to_dict", to_dict)
    numpy_table = pd.DataFrame({"scope": ["system"], "Q_vehps": [0.5], "n": [3]})
    assert runner._records(numpy_table) == [{"scope": "system", "Q_vehps": 0.5, "n": 3}]
    strings = numpy_table.astype({"scope": "string"})
    assert runner._records(strings) == [{"scope": "system", "Q_vehps": 0.5, "n": 3}]
    assert calls == []  # numpy and string columns: the one object array
    nullable = numpy_table.astype({"n": "Int64"})
    assert runner._records(nullable) == [{"scope": "system", "Q_vehps": 0.5, "n": 3}]
    assert calls == [["scope", "Q_vehps", "n"]]  # a nullable integer: pandas' own


@pytest.mark.parametrize("first_fails", [False, True])
def test_a_point_settled_but_not_recorded_at_ctrl_c_is_recorded_and_counted_once(
        tmp_path, monkeypatch, first_fails):
    import json

    from sumo_platoon.studies.runner import point_dir

    points = _points(2)
    if first_fails:  # a SUMO-driven leader with the base's profile: refused in the worker
        points[0] = SweepPoint(index=0, base=BASE, values={"platoon.n": 3},
                               overrides={"platoon.n": 3, "duration_s": 5.0, "leader.kind": "sumo"},
                               backend="reference", measures={})
    real_record = runner._Results.record
    calls = []

    def record(self, point, status):
        calls.append(point.point_id)
        if len(calls) == 1:  # Ctrl-C after the point settled, before its row
            raise KeyboardInterrupt
        return real_record(self, point, status)

    monkeypatch.setattr(runner._Results, "record", record)
    out = tmp_path / "sweep"
    outcome = run_points(points, out, jobs=1)
    assert outcome.interrupted
    rows = outcome.results.set_index("point_id")["status"]
    assert rows[points[0].point_id] == ("failed" if first_fails else "ok")
    assert calls.count(points[0].point_id) == 2  # the interrupted call, then once more
    done = [p for p in points if (point_dir(out, p) / "done.json").exists()
            and json.loads((point_dir(out, p) / "done.json").read_text())["status"] == "ok"]
    assert outcome.n_ok == len(done)  # each finished point counted once
    assert outcome.n_failed == int(first_fails)


def test_a_points_row_leads_with_the_system_measures_then_each_platoons(tmp_path):
    import numpy as np
    import pandas as pd

    moe = pd.DataFrame({"scope": ["platoon", "platoon", "system"], "platoon": [1.0, 0.0, np.nan],
                        "Q_vehps": [0.25, 0.5, 0.75], "conv_vtmicro": ["x", "x", "x"]})
    paper = moe.assign(fuel_paper=[1.0, 2.0, 3.0])
    row = runner._measure_row(tmp_path, tables=(moe, paper))
    assert list(row.items()) == [
        ("Q_vehps", 0.75), ("p1.Q_vehps", 0.25), ("p0.Q_vehps", 0.5),  # system first
        ("fuel_paper", 3.0), ("p1.fuel_paper", 1.0), ("p0.fuel_paper", 2.0)]
