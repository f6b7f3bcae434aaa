"""The stability checks of section 4, each returning a ``CheckResult``.

Frequency-domain checks evaluate a margin m(w) (positive = the condition holds at w) on a
``FrequencyGrid`` and report its minimum, refined around the worst grid point. A condition
holds when that minimum is >= -TOLERANCE (1e-12). The tolerance only absorbs rounding
(the ratios are accurate to about 1e-15 on the grid): every ratio of section 4 tends to
its DC value 1 as w -> 0, so margins there shrink like w^2 or w^4 (5.8e-7 for Eq. 18 and
1.8e-10 of excess for |a_5/a_1| at w = 1e-3 rad/s) and a larger tolerance would hide a
real low-frequency violation. Algebraic checks (Prop. 1, Prop. 2,
Definition 1) report no frequency, and their margin is the smallest slack of their
inequalities (Definition 1: minus the largest real part of any pole); they hold only when
it is > 0 (a zero slack is marginal stability, which the propositions exclude).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from sumo_platoon.errors import ParameterError
from sumo_platoon.params import PlatoonParams
from sumo_platoon.stability import local
from sumo_platoon.stability import transfer as tf
from sumo_platoon.stability.grid import DEFAULT_GRID, FrequencyGrid, worst_point
from sumo_platoon.stability.platoon import position_ratios, spacing_error_ratios

TOLERANCE = 1e-12


@dataclass(frozen=True)
class CheckResult:
    """One condition checked for one platoon.

    ``holds`` is False when the check does not apply (``applicable`` False); use
    ``status`` ("holds", "fails", "n/a") to tell the two apart.
    """

    name: str
    equation: str
    applicable: bool
    holds: bool
    worst_frequency_rad_s: float | None
    margin: float | None
    description: str
    value: float | None = None  # the checked quantity at the worst point (e.g. max |B/A|)
    failing_band_rad_s: tuple[float, float] | None = None
    note: str = ""
    # deepest interior local minimum of the margin (see grid.WorstPoint), frequency checks only
    interior_frequency_rad_s: float | None = None
    interior_margin: float | None = None

    def __post_init__(self) -> None:
        if not self.name or not self.equation:
            raise ParameterError("CheckResult needs a name and an equation")
        if not self.applicable and (self.holds or self.margin is not None):
            raise ParameterError(f"CheckResult {self.name}: a check that does not apply cannot hold")
        if self.applicable and self.margin is None:
            raise ParameterError(f"CheckResult {self.name}: an applicable check needs a margin")
        if self.applicable and not math.isnan(self.margin):
            # algebraic checks (no frequency) are strict: a zero slack is a pole on the
            # imaginary axis, not asymptotic stability; frequency checks allow the rounding
            holds = (self.margin > 0 if self.worst_frequency_rad_s is None
                     else self.margin >= -TOLERANCE)
            if self.holds != holds:
                raise ParameterError(f"CheckResult {self.name}: holds disagrees with margin {self.margin}")

    @property
    def status(self) -> str:
        if not self.applicable:
            return "n/a"
        return "holds" if self.holds else "fails"


def _not_applicable(name: str, equation: str, description: str, reason: str) -> CheckResult:
    return CheckResult(name, equation, False, False, None, None, description, note=reason)


def _frequency_check(name: str, equation: str, description: str, margin_fn, value_fn,
                     grid: FrequencyGrid, note: str = "") -> CheckResult:
    wp = worst_point(margin_fn, grid, TOLERANCE)
    value = float(value_fn(np.array([wp.frequency_rad_s]))[0])
    return CheckResult(name, equation, True, bool(wp.margin >= -TOLERANCE), wp.frequency_rad_s,
                       wp.margin, description, value, wp.failing_band_rad_s, note,
                       wp.interior_frequency_rad_s, wp.interior_margin)


# --- local stability -------------------------------------------------------------------

def prop1_local_cs(params: PlatoonParams) -> CheckResult:
    name, eq = "prop1_local_cs", "Eq. 11"
    desc = "Prop. 1 (Eq. 11): CS followers locally stable on spacing error (Routh-Hurwitz on A(z))"
    if all(params.member_law(i).law != "cs" for i in range(1, params.size + 1)):
        return _not_applicable(name, eq, desc, "no vehicle runs the CS law")
    slacks = local.prop1_slacks(params.cs, params.vehicle.actuation_lag_s)
    margin = min(slacks)
    return CheckResult(name, eq, True, margin > 0, None, margin, desc,
                       note="smallest slack of the three inequalities")


def prop2_local_ctg(params: PlatoonParams) -> CheckResult:
    name, eq = "prop2_local_ctg", "Eq. 12"
    desc = "Prop. 2 (Eq. 12, k_p = k_s): vehicle 1 (CTG) locally stable on acceleration"
    if params.member_law(1).law != "ctg":
        return _not_applicable(name, eq, desc, "no vehicle runs the single-predecessor CTG law")
    slacks = local.prop2_slacks(params.ctg, params.vehicle.actuation_lag_s, params.member_law(1).time_gap_s)
    margin = min(slacks)
    note = "smallest slack of the four inequalities"
    if params.system == "ctg" and params.size >= 2 and params.predecessors >= 2:
        note += "; covers vehicle 1 only, Definition 1 covers the multi-predecessor members"
    return CheckResult(name, eq, True, margin > 0, None, margin, desc, note=note)


def definition1_eigenvalues(params: PlatoonParams) -> CheckResult:
    name, eq = "definition1_eigenvalues", "Def. 1"
    desc = "Definition 1: every member's closed-loop poles (eigenvalues of its state matrix) have Re < 0"
    by_vehicle = local.max_real_part_by_vehicle(params)
    worst = max(by_vehicle, key=by_vehicle.get)
    margin = -by_vehicle[worst]
    return CheckResult(name, eq, True, margin > 0, None, margin, desc, value=by_vehicle[worst],
                       note=f"largest real part {by_vehicle[worst]:.4g} 1/s at vehicle {worst}")


# --- string stability on spacing error -------------------------------------------------

def prop3_spacing_error(params: PlatoonParams, grid: FrequencyGrid = DEFAULT_GRID) -> CheckResult:
    name, eq = "prop3_spacing_error", "Eq. 14"
    desc = "Prop. 3 (Eq. 14): |B/A| <= 1 for all w > 0 (string stable on spacing error)"
    least = {"hybrid": 3, "cs": 2}.get(params.system)
    if least is None:
        return _not_applicable(name, eq, desc, "Eq. 14 is a condition on the CS law")
    if params.size < least:
        return _not_applicable(name, eq, desc, "fewer than two consecutive CS spacing errors")
    phi = params.vehicle.actuation_lag_s

    def ratio(w):
        return np.abs(tf.spacing_error_ratio(w, params.cs, phi))

    return _frequency_check(name, eq, desc, lambda w: 1.0 - ratio(w), ratio, grid)


def definition2_exact(params: PlatoonParams, grid: FrequencyGrid = DEFAULT_GRID) -> CheckResult:
    name, eq = "definition2_exact", "Eq. 13"
    desc = "Definition 2 (Eq. 13), exact: max_i |Delta s_i/Delta s_{i-1}| <= 1 from the delayed platoon"
    if params.size < 2:
        return _not_applicable(name, eq, desc, "a single vehicle has no pair of spacing errors")
    if params.system == "ctg" and params.predecessors > 1:
        # the law drives the sum of r spacing errors to zero, not the error to the
        # predecessor alone, so the per-gap ratio of Eq. 13 says little about it
        return _not_applicable(name, eq, desc, "multiple-predecessor CTG law: no single spacing error")

    def ratio(w):
        return np.max(np.abs(spacing_error_ratios(params, w)), axis=0)

    return _frequency_check(name, eq, desc, lambda w: 1.0 - ratio(w), ratio, grid,
                            note="i = 2..n, CTG errors include the time-gap term")


# --- string stability on acceleration ---------------------------------------------------

def _eq18_parts(params: PlatoonParams, w: np.ndarray):
    phi, h = params.vehicle.actuation_lag_s, params.ctg.time_gap_s
    lhs = np.abs(tf.ctg_characteristic(w, params.ctg, phi, h)
                 / tf.controller_k(w, params.ctg, params.exogenous_acceleration_known))
    a = np.abs(tf.cs_a(w, params.cs, phi))
    b = np.abs(tf.cs_b(w, params.cs))
    c = np.abs(tf.cs_c(w, params.cs))
    return lhs, a - b, c


def _eq18_margin(params: PlatoonParams, w: np.ndarray) -> np.ndarray:
    lhs, gap, c = _eq18_parts(params, w)
    # with |A| <= |B| the bound |C|/(|A| - |B|) is infinite or negative: Eq. 18 fails there
    bound = np.maximum(c / np.where(gap > 0, gap, 1.0), 1.0)
    return np.where(gap > 0, lhs - bound, -np.inf)


def prop4_ex_head_to_tail(params: PlatoonParams, grid: FrequencyGrid = DEFAULT_GRID) -> CheckResult:
    name, eq = "prop4_ex_head_to_tail", "Eq. 18"
    desc = ("Prop. 4 (Eq. 18): |(1+GK+GFh)/(GK)| >= max(|C|/(|A|-|B|), 1) for all w > 0 "
            "(ex-head-to-tail string stable)")
    if params.system != "hybrid" or params.size < 2:
        return _not_applicable(name, eq, desc, "Eq. 18 is for a hybrid platoon with followers")
    note = "" if params.exogenous_acceleration_known else "GK numerator without k_a (a_0 unknown)"
    result = _frequency_check(name, eq, desc, lambda w: _eq18_margin(params, w),
                              lambda w: _eq18_parts(params, w)[0], grid, note)
    if result.margin is not None and not math.isfinite(result.margin):
        w = grid.frequencies_rad_s()
        gap = _eq18_parts(params, w)[1]
        k = int(np.argmin(gap))
        note = (note + "; " if note else "") + f"|A| <= |B| (worst |A|-|B| = {gap[k]:.4g})"
        result = CheckResult(name, eq, True, False, float(w[k]), -math.inf, desc, result.value,
                             result.failing_band_rad_s, note)  # no interior point: no bound there
    return result


def prop5_hybrid(params: PlatoonParams, grid: FrequencyGrid = DEFAULT_GRID) -> CheckResult:
    name, eq = "prop5_hybrid", "Eq. 14 + 18"
    desc = "Prop. 5 (Eq. 14 and 18): hybrid string stable (Definition 6)"
    if params.system != "hybrid" or params.size < 2:
        return _not_applicable(name, eq, desc, "Prop. 5 is for a hybrid platoon with followers")
    parts = [prop4_ex_head_to_tail(params, grid), prop3_spacing_error(params, grid)]
    parts = [p for p in parts if p.applicable]
    binding = min(parts, key=lambda p: p.margin)
    holds = all(p.holds for p in parts)
    return CheckResult(name, eq, True, holds, binding.worst_frequency_rad_s, binding.margin, desc,
                       binding.value, binding.failing_band_rad_s,
                       note=f"binding: {binding.equation}",
                       interior_frequency_rad_s=binding.interior_frequency_rad_s,
                       interior_margin=binding.interior_margin)


def definition4_head_to_tail(params: PlatoonParams, grid: FrequencyGrid = DEFAULT_GRID) -> CheckResult:
    name, eq = "definition4_head_to_tail", "Eq. 16"
    desc = "Definition 4 (Eq. 16): |a_n/a_1| <= 1 for all w > 0 (head-to-tail string stable)"
    if params.size < 2:
        return _not_applicable(name, eq, desc, "a single vehicle has no tail behind vehicle 1")

    def ratio(w):
        t = position_ratios(params, w)
        return np.abs(t[-1] / t[1])

    return _frequency_check(name, eq, desc, lambda w: 1.0 - ratio(w), ratio, grid)


def definition5_exact(params: PlatoonParams, grid: FrequencyGrid = DEFAULT_GRID) -> CheckResult:
    name, eq = "definition5_exact", "Eq. 17"
    desc = "Definition 5 (Eq. 17), exact: |a_n/a_0| <= 1 for all w > 0 from the delayed platoon"

    def ratio(w):
        return np.abs(position_ratios(params, w)[-1])

    return _frequency_check(name, eq, desc, lambda w: 1.0 - ratio(w), ratio, grid)


ALL_CHECKS = (
    prop1_local_cs, prop2_local_ctg, definition1_eigenvalues, prop3_spacing_error,
    definition2_exact, prop4_ex_head_to_tail, prop5_hybrid, definition4_head_to_tail,
    definition5_exact,
)
FREQUENCY_CHECKS = frozenset({
    prop3_spacing_error, definition2_exact, prop4_ex_head_to_tail, prop5_hybrid,
    definition4_head_to_tail, definition5_exact,
})
