"""Each MOE of the loss sweep against the loss probability (``studies/comm_sweep.py``)."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import pandas as pd  # noqa: E402

from sumo_platoon.plotting.figures import save_png  # noqa: E402
from sumo_platoon.studies.comm_sweep import MOE_COLUMNS  # noqa: E402

_LABELS = {"DR": "DR (a_n vs a_0)", "fuel": "fuel [L]", "CO2": "CO2 [g]", "NOx": "NOx [g]",
           "TET_s": "TET [s]", "TIT": "TIT", "Jmax_mps3": "J_max [m/s^3]", "Q_vehps": "Q [veh/s]",
           "collisions": "collisions [vehicles]", "min_gap_m": "smallest gap [m]",
           "degraded_share": "share of time degraded"}
_STYLES = ("-", "--", ":", "-.")


def plot_moe_against_loss(summary: pd.DataFrame, path: str | Path, title: str = "") -> Path:
    """One panel per MOE; a colour per system, a line style per burst length."""
    fig, axes = plt.subplots(3, 4, figsize=(16, 10.5))
    bursts = list(dict.fromkeys(summary["burst"]))
    systems = list(dict.fromkeys(summary["system"]))
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for ax, moe in zip(axes.flat, MOE_COLUMNS, strict=False):
        for si, system in enumerate(systems):
            for bi, burst in enumerate(bursts):
                part = summary[(summary["system"] == system) & (summary["burst"] == burst)].sort_values("loss")
                label = f"{system}, burst {burst}" if moe == MOE_COLUMNS[0] else None
                ax.plot(100 * part["loss"], part[moe], _STYLES[bi % len(_STYLES)], marker=".",
                        color=colours[si % len(colours)], label=label)
        ax.set_xlabel("message loss [%]")
        ax.set_title(_LABELS.get(moe, moe), fontsize=10)
        ax.grid(alpha=0.3)
    for ax in axes.flat[len(MOE_COLUMNS):]:
        ax.axis("off")
    fig.legend(loc="lower right", bbox_to_anchor=(0.98, 0.04), fontsize=9)
    if title:
        fig.suptitle(title)
    return save_png(fig, Path(path))
