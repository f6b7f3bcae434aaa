"""A run folder's outputs as pandas DataFrames, for a notebook.

``RunFrames`` is the mixin ``sumo.engine.RunResult`` inherits: anything with a ``run_dir``
gets ``fcd()``, ``engine_log()``, ``moe()``, ``detectors()`` and ``platoons()``. Each reads
the file when called (nothing is cached: a run folder is the truth, and a DataFrame of a
long corridor run is large), and a missing or unreadable file is an ``OutputReadError``
naming it and saying what writes it.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

import pandas as pd

from sumo_platoon.errors import OutputReadError
from sumo_platoon.rundir import MOE_CSV

ENGINE_LOG_CSV = "engine_log.csv"
PLATOONS_CSV = "platoons.csv"
# platoons.csv (dynamic platoon formation): one row per membership event of a vehicle
PLATOON_COLUMNS = ("time_s", "vehicle", "platoon", "role", "member", "event")
# files of a run folder that are SUMO inputs or logs, not detector outputs
_NOT_DETECTORS = {"detectors.add.xml", "routes.rou.xml", "fcd.xml", "ssm.xml"}


def read_engine_log(run_dir: str | Path) -> pd.DataFrame:
    """``engine_log.csv``: time_s, vehicle, command_mps2 (the control law's acceleration
    command), spacing_error_m (the engine's own, against its policy's desired gap)."""
    path = Path(run_dir) / ENGINE_LOG_CSV
    if not path.is_file():
        raise OutputReadError(f"{path}: no engine log in this run folder (it is written when "
                              "the scenario has outputs.engine_log = true, the default)")
    try:
        # ids are text: a category dtype alone lets pyarrow read "0.10" and "0.1" as 0.1
        frame = pd.read_csv(path, dtype={"vehicle": str}, engine="pyarrow")
        frame["vehicle"] = frame["vehicle"].astype("category")
    except Exception as exc:  # pyarrow and pandas raise several types for a bad CSV
        raise OutputReadError(f"{path}: unreadable CSV ({exc})") from exc
    return frame


def read_platoons(run_dir: str | Path) -> pd.DataFrame:
    """``platoons.csv`` (membership events of dynamic platoon formation) if the run has
    one; otherwise an empty frame with its columns (a run whose platoons never changed)."""
    path = Path(run_dir) / PLATOONS_CSV
    if not path.is_file():
        return pd.DataFrame({c: pd.Series(dtype="float64" if c == "time_s" else "object")
                             for c in PLATOON_COLUMNS})
    try:
        frame = pd.read_csv(path, dtype={"vehicle": str})
    except (pd.errors.ParserError, pd.errors.EmptyDataError, UnicodeDecodeError) as exc:
        raise OutputReadError(f"{path}: unreadable CSV ({exc})") from exc
    missing = [c for c in PLATOON_COLUMNS if c not in frame.columns]
    if missing:
        raise OutputReadError(f"{path}: lacks the column(s) {', '.join(missing)} (expected "
                              f"{', '.join(PLATOON_COLUMNS)})")
    return frame


def read_detectors(run_dir: str | Path, kind: str | None = None) -> pd.DataFrame:
    """Every detector output of the run folder in one frame, with columns ``kind`` (e1,
    instant, e2, e3) and ``file``; ``kind`` keeps one kind. Empty when there is none."""
    from sumo_platoon.outputs.detectors import detector_kind, read_detector

    d = Path(run_dir)
    if not d.is_dir():
        raise OutputReadError(f"{d}: not a folder")
    frames = []
    for path in sorted(d.glob("*.xml")):
        if path.name in _NOT_DETECTORS or detector_kind(path) is None:
            continue
        found, frame = read_detector(path)
        if kind is None or found == kind:
            frames.append(frame.assign(kind=found, file=path.name))
    if not frames:
        return pd.DataFrame({"kind": pd.Series(dtype="object"), "file": pd.Series(dtype="object")})
    return pd.concat(frames, ignore_index=True)


def read_moe(run_dir: str | Path, measurement_position_m: float | None = None,
             **conventions: Any) -> pd.DataFrame:
    """The MOE table: ``moe.csv`` as the run wrote it, or computed anew from the run's
    outputs when a measurement position or a convention (``measures.MoeConventions``
    fields) is given."""
    d = Path(run_dir)
    if measurement_position_m is None and not conventions and (d / MOE_CSV).is_file():
        try:
            return pd.read_csv(d / MOE_CSV)
        except (pd.errors.ParserError, pd.errors.EmptyDataError) as exc:
            raise OutputReadError(f"{d / MOE_CSV}: unreadable CSV ({exc})") from exc
    from sumo_platoon.measures.run import moe_table_for_run

    return moe_table_for_run(d, measurement_position_m, **conventions)


class RunFrames:
    """DataFrame accessors of a run folder (the object needs a ``run_dir``)."""

    run_dir: Path

    def fcd(self, columns: Sequence[str] | None = None) -> pd.DataFrame:
        """SUMO's floating car data (``outputs.fcd``), one row per vehicle and step, with
        units in the column names (``outputs.fcd``). ``columns``: only these besides
        ``time_s`` and ``vehicle`` (a Parquet FCD then reads only those columns)."""
        from sumo_platoon.outputs.fcd import find_fcd, read_fcd

        return read_fcd(find_fcd(self.run_dir), columns)

    def engine_log(self) -> pd.DataFrame:
        """The engine's commands and spacing errors per vehicle and step."""
        return read_engine_log(self.run_dir)

    def moe(self, measurement_position_m: float | None = None, **conventions: Any) -> pd.DataFrame:
        """The measures of effectiveness, one row per platoon and one for the system."""
        return read_moe(self.run_dir, measurement_position_m, **conventions)

    def detectors(self, kind: str | None = None) -> pd.DataFrame:
        """The run's detector outputs (e1 intervals, instant passings, ...)."""
        return read_detectors(self.run_dir, kind)

    def platoons(self) -> pd.DataFrame:
        """Platoon membership events (``platoons.csv``); empty with its columns if none."""
        return read_platoons(self.run_dir)
