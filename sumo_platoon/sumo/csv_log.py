"""A CSV file the engine writes row by row during a run (platoons.csv, overrules.csv).

A full disk or the file-size limit stops the writing, not the run: the first OSError is
kept in ``error`` and outputs/verify.py reports it after the run.
"""

from __future__ import annotations

import csv
from collections.abc import Sequence
from pathlib import Path


class CsvLog:
    def __init__(self, path: Path, columns: Sequence[str]):
        self.path = path
        self._fh = open(path, "w", newline="", encoding="utf-8")  # noqa: SIM115 - close()
        self._csv = csv.writer(self._fh)
        self.error: OSError | None = None
        self._row(columns)

    def _row(self, row) -> None:
        if self.error is not None:
            return
        try:
            self._csv.writerow(row)
        except OSError as exc:
            self.error = exc

    def close(self) -> None:
        if not self._fh.closed:
            try:
                self._fh.close()
            except OSError as exc:
                self.error = exc
