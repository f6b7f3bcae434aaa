"""SUMO's floating car data (``--fcd-output``) as a pandas DataFrame.

Three encodings: XML, gzipped XML and Parquet (SUMO writes Parquet when the file name ends
in ``.parquet``; its columns are ``timestep_time``, ``vehicle_id``, ``vehicle_x``, ... as
SUMO 1.28 writes them, with speeds and accelerations as float32). Whatever the encoding,
the frame has the same columns, with units in their names:

``time_s, vehicle, x_m, y_m, angle_deg, type, speed_mps, pos_m (position on the lane,
front bumper), lane, slope_deg`` and, when SUMO wrote them, ``accel_mps2``
(``--fcd-output.acceleration``), ``kilometrage_m`` (``--fcd-output.distance``: SUMO's
linear-referencing position, the lane position on edges without a distance attribute, not
the distance driven), ``edge``,
``z_m``, ``odometer_m`` (the distance driven since insertion; ``FCD_ATTRIBUTES``). SUMO's
Parquet writer stores pos, speed, acceleration, distance and odometer as float32 (x and y as
doubles): about 2.4e-4 m of rounding at 8 km; the XML at ``--precision 6`` keeps 1e-6 m.
Other attributes are kept under their SUMO names.

``type`` is the vType the user wrote: where SUMO cloned a vehicle's vType (a per-vehicle
setter such as the engine's ``setTau`` makes SUMO rename it ``<vType>@<vehicle>``, e.g.
``BUS@bus`` or ``car@car.0``; outputs/vtype_clones.py) the reader strips the clone suffix, so
filtering by the vType of the route file finds every vehicle of it, CAVs included. The
file itself keeps SUMO's names.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np
import pandas as pd
import pyarrow as pa
import pyarrow.parquet as pq

from sumo_platoon.errors import OutputReadError
from sumo_platoon.outputs.vtype_clones import original_vtype
from sumo_platoon.outputs.xmlstream import PathLike, check_file, iter_groups

# SUMO attribute -> column name; the Parquet columns are "vehicle_" + attribute.
FCD_COLUMNS: dict[str, str] = {
    "id": "vehicle",
    "x": "x_m",
    "y": "y_m",
    "z": "z_m",
    "angle": "angle_deg",
    "type": "type",
    "speed": "speed_mps",
    "pos": "pos_m",
    "lane": "lane",
    "edge": "edge",
    "slope": "slope_deg",
    "acceleration": "accel_mps2",
    "distance": "kilometrage_m",  # linear referencing, NOT an odometer
    "odometer": "odometer_m",  # distance driven since insertion
}
# What the engine asks SUMO for (--fcd-output.attributes): SUMO's defaults plus the
# acceleration, the kilometrage and the odometer, from which measures and plots take the
# position along each vehicle's route (measures/route_position.py).
FCD_ATTRIBUTES: tuple[str, ...] = ("x", "y", "angle", "type", "speed", "pos", "lane", "slope",
                                   "acceleration", "distance", "odometer")
_TEXT_COLUMNS = {"vehicle", "type", "lane", "edge"}
EMPTY_FCD_COLUMNS = ["time_s", "vehicle", "x_m", "y_m", "speed_mps", "pos_m", "lane"]


def _tidy(frame: pd.DataFrame) -> pd.DataFrame:
    for col in frame.columns:
        if col in _TEXT_COLUMNS:
            frame[col] = frame[col].astype(str).astype("category")  # categories sorted
        else:
            converted = pd.to_numeric(frame[col], errors="coerce")
            if converted.notna().any() or frame[col].isna().all():
                frame[col] = converted.astype(np.float64)
    return frame.sort_values(["time_s", "vehicle"], kind="stable").reset_index(drop=True)


def _original_types(frame: pd.DataFrame) -> pd.DataFrame:
    """``type`` with SUMO's vType clones (``<vType>@<vehicle>``) named by their vType.
    Works on the categories: each (clone, vehicle) pair is resolved once, not per row."""
    if "type" not in frame.columns or not isinstance(frame["type"].dtype, pd.CategoricalDtype):
        return frame
    types = frame["type"].cat
    names = np.asarray(types.categories, dtype=object)
    clones = np.flatnonzero(np.char.find(names.astype(str), "@") >= 0)
    if clones.size == 0:
        return frame
    type_codes = types.codes.to_numpy().astype(np.int64)
    vehicles = frame["vehicle"].astype("category").cat
    vehicle_codes = vehicles.codes.to_numpy().astype(np.int64) + 1  # 0: no vehicle id
    vehicle_names = ["", *map(str, vehicles.categories)]
    rows = np.flatnonzero(np.isin(type_codes, clones))
    if rows.size == 0:
        return frame
    width = len(vehicle_names)
    pairs, inverse = np.unique(type_codes[rows] * width + vehicle_codes[rows], return_inverse=True)
    resolved = [original_vtype(str(names[k // width]), vehicle_names[k % width])
                for k in pairs.tolist()]
    kept = np.setdiff1d(np.arange(names.size), clones)
    categories = sorted({*map(str, names[kept]), *resolved})
    rank = {name: k for k, name in enumerate(categories)}
    remap = np.full(names.size + 1, -1, dtype=np.int64)  # remap[-1]: a missing type stays -1
    remap[kept] = [rank[str(n)] for n in names[kept]]
    codes = remap[type_codes]
    codes[rows] = np.array([rank[n] for n in resolved], dtype=np.int64)[inverse.ravel()]
    frame["type"] = pd.Categorical.from_codes(codes, categories=categories)  # sorted, as _tidy
    return frame


def read_fcd_xml(path: PathLike) -> pd.DataFrame:
    """FCD from XML or gzipped XML, streamed."""
    times: list[str] = []
    rows: list[dict[str, str]] = []
    for step, vehicles in iter_groups(path, "timestep", "vehicle", expect_root=("fcd-export",)):
        if "time" not in step:
            raise OutputReadError(f"{path}: <timestep> without a time")
        times.extend([step["time"]] * len(vehicles))
        rows.extend(vehicles)
    if not rows:
        return pd.DataFrame({c: pd.Series(dtype=object if c in _TEXT_COLUMNS else float)
                             for c in EMPTY_FCD_COLUMNS})
    frame = pd.DataFrame(rows)  # attributes missing from some rows become NaN
    frame = frame.rename(columns={k: v for k, v in FCD_COLUMNS.items() if k in frame.columns})
    frame.insert(0, "time_s", times)
    return _original_types(_tidy(frame))


def _dictionary(column: pa.ChunkedArray) -> tuple[np.ndarray, list[str]]:
    """(codes, -1 for null; categories sorted) of a dictionary-encoded string column."""
    column = column.unify_dictionaries() if column.num_chunks > 1 else column
    whole = column.combine_chunks() if column.num_chunks != 1 else column.chunk(0)
    if not pa.types.is_dictionary(whole.type):  # an all-null column, or written plain
        whole = whole.cast(pa.string()).dictionary_encode()
    codes = whole.indices.fill_null(-1).to_numpy(zero_copy_only=False).astype(np.int64)
    names = np.asarray(whole.dictionary.to_pylist(), dtype=object)
    used = np.flatnonzero(np.bincount(codes[codes >= 0], minlength=names.size))
    order = used[np.argsort(names[used].astype(str), kind="stable")]
    rank = np.full(names.size + 1, -1, dtype=np.int64)  # rank[-1]: null stays -1
    rank[order] = np.arange(order.size)
    return rank[codes], [str(x) for x in names[order]]


def _sort_order(time_s: np.ndarray, vehicle_rank: np.ndarray) -> np.ndarray | None:
    """Row order by (time, vehicle), stable; None when the rows already are in it."""
    t = time_s
    if t.size == 0:
        return None
    if not np.isnan(t).any() and bool(np.all(t[1:] >= t[:-1])):  # SUMO writes time in order
        new = np.empty(t.size, dtype=bool)
        new[0] = True
        np.not_equal(t[1:], t[:-1], out=new[1:])
        key = (np.cumsum(new) - 1) * (int(vehicle_rank.max(initial=0)) + 1) + vehicle_rank
        if bool(np.all(key[1:] >= key[:-1])):
            return None
        return np.argsort(key, kind="stable")
    return np.lexsort((vehicle_rank, t))


def read_fcd_parquet(path: PathLike, columns: Sequence[str] | None = None) -> pd.DataFrame:
    """FCD from SUMO's Parquet output; ``columns`` (tidy names) reads only those besides
    ``time_s`` and ``vehicle``, which are always there.

    The text columns are read straight into dictionaries (Parquet stores them so) and
    become pandas categoricals: a corridor run repeats a thousand vehicle ids over 6 M rows,
    and strings per row cost more memory than the rest of the frame. Columns are read one
    at a time, so the Arrow copy never holds more than one column beside the frame."""
    p = check_file(path)

    def unreadable(exc: Exception) -> OutputReadError:
        return OutputReadError(f"{p}: unreadable Parquet (truncated or not Parquet): {exc}")

    try:
        pq.read_table(p, columns=[])  # opens it as pandas.read_parquet did: the same errors
        schema = pq.read_schema(p)
        text = [n for n in schema.names if n.startswith("vehicle_")
                and FCD_COLUMNS.get(n[len("vehicle_"):], n[len("vehicle_"):]) in _TEXT_COLUMNS
                and (pa.types.is_string(schema.field(n).type) or pa.types.is_large_string(schema.field(n).type))]
        source = pq.ParquetFile(p, read_dictionary=text)
    except Exception as exc:  # pyarrow raises several types for a cut-off file
        raise unreadable(exc) from exc
    if "timestep_time" not in schema.names or "vehicle_id" not in schema.names:
        raise OutputReadError(
            f"{p}: not an FCD Parquet file (no timestep_time / vehicle_id columns; "
            f"found {', '.join(map(str, schema.names))})"
        )

    def column(col: str) -> pa.ChunkedArray:
        try:
            return source.read(columns=[col]).column(0)
        except Exception as exc:  # a corrupt column chunk
            raise unreadable(exc) from exc

    vehicle_rank, vehicle_names = _dictionary(column("vehicle_id"))
    rows = np.flatnonzero(vehicle_rank >= 0)  # rows of empty time steps have no vehicle
    if rows.size == vehicle_rank.size:
        rows = None
    time_s = column("timestep_time").to_numpy().astype(np.float64)
    order = _sort_order(time_s if rows is None else time_s[rows],
                        vehicle_rank if rows is None else vehicle_rank[rows])
    take = rows if order is None else (order if rows is None else rows[order])
    del time_s

    def rows_of(values: np.ndarray) -> np.ndarray:
        return values if take is None else values[take]

    wanted = None if columns is None else {"time_s", "vehicle", *columns}
    if wanted is not None:
        tidy = {"time_s", *(FCD_COLUMNS.get(n[len("vehicle_"):], n[len("vehicle_"):])
                            if n.startswith("vehicle_") else n for n in schema.names)}
        unknown = sorted(wanted - tidy)
        if unknown:
            raise OutputReadError(f"{p}: no FCD column {', '.join(unknown)} (it has "
                                  f"{', '.join(sorted(tidy))})")
    out: dict[str, object] = {}
    for col in schema.names:
        key = col[len("vehicle_"):] if col.startswith("vehicle_") else None
        name = "time_s" if col == "timestep_time" else (FCD_COLUMNS.get(key, key) if key else col)
        if wanted is not None and name not in wanted:
            continue
        if col == "vehicle_id":
            out[name] = pd.Categorical.from_codes(rows_of(vehicle_rank), categories=vehicle_names)
            continue
        data = column(col)
        if col in text:
            codes, cats = _dictionary(data)
            out[name] = pd.Categorical.from_codes(rows_of(codes), categories=cats)
        elif pa.types.is_floating(data.type) or pa.types.is_integer(data.type):
            out[name] = rows_of(data.to_numpy().astype(np.float64, copy=False))
        else:  # anything else as the XML reader would have it
            series = pd.Series(rows_of(data.to_numpy(zero_copy_only=False)))
            converted = pd.to_numeric(series, errors="coerce")
            out[name] = (converted.astype(np.float64)
                             if converted.notna().any() or series.isna().all() else series)
        del data
    return _original_types(pd.DataFrame(out, copy=False))  # no second copy of the floats


def read_fcd(path: PathLike, columns: Sequence[str] | None = None) -> pd.DataFrame:
    """FCD from any of the three encodings, chosen by content (Parquet magic) or name;
    ``columns`` as in ``read_fcd_parquet`` (XML is parsed whole, then cut)."""
    p = check_file(path)
    with open(p, "rb") as fh:
        magic = fh.read(4)
    if magic == b"PAR1" or p.suffix == ".parquet":
        return read_fcd_parquet(p, columns)
    frame = read_fcd_xml(p)
    if columns is None:
        return frame
    keep = ["time_s", "vehicle", *[c for c in columns if c not in ("time_s", "vehicle")]]
    unknown = [c for c in keep if c not in frame.columns]
    if unknown:
        raise OutputReadError(f"{p}: no FCD column {', '.join(unknown)} (it has "
                              f"{', '.join(map(str, frame.columns))})")
    return frame[keep]


def find_fcd(run_dir: PathLike) -> Path:
    """The FCD file of a run folder: fcd.parquet, else fcd.xml, else fcd.xml.gz."""
    d = Path(run_dir)
    for name in ("fcd.parquet", "fcd.xml", "fcd.xml.gz"):
        if (d / name).exists():
            return d / name
    raise OutputReadError(f"{d}: no FCD output (fcd.parquet, fcd.xml or fcd.xml.gz)")
