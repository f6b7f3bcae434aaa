"""A warm parent for the point processes of a Dask worker: ``python -m sumo_platoon.studies.zygote``.

libsumo needs a process per point, and a fresh interpreter per point costs about 1.1 s of
imports, as much as a small SUMO run. A local sweep forks its workers from the scheduler,
but a Dask worker is multi-threaded and must not fork itself (a lock held by another of its
threads would stay locked in the child forever), and multiprocessing's fork server
re-imports the parent's ``__main__`` in every child. So each Dask worker thread keeps one
of these: a single-threaded process that imported the heavy modules once and forks one
child per point.

Protocol on its stdin/stdout: one point folder per line in, one exit code per line out
(negative: the signal that killed the child, as ``subprocess`` reports it). A thread of the
zygote watches its parent and, when the parent is gone, kills the running point and exits;
each point asks the kernel to kill it when the zygote dies (``PR_SET_PDEATHSIG``), so a
SIGKILLed Dask worker leaves no point running behind it. The zygotes of a process are a
pool (one per concurrently running point), not one per thread: a worker's threads may
come and go.
"""

from __future__ import annotations

import ctypes
import os
import signal
import subprocess
import sys
import threading
from pathlib import Path

PR_SET_PDEATHSIG = 1


def die_with_parent() -> None:
    """SIGKILL this process when its parent ends (Linux); a no-op elsewhere."""
    try:
        libc = ctypes.CDLL(None, use_errno=True)
        libc.prctl(PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0)
    except (OSError, AttributeError):
        pass


_child = {"pid": 0}


def _watch_parent(parent_pid: int) -> None:
    import time

    while os.getppid() == parent_pid:
        time.sleep(0.2)
    if _child["pid"]:
        try:
            os.kill(_child["pid"], signal.SIGKILL)
        except OSError:
            pass
    os._exit(3)


def serve() -> int:
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    threading.Thread(target=_watch_parent, args=(os.getppid(),), daemon=True).start()
    from sumo_platoon.studies.worker import forked_main, preload

    preload()
    out = sys.stdout
    for line in sys.stdin:
        pdir = line.strip()
        if not pdir:
            continue
        pid = os.fork()
        if pid == 0:  # the point: its own stdin, its output to its worker.log
            die_with_parent()
            devnull = os.open(os.devnull, os.O_RDONLY)
            os.dup2(devnull, 0)
            code = 1
            try:
                forked_main(pdir)
            except SystemExit as exc:
                code = exc.code if isinstance(exc.code, int) else 1
            finally:
                os._exit(code)
        _child["pid"] = pid
        _, status = os.waitpid(pid, 0)
        _child["pid"] = 0
        out.write(f"{os.waitstatus_to_exitcode(status)}\n")
        out.flush()
    return 0


_idle: list[subprocess.Popen] = []
_lock = threading.Lock()


def _take() -> subprocess.Popen:
    with _lock:
        while _idle:
            proc = _idle.pop()
            if proc.poll() is None:
                return proc
    return subprocess.Popen([sys.executable, "-m", "sumo_platoon.studies.zygote"],
                            stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True, bufsize=1)


def run_forked(pdir: str | Path) -> int | None:
    """Run one point through an idle zygote of this process (started if none is idle);
    its exit code, or None if the zygote itself died (the caller then settles the point as
    a dead worker)."""
    proc = _take()
    try:
        assert proc.stdin is not None and proc.stdout is not None
        proc.stdin.write(f"{pdir}\n")
        proc.stdin.flush()
        line = proc.stdout.readline()
    except (BrokenPipeError, OSError):
        line = ""
    if not line:
        proc.kill()
        proc.wait()
        return None
    with _lock:
        _idle.append(proc)
    return int(line)


if __name__ == "__main__":
    sys.exit(serve())
