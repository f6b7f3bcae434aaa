"""The engine's StageClock (sumo/observers.py): it wraps each stage of the step loop and
sums the seconds spent inside it; what the loop does between two stages counts in none."""

from __future__ import annotations

import pytest

from sumo_platoon.sumo.observers import STAGES, StageClock, StepObserver


def test_each_stage_counts_only_the_time_inside_its_own_calls():
    ticks = iter([10.0, 10.5, 11.5, 13.5, 20.0, 20.25, 21.25, 22.0])
    clock = StageClock(clock=lambda: next(ticks))
    assert clock.spent_s == dict.fromkeys(STAGES, 0.0)
    sense = clock.wrap("sense", lambda x: x + 1)
    decide = clock.wrap("decide", lambda x, y: x * y)
    for _ in range(2):
        assert sense(1) == 2  # the stage's own result, its arguments passed on
        assert decide(3, 4) == 12
    # 10.5 -> 11.5 and 13.5 -> 20 (between the stages, between the steps) count nowhere
    assert clock.spent_s == {**dict.fromkeys(STAGES, 0.0), "sense": 0.75, "decide": 2.75}


def test_a_stage_the_loop_does_not_have_is_refused():
    with pytest.raises(ValueError, match="'decision'.*sense, form, decide"):
        StageClock().wrap("decision", lambda: None)


def test_an_observer_leaves_a_stage_as_it_is_unless_it_wraps_it():
    def stage():
        return 7

    assert StepObserver().wrap("sense", stage) is stage


def test_the_stages_are_the_manifest_s_timing_keys():
    assert STAGES == ("sense", "form", "decide", "actuate", "sumo_step", "after_step")
