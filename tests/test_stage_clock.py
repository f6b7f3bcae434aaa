"""The engine's StageClock (sumo/observers.py): the seconds between a step's mark and each
stage's end, per stage, summed over the steps; what lies between two steps is in none."""

from __future__ import annotations

from sumo_platoon.sumo.observers import STAGES, StageClock


def test_each_lap_is_the_time_since_the_last_mark_or_lap():
    ticks = iter([10.0, 10.5, 11.5, 20.0, 20.25, 21.25])
    clock = StageClock(clock=lambda: next(ticks))
    assert clock.spent_s == dict.fromkeys(STAGES, 0.0)
    for _ in range(2):
        clock.mark()
        clock.lap("sense")
        clock.lap("decide")
    # 10 -> 20 between the steps counts nowhere
    assert clock.spent_s == {**dict.fromkeys(STAGES, 0.0), "sense": 0.75, "decide": 2.0}


def test_the_stages_are_the_manifest_s_timing_keys():
    assert STAGES == ("sense", "form", "decide", "actuate", "sumo_step", "after_step")
