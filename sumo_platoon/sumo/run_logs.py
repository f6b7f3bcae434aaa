"""The run's own logs, written while it runs: engine_log.csv (every controlled vehicle's
command and spacing error, every step) and platoons.csv (the formation events)."""

from __future__ import annotations

import contextlib
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from sumo_platoon.sumo.csv_log import CsvLog

if TYPE_CHECKING:
    from sumo_platoon.core.fleet import Fleet

LOG_CHUNK_VALUES = 500_000  # per buffer: 4 MB, whatever the number of vehicles


class EngineLog:
    """engine_log.csv (time, vehicle, command, spacing error of every controlled vehicle),
    written in chunks so memory does not grow with the run.

    pyarrow's CSV writer formats the floats in C++ (shortest round-trip repr); pandas'
    ``to_csv`` spent more time on it than SUMO on the run.
    """

    def __init__(self, path: Path, enabled: bool):
        self.enabled = enabled
        self.path = path
        self._parts: list[tuple] = []  # (time, Arrow ids, commands, errors) per step
        self._ids_of: list[str] | None = None
        self._ids_arrow = None
        self._values = 0
        self._writer = None
        self.error: OSError | None = None
        if enabled:
            import pyarrow as pa
            import pyarrow.csv as pacsv

            self._pa = pa
            self._schema = pa.schema([("time_s", pa.float64()), ("vehicle", pa.string()),
                                      ("command_mps2", pa.float64()),
                                      ("spacing_error_m", pa.float64())])
            self._fh = open(path, "wb")  # noqa: SIM115 - closed in close()
            self._fh.write(b"time_s,vehicle,command_mps2,spacing_error_m\n")
            options = pacsv.WriteOptions(include_header=False, quoting_style="none")
            self._writer = pacsv.CSVWriter(self._fh, self._schema, write_options=options)

    def add(self, time_s: float, vehicles: list[str], command: np.ndarray,
            spacing_error: np.ndarray) -> None:
        """One step; ``vehicles`` is the engine's list of controlled ids, a new list object
        whenever that set changes, so its Arrow copy is made once per change, not per step."""
        if not self.enabled:
            return
        if vehicles is not self._ids_of:
            self._ids_of, self._ids_arrow = vehicles, self._pa.array(vehicles, self._pa.string())
        self._parts.append((time_s, self._ids_arrow, command.copy(), spacing_error.copy()))
        self._values += command.size
        if self._values >= LOG_CHUNK_VALUES:
            self.flush()

    def flush(self) -> None:
        if self._writer is None or not self._parts:
            return
        try:
            self._write_parts()
        except OSError as exc:  # a full disk or the file-size limit: stop logging, keep
            self.error, self._writer = exc, None  # running; outputs/verify.py reports it
            self.enabled, self._parts, self._values = False, [], 0
            with contextlib.suppress(OSError):  # its buffer cannot be written either
                self._fh.close()

    def _write_parts(self) -> None:
        pa = self._pa
        times = np.concatenate([np.full(len(p[1]), p[0]) for p in self._parts])
        vehicles = pa.concat_arrays([p[1] for p in self._parts])
        table = pa.Table.from_arrays(
            [pa.array(times), vehicles,
             pa.array(np.concatenate([p[2] for p in self._parts])),
             pa.array(np.concatenate([p[3] for p in self._parts]))],
            schema=self._schema,
        )
        self._writer.write_table(table)
        self._parts, self._values = [], 0

    def close(self) -> None:
        if self._writer is not None:
            self.flush()
        if self._writer is not None:
            try:
                self._writer.close()
                self._fh.close()
            except OSError as exc:
                self.error = exc
                with contextlib.suppress(OSError):
                    self._fh.close()
            self._writer = None


class PlatoonEventLog(CsvLog):
    """platoons.csv: one row per formation event (docs/engine.md lists the events)."""

    COLUMNS = ("time_s", "vehicle", "platoon", "role", "member", "event", "detail")

    def __init__(self, path: Path):
        super().__init__(path, self.COLUMNS)
        self.counts: dict[str, int] = {}

    def add(self, time_s: float, fleet: Fleet, events, names: dict | None = None,
            details: dict | None = None) -> None:
        """``names``/``details``: slot -> vehicle id / detail, for slots already freed."""
        for e in events:
            vid = fleet.ids[e.slot] if 0 <= e.slot < len(fleet.ids) else None
            if names and e.slot in names:
                vid = names[e.slot]
            detail = getattr(e, "detail", "") or (details or {}).get(e.slot, "")
            self._row((f"{time_s:.6g}", vid or "", e.platoon, e.role, e.member, e.event,
                       detail))
            self.counts[e.event] = self.counts.get(e.event, 0) + 1

    def add_check(self, time_s: float, vehicle: str, platoon: int, size: int, finding) -> None:
        self._row((f"{time_s:.6g}", vehicle, platoon, "leader", size, "unstable", finding))
        self.counts["unstable"] = self.counts.get("unstable", 0) + 1
