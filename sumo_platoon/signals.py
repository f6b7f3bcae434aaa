"""Signals a run must survive with an honest record: SIGTERM, SIGHUP and SIGXFSZ.

- SIGTERM (what ``timeout``, schedulers and ``kill`` send) and SIGHUP (the terminal went
  away) are handled like SIGINT: they raise ``Interrupted`` (a ``KeyboardInterrupt``, so
  every ``except KeyboardInterrupt`` that closes SUMO and records "failed" sees it too),
  naming the signal. Python's default for them is to die at once, leaving a manifest at
  "running" forever.
- SIGXFSZ (a write past the file-size limit, ``ulimit -f``) is ignored: its default kills
  the process without a word; ignored, the write fails with ``OSError(EFBIG)``, which the
  run records as "failed" naming the file.

``handling()`` installs all three for the length of a block (main thread only: Python
allows signal handlers nowhere else) and restores what was there. ``deferred()`` holds an
interrupt back across a few renames that must not be cut in half, and raises it after.
"""

from __future__ import annotations

import contextlib
import os
import signal
import threading
from collections.abc import Iterator

HANDLED = (signal.SIGTERM, signal.SIGHUP)


class Interrupted(KeyboardInterrupt):
    """A run stopped by a signal; ``signum`` says which (SIGINT for Ctrl-C)."""

    def __init__(self, signum: int = signal.SIGINT):
        super().__init__(signal.Signals(signum).name)
        self.signum = int(signum)

    @property
    def name(self) -> str:
        return signal.Signals(self.signum).name

    @property
    def exit_code(self) -> int:
        return 128 + self.signum  # what a shell reports for a process ended by it


def describe(exc: BaseException) -> str:
    """'interrupted (Ctrl-C)' or 'interrupted (SIGTERM)': the reason a manifest records."""
    if isinstance(exc, Interrupted) and exc.signum != signal.SIGINT:
        return f"interrupted ({exc.name})"
    return "interrupted (Ctrl-C)"


def interrupt_behind(exc: BaseException) -> KeyboardInterrupt | None:
    """The Ctrl-C (or a signal's ``Interrupted``) an exception was raised while
    handling, if any: a C extension interrupted mid-call may answer with an error of its
    own (numba loading a kernel from its cache raised ``SystemError``), which is still the
    user's interrupt (exit code 130, "interrupted"), not a bug."""
    seen: set[int] = set()
    while exc is not None and id(exc) not in seen:
        if isinstance(exc, KeyboardInterrupt):
            return exc
        seen.add(id(exc))
        exc = exc.__cause__ or exc.__context__
    return None


_state = threading.local()


def _raise(signum, _frame) -> None:
    if getattr(_state, "deferring", False):
        _state.pending = signum
        return
    raise Interrupted(signum)


@contextlib.contextmanager
def handling() -> Iterator[None]:
    """SIGTERM and SIGHUP raise ``Interrupted``; SIGXFSZ is ignored; both as long as the
    block runs. Outside the main thread it does nothing (the caller's process decides)."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    previous = {s: signal.getsignal(s) for s in (*HANDLED, signal.SIGXFSZ)}
    try:
        for s in HANDLED:
            signal.signal(s, _raise)
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
        yield
    finally:
        for s, handler in previous.items():
            signal.signal(s, handler if handler is not None else signal.SIG_DFL)


@contextlib.contextmanager
def deferred() -> Iterator[None]:
    """Hold SIGTERM/SIGHUP (when ``handling`` is active) and SIGINT back until the block
    ends, then raise the first that came. For a handful of renames, not for long work."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    old_int = signal.getsignal(signal.SIGINT)
    _state.deferring, _state.pending = True, None
    try:
        signal.signal(signal.SIGINT, _raise)
        yield
    finally:
        _state.deferring = False
        signal.signal(signal.SIGINT, old_int if old_int is not None else signal.SIG_DFL)
        pending, _state.pending = _state.pending, None
    if pending is not None:
        raise Interrupted(pending)


def die_by(exc: Interrupted) -> None:
    """End this process by the signal that interrupted it, as if there had been no handler
    (a parent waiting on it then sees the signal, not an exit code)."""
    signal.signal(exc.signum, signal.SIG_DFL)
    os.kill(os.getpid(), exc.signum)
