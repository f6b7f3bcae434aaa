"""``sumo-platoon export-detectors RUN_DIR``: SUMO's measurement outputs as tidy CSV files."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser(
        "export-detectors", help="write every SUMO measurement output of a folder as CSV",
        description="Convert every SUMO measurement output in RUN_DIR, of this project's "
                    "runs or any SUMO run, to one tidy CSV with units in the column names: "
                    "inductionLoop (E1), instantInductionLoop, laneAreaDetector (E2), "
                    "entryExitDetector (E3), edgeData and laneData (traffic and emissions), "
                    "tripinfo, summary and the emission output. The kind is read from the XML. "
                    "index.csv lists every file of RUN_DIR: exported, skipped (with the "
                    "reason) or unreadable (with its error). Exit code 1 only if a file could "
                    "not be read (the others are exported).",
    )
    p.add_argument("run_dir", type=Path, help="folder holding SUMO detector output files")
    p.add_argument("--out", type=Path, default=None, metavar="DIR",
                   help="where to write the CSVs (default RUN_DIR/detectors_csv)")
    p.set_defaults(func=main)


def main(args: argparse.Namespace) -> int:
    from sumo_platoon.outputs.export import INDEX_NAME, export_detectors

    out = args.out if args.out is not None else args.run_dir / "detectors_csv"
    index = export_detectors(args.run_dir, out)
    failed = 0
    noted: set[str] = set()
    for row in index.to_dict("records"):
        if row["status"] == "unreadable":
            failed += 1
            print(f"{row['source']} ({row['kind']}): NOT exported: {row['error']}", file=sys.stderr)
        elif row["status"] == "exported":
            print(f"{row['source']} ({row['kind']}, {row['rows']} rows) -> {out / row['csv']}")
        else:
            print(f"{row['source']}: skipped: {row['reason']}")
        if row.get("note") and row["note"] not in noted:  # one note per clash
            noted.add(row["note"])
            print(f"note: {row['note']}", file=sys.stderr)
    if not (index["status"] == "exported").any():
        print(f"no measurement output found in {args.run_dir}")
    print(f"index: {out / INDEX_NAME}")
    return 1 if failed else 0
