"""``compute_moe`` over an FCD read in chunks: the same table, memory bounded by the chunk.

``compute_moe`` puts the whole FCD into dense (time x vehicle) arrays: in a flow corridor
both the steps and the vehicles grow with the run, so those arrays grow with its square
(36,000 steps x 1,300 vehicles x 8 bytes = 370 MB each for one hour at 0.1 s). Every
measure is a sum, a max or a min over time of something that needs at most the step
before (a jerk, an acceleration from speeds, a crossing between two samples) or the
vehicle ahead at the same time (TTC), so the FCD is walked in chunks of whole time steps
(``outputs/fcd_chunks.py``), each chunk made dense over its own steps and the vehicles
present in it (and the one ahead of each), with the last sample of each vehicle carried
to the next chunk.

Two passes: the first reads times, vehicles and the position columns (the time grid and
step, which position is "along the road", each vehicle's start of route position, which
needs the first time it shares a lane with the vehicle ahead); the second everything else.
A file whose times go back (not SUMO's) is not streamed: ``None`` tells the caller to use
the whole-frame ``compute_moe``, which sorts it.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator, Mapping, Sequence
from typing import Any

import numpy as np
import pandas as pd

from sumo_platoon.errors import OutputReadError, ParameterError
from sumo_platoon.measures import jerk, moe, outflow, ttc, vtmicro
from sumo_platoon.measures.dampening import NO_DISTURBANCE_MPS2
from sumo_platoon.measures.route_position import start_positions_from_manifest

Chunks = Callable[[Sequence[str]], Iterator[pd.DataFrame]]
CELL_BUDGET = 1 << 20  # cells of one dense chunk array (8 MB); a wider chunk is cut by time


class _NotStreamable(Exception):
    """The FCD's times are not in order (or not numbers): use the whole-frame path."""


def _sub_chunks(chunk: pd.DataFrame, cols: np.ndarray) -> Iterator[tuple[pd.DataFrame, np.ndarray]]:
    """The chunk's rows of run vehicles, cut by time so that no dense array exceeds
    ``CELL_BUDGET`` cells (times x vehicles present and the ones ahead)."""
    keep = cols >= 0
    part = chunk[keep] if not keep.all() else chunk
    cols = cols[keep]
    if part.empty:
        return
    t = part["time_s"].to_numpy(dtype=float)
    n_times = 1 + int(np.count_nonzero(t[1:] != t[:-1]))
    width = 2 * np.unique(cols).size
    if n_times * width <= CELL_BUDGET or n_times == 1:
        yield part, cols
        return
    new = np.r_[True, t[1:] != t[:-1]]
    step_of = np.cumsum(new) - 1
    per = max(1, CELL_BUDGET // width)
    for start in range(0, n_times, per):
        rows = (step_of >= start) & (step_of < start + per)
        yield part[rows], cols[rows]


class _Dense:
    """One chunk made dense: rows its distinct times, columns ``u`` (road-order indices of
    the vehicles present and of the vehicle ahead of each)."""

    def __init__(self, part: pd.DataFrame, cols: np.ndarray) -> None:
        t = part["time_s"].to_numpy(dtype=float)
        new = np.r_[True, t[1:] != t[:-1]]
        self.times = t[new]
        rows = np.cumsum(new) - 1
        present = np.unique(cols)
        self.u = np.union1d(present, present[present >= 1] - 1)
        self.scatter = moe._Scatter(rows, np.searchsorted(self.u, cols), (self.times.size, self.u.size))
        self.part = part
        # column j's vehicle ahead is column j - 1 when that is road-order index u[j] - 1
        self.has_ahead = np.r_[False, self.u[1:] == self.u[:-1] + 1]

    def wide(self, values: np.ndarray) -> np.ndarray:
        return self.scatter.dense(values)

    def column(self, name: str) -> np.ndarray:
        if name not in self.part.columns:
            return self.wide(np.full(len(self.part), np.nan))
        return self.wide(self.part[name].to_numpy(dtype=float))

    def ahead(self, values: np.ndarray) -> np.ndarray:
        out = np.full_like(values, np.nan)
        out[:, 1:] = values[:, :-1]
        out[:, ~self.has_ahead] = np.nan
        return out


def _last_finite(values: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Per column: (has a finite sample, the last one)."""
    ok = ~np.isnan(values)
    last_row = values.shape[0] - 1 - np.argmax(ok[::-1], axis=0)
    return ok.any(axis=0), values[last_row, np.arange(values.shape[1])]


def _check_order(t: np.ndarray, previous: float) -> float:
    if t.size == 0:
        return previous
    if np.isnan(t).any() or (t.size > 1 and bool(np.any(t[1:] < t[:-1]))) or t[0] < previous:
        raise _NotStreamable
    return float(t[-1])


def compute_moe_chunked(chunks: Chunks, columns: set[str], vehicles: Sequence[Mapping[str, Any]],
                        *, passing_times_s: Mapping[str, float] | None = None,
                        detector_position_m: float | None = None, step_s: float | None = None,
                        vehicle_length_m: float | Mapping[str, float] = 5.0,
                        conventions: moe.MoeConventions | None = None,
                        actuation_lag_s: Mapping[str, float] | None = None,
                        lag_method: str | None = None) -> pd.DataFrame | None:
    """``compute_moe`` of the FCD ``chunks(columns)`` yields (``fcd_chunks.iter_fcd_chunks``
    on a file), whose columns are ``columns``; None when its times are not in order."""
    tables = compute_moe_chunked_for(
        chunks, columns, vehicles, [conventions or moe.MoeConventions()],
        passing_times_s=passing_times_s, detector_position_m=detector_position_m,
        step_s=step_s, vehicle_length_m=vehicle_length_m, actuation_lag_s=actuation_lag_s,
        lag_method=lag_method)
    return None if tables is None else tables[0]


def compute_moe_chunked_for(chunks: Chunks, columns: set[str],
                            vehicles: Sequence[Mapping[str, Any]],
                            conventions: Sequence[moe.MoeConventions], *,
                            passing_times_s: Mapping[str, float] | None = None,
                            detector_position_m: float | None = None,
                            step_s: float | None = None,
                            vehicle_length_m: float | Mapping[str, float] = 5.0,
                            actuation_lag_s: Mapping[str, float] | None = None,
                            lag_method: str | None = None) -> list[pd.DataFrame] | None:
    """``compute_moe_chunked`` under each of ``conventions``, one table each (in order); None
    when the FCD's times are not in order. Both passes over the FCD are made once for all:
    the first (the time grid and the start positions) depends on no convention, and the
    second computes what no convention changes (the dense arrays, gaps, TTC, jerk, DR)
    once and, for each distinct reading, only what it changes (VT-Micro's totals under its
    convention, TET and TIT under their TTC* and form, the stepped passings). Every
    accumulator sees the same operations in the same order as in a pass of its own, so each
    table is the one ``compute_moe_chunked`` gives under its convention, to the bit."""
    try:
        check = _check_vehicles(vehicles)
        first = _first_pass(chunks, columns, vehicles, check)
        return _compute(chunks, columns, vehicles, passing_times_s, detector_position_m,
                        step_s, vehicle_length_m, list(conventions), actuation_lag_s,
                        lag_method, first)
    except _NotStreamable:
        return None


def _check_vehicles(vehicles: Sequence[Mapping[str, Any]]) -> list[str]:
    """The vehicles' ids (a ParameterError for none, or one twice)."""
    if not vehicles:
        raise ParameterError("compute_moe: no vehicles given")
    ids = [str(v["id"]) for v in vehicles]
    if len(set(ids)) != len(ids):
        raise ParameterError("compute_moe: a vehicle id appears twice in the vehicle list")
    return ids


def _crossing(c: moe.MoeConventions, passing_times_s: Mapping[str, float] | None,
              detector_position_m: float | None) -> bool:
    """Whether ``c``'s Q takes its passings from the FCD (stepped, or no detector events)."""
    return ((passing_times_s is None or c.passing_times == "step")
            and detector_position_m is not None)


def _compute(chunks: Chunks, columns: set[str], vehicles: Sequence[Mapping[str, Any]],
             passing_times_s: Mapping[str, float] | None, detector_position_m: float | None,
             step_s: float | None, vehicle_length_m: float | Mapping[str, float],
             conventions: list[moe.MoeConventions], actuation_lag_s: Mapping[str, float] | None,
             lag_method: str | None, first: dict[str, Any]) -> list[pd.DataFrame]:
    ids = first["ids"]
    n = len(ids)
    times, pos_col, start = first["times"], first["pos_col"], first["start"]
    if step_s is None:
        if times.size < 2:
            moe.infer_step_s(times)  # raises: fewer than two time steps
        step_s = moe.infer_step_s(times)
    if not (np.isfinite(step_s) and step_s > 0):
        raise ParameterError(f"step_s = {step_s!r}: must be finite and > 0")
    length = np.array([float(vehicle_length_m[vid]) if isinstance(vehicle_length_m, Mapping)
                       else float(vehicle_length_m) for vid in ids])
    groups = moe._groups(vehicles)
    if not groups:
        raise ParameterError("compute_moe: no platoon member (member >= 1) among the vehicles")

    # what no convention changes, once; what one does, once per distinct reading
    shared = dict(speed_sum_mps=np.zeros(n), jmax=np.full(n, np.nan),
                  min_ttc=np.full(n, np.inf), ttc_finite=np.zeros(n, dtype=bool))
    energy = {c.vtmicro_convention: {**{s: np.zeros(n) for s in vtmicro.SPECIES},
                                     "clamped": np.zeros(n, dtype=np.int64),
                                     "finite": np.zeros(n, dtype=np.int64)}
              for c in conventions}
    safety = {(c.ttc_star_s, c.tit_form): {"exposed": np.zeros(n, dtype=np.int64),
                                           "tit": np.zeros(n)} for c in conventions}
    crossings = {c.passing_times: _Crossings(n, detector_position_m, c.passing_times)
                 for c in conventions if _crossing(c, passing_times_s, detector_position_m)}
    last_accel = np.full(n, np.nan)  # each vehicle's last finite acceleration (jerk)
    prev_speed = np.full(n, np.nan)  # the speeds of the step before (accel from speeds)
    has_accel = "accel_mps2" in columns
    pairs = sorted({(ids.index(g.last), ids.index(g.vehicle0)) for g in groups
                    if g.last is not None and g.vehicle0 is not None})
    dr = {p: _DrAccumulator() for p in pairs}
    pos_cols = ["odometer_m"] if pos_col == moe.ROUTE_POSITION else [pos_col]
    want = [*pos_cols, "speed_mps", *(["accel_mps2"] if has_accel else [])]
    for chunk in chunks(want):
        for part, cols in _sub_chunks(chunk, moe._vehicle_columns(chunk["vehicle"], ids)):
            d = _Dense(part, cols)
            u = d.u
            pos = d.column(pos_cols[0])
            if pos_col == moe.ROUTE_POSITION:
                pos = pos + start[u][np.newaxis, :]
            speed = d.column("speed_mps")
            if has_accel:
                accel = d.column("accel_mps2")
            else:  # backward difference of the speeds on the run's time grid (the chunks
                # follow each other on it: the step before a chunk is the last of the one before)
                accel = np.diff(np.vstack([prev_speed[u][np.newaxis, :], speed]), axis=0) / step_s
                prev_speed[:] = np.nan
                prev_speed[u] = speed[-1]
            gap = d.ahead(pos) - d.ahead(np.broadcast_to(length[u], pos.shape)) - pos
            closing = ttc.ttc_s(gap, speed, d.ahead(speed))
            del gap
            for convention, acc in energy.items():
                pieces = vtmicro.totals_by_column(speed, accel, step_s, convention)
                for s in vtmicro.SPECIES:
                    acc[s][u] += pieces[s]
                clamped, finite = vtmicro.clamped_counts_by_column(speed, accel, convention)
                acc["clamped"][u] += clamped
                acc["finite"][u] += finite
            shared["speed_sum_mps"][u] += np.nansum(speed, axis=0)
            for (ttc_star_s, tit_form), acc in safety.items():
                acc["exposed"][u] += ttc.exposed_counts_by_column(closing, ttc_star_s)
                acc["tit"][u] += ttc.tit_sums_by_column(closing, ttc_star_s, tit_form)
            # the last finite acceleration before the chunk continues each vehicle's series
            j = jerk.max_jerk_by_column_mps3(np.vstack([last_accel[u][np.newaxis, :], accel]), step_s)
            shared["jmax"][u] = np.fmax(shared["jmax"][u], j)
            seen, last = _last_finite(accel)
            last_accel[u[seen]] = last[seen]
            with np.errstate(invalid="ignore"):
                low = np.where(np.isnan(closing), np.inf, closing).min(axis=0, initial=np.inf)
            shared["min_ttc"][u] = np.minimum(shared["min_ttc"][u], low)
            shared["ttc_finite"][u] |= np.isfinite(closing).any(axis=0)
            for cross in crossings.values():
                cross.add(d.times, pos, u)
            where = {int(k): j for j, k in enumerate(u)}
            for (a, b), accumulator in dr.items():
                if a in where and b in where:
                    accumulator.add(accel[:, where[a]], accel[:, where[b]])

    def dr_of(last: int, vehicle0: int) -> float:
        return dr[(last, vehicle0)].ratio()

    tables = []
    for c in conventions:
        passing = passing_times_s
        if c.passing_times in crossings:  # _crossing(c, ...) held for its reading
            result = crossings[c.passing_times].result
            passing = {vid: float(result[k]) for k, vid in enumerate(ids)}
        # a dict of its own: moe_rows rebinds "jmax" under the "lag" jerk reading
        acc = {**energy[c.vtmicro_convention], **safety[(c.ttc_star_s, c.tit_form)], **shared}
        tables.append(moe.moe_rows(vehicles, groups, acc, passing, dr_of, step_s, c,
                                   actuation_lag_s, lag_method))
    return tables


def _first_pass(chunks: Chunks, columns: set[str], vehicles: Sequence[Mapping[str, Any]],
                ids: list[str]) -> dict[str, Any]:
    """The run's time grid (times with a run vehicle), the position along the road and
    each vehicle's start (``route_positions_m``'s rules, found chunk by chunk)."""
    n = len(ids)
    odometer = "odometer_m" in columns
    lanes = "pos_m" in columns and "lane" in columns
    want = [c for c in ("odometer_m", "pos_m", "lane", "x_m", "y_m") if c in columns]
    times: list[np.ndarray] = []
    last_t = -np.inf
    any_kept = False
    lane_names: dict[str, int] = {}
    y_low, y_high = np.inf, -np.inf
    start = start_positions_from_manifest(list(vehicles))
    route_starts = odometer and lanes and bool(np.isnan(start).any())
    together = np.full((n, 4), np.nan)  # odo ahead, pos ahead, pos, odo at the first time shared
    own = np.full((n, 2), np.nan)  # pos, odo at the first finite sample
    for chunk in chunks(want):
        last_t = _check_order(chunk["time_s"].to_numpy(dtype=float), last_t)
        cols = moe._vehicle_columns(chunk["vehicle"], ids)
        keep = cols >= 0
        if not keep.any():
            continue
        any_kept = True
        t = chunk["time_s"].to_numpy(dtype=float)[keep]
        times.append(t[np.r_[True, t[1:] != t[:-1]]])
        if "lane" in chunk.columns and len(lane_names) <= 1:
            for name in chunk["lane"][keep].dropna().astype(str).unique():
                lane_names.setdefault(name, len(lane_names))
        if "y_m" in chunk.columns:
            y = chunk["y_m"].to_numpy(dtype=float)[keep]
            y = y[np.isfinite(y)]
            if y.size:
                y_low, y_high = min(y_low, float(y.min())), max(y_high, float(y.max()))
        if route_starts:
            for part, pcols in _sub_chunks(chunk, cols):
                _starts_in(part, pcols, together, own, lane_names)
    if not any_kept:
        raise OutputReadError(f"FCD holds none of the run's vehicles ({', '.join(ids[:3])}, ...)")
    grid = np.concatenate(times)
    grid = grid[np.r_[True, grid[1:] != grid[:-1]]]
    if odometer:
        pos_col = moe.ROUTE_POSITION
    elif lanes and len(lane_names) <= 1:
        pos_col = "pos_m"
    elif "x_m" in columns:
        if "y_m" not in columns or y_low > y_high or y_high - y_low <= 1e-6:
            pos_col = "x_m"
        else:
            raise OutputReadError(
                f"FCD has no odometer and the road is not straight along x (y spans "
                f"{y_high - y_low:.3g} m): x is not a position along the road; write the FCD "
                "with --fcd-output.attributes ...,odometer (the engine does)")
    else:
        raise OutputReadError("FCD has neither odometer_m, a single-lane pos_m nor x_m to measure gaps with")
    if pos_col == moe.ROUTE_POSITION:
        start = _resolve_starts(start, together, own, lanes)
    return {"times": grid, "pos_col": pos_col, "start": start, "ids": ids}


def _starts_in(part: pd.DataFrame, cols: np.ndarray, together: np.ndarray, own: np.ndarray,
               lane_names: dict[str, int]) -> None:
    """Record, for vehicles not yet placed, the first sample shared with the one ahead on
    one lane and their own first sample (``route_positions_m``'s two rules)."""
    d = _Dense(part, cols)
    u = d.u
    odo, pos = d.column("odometer_m"), d.column("pos_m")
    names = part["lane"].astype(str).where(part["lane"].notna())
    for name in names.dropna().unique():
        lane_names.setdefault(name, len(lane_names))
    code = names.map(lane_names).to_numpy(dtype=float)
    lane = d.wide(code)
    fine = np.isfinite(pos) & np.isfinite(odo)
    for j in range(u.size):
        k = int(u[j])
        if np.isnan(own[k, 0]):
            rows = np.flatnonzero(fine[:, j])
            if rows.size:
                own[k] = pos[rows[0], j], odo[rows[0], j]
        if d.has_ahead[j] and np.isnan(together[k, 0]):
            rows = np.flatnonzero((lane[:, j] == lane[:, j - 1]) & fine[:, j] & fine[:, j - 1])
            if rows.size:
                r = rows[0]
                together[k] = odo[r, j - 1], pos[r, j - 1], pos[r, j], odo[r, j]


def _resolve_starts(start: np.ndarray, together: np.ndarray, own: np.ndarray, lanes: bool) -> np.ndarray:
    start = start.copy()
    for k in range(start.size):
        if np.isfinite(start[k]):
            continue
        if not lanes:
            start[k] = 0.0
            continue
        if k >= 1 and np.isfinite(start[k - 1]) and not np.isnan(together[k, 0]):
            odo_ahead, pos_ahead, pos_k, odo_k = together[k]
            ahead = start[k - 1] + odo_ahead
            start[k] = ahead - (pos_ahead - pos_k) - odo_k
            continue
        start[k] = own[k, 0] - own[k, 1] if not np.isnan(own[k, 0]) else np.nan
    return start


class _Crossings:
    """``outflow.crossing_times_s`` of every vehicle, fed chunk by chunk."""

    def __init__(self, n: int, at_m: float, reading: str) -> None:
        outflow.check_passing(reading)
        self.at, self.reading = float(at_m), reading
        self.result = np.full(n, np.nan)
        self.done = np.zeros(n, dtype=bool)
        self.last = np.full((n, 2), np.nan)  # last finite (t, x) before the chunk

    def add(self, times: np.ndarray, pos: np.ndarray, u: np.ndarray) -> None:
        for j in np.flatnonzero(~self.done[u]):
            k = int(u[j])
            ok = np.isfinite(pos[:, j])
            t, x = times[ok], pos[ok, j]
            if t.size == 0:
                continue
            beyond = np.flatnonzero(x >= self.at)
            if beyond.size == 0:
                self.last[k] = t[-1], x[-1]
                continue
            i = int(beyond[0])
            self.done[k] = True
            if i == 0 and np.isnan(self.last[k, 0]):  # beyond at its first sample
                self.result[k] = float(t[0]) if x[0] == self.at else np.nan
                continue
            t0, x0 = (t[i - 1], x[i - 1]) if i >= 1 else tuple(self.last[k])
            dx = x[i] - x0
            if dx <= 0 or self.reading == "step":
                self.result[k] = float(t[i])
            else:
                self.result[k] = float(t0 + (self.at - x0) / dx * (t[i] - t0))


class _DrAccumulator:
    """``dampening_ratio`` of two series fed in pieces: maxima and sums of squares kept at
    a running scale (the whole-series version scales by the maximum before squaring)."""

    def __init__(self) -> None:
        self.max0 = 0.0
        self.scale = 0.0
        self.ssq_n = 0.0
        self.ssq_0 = 0.0

    def add(self, a_n: np.ndarray, a_0: np.ndarray) -> None:
        both = np.isfinite(a_n) & np.isfinite(a_0)
        if not both.any():
            return
        a_n, a_0 = a_n[both], a_0[both]
        m0 = float(np.max(np.abs(a_0)))
        m = max(m0, float(np.max(np.abs(a_n))))
        self.max0 = max(self.max0, m0)
        if m > self.scale:
            if self.scale > 0:
                factor = (self.scale / m) ** 2
                self.ssq_n *= factor
                self.ssq_0 *= factor
            self.scale = m
        if self.scale > 0:
            self.ssq_n += float(np.sum((a_n / self.scale) ** 2))
            self.ssq_0 += float(np.sum((a_0 / self.scale) ** 2))

    def ratio(self) -> float:
        if self.max0 <= NO_DISTURBANCE_MPS2 or self.scale == 0.0:
            return float("nan")
        denom = float(np.sqrt(self.ssq_0))
        if denom == 0.0:
            return float("nan")
        return float(np.sqrt(self.ssq_n)) / denom
