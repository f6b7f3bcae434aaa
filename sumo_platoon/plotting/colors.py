"""One colour and line style per vehicle, the same in every panel and figure of a run.

Matplotlib's default cycle has ten colours, so the leader and the tenth follower came out
the same blue. Here a vehicle's look follows from what it is:

- vehicle 0 (the exogenous leader, or a SUMO-driven one) is black;
- a single platoon's members run through ``viridis`` by member index (dark = near the
  head, light = the tail), so the order of the string is visible in the colour itself;
- with several platoons each gets its own hue family (blues, oranges, greens, purples,
  reds, then again) shaded by member, and its own line style, so two platoons' members
  are never confused even where their hues are near.

Pure: a function of the manifest's vehicle list, tested without matplotlib drawing.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

PLATOON_COLORMAPS = ("Blues", "Oranges", "Greens", "Purples", "Reds")
PLATOON_LINESTYLES = ("-", "--", "-.", ":")
LEADER_COLOR = "black"


@dataclass(frozen=True)
class VehicleStyle:
    color: tuple[float, float, float, float] | str
    linestyle: str
    label: str
    platoon: int
    member: int


def _rgba(cmap_name: str, x: float) -> tuple[float, float, float, float]:
    from matplotlib import colormaps

    r, g, b, a = colormaps[cmap_name](float(x))
    return (float(r), float(g), float(b), float(a))


def vehicle_styles(vehicles: Sequence[Mapping[str, Any]]) -> dict[str, VehicleStyle]:
    """``{vehicle id: VehicleStyle}`` for the manifest's vehicles (``id``, ``platoon``,
    ``member``)."""
    platoons = sorted({int(v["platoon"]) for v in vehicles})
    members: dict[int, list[int]] = {k: sorted({int(v["member"]) for v in vehicles
                                                if int(v["platoon"]) == k and int(v["member"]) >= 1})
                                     for k in platoons}
    many = len(platoons) > 1
    out = {}
    for v in vehicles:
        vid, k, m = str(v["id"]), int(v["platoon"]), int(v["member"])
        rank = platoons.index(k)
        style = PLATOON_LINESTYLES[rank % len(PLATOON_LINESTYLES)] if many else "-"
        if m == 0:
            out[vid] = VehicleStyle(LEADER_COLOR, "-", f"{vid} (vehicle 0)", k, m)
            continue
        ms = members[k]
        frac = ms.index(m) / (len(ms) - 1) if len(ms) > 1 else 0.0
        if many:  # the family's light end is too pale to see on white: keep 0.45-0.95
            color = _rgba(PLATOON_COLORMAPS[rank % len(PLATOON_COLORMAPS)], 0.95 - 0.5 * frac)
        else:  # viridis's yellow end is pale too: stop at 0.85
            color = _rgba("viridis", 0.85 * frac)
        out[vid] = VehicleStyle(color, style, f"{vid} (p{k} #{m})", k, m)
    return out


def legend_outside(ax, fig=None, title: str | None = None, ncol: int | None = None, **kw):
    """A legend to the right of ``ax`` (never over the data); with many entries, columns."""
    handles, labels = ax.get_legend_handles_labels()
    if not handles:
        return None
    ncol = ncol or (1 if len(handles) <= 14 else 2)
    return ax.legend(handles, labels, loc="upper left", bbox_to_anchor=(1.01, 1.0),
                     borderaxespad=0.0, fontsize=7, ncol=ncol, title=title,
                     title_fontsize=7, frameon=False, **kw)


# -- many vehicles: a colour bar instead of a legend -------------------------------------
LEGEND_MAX = 12  # more vehicles than this: no legend, a colour bar by order of appearance
OTHER_COLOR = (0.72, 0.72, 0.72, 1.0)  # SUMO's own vehicles (humans, vehicle 0)
COLORBAR_CMAP = "viridis"


def is_driven(vehicle: Mapping[str, Any]) -> bool:
    """A vehicle of a platoon (a CAV), not SUMO's own (vehicle 0, a human driver)."""
    kind = vehicle.get("kind")
    if kind is not None:
        return kind == "cav"
    return int(vehicle.get("member", 0)) >= 1


def styles_for(vehicles: Sequence[Mapping[str, Any]]) -> tuple[dict[str, VehicleStyle], bool]:
    """(styles, collapsed): one colour per vehicle and a legend up to ``LEGEND_MAX``
    vehicles, past it ``collapsed_styles`` and a colour bar."""
    if len(vehicles) > LEGEND_MAX:
        return collapsed_styles(vehicles), True
    return vehicle_styles(vehicles), False


def collapsed_styles(vehicles: Sequence[Mapping[str, Any]]) -> dict[str, VehicleStyle]:
    """Past ``LEGEND_MAX`` vehicles: the CAVs through ``viridis`` by their order in the
    manifest (the order the engine met them: departure order on a flow), the others a thin
    light grey; ``colorbar_for`` draws the key."""
    from matplotlib import colormaps

    cmap = colormaps[COLORBAR_CMAP]
    cavs = [str(v["id"]) for v in vehicles if is_driven(v)]
    rank = {vid: k for k, vid in enumerate(cavs)}
    top = max(len(cavs) - 1, 1)
    out = {}
    for v in vehicles:
        vid, k, m = str(v["id"]), int(v.get("platoon", -1)), int(v.get("member", 0))
        if vid in rank:  # viridis's yellow end is pale on white: stop at 0.9
            r, g, b, a = cmap(0.9 * rank[vid] / top)
            out[vid] = VehicleStyle((float(r), float(g), float(b), float(a)), "-", vid, k, m)
        else:
            out[vid] = VehicleStyle(OTHER_COLOR, "-", vid, k, -1)
    return out


def colorbar_for(fig, axes, styles: Mapping[str, VehicleStyle], n_ticks: int = 6):
    """The key of ``collapsed_styles``: a colour bar from the first CAV to the last, a few
    labelled by id, and a note on the grey lines."""
    import numpy as np
    from matplotlib import colormaps
    from matplotlib.cm import ScalarMappable
    from matplotlib.colors import Normalize
    from matplotlib.lines import Line2D

    cavs = [vid for vid, st in styles.items() if st.member != -1]
    top = max(len(cavs) - 1, 1)
    sm = ScalarMappable(norm=Normalize(0, top / 0.9), cmap=colormaps[COLORBAR_CMAP])
    bar = fig.colorbar(sm, ax=axes, pad=0.02, fraction=0.04)
    ticks = sorted({int(round(x)) for x in np.linspace(0, len(cavs) - 1, min(n_ticks, len(cavs)))})
    bar.set_ticks(ticks)
    bar.set_ticklabels([cavs[k] for k in ticks], fontsize=7)
    bar.set_label(f"{len(cavs)} CAVs, in the order the engine met them", fontsize=8)
    bar.ax.set_ylim(0, top)
    if len(cavs) < len(styles):
        ax = axes[0] if isinstance(axes, (list, tuple)) else axes
        ax.legend([Line2D([], [], color=OTHER_COLOR, lw=1.0)],
                  [f"{len(styles) - len(cavs)} other vehicles (SUMO's)"], loc="lower left",
                  fontsize=7, frameon=True, framealpha=0.8)
    return bar
