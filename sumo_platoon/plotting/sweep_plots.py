"""Plots of a study: each measure against n per system, for a sweep and for the reproduction.

- ``plot_sweep(SWEEP_DIR)``: from ``results.csv`` and ``sweep.json``, one figure with a
  panel per measure (system scope) against the swept size (``platoon.n``, or the first
  numeric swept key), one line per combination of the other swept keys; written to
  ``SWEEP_DIR/plots/moe_vs_<key>.png``. Used by ``sumo-platoon sweep`` and ``plot SWEEP_DIR``.
- ``plot_reproduction(comparison, out_dir)``: one figure per paper table, a panel per
  (scenario, measure), ours (solid, filled markers) beside the paper's (dashed, open
  markers) in the same colour per system; ``study_table{k}.png``.

Legends stand outside the panels, right of them.
"""

from __future__ import annotations

import json
import math
from collections.abc import Sequence
from pathlib import Path

import numpy as np
import pandas as pd

from sumo_platoon.atomic import ensure_dir
from sumo_platoon.errors import OutputReadError
from sumo_platoon.plotting.figures import save_png

# system-scope columns of results.csv worth a panel, with their axis labels
SWEEP_MOES: dict[str, str] = {
    "Q_vehps": "outflow Q (veh/s)",
    "DR": "dampening ratio DR",
    "Jmax_mps3": "max |jerk| (m/s$^3$)",
    "fuel_L": "fuel (L)",
    "CO2_g": "CO$_2$ (g)",
    "TET_s": "TET (s)",
    "TIT": "TIT",
    "min_ttc_s": "min TTC (s)",
}
SYSTEM_ORDER = ("cs", "ctg", "hybrid")
SYSTEM_COLORS = {("cs", 2): "tab:blue", ("ctg", 2): "tab:orange", ("ctg", 3): "tab:red",
                 ("hybrid", 2): "tab:green"}
SIZE_KEYS = ("platoon.n", "n", "platoon[0].n")


def _pyplot():
    import matplotlib

    matplotlib.use("Agg", force=True)
    import matplotlib.pyplot as plt

    return plt


def _grid(n_panels: int, plt, width_in: float = 4.0, height_in: float = 3.0):
    cols = min(3, n_panels)
    rows = math.ceil(n_panels / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(width_in * cols + 2.2, height_in * rows),
                             squeeze=False)
    flat = list(axes.ravel())
    for ax in flat[n_panels:]:
        ax.set_visible(False)
    return fig, flat[:n_panels]


def _swept_keys(sweep_dir: Path, table: pd.DataFrame) -> list[str]:
    try:
        doc = json.loads((sweep_dir / "sweep.json").read_text())
        keys: list[str] = []
        for p in doc.get("points", []):
            for k in p.get("values", {}):
                if k not in keys:
                    keys.append(k)
    except (OSError, json.JSONDecodeError):
        keys = []
    return [k for k in keys if k in table.columns and table[k].nunique(dropna=False) > 1]


def _independent(keys: Sequence[str], table: pd.DataFrame) -> list[str]:
    """The keys minus those that only rename another (a case's ``label`` beside its
    ``platoon.preset``): the legend names each line once."""
    kept: list[str] = []
    for k in keys:
        same = any(table.groupby(j, dropna=False)[k].nunique(dropna=False).max() == 1
                   and table.groupby(k, dropna=False)[j].nunique(dropna=False).max() == 1
                   for j in kept)
        if not same:
            kept.append(k)
    return kept


def size_key(table: pd.DataFrame, keys: Sequence[str]) -> str | None:
    """The x axis of a sweep's plot: the platoon size if it was swept, else the first
    numeric swept key with more than one value."""
    for k in SIZE_KEYS:
        if k in keys:
            return k
    for k in keys:
        if pd.api.types.is_numeric_dtype(table[k]) and not pd.api.types.is_bool_dtype(table[k]):
            return k
    return None


def plot_sweep(sweep_dir: str | Path, out_dir: str | Path | None = None) -> list[Path]:
    """The measures of a sweep's finished points against its size key; see the module."""
    d = Path(sweep_dir)
    path = d / "results.csv"
    if not path.is_file():
        raise OutputReadError(f"{path}: no results table (not a sweep folder?)")
    try:
        table = pd.read_csv(path)
    except (pd.errors.ParserError, pd.errors.EmptyDataError) as exc:
        raise OutputReadError(f"{path}: unreadable CSV ({exc})") from exc
    ok = table[table.get("status") == "ok"] if "status" in table else table
    if ok.empty:
        raise OutputReadError(f"{path}: no point finished ok; nothing to plot")
    keys = _swept_keys(d, table)
    x = size_key(ok, keys)
    present = [c for c in SWEEP_MOES if c in ok.columns and ok[c].notna().any()]
    if not present:
        raise OutputReadError(f"{path}: none of the measures {', '.join(SWEEP_MOES)} is there")
    # a measure that is 0 at every point gets a note, not a panel of flat lines
    zero = [c for c in present if bool((ok[c].fillna(0) == 0).all())]
    moes = [c for c in present if c not in zero] or present
    others = _independent([k for k in keys if k != x], ok)
    plt = _pyplot()
    fig, axes = _grid(len(moes), plt)
    from matplotlib import colormaps

    # colour by the first other key (the system, say), line style by the rest (platoons)
    first_values = list(dict.fromkeys(ok[others[0]].tolist())) if others else [None]
    rest = others[1:]
    rest_values = (list(dict.fromkeys(map(tuple, ok[rest].to_numpy().tolist()))) if rest else [()])
    cmap = colormaps["tab10" if len(first_values) <= 10 else "tab20"]
    styles = ("-", "--", ":", "-.")
    markers = ("o", "s", "^", "D", "v")
    groups = list(ok.groupby(others, sort=False, dropna=False)) if others else [((), ok)]
    for combo, rows in groups:
        combo = combo if isinstance(combo, tuple) else (combo,)
        label = ", ".join(f"{k}={v}" for k, v in zip(others, combo, strict=True)) or "all points"
        ci = first_values.index(combo[0]) if others else 0
        si = rest_values.index(tuple(combo[1:])) if rest else 0
        rows = rows.sort_values(x) if x else rows
        xs = rows[x].to_numpy() if x else np.arange(len(rows))
        for ax, moe in zip(axes, moes, strict=True):
            ax.plot(xs, rows[moe].to_numpy(dtype=float), marker=markers[si % len(markers)], ms=4,
                    lw=1.2, color=cmap(ci % cmap.N), linestyle=styles[si % len(styles)],
                    label=label)
    for ax, moe in zip(axes, moes, strict=True):
        ax.set_xlabel(x or "point")
        ax.set_ylabel(SWEEP_MOES[moe])
        ax.grid(True, alpha=0.3)
        if x and pd.api.types.is_integer_dtype(ok[x]):
            ax.xaxis.get_major_locator().set_params(integer=True)
    handles, labels = axes[0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="center left", bbox_to_anchor=(1.0, 0.5), fontsize=8,
               frameon=False, title=", ".join(others) if others else None, title_fontsize=8)
    name = (d.name or "sweep")
    note = f"; {', '.join(zero)}: 0 at every point" if zero and moes is not present else ""
    fig.tight_layout()
    fig.suptitle(f"sweep {name}: system measures against {x or 'point'}"
                 f" ({len(ok)} of {len(table)} points ok{note})", y=1.0, va="bottom")
    out = ensure_dir(Path(out_dir) if out_dir is not None else d / "plots", "plot folder")
    slug = (x or "point").replace(".", "_").replace("[", "").replace("]", "")
    return [save_png(fig, out / f"moe_vs_{slug}.png", tight=False)]


def _system_label(system: str, r: int) -> str:
    return f"CTG r={r}" if system == "ctg" else {"cs": "CS", "hybrid": "hybrid"}.get(system, system)


def plot_reproduction(comp: pd.DataFrame, out_dir: str | Path) -> dict[str, Path]:
    """One figure per paper table: ours beside the paper's against n; see the module."""
    from matplotlib.lines import Line2D

    plt = _pyplot()
    out = ensure_dir(Path(out_dir), "output folder")
    files: dict[str, Path] = {}
    need = {"table", "moe", "scenario", "system", "r", "n", "paper", "ours"}
    missing = need - set(comp.columns)
    if missing:
        raise OutputReadError(f"comparison table lacks {', '.join(sorted(missing))}")
    # the "Average" cells are not a size: drop them from an axis of n
    sized = comp.assign(n=pd.to_numeric(comp["n"], errors="coerce")).dropna(subset=["n"])
    for table_id, t in sized.groupby("table", sort=True):
        from sumo_platoon.studies.tables import TABLE_MOES, TABLE_TITLES

        order = list(TABLE_MOES.get(int(table_id), ()))
        # the paper's order of the measures, scenario by scenario
        panels = sorted(t.groupby(["scenario", "moe"], sort=True),
                        key=lambda item: (item[0][0], order.index(item[0][1])
                                          if item[0][1] in order else len(order), item[0][1]))
        fig, axes = _grid(len(panels), plt, width_in=3.6, height_in=2.8)
        systems = sorted({(s, int(r)) for s, r in zip(t["system"], t["r"], strict=True)},
                         key=lambda sr: (SYSTEM_ORDER.index(sr[0]) if sr[0] in SYSTEM_ORDER else 9, sr[1]))
        for ax, ((scen, moe), rows) in zip(axes, panels, strict=True):
            for system, r in systems:
                g = rows[(rows["system"] == system) & (rows["r"] == r)].sort_values("n")
                if g.empty:
                    continue
                color = SYSTEM_COLORS.get((system, r), "gray")
                ax.plot(g["n"], g["ours"], color=color, marker="o", ms=4, lw=1.4)
                ax.plot(g["n"], g["paper"], color=color, marker="o", ms=4, lw=1.0,
                        linestyle="--", markerfacecolor="white")
            ax.set_title(f"{scen}: {moe}", fontsize=9)
            ax.set_xlabel("n (vehicles)")
            ax.grid(True, alpha=0.3)
            ax.xaxis.get_major_locator().set_params(integer=True)
        handles = [Line2D([], [], color=SYSTEM_COLORS.get(sr, "gray"), lw=2,
                          label=_system_label(*sr)) for sr in systems]
        handles += [Line2D([], [], color="black", marker="o", lw=1.4, label="ours"),
                    Line2D([], [], color="black", marker="o", lw=1.0, linestyle="--",
                           markerfacecolor="white", label="paper")]
        fig.legend(handles=handles, loc="center left", bbox_to_anchor=(1.0, 0.5), fontsize=8,
                   frameon=False)
        platoons = sorted(set(t["platoons"])) if "platoons" in t else []
        title = TABLE_TITLES.get(int(table_id), f"Table {table_id}")
        fig.tight_layout()
        fig.suptitle(f"{title}: ours (solid) against the paper's (dashed)"
                     + (f", {platoons[0]} platoon(s)" if len(platoons) == 1 else ""),
                     y=1.0, va="bottom")
        name = f"study_table{table_id}.png"
        files[name] = save_png(fig, out / name, tight=False)
    return files
