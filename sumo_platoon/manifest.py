"""``manifest.json``: what a run was, how it went, and what it wrote.

The manifest is written twice: with status "running" before the first step (so a run that
is killed leaves a manifest that says it never finished) and once more at the end with
"ok" or "failed" and the reason. Both writes are atomic (temporary file, then rename).
It names the process and host that write it, so that a "running" manifest whose process
is gone is recognised as a stale run (``rundir.unfinished``).

Its file name is ``MANIFEST_NAME``, here only; the run folder's other names are rundir's.
The measures' reader, which also checks the vehicles they need, is
``measures.run.read_manifest``.
"""

from __future__ import annotations

import dataclasses
import json
import math
import os
import platform
import socket
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

import numpy as np

from sumo_platoon import __version__
from sumo_platoon.atomic import write_text_atomic
from sumo_platoon.errors import SumoPlatoonError

MANIFEST_NAME = "manifest.json"
# the statuses of a run that completed, its data valid ("incidents": sumo/incidents.py)
COMPLETED = ("ok", "incidents")
SCHEMA_VERSION = 1


def to_jsonable(value: Any) -> Any:
    """Dataclasses, paths, tuples, numpy values -> plain JSON; non-finite floats -> None."""
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return {f.name: to_jsonable(getattr(value, f.name)) for f in dataclasses.fields(value)}
    if isinstance(value, dict):
        return {str(k): to_jsonable(v) for k, v in value.items()}
    if isinstance(value, list | tuple | set | frozenset):
        return [to_jsonable(v) for v in value]
    if isinstance(value, Path):
        return str(value)
    if isinstance(value, np.ndarray):
        return to_jsonable(value.tolist())
    if isinstance(value, np.generic):
        return to_jsonable(value.item())
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


def now_iso() -> str:
    return datetime.now(UTC).isoformat(timespec="seconds")


def base_manifest(scenario: Any, sumo_version: str, command: list[str]) -> dict:
    return {
        "schema": SCHEMA_VERSION,
        "status": "running",
        "reason": None,
        "scenario_name": scenario.name,
        "scenario": to_jsonable(scenario),
        "versions": {
            "sumo_platoon": __version__,
            "sumo": sumo_version,
            "python": platform.python_version(),
            "numpy": np.__version__,
        },
        "discretisation": {
            "step_s": scenario.step_s,
            "step_method": scenario.step_method,
            "lag_method": scenario.lag_method,
            "interpolate_delays": getattr(scenario, "interpolate_delays", False),
        },
        "sumo_command": command,
        "started_utc": now_iso(),
        # who writes it: a "running" manifest whose process is gone is a stale run
        "process": {"pid": os.getpid(), "host": socket.gethostname()},
    }


def write_manifest(run_dir: Path, manifest: dict) -> Path:
    path = Path(run_dir) / MANIFEST_NAME
    write_text_atomic(path, json.dumps(to_jsonable(manifest), indent=2, allow_nan=False) + "\n",
                      make_parent=False)
    return path


def read_manifest_or_none(folder: Path) -> dict | None:
    """The manifest if it is a readable JSON object within the limits, else None (the
    command that reads the folder then says what is wrong with it, in its own words)."""
    from sumo_platoon.limits import read_json_file

    try:
        doc = read_json_file(Path(folder) / MANIFEST_NAME)
    except (OSError, ValueError, RecursionError, SumoPlatoonError):
        return None
    return doc if isinstance(doc, dict) else None


def write_manifest_or_summary(folder: Path, manifest: dict) -> bool:
    """Rewrite the manifest; on a full disk, overwrite the old one in place with the few
    keys that say how the run ended (no new block is needed for that). False if even
    that failed."""
    try:
        write_manifest(folder, manifest)
        return True
    except OSError:
        pass
    path = Path(folder) / MANIFEST_NAME
    short = {k: manifest.get(k) for k in ("schema", "status", "reason", "scenario_name",
                                           "process", "started_utc", "incomplete_files")}
    short["note"] = "the full manifest could not be written (see reason); this is its summary"
    try:
        data = json.dumps(short, default=str).encode()
        size = path.stat().st_size
        if len(data) > size:
            return False
        with open(path, "r+b") as fh:
            fh.write(data + b" " * (size - len(data) - 1) + b"\n")
            fh.flush()
            os.fsync(fh.fileno())
    except OSError:
        return False
    return True
