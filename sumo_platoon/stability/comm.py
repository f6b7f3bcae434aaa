"""Stability under imperfect communication: the degraded (sensor-only) mode and a delay margin.

Two questions the section-4 checks do not answer:

1. **Degraded mode.** A follower that has lost its messages runs the paper's CTG law (Eq. 6)
   on its predecessor without the communicated acceleration (the k_a term acts on its own
   acceleration only). Its ratio is a_i/a_{i-1} = K0(z) e^{-g z} / D(z) with
   K0 = k_v z + k_s and D = phi z^3 + (1 + k_a) z^2 + (k_v + h k_s) z + k_s
   (``transfer.leader_ratio`` with ``accel_known=False``). The look-up delay is a pure
   factor (own states are current), so |a_i/a_{i-1}| and hence the smallest string-stable
   time gap do not depend on the sensor delay. With x = w^2,
   |D|^2 - |K0|^2 = x [A + B x + phi^2 x^2], A = c^2 - k_v^2 - 2 k_s (1 + k_a),
   B = (1 + k_a)^2 - 2 phi c, c = k_v + h k_s, which gives a closed form
   (``sensor_only_gap_closed_form_s``) the numerical search is tested against.

2. **Delay margin.** Positions and speeds of the predecessor are sensed (radar, at the
   planned delay g); its acceleration and everything about a non-adjacent leader or a
   j >= 2 predecessor are communicated. A constant extra message age x on the communicated
   look-ups puts e^{-x z} on exactly those terms, so the delays no longer collect into one
   factor per vehicle and |T_i| depends on x. Eq. 14 and Eq. 18 generalise exactly (the
   derivation of Eq. 14 cancels the leader terms because sigma_i - sigma_{i-1} = g, which
   the extra age leaves intact): B_x = z^2 e^{-x z} + (q1 + lam) z + q1 lam,
   K_x = k_a z^2 e^{-x z} + k_v z + k_s, |C_x| = |C|. The margin is the largest x for
   which the condition holds for every age in [0, x] (scan, then bisection).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from sumo_platoon.errors import ParameterError
from sumo_platoon.params import CTGGains, MemberLaw, PlatoonParams
from sumo_platoon.stability import transfer as tf
from sumo_platoon.stability.checks import TOLERANCE
from sumo_platoon.stability.grid import DEFAULT_GRID, FrequencyGrid, worst_point
from sumo_platoon.stability.platoon import Term, VehicleLaw

# --- the degraded mode ---------------------------------------------------------------


def sensor_only_ratio(w_rad_s, gains: CTGGains, actuation_lag_s: float, time_gap_s: float) -> np.ndarray:
    """|a_i/a_{i-1}| of the sensor-only CTG law (Eq. 6 without the predecessor's a)."""
    return np.abs(tf.leader_ratio(w_rad_s, gains, actuation_lag_s, time_gap_s, accel_known=False))


def sensor_only_margin(gains: CTGGains, actuation_lag_s: float, time_gap_s: float,
                       grid: FrequencyGrid = DEFAULT_GRID) -> float:
    """min over w of 1 - |a_i/a_{i-1}| (>= -TOLERANCE: string stable)."""
    return _smallest(lambda w: 1.0 - sensor_only_ratio(w, gains, actuation_lag_s, time_gap_s), grid)


def _smallest(margin_fn, grid: FrequencyGrid) -> float:
    """The global minimum, or the refined interior one if lower: the global worst grid
    point of a condition that nearly holds is often the DC end, and a narrow interior band
    between grid points is only found by refining around the interior minimum."""
    wp = worst_point(margin_fn, grid, TOLERANCE)
    return min(wp.margin, wp.interior_margin if wp.interior_margin is not None else np.inf)


# Just below h_min the failing band is w^2 < -A/B with A ~ 2 c k_s (h_min - h) and there
# 1 - |G| ~ w^2 A / (2 k_s^2): 1e-5 s below h_min the band ends near 1e-3 rad/s, so the
# search uses a grid that starts lower than the report's. What is left is the tolerance
# (1e-12 on 1 - |G|): the bisection lands 1e-6..1e-5 s below the closed form (tested),
# far inside the margin added to the gap that is used
GAP_GRID = FrequencyGrid(w_min_rad_s=1e-6, w_max_rad_s=1e2, points=3201)


def smallest_string_stable_gap_s(gains: CTGGains, actuation_lag_s: float,
                                 grid: FrequencyGrid = GAP_GRID, resolution_s: float = 1e-7) -> float:
    """Smallest time gap h at which the sensor-only CTG law is string stable, by bisection.

    Raises ``ParameterError`` if no h up to 100 s makes it string stable, or if the law is
    not locally stable at the gap found (then no time gap helps).
    """
    def holds(h: float) -> bool:
        return sensor_only_margin(gains, actuation_lag_s, h, grid) >= -TOLERANCE

    if holds(0.0):
        return 0.0
    hi = 1.0
    while not holds(hi):
        hi *= 2.0
        if hi > 100.0:
            raise ParameterError(
                f"sensor-only CTG law (k_s {gains.k_s}, k_v {gains.k_v}, k_a {gains.k_a}, "
                f"phi {actuation_lag_s}): no time gap up to 100 s is string stable")
    lo = 0.0
    while hi - lo > resolution_s:
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if holds(mid) else (mid, hi)
    return hi


def sensor_only_gap_closed_form_s(gains: CTGGains, actuation_lag_s: float) -> float:
    """The same smallest gap from A >= 0 and (B >= 0 or B^2 <= 4 phi^2 A) (module docstring).

    Solved for c = k_v + h k_s with k_s > 0: A >= 0 is c >= c0 = sqrt(k_v^2 + 2 k_s (1 + k_a));
    B < 0 with B^2 > 4 phi^2 A needs the larger root of B^2 = 4 phi^2 A in c.
    """
    k_s, k_v, k_a, phi = gains.k_s, gains.k_v, gains.k_a, actuation_lag_s
    if k_s <= 0:
        raise ParameterError(f"CTGGains.k_s = {k_s!r}: the closed form needs k_s > 0")
    c0 = math.sqrt(k_v**2 + 2 * k_s * (1 + k_a))
    # B^2 - 4 phi^2 A = ((1+k_a)^2 - 2 phi c)^2 - 4 phi^2 (c^2 - c0^2) = (1+k_a)^4 - 4 phi (1+k_a)^2 c + 4 phi^2 c0^2
    # linear in c: it is <= 0 from c1 on
    c1 = ((1 + k_a) ** 4 + 4 * phi**2 * c0**2) / (4 * phi * (1 + k_a) ** 2)
    c_b = (1 + k_a) ** 2 / (2 * phi)  # B >= 0 for c <= c_b
    c = c0 if c0 <= c_b else max(c0, c1)
    return max((c - k_v) / k_s, 0.0)


# --- the transfer functions with an extra message age ----------------------------------


def _k_sensed(gains: CTGGains) -> Callable[[np.ndarray], np.ndarray]:
    return lambda w: gains.k_v * tf.jw(w) + gains.k_s


def _accel_term(weight: float) -> Callable[[np.ndarray], np.ndarray]:
    return lambda w: weight * tf.jw(w) ** 2


def comm_vehicle_laws(p: PlatoonParams, extra_age_s: float = 0.0,
                      degraded: frozenset[int] = frozenset(), degraded_gap_s: float | None = None
                      ) -> tuple[VehicleLaw, ...]:
    """Every member's law with the communicated look-ups delayed by ``extra_age_s`` more.

    Members in ``degraded`` run the sensor-only CTG law (gains ``p.ctg``, gap
    ``degraded_gap_s``) on their predecessor. At ``extra_age_s`` = 0 and no degraded member
    the result has the same |T_i| as ``platoon.vehicle_laws`` (tested).
    """
    if extra_age_s < 0 or not math.isfinite(extra_age_s):
        raise ParameterError(f"extra_age_s = {extra_age_s!r}: must be finite and >= 0")
    if degraded and degraded_gap_s is None:
        raise ParameterError("degraded members need degraded_gap_s")
    phi, g, x = p.vehicle.actuation_lag_s, p.delays.g_s, extra_age_s
    known = p.exogenous_acceleration_known
    cs = p.cs

    def _b_sensed(w):
        return (cs.q1 + cs.lam) * tf.jw(w) + cs.q1 * cs.lam

    laws = []
    for i in range(1, p.size + 1):
        law = MemberLaw.sensor_only_ctg(i, degraded_gap_s) if i in degraded else p.member_law(i)
        if law.sensor_only:
            h = law.time_gap_s
            laws.append(VehicleLaw(i, lambda w, h=h: tf.ctg_characteristic(w, p.ctg, phi, h),
                                   (Term(law.targets[0], _k_sensed(p.ctg), law.hops[0] * g),)))
            continue
        weights = law.accel_weights(known)
        if law.law == "ctg":
            r_i = law.predecessors
            gains = p.ctg
            h_sum = sum(h for j in range(r_i) for h in law.time_gaps_s[: j + 1])

            def own(w, r_i=r_i, h_sum=h_sum, gains=gains):
                z = tf.jw(w)
                return (phi * z**3 + (1.0 + r_i * gains.k_a) * z**2
                        + (r_i * gains.k_v + gains.k_s * h_sum) * z + r_i * gains.k_s)

            terms = [Term(i - 1, _k_sensed(gains), g),
                     Term(i - 1, _accel_term(gains.k_a * weights[0]), g + x)]
            for t, hops, w_a in zip(law.targets[1:], law.hops[1:], weights[1:], strict=True):
                terms.append(Term(t, lambda w, w_a=w_a, gains=gains: tf.controller_k(w, gains, bool(w_a)),
                                  hops * g + x))
            laws.append(VehicleLaw(i, own, tuple(terms)))
            continue
        (_, leader), (_, leader_hops) = law.targets, law.hops
        pred_known, lead_known = weights
        terms = [Term(i - 1, _b_sensed, g), Term(i - 1, _accel_term(pred_known), g + x)]
        if leader == i - 1:  # vehicle 1 of a CS platoon: its leader is its predecessor, sensed
            terms.append(Term(leader, lambda w: (cs.q4 + cs.q3 * cs.lam) * tf.jw(w) + cs.q4 * cs.lam, g))
            terms.append(Term(leader, _accel_term(cs.q3 * lead_known), g + x))
        else:
            terms.append(Term(leader, lambda w, k=bool(lead_known): tf.cs_c(w, cs, k), leader_hops * g + x))
        laws.append(VehicleLaw(i, lambda w: tf.cs_a(w, cs, phi), tuple(terms)))
    return tuple(laws)


def ratios_from_laws(laws: tuple[VehicleLaw, ...], w_rad_s) -> np.ndarray:
    """T_i = p_i/p_0 by forward recursion over ``laws`` (as ``platoon.position_ratios``)."""
    w = np.atleast_1d(np.asarray(w_rad_s, dtype=float))
    z = tf.jw(w)
    ratios = np.empty((len(laws) + 1, w.size), dtype=complex)
    ratios[0] = 1.0
    for law in laws:
        acc = np.zeros(w.size, dtype=complex)
        for term in law.terms:
            acc += term.numerator(w) * np.exp(-term.delay_s * z) * ratios[term.source]
        ratios[law.member] = acc / law.own(w)
    return ratios


def comm_position_ratios(p: PlatoonParams, w_rad_s, extra_age_s: float = 0.0,
                         degraded: frozenset[int] = frozenset(),
                         degraded_gap_s: float | None = None) -> np.ndarray:
    return ratios_from_laws(comm_vehicle_laws(p, extra_age_s, degraded, degraded_gap_s), w_rad_s)


# --- the conditions as margins of the extra age ------------------------------------------


def _b_x(w, p: PlatoonParams, x: float) -> np.ndarray:
    z = tf.jw(w)
    return z**2 * np.exp(-x * z) + (p.cs.q1 + p.cs.lam) * z + p.cs.q1 * p.cs.lam


def _k_x(w, p: PlatoonParams, x: float) -> np.ndarray:
    z = tf.jw(w)
    k_a = p.ctg.k_a if p.exogenous_acceleration_known else 0.0
    return k_a * z**2 * np.exp(-x * z) + p.ctg.k_v * z + p.ctg.k_s


def eq14_margin(p: PlatoonParams, x: float) -> Callable[[np.ndarray], np.ndarray]:
    """1 - |B_x/A| (Prop. 3 with extra age x)."""
    return lambda w: 1.0 - np.abs(_b_x(w, p, x) / tf.cs_a(w, p.cs, p.vehicle.actuation_lag_s))


def eq18_margin(p: PlatoonParams, x: float) -> Callable[[np.ndarray], np.ndarray]:
    """|D/K_x| - max(|C|/(|A| - |B_x|), 1) (Prop. 4 with extra age x); -inf where |A| <= |B_x|."""
    phi, h = p.vehicle.actuation_lag_s, p.ctg.time_gap_s

    def margin(w):
        lhs = np.abs(tf.ctg_characteristic(w, p.ctg, phi, h) / _k_x(w, p, x))
        gap = np.abs(tf.cs_a(w, p.cs, phi)) - np.abs(_b_x(w, p, x))
        bound = np.maximum(np.abs(tf.cs_c(w, p.cs)) / np.where(gap > 0, gap, 1.0), 1.0)
        return np.where(gap > 0, lhs - bound, -np.inf)

    return margin


def definition5_margin(p: PlatoonParams, x: float) -> Callable[[np.ndarray], np.ndarray]:
    """1 - |a_n/a_0| from the exact ratios with extra age x (Eq. 17)."""
    return lambda w: 1.0 - np.abs(comm_position_ratios(p, w, x)[-1])


def conditions(p: PlatoonParams) -> dict[str, Callable[[float], Callable]]:
    """The conditions that apply to ``p``, each a function of the extra age x."""
    out: dict[str, Callable[[float], Callable]] = {}
    if p.system == "hybrid" and p.size >= 2:
        out["prop3_spacing_error"] = lambda x: eq14_margin(p, x)
        out["prop4_ex_head_to_tail"] = lambda x: eq18_margin(p, x)
        out["prop5_hybrid"] = lambda x: (lambda w: np.minimum(eq14_margin(p, x)(w), eq18_margin(p, x)(w)))
    if p.system == "cs" and p.size >= 2:
        out["prop3_spacing_error"] = lambda x: eq14_margin(p, x)
    out["definition5_exact"] = lambda x: definition5_margin(p, x)
    return out


def _holds(margin_fn, grid: FrequencyGrid) -> bool:
    return _smallest(margin_fn, grid) >= -TOLERANCE


@dataclass(frozen=True)
class DelayMargin:
    """The largest constant extra message age for which a condition holds.

    ``margin_s`` is None if the condition fails already at x = 0, ``math.inf`` if it still
    holds at ``searched_to_s``. ``worst_frequency_rad_s`` is where it fails just beyond.
    """

    condition: str
    margin_s: float | None
    searched_to_s: float
    worst_frequency_rad_s: float | None


def delay_margin(p: PlatoonParams, condition: str, grid: FrequencyGrid = DEFAULT_GRID,
                 max_age_s: float = 2.0, scan_step_s: float = 0.01,
                 resolution_s: float = 1e-4) -> DelayMargin:
    """Scan x over [0, max_age_s] in ``scan_step_s``, then bisect the first failing bracket."""
    conds = conditions(p)
    if condition not in conds:
        raise ParameterError(f"condition {condition!r} does not apply to a {p.system} platoon; "
                             f"applicable: {', '.join(conds)}")
    make = conds[condition]
    if not _holds(make(0.0), grid):
        return DelayMargin(condition, None, max_age_s, None)
    ok = 0.0
    fail = None
    for x in np.arange(scan_step_s, max_age_s + 0.5 * scan_step_s, scan_step_s):
        if _holds(make(float(x)), grid):
            ok = float(x)
        else:
            fail = float(x)
            break
    if fail is None:
        return DelayMargin(condition, math.inf, max_age_s, None)
    while fail - ok > resolution_s:
        mid = 0.5 * (ok + fail)
        ok, fail = (mid, fail) if _holds(make(mid), grid) else (ok, mid)
    return DelayMargin(condition, ok, max_age_s, worst_point(make(fail), grid, TOLERANCE).frequency_rad_s)


@dataclass(frozen=True)
class CommStabilityReport:
    """The degraded mode and the delay margins of one platoon."""

    params: PlatoonParams
    smallest_degraded_gap_s: float
    degraded_gap_s: float
    degraded_margin: float  # min 1 - |a_i/a_{i-1}| at degraded_gap_s
    degraded_tail_ratio: float  # max |a_n/a_0| with every member degraded
    margins: tuple[DelayMargin, ...]

    def to_dict(self) -> dict:
        return {
            "system": self.params.system, "size": self.params.size,
            "smallest_degraded_gap_s": self.smallest_degraded_gap_s,
            "degraded_gap_s": self.degraded_gap_s,
            "degraded_margin": self.degraded_margin,
            "degraded_tail_ratio": self.degraded_tail_ratio,
            "delay_margins": [
                {"condition": m.condition,
                 "margin_s": None if m.margin_s is None or math.isinf(m.margin_s) else m.margin_s,
                 "holds_beyond_search": m.margin_s is not None and math.isinf(m.margin_s),
                 "searched_to_s": m.searched_to_s,
                 "worst_frequency_rad_s": m.worst_frequency_rad_s}
                for m in self.margins],
        }

    def to_table(self) -> str:
        lines = [
            f"communication: {self.params.system}, n = {self.params.size}",
            f"degraded mode (sensor-only CTG, k_s {self.params.ctg.k_s}, k_v {self.params.ctg.k_v}, "
            f"k_a {self.params.ctg.k_a} on own a, phi {self.params.vehicle.actuation_lag_s} s):",
            f"  smallest string-stable time gap {self.smallest_degraded_gap_s:.4f} s; "
            f"used {self.degraded_gap_s:.4f} s (min 1 - |a_i/a_(i-1)| = {self.degraded_margin:.3g}, "
            f"its DC limit being 0); "
            f"all degraded: max |a_n/a_0| = {self.degraded_tail_ratio:.4f}",
            "delay margin (constant extra age of every communicated look-up):",
        ]
        for m in self.margins:
            if m.margin_s is None:
                text = "fails already at the nominal delays"
            elif math.isinf(m.margin_s):
                text = f"holds up to {m.searched_to_s:g} s (searched)"
            else:
                text = f"{m.margin_s:.4f} s (fails beyond at {m.worst_frequency_rad_s:.3g} rad/s)"
            lines.append(f"  {m.condition}: {text}")
        return "\n".join(lines)


def comm_stability_report(p: PlatoonParams, degraded_gap_s: float | None = None,
                          gap_margin_s: float = 0.1, grid: FrequencyGrid = DEFAULT_GRID,
                          max_age_s: float = 2.0) -> CommStabilityReport:
    """Degraded gap (smallest string-stable + ``gap_margin_s`` unless given) and delay margins."""
    phi = p.vehicle.actuation_lag_s
    h_min = smallest_string_stable_gap_s(p.ctg, phi)
    h = h_min + gap_margin_s if degraded_gap_s is None else float(degraded_gap_s)
    w = grid.frequencies_rad_s()
    all_degraded = frozenset(range(1, p.size + 1))
    tail = float(np.max(np.abs(comm_position_ratios(p, w, 0.0, all_degraded, h)[-1])))
    margins = tuple(delay_margin(p, c, grid, max_age_s) for c in conditions(p))
    return CommStabilityReport(p, h_min, h, sensor_only_margin(p.ctg, phi, h, grid), tail, margins)
