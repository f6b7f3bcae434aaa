"""SUMO's measurement outputs of any run as tidy CSV files, plus an index of every file.

Every file directly in a folder is looked at. Converted, whatever they are called (the kind
is read from the XML, never from the name): E1 (inductionLoop), instant E1, E2
(laneAreaDetector), E3 (``outputs/detectors.py``); edgeData and laneData, traffic and
emissions, tripinfo, summary and the per-vehicle emission output
(``outputs/measurements.py``). One CSV per file, ``<name>.csv`` with units in the column
names, and ``index.csv``: source, kind, description, status (``exported``, ``skipped``,
``unreadable``), reason, csv, rows, detectors, error. A file that is not exported is in the
index too, with the reason (FCD, SSM, inputs, the run's own files, anything unknown).

A measurement file that cannot be read to its end (a run killed mid-way) gets no CSV and its
error in the index; so does an ``*.xml`` file too damaged to tell its kind (0 bytes, cut
before its first record), with kind "unknown". The others are still exported, so nothing
already readable is lost; the command line exits 1 when any file is unreadable (and only
then).
"""

from __future__ import annotations

from pathlib import Path

import pandas as pd

from sumo_platoon.atomic import atomic_path, ensure_dir
from sumo_platoon.errors import OutputReadError
from sumo_platoon.outputs import measurements
from sumo_platoon.outputs.detectors import detector_kind, read_detector
from sumo_platoon.outputs.xmlstream import first_child

INDEX_NAME = "index.csv"
INDEX_COLUMNS = ["source", "kind", "description", "status", "reason", "csv", "rows",
                 "detectors", "error"]
KIND_DESCRIPTION = {
    "e1": "inductionLoop interval aggregates",
    "instant": "instantInductionLoop per-vehicle events",
    "e2": "laneAreaDetector interval aggregates",
    "e3": "entryExitDetector interval aggregates",
    **measurements.KIND_DESCRIPTION,
}
# root element of an XML file this command does not export -> why
SKIPPED_ROOTS = {
    "fcd-export": "FCD trajectories: one row per vehicle and step, not an aggregate; "
                  "sumo_platoon.outputs.fcd.read_fcd reads it",
    "SSMLog": "SSM conflicts: sumo_platoon.outputs.ssm reads them",
    "net": "a network (input)", "routes": "routes (input)", "additional": "an additional file (input)",
    "configuration": "a SUMO configuration (input)", "sumoConfiguration": "a SUMO configuration (input)",
    "vehroutes": "vehicle routes (vehroute-output): not a measurement",
    "collisions": "collision-output: the run's manifest lists the collisions",
    "statistics": "statistic-output: one summary record, not a table",
}


def _stem(path: Path) -> str:
    name = path.name
    for suffix in (".xml.gz", ".xml"):
        if name.endswith(suffix):
            return name[: -len(suffix)]
    return path.stem


def _write_csv(frame: pd.DataFrame, path: Path) -> None:
    with atomic_path(path, make_parent=False) as tmp:
        frame.to_csv(tmp, index=False)


def _is_xml(path: Path) -> bool:
    return path.name.endswith(".xml") or path.name.endswith(".xml.gz") or path.suffix == ".sumocfg"


def classify(path: Path) -> tuple[str, str, str]:
    """(kind, reason to skip or "", error) of one file."""
    if not _is_xml(path):
        reason = ("Parquet FCD: sumo_platoon.outputs.fcd.read_fcd reads it" if path.suffix == ".parquet"
                  else "not an XML output of SUMO")
        return "", reason, ""
    try:
        kind = detector_kind(path)
    except OutputReadError as exc:
        return "", "", str(exc)
    if kind is not None:
        return kind, "", ""
    other = measurements.measurement_kind(path)
    if other is not None:
        return other, "", ""
    try:
        root, _child, _attrs = first_child(path)
    except OutputReadError as exc:
        return "", "", str(exc)
    if root in ("detector", "e3Detector", "instantE1", "meandata", "tripinfos", "summary"):
        return root, f"<{root}> without any record: nothing to export", ""
    return root, SKIPPED_ROOTS.get(root, f"<{root}>: not a SUMO measurement output this command knows"), ""


def detector_files(folder: str | Path) -> list[tuple[Path, str, str]]:
    """(file, kind, error) of every measurement output directly in ``folder`` (and of every
    ``*.xml`` too damaged to tell its kind, with kind ""), sorted by name."""
    out = []
    for path in sorted(Path(folder).iterdir()):
        if not path.is_file():
            continue
        kind, reason, error = classify(path)
        if error or (kind and not reason):
            out.append((path, kind, error))
    return out


def _read(path: Path, kind: str) -> pd.DataFrame:
    if kind in ("e1", "instant", "e2", "e3"):
        return read_detector(path)[1]
    return measurements.read_measurement(path)[1]


def export_detectors(folder: str | Path, out_dir: str | Path | None = None) -> pd.DataFrame:
    """Write one CSV per measurement output of ``folder`` into ``out_dir`` (default
    ``folder/detectors_csv``) and the index of every file; returns the index."""
    src = Path(folder)
    if not src.is_dir():
        raise OutputReadError(f"{src}: not a folder")
    dest = Path(out_dir) if out_dir is not None else src / "detectors_csv"
    ensure_dir(dest, "output folder")
    rows = []
    for path in sorted(src.iterdir()):
        if not path.is_file() or path.resolve().parent == dest.resolve():
            continue
        kind, reason, error = classify(path)
        row = {"source": path.name, "kind": kind or "unknown", "csv": "", "rows": 0,
               "detectors": "", "error": "", "reason": reason}
        if reason and not error:
            rows.append({**row, "kind": kind or "other", "status": "skipped",
                         "description": "not exported"})
            continue
        if not error:
            try:
                frame = _read(path, kind)
            except OutputReadError as exc:  # e.g. cut off by a killed run: say so, go on
                error = str(exc)
        if error:
            rows.append({**row, "status": "unreadable", "reason": "unreadable",
                         "description": KIND_DESCRIPTION.get(kind, "unreadable"), "error": error})
            continue
        csv = dest / f"{_stem(path)}.csv"
        _write_csv(frame, csv)
        id_col = next((c for c in ("detector", "edge", "vehicle") if c in frame.columns), None)
        ids = sorted(frame[id_col].astype(str).unique()) if id_col and kind not in (
            "tripinfo", "emission") else []
        rows.append({**row, "kind": kind, "description": KIND_DESCRIPTION[kind],
                     "status": "exported", "csv": csv.name, "rows": len(frame),
                     "detectors": " ".join(ids)})
    index = pd.DataFrame(rows, columns=INDEX_COLUMNS)
    _write_csv(index, dest / INDEX_NAME)
    return index
