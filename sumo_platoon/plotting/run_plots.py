"""Figures of one run folder (matplotlib, Agg backend, PNG).

- ``figure3.png``: the paper's Figure 3 for the run: (a) spacing error of every controlled
  vehicle and (b) acceleration of every vehicle (vehicle 0 included) against time. The
  spacing error is the engine's own (``engine_log.csv``); without an engine log it is
  approximated from the FCD as the change of each bumper-to-bumper gap from its value at
  the first step (exact for a CS follower that starts at equilibrium; for a CTG follower
  it also contains h times the change of speed), and the axis label says so. An
  ``engine_log.csv`` that lacks the engine's columns is an ``OutputReadError``, not a
  reason to fall back.
- ``speed.png``: speed of every vehicle against time.
- ``trajectory.png``: position along each vehicle's route (start + SUMO's odometer, so right
  on a ring or through a junction too) against time.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from sumo_platoon.atomic import ensure_dir
from sumo_platoon.errors import OutputReadError
from sumo_platoon.measures.moe import ROUTE_POSITION, along_road_column
from sumo_platoon.measures.route_position import route_position_frame
from sumo_platoon.measures.run import read_manifest, vehicle_lengths_m
from sumo_platoon.outputs.fcd import find_fcd, read_fcd
from sumo_platoon.plotting.figures import save_png


def _pyplot():
    import matplotlib

    matplotlib.use("Agg", force=True)
    import matplotlib.pyplot as plt

    return plt


def _label(vehicle: dict) -> str:
    return f"{vehicle['id']} (p{vehicle['platoon']} #{vehicle['member']})"


ENGINE_LOG_COLUMNS = ("time_s", "vehicle", "spacing_error_m")


def _spacing_error(run_dir: Path, pos: pd.DataFrame, vehicles: list[dict],
                   lengths: dict[str, float]) -> tuple[pd.DataFrame, str]:
    log = run_dir / "engine_log.csv"
    if log.exists() and log.stat().st_size > 0:
        try:
            frame = pd.read_csv(log)
        except (pd.errors.ParserError, pd.errors.EmptyDataError) as exc:
            raise OutputReadError(f"{log}: unreadable CSV ({exc})") from exc
        missing = [c for c in ENGINE_LOG_COLUMNS if c not in frame.columns]
        if missing:  # not the engine's log: drawing the FCD fallback instead would hide that
            raise OutputReadError(
                f"{log}: not an engine log: it lacks the column(s) {missing} "
                f"(found {list(frame.columns)[:6]})")
        wide = frame.pivot_table(index="time_s", columns="vehicle", values="spacing_error_m")
        return wide, "spacing error (m)"
    ids = [str(v["id"]) for v in vehicles]
    gaps = {}
    for k in range(1, len(ids)):
        if int(vehicles[k].get("member", 0)) >= 1:
            gap = pos[ids[k - 1]] - lengths[ids[k - 1]] - pos[ids[k]]
            first = gap.dropna()
            gaps[ids[k]] = gap - (first.iloc[0] if len(first) else np.nan)
    return pd.DataFrame(gaps), "gap change from t0 (m) [no engine_log.csv]"


def plot_run(run_dir: str | Path, out_dir: str | Path | None = None) -> list[Path]:
    """Write figure3.png, speed.png and trajectory.png; returns their paths."""
    d = Path(run_dir)
    manifest = read_manifest(d)
    vehicles = [dict(v) for v in manifest["vehicles"]]
    ids = [str(v["id"]) for v in vehicles]
    fcd = read_fcd(find_fcd(d))
    fcd = fcd[fcd["vehicle"].isin(ids)].copy()
    if fcd.empty:
        raise OutputReadError(f"{d}: the FCD holds none of the manifest's vehicles")
    pos_col = along_road_column(fcd)
    # the position along each vehicle's route (start + SUMO's odometer), on any geometry
    position = (route_position_frame(fcd, vehicles) if pos_col == ROUTE_POSITION else
                fcd.pivot_table(index="time_s", columns="vehicle", values=pos_col,
                                observed=True).reindex(columns=ids))
    lengths = vehicle_lengths_m(manifest)
    out = ensure_dir(Path(out_dir) if out_dir is not None else d / "plots", "plot folder")
    plt = _pyplot()
    wide = {col: fcd.pivot_table(index="time_s", columns="vehicle", values=col).reindex(columns=ids)
            for col in ("speed_mps",)}
    wide["position"] = position
    if "accel_mps2" in fcd.columns:
        accel = fcd.pivot_table(index="time_s", columns="vehicle", values="accel_mps2").reindex(columns=ids)
    else:
        step = float(np.median(np.diff(wide["speed_mps"].index.to_numpy())))
        accel = wide["speed_mps"].diff() / step
    spacing, spacing_label = _spacing_error(d, position, vehicles, lengths)
    by_id = {str(v["id"]): v for v in vehicles}
    title = manifest.get("scenario_name") or d.name
    written = []

    fig, (ax_e, ax_a) = plt.subplots(2, 1, figsize=(8, 7), sharex=True)
    color = {vid: f"C{k % 10}" for k, vid in enumerate(ids)}  # same colour in every panel
    for vid in spacing.columns:
        ax_e.plot(spacing.index, spacing[vid], lw=1, color=color.get(vid))
    ax_e.set_ylabel(spacing_label)
    ax_e.set_title(f"{title}: (a) spacing error")
    for vid in ids:
        ax_a.plot(accel.index, accel[vid], lw=1, color=color[vid], label=_label(by_id[vid]))
    ax_a.set_ylabel("acceleration (m/s$^2$)")
    ax_a.set_xlabel("time (s)")
    ax_a.set_title("(b) acceleration")
    ax_a.legend(fontsize=7, ncol=2, loc="best")
    for ax in (ax_e, ax_a):
        ax.grid(True, alpha=0.3)
    written.append(save_png(fig, out / "figure3.png"))

    for name, frame, ylabel in (("speed.png", wide["speed_mps"], "speed (m/s)"),
                                ("trajectory.png", wide["position"], "position along the route (m)")):
        fig, ax = plt.subplots(figsize=(8, 4.5))
        for vid in ids:
            ax.plot(frame.index, frame[vid], lw=1, color=color[vid], label=_label(by_id[vid]))
        ax.set_xlabel("time (s)")
        ax.set_ylabel(ylabel)
        ax.set_title(title)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7, ncol=2, loc="best")
        written.append(save_png(fig, out / name))
    return written


