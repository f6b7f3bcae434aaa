"""``sumo-platoon export-detectors RUN_DIR``: detector outputs as tidy CSV files."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser(
        "export-detectors", help="write every detector output of a folder as CSV",
        description="Convert each inductionLoop (E1), instantInductionLoop, laneAreaDetector "
                    "(E2) and entryExitDetector (E3) output in RUN_DIR, of this project's runs "
                    "or any SUMO run, to one tidy CSV with units in the column names, plus "
                    "index.csv listing what was written. The kind is read from the XML. "
                    "Exit code 1 if a detector file could not be read (it is listed in the "
                    "index with its error; the others are exported).",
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
        if row["error"]:
            failed += 1
            print(f"{row['source']} ({row['kind']}): NOT exported: {row['error']}", file=sys.stderr)
        else:
            print(f"{row['source']} ({row['kind']}, {row['rows']} rows) -> {out / row['csv']}")
        if row.get("note") and row["note"] not in noted:  # one note per clash
            noted.add(row["note"])
            print(f"note: {row['note']}", file=sys.stderr)
    if index.empty:
        print(f"no detector output found in {args.run_dir}")
    print(f"index: {out / INDEX_NAME}")
    return 1 if failed else 0
