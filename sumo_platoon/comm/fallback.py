"""The fall-back of every controlled vehicle of a corridor, one step at a time.

``Fallback`` holds the per-vehicle state of ``comm/degrade.py``'s pure functions (own mode,
fresh run, mode in effect, time gap, blend weight, limiter) and applies them in order:

    link ages -> stale / fresh -> own mode (hysteresis) -> opening / closing, propagation
    -> sensor-only command -> blend with the nominal command, jerk limit, braking floor

Rows are the corridor's controlled vehicles in road order (``Topology.controlled``).
"""

from __future__ import annotations

import numpy as np

from sumo_platoon.comm import degrade
from sumo_platoon.comm.params import CommParams, LinkSteps
from sumo_platoon.core.topology import Topology
from sumo_platoon.stability.comm import smallest_string_stable_gap_s


def degraded_gaps_s(topo: Topology, comm: CommParams) -> np.ndarray:
    """The sensor-only law's time gap per controlled vehicle (per platoon: its CTG gains)."""
    ctrl = topo.controlled
    if comm.degraded_time_gap_s is not None:
        return np.full(ctrl.size, float(comm.degraded_time_gap_s))
    out = np.zeros(ctrl.size)
    for p_index, pp in enumerate(topo.platoons):
        h_min = smallest_string_stable_gap_s(pp.ctg, pp.vehicle.actuation_lag_s)
        out[topo.platoon[ctrl] == p_index] = h_min + comm.degraded_gap_margin_s
    return out


class Fallback:
    def __init__(self, topo: Topology, comm: CommParams, steps: LinkSteps, step_s: float):
        self.comm, self.steps, self.step_s = comm, steps, float(step_s)
        ctrl = topo.controlled
        self.ids = [topo.vehicle_ids[k] for k in ctrl]
        self.pred = topo.predecessor[ctrl]
        self.pred_length_m = topo.length_m[self.pred]
        self.g_steps = np.array([int(round(topo.platoons[p].delays.g_s / step_s)) for p in topo.platoon[ctrl]])
        self.gains = np.array([[topo.platoons[p].ctg.k_s, topo.platoons[p].ctg.k_v, topo.platoons[p].ctg.k_a]
                               for p in topo.platoon[ctrl]])
        self.hop_m = topo.eq_gap_const_m[ctrl]
        self.h_deg = degraded_gaps_s(topo, comm)
        # the sensor-only law's time gap at the nominal equilibrium: front-to-front L + d + v (h + g)
        self.h_nom = topo.eq_gap_per_speed_s[ctrl] - self.g_steps * step_s
        self.first_row = degrade.first_rows(topo.platoon[ctrl])
        self.response_s = np.maximum(topo.lag_s[ctrl], step_s)
        m = ctrl.size
        self.degraded = np.zeros(m, dtype=bool)  # in effect (own links or a vehicle ahead)
        self.own = np.zeros(m, dtype=bool)  # from this vehicle's own links
        self.fresh_run = np.zeros(m, dtype=np.int64)
        self.weight = np.zeros(m)
        self.limiting = np.zeros(m, dtype=bool)
        self.floored = np.zeros(m, dtype=bool)
        self.gap_s = np.full(m, np.nan)
        self.closing = np.zeros(m, dtype=bool)
        self.prev_command = np.zeros(m)
        self.events: list[dict] = []

    def step(self, time_s: float, extra_age: np.ndarray, active: np.ndarray, receiver_row: np.ndarray,
             nominal: np.ndarray, sensed: dict[str, np.ndarray]) -> np.ndarray:
        """The command of every row this step.

        ``extra_age``, ``active``, ``receiver_row``: per link; ``nominal``: the nominal laws'
        commands; ``sensed``: "pred_pos_m", "pred_speed_mps" (at g), "own_pos_m",
        "own_speed_mps", "own_accel_mps2", "pred_now_pos_m", "pred_now_speed_mps".
        """
        c, st, dt = self.comm, self.steps, self.step_s
        stale, fresh = degrade.stale_and_fresh(extra_age, active, receiver_row, nominal.size, st.timeout,
                                               st.beacon_period - 1 + st.latency_max)
        self.own, self.fresh_run, _, _ = degrade.update_mode(self.own, self.fresh_run, stale, fresh, st.recovery)
        s = sensed
        start = degrade.present_gap_s(s["pred_pos_m"], s["own_pos_m"], s["own_speed_mps"], self.hop_m, self.h_deg)
        was_closing = self.closing
        self.degraded, self.gap_s, entered, recovered, self.closing = degrade.step_fallback(
            self.degraded, self.gap_s, self.own, self.first_row, start, self.h_deg, self.h_nom,
            c.gap_opening_rate * dt, c.gap_closing_rate * dt)
        acc = degrade.sensor_only_command_mps2(
            s["pred_pos_m"], s["pred_speed_mps"], s["own_pos_m"], s["own_speed_mps"], s["own_accel_mps2"],
            self.hop_m, np.nan_to_num(self.gap_s, nan=0.0), *self.gains.T)
        weight = degrade.blend_weight(self.weight, self.degraded, dt, c.blend_s)
        # the floor under the sensor-only law, on radar quantities now (no delay)
        gap_m = s["pred_now_pos_m"] - s["own_pos_m"] - self.pred_length_m
        bound = degrade.braking_bound_mps2(gap_m, s["own_speed_mps"], s["pred_now_speed_mps"], c.safety_gap_m,
                                           c.safety_decel_mps2, self.response_s, c.max_decel_mps2)
        command, self.limiting = degrade.transition_command_mps2(
            self.prev_command, nominal, acc, weight, self.weight, self.limiting, c.transition_jerk_mps3 * dt, bound)
        self.floored = (weight > 0) & (bound < (1.0 - weight) * nominal + weight * acc)
        self.weight = weight
        self.prev_command = command
        for kind, mask in (("degraded", entered), ("closing", self.closing & ~was_closing),
                           ("recovered", recovered)):
            for r in np.flatnonzero(mask):  # rare events, logged one by one
                self.events.append({"time_s": float(time_s), "vehicle": self.ids[r], "event": kind,
                                    "own_links": bool(self.own[r]),
                                    "time_gap_s": float(self.gap_s[r]) if kind == "degraded" else None,
                                    "target_time_gap_s": float(self.h_deg[r])})
        return command
