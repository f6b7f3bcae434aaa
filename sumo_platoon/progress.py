"""A one-line progress bar on stderr, without dependencies.

It stays silent for the first ``delay_s`` seconds (short runs print nothing), redraws at
most every ``min_interval_s``, and draws only on a terminal unless forced.
"""

from __future__ import annotations

import sys
import time
from typing import TextIO


class ProgressBar:
    def __init__(
        self,
        total: int,
        label: str = "",
        stream: TextIO | None = None,
        delay_s: float = 2.0,
        min_interval_s: float = 0.2,
        width: int = 30,
        force: bool = False,
    ):
        self.total = max(int(total), 1)
        self.label = label
        self.stream = stream if stream is not None else sys.stderr
        self.delay_s = delay_s
        self.min_interval_s = min_interval_s
        self.width = width
        isatty = getattr(self.stream, "isatty", lambda: False)
        self.enabled = force or bool(isatty())
        self._t0 = time.monotonic()
        self._last = -1.0
        self._drawn = False
        self._done = -1

    def __call__(self, done: int) -> None:
        self.update(done)

    def update(self, done: int) -> None:
        if not self.enabled:
            return
        now = time.monotonic()
        if now - self._t0 < self.delay_s or now - self._last < self.min_interval_s:
            return
        self._last = now
        self._draw(done, now)

    def _draw(self, done: int, now: float) -> None:
        self._done = done
        frac = min(max(done / self.total, 0.0), 1.0)
        filled = int(round(frac * self.width))
        elapsed = now - self._t0
        eta = elapsed * (1 - frac) / frac if frac > 0 else float("nan")
        eta_text = f"{eta:5.0f} s left" if eta == eta else "   ? s left"
        bar = "#" * filled + "-" * (self.width - filled)
        self.stream.write(f"\r{self.label} [{bar}] {100 * frac:5.1f}% {eta_text}")
        self.stream.flush()
        self._drawn = True

    def close(self) -> None:
        """End the line if anything was drawn."""
        if self._drawn:
            if self._done < self.total:
                self._draw(self.total, time.monotonic())
            self.stream.write("\n")
            self.stream.flush()
            self._drawn = False


# ---------------------------------------------------------------------------------------
# tqdm bars (tqdm.auto: a widget in a notebook, text on a terminal) for run, sweep and
# reproduce. The CLI's -q turns every bar off (``set_quiet``); elsewhere a bar is drawn
# when stderr is a terminal or a notebook is the frontend, unless the caller says.

_quiet = False


def set_quiet(quiet: bool) -> None:
    """Switch every bar of this process off (the CLI's ``-q``)."""
    global _quiet
    _quiet = bool(quiet)


def _in_notebook() -> bool:
    try:
        from IPython import get_ipython  # type: ignore[import-not-found]
    except ImportError:
        return False
    shell = get_ipython()
    return shell is not None and type(shell).__name__ == "ZMQInteractiveShell"


def bars_wanted(force: bool | None = None) -> bool:
    """Draw a bar? ``force`` True/False decides; None: on a terminal or in a notebook."""
    if _quiet:
        return False
    if force is not None:
        return bool(force)
    return bool(getattr(sys.stderr, "isatty", lambda: False)()) or _in_notebook()


class StepBar:
    """Steps of one SUMO run: ``bar(k, n)`` is the engine's ``progress`` callback."""

    def __init__(self, total: int, label: str = "", enabled: bool | None = None):
        from tqdm.auto import tqdm

        self.bar = tqdm(total=int(total), desc=label, unit="step", disable=not bars_wanted(enabled),
                        leave=False, mininterval=0.5, delay=1.0)

    def __call__(self, done: int, total: int | None = None) -> None:
        self.bar.update(int(done) - self.bar.n)

    def close(self) -> None:
        self.bar.close()


class StudyBar:
    """Points of a sweep or a reproduction: how many finished of how many, how many failed.

    ``progress(done, todo)`` is ``run_points``'s ``progress`` (points finished in this
    invocation, of those it runs: the bar starts at the points completed before) and
    ``status(point, status)`` its ``on_status`` (counts ok and failed)."""

    def __init__(self, total: int, label: str = "", enabled: bool | None = None):
        from tqdm.auto import tqdm

        self.total = int(total)
        self.ok = 0
        self.failed = 0
        self.bar = tqdm(total=self.total, desc=label, unit="pt", disable=not bars_wanted(enabled),
                        mininterval=0.2, delay=0.5)

    def progress(self, done: int, todo: int) -> None:
        self.bar.update(int(done) + (self.total - int(todo)) - self.bar.n)

    def status(self, point: object, status: dict) -> None:
        if status.get("status") == "ok":
            self.ok += 1
        else:
            self.failed += 1
        self.bar.set_postfix(ok=self.ok, failed=self.failed, refresh=False)

    def close(self) -> None:
        self.bar.close()
