"""Worker slots of a local sweep: one long-lived process per job, each running points in turn.

A slot is forked from the warm scheduler (every import done, libsumo imported but never
started there) and runs ``studies.worker.serve_points``: it takes a point folder from its
pipe, runs the point in its own process and answers the exit code. Measured on the
reproduction's points (2 cores): 0.30 s of CPU a point in a process that already ran one
against 0.42 s for a point forked afresh from the same warm scheduler (SUMO's and Python's
first-use costs in every new process), and 0.8 s before libsumo, the engine and the
pre-check were imported ahead of the fork.

What one process per point guaranteed is kept: a point that fails ends its slot (the next
point gets a fresh process), a slot killed mid-point fails that point only, with the
signal named (``runner.settle``), and the scheduler starts another slot for the rest.
"""

from __future__ import annotations

import multiprocessing
import os
import subprocess
from multiprocessing.connection import wait as wait_for_any
from pathlib import Path

CLOSE_GRACE_S = 5.0


class WorkerSlot:
    """One forked worker process that runs the points it is given, one at a time."""

    def __init__(self) -> None:
        from sumo_platoon.studies.worker import serve_points

        ctx = multiprocessing.get_context("fork")
        self._conn, theirs = ctx.Pipe()
        self.process = ctx.Process(target=serve_points, args=(theirs, os.getpid()),
                                   daemon=False)
        self.process.start()
        theirs.close()  # only the slot holds its end: its death is an EOF here
        self.busy = False

    def submit(self, pdir: Path) -> None:
        self.busy = True
        self._conn.send(str(pdir))

    def waitables(self) -> list:
        """What becomes ready when the running point ends (its answer, or the slot's death)."""
        return [self._conn, self.process.sentinel]

    def ended(self) -> tuple[bool, int | None]:
        """(whether the running point has ended, its exit code): 0 done, 1 failed as the
        point recorded, negative the signal that killed the slot, None the slot vanished."""
        if self._conn.poll():
            try:
                code = int(self._conn.recv())
            except (EOFError, OSError):  # the slot died: its exit status says how
                pass
            else:
                self.busy = False
                if code != 0:  # the slot ends itself after a failure
                    self.process.join(CLOSE_GRACE_S)
                return True, code
        elif self.process.is_alive():
            return False, None
        self.process.join(CLOSE_GRACE_S)
        self.busy = False
        return True, self.process.exitcode

    @property
    def reusable(self) -> bool:
        return not self.busy and self.process.is_alive()

    # the interface runner._stop uses for any worker
    def poll(self) -> int | None:
        return None if self.process.is_alive() else self.process.exitcode

    def terminate(self) -> None:
        self.process.terminate()

    def kill(self) -> None:
        self.process.kill()

    def wait(self, timeout: float | None = None) -> int | None:
        self.process.join(timeout)
        if self.process.is_alive():
            raise subprocess.TimeoutExpired("worker slot", timeout or 0.0)
        return self.process.exitcode

    def close(self) -> None:
        """Let an idle slot end (asked by a None on its pipe: an EOF would not come while a
        slot forked later still holds a copy of this end); killed if it does not end within
        the grace."""
        if self.process.exitcode is None:
            try:
                self._conn.send(None)
            except OSError:  # it is gone already
                pass
        self._conn.close()
        self.process.join(CLOSE_GRACE_S)
        if self.process.is_alive():
            self.process.kill()
            self.process.join()


def wait_any(slots: list[WorkerSlot], timeout_s: float) -> None:
    """Block until a running point of ``slots`` may have ended, or ``timeout_s``."""
    ready = [w for s in slots for w in s.waitables()]
    if ready:
        wait_for_any(ready, timeout=timeout_s)
