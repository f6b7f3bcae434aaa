"""Hooks into the engine's step loop (timing, tracing, probes, the GUI's colours)."""

from __future__ import annotations

import time
from collections.abc import Callable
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


class StageClock(StepObserver):
    """Seconds spent in each stage of the step loop, summed over the steps (the manifest's
    ``timing_s``), by wrapping each stage: the loop itself reads no clock. What lies
    between the stages (the progress callback, the other observers' ``stepped``) is in
    none; the engine wraps the stages with this clock first, so another observer's own
    wrapper is outside it."""

    def __init__(self, clock: Callable[[], float] = time.perf_counter):
        self.spent_s: dict[str, float] = dict.fromkeys(STAGES, 0.0)
        self._clock = clock

    def wrap(self, stage: str, run_stage: Callable) -> Callable:
        if stage not in self.spent_s:
            raise ValueError(f"stage {stage!r}: the loop's stages are {', '.join(STAGES)}")
        spent, clock = self.spent_s, self._clock

        def timed(*args):
            start = clock()
            out = run_stage(*args)
            spent[stage] += clock() - start
            return out

        timed.__name__ = timed.__qualname__ = f"timed_{stage}"
        return timed
