"""What the platoons formed on the road did: episodes, sizes, and the CAV distance in them.

Inputs are the run's ``platoons.csv`` (the engine's formation events) and SUMO's FCD. Each
event gives a vehicle its place (platoon id, member, role) from that time on; ``leave``
ends it. Every FCD sample of a CAV then knows its platoon, and the size of a platoon at a
time is the number of its members present then.

- ``membership``: one row per CAV sample: time, vehicle, platoon, member, role, size,
  speed, acceleration, the distance driven over the step (speed x step);
- ``episode_table``: one row per platoon episode (an id from its form to its dissolve):
  start, end, duration, largest and time-mean size, vehicles, member-km, mean speed,
  largest jerk of a member, VT-Micro fuel of its members while they were in it, joins and
  splits, and its controller authority (the share of its member-steps whose speed was the
  one the engine commanded, from the run's overrules.csv; NaN for a run without one);
- ``corridor_measures``: CAV-km, the share of CAV-km driven in a platoon of two or more,
  the CAV-weighted mean platoon size and its distribution, platoon episodes per hour.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from sumo_platoon.errors import OutputReadError
from sumo_platoon.measures import vtmicro
from sumo_platoon.measures.jerk import jerk_mps3
from sumo_platoon.measures.platoon_columns import (
    EPISODE_COLUMNS,
    OVERRULES_CSV,
    PLACE_EVENTS,
    overruled_samples,
    placed_samples,
)

EVENTS_CSV = "platoons.csv"
EPISODES_CSV = "platoon_episodes.csv"


def read_events(path: str | Path) -> pd.DataFrame:
    p = Path(path)
    try:
        # time_s float even when every event falls on a whole second (merge_asof needs one type)
        events = pd.read_csv(p, dtype={"vehicle": str, "event": str, "role": str, "time_s": float})
    except (OSError, ValueError) as exc:
        raise OutputReadError(f"{p}: unreadable platoon events: {exc}") from exc
    missing = {"time_s", "vehicle", "platoon", "member", "role", "event"} - set(events.columns)
    if missing:
        raise OutputReadError(f"{p}: no column(s) {', '.join(sorted(missing))}")
    return events


def membership(events: pd.DataFrame, fcd: pd.DataFrame) -> pd.DataFrame:
    """Every FCD sample of a vehicle that had a place in a platoon, with that place."""
    places = events[events["event"].isin(PLACE_EVENTS)].copy()
    places.loc[places["event"] == "leave", ["platoon", "member"]] = (-1, 0)
    places.loc[places["event"] == "leave", "role"] = "none"
    places = places.sort_values("time_s", kind="stable")
    # the last word on a vehicle at one time is its place from then on
    places = places.drop_duplicates(["vehicle", "time_s"], keep="last")
    cav = fcd[fcd["vehicle"].isin(set(places["vehicle"]))]
    if cav.empty:
        return pd.DataFrame(columns=["time_s", "vehicle", "platoon", "member", "role", "size",
                                     "speed_mps", "accel_mps2", "step_km"])
    step_s = float(np.median(np.diff(np.unique(fcd["time_s"].to_numpy())))) if \
        fcd["time_s"].nunique() > 1 else 1.0
    joined = placed_samples(cav, places)
    joined["size"] = joined.groupby(["time_s", "platoon"])["vehicle"].transform("size")
    joined["step_km"] = joined["speed_mps"] * step_s / 1000.0
    joined.attrs["step_s"] = step_s
    return joined.reset_index(drop=True)


def episode_table(events: pd.DataFrame, samples: pd.DataFrame,
                  overrules: pd.DataFrame | None = None) -> pd.DataFrame:
    """One row per platoon episode (columns ``EPISODE_COLUMNS``)."""
    step_s = samples.attrs.get("step_s", 1.0)  # membership's; 1 s for a frame built otherwise
    hit = overruled_samples(samples, overrules)
    if hit is not None:
        samples = samples.assign(overruled=hit)
    rows = []
    counts = events.groupby(["platoon", "event"]).size().unstack(fill_value=0)
    for pid, group in samples.groupby("platoon"):
        times = group["time_s"].to_numpy()
        per_time = group.groupby("time_s")["vehicle"].size()
        jerks = []
        fuel = 0.0
        for _, member in group.groupby("vehicle"):
            member = member.sort_values("time_s")
            # a member that left and came back has a gap: no difference across it
            steady = np.isclose(np.diff(member["time_s"].to_numpy()), step_s)
            if steady.any():
                jerk = jerk_mps3(member["accel_mps2"].to_numpy(), step_s)[steady]
                jerks.append(np.nanmax(np.abs(jerk)))
            fuel += float(vtmicro.totals(member["speed_mps"].to_numpy(),
                                         member["accel_mps2"].to_numpy(), step_s)["fuel"])
        c = counts.loc[pid] if pid in counts.index else pd.Series(dtype=int)
        rows.append({
            "platoon": int(pid),
            "start_s": float(times.min()),
            "end_s": float(times.max()),
            "duration_s": float(times.max() - times.min() + step_s),
            "max_size": int(per_time.max()),
            "mean_size": float(per_time.mean()),
            "vehicles": int(group["vehicle"].nunique()),
            "member_km": float(group["step_km"].sum()),
            "mean_speed_mps": float(group["speed_mps"].mean()),
            "max_jerk_mps3": float(max(jerks)) if jerks else float("nan"),
            "fuel_L": fuel,
            "joins": int(c.get("join", 0)),
            "splits": int(c.get("split", 0) + c.get("cut-in", 0)),
            "authority": (1.0 - float(group["overruled"].mean()) if hit is not None
                          else float("nan")),
        })
    return pd.DataFrame(rows, columns=list(EPISODE_COLUMNS))


def corridor_measures(samples: pd.DataFrame, duration_s: float) -> dict:
    """CAV-km, the share driven in a platoon of >= 2, CAV-weighted platoon size."""
    if samples.empty:
        return {"cav_km": 0.0, "platooned_km": 0.0, "platooned_share": float("nan"),
                "mean_platoon_size": float("nan"), "size_distribution": {},
                "episodes_per_hour": 0.0}
    km = float(samples["step_km"].sum())
    platooned = float(samples.loc[samples["size"] >= 2, "step_km"].sum())
    sizes = samples["size"].value_counts(normalize=True).sort_index()
    return {
        "cav_km": km,
        "platooned_km": platooned,
        "platooned_share": platooned / km if km > 0 else float("nan"),
        "mean_platoon_size": float(samples["size"].mean()),
        "size_distribution": {int(k): float(v) for k, v in sizes.items()},
        "episodes_per_hour": 3600.0 * samples["platoon"].nunique() / max(duration_s, 1e-9),
    }


PLATOON_MEASURES_JSON = "platoon_measures.json"


def run_events_and_fcd(run_dir: Path) -> tuple[pd.DataFrame, pd.DataFrame] | None:
    """A run's formation events and FCD, or None when it has no event (a run without
    formation, or one from before the dynamic engine)."""
    from sumo_platoon.outputs.fcd import find_fcd, read_fcd

    if not (run_dir / EVENTS_CSV).is_file():
        return None
    events = read_events(run_dir / EVENTS_CSV)
    if events.empty:
        return None
    return events, read_fcd(find_fcd(run_dir))


def platoon_measures_for_run(run_dir: str | Path) -> dict | None:
    """platoon_episodes.csv and platoon_measures.json of a run with formation events
    (None when the run has no platoons.csv or no event in it)."""
    import json

    from sumo_platoon.atomic import write_text_atomic
    from sumo_platoon.measures.platoons_stream import fcd_step_and_span, platoon_stats_chunked
    from sumo_platoon.outputs.fcd import find_fcd, read_fcd
    from sumo_platoon.outputs.fcd_chunks import iter_fcd_chunks

    d = Path(run_dir)
    if not (d / EVENTS_CSV).is_file():
        return None
    events = read_events(d / EVENTS_CSV)
    if events.empty:
        return None
    path = find_fcd(d)
    overrules = (pd.read_csv(d / OVERRULES_CSV, dtype={"vehicle": str})
                 if (d / OVERRULES_CSV).is_file() else None)

    def chunks(columns):
        return iter_fcd_chunks(path, columns)

    step_s, duration, ordered = fcd_step_and_span(chunks)
    if ordered:  # streamed: a chunk's samples at a time, not the run's (platoons_stream.py)
        episodes, corridor = platoon_stats_chunked(events, chunks, step_s, duration, overrules)
    else:  # times out of order (not SUMO's): the whole frame, sorted by read_fcd
        fcd = read_fcd(path)
        samples = membership(events, fcd)
        episodes = episode_table(events, samples, overrules)
        times = fcd["time_s"].to_numpy()
        corridor = corridor_measures(samples, float(times.max() - times.min()) if times.size else 0.0)
    corridor["episodes"] = int(len(episodes))
    corridor["events"] = {k: int(v) for k, v in events["event"].value_counts().items()}
    write_text_atomic(d / EPISODES_CSV, episodes.to_csv(index=False))
    write_text_atomic(d / PLATOON_MEASURES_JSON, json.dumps(corridor, indent=2) + "\n")
    return corridor
