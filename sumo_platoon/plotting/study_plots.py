"""Figures of the reproduction: Figure 3 (spacing error and acceleration against time of
section 5.1's two instances) from run folders, SUMO's or the reference backend's."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import pandas as pd  # noqa: E402

from sumo_platoon.errors import OutputReadError  # noqa: E402
from sumo_platoon.plotting.figures import save_png  # noqa: E402


def run_traces(run_dir: str | Path) -> pd.DataFrame:
    """time_s, vehicle, member, accel_mps2, spacing_error_m of a run folder: a SUMO run's
    FCD (acceleration as SUMO reports it) and engine log (spacing error), or the
    reference backend's trace.parquet."""
    from sumo_platoon.rundir import TRACE_PARQUET

    d = Path(run_dir)
    if (d / TRACE_PARQUET).exists():
        t = pd.read_parquet(d / TRACE_PARQUET)
        return t[["time_s", "vehicle", "member", "accel_mps2", "spacing_error_m"]]
    from sumo_platoon.measures.run import read_manifest
    from sumo_platoon.outputs.fcd import find_fcd, read_fcd

    manifest = read_manifest(d)
    member = {str(v["id"]): int(v["member"]) for v in manifest["vehicles"]}
    fcd = read_fcd(find_fcd(d))[["time_s", "vehicle", "accel_mps2"]]
    log_path = d / "engine_log.csv"
    if not log_path.exists():
        raise OutputReadError(f"{log_path}: no engine log (run with outputs.engine_log = true)")
    log = pd.read_csv(log_path, dtype={"vehicle": str})[["time_s", "vehicle", "spacing_error_m"]]
    fcd = fcd.assign(time_s=fcd["time_s"].round(6))
    log = log.assign(time_s=log["time_s"].round(6))
    out = fcd.merge(log, on=["time_s", "vehicle"], how="left")
    out["member"] = out["vehicle"].map(member)
    return out


def plot_figure3(instances: Sequence[tuple[str, str | Path]], path: str | Path) -> Path:
    """Two panels per instance (spacing error, acceleration), the paper's (a)-(d) order:
    ``instances`` = [(title, run_dir), ...]. A vehicle has one colour in all panels
    (``plotting.colors``: vehicle 0 black, the members through viridis by index); the
    legend of each row stands right of its panels."""
    from sumo_platoon.plotting.colors import legend_outside, vehicle_styles

    path = Path(path)
    fig, axes = plt.subplots(len(instances), 2, figsize=(12, 3.6 * len(instances)), squeeze=False)
    letters = "abcdefgh"
    for row, (title, run_dir) in enumerate(instances):
        traces = run_traces(run_dir)
        first = traces.groupby("vehicle", sort=False, observed=True)["member"].first()
        styles = vehicle_styles([{"id": v, "platoon": 0, "member": int(m)} for v, m in first.items()])
        ax_e, ax_a = axes[row]
        for vehicle, g in traces.groupby("vehicle", sort=False, observed=True):
            st = styles[str(vehicle)]
            label = f"vehicle {st.member}" + (" (exogenous)" if st.member == 0 else "")
            if st.member >= 1:
                ax_e.plot(g["time_s"], g["spacing_error_m"], label=label, linewidth=1,
                          color=st.color)
            ax_a.plot(g["time_s"], g["accel_mps2"], label=label, linewidth=1.3 if st.member == 0 else 1,
                      color=st.color, linestyle="--" if st.member == 0 else "-")
        ax_e.set_title(f"({letters[2 * row]}) spacing error, {title}")
        ax_a.set_title(f"({letters[2 * row + 1]}) acceleration, {title}")
        ax_e.set_ylabel("spacing error [m]")
        ax_a.set_ylabel("acceleration [m/s^2]")
        for ax in (ax_e, ax_a):
            ax.set_xlabel("time [s]")
            ax.grid(True, alpha=0.3)
        legend_outside(ax_a)
    return save_png(fig, path, dpi=110)
