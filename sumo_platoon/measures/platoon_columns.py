"""What the platoon measures share: the events that place a CAV, the episode table's
columns, and which membership samples SUMO overruled (measures/platoons.py, whole frames;
measures/platoons_stream.py, chunk by chunk)."""

from __future__ import annotations

import numpy as np
import pandas as pd

PLACE_EVENTS = ("form", "join", "split", "cut-in", "reindex", "exogenous", "leave")
EPISODE_COLUMNS = ("platoon", "start_s", "end_s", "duration_s", "max_size", "mean_size",
                   "vehicles", "member_km", "mean_speed_mps", "max_jerk_mps3", "fuel_L",
                   "joins", "splits", "authority")
OVERRULES_CSV = "overrules.csv"  # sumo/overrules.py: the vehicle-steps SUMO overruled


def overruled_samples(samples: pd.DataFrame, overrules: pd.DataFrame | None) -> np.ndarray | None:
    """Per membership sample: was its state SUMO's, not the command (None: not known)."""
    if overrules is None:
        return None
    key = ["vehicle", "t_us"]
    left = pd.DataFrame({"vehicle": samples["vehicle"].astype(str).to_numpy(),
                         "t_us": np.round(samples["time_s"].to_numpy() * 1e6).astype(np.int64)})
    right = pd.DataFrame({"vehicle": overrules["vehicle"].astype(str).to_numpy(),
                          "t_us": np.round(overrules["time_s"].to_numpy(dtype=float) * 1e6
                                           ).astype(np.int64)}).drop_duplicates(key)
    right["hit"] = True
    return left.merge(right, on=key, how="left")["hit"].fillna(False).to_numpy(dtype=bool)


def placed_samples(cav: pd.DataFrame, places: pd.DataFrame) -> pd.DataFrame:
    """The FCD samples of CAVs (``cav``: time_s, vehicle, speed_mps, accel_mps2) that had a
    place in a platoon then, with that place (platoon, member, role as integers)."""
    samples = cav[["time_s", "vehicle", "speed_mps", "accel_mps2"]].copy()
    samples["vehicle"] = samples["vehicle"].astype(str)
    samples = samples.sort_values("time_s", kind="stable")
    # FCD labels the state after SUMO's step t; an event at t says the place from t on
    joined = pd.merge_asof(samples, places[["time_s", "vehicle", "platoon", "member", "role"]],
                           on="time_s", by="vehicle", direction="backward",
                           tolerance=None, allow_exact_matches=True)
    joined = joined[joined["platoon"].notna() & (joined["platoon"] >= 0)].copy()
    joined["platoon"] = joined["platoon"].astype(int)
    joined["member"] = joined["member"].astype(int)
    return joined
