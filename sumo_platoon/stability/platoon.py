"""Exact transfer functions of a whole platoon, p_i/p_0 = a_i/a_0 for i = 0..n.

Each vehicle's law, Laplace-transformed with Eq. 1-3, reads

    D_i(z) p_i = sum_k N_ik(z) e^{-tau_ik z} p_k       (k < i),

so the ratios T_i = p_i / p_0 follow by forward recursion from T_0 = 1. Since a = z^2 p,
T_i is also a_i / a_0. Which law each member runs, what it reads and with which time gaps
is ``PlatoonParams.member_law``'s answer; the delays tau_ik are those the laws use:

- hybrid (Eq. 20-24): vehicle 1 looks at vehicle 0 with g; follower i at its predecessor
  with g and at vehicle 1 with sigma_i = (i - 1) g (``DelayParams.sigma_s``).
- cs: vehicle 1 takes vehicle 0 as leader and predecessor (both with g); follower i takes
  vehicle ``l`` (0 or 1 by ``cs_leader``) as leader with (i - l) g, the accumulated delay
  over the gaps between them (the same rule as Eq. 9's sigma_i when l = 1).
- ctg: vehicle i looks at predecessor i - j (j = 1..min(r, i)) with j g.

With every delay equal to the number of gaps times g the delays collect into one factor
e^{-i g z} per vehicle (delay compensation at work), so |T_i| does not depend on g; the
recursion keeps the exponentials anyway, so a change of delay rule shows up here.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from sumo_platoon.params import MemberLaw, PlatoonParams
from sumo_platoon.stability import transfer as tf


@dataclass(frozen=True)
class Term:
    """One right-hand term N(z) e^{-tau z} p_source of a vehicle's law."""

    source: int
    numerator: Callable[[np.ndarray], np.ndarray]
    delay_s: float


@dataclass(frozen=True)
class VehicleLaw:
    member: int
    own: Callable[[np.ndarray], np.ndarray]  # D_i(z), whose roots are the vehicle's poles
    terms: tuple[Term, ...]


def vehicle_laws(params: PlatoonParams) -> tuple[VehicleLaw, ...]:
    """The Laplace form of every member's law, members 1..n, as ``params.member_law`` says."""
    return tuple(_ctg_law(params, law) if law.law == "ctg" else _cs_law(params, law)
                 for law in (params.member_law(i) for i in range(1, params.size + 1)))


def _cs_law(p: PlatoonParams, law: MemberLaw) -> VehicleLaw:
    phi, g = p.vehicle.actuation_lag_s, p.delays.g_s
    pred_known, lead_known = (w == 1.0 for w in law.accel_weights(p.exogenous_acceleration_known))
    (pred, leader), (_, leader_hops) = law.targets, law.hops
    return VehicleLaw(
        law.member,
        lambda w: tf.cs_a(w, p.cs, phi),
        (Term(pred, lambda w, k=pred_known: tf.cs_b(w, p.cs, k), g),
         Term(leader, lambda w, k=lead_known: tf.cs_c(w, p.cs, k), leader_hops * g)),
    )


def _ctg_law(p: PlatoonParams, law: MemberLaw) -> VehicleLaw:
    phi, g, gains = p.vehicle.actuation_lag_s, p.delays.g_s, p.ctg
    r_i = law.predecessors
    # sum over j of H_ij = sum_{m<j} h_{i-m}: the time-gap terms of all r_i spacing errors
    h_sum = sum(h for j in range(r_i) for h in law.time_gaps_s[: j + 1])

    def own(w):
        z = tf.jw(w)
        return (phi * z**3 + (1.0 + r_i * gains.k_a) * z**2
                + (r_i * gains.k_v + gains.k_s * h_sum) * z + r_i * gains.k_s)

    known = law.accel_weights(p.exogenous_acceleration_known)
    terms = tuple(Term(t, lambda w, k=(w_a == 1.0): tf.controller_k(w, gains, k), hops * g)
                  for t, hops, w_a in zip(law.targets, law.hops, known, strict=True))
    return VehicleLaw(law.member, own, terms)


def position_ratios(params: PlatoonParams, w_rad_s: np.ndarray, with_delays: bool = True) -> np.ndarray:
    """T_i = p_i/p_0 = a_i/a_0 at z = j w, shape (n + 1, len(w)); row 0 is 1.

    ``with_delays`` = False sets every e^{-tau z} to 1 (the delay-free platoon).
    """
    w = np.atleast_1d(np.asarray(w_rad_s, dtype=float))
    z = tf.jw(w)
    ratios = np.empty((params.size + 1, w.size), dtype=complex)
    ratios[0] = 1.0
    for law in vehicle_laws(params):
        acc = np.zeros(w.size, dtype=complex)
        for term in law.terms:
            delay = np.exp(-term.delay_s * z) if with_delays else 1.0
            acc += term.numerator(w) * delay * ratios[term.source]
        ratios[law.member] = acc / law.own(w)
    return ratios


def spacing_error_ratios(params: PlatoonParams, w_rad_s: np.ndarray) -> np.ndarray:
    """Delta s_i / Delta s_{i-1} for i = 2..n from the exact transfer functions, shape (n - 1, len(w)).

    Delta s_i is the deviation of the law's own spacing error: e^{-g z} p_{i-1} - p_i for a
    CS vehicle (Eq. 8), and e^{-g z} p_{i-1} - p_i - h_i z p_i for a CTG vehicle (Eq. 5).
    """
    w = np.atleast_1d(np.asarray(w_rad_s, dtype=float))
    z = tf.jw(w)
    ratios = position_ratios(params, w)
    delay = np.exp(-params.delays.g_s * z)
    errors = []
    for i in range(1, params.size + 1):
        err = delay * ratios[i - 1] - ratios[i]
        law = params.member_law(i)
        if law.law == "ctg":
            err = err - law.time_gap_s * z * ratios[i]
        errors.append(err)
    errors_arr = np.array(errors)
    return errors_arr[1:] / errors_arr[:-1]
