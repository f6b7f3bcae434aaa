"""SUMO's FCD read in chunks of whole time steps, only the columns asked for.

``read_fcd`` builds one frame of the whole file: for a one-hour corridor run (6 M rows)
that frame, and the dense (time x vehicle) arrays the measures built from it, cost GBs.
The measures only ever need a few steps at a time (a difference to the step before, the
vehicle ahead at the same time), so post-processing walks the file in chunks of about
``ROWS_PER_CHUNK`` rows: Parquet row batches (``ParquetFile.iter_batches``), XML time steps
(``iter_groups``). A time step is never split between two chunks (the rows of the last
time of a batch wait for the next one), so anything taken per time step sees all of it.

Each chunk is a DataFrame with the tidy names of ``outputs.fcd`` (``time_s``,
``vehicle`` as a categorical, then the columns asked for that the file has, as float64;
``lane`` and other text as categoricals), rows in file order, rows without a vehicle
(SUMO's empty time steps in Parquet) dropped, as ``read_fcd`` drops them. The vType clone
suffix is not stripped (no measure reads ``type``).
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence

import numpy as np
import pandas as pd
import pyarrow as pa
import pyarrow.parquet as pq

from sumo_platoon.errors import OutputReadError
from sumo_platoon.outputs.fcd import _TEXT_COLUMNS, FCD_COLUMNS, _tidy
from sumo_platoon.outputs.xmlstream import PathLike, check_file, iter_groups

ROWS_PER_CHUNK = 1 << 18  # ~260 k rows: a few tens of MB per chunk whatever the run's length
_TIDY_TO_PARQUET = {"time_s": "timestep_time", **{v: f"vehicle_{k}" for k, v in FCD_COLUMNS.items()}}


def is_parquet(path: PathLike) -> bool:
    p = check_file(path)
    with open(p, "rb") as fh:
        magic = fh.read(4)
    return magic == b"PAR1" or p.suffix == ".parquet"


def fcd_columns(path: PathLike) -> set[str] | None:
    """The tidy column names a Parquet FCD has (None for XML: known only by reading it)."""
    if not is_parquet(path):
        return None
    try:
        names = pq.read_schema(check_file(path)).names
    except Exception as exc:  # pyarrow raises several types for a cut-off file
        raise OutputReadError(f"{path}: unreadable Parquet (truncated or not Parquet): {exc}") from exc
    inverse = {v: k for k, v in _TIDY_TO_PARQUET.items()}
    return {inverse.get(n, n) for n in names}


def file_columns(path: PathLike) -> set[str]:
    """Every tidy column the FCD has: the Parquet schema, or every attribute of an XML
    file's vehicles (one streamed pass)."""
    columns = fcd_columns(path)
    if columns is not None:
        return columns
    seen: set[str] = set()
    for _step, vehicles in iter_groups(path, "timestep", "vehicle", expect_root=("fcd-export",)):
        for v in vehicles:
            seen.update(v)
    return {"time_s", *(FCD_COLUMNS.get(k, k) for k in seen)}


def iter_fcd_chunks(path: PathLike, columns: Sequence[str],
                    rows_per_chunk: int = ROWS_PER_CHUNK) -> Iterator[pd.DataFrame]:
    """Chunks of whole time steps (see the module docstring) with ``time_s``, ``vehicle``
    and those of ``columns`` the file has."""
    wanted = ["time_s", "vehicle", *[c for c in columns if c not in ("time_s", "vehicle")]]
    parts = _parquet_parts(path, wanted, rows_per_chunk) if is_parquet(path) else \
        _xml_parts(path, wanted, rows_per_chunk)
    held: pd.DataFrame | None = None
    for part in parts:
        if held is not None and len(held):
            part = pd.concat([held, part], ignore_index=True) if len(part) else held
        if part.empty:
            held = None
            continue
        t = part["time_s"].to_numpy()
        last = t[-1]
        tail = (t == last) if not np.isnan(last) else np.isnan(t)
        # the last time's rows may go on in the next part (a row batch ends anywhere)
        cut = int(np.flatnonzero(~tail)[-1]) + 1 if (~tail).any() else 0
        held = part.iloc[cut:].reset_index(drop=True)
        if cut:
            yield _categorised(part.iloc[:cut].reset_index(drop=True))
    if held is not None and len(held):
        yield _categorised(held)


def _categorised(frame: pd.DataFrame) -> pd.DataFrame:
    for col in frame.columns:
        if col in _TEXT_COLUMNS and not isinstance(frame[col].dtype, pd.CategoricalDtype):
            frame[col] = frame[col].astype("category")
    return frame


def _parquet_parts(path: PathLike, wanted: list[str], rows: int) -> Iterator[pd.DataFrame]:
    p = check_file(path)

    def unreadable(exc: Exception) -> OutputReadError:
        return OutputReadError(f"{p}: unreadable Parquet (truncated or not Parquet): {exc}")

    try:
        schema = pq.read_schema(p)
        names = [_TIDY_TO_PARQUET.get(c, c) for c in wanted if _TIDY_TO_PARQUET.get(c, c) in schema.names]
        text = [n for n in names if n.startswith("vehicle_")
                and FCD_COLUMNS.get(n[len("vehicle_"):], "") in _TEXT_COLUMNS]
        source = pq.ParquetFile(p, read_dictionary=text)
    except Exception as exc:
        raise unreadable(exc) from exc
    if "timestep_time" not in schema.names or "vehicle_id" not in schema.names:
        raise OutputReadError(f"{p}: not an FCD Parquet file (no timestep_time / vehicle_id "
                              f"columns; found {', '.join(map(str, schema.names))})")
    inverse = {v: k for k, v in _TIDY_TO_PARQUET.items()}
    batches = source.iter_batches(batch_size=rows, columns=names)
    while True:
        try:
            batch = next(batches)
        except StopIteration:
            return
        except Exception as exc:  # a corrupt column chunk
            raise unreadable(exc) from exc
        out: dict[str, object] = {}
        present = batch.column(names.index("vehicle_id")).is_valid()
        keep = np.asarray(present.to_numpy(zero_copy_only=False), dtype=bool)
        for name, data in zip(names, batch.columns, strict=True):
            tidy = inverse.get(name, name)
            if pa.types.is_dictionary(data.type) or name in text:
                values = data.to_pandas()  # a categorical, its dictionary as written
                out[tidy] = values[keep].reset_index(drop=True)
            elif pa.types.is_floating(data.type) or pa.types.is_integer(data.type):
                out[tidy] = data.to_numpy(zero_copy_only=False).astype(np.float64, copy=False)[keep]
            else:  # as read_fcd would have it
                series = pd.Series(data.to_numpy(zero_copy_only=False)[keep])
                converted = pd.to_numeric(series, errors="coerce")
                out[tidy] = (converted.astype(np.float64)
                             if converted.notna().any() or series.isna().all() else series)
        yield pd.DataFrame(out)


def _xml_parts(path: PathLike, wanted: list[str], rows_per_part: int) -> Iterator[pd.DataFrame]:
    times: list[str] = []
    rows: list[dict[str, str]] = []

    def part() -> pd.DataFrame:
        frame = pd.DataFrame(rows)
        frame = frame.rename(columns={k: v for k, v in FCD_COLUMNS.items() if k in frame.columns})
        frame.insert(0, "time_s", times)
        frame = _tidy(frame[[c for c in wanted if c in frame.columns]])
        for col in ("vehicle",):  # read_fcd's categories: a string per row would cost more
            frame[col] = frame[col].astype(str).astype("category")
        return frame

    for step, vehicles in iter_groups(path, "timestep", "vehicle", expect_root=("fcd-export",)):
        if "time" not in step:
            raise OutputReadError(f"{path}: <timestep> without a time")
        times.extend([step["time"]] * len(vehicles))
        rows.extend(vehicles)
        if len(rows) >= rows_per_part:
            yield part()
            times, rows = [], []
    if rows:
        yield part()
