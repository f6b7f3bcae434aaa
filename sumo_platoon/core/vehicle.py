"""The third-order vehicle model (Eq. 1-3), discretised on the simulation step.

Within one step of length dt the realised acceleration is held constant: the command
u[k], computed from the state at t_k, drives the actuation lag to

    a[k+1] = alpha * a[k] + (1 - alpha) * u[k]

and the vehicle then moves through the step with a[k+1]:

    v[k+1] = v[k] + a[k+1] * dt
    x[k+1] = x[k] + (v[k] + v[k+1]) / 2 * dt      ("ballistic", exact for constant a)
    x[k+1] = x[k] + v[k+1] * dt                    ("euler", SUMO's default)

The two position rules are SUMO's two step methods, so that setting SUMO's speed to v[k+1]
moves a SUMO vehicle exactly as this model moves it. ``alpha`` is exp(-dt/phi) for the
exact zero-order-hold solution of the first-order lag ("zoh") or 1 - dt/phi for forward
Euler ("euler"). The sensed acceleration (v[k] - v[k-1]) / dt, which is what SUMO reports,
is then exactly a[k].
"""

from __future__ import annotations

import math
from typing import Literal

import numpy as np

from sumo_platoon.errors import ParameterError

LagMethod = Literal["zoh", "euler"]
StepMethod = Literal["ballistic", "euler"]
LAG_METHODS: tuple[str, ...] = ("zoh", "euler")
STEP_METHODS: tuple[str, ...] = ("ballistic", "euler")


def lag_factor(actuation_lag_s: np.ndarray | float, step_s: float, method: LagMethod = "zoh"):
    """alpha of a[k+1] = alpha a[k] + (1 - alpha) u[k] for the lag phi on step dt."""
    lag = np.asarray(actuation_lag_s, dtype=float)
    if step_s <= 0 or not math.isfinite(step_s):
        raise ParameterError(f"step_s = {step_s!r}: must be finite and > 0")
    if np.any(lag <= 0):
        raise ParameterError("actuation lag phi must be > 0")
    if method == "zoh":
        return np.exp(-step_s / lag)
    if method == "euler":
        if np.any(step_s > lag):
            raise ParameterError(
                f"forward-Euler lag with step {step_s} s > phi is unstable; use lag_method 'zoh'"
            )
        return 1.0 - step_s / lag
    raise ParameterError(f"lag_method {method!r}: must be one of {', '.join(LAG_METHODS)}")


def next_position_m(
    pos_m: np.ndarray,
    speed_old_mps: np.ndarray,
    speed_new_mps: np.ndarray,
    step_s: float,
    step_method: StepMethod = "ballistic",
    out: np.ndarray | None = None,
) -> np.ndarray:
    """x[k+1] (into ``out`` when given, which may not be ``pos_m``'s or a speed's memory)."""
    if out is None:
        out = np.empty_like(pos_m, dtype=float)
    if step_method == "ballistic":
        # (v + v') * (dt / 2): bit-identical to (v + v') / 2 * dt, halving being exact
        np.add(speed_old_mps, speed_new_mps, out=out)
        out *= 0.5 * step_s
    elif step_method == "euler":
        np.multiply(speed_new_mps, step_s, out=out)
    else:
        raise ParameterError(
            f"step_method {step_method!r}: must be one of {', '.join(STEP_METHODS)}")
    out += pos_m
    return out
