"""Axis scales that one spike does not set: the bulk of the data decides, the rest is marked.

A spacing error of 145 m while a CAV waits at a red light, or a human driver's braking
spike, would otherwise flatten every other line to the zero line. ``robust_limits`` takes
the ``PERCENTILE``-th percentiles of the finite values (both tails), widened a little;
when the whole range is more than ``SPREAD`` times that, the axis is clipped to them, the
times where some line leaves the axis are marked on its edge (triangles), and a note in
the panel says how much was cut and the extremes. Pure where it can be: the limits are a
function of the values, tested without drawing.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

PERCENTILE = 99.0
SPREAD = 1.5  # the full range past this many times the robust one: clip
PAD = 0.08  # of the robust range, on each side


@dataclass(frozen=True)
class Limits:
    low: float
    high: float
    clipped: bool  # the data go beyond (low, high)
    share_beyond: float  # of the finite values
    data_min: float
    data_max: float


def robust_limits(values, percentile: float = PERCENTILE, spread: float = SPREAD) -> Limits | None:
    """The y-limits for ``values`` (any shape, NaN ignored); None when there are none."""
    v = np.asarray(values, dtype=float).ravel()
    v = v[np.isfinite(v)]
    if v.size == 0:
        return None
    lo_p, hi_p = np.percentile(v, [100.0 - percentile, percentile])
    vmin, vmax = float(v.min()), float(v.max())
    pad = PAD * (hi_p - lo_p) or max(abs(hi_p), 1.0) * PAD
    low, high = float(lo_p - pad), float(hi_p + pad)
    if vmax - vmin <= spread * (high - low):  # nothing stands out: show everything
        span_pad = PAD * (vmax - vmin) or max(abs(vmax), 1.0) * PAD
        return Limits(vmin - span_pad, vmax + span_pad, False, 0.0, vmin, vmax)
    beyond = float(np.count_nonzero((v < low) | (v > high))) / v.size
    return Limits(low, high, True, beyond, vmin, vmax)


def apply_robust_scale(ax, frame: pd.DataFrame, unit: str) -> Limits | None:
    """Set ``ax``'s y-limits from ``frame`` (time index, one column per vehicle); mark what
    lies beyond on the axis edges and say so in the panel."""
    lim = robust_limits(frame.to_numpy(dtype=float))
    if lim is None:
        return None
    ax.set_ylim(lim.low, lim.high)
    if not lim.clipped:
        return lim
    values = frame.to_numpy(dtype=float)
    t = frame.index.to_numpy(dtype=float)
    with np.errstate(invalid="ignore"):
        above = t[(values > lim.high).any(axis=1)]
        below = t[(values < lim.low).any(axis=1)]
    for times, y, marker in ((above, lim.high, "^"), (below, lim.low, "v")):
        if times.size:
            ax.scatter(times, np.full(times.size, y), marker=marker, s=14, color="crimson",
                       clip_on=False, zorder=5, linewidths=0)
    ax.text(0.995, 0.97, f"axis clipped to the {100 - PERCENTILE:g}-{PERCENTILE:g}th "
            f"percentiles: {lim.share_beyond:.1%} of samples beyond (min {lim.data_min:.3g}, "
            f"max {lim.data_max:.3g} {unit}), marked \u25b2\u25bc", transform=ax.transAxes,
            ha="right", va="top", fontsize=7, color="crimson",
            bbox={"facecolor": "white", "alpha": 0.8, "edgecolor": "none", "pad": 1.5})
    return lim
