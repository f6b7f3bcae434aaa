"""VT-Micro fuel and emission rates (Eq. 34; Ahn, Rakha, Trani and Van Aerde, 2002).

ln(MOE) = sum over i, j = 0..3 of e_ij * v^i * a^j with v in km/h and a in km/h/s; the L
coefficient set applies for a >= 0 (an acceleration of exactly zero is cruising: L), the M
set for a < 0. Fuel comes out in L/s, HC, CO, NOx and CO2 in mg/s. The coefficients are
shipped as ``sumo_platoon/data/vt_micro_coefficients.csv``.

The two sets disagree at a = 0 (at 90 km/h the M set's fuel is 2.1 % above the L set's,
CO 13 %, HC 16 %), so the regime of a cruising vehicle must not hang on rounding: an SI
acceleration below ``NUMERICAL_ZERO_ACCEL_MPS2`` in magnitude is taken as exactly zero
(cruising, L set). A platoon at equilibrium reports accelerations of +-1e-13 m/s^2 whose
sign is rounding noise; without the rule two FCDs equal to 4.5e-13 m (the same run on two
engine versions) gave fuel and emission totals up to 1.5e-4 apart, with it 4e-15.

Speed and acceleration are clamped to the envelope of the ORNL dynamometer data the model
was fitted on, in model units (``envelope``):

- speed 0 .. 120 km/h, acceleration -1.5 .. +3.7 m/s^2 (-5.4 .. +13.3 km/h/s), the box of
  the ORNL data (Ahn et al. 2002);
- and, because those light-duty vehicles could not accelerate at 3.7 m/s^2 at motorway
  speeds, a specific-power bound a * v <= 50 W/kg (a in m/s^2, v in m/s; a 1990s sedan's
  power at the wheels per kg), i.e. a <= 1.7 m/s^2 at 30 m/s. This bound is this
  project's choice, made from the model's own behaviour: at 110 km/h the L set's NOx is
  11 mg/s cruising, 110 mg/s at 6 km/h/s (inside the bound), 4.5e3 at 8 and 1.4e7 at
  10 km/h/s; at 120 km/h and 13.3 km/h/s it is 1.4e25 mg/s.

Outside the box the cubic terms run away on the braking side as well: at 50 km/h the M
set gives 6.8e-4 L/s at -6 km/h/s, 1.4e-3 at -9, 57 L/s at -20 and 2e12 L/s at
-30 km/h/s (SUMO's emergency braking is -9 m/s^2 = -32 km/h/s). A clamped sample is charged
at the envelope's edge; ``clamped_share`` tells how much of a run was. Every sanity value
of the design notes and every sample of the paper's profiles in the paper convention
(|a| <= 3.4 put in as km/h/s at "30 km/h") lie inside the envelope; in the physical
convention Scenario 2's -2.5 m/s^2 braking and Scenario 1's +-2.3 m/s^2 at 30 m/s do not.

Two conventions, by name:

- ``"physical"`` (default): speed in m/s and acceleration in m/s^2 are converted to km/h and
  km/h/s; the rates are integrated over time (rate * step) to litres and grams.
- ``"paper"``: the reading that reproduces the magnitudes and species ratios of the
  paper's Table 4 (docs/measures.md): speed in m/s and acceleration in m/s^2 put into the
  model as if they were km/h and km/h/s, and the per-step rates summed without
  multiplying by the step. Its totals have no physical unit ("rate-steps").
"""

from __future__ import annotations

from functools import lru_cache
from importlib import resources
from typing import Literal

import numpy as np

from sumo_platoon.errors import ParameterError

SPECIES: tuple[str, ...] = ("fuel", "HC", "CO", "NOx", "CO2")
RATE_UNITS: dict[str, str] = {"fuel": "L/s", "HC": "mg/s", "CO": "mg/s", "NOx": "mg/s", "CO2": "mg/s"}
VtMicroConvention = Literal["physical", "paper"]
VTMICRO_CONVENTIONS: tuple[str, ...] = ("physical", "paper")
SPEED_RANGE_KMH: tuple[float, float] = (0.0, 120.0)
ACCEL_RANGE_KMHPS: tuple[float, float] = (-1.5 * 3.6, 3.7 * 3.6)
MAX_SPECIFIC_POWER_W_PER_KG = 50.0
# a [km/h/s] * v [km/h] = 3.6^2 * a [m/s^2] * v [m/s]
_POWER_BOUND_KMH2PS = MAX_SPECIFIC_POWER_W_PER_KG * 3.6 * 3.6
_KMH_PER_MPS = 3.6
# below this |a| (m/s^2) an SI sample is rounding noise of a steady speed: cruising (L set)
NUMERICAL_ZERO_ACCEL_MPS2 = 1e-9
_SPECIES_BY_FILE_NAME = {s.lower(): s for s in SPECIES}


@lru_cache(maxsize=1)
def coefficients() -> dict[tuple[str, str], np.ndarray]:
    """{(species, "L" or "M"): 4x4 array e[speed_power, accel_power]}."""
    text = resources.files("sumo_platoon.data").joinpath("vt_micro_coefficients.csv").read_text()
    table: dict[tuple[str, str], np.ndarray] = {}
    lines = [ln for ln in text.splitlines() if ln.strip()]
    header = lines[0].split(",")
    idx = {name: k for k, name in enumerate(header)}
    for line in lines[1:]:
        cells = line.split(",")
        key = (_SPECIES_BY_FILE_NAME[cells[idx["species"]].lower()], cells[idx["regime"]])
        arr = table.setdefault(key, np.full((4, 4), np.nan))
        arr[int(cells[idx["speed_power"]]), int(cells[idx["accel_power"]])] = float(
            cells[idx["coefficient"]]
        )
    for key, arr in table.items():
        if np.isnan(arr).any():
            raise ParameterError(f"VT-Micro coefficients for {key} are incomplete")
    return table


def check_convention(convention: str) -> None:
    if convention not in VTMICRO_CONVENTIONS:
        raise ParameterError(
            f"VT-Micro convention {convention!r}: must be one of {', '.join(VTMICRO_CONVENTIONS)}"
        )


def _poly(e: np.ndarray, v: np.ndarray, a: np.ndarray) -> np.ndarray:
    """sum_ij e_ij v^i a^j, by Horner in a then in v: any shape, no (4, N) power stacks."""
    out = None
    for i in (3, 2, 1, 0):
        q = ((e[i, 3] * a + e[i, 2]) * a + e[i, 1]) * a + e[i, 0]
        out = q if out is None else out * v + q
    return out


def _log_rate(species: str, v: np.ndarray, a: np.ndarray) -> np.ndarray:
    """ln(rate) in model units, L set where a >= 0, M set where a < 0 (NaN a: NaN)."""
    table = coefficients()
    ln_l = _poly(table[(species, "L")], v, np.where(a >= 0, a, 0.0))
    ln_m = _poly(table[(species, "M")], v, np.where(a < 0, a, 0.0))
    return np.where(np.isnan(a), np.nan, np.where(a >= 0, ln_l, ln_m))


def envelope(speed_kmh: np.ndarray, accel_kmhps: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(speed, acceleration) in model units moved to the nearest point of the fitted envelope."""
    v = np.clip(np.asarray(speed_kmh, dtype=float), *SPEED_RANGE_KMH)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        a_max = np.minimum(ACCEL_RANGE_KMHPS[1], _POWER_BOUND_KMH2PS / v)  # v = 0: no bound
    a = np.clip(np.asarray(accel_kmhps, dtype=float), ACCEL_RANGE_KMHPS[0], a_max)
    return v, a


def clamped_share(speed_mps: np.ndarray, accel_mps2: np.ndarray, convention: str = "physical") -> float:
    """Share of the finite samples that lie outside the envelope (0 .. 1; NaN if none)."""
    check_convention(convention)
    factor = _KMH_PER_MPS if convention == "physical" else 1.0
    with np.errstate(over="ignore", invalid="ignore"):
        v = np.asarray(speed_mps, dtype=float).ravel() * factor
        a = np.asarray(accel_mps2, dtype=float).ravel() * factor
    ok = np.isfinite(v) & np.isfinite(a)
    if not ok.any():
        return float("nan")
    cv, ca = envelope(v[ok], a[ok])
    return float(np.mean((cv != v[ok]) | (ca != a[ok])))


def rate_from_model_units(species: str, speed_kmh: np.ndarray, accel_kmhps: np.ndarray,
                          clamp: bool = True) -> np.ndarray:
    """The model itself: rate (L/s or mg/s) at speed (km/h) and acceleration (km/h/s), both
    clamped to the fitted envelope unless ``clamp`` is False."""
    if species not in SPECIES:
        raise ParameterError(f"VT-Micro species {species!r}: must be one of {', '.join(SPECIES)}")
    v = np.asarray(speed_kmh, dtype=float)
    a = np.asarray(accel_kmhps, dtype=float)
    if clamp:
        v, a = envelope(v, a)
    v, a = np.broadcast_arrays(v, a)
    with np.errstate(over="ignore", invalid="ignore"):
        return np.exp(_log_rate(species, v, a))


def rates(speed_mps: np.ndarray, accel_mps2: np.ndarray, convention: str = "physical") -> dict[str, np.ndarray]:
    """Per-sample rates of every species for SI inputs, under ``convention``."""
    check_convention(convention)
    v, a = _model_units(speed_mps, accel_mps2, convention)
    return {s: rate_from_model_units(s, v, a) for s in SPECIES}


def totals(speed_mps: np.ndarray, accel_mps2: np.ndarray, step_s: float,
           convention: str = "physical") -> dict[str, float]:
    """Totals over the samples given (one vehicle or many).

    ``"physical"``: fuel in L, HC/CO/NOx/CO2 in g (rate * step summed; mg -> g).
    ``"paper"``: the plain sum of the per-step rates (the paper's Table 4 convention), the
    emission sums divided by 1000 like the physical mg -> g.
    NaN samples (a vehicle not yet in the network) are skipped.
    """
    if not (np.isfinite(step_s) and step_s > 0):
        raise ParameterError(f"step_s = {step_s!r}: must be finite and > 0")
    r = rates(speed_mps, accel_mps2, convention)
    out: dict[str, float] = {}
    for s, values in r.items():
        total = float(np.nansum(values))
        if convention == "physical":
            total *= step_s
        if s != "fuel":  # mg -> g; Table 4's emission columns are the mg/s sums / 1000 too
            total /= 1000.0
        out[s] = total
    return out


_CHUNK_SAMPLES = 1 << 20  # bounds the temporaries of the column passes to a few 8 MB arrays


def _model_units(speed_mps: np.ndarray, accel_mps2: np.ndarray, convention: str) -> tuple[np.ndarray, np.ndarray]:
    """SI samples in the convention's model units, rounding-noise accelerations as zero."""
    factor = _KMH_PER_MPS if convention == "physical" else 1.0
    accel = np.asarray(accel_mps2, dtype=float)
    accel = np.where(np.abs(accel) < NUMERICAL_ZERO_ACCEL_MPS2, 0.0, accel)  # NaN stays NaN
    with np.errstate(over="ignore", invalid="ignore"):
        return np.asarray(speed_mps, dtype=float) * factor, accel * factor


def _row_chunks(n_rows: int, n_cols: int) -> range:
    return range(0, n_rows, max(1, _CHUNK_SAMPLES // max(n_cols, 1)))


def totals_by_column(speed_mps: np.ndarray, accel_mps2: np.ndarray, step_s: float,
                     convention: str = "physical") -> dict[str, np.ndarray]:
    """``totals`` of every column of (time x vehicle) arrays at once: {species: (vehicles,)}.
    The columns' totals add up to the totals of the whole array."""
    check_convention(convention)
    if not (np.isfinite(step_s) and step_s > 0):
        raise ParameterError(f"step_s = {step_s!r}: must be finite and > 0")
    speed = np.atleast_2d(np.asarray(speed_mps, dtype=float))
    accel = np.atleast_2d(np.asarray(accel_mps2, dtype=float))
    out = {s: np.zeros(speed.shape[1]) for s in SPECIES}
    table = coefficients()
    rows = max(1, _CHUNK_SAMPLES // max(speed.shape[1], 1))
    for k in _row_chunks(*speed.shape):
        v, a = _model_units(speed[k:k + rows], accel[k:k + rows], convention)
        v, a = envelope(v, a)
        column = np.broadcast_to(np.arange(speed.shape[1]), v.shape)
        valid = ~np.isnan(v)  # NaN samples are skipped, as nansum did
        # each regime's polynomial only on its own samples: half the work of np.where
        for regime, in_regime in (("L", valid & (a >= 0)), ("M", valid & (a < 0))):
            v_r, a_r, col_r = v[in_regime], a[in_regime], column[in_regime]
            with np.errstate(over="ignore", invalid="ignore"):
                for s in SPECIES:
                    rate = np.exp(_poly(table[(s, regime)], v_r, a_r))
                    out[s] += np.bincount(col_r, weights=rate, minlength=speed.shape[1])
    for s in SPECIES:
        if convention == "physical":
            out[s] *= step_s
        if s != "fuel":
            out[s] /= 1000.0
    return out


def clamped_counts_by_column(speed_mps: np.ndarray, accel_mps2: np.ndarray,
                             convention: str = "physical") -> tuple[np.ndarray, np.ndarray]:
    """Per column of (time x vehicle) arrays: (samples outside the envelope, finite samples);
    ``clamped_share`` of a set of columns is the first summed over the second summed."""
    check_convention(convention)
    speed = np.atleast_2d(np.asarray(speed_mps, dtype=float))
    accel = np.atleast_2d(np.asarray(accel_mps2, dtype=float))
    clamped = np.zeros(speed.shape[1], dtype=np.int64)
    finite = np.zeros(speed.shape[1], dtype=np.int64)
    rows = max(1, _CHUNK_SAMPLES // max(speed.shape[1], 1))
    for k in _row_chunks(*speed.shape):
        v, a = _model_units(speed[k:k + rows], accel[k:k + rows], convention)
        ok = np.isfinite(v) & np.isfinite(a)
        with np.errstate(invalid="ignore"):
            cv, ca = envelope(v, a)
        clamped += np.count_nonzero(ok & ((cv != v) | (ca != a)), axis=0)
        finite += np.count_nonzero(ok, axis=0)
    return clamped, finite
