"""A platoon member's law as one column of the controller: its role, laid out once.

A role (``RowSpec``) says which law a CAV runs and what it looks at: its targets (own
vehicle, then its predecessors j = 1..r for the CTG law, or its predecessor and its leader
for the CS law), the delay of each look-up, the desired spacing to each target (the sum of
L + d over the gaps in between, with each vehicle's own length), the time gaps, and whether
each target's acceleration is received. It is everything but *which* slots the targets are,
so one layout serves every CAV of a vType in that place of a platoon.

``row_layout`` reads a role's affine terms off the pure laws of ``core/laws.py`` (through
``affine.law_terms``, the same path as the static corridor) and caches them: a membership
change re-plans a column with dictionary look-ups, not law evaluations.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, replace

import numpy as np

from sumo_platoon.core.affine import AffineTerms, interpolated, law_terms, states_of
from sumo_platoon.core.history import POSITION, SPEED, delay_in_steps
from sumo_platoon.core.laws import (
    cruise_command_mps2,
    cs_coefficients,
    cs_command_mps2,
    ctg_command_mps2,
)
from sumo_platoon.params import MemberLaw, PlatoonParams

OWN = 0  # target index of the vehicle itself; 1.. are the role's other targets, in order


@dataclass(frozen=True)
class RowSpec:
    """What one controlled vehicle's law looks at, without saying who the targets are.

    ``law`` "ctg": targets 1..R are predecessors 1..R; "cs": target 1 is the predecessor,
    target 2 the leader. Tuples run over those targets.
    """

    law: str
    params: PlatoonParams  # gains and delays of the vehicle's own vType
    delay_s: tuple[float, ...]
    spacing_m: tuple[float, ...]  # desired front-to-front distance to each target at v = 0
    time_gap_s: tuple[float, ...]  # CTG: the time gaps summed over the gaps in between
    accel_weight: tuple[float, ...]  # 1 when the target's acceleration is received, else 0
    desired_speed_mps: float = 0.0  # "cruise": the free-road speed the head holds

    @property
    def n_targets(self) -> int:
        return 1 + len(self.delay_s)


@dataclass(frozen=True)
class RowLayout:
    """The affine terms of one role: entries (k,) over its terms, and its constants."""

    target: np.ndarray  # OWN or 1.. (index into the role's targets)
    quantity: np.ndarray
    delay_steps: np.ndarray  # whole steps (fractional delays already split in two terms)
    command_weight: np.ndarray
    error_weight: np.ndarray
    constant: np.ndarray  # (2,): command and spacing error at zero states
    gap_sensitivity: np.ndarray  # (T,): the command's change per metre added to the desired
    # spacing to each target 1..T (what a transition's hidden gap does to the law)

    @property
    def n_positions(self) -> int:
        return int(np.count_nonzero(self.quantity == POSITION))


def _law_of(spec: RowSpec, spacing_extra_m: np.ndarray):
    """(law, inputs, parameters) of ``spec`` for ``affine.law_terms`` on one row."""
    delays = np.array(spec.delay_s, dtype=float)
    own = np.zeros(1, dtype=np.intp)
    if spec.law == "cruise":
        return cruise_command_mps2, (own,), dict(
            desired_speed_mps=np.array([spec.desired_speed_mps]),
            k_v=np.array([spec.params.ctg.k_v])), states_of
    if spec.law == "ctg":
        r = len(spec.delay_s)
        pred = np.arange(1, r + 1, dtype=np.intp)[None, :]
        gains = spec.params.ctg
        return ctg_command_mps2, (pred, delays[None, :], own), dict(
            spacing_m=(np.array(spec.spacing_m) + spacing_extra_m)[None, :],
            time_gap_s=np.array(spec.time_gap_s)[None, :],
            accel_weight=np.array(spec.accel_weight)[None, :],
            active=np.ones((1, r), dtype=bool),
            k_s=np.array([gains.k_s]), k_v=np.array([gains.k_v]), k_a=np.array([gains.k_a]),
        ), states_of
    cs = spec.params.cs
    coefficients = cs_coefficients(np.array([cs.q1]), np.array([cs.q3]), np.array([cs.q4]),
                                   np.array([cs.lam]), np.array([spec.accel_weight[0]]),
                                   np.array([spec.accel_weight[1]]))
    return cs_command_mps2, (np.array([1]), np.array([2]), delays, own), dict(
        pred_spacing_m=np.array([spec.spacing_m[0] + spacing_extra_m[0]]),
        lead_spacing_m=np.array([spec.spacing_m[1] + spacing_extra_m[1]]),
        coefficients=coefficients,
    ), states_of


@functools.lru_cache(maxsize=4096)
def row_layout(spec: RowSpec, step_s: float, interpolate: bool) -> RowLayout:
    def law_inputs_parameters(extra_m: np.ndarray):
        law, targets, parameters, states_of = _law_of(spec, extra_m)
        rows = np.zeros(1, dtype=np.intp)
        if spec.law == "cruise":
            (own,) = targets
            inputs = states_of("own", own, np.zeros(own.shape), (SPEED,))
        elif spec.law == "ctg":
            pred, delay_s, own = targets
            delay = delay_in_steps(delay_s, step_s, interpolate)
            inputs = [*states_of("pred", pred, delay),
                      *states_of("own", own, np.zeros(own.shape))]
        else:
            pred, lead, delays, own = targets
            pred_delay = delay_in_steps(delays[:1], step_s, interpolate)
            lead_delay = delay_in_steps(delays[1:], step_s, interpolate)
            inputs = [*states_of("pred", pred, pred_delay), *states_of("lead", lead, lead_delay),
                      *states_of("own", own, np.zeros(own.shape), (POSITION, SPEED))]
        return law, rows, inputs, parameters

    def command_at_zero_states(extra_m: np.ndarray) -> float:
        law, _, inputs, parameters = law_inputs_parameters(extra_m)
        return float(law(**{s.name: np.zeros(s.vehicle.shape) for s in inputs},
                         **parameters)[0][0])

    n = len(spec.spacing_m)
    terms, constant = law_terms(*law_inputs_parameters(np.zeros(n)))
    # the law is affine: a metre more desired spacing to target j moves only its constant
    sensitivity = np.array([command_at_zero_states(np.eye(n)[j]) - constant[0, 0]
                            for j in range(n)])
    terms = interpolated(terms)
    terms = terms.select((terms.command_weight != 0) | (terms.error_weight != 0))
    # positions first, as the controller's slots expect; the order is otherwise the law's
    order = np.argsort(terms.quantity != POSITION, kind="stable")
    terms = AffineTerms(*(c[order] for c in terms._columns()))
    return RowLayout(
        target=terms.vehicle.astype(np.intp),
        quantity=terms.quantity.astype(np.intp),
        delay_steps=terms.delay_steps.astype(np.intp),
        command_weight=terms.command_weight.copy(),
        error_weight=terms.error_weight.copy(),
        constant=constant[:, 0].copy(),
        gap_sensitivity=sensitivity,
    )


def ctg_spec(params: PlatoonParams, member: int, pred_lengths_m: tuple[float, ...],
             accel_weight: tuple[float, ...]) -> RowSpec:
    """Member ``member`` under its (multiple-predecessor) CTG law, looking at the r
    vehicles ahead whose lengths are ``pred_lengths_m`` (nearest first; r may be fewer
    than the law's r_i where fewer are in reach)."""
    law = params.member_law(member)
    if law.law != "ctg" or len(pred_lengths_m) > law.predecessors:
        raise ValueError(f"member {member} of a {params.system} platoon runs the {law.law} "
                         f"law on {law.predecessors} vehicle(s) ahead, not CTG on "
                         f"{len(pred_lengths_m)}")
    return _ctg_row(params, law, pred_lengths_m, accel_weight)


def sensor_only_spec(params: PlatoonParams, time_gap_s: float, pred_length_m: float) -> RowSpec:
    """The degraded mode's law (``MemberLaw.sensor_only_ctg``): Eq. 6 on the predecessor
    of ``pred_length_m`` with the CTG gains of ``params`` and the time gap ``time_gap_s``."""
    law = MemberLaw.sensor_only_ctg(1, time_gap_s)
    degraded = params.with_(ctg=replace(params.ctg, time_gap_s=time_gap_s))
    return _ctg_row(degraded, law, (pred_length_m,), law.accel_weights(True))


def _ctg_row(params: PlatoonParams, law: MemberLaw, pred_lengths_m: tuple[float, ...],
             accel_weight: tuple[float, ...]) -> RowSpec:
    g, d = params.delays.g_s, params.vehicle.standstill_gap_m
    r = len(pred_lengths_m)
    js = range(1, r + 1)
    return RowSpec(
        law="ctg", params=params,
        delay_s=tuple(j * g for j in js),
        spacing_m=tuple(float(sum(pred_lengths_m[:j])) + j * d for j in js),
        time_gap_s=law.spacing_time_gaps_s[:r],
        accel_weight=tuple(accel_weight),
    )


def cruise_spec(params: PlatoonParams, desired_speed_mps: float) -> RowSpec:
    """A head with nothing ahead within range, holding ``desired_speed_mps``."""
    return RowSpec(law="cruise", params=params, delay_s=(), spacing_m=(), time_gap_s=(),
                   accel_weight=(), desired_speed_mps=float(desired_speed_mps))


def cs_spec(params: PlatoonParams, pred_length_m: float, lengths_to_leader_m: tuple[float, ...],
            pred_accel_weight: float, leader_accel_weight: float) -> RowSpec:
    """The CS law of Eq. 10 behind a predecessor of ``pred_length_m``, with a leader
    ``len(lengths_to_leader_m)`` gaps ahead (the lengths of the vehicles on the way, the
    leader's included)."""
    g, d = params.delays.g_s, params.vehicle.standstill_gap_m
    hops = len(lengths_to_leader_m)
    return RowSpec(
        law="cs", params=params,
        delay_s=(g, hops * g),
        spacing_m=(pred_length_m + d, float(sum(lengths_to_leader_m)) + hops * d),
        time_gap_s=(0.0, 0.0),
        accel_weight=(float(pred_accel_weight), float(leader_accel_weight)),
    )

