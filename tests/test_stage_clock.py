"""The engine's StageClock (sumo/observers.py): the loop reads it at each boundary between
two stages and sums the seconds of each; what the loop does between two stages (the
progress callback, the observers' ``stepped``) counts in none."""

from __future__ import annotations

import pytest
from conftest import built_network

from sumo_platoon.sumo.observers import STAGES, StageClock, StepObserver


def test_laps_add_up_stage_by_stage():
    clock = StageClock(clock=lambda: 0.0)
    assert clock.spent_s == dict.fromkeys(STAGES, 0.0)
    clock.add((0.5, 0.25, 2.0, 0.0, 8.0, 0.125))
    clock.add((0.5, 0.0, 1.0, 4.0, 0.0, 0.125))
    assert clock.spent_s == {"sense": 1.0, "form": 0.25, "decide": 3.0, "actuate": 4.0,
                             "sumo_step": 8.0, "after_step": 0.25}


def test_laps_of_another_number_of_stages_are_refused():
    with pytest.raises(ValueError, match="5 laps for the loop's 6 stages .sense, form"):
        StageClock().add((1.0,) * 5)
    with pytest.raises(ValueError, match="7 laps"):
        StageClock().add((1.0,) * 7)


def test_an_observer_leaves_a_stage_as_it_is_unless_it_wraps_it():
    def stage():
        return 7

    assert StepObserver().wrap("sense", stage) is stage


def test_the_stages_are_the_manifest_s_timing_keys():
    assert STAGES == ("sense", "form", "decide", "actuate", "sumo_step", "after_step")


# each stage of a real run advances a pretend clock by its own binary-exact amount; what
# lies between the stages advances it by far more, and must count nowhere
_INSIDE_S = {"sense": 1.0, "form": 2.0, "decide": 4.0, "actuate": 8.0, "sumo_step": 16.0,
             "after_step": 32.0}
_BETWEEN_S = 1024.0


class _PretendTime(StepObserver):
    def __init__(self):
        self.now_s = 0.0
        self.calls = dict.fromkeys(STAGES, 0)
        self.progressed: list[tuple[int, int]] = []

    def read(self) -> float:
        return self.now_s

    def wrap(self, stage, run_stage):
        def timed(*args):
            self.now_s += _INSIDE_S[stage]
            self.calls[stage] += 1
            return run_stage(*args)

        return timed

    def stepped(self, engine, state, step):
        self.now_s += _BETWEEN_S

    def progress(self, k, n):
        self.now_s += _BETWEEN_S
        self.progressed.append((k, n))


def test_a_real_run_counts_each_stage_s_own_time_and_nothing_between(tmp_path):
    from sumo_platoon.scenario.sumocfg import load_sumocfg
    from sumo_platoon.sumo.engine import Engine, RunOptions

    folder = built_network(tmp_path, "limits")
    sc = load_sumocfg(folder / "limits.sumocfg", ["duration_s=6"])
    pretend = _PretendTime()
    engine = Engine(sc, tmp_path / "run", RunOptions(compute_moe=False,
                                                     progress=pretend.progress),
                    observers=[pretend])
    engine.clock = StageClock(clock=pretend.read)
    result = engine.run()
    assert result.manifest["status"] == "ok", result.manifest.get("reason")
    # 60 steps: sense, form and decide also run at the last state, which is not stepped
    assert pretend.calls == {"sense": 61, "form": 61, "decide": 61, "actuate": 60,
                             "sumo_step": 60, "after_step": 60}
    assert result.manifest["timing_s"] == {
        stage: pretend.calls[stage] * _INSIDE_S[stage] for stage in STAGES}
    # and the time between the stages was there: 60 steps and the progress every 50
    assert pretend.progressed == [(0, 60), (50, 60)]
    assert pretend.now_s == sum(result.manifest["timing_s"].values()) + 62 * _BETWEEN_S
