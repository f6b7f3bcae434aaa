"""Publishing a final output file whole or not at all, and making its folder.

A reader (or a run killed mid-write) must never see half a file under its final name: it is
written to a hidden temporary file in the same folder (so the rename cannot cross file
systems), flushed to disk, made as readable as any other file the user creates (mkstemp
makes it private, 0600), then renamed over the target in one step. On any failure the
temporary file is removed and the old target, if any, is left as it was.

A folder or file that cannot be made is an ``OutputWriteError`` naming the path the user
asked for (not the temporary one) and the system's reason.
"""

from __future__ import annotations

import contextlib
import json
import os
import tempfile
from collections.abc import Iterator
from pathlib import Path
from typing import Any

from sumo_platoon.errors import OutputWriteError

PUBLISHED_MODE = 0o644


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


def write_bytes_atomic(path: str | Path, data: bytes, *, make_parent: bool = True) -> None:
    with _naming(path), atomic_path(path, make_parent=make_parent) as tmp, \
            open(tmp, "wb") as fh:
        fh.write(data)
        fh.flush()
        os.fsync(fh.fileno())


def write_text_atomic(path: str | Path, text: str, *, make_parent: bool = True) -> None:
    """UTF-8 text; an encoding error half-way through leaves the old file untouched."""
    with _naming(path), atomic_path(path, make_parent=make_parent) as tmp, \
            open(tmp, "w", encoding="utf-8") as fh:
        fh.write(text)
        fh.flush()
        os.fsync(fh.fileno())


def write_json_atomic(path: str | Path, doc: Any) -> None:
    """``doc`` as indented JSON (anything else by its ``str``), written like
    ``write_text_atomic``: the studies' point, status and summary files."""
    write_text_atomic(path, json.dumps(doc, indent=2, default=str) + "\n")
