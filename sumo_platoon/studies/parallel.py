"""A few independent calls at once in processes forked from this one (the reproduction's figures).

Each call runs in a child forked from this process, so it sees every module already
imported here (``warm`` names more to import first, once, instead of once per child) and
the arguments are pickled only to reach it. Its return value comes back pickled; an
exception it raises is raised here, as if the call had run here. Off Linux (no fork) or
with one job, the calls run here one after another.

``call_all`` runs a list of calls and returns when all are done. ``Painters`` forks its
processes when it is made, long before the calls come: the reproduction makes it before
its sweep, so the processes import matplotlib and draw Figure 2 on the core the sweep's
start leaves idle, and at the end take the other figures while this process writes the
tables (a pool made there cost 0.45 s of imports on one core before the first figure).
"""

from __future__ import annotations

import contextlib
import importlib
import signal
from collections.abc import Callable, Sequence
from typing import Any

Call = tuple[Callable[..., Any], tuple]


def _forking(jobs: int, n_calls: int) -> bool:
    from sumo_platoon.studies.runner import default_start_method

    return jobs > 1 and n_calls > 1 and default_start_method() == "fork"


def call_all(calls: Sequence[Call], jobs: int, warm: Sequence[str] = ()) -> list[Any]:
    """``[f(*args) for f, args in calls]``, ``jobs`` calls at a time, in the given order."""
    for name in warm:
        importlib.import_module(name)
    if not _forking(jobs, len(calls)):
        return [f(*args) for f, args in calls]
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor

    with ProcessPoolExecutor(max_workers=min(int(jobs), len(calls)),
                             mp_context=multiprocessing.get_context("fork")) as pool:
        futures = [pool.submit(f, *args) for f, args in calls]
        return [fut.result() for fut in futures]


def _serve(conn: Any, warm: Sequence[str]) -> None:
    """A painter: import ``warm``, then run each (f, args) received, answering
    ("ok", value) or ("error", exception), until a None or the pipe's end."""
    # Ctrl-C is the parent's to handle (an interrupted sweep still writes what finished)
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    for name in warm:
        importlib.import_module(name)
    while True:
        try:
            msg = conn.recv()
        except (EOFError, OSError):
            break
        if msg is None:
            break
        f, args = msg
        try:
            out = ("ok", f(*args))
        except Exception as exc:  # noqa: BLE001 - raised again in the parent
            out = ("error", exc)
        try:
            conn.send(out)
        except Exception as exc:  # noqa: BLE001 - a value or an error that does not pickle
            conn.send(("error", RuntimeError(f"{f.__name__}: its result could not be sent "
                                             f"back: {exc}")))
    conn.close()


class Painters:
    """``jobs`` processes forked now, each importing ``warm``; ``submit`` hands them calls
    (to a free one at once, else queued until ``submit`` or ``results`` finds one free),
    ``results`` waits for every call submitted and returns their values in submission
    order. A call's exception is raised by ``results``; a process that died
    (killed) has its call run here instead. Without fork, or with one job, the calls run
    here in ``results``. ``close`` ends the processes (a context manager does it)."""

    def __init__(self, jobs: int, warm: Sequence[str] = ()) -> None:
        self._calls: list[Call] = []
        self._results: dict[int, Any] = {}
        self._queue: list[int] = []
        self._free: list[Any] = []
        self._busy: dict[Any, int] = {}  # connection -> index of the call it runs
        self._processes: list[Any] = []
        if not _forking(jobs, 2):
            return
        import multiprocessing

        ctx = multiprocessing.get_context("fork")
        for _ in range(int(jobs)):
            ours, theirs = ctx.Pipe()
            process = ctx.Process(target=_serve, args=(theirs, tuple(warm)), daemon=True)
            process.start()
            theirs.close()  # only the painter holds its end: its death is an EOF here
            self._processes.append((process, ours))
            self._free.append(ours)

    def __enter__(self) -> Painters:
        return self

    def __exit__(self, *exc: Any) -> None:
        self.close()

    def submit(self, f: Callable[..., Any], args: tuple) -> None:
        self._calls.append((f, args))
        self._queue.append(len(self._calls) - 1)
        self._dispatch()

    def _dispatch(self) -> None:
        while self._queue and self._free:
            conn = self._free.pop(0)
            index = self._queue.pop(0)
            try:
                conn.send(self._calls[index])
            except OSError:  # the painter is gone: the call waits for another (or here)
                self._queue.insert(0, index)
                continue
            self._busy[conn] = index

    def results(self) -> list[Any]:
        from multiprocessing.connection import wait

        while self._busy or self._queue:
            if not self._busy and not self._free:  # every painter is gone: here
                for index in self._queue:
                    f, args = self._calls[index]
                    self._results[index] = f(*args)
                self._queue = []
                break
            for conn in wait(list(self._busy)):
                index = self._busy.pop(conn)
                try:
                    kind, value = conn.recv()
                except (EOFError, OSError):
                    kind, value = "lost", None
                if kind == "ok":
                    self._results[index] = value
                    self._free.append(conn)
                elif kind == "error":
                    self._free.append(conn)
                    raise value
                else:  # the painter died with the call: run it here
                    f, args = self._calls[index]
                    self._results[index] = f(*args)
            self._dispatch()
        out = [self._results[k] for k in range(len(self._calls))]
        self._calls, self._results = [], {}
        return out

    def close(self) -> None:
        """End the painters: asked by a None, killed if they do not end within 5 s (one
        still drawing a call nobody waits for any more is killed at once)."""
        for process, conn in self._processes:
            if conn in self._busy:
                with contextlib.suppress(OSError):
                    process.kill()
            with contextlib.suppress(OSError):
                conn.send(None)
        for process, conn in self._processes:
            process.join(5.0)
            if process.is_alive():
                process.kill()
                process.join()
            conn.close()
        self._processes, self._free, self._busy = [], [], {}
