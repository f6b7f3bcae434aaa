"""Hooks into the engine's step loop (timing, tracing, probes, the GUI's colours)."""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from sumo_platoon.sumo.engine import Engine
    from sumo_platoon.sumo.run_state import RunState


class StepObserver:
    """A hook into the step loop (timing, tracing, probes): override what you need."""

    def started(self, engine: Engine, state: RunState) -> None:  # after SUMO's first step
        pass

    def stepped(self, engine: Engine, state: RunState, step: int) -> None:  # after each step
        pass

    def stopped(self, engine: Engine, state: RunState) -> None:  # the loop ended, SUMO open
        pass

    def finished(self, engine: Engine, state: RunState) -> None:  # SUMO closed
        pass


STAGES = ("sense", "form", "decide", "actuate", "sumo_step", "after_step")


class StageClock(StepObserver):
    """Wall-clock seconds spent in each stage of the step loop (the manifest's
    ``timing_s``): the loop marks where a step begins and names each stage as it ends.
    What lies between stages (progress, the other observers) is counted in the next one;
    what follows the last stage of a step, in none."""

    def __init__(self, clock: Callable[[], float] = time.perf_counter):
        self.spent_s: dict[str, float] = dict.fromkeys(STAGES, 0.0)
        self._clock = clock
        self._last = 0.0

    def mark(self) -> None:
        self._last = self._clock()

    def lap(self, stage: str) -> None:
        now = self._clock()
        self.spent_s[stage] += now - self._last
        self._last = now
