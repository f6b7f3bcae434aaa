"""Publishing a final output file whole or not at all, and making its folder.

A reader (or a run killed mid-write) must never see half a file under its final name: it is
written to a hidden temporary file in the same folder (so the rename cannot cross file
systems), flushed to disk, made as readable as any other file the user creates (mkstemp
makes it private, 0600), then renamed over the target in one step. On any failure the
temporary file is removed and the old target, if any, is left as it was.

A folder or file that cannot be made is an ``OutputWriteError`` naming the path the user
asked for (not the temporary one) and the system's reason.

**Durability.** Each ``write_*_atomic`` fsyncs its file before the rename, so a file under
its final name holds its whole content after a crash. Inside ``deferred_sync()`` the
fsync waits: every file the block writes is kept open (a duplicate descriptor, so a file
renamed later, e.g. out of a staging folder, is still the one synced) and all of them are
fsynced together, from a few threads at once, when the block ends without an error; the
block ends only when they are on disk, and a failed fsync is raised from it, naming the
file. A sweep point's worker wraps the point in one (``studies/worker.py``) and writes its
``done.json`` only after: the marker that makes a resume skip the point never precedes the
durability of the files it vouches for, and ext4 commits the fsyncs issued together in one
journal commit instead of one each (13 a point). ``durable=False`` renames without any
fsync, for a file that is written again before it is next read (a sweep's ``point.json``).
"""

from __future__ import annotations

import contextlib
import json
import os
import tempfile
import threading
from collections.abc import Iterator, Sequence
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from typing import Any

from sumo_platoon.errors import OutputWriteError

PUBLISHED_MODE = 0o644
# at most this many fsyncs in flight at the end of a deferred_sync block
SYNC_THREADS = 8
# the open deferred_sync blocks of each thread, innermost last: the final path of each file
# written -> a descriptor of its last version (an earlier one replaced under the same name
# needs none). Per thread: points run side by side in one process (threads of a Dask
# worker) must not sync each other's files, nor defer a write made outside their blocks
_local = threading.local()


def _open_blocks() -> list[dict[Path, int]]:
    blocks = getattr(_local, "blocks", None)
    if blocks is None:
        blocks = _local.blocks = []
    return blocks


def _reason(exc: OSError) -> str:
    return exc.strerror or str(exc)


def ensure_dir(path: str | Path, what: str = "folder") -> Path:
    """Make ``path`` (and its parents) unless it is already a folder."""
    path = Path(path)
    try:
        path.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise OutputWriteError(f"{path}: cannot create the {what}: {_reason(exc)}",
                               path=path) from exc
    return path


@contextlib.contextmanager
def atomic_path(path: str | Path, *, make_parent: bool = True) -> Iterator[Path]:
    """A temporary path next to ``path`` for a writer that wants a file name (pandas,
    pyarrow, matplotlib); renamed onto ``path`` when the block ends without an error."""
    path = Path(path)
    if make_parent:
        try:
            path.parent.mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            raise OutputWriteError(
                f"{path}: cannot create its folder {path.parent}: {_reason(exc)}",
                path=path) from exc
    try:
        fd, tmp_name = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.",
                                        suffix=".tmp" + path.suffix)
    except OSError as exc:
        raise OutputWriteError(f"{path}: cannot write the file: {_reason(exc)}",
                               path=path) from exc
    os.close(fd)
    tmp = Path(tmp_name)
    try:
        yield tmp
        os.chmod(tmp, PUBLISHED_MODE)
        os.replace(tmp, path)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise


@contextlib.contextmanager
def _naming(path: str | Path) -> Iterator[None]:
    """A write that fails (a full disk, the file-size limit) names the file it was for."""
    try:
        yield
    except OutputWriteError:
        raise
    except OSError as exc:
        raise OutputWriteError(f"{path}: cannot write the file: {_reason(exc)}",
                               path=path) from exc


def _make_durable(fh: Any, path: Path, durable: bool) -> None:
    """fsync ``fh`` now, or keep it for the end of the open ``deferred_sync`` block."""
    fh.flush()
    if not durable:
        return
    blocks = _open_blocks()
    if blocks:
        held = blocks[-1]
        earlier = held.pop(path, None)
        if earlier is not None:
            os.close(earlier)
        held[path] = os.dup(fh.fileno())
    else:
        os.fsync(fh.fileno())


def _fsync_one(item: tuple[int, Path]) -> None:
    fd, path = item
    try:
        os.fsync(fd)
    except OSError as exc:
        raise OutputWriteError(f"{path}: cannot write the file to disk: {_reason(exc)}",
                               path=path) from exc


def fsync_all(items: Sequence[tuple[int, Path]]) -> None:
    """fsync every descriptor of ``items`` ((fd, the path it was written for)), several at
    once; the first failure is raised (as ``OutputWriteError``) after all were tried."""
    if len(items) <= 1:
        for item in items:
            _fsync_one(item)
        return
    with ThreadPoolExecutor(max_workers=min(SYNC_THREADS, len(items))) as pool:
        for future in [pool.submit(_fsync_one, item) for item in items]:
            future.result()


@contextlib.contextmanager
def deferred_sync() -> Iterator[None]:
    """The ``write_*_atomic`` calls of the block fsync their files together at its end
    (see the module): when the block has ended without an error, all are on disk."""
    held: dict[Path, int] = {}
    blocks = _open_blocks()
    blocks.append(held)
    try:
        yield
        blocks.pop()
        fsync_all([(fd, path) for path, fd in held.items()])
    finally:
        if blocks and blocks[-1] is held:  # the block raised before its own pop
            blocks.pop()
        for fd in held.values():
            os.close(fd)


def write_bytes_atomic(path: str | Path, data: bytes, *, make_parent: bool = True,
                       durable: bool = True) -> None:
    with _naming(path), atomic_path(path, make_parent=make_parent) as tmp, \
            open(tmp, "wb") as fh:
        fh.write(data)
        _make_durable(fh, Path(path), durable)


def write_text_atomic(path: str | Path, text: str, *, make_parent: bool = True,
                      durable: bool = True) -> None:
    """UTF-8 text; an encoding error half-way through leaves the old file untouched."""
    with _naming(path), atomic_path(path, make_parent=make_parent) as tmp, \
            open(tmp, "w", encoding="utf-8") as fh:
        fh.write(text)
        _make_durable(fh, Path(path), durable)


def write_json_atomic(path: str | Path, doc: Any, *, durable: bool = True) -> None:
    """``doc`` as indented JSON (anything else by its ``str``), written like
    ``write_text_atomic``: the studies' point, status and summary files."""
    write_text_atomic(path, json.dumps(doc, indent=2, default=str) + "\n", durable=durable)
