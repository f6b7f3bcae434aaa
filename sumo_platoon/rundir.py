"""Output folders the tool owns: a marker, a lock, and a run built beside the last one.

A run into ``RUN`` (``--out RUN``):

1. **Lock** ``PARENT/.RUN.lock`` (``fcntl.flock``, not blocking): a second run into the
   same folder is refused at once, naming the process that holds it. The kernel drops
   the lock when its process dies, however it dies, so a lock file left by a killed run is
   simply taken over (and said so). The file holds the owner's pid, host and start.
2. **Ownership**: ``RUN`` is used only if it does not exist, is empty, or holds the marker
   ``.sumo-platoon-run`` that this tool writes into every folder it makes. Anything else
   (a user's thesis, another tool's ``manifest.json``) is refused before a byte is written.
3. **Build beside it**: the run is written into ``PARENT/.RUN.build-<pid>/``, never into
   ``RUN``. When it has ended and every output was read to its end
   (``outputs/verify.py``):
   - "ok" (or ``RUN`` held nothing yet): ``RUN`` is renamed away, the build renamed to
     ``RUN``, and the earlier run removed. What the earlier folder held that the tool did
     not write (a user's notes, a ``detectors_csv/`` export) is moved into the new ``RUN``
     first, under its own name or, if the new run wrote that name, ``NAME.previous-run``.
   - "failed" with an earlier run in ``RUN``: ``RUN`` is left as it was and the attempt
     becomes ``PARENT/RUN.failed-<UTC time>/``.
   The renames run with signals held back (``signals.deferred``).
4. **Stale state**: a ``.RUN.build-*`` folder whose process is gone (its lock is free) is
   a run that died (SIGKILL, power cut); the next run into ``RUN`` marks its manifest
   "failed" ("stale run (process 1234 on host gone)") and moves it to ``RUN.failed-*``.

The same marker and lock protect sweep and export folders (``claim_folder``).
"""

from __future__ import annotations

import contextlib
import errno
import fcntl
import json
import os
import shutil
import socket
import sys
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

from sumo_platoon import signals
from sumo_platoon.atomic import ensure_dir, write_text_atomic
from sumo_platoon.errors import OutputWriteError, SumoPlatoonError
from sumo_platoon.manifest import (
    COMPLETED,
    MANIFEST_NAME,
    read_manifest_or_none,
    write_manifest_or_summary,
)

RUN_MARKER = ".sumo-platoon-run"
SWEEP_MARKER = ".sumo-platoon-sweep"
EXPORT_MARKER = ".sumo-platoon-export"
STAGING = ".incomplete"
# the names of a run folder's files, declared here for every module that writes or reads
# them (the manifest's own: manifest.MANIFEST_NAME)
MOE_CSV = "moe.csv"
MOE_JSON = "moe.json"
MOE_PAPER_CSV = "moe_paper.csv"  # a sweep point's MOE under the paper's VT-Micro convention
TRACE_PARQUET = "trace.parquet"  # reference backend: spacing error and acceleration per vehicle
UNVERIFIED_MANIFEST = "manifest.unverified.json"  # an "ok" that could not be rewritten
# written by the run (or by `metrics` into it), whatever the manifest's file list says
RUN_OWN_NAMES = frozenset({MANIFEST_NAME, MOE_CSV, MOE_JSON, RUN_MARKER, STAGING})
# every name the engine, `metrics`, a sweep's backend or `export-detectors` may write into a
# run folder: a user's SUMO output is never given one of these (sumo/options.py renames it)
ENGINE_FILE_NAMES = RUN_OWN_NAMES | frozenset({
    UNVERIFIED_MANIFEST, MOE_PAPER_CSV, "engine_log.csv", "platoons.csv",
    "platoon_episodes.csv", "platoon_measures.json", "overrules.csv", "sumo.log",
    "run.sumocfg", "routes.rou.xml", "detectors.add.xml", "fcd.parquet", "fcd.xml", "ssm.xml",
    TRACE_PARQUET, "detectors_csv", "worker.log"})


class FolderError(SumoPlatoonError):
    """An output folder the tool may not use now: not its own, or another run holds it."""


def host() -> str:
    return socket.gethostname()


def _now() -> datetime:
    return datetime.now(UTC)


def process_state(pid: Any, on_host: Any) -> str:
    """'alive', 'gone' or 'unknown' (another host, or no pid recorded)."""
    if not isinstance(pid, int) or pid <= 0 or (on_host and on_host != host()):
        return "unknown"
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return "gone"
    except PermissionError:  # exists, belongs to someone else
        return "alive"
    return "alive"


def process_record() -> dict:
    """What a manifest or lock file says about the process writing it."""
    return {"pid": os.getpid(), "host": host(), "started_utc": _now().isoformat(timespec="seconds"),
            "argv": list(sys.argv)}


# -- marker -------------------------------------------------------------------------------
def is_marked(folder: Path, marker: str = RUN_MARKER) -> bool:
    return (Path(folder) / marker).is_file()


def mark(folder: Path, marker: str = RUN_MARKER) -> None:
    from sumo_platoon import __version__

    doc = {"tool": "sumo-platoon", "version": __version__,
           "created_utc": _now().isoformat(timespec="seconds"),
           "note": "this folder was made by sumo-platoon; it may replace what it wrote here"}
    write_text_atomic(Path(folder) / marker, json.dumps(doc) + "\n", make_parent=False)


def check_owned(folder: Path, marker: str = RUN_MARKER, what: str = "run folder",
                option: str = "--out", ignore: frozenset[str] = frozenset()) -> None:
    """Refuse ``folder`` if it is a non-empty folder without ``marker`` (entries named in
    ``ignore``, e.g. a lock file the tool keeps inside, do not count)."""
    folder = Path(folder)
    if not folder.is_dir() or is_marked(folder, marker):
        return
    try:
        entries = sorted(p.name for p in folder.iterdir() if p.name not in ignore)
    except OSError as exc:
        raise OutputWriteError(f"{folder}: cannot read the {what}: {exc.strerror}",
                               path=folder) from exc
    if not entries:
        return
    shown = ", ".join(entries[:5]) + (f" and {len(entries) - 5} more" if len(entries) > 5 else "")
    raise FolderError(
        f"{folder}: not a sumo-platoon {what} (no {marker} marker) and not empty (it holds "
        f"{shown}); nothing was written or deleted. Choose another {option}, or, if an older "
        f"sumo-platoon made it, add the marker: touch {folder / marker}")


# -- lock ---------------------------------------------------------------------------------
@dataclass
class FolderLock:
    path: Path
    fd: int
    took_over: dict | None = None  # what a lock left by a dead process said

    @classmethod
    def acquire(cls, path: Path, busy: str) -> FolderLock:
        """Lock ``path`` or raise ``FolderError`` (``busy``, then who holds it)."""
        for _ in range(20):
            try:
                fd = os.open(path, os.O_RDWR | os.O_CREAT, 0o644)
            except OSError as exc:
                raise OutputWriteError(f"{path}: cannot create the lock file: {exc.strerror}",
                                       path=path) from exc
            try:
                fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
            except OSError as exc:
                holder = _read_fd(fd)
                os.close(fd)
                if exc.errno not in (errno.EWOULDBLOCK, errno.EAGAIN):
                    raise OutputWriteError(f"{path}: cannot lock: {exc.strerror}", path=path) from exc
                who = ""
                if holder:
                    who = (f" (process {holder.get('pid')} on {holder.get('host')}, started "
                           f"{holder.get('started_utc')})")
                raise FolderError(f"{busy}{who}; wait for it to finish or choose another "
                                  f"--out") from None
            # the holder before us may have removed the file after we opened it: then our
            # lock is on a file nobody else will find, so try again on the new one
            try:
                same = os.path.samestat(os.fstat(fd), os.stat(path))
            except FileNotFoundError:
                same = False
            if same:
                break
            os.close(fd)
        else:  # pragma: no cover - 20 rounds of a lock file removed under us
            raise FolderError(f"{path}: the lock file keeps disappearing")
        left = _read_fd(fd)
        os.ftruncate(fd, 0)
        os.pwrite(fd, (json.dumps(process_record()) + "\n").encode(), 0)
        return cls(path, fd, left or None)

    def release(self) -> None:
        if self.fd < 0:
            return
        with contextlib.suppress(OSError):
            os.unlink(self.path)  # while still held: the next one gets a fresh file
        os.close(self.fd)
        self.fd = -1


def _read_fd(fd: int) -> dict:
    try:
        raw = os.pread(fd, 4096, 0)
        doc = json.loads(raw.decode("utf-8")) if raw.strip() else {}
    except (OSError, ValueError):
        return {}
    return doc if isinstance(doc, dict) else {}


def stale_lock_note(folder: Path, lock: FolderLock) -> list[str]:
    left = lock.took_over
    if not left:
        return []
    return [f"{folder}: the lock left by process {left.get('pid')} on {left.get('host')} "
            f"(gone) was taken over"]


# -- a general folder (sweeps, exports) -----------------------------------------------------
@contextlib.contextmanager
def claim_folder(folder: Path, marker: str, what: str, option: str = "--out",
                 ) -> Iterator[list[str]]:
    """Lock and own ``folder`` for a block: refuse a foreign one, make it if needed and
    mark it. Yields notes for the user (a stale lock taken over)."""
    folder = Path(folder)
    if folder.exists() and not folder.is_dir():
        raise OutputWriteError(f"{folder}: cannot create the {what}: File exists", path=folder)
    ensure_dir(folder.parent, f"parent of the {what}")
    lock = FolderLock.acquire(folder.parent / f".{folder.name}.lock",
                              f"{folder}: another sumo-platoon process is writing into this {what}")
    try:
        check_owned(folder, marker, what, option)
        ensure_dir(folder, what)
        if not is_marked(folder, marker):
            mark(folder, marker)
        yield stale_lock_note(folder, lock)
    finally:
        lock.release()


# -- a run folder -------------------------------------------------------------------------
def _stamp() -> str:
    return _now().strftime("%Y%m%dT%H%M%SZ")


def _free_name(parent: Path, name: str) -> Path:
    path, k = parent / name, 2
    while path.exists():
        path, k = parent / f"{name}-{k}", k + 1
    return path


def unfinished(run_dir: Path) -> str | None:
    """A sentence if ``run_dir``'s manifest says "running": still under way, or a stale run
    whose process is gone; None otherwise."""
    m = read_manifest_or_none(Path(run_dir))
    if not m or m.get("status") != "running":
        return None
    proc = m.get("process") or {}
    state = process_state(proc.get("pid"), proc.get("host"))
    pid = proc.get("pid", "?")
    if state == "alive":
        return f"{run_dir}: the run is still under way (process {pid}); its outputs are not final"
    if state == "gone":
        return (f"{run_dir}: stale run (process {pid} on {proc.get('host')} gone): it never "
                f"finished and its outputs are partial")
    return f"{run_dir}: the run never finished (manifest status 'running'); its outputs are partial"


def tool_written(folder: Path) -> set[str]:
    """Names in ``folder`` the tool wrote: its manifest's list, the engine's own names, and
    ``NAME.previous-run[-k]`` of one of those (an earlier version carried an engine file it
    did not recognise over under that name, and every rerun added one more)."""
    m = read_manifest_or_none(folder) or {}
    listed = m.get("files") if isinstance(m.get("files"), list) else []
    ours = set(ENGINE_FILE_NAMES) | {str(n) for n in listed}
    if folder.is_dir():
        for entry in folder.iterdir():
            base = entry.name
            while ".previous-run" in base:
                base = base[:base.rindex(".previous-run")]
            if base != entry.name and base in ours:
                ours.add(entry.name)
    return ours


def carry_over(old: Path, new: Path) -> list[str]:
    """Move what ``old`` holds that the tool did not write into ``new``; their names."""
    if not old.is_dir():
        return []
    ours = tool_written(old)
    moved = []
    for entry in sorted(old.iterdir()):
        if entry.name in ours:
            continue
        dest = new / entry.name
        if dest.exists() or dest.is_symlink():
            dest = _free_name(new, f"{entry.name}.previous-run")
        os.rename(entry, dest)
        moved.append(dest.name)
    return moved


@dataclass
class RunSlot:
    final: Path
    build: Path
    lock: FolderLock
    notes: list[str] = field(default_factory=list)
    given: Path | None = None  # --out as the user wrote it (final is its resolved path)

    @property
    def has_previous(self) -> bool:
        return self.final.is_dir() and any(self.final.iterdir())

    def finish(self, run: Callable[[Path], dict]) -> tuple[Path, dict]:
        """Run ``run(build_dir) -> manifest`` and put its folder in place; returns (where it
        is, its manifest). Releases the lock."""
        try:
            with signals.handling():
                return self._finish(run)
        finally:
            self.lock.release()

    def _finish(self, run: Callable[[Path], dict]) -> tuple[Path, dict]:
        try:
            manifest = run(self.build)
        except BaseException as exc:
            manifest = read_manifest_or_none(self.build)
            if manifest is None:  # refused before it began: nothing to keep
                shutil.rmtree(self.build, ignore_errors=True)
                if isinstance(exc, OSError) and not isinstance(exc, SumoPlatoonError):
                    raise OutputWriteError(f"{self.final}: {_os_text(exc)}") from exc
                raise
            if manifest.get("status") in (None, "running", *COMPLETED):
                manifest["status"] = "failed"
                manifest["reason"] = (signals.describe(exc) if isinstance(exc, KeyboardInterrupt)
                                      else self._short(f"{type(exc).__name__}: {_os_text(exc)}"))
            self._verify(manifest)
            where = self._commit(manifest)
            exc.run_dir = self.shown(where)  # type: ignore[attr-defined] - for the message
            if isinstance(exc, OSError):
                return self.shown(where), manifest  # a full disk: the run's failure, not a crash
            raise
        self._verify(manifest)
        where = self._commit(manifest)
        moved = self._relocated(manifest, where)
        if self.notes:  # stale runs cleared, files carried over: on record, and shown
            manifest.setdefault("warnings", []).extend(self.notes)
        if moved or self.notes:
            write_manifest_or_summary(where, manifest)
        return self.shown(where), manifest

    def shown(self, where: Path) -> Path:
        """``where`` as the user spelt the run folder (``--out run``, not its resolved path),
        where that names the same place."""
        given = self.given
        if given is None:
            return where
        if where == self.final:
            return given
        if where.parent == self.final.parent and os.path.realpath(given.parent) == str(where.parent):
            return given.parent / where.name
        return where

    def _relocated(self, manifest: dict, where: Path) -> bool:
        """Paths the run recorded inside its build folder (the replay command), now under
        the folder it was moved to; True if any changed."""
        build, final = str(self.build), str(where)

        def fix(value):
            if isinstance(value, str):
                return value.replace(build, final)
            if isinstance(value, list):
                return [fix(v) for v in value]
            if isinstance(value, dict):
                return {k: fix(v) for k, v in value.items()}
            return value

        changed = False
        for key, value in list(manifest.items()):
            fixed = fix(value)
            if fixed != value:
                manifest[key] = fixed
                changed = True
        return changed

    def _short(self, text: str) -> str:
        """Paths inside the build folder, by their names in the run folder."""
        return text.replace(f"{self.build}/", "")

    def _verify(self, manifest: dict) -> None:
        from sumo_platoon.outputs.verify import check_run

        names = [n for n in manifest.get("files") or [] if isinstance(n, str)]
        if not names:  # the run ended before it could list its files: take what is there
            names = sorted(p.name for p in self.build.iterdir() if p.is_file()
                           and not p.name.startswith(".") and p.name != MANIFEST_NAME)
        names += [n for n in (MOE_CSV, MOE_JSON)
                  if (self.build / n).is_file() and n not in names]
        problems = check_run(self.build, names)
        short = [self._short(p) for p in problems]
        if manifest.get("status") in COMPLETED and short:
            manifest["status"] = "failed"
            manifest["reason"] = "incomplete output: " + " | ".join(short)
        elif short:  # failed anyway: say which files are cut, the reason says why
            cut = [Path(n).name for n in names if check_run(self.build, [n])]
            manifest["reason"] = f"{manifest.get('reason')} | incomplete: {', '.join(cut)}"
        if short:
            manifest["incomplete_files"] = short
        if read_manifest_or_none(self.build) == manifest:
            return
        if not write_manifest_or_summary(self.build, manifest):
            # a manifest saying "ok" must not stay: set it aside under a name no reader takes
            with contextlib.suppress(OSError):
                os.replace(self.build / MANIFEST_NAME, self.build / UNVERIFIED_MANIFEST)

    def _commit(self, manifest: dict) -> Path:
        with signals.deferred():
            if manifest.get("status") in COMPLETED or not self.has_previous:
                self._swap_in()
                return self.final
            target = _free_name(self.final.parent, f"{self.final.name}.failed-{_stamp()}")
            os.rename(self.build, target)
            return target

    def _swap_in(self) -> None:
        if self.final.is_dir() and not any(self.final.iterdir()):
            self.final.rmdir()
        if not self.final.exists():
            os.rename(self.build, self.final)
            return
        old = _free_name(self.final.parent, f".{self.final.name}.old-{os.getpid()}")
        os.rename(self.final, old)
        os.rename(self.build, self.final)
        moved = carry_over(old, self.final)
        if moved:
            self.notes.append(f"kept from the earlier run folder (not outputs of this run): "
                              f"{', '.join(moved)}")
        shutil.rmtree(old)


def _os_text(exc: BaseException) -> str:
    if isinstance(exc, OSError) and exc.strerror:
        names = [str(f) for f in (exc.filename, exc.filename2) if f is not None]
        return f"{' -> '.join(names)}: {exc.strerror}" if names else exc.strerror
    return str(exc)


def _recover(final: Path) -> list[str]:
    """Deal with what dead runs into ``final`` left beside it (the lock is ours)."""
    notes = []
    parent = final.parent
    for old in sorted(parent.glob(f".{final.name}.old-*")):  # killed mid-swap
        if not is_marked(old):
            continue  # not ours after all: leave it alone
        if not final.exists():
            os.rename(old, final)
            notes.append(f"{final}: restored the earlier run a killed run had set aside")
        else:
            carry_over(old, final)
            shutil.rmtree(old)
    for build in sorted(parent.glob(f".{final.name}.build-*")):
        if not is_marked(build):
            continue  # not ours after all: leave it alone
        manifest = read_manifest_or_none(build)
        if manifest is None:  # died before its manifest: nothing but generated inputs
            shutil.rmtree(build)
            continue
        proc = manifest.get("process") or {}
        if manifest.get("status") == "running":
            manifest["status"] = "failed"
            manifest["reason"] = (f"stale run (process {proc.get('pid', '?')} on "
                                  f"{proc.get('host', '?')} gone): it never finished")
            write_manifest_or_summary(build, manifest)
        if manifest.get("status") in COMPLETED and not final.exists():
            os.rename(build, final)
            notes.append(f"{final}: published a finished run whose process died before it could")
            continue
        target = _free_name(parent, f"{final.name}.failed-{_stamp()}")
        os.rename(build, target)
        notes.append(f"{final}: stale run (process {proc.get('pid', '?')} gone) found: its "
                     f"partial outputs are in {target}")
    return notes


def resolve_run_folder(run_dir: str | Path) -> Path:
    """The folder a run into ``run_dir`` really writes, resolved once: symlinks followed
    (``--out LINK`` and ``--out TARGET`` are one folder, one lock; the link stays a link),
    ``RUN/sub/..`` is ``RUN``. Refused (``FolderError``, before anything is written): the
    working directory or a folder holding it (the run folder is replaced as a whole at the
    end, which would pull the working directory from under the shell), and a path with a
    comma (SUMO's file lists are comma-separated: it would refuse its own files)."""
    final = Path(os.path.realpath(run_dir))
    cwd = Path.cwd().resolve()
    if cwd == final or cwd.is_relative_to(final):
        raise FolderError(f"{run_dir}: is the working directory or holds it ({final}); a run "
                          f"folder is replaced as a whole when the run ends: choose a folder "
                          f"inside it, e.g. --out {Path(run_dir) / 'run'}")
    if "," in str(final):
        raise FolderError(f"{run_dir}: the run folder's path has a comma ({final}); SUMO's file "
                          f"lists are comma-separated, so it would refuse the run's own files: "
                          f"choose a path without one")
    return final


def claim(run_dir: str | Path) -> RunSlot:
    """Lock ``run_dir``, check it is the tool's, clear up after dead runs, and make the
    build folder beside it. Raises before anything is written if it cannot."""
    final = resolve_run_folder(run_dir)
    if final.exists() and not final.is_dir():
        raise OutputWriteError(f"{run_dir}: cannot create the run folder: File exists", path=final)
    try:
        final.parent.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise OutputWriteError(f"{run_dir}: cannot create the run folder: {exc.strerror}",
                               path=final) from exc
    lock = FolderLock.acquire(final.parent / f".{final.name}.lock",
                              f"{run_dir}: another run is writing into this folder")
    try:
        check_owned(final)
        notes = stale_lock_note(final, lock) + _recover(final)
        build = final.parent / f".{final.name}.build-{os.getpid()}"
        build.mkdir()
        mark(build)
    except BaseException:
        lock.release()
        raise
    return RunSlot(final, build, lock, notes, given=Path(run_dir))


def build_folders(run_dir: Path) -> list[Path]:
    """The build folders of runs into ``run_dir`` now beside it (under way or dead)."""
    final = Path(run_dir)
    return sorted(final.parent.glob(f".{final.name}.build-*"))


def check_finished(run_dir: str | Path) -> None:
    """For commands that read a run folder: refuse one whose run is under way or died
    ("stale run (process 1234 gone)"), or that does not exist while a run into it is being
    built beside it, with a sentence saying which."""
    run_dir = Path(run_dir)
    message = unfinished(run_dir)
    if message is None and not run_dir.exists():
        for build in build_folders(run_dir):
            proc = (read_manifest_or_none(build) or {}).get("process") or {}
            state = process_state(proc.get("pid"), proc.get("host"))
            if state == "alive":
                message = (f"{run_dir}: no run folder yet: a run into it is under way "
                           f"(process {proc.get('pid')}, building {build.name})")
            elif state == "gone":
                message = (f"{run_dir}: no run folder: stale run (process {proc.get('pid')} "
                           f"gone) left its partial outputs in {build}")
            if message:
                break
    if message is not None:
        raise FolderError(message)
