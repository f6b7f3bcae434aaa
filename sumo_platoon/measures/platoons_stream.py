"""``episode_table`` and ``corridor_measures`` of an FCD read in chunks of whole time steps.

``membership`` gives every CAV sample its platoon place: one row per sample of a run,
held in memory with the FCD it came from. Each measure of an episode or of the corridor
is a count, a sum, a min or max, or a set of vehicles, and the size of a platoon at a time
needs only that time's samples, so the samples are made chunk by chunk (the same
``merge_asof`` on the events, which every chunk sees whole) and folded into per-platoon
and per-(platoon, member) accumulators; a member's jerk continues across chunks from its
last sample. The results are ``episode_table``'s and ``corridor_measures``' (sums in
another order: equal to about 1e-15).
"""

from __future__ import annotations

from collections.abc import Callable, Iterator, Sequence

import numpy as np
import pandas as pd

from sumo_platoon.measures import vtmicro
from sumo_platoon.measures.platoon_columns import (
    EPISODE_COLUMNS,
    PLACE_EVENTS,
    overruled_samples,
    placed_samples,
)

Chunks = Callable[[Sequence[str]], Iterator[pd.DataFrame]]


def _places(events: pd.DataFrame) -> pd.DataFrame:
    """``membership``'s place table: the last word on a vehicle at a time, from then on."""
    places = events[events["event"].isin(PLACE_EVENTS)].copy()
    places.loc[places["event"] == "leave", ["platoon", "member"]] = (-1, 0)
    places.loc[places["event"] == "leave", "role"] = "none"
    places = places.sort_values("time_s", kind="stable")
    return places.drop_duplicates(["vehicle", "time_s"], keep="last")


def fcd_step_and_span(chunks: Chunks) -> tuple[float, float, bool]:
    """(step as ``membership`` infers it: the median difference of the distinct FCD times,
    1 s with fewer than two; the FCD's time span; whether its times are in order)."""
    distinct: list[np.ndarray] = []
    ordered, last = True, -np.inf
    for chunk in chunks([]):
        t = chunk["time_s"].to_numpy(dtype=float)
        if np.isnan(t).any() or bool(np.any(t[1:] < t[:-1])) or (t.size and t[0] < last):
            ordered = False
        last = float(t[-1]) if t.size else last
        distinct.append(np.unique(t))
    times = np.unique(np.concatenate(distinct)) if distinct else np.zeros(0)
    step = float(np.median(np.diff(times))) if times.size > 1 else 1.0
    span = float(times.max() - times.min()) if times.size else 0.0
    return step, span, ordered


class _Member:
    __slots__ = ("last_t", "last_a", "steady", "jmax", "fuel_rate")

    def __init__(self) -> None:
        self.last_t = np.nan
        self.last_a = np.nan
        self.steady = False
        self.jmax = np.nan
        self.fuel_rate = 0.0


class _Platoon:
    __slots__ = ("t_min", "t_max", "size_max", "size_sum", "n_times", "vehicles", "km",
                 "speed_sum", "samples", "overruled")

    def __init__(self) -> None:
        self.t_min, self.t_max = np.inf, -np.inf
        self.size_max, self.size_sum, self.n_times = 0, 0, 0
        self.vehicles: set[str] = set()
        self.km, self.speed_sum, self.samples = 0.0, 0.0, 0
        self.overruled = 0


def platoon_stats_chunked(events: pd.DataFrame, chunks: Chunks, step_s: float,
                          duration_s: float, overrules: pd.DataFrame | None = None
                          ) -> tuple[pd.DataFrame, dict]:
    """(``episode_table(events, samples, overrules)``, ``corridor_measures``) of
    ``samples = membership(events, fcd)`` for the FCD ``chunks`` yields, with
    ``membership``'s step and the FCD's time span (``fcd_step_and_span``)."""
    places = _places(events)
    cavs = set(places["vehicle"])
    members: dict[tuple[int, str], _Member] = {}
    platoons: dict[int, _Platoon] = {}
    km_all, km_platooned, size_sum, n_samples = 0.0, 0.0, 0, 0
    size_counts: dict[int, int] = {}
    for chunk in chunks(["speed_mps", "accel_mps2"]):
        cav = chunk[chunk["vehicle"].isin(cavs)]
        if cav.empty:
            continue
        joined = placed_samples(cav, places)
        if joined.empty:
            continue
        size = joined.groupby(["time_s", "platoon"])["vehicle"].transform("size").to_numpy()
        step_km = joined["speed_mps"].to_numpy() * step_s / 1000.0
        km_all += float(step_km.sum())
        km_platooned += float(step_km[size >= 2].sum())
        size_sum += int(size.sum())
        n_samples += size.size
        for k, count in zip(*np.unique(size, return_counts=True), strict=True):
            size_counts[int(k)] = size_counts.get(int(k), 0) + int(count)
        joined["step_km"] = step_km
        hit = overruled_samples(joined, overrules)
        joined["overruled"] = hit if hit is not None else False
        per_time = joined.groupby(["platoon", "time_s"]).size()
        for pid, counts in per_time.groupby(level=0):
            p = platoons.setdefault(int(pid), _Platoon())
            p.size_max = max(p.size_max, int(counts.max()))
            p.size_sum += int(counts.sum())
            p.n_times += counts.size
        for pid, group in joined.groupby("platoon"):
            p = platoons[int(pid)]
            t = group["time_s"].to_numpy()
            p.t_min, p.t_max = min(p.t_min, float(t.min())), max(p.t_max, float(t.max()))
            p.vehicles.update(group["vehicle"].unique())
            p.km += float(group["step_km"].sum())
            p.speed_sum += float(group["speed_mps"].sum())
            p.samples += len(group)
            p.overruled += int(group["overruled"].sum())
        fuel = vtmicro.rates(joined["speed_mps"].to_numpy(), joined["accel_mps2"].to_numpy())["fuel"]
        joined["fuel_rate"] = fuel
        for (pid, vid), member in joined.groupby(["platoon", "vehicle"]):
            m = members.setdefault((int(pid), str(vid)), _Member())
            member = member.sort_values("time_s")
            t = np.r_[m.last_t, member["time_s"].to_numpy()]
            a = np.r_[m.last_a, member["accel_mps2"].to_numpy()]
            start = 1 if np.isnan(m.last_t) else 0  # no difference before a first sample
            steady = np.isclose(np.diff(t[start:]), step_s)
            if steady.any():
                m.steady = True
                with np.errstate(over="ignore", invalid="ignore"):
                    j = np.abs(np.diff(a[start:]) / step_s)[steady]
                j = j[~np.isnan(j)]
                if j.size:
                    m.jmax = float(j.max()) if np.isnan(m.jmax) else max(m.jmax, float(j.max()))
            m.last_t, m.last_a = float(t[-1]), float(a[-1])
            m.fuel_rate += float(np.nansum(member["fuel_rate"].to_numpy()))
    return _episodes(events, platoons, members, step_s, overrules is not None), _corridor(
        km_all, km_platooned, size_sum, n_samples, size_counts, len(platoons), duration_s)


def _episodes(events: pd.DataFrame, platoons: dict[int, _Platoon],
              members: dict[tuple[int, str], _Member], step_s: float,
              known: bool) -> pd.DataFrame:
    counts = events.groupby(["platoon", "event"]).size().unstack(fill_value=0)
    rows = []
    for pid in sorted(platoons):
        p = platoons[pid]
        jerks, fuel = [], 0.0
        for vid in sorted(p.vehicles):  # groupby("vehicle")'s order, as episode_table
            m = members[(pid, vid)]
            if m.steady:
                jerks.append(m.jmax)
            fuel += m.fuel_rate * step_s
        c = counts.loc[pid] if pid in counts.index else pd.Series(dtype=int)
        rows.append({
            "platoon": int(pid), "start_s": p.t_min, "end_s": p.t_max,
            "duration_s": float(p.t_max - p.t_min + step_s),
            "max_size": p.size_max, "mean_size": p.size_sum / p.n_times,
            "vehicles": len(p.vehicles), "member_km": p.km,
            "mean_speed_mps": p.speed_sum / p.samples,
            "max_jerk_mps3": float(max(jerks)) if jerks else float("nan"),
            "fuel_L": fuel,
            "joins": int(c.get("join", 0)),
            "splits": int(c.get("split", 0) + c.get("cut-in", 0)),
            # the share of member-steps whose speed was the command (NaN: no overrules.csv)
            "authority": 1.0 - p.overruled / p.samples if known else float("nan"),
        })
    return pd.DataFrame(rows, columns=list(EPISODE_COLUMNS))


def _corridor(km: float, platooned: float, size_sum: int, n: int, size_counts: dict[int, int],
              n_platoons: int, duration_s: float) -> dict:
    if n == 0:
        return {"cav_km": 0.0, "platooned_km": 0.0, "platooned_share": float("nan"),
                "mean_platoon_size": float("nan"), "size_distribution": {},
                "episodes_per_hour": 0.0}
    return {
        "cav_km": km,
        "platooned_km": platooned,
        "platooned_share": platooned / km if km > 0 else float("nan"),
        "mean_platoon_size": size_sum / n,
        "size_distribution": {k: size_counts[k] / n for k in sorted(size_counts)},
        "episodes_per_hour": 3600.0 * n_platoons / max(duration_s, 1e-9),
    }
