"""The control laws as pure vectorised functions: delayed states in, commands out.

Every argument is an array; a row is one controlled vehicle. The delayed states of the
vehicles a law looks at (``pred_*``, ``lead_*``) were already taken from the state history
at the delays the topology prescribes, so these functions know nothing of time, SUMO or
platoons, and one call serves every vehicle under that law in the whole corridor.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


def ctg_command_mps2(
    pred_pos_m: np.ndarray,
    pred_speed_mps: np.ndarray,
    pred_accel_mps2: np.ndarray,
    own_pos_m: np.ndarray,
    own_speed_mps: np.ndarray,
    own_accel_mps2: np.ndarray,
    spacing_m: np.ndarray,
    time_gap_s: np.ndarray,
    accel_weight: np.ndarray,
    active: np.ndarray,
    k_s: np.ndarray,
    k_v: np.ndarray,
    k_a: np.ndarray,
) -> tuple[np.ndarray, np.ndarray]:
    """Delay-compensating CTG law over r predecessors (Eq. 6; r = 1 is Eq. 6 itself).

    Shapes: ``pred_*``, ``spacing_m``, ``time_gap_s``, ``accel_weight``, ``active`` are
    (m, R) with column j-1 for the j-th predecessor, already delayed by j g; the others (m,).
    The spacing error to predecessor j is
    e_ij = p_{i-j}(t - j g) - p_i(t) - sum(L + d) - sum(h) v_i(t)  (Eq. 5 for j = 1), and
    u_i = sum_j [k_s e_ij + k_v (v_{i-j} - v_i) + k_a (w a_{i-j} - a_i)] over active j.
    Returns the command (m,) and the spacing error to the immediate predecessor (m,).
    """
    own_pos = own_pos_m[:, None]
    own_speed = own_speed_mps[:, None]
    spacing_error = pred_pos_m - own_pos - spacing_m - time_gap_s * own_speed
    terms = (
        k_s[:, None] * spacing_error
        + k_v[:, None] * (pred_speed_mps - own_speed)
        + k_a[:, None] * (accel_weight * pred_accel_mps2 - own_accel_mps2[:, None])
    )
    command = np.where(active, terms, 0.0).sum(axis=1)
    return command, spacing_error[:, 0]


@dataclass(frozen=True)
class CSCoefficients:
    """The gains of Eq. 10 folded into one coefficient per term, each (m,):
    u_i = pred_accel a_{i-1} + lead_accel a_1 + pred_rate dDs_i + pred_error Ds_i
          + lead_rate dDs_1i + lead_error Ds_1i."""

    pred_accel: np.ndarray
    lead_accel: np.ndarray
    pred_rate: np.ndarray
    pred_error: np.ndarray
    lead_rate: np.ndarray
    lead_error: np.ndarray


def cs_coefficients(q1, q3, q4, lam, pred_accel_weight, lead_accel_weight) -> CSCoefficients:
    """Eq. 10's coefficients: divided by (1 + q3) once, not at every step.

    ``*_accel_weight`` is 1, or 0 where that vehicle's acceleration is not known.
    """
    scale = 1.0 / (1.0 + np.asarray(q3, dtype=float))
    return CSCoefficients(
        pred_accel=pred_accel_weight * scale,
        lead_accel=q3 * lead_accel_weight * scale,
        pred_rate=(q1 + lam) * scale,
        pred_error=q1 * lam * scale,
        lead_rate=(q4 + lam * q3) * scale,
        lead_error=lam * q4 * scale,
    )


def cs_command_mps2(
    pred_pos_m: np.ndarray,
    pred_speed_mps: np.ndarray,
    pred_accel_mps2: np.ndarray,
    lead_pos_m: np.ndarray,
    lead_speed_mps: np.ndarray,
    lead_accel_mps2: np.ndarray,
    own_pos_m: np.ndarray,
    own_speed_mps: np.ndarray,
    pred_spacing_m: np.ndarray,
    lead_spacing_m: np.ndarray,
    coefficients: CSCoefficients,
) -> tuple[np.ndarray, np.ndarray]:
    """Delay-compensating CS law with the leader-predecessor topology (Eq. 10).

    The predecessor's state is delayed by g_i, the leader's by sigma_i. With
    Delta s_i = p_{i-1}(t - g_i) - p_i(t) - (L + d) (Eq. 8) and
    Delta s_1i = p_1(t - sigma_i) - p_i(t) - (i - 1)(L + d) (Eq. 9):
    u_i = [a_{i-1} + q3 a_1 + (q1 + lam) dDs_i + q1 lam Ds_i
           + (q4 + lam q3) dDs_1i + lam q4 Ds_1i] / (1 + q3),
    with the gains folded by ``cs_coefficients``.
    (Eq. 10's expanded second line drops L from Delta s_i; Eq. 8 keeps it, as here.)
    Returns the command and Delta s_i, each (m,).
    """
    c = coefficients
    spacing_error = pred_pos_m - own_pos_m - pred_spacing_m
    command = c.pred_accel * pred_accel_mps2
    command += c.lead_accel * lead_accel_mps2
    command += c.pred_rate * (pred_speed_mps - own_speed_mps)
    command += c.pred_error * spacing_error
    command += c.lead_rate * (lead_speed_mps - own_speed_mps)
    command += c.lead_error * (lead_pos_m - own_pos_m - lead_spacing_m)
    return command, spacing_error


def cruise_command_mps2(
    own_speed_mps: np.ndarray,
    desired_speed_mps: np.ndarray,
    k_v: np.ndarray,
) -> tuple[np.ndarray, np.ndarray]:
    """A platoon head with nothing ahead within range: u = k_v (v_desired - v).

    The speed-difference term of Eq. 6 with the road's desired speed in place of the
    predecessor's; there is no spacing, so the spacing error is 0.
    """
    command = k_v * (desired_speed_mps - own_speed_mps)
    return command, np.zeros_like(command)
