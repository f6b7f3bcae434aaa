"""The fall-back as pure array functions: who is degraded, which law, and how to get there.

A receiver is *stale* when a message it needs is older than planned by more than the
timeout, and *fresh* when every needed message is no older than a perfect link allows
(one beacon period minus one step plus the largest latency). The mode has hysteresis:

    degraded <- stale, or (degraded and not fresh for ``recovery`` consecutive steps)

A vehicle is in the sensor-only law when it or a vehicle ahead of it in its platoon is
degraded (``propagate_down``), and stays in it until it and everyone ahead have closed
their gaps again (``step_fallback``). The law is Eq. 6 on the predecessor's sensed position
and speed, k_a acting on its own acceleration only, with a time gap that starts at the
gap the vehicle has, opens at ``gap_opening_rate`` to the degraded gap and, once messages
are fresh again, closes at ``gap_closing_rate`` to the nominal one. Its command is floored
by Krauss's safe speed (``braking_bound_mps2``). The switch of law in either direction blends the two commands with a weight that moves by
dt / blend_s per step, and while it blends (and until it has caught up) the command moves
by at most ``transition_jerk_mps3 * dt`` per step: the commanded jerk is bounded by
``transition_jerk_mps3`` throughout every transition (the realised jerk of the lagged
vehicle, (1 - alpha)/dt |u - a|, is not bounded by this alone; docs/communication.md).
"""

from __future__ import annotations

import numpy as np

from sumo_platoon.core.laws import ctg_command_mps2


def receivers_where(link_mask: np.ndarray, receiver: np.ndarray, n_receivers: int) -> np.ndarray:
    """True for every receiver that has at least one link in ``link_mask``."""
    return np.bincount(receiver[link_mask], minlength=n_receivers)[:n_receivers] > 0


def stale_and_fresh(extra_age: np.ndarray, active: np.ndarray, receiver: np.ndarray, n_receivers: int,
                    timeout_steps: int, fresh_steps: int) -> tuple[np.ndarray, np.ndarray]:
    """(stale, fresh) per receiver from the links' extra ages (a receiver without links is fresh)."""
    stale = receivers_where(active & (extra_age > timeout_steps), receiver, n_receivers)
    not_fresh = receivers_where(active & (extra_age > fresh_steps), receiver, n_receivers)
    return stale, ~not_fresh


def update_mode(degraded: np.ndarray, fresh_run: np.ndarray, stale: np.ndarray, fresh: np.ndarray,
                recovery_steps: int) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Next (degraded, fresh_run, entered, recovered); ``fresh_run`` counts fresh steps in a row."""
    fresh_run = np.where(fresh, fresh_run + 1, 0)
    recovered = degraded & ~stale & (fresh_run >= recovery_steps)
    entered = stale & ~degraded
    return (degraded | stale) & ~recovered, fresh_run, entered, recovered


def present_gap_s(pred_pos_m, own_pos_m, own_speed_mps, spacing_m, fallback_s) -> np.ndarray:
    """Time gap h with zero spacing error of the degraded law now; ``fallback_s`` below 1 m/s."""
    slow = own_speed_mps < 1.0
    h = (pred_pos_m - own_pos_m - spacing_m) / np.where(slow, 1.0, own_speed_mps)
    return np.where(slow, fallback_s, h)


def sensor_only_command_mps2(pred_pos_m, pred_speed_mps, own_pos_m, own_speed_mps, own_accel_mps2,
                             spacing_m, time_gap_s, k_s, k_v, k_a) -> np.ndarray:
    """Eq. 6 on the predecessor with no communicated acceleration (accel weight 0), shapes (m,)."""
    m = np.shape(own_pos_m)[0]
    col = np.reshape
    cmd, _ = ctg_command_mps2(
        col(pred_pos_m, (m, 1)), col(pred_speed_mps, (m, 1)), np.zeros((m, 1)),
        own_pos_m, own_speed_mps, own_accel_mps2, col(spacing_m, (m, 1)), col(time_gap_s, (m, 1)),
        np.zeros((m, 1)), np.ones((m, 1), dtype=bool), k_s, k_v, k_a)
    return cmd


def blend_weight(weight: np.ndarray, degraded: np.ndarray, step_s: float, blend_s: float) -> np.ndarray:
    """Weight of the degraded law, moved towards 1 (degraded) or 0 by dt / blend_s."""
    rate = step_s / blend_s
    return np.where(degraded, np.minimum(weight + rate, 1.0), np.maximum(weight - rate, 0.0))


def transition_command_mps2(prev_command: np.ndarray, nominal: np.ndarray, degraded_cmd: np.ndarray,
                            weight: np.ndarray, weight_prev: np.ndarray, limiting: np.ndarray,
                            max_step_mps2: float, floor_mps2: np.ndarray | None = None
                            ) -> tuple[np.ndarray, np.ndarray]:
    """The command sent, and which rows are rate limited from now on.

    Rows not in a transition get the nominal (weight 0) or degraded (weight 1) command
    exactly; rows whose weight moved, or that have not yet caught up with their target
    after a transition, move by at most ``max_step_mps2``. ``floor_mps2`` (the braking
    bound) caps the target wherever the degraded law has weight, before the rate limit, so
    the jerk bound holds through the whole transition.
    """
    target = np.where(weight == 0.0, nominal, np.where(weight == 1.0, degraded_cmd,
                                                       (1.0 - weight) * nominal + weight * degraded_cmd))
    if floor_mps2 is not None:
        target = np.where(weight > 0.0, np.minimum(target, floor_mps2), target)
    change = target - prev_command
    limiting = (weight != weight_prev) | (limiting & (np.abs(change) > max_step_mps2))
    limited = prev_command + np.clip(change, -max_step_mps2, max_step_mps2)
    return np.where(limiting, limited, target), limiting


def braking_bound_mps2(gap_m, own_speed_mps, pred_speed_mps, min_gap_m: float, decel_mps2: float,
                       response_s, max_decel_mps2: float) -> np.ndarray:
    """Largest command that keeps the follower at or below Krauss's safe speed.

    The safe speed of SUMO's default car-following model, on sensed quantities only (radar
    gap and speeds): with both vehicles able to brake at b and the follower responding
    after tau, v_safe = -b tau + sqrt((b tau)^2 + v_p^2 + 2 b (gap - min_gap)); the bound
    (v_safe - v) / tau asks the lagged vehicle (tau = its actuation lag) to reach v_safe
    within about one time constant, never more than ``max_decel_mps2``. It is +large when the
    gap is ample, so it only acts near danger. Not a law, a floor under the degraded
    law's command: the sensor-only law reacts to a braking predecessor only through speed
    and spacing, so at a CACC gap it brakes too late (docs/communication.md).
    """
    bt = decel_mps2 * np.asarray(response_s)
    room = np.asarray(gap_m) - min_gap_m
    v_safe = -bt + np.sqrt(np.maximum(bt**2 + np.asarray(pred_speed_mps) ** 2 + 2.0 * decel_mps2 * room, 0.0))
    return np.maximum((v_safe - own_speed_mps) / response_s, -max_decel_mps2)


def step_fallback(acc_mode: np.ndarray, gap_s: np.ndarray, own_degraded: np.ndarray, first_row: np.ndarray,
                  present_gap: np.ndarray, degraded_gap_s: np.ndarray, nominal_gap_s: np.ndarray,
                  open_step_s: float, close_step_s: float):
    """One step of the fall-back's mode and time gap; returns (acc_mode, gap_s, entered, left, closing).

    Rows at or behind a row whose own links are stale *open*: they enter the sensor-only
    law at the gap they have (``present_gap``, clipped to [nominal, degraded]) and widen it
    by ``open_step_s`` per step up to ``degraded_gap_s``. Rows in the sensor-only law with
    nothing stale at or ahead of them *close*: the gap narrows by ``close_step_s`` per
    step to ``nominal_gap_s`` (the sensor-only law's time gap with the nominal law's
    equilibrium: 0 for a CS vehicle, h for a CTG vehicle). A row leaves the sensor-only law
    when it and every row ahead of it in its platoon have closed; only then does the
    nominal law, whose spacing is the nominal one, take over (no jump of the spacing policy).
    """
    opening = propagate_down(own_degraded, first_row)
    entered = opening & ~acc_mode
    start = np.clip(present_gap, nominal_gap_s, degraded_gap_s)
    gap = np.where(entered, start, np.minimum(gap_s + open_step_s, degraded_gap_s))
    closing = acc_mode & ~opening
    gap = np.where(closing, np.maximum(gap_s - close_step_s, nominal_gap_s), gap)
    reason = opening | (closing & (gap > nominal_gap_s))
    new_mode = propagate_down(reason, first_row)
    gap = np.where(new_mode, np.where(opening | closing, gap, gap_s), np.nan)
    return new_mode, gap, entered, acc_mode & ~new_mode, closing


def first_rows(platoon: np.ndarray) -> np.ndarray:
    """Per row, the index of the first row of its platoon (rows in road order, platoons contiguous)."""
    starts = np.flatnonzero(np.r_[True, platoon[1:] != platoon[:-1]])
    return np.repeat(starts, np.diff(np.r_[starts, platoon.size]))


def propagate_down(own_degraded: np.ndarray, first_row: np.ndarray) -> np.ndarray:
    """Degraded if the row itself or any row ahead of it in its platoon is degraded.

    ``first_row`` from ``first_rows``. Why: a CS follower (and a multi-predecessor CTG
    follower) places itself by the platoon's nominal geometry, which a degraded vehicle
    ahead has left by opening its gap; followed nominally, the leader's spacing term drives
    it into that vehicle (a collision in Scenario 2 with 10 % burst loss before this rule).
    """
    count = np.cumsum(own_degraded)
    return count - (count[first_row] - own_degraded[first_row]) > 0
