"""A sweep point packed so that a machine which does not share the client's disk can run it.

A Dask worker on another host sees neither the client's base scenario, nor the network it
names, nor the client's output folder. So the client sends everything a point needs and the
worker sends back everything the client keeps:

- the task: the point (``SweepPoint.to_json``), its *resolved* raw scenario (the base file
  with every override applied: the worker never reads the base file) with each file it names
  rewritten to ``inputs/<sha256[:16]>/<name>``, and the list of those inputs;
- the inputs as bytes, keyed by their SHA-256: a network shared by 100 points is read once
  and sent once to the cluster, as a task under its content key (recomputed from the
  scheduler's copy if the worker holding it dies, where scattered data would be lost), not
  with every task;
- the answer (``PointReply``): status, error, wall time, ``moe.csv``, ``moe_paper.csv``,
  ``manifest.json``, the worker log's tail, which host ran it, and the whole run folder as a
  ``.tar.gz`` when asked (``fetch_run``). The client writes them into ``OUT/runs/<id>/``.

On the worker the point runs in a private temporary folder (``tempfile``, removed after),
through the same ``studies.worker`` child process as a local sweep, so libsumo still gets a
process of its own per point and a crash costs only the point.

``ship_inputs=False`` is for a cluster that does share a disk with big inputs: the raw
scenario keeps the client's absolute paths and the worker checks they exist before running;
a missing one is reported with its path and host.

Files named inside ``sumo_args`` are passed through untouched (they are SUMO's options, not
the scenario's keys): on a cluster without a shared disk give them as absolute paths that
exist on every worker.
"""

from __future__ import annotations

import hashlib
import io
import os
import tarfile
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from sumo_platoon.errors import ScenarioError
from sumo_platoon.manifest import MANIFEST_NAME
from sumo_platoon.rundir import MOE_CSV, MOE_PAPER_CSV
from sumo_platoon.studies.sweep import SweepPoint, apply_point

INPUTS_DIR = "inputs"
MOE_FILES = (MOE_CSV, MOE_PAPER_CSV, MANIFEST_NAME)


@dataclass(frozen=True)
class NamedInput:
    key: str  # the scenario key that names the file (for messages)
    path: Path  # the client's absolute path


def _raw_point(point: SweepPoint) -> dict:
    from sumo_platoon.scenario.loader import read_toml

    return apply_point(read_toml(point.base), point.overrides, file=str(point.base),
                       sweep_file=point.sweep_file, origins=point.origins)


def named_inputs(raw: Mapping[str, Any], base_dir: Path) -> list[NamedInput]:
    """The files a raw scenario names: its network and a CSV leader profile."""
    out = []
    if isinstance(raw.get("network"), str):
        out.append(NamedInput("network", (base_dir / raw["network"]).resolve()))
    profile = (raw.get("leader") or {}).get("profile")
    if isinstance(profile, dict) and profile.get("name") == "csv" and isinstance(profile.get("path"), str):
        out.append(NamedInput("leader.profile.path", (base_dir / profile["path"]).resolve()))
    return out


def _set_input(raw: dict, key: str, value: str) -> None:
    if key == "network":
        raw["network"] = value
    else:
        raw["leader"]["profile"]["path"] = value


def digest_of(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def pack_point(point: SweepPoint, store: dict[str, bytes], *, ship_inputs: bool = True) -> dict:
    """The task of one point; its inputs' bytes are added to ``store`` (digest -> bytes), so
    points naming the same file share one entry. A file the client cannot read is a
    ``ScenarioError`` naming the key and the path, before anything is submitted."""
    import copy

    raw = copy.deepcopy(_raw_point(point))
    inputs = []
    for item in named_inputs(raw, point.base.parent):
        if not ship_inputs:
            _set_input(raw, item.key, str(item.path))
            inputs.append({"key": item.key, "path": str(item.path)})
            continue
        try:
            data = item.path.read_bytes()
        except OSError as exc:
            raise ScenarioError(f"{item.path}: cannot read this input to send it to the "
                                f"cluster ({exc.strerror})", file=str(point.base),
                                key=item.key) from exc
        digest = digest_of(data)
        store.setdefault(digest, data)
        rel = f"{INPUTS_DIR}/{digest[:16]}/{item.path.name}"
        _set_input(raw, item.key, rel)
        inputs.append({"key": item.key, "path": rel, "sha256": digest, "client_path": str(item.path)})
    return {"point": point.to_json(), "scenario": raw, "inputs": inputs,
            "base_name": point.base.stem, "base_file": str(point.base)}


def write_inputs(pdir: Path, task: Mapping[str, Any], blobs: Mapping[str, bytes]) -> None:
    for item in task["inputs"]:
        if "sha256" not in item:
            continue
        data = blobs.get(item["sha256"])
        if data is None or digest_of(data) != item["sha256"]:
            raise FileNotFoundError(2, "the input did not arrive intact with the task",
                                    item["client_path"])
        path = pdir / item["path"]
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_bytes(data)


def missing_inputs(pdir: Path, task: Mapping[str, Any]) -> list[str]:
    """``key: path`` of each input the worker cannot open."""
    missing = []
    for item in task["inputs"]:
        path = pdir / item["path"]  # an absolute path stays absolute
        if not os.access(path, os.R_OK):
            missing.append(f"{item['key']}: {path}")
    return missing


def unpack_reply(pdir: Path, reply: Mapping[str, Any]) -> dict[str, Any]:
    """Write a reply into the client's point folder; return the point's status document."""
    from sumo_platoon.atomic import write_bytes_atomic, write_json_atomic, write_text_atomic
    from sumo_platoon.studies.worker import DONE_JSON, FAILED_JSON

    run_dir = pdir / "run"
    if reply.get("archive"):
        import shutil

        shutil.rmtree(run_dir, ignore_errors=True)
        run_dir.mkdir(parents=True)
        with tarfile.open(fileobj=io.BytesIO(reply["archive"]), mode="r:gz") as tar:
            tar.extractall(run_dir, filter="data")
    for name, data in (reply.get("files") or {}).items():
        run_dir.mkdir(parents=True, exist_ok=True)
        write_bytes_atomic(run_dir / name, data)
    if reply.get("worker_log"):
        write_text_atomic(pdir / "worker.log", reply["worker_log"] + "\n")
    where = {"host": reply.get("host"), "pid": reply.get("pid")}
    if reply.get("status") == "ok":
        doc = {"status": "ok", "wall_s": reply.get("wall_s"), **where}
        (pdir / FAILED_JSON).unlink(missing_ok=True)
        write_json_atomic(pdir / DONE_JSON, doc)
    else:
        doc = {"status": "failed", "error": reply.get("error", ""), **where}
        write_json_atomic(pdir / FAILED_JSON, doc)
    return doc
