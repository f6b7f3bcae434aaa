"""Dampening ratio DR (Eq. 33): ||a_n||_2 / ||a_0||_2.

The paper writes the ratio of the h2 norms of the Laplace transforms; by Parseval these
equal the time-domain L2 norms, sqrt(integral a(t)^2 dt). With samples on a common step the
step cancels, so DR = sqrt(sum a_n[k]^2) / sqrt(sum a_0[k]^2) over the samples where both
are finite. DR < 1: the last vehicle's acceleration is attenuated relative to vehicle 0.
An exogenous vehicle that never accelerates gives NaN: no disturbance, nothing to dampen.
"Never" means every |a_0| <= ``NO_DISTURBANCE_MPS2`` = 1e-6 m/s^2: at constant speed SUMO's
accelerations are rounding noise (about 1e-13 m/s^2 at 30 m/s: an ulp of the speed over the
step), and the ratio of two noises (0.92 in one run) is no dampening ratio; 1e-6 is also the
resolution of an XML output at --precision 6. A real disturbance is many orders larger.
"""

from __future__ import annotations

import numpy as np

from sumo_platoon.errors import ParameterError

NO_DISTURBANCE_MPS2 = 1e-6


def l2_norm(signal: np.ndarray, step_s: float = 1.0) -> float:
    """sqrt(sum x^2 * step) of the finite samples of ``signal``."""
    x = np.asarray(signal, dtype=float).ravel()
    x = x[np.isfinite(x)]
    return float(np.sqrt(np.sum(x * x) * step_s))


def dampening_ratio(accel_last_mps2: np.ndarray, accel_exogenous_mps2: np.ndarray) -> float:
    """DR of the last vehicle's acceleration series against vehicle 0's, same time steps."""
    a_n = np.asarray(accel_last_mps2, dtype=float).ravel()
    a_0 = np.asarray(accel_exogenous_mps2, dtype=float).ravel()
    if a_n.shape != a_0.shape:
        raise ParameterError(
            f"dampening ratio: series of different lengths ({a_n.size} and {a_0.size} samples)"
        )
    both = np.isfinite(a_n) & np.isfinite(a_0)
    # scale before squaring so that huge finite inputs do not overflow to inf/inf
    scale = max(float(np.max(np.abs(a_0[both]), initial=0.0)),
                float(np.max(np.abs(a_n[both]), initial=0.0)))
    if float(np.max(np.abs(a_0[both]), initial=0.0)) <= NO_DISTURBANCE_MPS2:
        return float("nan")  # no disturbance (rounding noise at most): nothing to dampen
    if scale == 0.0:
        return float("nan")
    denom = l2_norm(a_0[both] / scale)
    if denom == 0.0:
        return float("nan")
    return l2_norm(a_n[both] / scale) / denom
