"""The process that runs one sweep point: ``python -m sumo_platoon.studies.worker POINT_DIR``.

libsumo runs one simulation at a time per process, and a crash (even SIGKILL) must cost
only its own point: a point runs in a process of its own, or in a worker slot that ran
earlier points and ends after a failure (``serve_points``). The folder protocol:

- ``point.json``: what to run (written by the scheduler);
- ``attempts.log``: one line per start of this point (tests count them);
- ``done.json``: the completed marker, written last and atomically, after every file the
  point wrote through ``atomic.write_*_atomic`` is on disk (fsynced together at the end of
  the point, ``atomic.deferred_sync``; a failed fsync fails the point); a point that has it
  is never run again;
- ``failed.json``: the error of the last failed attempt.

A packed point (``studies/bundle.py``, a Dask worker without the client's disk) also has
its resolved raw scenario in ``point.json`` and its input files under ``inputs/``.

The worker ignores SIGINT (the scheduler decides what Ctrl-C means and stops its workers
with SIGTERM) and exits on its own if the scheduler that started it disappears, so a
killed sweep leaves no orphan still writing into the folders a resumed sweep uses.

A local sweep on Linux keeps one such process per job (``serve_points``, forked from the
warm scheduler) and sends it one point after another: a point forked afresh paid about
0.12 s of CPU more than one run by a process that already ran one (SUMO's and Python's
first-use costs), and a fresh interpreter 1.1 s of imports. Isolation is kept where it
matters: a point that fails ends its process (the next point gets a fresh one), and a
process killed mid-point fails that point only (the scheduler names the signal).
"""

from __future__ import annotations

import contextlib
import functools
import json
import logging
import os
import shutil
import signal
import sys
import threading
import time
import traceback
from collections.abc import Mapping
from pathlib import Path
from typing import Any

POINT_JSON = "point.json"
DONE_JSON = "done.json"
FAILED_JSON = "failed.json"
ATTEMPTS_LOG = "attempts.log"
RUNS_LOG = "runs.log"  # one line per completed computation (tests: "run exactly once")
# Test-only hook: the worker of the point with this index (or id) sleeps this long first,
# so a test can kill it mid-point: SUMO_PLATOON_TEST_STALL="<index or id>:<seconds>".
STALL_ENV = "SUMO_PLATOON_TEST_STALL"
logger = logging.getLogger(__name__)


def _watch_parent(parent_pid: int) -> None:
    while True:
        if os.getppid() != parent_pid:
            os._exit(3)
        time.sleep(0.2)


def _stall_if_asked(doc: dict) -> None:
    spec = os.environ.get(STALL_ENV)
    if not spec or ":" not in spec:
        return
    who, seconds = spec.rsplit(":", 1)
    if who in (str(doc.get("index")), doc.get("point_id")):
        time.sleep(float(seconds))


def main(argv: list[str] | None = None) -> int:
    args = sys.argv[1:] if argv is None else argv
    if len(args) != 1:
        print("usage: python -m sumo_platoon.studies.worker POINT_DIR", file=sys.stderr)
        return 2
    _detach_from_scheduler()
    return run_one(Path(args[0]))


def _detach_from_scheduler() -> None:
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)  # a forked worker inherits the scheduler's
    threading.Thread(target=_watch_parent, args=(os.getppid(),), daemon=True).start()


def run_one(point_dir: Path) -> int:
    """One point in this process: 0 done, 1 failed (its failed.json says why)."""
    doc = json.loads((point_dir / POINT_JSON).read_text())
    with open(point_dir / ATTEMPTS_LOG, "a", encoding="utf-8") as fh:
        fh.write(f"{time.time():.3f} pid {os.getpid()}\n")
    _stall_if_asked(doc)

    from sumo_platoon import signals
    from sumo_platoon.atomic import deferred_sync, write_json_atomic
    from sumo_platoon.studies.backends import run_point
    from sumo_platoon.studies.sweep import SweepPoint

    point = SweepPoint.from_json(doc)
    # every attempt starts from an empty run folder: nothing of an interrupted attempt
    # can be mistaken for this one's output
    shutil.rmtree(point_dir / "run", ignore_errors=True)
    t0 = time.perf_counter()
    try:
        # the run's files are fsynced together when the block ends (atomic.deferred_sync),
        # not one by one as each is written; done.json comes only after they are on disk
        with deferred_sync():
            if "scenario" not in doc:
                run_point(point, point_dir / "run")
            else:  # a packed point (studies/bundle.py): its inputs are in this folder
                run_point(point, point_dir / "run", scenario=scenario_of_task(doc, point_dir),
                          base_dir=point_dir)
    except KeyboardInterrupt as exc:  # SIGTERM from the scheduler: recorded, then die by it
        write_json_atomic(point_dir / FAILED_JSON, {
            "status": "failed", "error": f"interrupted ({exc})", "pid": os.getpid()})
        if isinstance(exc, signals.Interrupted):
            signals.die_by(exc)
        raise
    except Exception as exc:  # every failure becomes the point's recorded error
        write_json_atomic(point_dir / FAILED_JSON, {
            "status": "failed", "error": f"{type(exc).__name__}: {exc}",
            "traceback": traceback.format_exc(limit=8), "pid": os.getpid(),
        })
        print(traceback.format_exc(), file=sys.stderr)
        return 1
    wall_s = time.perf_counter() - t0
    # the scheduler's SIGTERM waits until the point is recorded as done: landing between
    # the runs log and done.json it left a computed point without done.json, which a
    # resumed sweep computed again (seen once, under load, in the interrupted-sweep test)
    with _signals_held((signal.SIGTERM,)):
        with open(point_dir / RUNS_LOG, "a", encoding="utf-8") as fh:
            fh.write(f"{time.time():.3f} pid {os.getpid()} {wall_s:.3f} s\n")
        (point_dir / FAILED_JSON).unlink(missing_ok=True)
        write_json_atomic(point_dir / DONE_JSON, {"status": "ok", "wall_s": wall_s,
                                                  "pid": os.getpid(), "backend": point.backend})
    return 0


@contextlib.contextmanager
def _signals_held(signals_: tuple[int, ...]):
    """Delivery of ``signals_`` deferred to the end of the block (where the OS can)."""
    if not hasattr(signal, "pthread_sigmask"):
        yield
        return
    before = signal.pthread_sigmask(signal.SIG_BLOCK, signals_)
    try:
        yield
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, before)


def _output_to(log_path: Path) -> None:
    """Send this process's stdout and stderr (Python's and SUMO's C++ streams alike: file
    descriptors 1 and 2) to ``log_path``, after flushing what was meant for the last one."""
    _flush_all()
    fd = os.open(log_path, os.O_WRONLY | os.O_CREAT | os.O_APPEND, 0o644)
    os.dup2(fd, 1)
    os.dup2(fd, 2)
    os.close(fd)
    if not getattr(sys.stdout, "_sumo_platoon_fd", False):
        sys.stdout = open(1, "w", buffering=1, closefd=False)  # noqa: SIM115
        sys.stderr = open(2, "w", buffering=1, closefd=False)  # noqa: SIM115
        sys.stdout._sumo_platoon_fd = sys.stderr._sumo_platoon_fd = True


def _flush_all() -> None:
    for stream in (sys.stdout, sys.stderr):
        try:
            stream.flush()
        except (OSError, ValueError, AttributeError):
            pass
    try:  # C stdio (which SUMO's std::cout / std::cerr go through, synced with it)
        _libc().fflush(None)
    except (OSError, AttributeError):
        pass


@functools.lru_cache(maxsize=1)
def _libc():
    import ctypes

    return ctypes.CDLL(None)


def forked_main(point_dir: str) -> None:
    """Entry of a worker forked from the scheduler (multiprocessing "fork"): the heavy
    imports are already done, only the point's own work is paid for."""
    _output_to(Path(point_dir) / "worker.log")
    sys.exit(main([point_dir]))


def serve_points(conn, parent_pid: int) -> None:
    """A worker slot of a local sweep (forked from the scheduler): receives point folders
    on ``conn``, runs each in this process and answers its exit code (0 done, 1 failed).

    After a failed point it exits, so nothing a failure left behind (a SUMO that did not
    close, half-built state) can touch the next point; the scheduler starts a fresh slot.
    A None on ``conn`` (the sweep is over), its EOF or the scheduler's pid gone ends the
    slot."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    threading.Thread(target=_watch_parent, args=(parent_pid,), daemon=True).start()
    while True:
        try:
            point_dir = conn.recv()
        except (EOFError, OSError):
            break
        if point_dir is None:  # the sweep is over
            break
        _output_to(Path(point_dir) / "worker.log")
        try:
            code = run_one(Path(point_dir))
        except BaseException:  # interrupted: run_one recorded it; die as the scheduler asked
            _flush_all()
            raise
        _flush_all()
        conn.send(code)
        if code != 0:
            break
    _flush_all()
    os._exit(0)


def scenario_of_task(doc: Mapping[str, Any], pdir: Path):
    """The Scenario a worker builds from a packed point's ``point.json`` (inputs relative to
    the point folder)."""
    from sumo_platoon.scenario.loader import scenario_from_dict

    return scenario_from_dict(dict(doc["scenario"]), base_dir=pdir,
                              file=f"{doc.get('base_file')} (sent to the worker)",
                              default_name=doc.get("base_name") or "scenario")


# What every worker needs, imported before forking so each point starts warm: libsumo is
# imported (its library loaded) but never started here, so every worker still starts its
# own SUMO. Measured on the reproduction's points, a forked point paid 0.3-0.4 s of imports
# (libsumo 0.21 s, the engine and api 0.1 s, the pre-check, pyarrow's dataset reader) when
# only the first six were preloaded; the SUMO backend now enters through sumo/run_entry,
# not the api.
PRELOAD_MODULES = ("sumo_platoon.core.integrator", "sumo_platoon.measures.moe",
                   "sumo_platoon.outputs.detectors", "sumo_platoon.outputs.fcd",
                   "sumo_platoon.scenario.loader", "sumo_platoon.studies.backends",
                   "sumo_platoon.sumo.run_entry", "sumo_platoon.sumo.engine",
                   "sumo_platoon.precheck",
                   "sumo_platoon.measures.run", "sumo_platoon.outputs.verify",
                   "sumo_platoon.stability.discrete", "libsumo", "pyarrow.dataset",
                   "pandas.io.formats.csvs", "numpy.polynomial")


def preload() -> None:
    """Import ``PRELOAD_MODULES`` and fill the caches every SUMO point reads (SUMO's option
    list: a ``sumo --save-template`` process of ~50 ms per point otherwise; the VT-Micro
    coefficients). A module or SUMO binary that is missing is left to the point to report."""
    import importlib

    for name in PRELOAD_MODULES:
        try:
            importlib.import_module(name)
        except ModuleNotFoundError as exc:
            logger.debug("preload: %s not imported (%s)", name, exc)
    from sumo_platoon.core.jit import kernels
    from sumo_platoon.errors import SumoPlatoonError
    from sumo_platoon.measures.vtmicro import coefficients

    coefficients()
    kernels().warm()  # the fleet's compiled step, loaded once for every forked point
    try:
        from sumo_platoon.scenario.option_catalog import option_catalog

        option_catalog()
    except (SumoPlatoonError, ImportError) as exc:  # no SUMO here: the reference backend
        logger.debug("preload: no SUMO option list (%s)", exc)


if __name__ == "__main__":
    sys.exit(main())
