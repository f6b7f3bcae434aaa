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
then). Two inputs never share an output: sources whose CSV names would clash
(``e1_600.xml`` and ``e1_600.xml.gz``, or an ``index.xml`` against the index) are named by
their whole file names, and the index's ``note`` column says so. The output folder is the
tool's own (its marker ``.sumo-platoon-export``) and locked while an export writes it.
"""

from __future__ import annotations

from pathlib import Path

import pandas as pd

from sumo_platoon.atomic import atomic_path
from sumo_platoon.errors import OutputReadError
from sumo_platoon.outputs import measurements
from sumo_platoon.outputs.detectors import detector_kind, read_detector
from sumo_platoon.outputs.xmlstream import first_child

INDEX_NAME = "index.csv"
INDEX_COLUMNS = ["source", "kind", "description", "status", "reason", "note", "csv", "rows",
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


def csv_names(sources: list[Path]) -> dict[Path, tuple[str, str]]:
    """source -> (CSV name, note). ``<stem>.csv``, unless two sources share a stem
    (``e1_600.xml`` and ``e1_600.xml.gz``) or a stem is the index's: then each of those is
    named by its whole file name (``e1_600.xml.csv``, ``e1_600.xml.gz.csv``,
    ``index.xml.csv``), so no CSV overwrites another and none the index."""
    by_stem: dict[str, list[Path]] = {}
    for path in sources:
        by_stem.setdefault(_stem(path), []).append(path)
    index_stem = Path(INDEX_NAME).stem
    out = {}
    for stem, paths in by_stem.items():
        if len(paths) == 1 and stem != index_stem:
            out[paths[0]] = (f"{stem}.csv", "")
            continue
        if stem == index_stem and len(paths) == 1:
            note = f"{paths[0].name} would be {INDEX_NAME}, the index: named by its file name"
        else:
            note = (f"{' and '.join(p.name for p in paths)} would all be {stem}.csv: each "
                    f"named by its file name")
        for path in paths:
            out[path] = (f"{path.name}.csv", note)
    return out


def export_detectors(folder: str | Path, out_dir: str | Path | None = None) -> pd.DataFrame:
    """Write one CSV per measurement output of ``folder`` into ``out_dir`` (default
    ``folder/detectors_csv``) and the index of every file; returns the index. ``out_dir``
    must be new, empty, or an earlier export's (its marker ``.sumo-platoon-export``), and no
    other process may be exporting into it (``rundir.claim_folder``)."""
    from sumo_platoon.rundir import EXPORT_MARKER, claim_folder

    src = Path(folder)
    if not src.is_dir():
        raise OutputReadError(f"{src}: not a folder")
    dest = Path(out_dir) if out_dir is not None else src / "detectors_csv"
    with claim_folder(dest, EXPORT_MARKER, "output folder"):
        return _export(src, dest)


def run_end_of(folder: Path) -> float | None:
    """The SUMO time of a run folder's last step (manifest: control_start_s + simulated_s),
    None for a folder that is not a finished run's."""
    import json

    from sumo_platoon.manifest import MANIFEST_NAME

    try:
        m = json.loads((folder / MANIFEST_NAME).read_text(encoding="utf-8"))
        return float(m["control_start_s"]) + float(m["simulated_s"])
    except (OSError, ValueError, KeyError, TypeError):
        return None


def clip_to_run(frame: pd.DataFrame, run_end_s: float | None) -> tuple[pd.DataFrame, str]:
    """Interval ends past the run's last step set to it, and a note saying so.

    The engine's last step is labelled ``run_end_s`` (its FCD has that row); SUMO closes the
    interval under way when the engine closes it, one step later, and writes that time as
    its end (a sumocfg ending at 1100 s: an interval ending at 1100.1 s). The values are
    SUMO's, measured over the steps labelled begin .. run_end_s."""
    if run_end_s is None or frame.empty or not {"begin_s", "end_s"} <= set(frame.columns):
        return frame, ""
    end = pd.to_numeric(frame["end_s"], errors="coerce")
    past = end > run_end_s + 1e-9
    if not past.any():
        return frame, ""
    frame = frame.copy()
    frame["end_s"] = end.where(~past, run_end_s)
    was = sorted(set(end[past].round(9)))
    return frame, (f"{int(past.sum())} interval end(s) at {', '.join(f'{x:g}' for x in was)} s "
                   f"clipped to the run's last step, {run_end_s:g} s (SUMO closed them one step "
                   f"later, when the run ended)")


def _export(src: Path, dest: Path) -> pd.DataFrame:
    rows = []
    # hidden files are the tool's own bookkeeping (markers, locks), never SUMO outputs
    files = [p for p in sorted(src.iterdir()) if p.is_file() and not p.name.startswith(".")
             and p.resolve().parent != dest.resolve()]
    classified = [(path, *classify(path)) for path in files]
    run_end_s = run_end_of(src)
    names = csv_names([p for p, _kind, reason, error in classified if error or not reason])
    for path, kind, reason, error in classified:
        row = {"source": path.name, "kind": kind or "unknown", "csv": "", "rows": 0,
               "detectors": "", "error": "", "reason": reason, "note": ""}
        if reason and not error:
            rows.append({**row, "kind": kind or "other", "status": "skipped",
                         "description": "not exported"})
            continue
        csv_name, row["note"] = names[path]
        if not error:
            try:
                frame = _read(path, kind)
            except OutputReadError as exc:  # e.g. cut off by a killed run: say so, go on
                error = str(exc)
        if error:
            rows.append({**row, "status": "unreadable", "reason": "unreadable",
                         "description": KIND_DESCRIPTION.get(kind, "unreadable"), "error": error})
            continue
        frame, clipped = clip_to_run(frame, run_end_s)
        if clipped:
            row["note"] = "; ".join(x for x in (row["note"], clipped) if x)
        csv = dest / csv_name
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
