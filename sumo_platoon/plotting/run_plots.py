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

Vehicle ids are text throughout ("0.10" and "0.1" are two vehicles). Past ``LEGEND_MAX``
(12) vehicles the legend gives way to a colour bar (plotting/colors.py); the spacing
error's axis is set by the bulk of the data, a rare spike clipped and marked
(plotting/scales.py); a panel relative to the first vehicle says so when that vehicle is
in only part of the run (a flow).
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
            frame = pd.read_csv(log, dtype={"vehicle": str})  # "0.10" is not "0.1"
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


def _plot_lines(ax, frame: pd.DataFrame, ids: list[str], styles: dict) -> None:
    for vid in ids:
        if vid not in frame.columns:
            continue
        st = styles[vid]
        if st.member == -1:  # SUMO's own vehicle among many: thin, behind the CAVs
            ax.plot(frame.index, frame[vid], lw=0.6, color=st.color, zorder=1)
            continue
        ax.plot(frame.index, frame[vid], lw=1.1 if st.member else 1.4, color=st.color,
                linestyle=st.linestyle, label=st.label, zorder=2)


def _timespace(ax, plt, fcd: pd.DataFrame, pos: pd.DataFrame, speed: pd.DataFrame,
               ids: list[str], relative_to: str | None, norm):
    """Each vehicle's position against time as a line coloured by its speed."""
    from matplotlib.collections import LineCollection

    t = pos.index.to_numpy()
    ref = pos[relative_to].to_numpy() if relative_to is not None else 0.0
    lines = None
    for vid in ids:
        y = pos[vid].to_numpy() - ref
        v = speed[vid].to_numpy()
        ok = np.isfinite(y) & np.isfinite(v)
        if ok.sum() < 2:
            continue
        pts = np.column_stack([t[ok], y[ok]])
        segs = np.stack([pts[:-1], pts[1:]], axis=1)
        lines = LineCollection(segs, cmap="RdYlGn", norm=norm, linewidths=1.6)
        lines.set_array(0.5 * (v[ok][:-1] + v[ok][1:]))
        ax.add_collection(lines)
    ax.autoscale()
    return lines


SHARED_SHARE = 0.9  # the reference must be in the run this share of the time


def _unless_shared(ax, position: pd.DataFrame, lead: str) -> None:
    """A panel relative to ``lead`` says so when ``lead`` is there for only part of the run
    (a flow of vehicles: the first one arrives long before the last departs)."""
    present = position[lead].notna().mean() if lead in position.columns else 0.0
    if present >= SHARED_SHARE:
        return
    ax.text(0.98, 0.95, f"{lead} is in the run for {present:.0%} of it: the lines end with "
            f"it\n(a flow has no common reference; (a) shows every vehicle)",
            transform=ax.transAxes, ha="right", va="top", fontsize=8, color="dimgray",
            bbox={"facecolor": "white", "alpha": 0.85, "edgecolor": "lightgray"})


def plot_run(run_dir: str | Path, out_dir: str | Path | None = None) -> list[Path]:
    """Write figure3.png, speed.png, trajectory.png and timespace.png; returns their paths.

    Every vehicle keeps its colour and line style in every panel (``plotting.colors``);
    legends stand to the right of the data."""
    from sumo_platoon.plotting.colors import colorbar_for, legend_outside, styles_for
    from sumo_platoon.plotting.scales import apply_robust_scale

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
    wide = {"speed_mps": fcd.pivot_table(index="time_s", columns="vehicle", values="speed_mps",
                                         observed=True).reindex(columns=ids),
            "position": position}
    if "accel_mps2" in fcd.columns:
        accel = fcd.pivot_table(index="time_s", columns="vehicle", values="accel_mps2",
                                observed=True).reindex(columns=ids)
    else:
        step = float(np.median(np.diff(wide["speed_mps"].index.to_numpy())))
        accel = wide["speed_mps"].diff() / step
    spacing, spacing_label = _spacing_error(d, position, vehicles, lengths)
    styles, many = styles_for(vehicles)
    title = manifest.get("scenario_name") or d.name
    written = []
    width = 9.5 if len(ids) <= 14 else 11.0

    def key(fig, axes, ax, tight=True):
        """A legend right of ``ax``, or past LEGEND_MAX vehicles a colour bar."""
        if many:
            colorbar_for(fig, axes, styles)
            if tight:
                fig.set_layout_engine("constrained")
        else:
            legend_outside(ax, title="vehicle")

    fig, (ax_e, ax_a) = plt.subplots(2, 1, figsize=(width, 7), sharex=True)
    _plot_lines(ax_e, spacing, [i for i in ids if i in spacing.columns], styles)
    ax_e.set_ylabel(spacing_label)
    ax_e.set_title(f"{title}: (a) spacing error")
    _plot_lines(ax_a, accel, ids, styles)
    ax_a.set_ylabel("acceleration (m/s$^2$)")
    ax_a.set_xlabel("time (s)")
    ax_a.set_title("(b) acceleration")
    for ax in (ax_e, ax_a):
        ax.grid(True, alpha=0.3)
    # a stop line's 145 m must not flatten every other line; accelerations are bounded by
    # the vTypes' accel and decel, and a CAV's hard braking is what (b) is there to show
    apply_robust_scale(ax_e, spacing[[i for i in ids if i in spacing.columns]], "m")
    key(fig, [ax_e, ax_a], ax_a)  # every vehicle is in (b); (a) uses the same look
    written.append(save_png(fig, out / "figure3.png", tight=not many))

    fig, ax = plt.subplots(figsize=(width, 4.5))
    _plot_lines(ax, wide["speed_mps"], ids, styles)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("speed (m/s)")
    ax.set_title(title)
    ax.grid(True, alpha=0.3)
    key(fig, [ax], ax)
    written.append(save_png(fig, out / "speed.png", tight=not many))

    # on a corridor of kilometres the vehicles are one band: (b) shows each one's distance
    # behind vehicle 0, where the platoon's spacing and its changes are visible
    lead = ids[0]
    fig, (ax_p, ax_r) = plt.subplots(2, 1, figsize=(width, 7), sharex=True)
    _plot_lines(ax_p, wide["position"], ids, styles)
    rel = wide["position"].sub(wide["position"][lead], axis=0)
    _plot_lines(ax_r, rel, ids, styles)
    ax_p.set_ylabel("position along the route (m)")
    ax_p.set_title(f"{title}: (a) trajectories")
    ax_r.set_ylabel(f"position relative to {lead} (m)")
    ax_r.set_title(f"(b) position relative to {lead} (front bumpers)")
    ax_r.set_xlabel("time (s)")
    for ax in (ax_p, ax_r):
        ax.grid(True, alpha=0.3)
    _unless_shared(ax_r, wide["position"], lead)
    key(fig, [ax_p, ax_r], ax_p)
    written.append(save_png(fig, out / "trajectory.png", tight=not many))

    from matplotlib.colors import Normalize

    speeds = wide["speed_mps"].to_numpy()
    norm = Normalize(vmin=float(np.nanmin(speeds)), vmax=float(np.nanmax(speeds)))
    fig, (ax_t, ax_u) = plt.subplots(2, 1, figsize=(9.5, 7), sharex=True)
    lines = _timespace(ax_t, plt, fcd, wide["position"], wide["speed_mps"], ids, None, norm)
    _timespace(ax_u, plt, fcd, wide["position"], wide["speed_mps"], ids, lead, norm)
    ax_t.set_ylabel("position along the route (m)")
    ax_t.set_title(f"{title}: (a) time-space diagram, coloured by speed")
    ax_u.set_ylabel(f"position relative to {lead} (m)")
    ax_u.set_title(f"(b) the same relative to {lead}: one line per vehicle, the head on top")
    ax_u.set_xlabel("time (s)")
    for ax in (ax_t, ax_u):
        ax.grid(True, alpha=0.3)
    _unless_shared(ax_u, wide["position"], lead)
    if lines is not None:
        fig.colorbar(lines, ax=[ax_t, ax_u], label="speed (m/s)", pad=0.02)
    written.append(save_png(fig, out / "timespace.png", tight=False))
    return written
