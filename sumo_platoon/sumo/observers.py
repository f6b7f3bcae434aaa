"""Hooks into the engine's step loop (timing, tracing, probes, the GUI's colours)."""

from __future__ import annotations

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
