"""The exact platoon transfer functions against a time-domain simulation of the laws.

The simulation below is written from the paper's time-domain laws (Eq. 1-3, 6, 10 and the
multiple-predecessor CTG law), not from the Laplace forms: deviations from equilibrium,
vehicle 0 driven by a sinusoid a_0 = sin(w t) for all t, delayed look-ups from a history
buffer, forward Euler with a fine step. After the transients die out, the complex
amplitude of a_n (projection on e^{j w t} over whole periods) divided by that of a_0 must
equal position_ratios(...)[n] at w, phase included.
"""

from __future__ import annotations

import numpy as np
import pytest

from sumo_platoon.presets import preset
from sumo_platoon.stability.platoon import position_ratios

DT_S = 0.005


def _simulate_accel_ratio(params, w_rad_s: float, duration_s: float = 160.0) -> complex:
    n, phi = params.size, params.vehicle.actuation_lag_s
    g_steps = round(params.delays.g_s / DT_S)
    assert abs(g_steps * DT_S - params.delays.g_s) < 1e-12
    steps = round(duration_s / DT_S)
    lead_in = (n + 1) * g_steps  # rows before t = 0, for the delayed look-ups
    t = (np.arange(steps + 1 + lead_in) - lead_in) * DT_S
    # state history, row r = time t[r]; vehicle 0 analytic for every t (also t < 0), the
    # members at rest (zero deviation) until t = 0
    p = np.zeros((t.size, n + 1))
    v = np.zeros((t.size, n + 1))
    a = np.zeros((t.size, n + 1))
    p[:, 0] = -np.sin(w_rad_s * t) / w_rad_s**2
    v[:, 0] = -np.cos(w_rad_s * t) / w_rad_s
    a[:, 0] = np.sin(w_rad_s * t)
    # what the laws see of a_0: nothing when vehicle 0 does not broadcast it
    a0_seen = a[:, 0] * (1.0 if params.exogenous_acceleration_known else 0.0)

    def a_seen(r, j):
        return a0_seen[r] if j == 0 else a[r, j]
    ctg, cs = params.ctg, params.cs

    def cs_law(r, i, pred, leader, lead_lag):
        rp, rl = r - g_steps, r - lead_lag
        q1, q3, q4, lam = cs.q1, cs.q3, cs.q4, cs.lam
        ds, dds = p[rp, pred] - p[r, i], v[rp, pred] - v[r, i]      # Eq. 8 deviations
        ls, dls = p[rl, leader] - p[r, i], v[rl, leader] - v[r, i]  # Eq. 9 deviations
        return (a_seen(rp, pred) + q3 * a_seen(rl, leader) + (q1 + lam) * dds + q1 * lam * ds
                + (q4 + lam * q3) * dls + lam * q4 * ls) / (1 + q3)

    def ctg_term(r, i, j, h_sum):
        rj = r - j * g_steps
        return (ctg.k_s * (p[rj, i - j] - p[r, i] - h_sum * v[r, i])
                + ctg.k_v * (v[rj, i - j] - v[r, i]) + ctg.k_a * (a_seen(rj, i - j) - a[r, i]))

    def h(member):  # h_leader for vehicle 1, h_follower behind it
        return ctg.time_gap_s if member == 1 else params.follower_h_s

    gaps = {i: [sum(h(i - m) for m in range(j))
                for j in range(1, min(params.predecessors, i) + 1)] for i in range(1, n + 1)}
    for r in range(lead_in, t.size - 1):
        for i in range(1, n + 1):
            if params.system == "hybrid" and i == 1:
                u = ctg_term(r, 1, 1, ctg.time_gap_s)  # Eq. 6
            elif params.system == "hybrid":
                u = cs_law(r, i, i - 1, 1, (i - 1) * g_steps)  # Eq. 10, sigma_i = (i-1) g
            elif params.system == "cs":
                leader = 0 if (i == 1 or params.cs_leader == "exogenous") else 1
                u = cs_law(r, i, i - 1, leader, (i - leader) * g_steps)
            else:
                u = sum(ctg_term(r, i, j, h) for j, h in enumerate(gaps[i], start=1))
            a[r + 1, i] = a[r, i] + DT_S * (u - a[r, i]) / phi
            v[r + 1, i] = v[r, i] + DT_S * a[r, i]
            p[r + 1, i] = p[r, i] + DT_S * v[r, i]
    period = 2 * np.pi / w_rad_s
    span = np.floor(60.0 / period) * period
    sel = t >= t[-1] - span
    basis = np.exp(-1j * w_rad_s * t[sel])
    amp_n = np.mean(a[sel, n] * basis)
    amp_0 = np.mean(a[sel, 0] * basis)
    return complex(amp_n / amp_0)


CASES = [
    ("unstable-5.1", {}, 0.7637),
    ("stable-5.1", {}, 0.7637),
    ("stable-5.1", {"exogenous_acceleration_known": False}, 0.5),
    ("cs-5.2", {}, 0.73),
    ("cs-5.2", {"cs_leader": "first", "size": 4}, 0.9),
    ("ctg-r2-5.2", {}, 1.0),
    ("ctg-r3-5.2", {"size": 4}, 0.6),
]


@pytest.mark.parametrize(("name", "changes", "w"), CASES)
def test_exact_ratio_matches_time_domain(name, changes, w):
    params = preset(name).with_(**changes)
    simulated = _simulate_accel_ratio(params, w)
    exact = position_ratios(params, np.array([w]))[-1, 0]
    # forward Euler at 5 ms costs about w*dt in phase and amplitude
    assert abs(simulated - exact) < 1.5e-2, (simulated, exact)
    if name == "unstable-5.1":  # section 5.1: the tail amplifies the exogenous leader
        assert abs(simulated) > 1.03
    if name == "stable-5.1" and not changes:
        assert abs(simulated) < 1.0
