"""Running a sweep's points in worker processes, locally or on a Dask cluster.

The local scheduler is a small loop over its own workers rather than a process pool: a
pool treats a worker killed by a signal as a broken pool and fails every pending task with
it, while here a SIGKILLed worker's point is recorded as failed (with the signal named) and
the sweep goes on. On Linux each job is a worker slot forked from this warm process that
runs points in turn (studies/slots.py; a failed point ends its slot); elsewhere each point
is a fresh interpreter (``subprocess.Popen``). The output folder::

    OUT/sweep.json            the points (ids, swept values, overrides)
    OUT/runs/<point_id>/      one folder per point (see studies/worker.py for its files)
    OUT/results.csv           one row per point: swept values, status, error, measures
    OUT/results_long.csv      one row per point and scope (each platoon, the system)

``results*.csv`` are rewritten atomically as points finish (at most every
``WRITE_EVERY_S`` and within 2 % of the scheduler's time, and always at the end, also of
an interrupted sweep), so an interrupted sweep leaves a complete table of what finished.
Resuming is running the same sweep into the same folder: points with ``done.json`` are
read, not run.
"""

from __future__ import annotations

import io
import json
import logging
import os
import signal
import socket
import subprocess
import sys
import tarfile
import tempfile
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import pandas as pd

from sumo_platoon import limits, rundir
from sumo_platoon.atomic import write_json_atomic, write_text_atomic
from sumo_platoon.errors import SimulationError
from sumo_platoon.manifest import MANIFEST_NAME
from sumo_platoon.rundir import MOE_CSV, MOE_PAPER_CSV
from sumo_platoon.studies.slots import WorkerSlot, wait_any
from sumo_platoon.studies.sweep import SweepPoint
from sumo_platoon.studies.worker import DONE_JSON, FAILED_JSON, POINT_JSON, preload

RESULTS_CSV = "results.csv"
RESULTS_LONG_CSV = "results_long.csv"
LOCK_FILE = ".sweep.lock"
TERMINATE_GRACE_S = 5.0
# results*.csv while points finish: at most every WRITE_EVERY_S, and never more than
# 1/WRITE_COST_RATIO of the scheduler's time (always at the end)
WRITE_EVERY_S = 2.0
WRITE_COST_RATIO = 50.0

logger = logging.getLogger(__name__)


@dataclass(frozen=True)
class SweepOutcome:
    out_dir: Path
    results: pd.DataFrame
    n_points: int
    n_ok: int
    n_failed: int
    n_reused: int  # completed before this invocation
    interrupted: bool
    wall_s: float
    notes: tuple[str, ...] = ()  # for the user: points computed again because their inputs changed


def point_dir(out_dir: Path, point: SweepPoint) -> Path:
    return Path(out_dir) / "runs" / point.point_id


def _signal_text(returncode: int) -> str:
    if returncode < 0:
        try:
            return f"killed by signal {signal.Signals(-returncode).name}"
        except ValueError:
            return f"killed by signal {-returncode}"
    return f"exit code {returncode}"


def _log_tail(path: Path, lines: int = 3) -> str:
    try:
        text = path.read_text(errors="replace").strip().splitlines()
    except OSError:
        return ""
    return " | ".join(text[-lines:])


def _read_json(path: Path) -> dict[str, Any] | None:
    """A marker file's object; None when it is missing, unreadable, too large or deep, or
    not an object (a done.json holding ``1`` is no record of a finished point)."""
    try:
        doc = limits.read_json_file(path)
    except (OSError, ValueError):  # JSONDecodeError, UnicodeDecodeError, LimitError
        return None
    return doc if isinstance(doc, dict) else None


def settle(pdir: Path, returncode: int | None) -> dict[str, Any]:
    """The status of a point whose worker has ended: ok, its own recorded error, or how
    the process died (the scheduler writes that failure, since the worker could not)."""
    done = _read_json(pdir / DONE_JSON)
    if done and done.get("status") == "ok":
        return done
    failed = _read_json(pdir / FAILED_JSON)
    if failed and returncode == 1:
        return failed
    why = "worker process died" if returncode is None else f"worker process {_signal_text(returncode)}"
    tail = _log_tail(pdir / "worker.log")
    doc = {"status": "failed", "error": why + (f" ({tail})" if tail else ""),
           "returncode": returncode}
    write_json_atomic(pdir / FAILED_JSON, doc)
    return doc


def _run_status(pdir: Path) -> dict[str, Any]:
    """``run_status`` (the run manifest's: ok or incidents) and ``incidents`` (the count and
    first event, as the CLI says it; "" for none) of a computed point."""
    from sumo_platoon.sumo.incidents import first_line

    manifest = _read_json(pdir / "run" / MANIFEST_NAME) or {}
    found = manifest.get("incidents")
    return {"run_status": manifest.get("status"),
            "incidents": first_line(found) if isinstance(found, dict) else ""}


def _read_moe_tables(pdir: Path) -> tuple[pd.DataFrame | None, pd.DataFrame | None]:
    """(moe.csv, moe_paper.csv) of a point's run folder, None for one missing or unreadable."""
    out = []
    for name in (MOE_CSV, MOE_PAPER_CSV):
        try:
            out.append(pd.read_csv(pdir / "run" / name))
        except (OSError, pd.errors.ParserError, pd.errors.EmptyDataError):
            out.append(None)
    return out[0], out[1]


def _records(table: pd.DataFrame) -> list[dict[str, Any]]:
    """``table.to_dict("records")``, the same Python values and types, from one object
    array: pandas' own takes an ``iloc`` per column, 2.7 against 0.4 ms for a MOE table of
    3 rows and 29 columns, three times a point, in the scheduler beside the workers."""
    if any(isinstance(t, pd.api.extensions.ExtensionDtype) and not isinstance(t, pd.StringDtype)
           for t in table.dtypes):  # pandas boxes their missing values its own way (NA -> None)
        return table.to_dict("records")
    columns = list(table.columns)
    return [dict(zip(columns, row, strict=True)) for row in table.to_numpy(dtype=object).tolist()]


def _measure_row(pdir: Path, tables: tuple[pd.DataFrame | None, pd.DataFrame | None] | None = None
                 ) -> dict[str, Any]:
    """The system row's measures unprefixed, each platoon's as ``p{k}.<column>``, plus the
    paper-convention VT-Micro columns."""
    row: dict[str, Any] = {}
    moe, paper = tables if tables is not None else _read_moe_tables(pdir)
    if moe is None:
        return row
    skip = {"scope", "platoon"}
    for table, only_paper in ((moe, False), (paper, True)):
        if table is None:
            continue
        # the system row first, so its columns lead the table
        for rec in sorted(_records(table), key=lambda r: r["scope"] != "system"):
            prefix = "" if rec["scope"] == "system" else f"p{int(rec['platoon'])}."
            for k, v in rec.items():
                if k in skip or k.startswith("conv_") or (only_paper and "_paper" not in k):
                    continue
                row[prefix + k] = v
    return row


def _long_rows(pdir: Path, base: dict[str, Any], moe: pd.DataFrame | None = None
               ) -> list[dict[str, Any]]:
    if moe is None:
        moe = _read_moe_tables(pdir)[0]
    if moe is None:
        return [dict(base)]
    return [{**base, **rec} for rec in _records(moe)]


class _Results:
    """Rows of finished points, kept in memory and rewritten to disk after each point."""

    def __init__(self, out_dir: Path, points: Sequence[SweepPoint]):
        self.out_dir = out_dir
        self.points = list(points)
        self.rows: dict[str, dict[str, Any]] = {}
        self.long: dict[str, list[dict[str, Any]]] = {}
        # called for each point finished by this invocation (set once prepare is done)
        self.on_status: Callable[[SweepPoint, dict[str, Any]], None] | None = None
        self._written_at = -float("inf")
        self._write_s = 0.0  # how long the last write took

    def record(self, point: SweepPoint, status: dict[str, Any]) -> None:
        pdir = point_dir(self.out_dir, point)
        base = {"point_id": point.point_id, "index": point.index, **point.values,
                "status": status.get("status"), "error": status.get("error", ""),
                "wall_s": status.get("wall_s"), "run_dir": str(pdir / "run")}
        ok = status.get("status") == "ok"
        if ok:  # the point computed; its run may still have incidents (sumo/incidents.py)
            base.update(_run_status(pdir))
        tables = _read_moe_tables(pdir) if ok else (None, None)
        self.rows[point.point_id] = {**base, **(_measure_row(pdir, tables) if ok else {})}
        self.long[point.point_id] = _long_rows(pdir, base, tables[0]) if ok else [base]
        if ok:
            logger.debug("point %s ok in %s s", point.point_id, status.get("wall_s"))
        else:
            logger.warning("point %s (%s) failed: %s", point.point_id, point.values,
                           status.get("error"))
        if self.on_status is not None:
            self.on_status(point, status)

    def frame(self) -> pd.DataFrame:
        rows = []
        for p in self.points:
            rows.append(self.rows.get(p.point_id) or {
                "point_id": p.point_id, "index": p.index, **p.values, "status": "pending",
                "error": "", "wall_s": None, "run_dir": str(point_dir(self.out_dir, p) / "run")})
        return pd.DataFrame(rows)

    def write_soon(self) -> None:
        """``write`` unless the last write is younger than ``WRITE_EVERY_S`` or than
        ``WRITE_COST_RATIO`` times what it took: rewriting both tables after every point
        cost the scheduler 0.09 s a point at the reproduction's 114 points (10 s of one
        core, beside the two workers), and once a second still 6 s of an 87 s sweep. The
        end of a sweep and an interruption always write; the points' done.json stay the
        truth for a resume."""
        wait_s = max(WRITE_EVERY_S, WRITE_COST_RATIO * self._write_s)
        if time.monotonic() - self._written_at >= wait_s:
            self.write()

    def write(self) -> pd.DataFrame:
        t0 = time.perf_counter()
        self._written_at = time.monotonic()
        try:
            return self._write()
        finally:
            self._write_s = time.perf_counter() - t0

    def _write(self) -> pd.DataFrame:
        table = self.frame()
        write_text_atomic(self.out_dir / RESULTS_CSV, table.to_csv(index=False))
        long_rows = [r for p in self.points for r in self.long.get(p.point_id, [])]
        write_text_atomic(self.out_dir / RESULTS_LONG_CSV, pd.DataFrame(long_rows).to_csv(index=False))
        return table


def prepare(out_dir: Path, points: Sequence[SweepPoint], invalid: dict[str, str] | None = None,
            retry_failed: bool = True) -> tuple[list[SweepPoint], _Results, int]:
    """Write every point's folder and point.json; return the points still to run."""
    out_dir.mkdir(parents=True, exist_ok=True)
    write_json_atomic(out_dir / "sweep.json", {"points": [p.to_json() for p in points],
                                               "sweep_file": _sweep_file(points)})
    results = _Results(out_dir, points)
    todo, reused = [], 0
    for p in points:
        pdir = point_dir(out_dir, p)
        pdir.mkdir(parents=True, exist_ok=True)
        done = _read_json(pdir / DONE_JSON)
        if done and done.get("status") == "ok":
            results.record(p, done)
            reused += 1
            continue
        if invalid and p.point_id in invalid:
            doc = {"status": "failed", "error": invalid[p.point_id]}
            write_json_atomic(pdir / FAILED_JSON, doc)
            results.record(p, doc)
            continue
        failed = _read_json(pdir / FAILED_JSON)
        if failed and not retry_failed:
            results.record(p, failed)
            continue
        (pdir / FAILED_JSON).unlink(missing_ok=True)  # stale: this point runs again
        (pdir / DONE_JSON).unlink(missing_ok=True)
        # not fsynced: every invocation writes it again before the point runs, and a
        # finished point never reads it (114 fsyncs, 0.4 s before the reproduction's first point)
        write_json_atomic(pdir / POINT_JSON, p.to_json(), durable=False)
        todo.append(p)
    return todo, results, reused


def worker_command(pdir: Path) -> list[str]:
    return [sys.executable, "-m", "sumo_platoon.studies.worker", str(pdir)]


class _Proc:
    """One point's worker process: forked from this (already importing) process where the
    platform allows, else a fresh interpreter. Both report a death by signal as a
    negative exit code, which is how a SIGKILLed point is told from a failed one."""

    def __init__(self, pdir: Path, start_method: str):
        self.popen: subprocess.Popen | None = None
        self.process: Any = None
        if start_method == "fork":
            import multiprocessing

            from sumo_platoon.studies.worker import forked_main

            self.process = multiprocessing.get_context("fork").Process(
                target=forked_main, args=(str(pdir),), daemon=False)
            self.process.start()
        else:
            with open(pdir / "worker.log", "ab") as log:
                self.popen = subprocess.Popen(worker_command(pdir), stdout=log,
                                              stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL)

    def poll(self) -> int | None:
        if self.popen is not None:
            return self.popen.poll()
        return None if self.process.is_alive() else self.process.exitcode

    @property
    def returncode(self) -> int | None:
        return self.poll()

    def terminate(self) -> None:
        (self.popen or self.process).terminate()

    def kill(self) -> None:
        (self.popen or self.process).kill()

    def wait(self, timeout: float | None = None) -> int | None:
        if self.popen is not None:
            return self.popen.wait(timeout)
        self.process.join(timeout)
        if self.process.is_alive():
            raise subprocess.TimeoutExpired("worker", timeout or 0.0)
        return self.process.exitcode


def default_start_method() -> str:
    return "fork" if sys.platform.startswith("linux") else "spawn"


def _stop(procs: Sequence[Any]) -> None:
    for proc in procs:
        if proc.poll() is None:
            proc.terminate()
    deadline = time.monotonic() + TERMINATE_GRACE_S
    for proc in procs:
        try:
            proc.wait(timeout=max(0.0, deadline - time.monotonic()))
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()


def run_local(out_dir: Path, todo: Sequence[SweepPoint], results: _Results, jobs: int,
              on_progress: Callable[[int], None],
              start_method: str | None = None) -> tuple[int, int, bool]:
    """Run ``todo`` with ``jobs`` at once: on Linux in worker slots forked from this warm
    process, each running points in turn (studies/slots.py); elsewhere one fresh
    interpreter per point. A worker that finished gets its next point before the finished
    one is recorded (``done.json`` read back, then the row and the tables), so this
    process's bookkeeping runs beside the workers, not between two of a slot's points."""
    start_method = start_method or default_start_method()
    if start_method == "fork":
        preload()
    pending = list(todo)
    running: dict[Any, SweepPoint] = {}  # a WorkerSlot or a _Proc -> its point
    idle: list[WorkerSlot] = []
    slots: list[WorkerSlot] = []  # every slot started, so none outlives the sweep
    ok = failed = 0
    finished: list[tuple[SweepPoint, dict[str, Any]]] = []  # settled, not yet recorded

    def start_pending() -> None:
        while pending and len(running) < jobs:
            p = pending.pop(0)
            running[_start(point_dir(out_dir, p), start_method, idle, slots)] = p

    try:
        while pending or running:
            start_pending()
            ended = _ended(running)
            for worker, returncode in ended:
                p = running.pop(worker)
                finished.append((p, settle(point_dir(out_dir, p), returncode)))
                if isinstance(worker, WorkerSlot) and worker.reusable:
                    idle.append(worker)
            # the freed workers start their next points before the finished ones are
            # recorded: recording (both MOE tables read back, results*.csv now and then)
            # took 10-40 ms a point here while the worker that had just finished waited
            start_pending()
            while finished:
                p, status = finished[0]
                results.record(p, status)
                finished.pop(0)
                ok += status.get("status") == "ok"
                failed += status.get("status") != "ok"
                results.write_soon()
                on_progress(ok + failed)
            if not ended:
                _wait(list(running))
    except KeyboardInterrupt:
        # every slot, also one the interruption caught between two lists (multiprocessing
        # would wait for it at exit, and an idle slot waits for its next point forever)
        _stop([*running, *(s for s in slots if s not in running)])
        slots = []
        # a worker may have finished between the last poll and the interruption, or its
        # point been settled but not recorded when Ctrl-C came: its done.json is the truth
        for p, status in finished:
            if status.get("status") != "ok" and p.point_id not in results.rows:
                failed += 1
                results.record(p, status)
        for p in todo:
            done = _read_json(point_dir(out_dir, p) / DONE_JSON)
            recorded = results.rows.get(p.point_id, {}).get("status") == "ok"
            if done and done.get("status") == "ok" and not recorded:
                ok += 1
                results.record(p, done)
        return ok, failed, True
    finally:
        for slot in slots:
            slot.close()
    return ok, failed, False


def _start(pdir: Path, start_method: str, idle: list[WorkerSlot],
           slots: list[WorkerSlot]) -> Any:
    """The point ``pdir`` started: in an idle slot, a new slot (fork), or a new process."""
    if start_method != "fork":
        return _Proc(pdir, start_method)
    while idle:
        slot = idle.pop()
        try:
            slot.submit(pdir)
            return slot
        except OSError:  # it ended while idle (its pipe is broken): take another
            slot.close()
    slot = WorkerSlot()
    slots.append(slot)
    slot.submit(pdir)
    return slot


def _ended(running: dict[Any, SweepPoint]) -> list[tuple[Any, int | None]]:
    out = []
    for worker in running:
        if isinstance(worker, WorkerSlot):
            done, code = worker.ended()
            if done:
                out.append((worker, code))
        elif worker.poll() is not None:
            out.append((worker, worker.returncode))
    return out


def _wait(workers: list[Any]) -> None:
    slots = [w for w in workers if isinstance(w, WorkerSlot)]
    if slots and len(slots) == len(workers):
        wait_any(slots, timeout_s=1.0)  # woken by an answer or a death, no polling delay
    else:
        time.sleep(0.02)


def run_in_subprocess(pdir: str) -> int | None:
    """Run one point's worker as a child process and return its exit code (negative: the
    signal that killed it; None: its parent died): what a Dask worker does per point, so
    libsumo still gets a process of its own. On Linux the child is forked from a warm
    zygote (studies/zygote.py: a fresh interpreter per point cost about 1.1 s of imports);
    elsewhere a fresh interpreter."""
    if default_start_method() == "fork":
        from sumo_platoon.studies.zygote import run_forked

        return run_forked(pdir)
    return _Proc(Path(pdir), "spawn").wait()


def _tail(path: Path, lines: int = 20) -> str:
    try:
        return "\n".join(path.read_text(errors="replace").splitlines()[-lines:])
    except OSError:
        return ""


def _archive(run_dir: Path) -> bytes:
    buf = io.BytesIO()
    with tarfile.open(fileobj=buf, mode="w:gz") as tar:
        tar.add(run_dir, arcname=".")
    return buf.getvalue()


def run_packed(task: Mapping[str, Any], blobs: Mapping[str, bytes], fetch_run: bool = False) -> dict:
    """Run one packed point where this process is (a Dask worker): in a temporary folder,
    through the worker child process; return what the client writes. Never raises for a
    failure of the point itself: the reply says ``failed`` and why."""
    from sumo_platoon.studies.bundle import MOE_FILES, missing_inputs, write_inputs

    host = socket.gethostname()
    reply: dict[str, Any] = {"host": host, "pid": os.getpid()}
    with tempfile.TemporaryDirectory(prefix="sumo-platoon-point-") as tmp:
        pdir = Path(tmp)
        try:
            write_inputs(pdir, task, blobs)
        except OSError as exc:
            return {**reply, "status": "failed",
                    "error": f"input missing on worker {host}: {exc.filename}: {exc.strerror}"}
        missing = missing_inputs(pdir, task)
        if missing:
            return {**reply, "status": "failed",
                    "error": f"input missing on worker {host}: " + "; ".join(missing)}
        write_json_atomic(pdir / POINT_JSON, {**task["point"], "scenario": task["scenario"],
                                              "base_name": task["base_name"],
                                              "base_file": task["base_file"]})
        code = run_in_subprocess(str(pdir))
        status = settle(pdir, code)
        reply.update(status=status.get("status"), error=status.get("error", ""),
                     wall_s=status.get("wall_s"), returncode=code,
                     worker_log=_tail(pdir / "worker.log"))
        run_dir = pdir / "run"
        reply["files"] = {name: (run_dir / name).read_bytes()
                          for name in MOE_FILES if (run_dir / name).is_file()}
        if fetch_run and run_dir.is_dir():
            reply["archive"] = _archive(run_dir)
    return reply


def _input_bytes(data: bytes) -> bytes:
    return data


def run_dask(address: str, out_dir: Path, todo: Sequence[SweepPoint], results: _Results,
             on_progress: Callable[[int], None], client: Any = None,
             fetch_runs: bool | Callable[[SweepPoint], bool] = False,
             ship_inputs: bool = True) -> tuple[int, int, bool]:
    """The same points on a Dask distributed cluster that need not share the client's disk:
    each task carries its point's resolved scenario, its input files are sent once by
    content (studies/bundle.py), and the reply (MOE tables, manifest, the run folder as an
    archive if ``fetch_runs`` says so for the point) is written here by the client. Keys
    are ``sumo-platoon-<sweep token>-<point id>``: unique per invocation, so two sweeps of
    one grid on one cluster never share a task."""
    import uuid

    from dask.distributed import Client, as_completed

    from sumo_platoon.studies.bundle import pack_point, unpack_reply

    own = client is None
    client = client or Client(address)
    token = uuid.uuid4().hex[:10]
    ok = failed = 0
    futures = {}
    store: dict[str, bytes] = {}
    tasks = [(p, pack_point(p, store, ship_inputs=ship_inputs)) for p in todo]
    try:
        # one task per distinct input, named by its content: sent once, fetched by the
        # workers that need it, and recomputed from the scheduler's copy if the worker
        # holding it dies (scattered data would be lost with it, and its points cancelled)
        blobs = {d: client.submit(_input_bytes, data, key=f"sumo-platoon-input-{d}")
                 for d, data in store.items()}
        for p, task in tasks:
            fetch = fetch_runs(p) if callable(fetch_runs) else bool(fetch_runs)
            mine = {i["sha256"]: blobs[i["sha256"]] for i in task["inputs"] if "sha256" in i}
            fut = client.submit(run_packed, task, mine, fetch, key=f"sumo-platoon-{token}-{p.point_id}",
                                pure=False, retries=0)
            futures[fut] = p
        logger.info("submitted %d points to %s (%d distinct input files, %.1f MB)", len(futures),
                    client.scheduler.address if hasattr(client, "scheduler") else address,
                    len(store), sum(map(len, store.values())) / 1e6)
        for fut in as_completed(list(futures)):
            p = futures[fut]
            pdir = point_dir(out_dir, p)
            try:
                status = unpack_reply(pdir, fut.result())
            except Exception as exc:  # not the point's failure: Dask's (workers lost too
                # often, a worker without sumo_platoon or with another version of it)
                write_json_atomic(pdir / "dask_error.json", {"error": repr(exc)})
                status = {"status": "failed", "error": f"the Dask task failed: {exc!r}"}
                write_json_atomic(pdir / FAILED_JSON, status)
            ok += status.get("status") == "ok"
            failed += status.get("status") != "ok"
            results.record(p, status)
            results.write_soon()
            on_progress(ok + failed)
    except KeyboardInterrupt:
        client.cancel(list(futures))
        return ok, failed, True
    finally:
        if own:
            client.close()
    return ok, failed, False


def run_points(points: Sequence[SweepPoint], out_dir: str | Path, *, jobs: int = 1,
               scheduler: str | None = None, progress: Callable[[int, int], None] | None = None,
               retry_failed: bool = True, invalid: dict[str, str] | None = None,
               dask_client: Any = None, start_method: str | None = None,
               fetch_runs: bool | Callable[[SweepPoint], bool] = False,
               ship_inputs: bool = True,
               on_status: Callable[[SweepPoint, dict[str, Any]], None] | None = None) -> SweepOutcome:
    """Run every point not yet completed; returns when all have finished or on Ctrl-C.

    On Dask (``scheduler`` or ``dask_client``) the points travel packed
    (studies/bundle.py); ``fetch_runs`` (all points, or a predicate) brings each run folder
    back whole, otherwise only its MOE tables and manifest come back; ``ship_inputs=False``
    makes the workers read the inputs at the client's paths (a shared disk).
    ``progress(done, todo)`` and ``on_status(point, status)`` are called as each point of
    this invocation finishes (``progress.StudyBar`` takes both)."""
    t0 = time.perf_counter()
    out_dir = Path(out_dir)
    # only a new, empty, or earlier sweep's folder (its marker): never a user's folder
    rundir.check_owned(out_dir, rundir.SWEEP_MARKER, "sweep folder",
                       ignore=frozenset({LOCK_FILE}))
    out_dir.mkdir(parents=True, exist_ok=True)
    if not rundir.is_marked(out_dir, rundir.SWEEP_MARKER):
        rundir.mark(out_dir, rundir.SWEEP_MARKER)
    lock = _lock(out_dir)
    try:
        _check_same_sweep(out_dir, points)
        return _run_points_locked(points, out_dir, t0, jobs, scheduler, progress, retry_failed,
                                  invalid, dask_client, start_method, fetch_runs, ship_inputs,
                                  on_status)
    finally:
        lock.close()


def _lock(out_dir: Path):
    """An exclusive lock on OUT/.sweep.lock for as long as this scheduler (and any worker it
    forked) lives: a second sweep into the same folder would run points twice."""
    import fcntl

    handle = open(out_dir / LOCK_FILE, "a+")  # noqa: SIM115 - held until the sweep ends
    try:
        fcntl.flock(handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except OSError:
        handle.close()
        raise SimulationError(f"{out_dir}: another sweep is running into this folder "
                              f"(it holds {LOCK_FILE}); wait for it or use another --out") from None
    return handle


def _sweep_file(points: Sequence[SweepPoint]) -> str | None:
    files = {str(p.sweep_file.resolve()) for p in points if p.sweep_file is not None}
    return files.pop() if len(files) == 1 else None


def _check_same_sweep(out_dir: Path, points: Sequence[SweepPoint]) -> None:
    """Refuse to write a sweep's results over those of another sweep (another sweep file)
    in the same folder; the same sweep file again is a resume, however it was edited."""
    old = _read_json(out_dir / "sweep.json")
    if not old or not old.get("sweep_file"):
        return
    new = _sweep_file(points)
    if new is not None and new != old["sweep_file"]:
        raise rundir.FolderError(
            f"{out_dir}: holds the results of another sweep ({old['sweep_file']}); this one "
            f"({new}) would replace its results.csv: choose another --out (resuming is running "
            f"the same sweep file into the same folder)")


def changed_since(out_dir: Path, points: Sequence[SweepPoint]) -> list[str]:
    """Notes on points that had finished in this folder under the same swept values but
    whose scenario or input files changed since: they are computed again, not reused."""
    old = _read_json(out_dir / "sweep.json")
    if not old or not isinstance(old.get("points"), list):
        return []
    before = {}
    for doc in old["points"]:
        if isinstance(doc, dict) and isinstance(doc.get("point_id"), str):
            key = json.dumps([doc.get("values"), doc.get("overrides")], sort_keys=True, default=str)
            before[key] = doc
    changed: dict[str, None] = {}
    count = 0
    for p in points:
        doc = before.get(json.dumps([p.values, p.overrides], sort_keys=True, default=str))
        if doc is None or doc["point_id"] == p.point_id:
            continue
        if not (_read_json(out_dir / "runs" / doc["point_id"] / DONE_JSON) or {}).get("status") == "ok":
            continue
        count += 1
        was = doc.get("content") if isinstance(doc.get("content"), dict) else {}
        if was.get("scenario_sha256") != p.content["scenario_sha256"]:
            changed[f"the scenario ({p.base.name})"] = None
        for key, f in p.content["files"].items():
            old_f = (was.get("files") or {}).get(key) or {}
            if old_f.get("sha256") != f["sha256"]:
                changed[f"{key} ({Path(f['path']).name})"] = None
        if not was:
            changed["(recorded before points were keyed by content)"] = None
    if not count:
        return []
    return [f"{count} point(s) that had finished here are computed again: their inputs changed "
            f"since: {', '.join(changed) or 'the backend or measures'}"]


def _run_points_locked(points, out_dir, t0, jobs, scheduler, progress, retry_failed, invalid,
                       dask_client, start_method, fetch_runs, ship_inputs,
                       on_status) -> SweepOutcome:
    notes = tuple(changed_since(out_dir, points))  # said by the caller (the CLI: a warning)
    todo, results, reused = prepare(out_dir, points, invalid, retry_failed)
    results.write()
    results.on_status = on_status
    logger.info("%d points: %d completed before, %d to run, into %s", len(points), reused,
                len(todo), out_dir)
    total = len(todo)

    def on_progress(done: int) -> None:
        if progress is not None:
            progress(done, total)

    if scheduler is None and dask_client is None:
        ok, failed, interrupted = run_local(out_dir, todo, results, max(1, int(jobs)), on_progress,
                                            start_method)
    else:
        ok, failed, interrupted = run_dask(scheduler or "", out_dir, todo, results, on_progress,
                                           client=dask_client, fetch_runs=fetch_runs,
                                           ship_inputs=ship_inputs)
    table = results.write()
    n_failed = int((table["status"] == "failed").sum())
    return SweepOutcome(out_dir=out_dir, results=table, n_points=len(points), n_ok=ok + reused,
                        n_failed=n_failed, n_reused=reused, interrupted=interrupted,
                        wall_s=time.perf_counter() - t0, notes=notes)
