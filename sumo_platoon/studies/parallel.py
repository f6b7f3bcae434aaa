"""A few independent calls at once in processes forked from this one (the reproduction's figures).

Each call runs in a child forked from this process, so it sees every module already
imported here (``warm`` names more to import first, once, instead of once per child) and
the arguments are pickled only to reach it. Its return value comes back pickled; an
exception it raises is raised here by ``call_all`` (or ``Calls.results``), as if the call
had run here. Off Linux (no fork) or with one job, the calls run here one after another.

``start_all`` returns while the calls run, so this process can do its own work meanwhile;
``in_background`` runs one call in a single forked child started at once (the
reproduction's Figure 2, drawn on the core the sweep's start leaves idle).
"""

from __future__ import annotations

import contextlib
import importlib
import signal
from collections.abc import Callable, Sequence
from typing import Any


def _forking(jobs: int, n_calls: int) -> bool:
    from sumo_platoon.studies.runner import default_start_method

    return jobs > 1 and n_calls > 1 and default_start_method() == "fork"


class Calls:
    """Calls started by ``start_all``; ``results()`` waits for them, in the given order."""

    def __init__(self, calls: Sequence[tuple[Callable[..., Any], tuple]], jobs: int) -> None:
        self._calls = list(calls)
        self._pool = None
        self._futures: list[Any] = []
        if _forking(jobs, len(self._calls)):
            import multiprocessing
            from concurrent.futures import ProcessPoolExecutor

            self._pool = ProcessPoolExecutor(max_workers=min(int(jobs), len(self._calls)),
                                             mp_context=multiprocessing.get_context("fork"))
            self._futures = [self._pool.submit(f, *args) for f, args in self._calls]

    def results(self) -> list[Any]:
        if self._pool is None:
            return [f(*args) for f, args in self._calls]
        with self._pool:
            return [fut.result() for fut in self._futures]


def start_all(calls: Sequence[tuple[Callable[..., Any], tuple]], jobs: int,
              warm: Sequence[str] = ()) -> Calls:
    """The calls of ``call_all`` started, ``jobs`` at a time; their results from
    ``.results()`` (here, one after another, when forking is not possible)."""
    for name in warm:
        importlib.import_module(name)
    return Calls(calls, jobs)


def call_all(calls: Sequence[tuple[Callable[..., Any], tuple]], jobs: int,
             warm: Sequence[str] = ()) -> list[Any]:
    """``[f(*args) for f, args in calls]``, ``jobs`` calls at a time, in the given order."""
    return start_all(calls, jobs, warm).results()


def _serve_one(conn: Any, f: Callable[..., Any], args: tuple) -> None:
    # Ctrl-C is the parent's to handle (a sweep records what finished); this call is short
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        out = ("ok", f(*args))
    except Exception as exc:  # noqa: BLE001 - raised again in the parent by result()
        out = ("error", exc)
    try:
        conn.send(out)
    except Exception as exc:  # noqa: BLE001 - a value or an error that does not pickle
        conn.send(("error", RuntimeError(f"{f.__name__}: its result could not be sent back: {exc}")))
    conn.close()


class Background:
    """One call running in a forked child (``in_background``); ``result()`` waits for it."""

    def __init__(self, f: Callable[..., Any], args: tuple, fork: bool) -> None:
        self._f, self._args = f, args
        self._process = self._conn = None
        if fork:
            import multiprocessing

            ctx = multiprocessing.get_context("fork")
            self._conn, theirs = ctx.Pipe(duplex=False)
            self._process = ctx.Process(target=_serve_one, args=(theirs, f, args), daemon=True)
            self._process.start()
            theirs.close()  # only the child holds the sending end: its death is an EOF here

    def result(self) -> Any:
        """The call's value, or its exception raised here; a child that died without an
        answer (killed) has the call run here instead."""
        if self._process is None:
            return self._f(*self._args)
        try:
            kind, value = self._conn.recv()
        except (EOFError, OSError):
            kind, value = "lost", None
        finally:
            self._conn.close()
            self._process.join()
            self._process = None
        if kind == "ok":
            return value
        if kind == "error":
            raise value
        return self._f(*self._args)

    def close(self) -> None:
        """Stop the child if it still runs (the caller no longer wants the result)."""
        if self._process is not None:
            with contextlib.suppress(OSError):
                self._process.kill()
            self._process.join()
            self._conn.close()
            self._process = None


def in_background(f: Callable[..., Any], args: tuple, jobs: int) -> Background:
    """``f(*args)`` started in a forked child at once, when ``jobs`` > 1 and the platform
    forks; otherwise run here by ``result()``."""
    return Background(f, args, _forking(jobs, 2))
