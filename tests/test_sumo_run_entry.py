"""The one entry to a SUMO run (sumo/run_entry.py) without SUMO: the default run folder,
what ``run`` hands the engine (the progress bar or callback, the pre-check's warnings),
and ``run_scenario``'s result, with the engine and the run folder's claim stood in."""

from __future__ import annotations

from datetime import UTC, datetime
from pathlib import Path
from types import SimpleNamespace as NS

import pytest

from sumo_platoon.scenario import load_scenario
from sumo_platoon.sumo import run_entry

ROOT = Path(__file__).resolve().parent.parent
HYBRID = ROOT / "scenarios" / "scenario2-hybrid.toml"


class _Clock:
    @staticmethod
    def now(tz=None):
        return datetime(2026, 12, 22, 9, 30, 5, tzinfo=UTC)


def test_the_default_run_folder_is_the_name_and_the_time_made_unique(monkeypatch, tmp_path):
    monkeypatch.setattr(run_entry, "datetime", _Clock)
    scenario = NS(name="hybrid run/one")
    first = run_entry.default_run_dir(scenario, tmp_path)
    assert first == tmp_path / "hybrid_run_one-20261222-093005"
    first.mkdir()
    second = run_entry.default_run_dir(scenario, tmp_path)
    assert second == tmp_path / "hybrid_run_one-20261222-093005-2"
    second.mkdir()
    assert run_entry.default_run_dir(scenario, tmp_path).name == "hybrid_run_one-20261222-093005-3"
    assert run_entry.default_run_dir(NS(name=""), tmp_path).name == "run-20261222-093005"
    assert run_entry.default_run_dir(NS(name="é"), tmp_path).name == "_-20261222-093005"


class _Bar:
    made: list = []

    def __init__(self, total, label="", enabled=None):
        self.total, self.label, self.enabled, self.closed = total, label, enabled, False
        _Bar.made.append(self)

    def __call__(self, done, total=None):
        pass

    def close(self):
        self.closed = True


@pytest.fixture
def handed(monkeypatch):
    """run() with the pre-check and the run stood in: what it handed run_scenario."""
    import sumo_platoon.progress

    seen = {}

    def run_scenario(scenario, run_dir, options):
        seen.update(scenario=scenario, run_dir=run_dir, options=options)
        return "the result"

    monkeypatch.setattr(run_entry, "run_scenario", run_scenario)
    monkeypatch.setattr(run_entry, "check_before_run", lambda sc, strict, warn: ["finding"])
    monkeypatch.setattr(run_entry, "precheck_messages", lambda findings: [f"{findings[0]}!"])
    monkeypatch.setattr(sumo_platoon.progress, "StepBar", _Bar)
    _Bar.made = []
    return seen


def test_run_hands_the_engine_a_bar_of_the_scenarios_steps(handed, tmp_path):
    scenario = load_scenario(HYBRID, ["duration_s=12", "step_s=0.05"])
    assert run_entry.run(scenario, tmp_path / "out", progress=True) == "the result"
    (bar,) = _Bar.made
    assert bar.total == 240 and bar.label == scenario.name  # 12 s / 0.05 s
    assert bar.enabled is True and bar.closed
    assert handed["options"].progress is bar and handed["options"].warnings == ("finding!",)
    assert handed["run_dir"] == (tmp_path / "out").absolute()
    run_entry.run(scenario, tmp_path / "out", progress="auto")  # a bar unless quiet
    assert _Bar.made[1].enabled is None and handed["options"].progress is _Bar.made[1]


def test_run_passes_a_callback_as_it_is_and_no_progress_as_none(handed, tmp_path):
    scenario = load_scenario(HYBRID, ["duration_s=12"])

    def callback(done, total):
        pass

    run_entry.run(scenario, "out", progress=callback, absolute=False)
    assert handed["options"].progress is callback and handed["run_dir"] == Path("out")
    run_entry.run(scenario, "out", progress=False, absolute=False)
    assert handed["options"].progress is None
    run_entry.run(scenario, "out", progress="never", absolute=False)  # not "auto": as given
    assert handed["options"].progress == "never"
    assert _Bar.made == []


def test_run_scenario_returns_the_claimed_folder_and_the_marked_manifest(monkeypatch, tmp_path):
    scenario = load_scenario(HYBRID, ["duration_s=12"])

    class Engine:
        def __init__(self, sc, build, options):
            self.build = build

        def run(self):
            return NS(manifest={"status": "ok", "built_in": str(self.build)})

    class Slot:
        def finish(self, run_in):
            return tmp_path / "where", run_in(tmp_path / "build")

    monkeypatch.setattr(run_entry, "Engine", Engine)
    monkeypatch.setattr(run_entry.rundir, "claim", lambda run_dir: Slot())
    result = run_entry.run_scenario(scenario, tmp_path / "run")
    assert result.run_dir == tmp_path / "where"
    assert result.manifest == {"status": "ok", "built_in": str(tmp_path / "build")}
