"""Sweep files, the point folders, interruption and resumption, and a killed worker.

The machinery tests run the reference backend with short durations (the point is the
scheduler, not the physics); test_studies_backends.py runs real SUMO points.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest

from sumo_platoon.errors import ScenarioError
from sumo_platoon.studies.runner import LOCK_FILE, point_dir, run_points
from sumo_platoon.studies.sweep import apply_point, load_sweep, point_scenario, sweep_from_dict
from sumo_platoon.studies.worker import ATTEMPTS_LOG, RUNS_LOG, STALL_ENV

REPO = Path(__file__).resolve().parents[1]
BASE = REPO / "scenarios" / "scenario1-hybrid.toml"


def _sweep_file(tmp_path: Path, grid: str, extra: str = "", duration_s: float = 15.0) -> Path:
    path = tmp_path / "sweep.toml"
    path.write_text(f'name = "t"\nbase = "{BASE}"\nbackend = "reference"\n{extra}\n'
                    f"[fixed]\nduration_s = {duration_s}\n\n[grid]\n{grid}\n")
    return path


def _lines(path: Path) -> int:
    return len(path.read_text().splitlines()) if path.exists() else 0


def test_grid_cases_and_platoons_make_the_points(tmp_path):
    path = _sweep_file(tmp_path, '"platoon.n" = [4, 6]\nplatoons = [1, 2]\n',
                       extra='[[case]]\nlabel = "cs"\n"platoon.preset" = "cs-5.2"\n'
                             '[[case]]\nlabel = "hyb"\n"platoon.preset" = "hybrid-5.2"\n')
    spec = load_sweep(path)
    points = spec.points()
    assert len(points) == 2 * 2 * 2
    assert len({p.point_id for p in points}) == 8
    # ids depend on what a point computes, not on its place in the grid
    assert [p.point_id for p in load_sweep(path).points()] == [p.point_id for p in points]
    p = next(p for p in points if p.values == {"label": "cs", "platoon.preset": "cs-5.2",
                                                "platoon.n": 6, "platoons": 2})
    scenario = point_scenario(p)
    assert [s.params.system for s in scenario.platoons] == ["cs", "cs"]  # preset decided it
    assert [s.params.size for s in scenario.platoons] == [6, 6]
    assert scenario.duration_s == 15.0


def test_platoons_key_repeats_the_first_platoon_and_drops_the_rest():
    raw = {"platoon": [{"system": "hybrid", "n": 3}, {"system": "cs", "n": 9}]}
    out = apply_point(raw, {"platoons": 3, "platoon[2].n": 5})
    assert out["platoon"] == [{"system": "hybrid", "n": 3}] * 2 + [{"system": "hybrid", "n": 5}]
    assert raw["platoon"][1]["n"] == 9  # the base dict is not touched


def test_bad_sweep_files_are_refused_with_the_key(tmp_path):
    with pytest.raises(ScenarioError, match="grid.platoon.n"):
        sweep_from_dict({"base": str(BASE), "grid": {"platoon": {"n": []}}}, tmp_path / "s.toml")
    with pytest.raises(ScenarioError, match="did you mean 'grid'"):
        sweep_from_dict({"base": str(BASE), "gird": {}}, tmp_path / "s.toml")
    with pytest.raises(ScenarioError, match="backend"):
        sweep_from_dict({"base": str(BASE), "backend": "sumo-gui"}, tmp_path / "s.toml")
    with pytest.raises(ScenarioError, match="does not exist"):
        sweep_from_dict({"base": "nowhere.toml"}, tmp_path / "s.toml")


def _cli(path: Path, out: Path, env: dict | None = None, jobs: int = 2) -> subprocess.Popen:
    return subprocess.Popen(
        [sys.executable, "-m", "sumo_platoon", "sweep", str(path), "--jobs", str(jobs),
         "--out", str(out)],
        env={**os.environ, **(env or {})}, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
        text=True)


def _wait_for(predicate, timeout_s: float = 60.0) -> None:
    deadline = time.monotonic() + timeout_s
    while not predicate():
        if time.monotonic() > deadline:
            raise AssertionError("timed out waiting")
        time.sleep(0.05)


def _lock_is_free(path) -> bool:
    import fcntl

    with open(path, "a+") as handle:
        try:
            fcntl.flock(handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            return False
        fcntl.flock(handle, fcntl.LOCK_UN)
        return True


@pytest.mark.parametrize("how", [signal.SIGINT, signal.SIGKILL])
def test_interrupted_sweep_resumes_and_runs_every_point_exactly_once(tmp_path, how):
    path = _sweep_file(tmp_path, '"platoon.n" = [3, 4, 5]\n"platoon.cs.lam" = [0.1, 0.2]\n')
    out = tmp_path / "out"
    points = load_sweep(path).points()
    # point 4 stalls, so the sweep is surely still running when it is interrupted
    proc = _cli(path, out, env={STALL_ENV: "4:60"})
    done = lambda: [p for p in points if (point_dir(out, p) / "done.json").exists()]  # noqa: E731
    _wait_for(lambda: len(done()) >= 3)
    proc.send_signal(how)
    proc.communicate(timeout=30)
    if how == signal.SIGINT:
        assert proc.returncode == 130
        table = pd.read_csv(out / "results.csv")  # written before exiting, complete
        assert set(table["status"]) <= {"ok", "pending"}
        assert (table["status"] == "ok").sum() >= 3
    finished_before = {p.point_id for p in done()}
    # an orphaned worker notices its scheduler is gone and exits, releasing the sweep's lock
    # (it holds it on purpose: a second sweep beside it would run its point twice)
    _wait_for(lambda: _lock_is_free(out / LOCK_FILE))
    again = _cli(path, out)
    _, err = again.communicate(timeout=60)
    assert again.returncode == 0, err
    table = pd.read_csv(out / "results.csv")
    assert len(table) == len(points) and (table["status"] == "ok").all()
    for p in points:
        pdir = point_dir(out, p)
        assert _lines(pdir / RUNS_LOG) == 1, p.values  # computed exactly once
        if p.point_id in finished_before:
            assert _lines(pdir / ATTEMPTS_LOG) == 1  # never started again
    # a third invocation runs nothing
    third = run_points(points, out, jobs=2)
    assert third.n_reused == len(points) and third.n_ok == len(points)
    assert sum(_lines(point_dir(out, p) / RUNS_LOG) for p in points) == len(points)


def test_a_sigkilled_worker_fails_its_point_and_the_sweep_goes_on(tmp_path):
    path = _sweep_file(tmp_path, '"platoon.n" = [3, 4, 5, 6, 7]\n')
    out = tmp_path / "out"
    points = load_sweep(path).points()
    victim = points[2]
    proc = _cli(path, out, env={STALL_ENV: f"{victim.index}:60"})
    attempts = point_dir(out, victim) / ATTEMPTS_LOG
    _wait_for(lambda: _lines(attempts) == 1)
    pid = int(attempts.read_text().split("pid")[1].split()[0])
    os.kill(pid, signal.SIGKILL)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 1, err  # some point failed
    table = pd.read_csv(out / "results.csv").set_index("point_id")
    assert table.loc[victim.point_id, "status"] == "failed"
    assert "SIGKILL" in table.loc[victim.point_id, "error"]
    others = table.drop(index=victim.point_id)
    assert (others["status"] == "ok").all()
    assert others["DR"].notna().all()
    for p in points:
        if p is not victim:
            assert (point_dir(out, p) / "run" / "moe.csv").exists()


def test_a_point_that_does_not_validate_is_recorded_and_the_rest_run(tmp_path):
    # r = 3 is refused for a hybrid platoon: that point fails, the r = 2 point runs
    path = _sweep_file(tmp_path, '"platoon.r" = [2, 3]\n')
    points = load_sweep(path).points()
    from sumo_platoon.studies.sweep import check_points

    invalid = check_points(points)
    assert list(invalid) == [points[1].point_id]
    outcome = run_points(points, tmp_path / "out", jobs=1, invalid=invalid)
    assert list(outcome.results["status"]) == ["ok", "failed"]
    assert "platoon[0].r" in outcome.results["error"].iloc[1]


def test_a_second_sweep_into_the_same_folder_is_refused(tmp_path):
    import fcntl

    from sumo_platoon.errors import SimulationError
    from sumo_platoon.studies.runner import LOCK_FILE

    out = tmp_path / "out"
    out.mkdir()
    points = load_sweep(_sweep_file(tmp_path, '"platoon.n" = [3]\n')).points()
    with open(out / LOCK_FILE, "a+") as held:
        fcntl.flock(held, fcntl.LOCK_EX | fcntl.LOCK_NB)  # another scheduler holds it
        with pytest.raises(SimulationError, match="another sweep is running"):
            run_points(points, out)
    assert run_points(points, out).n_ok == 1  # released: it runs
