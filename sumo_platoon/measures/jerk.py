"""Maximum jerk J_max (Eq. 37) in m/s^3.

da/dt is the forward difference of the acceleration series over the step,
(a[k+1] - a[k]) / step; J_max is the largest magnitude over the run. SUMO reports the
acceleration of a step as (v[k] - v[k-1]) / step, so this is the second difference of the
speeds. With fewer than two finite samples there is no difference to take: NaN.
"""

from __future__ import annotations

import numpy as np

from sumo_platoon.errors import ParameterError

JERK_READINGS = ("difference", "lag")


def lag_jerk_factor(actuation_lag_s: float, step_s: float, lag_method: str) -> float:
    """What turns a step's difference (a[k+1] - a[k]) / dt into the jerk of Eq. 3 at the
    start of the step, (u[k] - a[k]) / phi (the "lag" reading: the continuous model's own
    jerk, Table 6's reading). a[k+1] - a[k] = (1 - alpha)(u - a), so the factor is
    dt / (phi (1 - alpha)): 1 for the Euler lag (alpha = 1 - dt/phi), and
    (dt/phi) / (1 - exp(-dt/phi)) = 1.1033 for the ZOH lag at dt = 0.1 s, phi = 0.5 s."""
    from sumo_platoon.core.vehicle import lag_factor

    alpha = float(lag_factor(actuation_lag_s, step_s, lag_method))  # type: ignore[arg-type]
    return step_s / (actuation_lag_s * (1.0 - alpha))


def jerk_mps3(accel_mps2: np.ndarray, step_s: float) -> np.ndarray:
    """Forward-difference jerk series (one shorter than the input)."""
    if not (np.isfinite(step_s) and step_s > 0):
        raise ParameterError(f"step_s = {step_s!r}: must be finite and > 0")
    a = np.asarray(accel_mps2, dtype=float).ravel()
    with np.errstate(over="ignore", invalid="ignore"):
        return np.diff(a) / step_s


def max_jerk_mps3(accel_mps2: np.ndarray, step_s: float) -> float:
    """J_max = max |da/dt| over the finite differences; NaN with fewer than 2 samples."""
    j = jerk_mps3(accel_mps2, step_s)
    j = np.abs(j[~np.isnan(j)])  # an overflowing difference stays inf
    if j.size == 0:
        return float("nan")
    return float(j.max())


def max_jerk_by_column_mps3(accel_mps2: np.ndarray, step_s: float) -> np.ndarray:
    """``max_jerk_mps3`` of every column of a (time x vehicle) array, the NaN samples of a
    column dropped first (a vehicle outside the network), all columns in one pass."""
    if not (np.isfinite(step_s) and step_s > 0):
        raise ParameterError(f"step_s = {step_s!r}: must be finite and > 0")
    a = np.asarray(accel_mps2, dtype=float)
    out = np.full(a.shape[1], np.nan)
    by_vehicle = np.ascontiguousarray(a.T)  # each vehicle's samples in time order, one after another
    ok = ~np.isnan(by_vehicle)
    values = by_vehicle[ok]
    owner = np.nonzero(ok)[0]
    if values.size < 2:
        return out
    with np.errstate(over="ignore", invalid="ignore"):
        j = np.abs(np.diff(values) / step_s)
    same = (owner[1:] == owner[:-1]) & ~np.isnan(j)  # no difference across two vehicles
    j, owner = j[same], owner[1:][same]
    if j.size == 0:
        return out
    starts = np.flatnonzero(np.r_[True, owner[1:] != owner[:-1]])  # owner is sorted
    out[owner[starts]] = np.maximum.reduceat(j, starts)
    return out
