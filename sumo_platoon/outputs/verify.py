"""Is every output of a run whole? Read each to its end before a run may say "ok".

SUMO does not notice when a write fails: past a file-size limit (``ulimit -f``, with
SIGXFSZ ignored) or on a full disk it goes on and leaves an ``fcd.xml`` cut mid-element, a
``fcd.parquet`` without its footer, and the run would end "ok". So, per kind:

- ``.xml`` / ``.xml.gz``: parsed to the end (in C, no tree built); a root that never
  closes is a cut file.
- ``.parquet``: the footer is read (a cut file has none).
- ``.csv``: not empty, ends with a newline.

No row counts: on the dynamic engine vehicles join, leave and change roles mid-run, so no
count of FCD or log rows is fixed in advance. A CSV cut exactly at a line end (about one
in 40 for the engine log's rows) passes this check; the run is still "failed" when SUMO's
files were cut too, as they are on a full disk.
- ``.json``: parses.

A problem is named with the file and, when the file system says why, the OS error:
``os_error_for`` tells a file that stopped at the file-size limit (EFBIG) or on a file
system with no space left (ENOSPC) from one cut for another reason.
"""

from __future__ import annotations

import errno
import json
import os
import resource
from collections.abc import Iterable
from pathlib import Path

from sumo_platoon.errors import OutputReadError

# below this many free bytes a file system counts as full (SUMO's buffers are 4-64 kB)
FULL_DISK_BYTES = 256 << 10


def os_error_for(path: Path) -> str | None:
    """Why the system would have stopped writing ``path``: 'File too large (...)' when it
    has reached the file-size limit, 'No space left on device (...)' when its file system
    is (nearly) full; None when neither holds."""
    try:
        size = path.stat().st_size
    except OSError as exc:
        return exc.strerror
    soft, _hard = resource.getrlimit(resource.RLIMIT_FSIZE)
    if soft != resource.RLIM_INFINITY and size >= soft:
        return (f"{os.strerror(errno.EFBIG)} (the file-size limit, ulimit -f, is {soft} bytes "
                f"and the file has reached it)")
    try:
        st = os.statvfs(path.parent)
    except OSError:
        return None
    free = st.f_bavail * st.f_frsize
    if free < FULL_DISK_BYTES:
        return f"{os.strerror(errno.ENOSPC)} ({free} bytes free on its file system)"
    return None


class _NoTree:
    """A parser target with no element callbacks: lxml then parses in C, builds no tree
    and keeps memory flat whatever the file's size (a 11 MB FCD: 0.3 s)."""

    def close(self) -> None:
        return None


def _xml_whole(path: Path) -> None:
    from lxml import etree

    from sumo_platoon.outputs.xmlstream import _open, _xml_error, check_file

    p = check_file(path)
    parser = etree.XMLParser(target=_NoTree(), resolve_entities=False, no_network=True,
                             huge_tree=True)
    try:
        with _open(p) as fh:
            while chunk := fh.read(1 << 20):
                parser.feed(chunk)
        parser.close()
    except Exception as exc:  # noqa: BLE001 - lxml, gzip and OS errors all mean "not whole"
        if isinstance(exc, etree.XMLSyntaxError):  # fed text is "<string>": say which file
            exc_named: Exception = ValueError(str(exc).replace("<string>", p.name))
        else:
            exc_named = exc
        raise _xml_error(p, exc_named) from exc


def _parquet_whole(path: Path) -> None:
    import pyarrow.parquet as pq

    try:
        pq.ParquetFile(path).metadata  # noqa: B018 - reading the footer is the check
    except Exception as exc:  # noqa: BLE001 - a cut file has no footer: any error says so
        raise OutputReadError(f"{path}: no Parquet footer (truncated): {exc}") from exc


def _csv_whole(path: Path) -> None:
    size = path.stat().st_size
    if not size:  # every CSV the tool writes has at least its header
        raise OutputReadError(f"{path}: file is empty (0 bytes)")
    with open(path, "rb") as fh:
        fh.seek(size - 1)
        if fh.read(1) != b"\n":
            raise OutputReadError(f"{path}: ends mid-line (no final newline)")


def _starts_with_tag(path: Path) -> bool:
    with open(path, "rb") as fh:
        return fh.read(256).lstrip().startswith(b"<")


def check_output(path: Path) -> str | None:
    """None if ``path`` is whole, else what is wrong with it (file named, OS error if any)."""
    path = Path(path)
    try:
        if not path.is_file():
            raise OutputReadError(f"{path}: missing")
        name = path.name
        if name.endswith((".xml", ".xml.gz")):
            _xml_whole(path)
        elif name.endswith(".parquet"):
            _parquet_whole(path)
        elif name.endswith(".csv"):
            _csv_whole(path)
        elif name.endswith(".json") and _starts_with_tag(path):
            _xml_whole(path)  # a SUMO output a user named .json: SUMO writes XML there
        elif name.endswith(".json"):
            json.loads(path.read_text(encoding="utf-8"))
    except (OutputReadError, OSError, ValueError) as exc:
        why = os_error_for(path)
        return f"{exc}; {why}" if why else str(exc)
    return None


def check_run(run_dir: Path, names: Iterable[str]) -> list[str]:
    """The problems of the named files of ``run_dir`` (empty: every one is whole).
    ``sumo.log`` is SUMO's diary, not an output: a cut log hides nothing the run needs."""
    problems = []
    for name in names:
        if name == "sumo.log":
            continue
        problem = check_output(Path(run_dir) / name)
        if problem:
            problems.append(problem)
    return problems
