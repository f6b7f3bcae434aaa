"""Traffic outflow Q (Eq. 32), in veh/s, from passing times at a measurement position.

Eq. 32 reads Q = n / (t_n - t_1) but does not say which vehicle's passing opens the
interval. The readings offered by name, with t_0 the passing of the exogenous vehicle 0
and t_1 .. t_n those of the platoon members 1..n:

- ``"exogenous"`` (default): n / (t_n - t_0), n members over the interval opened by
  vehicle 0. This is the reading that reproduces Table 2 (docs/measures.md): at
  equilibrium it equals n / sum of the n time headways behind vehicle 0, and gives the
  hybrid platoon's rise 1.28 -> 1.74 veh/s (n = 4 -> 10) and the CS platoon's flat 2.31.
- ``"paper"``: n / (t_n - t_1), the formula as printed (n vehicles over n - 1 headways).
- ``"gaps"``: (n - 1) / (t_n - t_1), headways of the members only.
- ``"inclusive"``: (n + 1) / (t_n - t_0), vehicle 0 counted as well.

A result that cannot be formed (a vehicle the reading needs did not pass, so its time is
NaN; or an interval <= 0, e.g. n = 1 under "paper") is NaN, never an exception: a run in
which the platoon did not reach the detector has no outflow.
"""

from __future__ import annotations

import math
from typing import Literal

import numpy as np

from sumo_platoon.errors import ParameterError

OutflowReading = Literal["exogenous", "paper", "gaps", "inclusive"]
OUTFLOW_READINGS: tuple[str, ...] = ("exogenous", "paper", "gaps", "inclusive")
DEFAULT_OUTFLOW_READING: OutflowReading = "exogenous"


def check_reading(reading: str) -> None:
    if reading not in OUTFLOW_READINGS:
        raise ParameterError(
            f"outflow reading {reading!r}: must be one of {', '.join(OUTFLOW_READINGS)}"
        )


def outflow_vehps(passing_times_s: np.ndarray, reading: str = DEFAULT_OUTFLOW_READING) -> float:
    """Q in veh/s from ``passing_times_s`` = [t_0, t_1, ..., t_n] (vehicle 0 first).

    ``t_n`` is the last member's passing (the last entry), whatever the order of passings.
    """
    check_reading(reading)
    t = np.asarray(passing_times_s, dtype=float).ravel()
    n = t.size - 1  # platoon members
    if n < 1:
        return float("nan")
    if reading == "exogenous":
        count, start = n, t[0]
    elif reading == "paper":
        count, start = n, t[1]
    elif reading == "gaps":
        count, start = n - 1, t[1]
    else:
        count, start = n + 1, t[0]
    # Python floats: a span past the largest double is inf (then NaN below), not a warning
    interval = float(t[-1]) - float(start)
    if not np.isfinite(interval) or interval <= 0 or count <= 0:
        return float("nan")
    return float(count / interval)


def equilibrium_outflow_vehps(
    headways_s: np.ndarray, reading: str = DEFAULT_OUTFLOW_READING
) -> float:
    """Q of a platoon passing at equilibrium, from its time headways.

    ``headways_s[i-1]`` = t_i - t_{i-1}, the front-to-front spacing of member i divided by
    the common speed. Used to test the readings against Table 2.
    """
    h = np.asarray(headways_s, dtype=float).ravel()
    return outflow_vehps(np.concatenate([[0.0], np.cumsum(h)]), reading)


PASSING_READINGS = ("interpolated", "step")


def check_passing(reading: str) -> None:
    if reading not in PASSING_READINGS:
        raise ParameterError(
            f"passing-time reading {reading!r}: must be one of {', '.join(PASSING_READINGS)}")


def quantised_rigid_outflow_vehps(n: int, spacing_m: float, speed_mps: float,
                                  step_s: float) -> float:
    """Q of a rigid platoon (front-to-front ``spacing_m``) passing at ``speed_mps`` when each
    passing is read on the step grid and vehicle 0 passes just after a step:
    n / (floor(n s / (v dt)) dt). The closed form behind Table 2's Scenario 2 CS column
    (s = L + d = 10 m, v = 30 m/s, dt = 0.1 s: 3.08, 3.12, 3.00, 3.04, 3.08, 3.00, 3.03)."""
    steps = math.floor(n * spacing_m / (speed_mps * step_s) + 1e-9)
    return n / (steps * step_s)


def crossing_times_s(time_s: np.ndarray, position_m: np.ndarray, at_m: float,
                     reading: str = "interpolated") -> float:
    """First time the (front-bumper) position of one vehicle reaches ``at_m``.

    ``interpolated``: linear interpolation between the two samples around the crossing;
    ``step``: the first sample at or beyond ``at_m`` (the passing on the step grid, what a
    simulator logging once per step sees). NaN if the vehicle never reaches it or is already
    beyond it at its first sample.
    """
    check_passing(reading)
    t = np.asarray(time_s, dtype=float)
    x = np.asarray(position_m, dtype=float)
    ok = np.isfinite(t) & np.isfinite(x)
    t, x = t[ok], x[ok]
    if t.size == 0:
        return float("nan")
    order = np.argsort(t, kind="stable")
    t, x = t[order], x[order]
    beyond = np.flatnonzero(x >= at_m)
    if beyond.size == 0:
        return float("nan")
    k = int(beyond[0])
    if k == 0:  # already beyond at its first sample: it did not pass during the run
        return float(t[0]) if x[0] == at_m else float("nan")
    dx = x[k] - x[k - 1]
    if dx <= 0 or reading == "step":
        return float(t[k])
    return float(t[k - 1] + (at_m - x[k - 1]) / dx * (t[k] - t[k - 1]))
