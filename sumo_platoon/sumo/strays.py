"""The proof that a run wrote nothing outside its run folder.

``sumo/options.py`` sends every output it knows of into the run folder; this is the check
that nothing else got out (an option SUMO adds in a later release, a device that picks its
own file name). Before SUMO starts, the files at the top of each watched folder (the working
directory, the folders of the scenario, the sumocfg and the user's route and additional
files: ``options.watched_folders``) are listed with their inode, size and modification time;
after the run, a file that is new or changed there is a stray and makes the run "failed",
naming it. It is left where it is: the tool does not move what it cannot prove it wrote.

Only regular files whose name does not begin with a dot count: the tool's own lock and
build folders (``.RUN.lock``, ``.RUN.build-PID``) and other runs' folders are not files of
this run. A file a user edits in those folders while a run is under way is reported too.
"""

from __future__ import annotations

import os
from pathlib import Path

Snapshot = dict[Path, dict[str, tuple[int, int, int]]]


def _listing(folder: Path) -> dict[str, tuple[int, int, int]]:
    out = {}
    try:
        with os.scandir(folder) as entries:
            for entry in entries:
                if entry.name.startswith("."):
                    continue
                try:
                    if not entry.is_file(follow_symlinks=False):
                        continue
                    st = entry.stat(follow_symlinks=False)
                except OSError:
                    continue
                out[entry.name] = (st.st_ino, st.st_size, st.st_mtime_ns)
    except OSError:
        return {}
    return out


def snapshot(folders: list[Path]) -> Snapshot:
    return {f: _listing(f) for f in folders}


def strays(before: Snapshot) -> list[Path]:
    """Files new or changed in the watched folders since ``before``."""
    out = []
    for folder, was in before.items():
        for name, stat in sorted(_listing(folder).items()):
            if was.get(name) != stat:
                out.append(folder / name)
    return out


def mark_strays(manifest: dict, found: list[Path]) -> dict:
    """The manifest of a run that left ``found`` outside its folder: failed, naming them."""
    if not found:
        return manifest
    shown = ", ".join(str(p) for p in found[:5]) + (f" and {len(found) - 5} more"
                                                    if len(found) > 5 else "")
    why = (f"wrote outside the run folder: {shown} (new or changed while the run was under "
           f"way; left where they are)")
    manifest["stray_files"] = [str(p) for p in found]
    if manifest.get("status") == "ok":
        manifest["status"], manifest["reason"] = "failed", why
    else:
        manifest["reason"] = f"{manifest.get('reason')} | {why}"
    return manifest
