"""Worker slots (one process per job running points in turn), the preload before the fork,
the throttled results tables and the figures drawn in parallel (studies/slots.py,
studies/parallel.py, studies/runner.py).

The reuse test runs real SUMO: a point run by a slot that has already run another point
must give the run a fresh interpreter gives, vehicle by vehicle and step by step."""

from __future__ import annotations

import json
import os
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from sumo_platoon.outputs.fcd import read_fcd
from sumo_platoon.studies import runner
from sumo_platoon.studies.parallel import call_all
from sumo_platoon.studies.runner import point_dir, run_points
from sumo_platoon.studies.sweep import SweepPoint

REPO = Path(__file__).resolve().parents[1]
BASE1 = REPO / "scenarios" / "scenario1-hybrid.toml"
BASE2 = REPO / "scenarios" / "scenario2-hybrid.toml"
linux_only = pytest.mark.skipif(not sys.platform.startswith("linux"), reason="fork")


def _sumo_point(index: int, n: int, platoons: int, base: Path = BASE2) -> SweepPoint:
    # 40 s of Scenario 2 reach its braking (vehicle 0 brakes at 1400 m, from 500 m at 30 m/s)
    return SweepPoint(index=index, base=base, values={"n": n, "platoons": platoons},
                      overrides={"duration_s": 40.0, "platoon.n": n, "platoons": platoons,
                                 "detectors.positions_m": [1000.0],
                                 "outputs.engine_log": False},
                      backend="sumo")


def _pid(out: Path, p: SweepPoint) -> int:
    return int(json.loads((point_dir(out, p) / "done.json").read_text())["pid"])


@linux_only
def test_a_slot_runs_points_in_turn_and_a_reused_process_gives_a_fresh_ones_run(tmp_path):
    first, second = _sumo_point(0, 6, 2), _sumo_point(1, 4, 1)
    slot = run_points([first, second], tmp_path / "slot", jobs=1)
    fresh = run_points([second], tmp_path / "fresh", jobs=1, start_method="spawn")
    assert slot.n_ok == 2 and fresh.n_ok == 1, slot.results["error"].tolist()
    # one process ran both points (the scheduler's own pid ran neither)
    assert _pid(tmp_path / "slot", first) == _pid(tmp_path / "slot", second) != os.getpid()
    assert _pid(tmp_path / "fresh", second) != _pid(tmp_path / "slot", second)
    a = read_fcd(point_dir(tmp_path / "slot", second) / "run" / "fcd.parquet")
    b = read_fcd(point_dir(tmp_path / "fresh", second) / "run" / "fcd.parquet")
    assert len(a) == len(b) == 5 * 401  # vehicle 0 and 4 members, t = 0 .. 40 s
    assert list(a["vehicle"]) == list(b["vehicle"]) and np.array_equal(a["time_s"], b["time_s"])
    for col in ("x_m", "odometer_m", "speed_mps", "accel_mps2"):
        assert np.max(np.abs(a[col].to_numpy() - b[col].to_numpy())) <= 1e-12, col
    # the platoon braked: the run is not a trivial cruise
    assert a["accel_mps2"].min() < -1.0
    moe_a = pd.read_csv(point_dir(tmp_path / "slot", second) / "run" / "moe.csv")
    moe_b = pd.read_csv(point_dir(tmp_path / "fresh", second) / "run" / "moe.csv")
    pd.testing.assert_frame_equal(moe_a, moe_b, check_exact=True)
    # the scheduler imported libsumo before forking (the preload) but never started it
    import libsumo

    assert "libsumo" in sys.modules and not libsumo.simulation.isLoaded()


def _reference_point(index: int, fails: bool = False) -> SweepPoint:
    overrides = {"duration_s": 5.0, "platoon.n": 3 + index}
    if fails:  # a SUMO-driven leader with the base's profile: refused when the point loads
        overrides["leader.kind"] = "sumo"
    return SweepPoint(index=index, base=BASE1, values={"i": index}, overrides=overrides,
                      backend="reference")


@linux_only
def test_a_failed_point_ends_its_slot_and_the_next_point_gets_a_fresh_process(tmp_path):
    points = [_reference_point(0), _reference_point(1), _reference_point(2, fails=True),
              _reference_point(3)]
    out = tmp_path / "out"
    outcome = run_points(points, out, jobs=1)
    assert list(outcome.results["status"]) == ["ok", "ok", "failed", "ok"]
    assert "leader.profile" in outcome.results["error"].iloc[2]  # refused in the worker
    failed = json.loads((point_dir(out, points[2]) / "failed.json").read_text())
    assert _pid(out, points[0]) == _pid(out, points[1]) == failed["pid"]
    assert _pid(out, points[3]) != failed["pid"]  # a new slot after the failure


def test_results_are_rewritten_within_their_interval_and_cost_and_always_at_the_end(
        tmp_path, monkeypatch):
    points = [_reference_point(0), _reference_point(1)]
    _, results, _ = runner.prepare(tmp_path, points)
    clock = [100.0]
    cost = [0.0]  # how long a write takes, on the fake clock
    fake = type("FakeTime", (), {"monotonic": staticmethod(lambda: clock[0]),
                                 "perf_counter": staticmethod(lambda: clock[0])})
    monkeypatch.setattr(runner, "time", fake)
    real_write = results._write

    def slow_write():
        clock[0] += cost[0]
        return real_write()

    monkeypatch.setattr(results, "_write", slow_write)
    csv = tmp_path / runner.RESULTS_CSV

    def written_after(dt_s: float) -> bool:
        csv.unlink(missing_ok=True)
        clock[0] += dt_s
        results.write_soon()
        return csv.exists()

    assert written_after(0.0)  # the first write
    assert set(pd.read_csv(csv)["status"]) == {"pending"} and len(pd.read_csv(csv)) == 2
    # a quick write: the interval binds
    assert not written_after(runner.WRITE_EVERY_S - 0.01)
    assert written_after(0.02)
    # a write of 0.1 s: the next starts 50 x 0.1 = 5 s after it started (2 % of the
    # scheduler's time), 4.9 s after it ended
    cost[0] = 0.1
    assert written_after(runner.WRITE_EVERY_S)
    cost[0] = 0.0
    assert not written_after(runner.WRITE_COST_RATIO * 0.1 - 0.1 - 0.01)
    assert written_after(0.02)
    monkeypatch.undo()
    # a real sweep's tables are complete at its end whatever the interval
    outcome = run_points(points, tmp_path / "sweep", jobs=2)
    assert outcome.n_ok == 2
    assert list(pd.read_csv(tmp_path / "sweep" / runner.RESULTS_CSV)["status"]) == ["ok", "ok"]


def _square_and_pid(x: int) -> tuple[int, int]:
    if x < 0:
        raise ValueError(f"negative {x}")
    return x * x, os.getpid()


@linux_only
def test_call_all_keeps_the_order_runs_in_forked_processes_and_raises_their_errors():
    out = call_all([(_square_and_pid, (k,)) for k in range(5)], jobs=2)
    assert [v for v, _ in out] == [0, 1, 4, 9, 16]
    pids = {pid for _, pid in out}
    assert os.getpid() not in pids and 1 <= len(pids) <= 2
    alone = call_all([(_square_and_pid, (3,))], jobs=2)  # one call: here, no pool
    assert alone == [(9, os.getpid())]
    assert call_all([(_square_and_pid, (k,)) for k in range(3)], jobs=1) == [
        (k * k, os.getpid()) for k in range(3)]
    with pytest.raises(ValueError, match="negative -2"):
        call_all([(_square_and_pid, (1,)), (_square_and_pid, (-2,))], jobs=2)
