"""The time-space diagram of a run with platoons formed on the road, coloured by platoon.

Every CAV sample is drawn at (time, position along the road) in its platoon's colour; a
CAV alone (a platoon of one) is dark grey, other traffic light grey. Positions are the x
coordinate on a road that runs along x (the project's corridors), else the distance each
vehicle has driven since it departed (SUMO's odometer), which the legend then says.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from sumo_platoon.atomic import ensure_dir
from sumo_platoon.measures.platoons import membership, run_events_and_fcd
from sumo_platoon.plotting.figures import save_png


def _road_position(fcd) -> tuple[str, str]:
    straight = "y_m" in fcd.columns and float(np.nanstd(fcd["y_m"].to_numpy())) < 20.0
    if straight and "x_m" in fcd.columns:
        return "x_m", "position along the road, x (m)"
    return "kilometrage_m", "distance driven since departure (m)"


def plot_platoons(run_dir: str | Path, out_dir: str | Path | None = None) -> Path | None:
    """timespace_platoons.png, or None for a run without formation events."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    d = Path(run_dir)
    read = run_events_and_fcd(d)
    if read is None:
        return None
    events, fcd = read
    column, label = _road_position(fcd)
    samples = membership(events, fcd).merge(
        fcd[["time_s", "vehicle", column]].astype({"vehicle": str}), on=["time_s", "vehicle"])
    out = ensure_dir(Path(out_dir) if out_dir is not None else d / "plots", "plot folder")
    fig, ax = plt.subplots(figsize=(10, 6))
    others = fcd[~fcd["vehicle"].astype(str).isin(set(samples["vehicle"]))]
    ax.scatter(others["time_s"], others[column], s=0.2, color="0.85", rasterized=True,
               label="other traffic")
    alone = samples[samples["size"] < 2]
    ax.scatter(alone["time_s"], alone[column], s=0.3, color="0.35", rasterized=True,
               label="CAV, alone")
    grouped = samples[samples["size"] >= 2]
    cmap = plt.get_cmap("tab20")
    ids = sorted(grouped["platoon"].unique())
    colours = {pid: cmap(k % 20) for k, pid in enumerate(ids)}
    ax.scatter(grouped["time_s"], grouped[column], s=0.5, rasterized=True,
               c=[colours[p] for p in grouped["platoon"]])
    ax.scatter([], [], s=2, color=cmap(0), label=f"CAVs in platoons ({len(ids)}, one colour each)")
    ax.set_xlabel("time (s)")
    ax.set_ylabel(label)
    ax.set_title(f"{d.name}: platoons formed on the road")
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8, markerscale=4)
    ax.grid(True, alpha=0.3)
    return save_png(fig, out / "timespace_platoons.png")
