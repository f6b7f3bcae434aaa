"""Hooks into the engine's step loop (timing, tracing, probes, the GUI's colours)."""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from sumo_platoon.sumo.engine import Engine
    from sumo_platoon.sumo.run_state import RunState


STAGES = ("sense", "form", "decide", "actuate", "sumo_step", "after_step")  # the loop's order


class StepObserver:
    """A hook into the step loop (timing, tracing, probes): override what you need."""

    def wrap(self, stage: str, run_stage: Callable) -> Callable:  # once, before the loop
        """The function the loop calls for ``stage`` (one of STAGES): ``run_stage`` itself,
        or a wrapper around it that times, traces or probes it."""
        return run_stage

    def started(self, engine: Engine, state: RunState) -> None:  # after SUMO's first step
        pass

    def stepped(self, engine: Engine, state: RunState, step: int) -> None:  # after each step
        pass

    def stopped(self, engine: Engine, state: RunState) -> None:  # the loop ended, SUMO open
        pass

    def finished(self, engine: Engine, state: RunState) -> None:  # SUMO closed
        pass


class StageClock:
    """Seconds spent in each stage of the step loop, summed over the steps (the manifest's
    ``timing_s``): a lap clock. The loop reads ``read`` at each boundary between two stages
    (seven reads a step) and hands its laps over with ``add`` when it ends, so nothing
    stands between the loop and its stages: the wrappers this clock once put around every
    stage cost 3-4 % of a 10-CAV step (docs/performance.md, "Sixth pass"). What the loop
    does between two stages (the progress callback, the observers' ``stepped``) counts in
    none; another observer's wrapper around a stage counts in that stage."""

    def __init__(self, clock: Callable[[], float] = time.perf_counter):
        self.spent_s: dict[str, float] = dict.fromkeys(STAGES, 0.0)
        self.read = clock

    def add(self, laps_s: Sequence[float]) -> None:
        """Add one run's seconds per stage, in the order of ``STAGES``."""
        if len(laps_s) != len(STAGES):
            raise ValueError(f"{len(laps_s)} laps for the loop's {len(STAGES)} stages "
                             f"({', '.join(STAGES)})")
        for stage, seconds in zip(STAGES, laps_s, strict=True):
            self.spent_s[stage] += seconds
