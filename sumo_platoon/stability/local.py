"""Local stability (section 4.1): Prop. 1 and 2 and the eigenvalues they stand for.

Every law feeds back only the vehicle's own undelayed state; the delays sit on the terms of
the vehicles ahead. The closed loop of one vehicle's error dynamics is therefore a
delay-free third-order system, with the vehicles ahead held at equilibrium:

    x = (p_i, v_i, a_i) deviations,  dx/dt = M x,  M = companion matrix built from the law.

Prop. 1 (Eq. 11) and Prop. 2 (Eq. 12) are the Routh-Hurwitz conditions of det(zI - M).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from sumo_platoon.params import CSGains, CTGGains, PlatoonParams


def prop1_slacks(gains: CSGains, actuation_lag_s: float) -> tuple[float, float, float]:
    """Left minus right side of each inequality of Eq. 11 (all > 0: locally stable)."""
    q1, q3, q4, lam, phi = gains.q1, gains.q3, gains.q4, gains.lam, actuation_lag_s
    return (1.0 + q3, (q1 + q4) * lam, lam * (1.0 + q3) - (lam * phi - 1.0) * (q1 + q4))


def prop2_slacks(gains: CTGGains, actuation_lag_s: float, time_gap_s: float) -> tuple[float, ...]:
    """Left minus right side of each inequality of Eq. 12 with k_p = k_s."""
    k_a, k_v, k_p, h, phi = gains.k_a, gains.k_v, gains.k_s, time_gap_s, actuation_lag_s
    return (1.0 + k_a, k_p, k_v + h * k_p, (1.0 + k_a) * (k_v + h * k_p) - phi * k_p)


def cs_state_matrix(gains: CSGains, actuation_lag_s: float) -> np.ndarray:
    """M of a CS vehicle (Eq. 10 with the vehicles ahead at equilibrium, Eq. 1-3)."""
    q1, q3, q4, lam, phi = gains.q1, gains.q3, gains.q4, gains.lam, actuation_lag_s
    # u = -[(q1 + lam + q4 + lam q3) v + lam (q1 + q4) p] / (1 + q3); phi da/dt = u - a
    u_p = -lam * (q1 + q4) / (1.0 + q3)
    u_v = -(q1 + lam + q4 + lam * q3) / (1.0 + q3)
    return np.array([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [u_p / phi, u_v / phi, -1.0 / phi]])


def ctg_state_matrix(gains: CTGGains, actuation_lag_s: float, time_gaps_s: list[float]) -> np.ndarray:
    """M of a CTG vehicle with one spacing error per entry of ``time_gaps_s``.

    ``time_gaps_s[j-1]`` is the sum of time gaps in the spacing error to predecessor j
    (one entry h for the single-predecessor law of Eq. 6).
    """
    r = len(time_gaps_s)
    phi = actuation_lag_s
    # each spacing error contributes -k_s (p + H_j v) - k_v v - k_a a
    u_p = -r * gains.k_s
    u_v = -(r * gains.k_v + gains.k_s * sum(time_gaps_s))
    u_a = -r * gains.k_a
    return np.array([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [u_p / phi, u_v / phi, (u_a - 1.0) / phi]])


def vehicle_state_matrices(params: PlatoonParams) -> dict[int, np.ndarray]:
    """M for every member 1..n of the platoon."""
    phi = params.vehicle.actuation_lag_s
    out: dict[int, np.ndarray] = {}
    for i in range(1, params.size + 1):
        law = params.member_law(i)
        if law.law == "cs":
            out[i] = cs_state_matrix(params.cs, phi)
        else:
            out[i] = ctg_state_matrix(params.ctg, phi, list(law.spacing_time_gaps_s))
    return out


def max_real_part_by_vehicle(params: PlatoonParams) -> dict[int, float]:
    """Largest real part of the eigenvalues of each member's M (< 0: locally stable)."""
    return {i: float(np.max(np.linalg.eigvals(m).real)) for i, m in vehicle_state_matrices(params).items()}


def cs_poles(gains: CSGains, actuation_lag_s: float) -> np.ndarray:
    """Roots of A(z) of Eq. 24 (an independent route to the CS poles)."""
    q1, q3, q4, lam = gains.q1, gains.q3, gains.q4, gains.lam
    return np.roots([(1.0 + q3) * actuation_lag_s, 1.0 + q3, q1 + lam + q4 + q3 * lam, (q1 + q4) * lam])


def ctg_poles(gains: CTGGains, actuation_lag_s: float, time_gap_s: float) -> np.ndarray:
    """Roots of phi z^3 + (1 + k_a) z^2 + (k_v + h k_s) z + k_s."""
    return np.roots([actuation_lag_s, 1.0 + gains.k_a, gains.k_v + time_gap_s * gains.k_s, gains.k_s])


@dataclass(frozen=True)
class LocalCrossCheck:
    """Prop. 1 / Prop. 2 verdicts next to the eigenvalue verdict for the same vehicles."""

    prop1_holds: bool | None  # None: no CS vehicle in the platoon
    cs_eigen_holds: bool | None
    prop2_holds: bool | None  # None: no single-predecessor CTG vehicle
    ctg_eigen_holds: bool | None

    @property
    def agree(self) -> bool:
        return self.prop1_holds == self.cs_eigen_holds and self.prop2_holds == self.ctg_eigen_holds


def cross_check_local_stability(params: PlatoonParams) -> LocalCrossCheck:
    """Eq. 11 and Eq. 12 against the eigenvalues of the vehicles they speak about.

    Prop. 1 covers every CS vehicle (they share A(z)); Prop. 2 covers vehicle 1 of a hybrid
    or CTG-based platoon (single-predecessor CTG law with h = ``ctg.time_gap_s``).
    """
    phi = params.vehicle.actuation_lag_s
    laws = [params.member_law(i) for i in range(1, params.size + 1)]
    has_cs = any(law.law == "cs" for law in laws)
    has_ctg1 = laws[0].law == "ctg"
    p1 = e1 = p2 = e2 = None
    if has_cs:
        p1 = min(prop1_slacks(params.cs, phi)) > 0
        e1 = bool(np.all(np.linalg.eigvals(cs_state_matrix(params.cs, phi)).real < 0))
    if has_ctg1:
        h = laws[0].time_gap_s  # h_leader
        p2 = min(prop2_slacks(params.ctg, phi, h)) > 0
        e2 = bool(np.all(np.linalg.eigvals(ctg_state_matrix(params.ctg, phi, [h])).real < 0))
    return LocalCrossCheck(p1, e1, p2, e2)
