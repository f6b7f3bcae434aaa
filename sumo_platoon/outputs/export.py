"""Detector outputs of any SUMO run as tidy CSV files, plus an index of what was written.

Every ``*.xml`` and ``*.xml.gz`` file of a folder is opened far enough to see its root and
first record; E1 (inductionLoop), instant E1, E2 (laneAreaDetector) and E3 outputs are
converted whatever they are called, everything else (FCD, SSM, networks, routes) is passed
over. One CSV per detector file, ``<name>.csv`` with units in the column names
(``outputs/detectors.py``), and ``index.csv``: source, kind, description, csv, rows,
detectors, error. A detector file that cannot be read to its end (a run killed mid-way)
gets no CSV and its error in the index; so does an ``*.xml`` file too damaged to tell its
kind (0 bytes, cut before its first record), with kind "unknown". The others are still
exported, so nothing already readable is lost; the command line exits 1 when any row has an
error. Two inputs never share an output: sources whose CSV names would clash (``e1_600.xml``
and ``e1_600.xml.gz``, or an ``index.xml`` against the index) are named by their whole
file names, and the index's ``note`` column says so.
"""

from __future__ import annotations

from pathlib import Path

import pandas as pd

from sumo_platoon.atomic import atomic_path
from sumo_platoon.errors import OutputReadError
from sumo_platoon.outputs.detectors import detector_kind, read_detector

INDEX_NAME = "index.csv"
KIND_DESCRIPTION = {
    "e1": "inductionLoop interval aggregates",
    "instant": "instantInductionLoop per-vehicle events",
    "e2": "laneAreaDetector interval aggregates",
    "e3": "entryExitDetector interval aggregates",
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


def detector_files(folder: str | Path) -> list[tuple[Path, str, str]]:
    """(file, kind, error) of every detector output directly in ``folder``, sorted by name.
    A ``*.xml`` file that cannot be opened far enough to tell its kind (empty, cut before
    its first record, not XML) is listed too, with kind "" and the reason: it may well be a
    detector output of a killed run, and passing over it would hide that."""
    d = Path(folder)
    out = []
    for path in sorted([*d.glob("*.xml"), *d.glob("*.xml.gz")]):
        try:
            kind = detector_kind(path)
        except OutputReadError as exc:
            out.append((path, "", str(exc)))
            continue
        if kind is not None:
            out.append((path, kind, ""))
    return out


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
    """Write one CSV per detector output of ``folder`` into ``out_dir`` (default
    ``folder/detectors_csv``) and the index; returns the index. ``out_dir`` must be new,
    empty, or an earlier export's (its marker ``.sumo-platoon-export``), and no other
    process may be exporting into it (``rundir.claim_folder``)."""
    from sumo_platoon.rundir import EXPORT_MARKER, claim_folder

    src = Path(folder)
    if not src.is_dir():
        raise OutputReadError(f"{src}: not a folder")
    dest = Path(out_dir) if out_dir is not None else src / "detectors_csv"
    with claim_folder(dest, EXPORT_MARKER, "output folder"):
        return _export(src, dest)


def _export(src: Path, dest: Path) -> pd.DataFrame:
    rows = []
    found = detector_files(src)
    names = csv_names([path for path, _kind, _error in found])
    for path, kind, error in found:
        csv_name, note = names[path]
        if not error:
            try:
                kind, frame = read_detector(path)
            except OutputReadError as exc:  # e.g. cut off by a killed run: say so, go on
                error = str(exc)
        if error:
            rows.append({"source": path.name, "kind": kind or "unknown",
                         "description": KIND_DESCRIPTION.get(kind, "unreadable"),
                         "csv": "", "rows": 0, "detectors": "", "error": error, "note": note})
            continue
        csv = dest / csv_name
        _write_csv(frame, csv)
        ids = sorted(frame["detector"].unique()) if "detector" in frame.columns else []
        rows.append({
            "source": path.name, "kind": kind, "description": KIND_DESCRIPTION[kind],
            "csv": csv.name, "rows": len(frame), "detectors": " ".join(map(str, ids)), "error": "",
            "note": note,
        })
    index = pd.DataFrame(rows, columns=["source", "kind", "description", "csv", "rows",
                                        "detectors", "error", "note"])
    _write_csv(index, dest / INDEX_NAME)
    return index
