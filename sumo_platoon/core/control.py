"""Decide: every law of the corridor evaluated as one weighted sum of history samples.

The laws of ``core/laws.py`` are affine in the states they read: a command is a constant
(gains times desired spacings) plus a gain times each delayed position, speed and
acceleration it looks at, and so is a spacing error. ``affine_coefficients`` reads those
gains off a law once, by evaluating it on unit states; ``Controller`` lays them out in
slots, slot t of vehicle v being one history sample (whose vehicle, which quantity, how
many steps old) with its weight in v's command and in v's spacing error. A step is then
one gather of every slot of every vehicle, positions made relative to each vehicle's own,
and one weighted sum over the slots: the same few numpy calls for one platoon or five
hundred, for any mix of laws.

The laws stay the definition: the layout is built from them alone, and is checked against
a direct evaluation of each law on random states when it is built.
"""

from __future__ import annotations

import numpy as np

from sumo_platoon.comm.surface import AgedLookups
from sumo_platoon.core.affine import AffineTerms, interpolated, law_terms, states_of
from sumo_platoon.core.history import POSITION, SPEED, StateHistory, delay_in_steps
from sumo_platoon.core.jit import kernels
from sumo_platoon.core.laws import cs_coefficients, cs_command_mps2, ctg_command_mps2
from sumo_platoon.core.topology import Topology
from sumo_platoon.errors import ParameterError

_NO_TERMS = np.zeros(0, dtype=np.intp)
_NO_WEIGHTS = np.zeros(0)


def topology_terms(topology: Topology, step_s: float, interpolate: bool):
    """The terms of every law of the corridor, and the constant (2, n): NaN for vehicles
    no law drives (their command and spacing error are undefined)."""
    ctg, cs = topology.ctg, topology.cs
    constant = np.full((2, topology.n_vehicles), np.nan)
    terms = []
    if ctg.vehicle.size:
        delay = delay_in_steps(ctg.delay_s, step_s, interpolate)
        own = np.zeros(ctg.vehicle.shape)
        t, c = law_terms(ctg_command_mps2, ctg.vehicle, [
            *states_of("pred", ctg.pred, delay), *states_of("own", ctg.vehicle, own),
        ], dict(spacing_m=ctg.spacing_m, time_gap_s=ctg.time_gap_s, accel_weight=ctg.accel_weight,
                active=ctg.active, k_s=ctg.k_s, k_v=ctg.k_v, k_a=ctg.k_a))
        terms.append(t)
        constant[:, ctg.vehicle] = c
    if cs.vehicle.size:
        pred_delay = delay_in_steps(cs.pred_delay_s, step_s, interpolate)
        lead_delay = delay_in_steps(cs.leader_delay_s, step_s, interpolate)
        own = np.zeros(cs.vehicle.shape)
        coefficients = cs_coefficients(cs.q1, cs.q3, cs.q4, cs.lam, cs.pred_accel_weight,
                                       cs.leader_accel_weight)
        t, c = law_terms(cs_command_mps2, cs.vehicle, [
            *states_of("pred", cs.pred, pred_delay), *states_of("lead", cs.leader, lead_delay),
            *states_of("own", cs.vehicle, own, (POSITION, SPEED)),  # Eq. 10 has no own a_i
        ], dict(pred_spacing_m=cs.pred_spacing_m, lead_spacing_m=cs.leader_spacing_m,
                coefficients=coefficients))
        terms.append(t)
        constant[:, cs.vehicle] = c
    return terms, constant


class Controller:
    """Commands and spacing errors of every vehicle of ``topology`` from ``history``, the
    state history the controller is laid out for (its look-ups are planned on it)."""

    def __init__(self, topology: Topology, history: StateHistory, step_s: float,
                 interpolate_delays: bool = False):
        families, self._constant = topology_terms(topology, step_s, interpolate_delays)
        n = topology.n_vehicles
        terms = None
        if families:
            terms = interpolated(AffineTerms.concatenate(families))
            terms = terms.select((terms.command_weight != 0) | (terms.error_weight != 0))
        self.terms = terms
        self._deepest = int(terms.delay_steps.max(initial=0)) if terms is not None else 0
        if self._deepest > history.capacity - 1:
            raise ParameterError(f"a delay of {self._deepest} steps exceeds the history of "
                                 f"{history.capacity - 1}")
        self._layout(history, n)

    def _layout(self, history: StateHistory, n: int) -> None:
        # slot t of vehicle v: its t-th term, the position terms first, in slots 0..P-1 for
        # every vehicle. Vehicles with fewer terms pad with weight 0 on their own current
        # position (always there, finite whenever the vehicle's state is).
        t = self.terms
        if t is None:
            t = AffineTerms(*(np.zeros(0, dtype) for dtype in (np.intp, np.intp, np.intp,
                                                                 float, float, float)))
        _require_translation_invariance(t, n)
        is_position = t.quantity == POSITION
        position_slot = _rank_within_row(t.row, is_position, n)
        other_slot = _rank_within_row(t.row, ~is_position, n)
        n_positions = int(position_slot.max(initial=-1)) + 1
        slot = np.where(is_position, position_slot, n_positions + other_slot)
        n_slots = max(1, int(slot.max(initial=-1)) + 1)
        own_position = history.plan(np.arange(n), POSITION, 0)
        self._offsets = np.broadcast_to(own_position, (n_slots, n)).copy()
        self._weights = np.zeros((2, n_slots, n))
        self._offsets[slot, t.row] = history.plan(t.vehicle, t.quantity,
                                                  t.delay_steps.astype(np.intp))
        self._weights[0, slot, t.row] = t.command_weight
        self._weights[1, slot, t.row] = t.error_weight
        self._n_position_slots = n_positions
        self._samples = np.empty((n_slots, n))
        self._out = np.empty((2, n))
        self._history = history

    @property
    def n_slots(self) -> int:
        return self._weights.shape[1]

    def __call__(self) -> tuple[np.ndarray, np.ndarray]:
        """(command, spacing error) over all vehicles from the history this controller was
        laid out for, NaN for vehicles no law drives.

        The returned arrays are reused on the next call: copy them to keep them.
        """
        history = self._history
        if history.count <= self._deepest:
            raise ParameterError("a delayed look-up reaches past the start of the history")
        samples = history.take(self._offsets, out=self._samples)
        # positions relative to the vehicle's own: the laws depend on position differences
        # only, and differences of nearby positions are exact where the products of gains
        # and absolute positions of several km would cancel only to 1e-12 of them
        relative = samples[: self._n_position_slots]
        np.subtract(relative, history.newest(POSITION), out=relative)
        np.einsum("qtn,tn->qn", self._weights, samples, out=self._out)
        self._out += self._constant
        return self._out[0], self._out[1]


def _rank_within_row(row: np.ndarray, selected: np.ndarray, n: int) -> np.ndarray:
    """0, 1, 2, ... for the selected terms of each row, in their order (-1 elsewhere)."""
    rank = np.full(row.size, -1, dtype=np.intp)
    chosen = np.flatnonzero(selected)
    order = chosen[np.argsort(row[chosen], kind="stable")]
    count = np.bincount(row[order], minlength=n)
    first = np.concatenate([[0], np.cumsum(count)[:-1]]).astype(np.intp)
    rank[order] = np.arange(order.size) - np.repeat(first, count)
    return rank


def _require_translation_invariance(terms: AffineTerms, n: int) -> None:
    """Every row's position weights must add up to zero (to rounding): a spacing policy
    sees positions only as differences, which is what lets the layout subtract each
    vehicle's own position before it weighs the others."""
    is_position = terms.quantity == POSITION
    for weights in (terms.command_weight, terms.error_weight):
        w = np.where(is_position, weights, 0.0)
        total = np.bincount(terms.row, weights=w, minlength=n)
        size = np.bincount(terms.row, weights=np.abs(w), minlength=n)
        if np.any(np.abs(total) > 1e-9 * np.maximum(size, 1e-300)):
            raise ValueError("a law depends on absolute positions, not only on their differences")


class SlotController:
    """The controller of a fleet whose members and laws change while it runs.

    Column v of the layout is slot v of the fleet; ``assign`` lays one role's terms
    (``core.roles.RowLayout``) into it with the slots of its targets, ``clear`` empties
    it (NaN command: no law drives the slot). A step is the same gather, subtraction and
    weighted sum as ``Controller``'s, compiled (``core.step_kernels.weighted_sum``: the
    static ``Controller`` stays numpy, the reference integrator's and the stability
    analysis's, and so an oracle independent of it); a membership change touches only the
    columns that changed.
    """

    def __init__(self, history: StateHistory, n_positions: int = 4, n_others: int = 8):
        self._history = history
        self._kernels = kernels()
        self._capacity = 0
        self._n_positions = 0
        self._n_others = 0
        self._resize(history.n_vehicles, n_positions, n_others)

    @property
    def n_slots(self) -> int:
        return self._n_positions + self._n_others

    def _resize(self, capacity: int, n_positions: int, n_others: int) -> None:
        old = (self._capacity, self._n_positions, self._n_others)
        shape = (n_positions + n_others, capacity)
        target = np.broadcast_to(np.arange(capacity, dtype=np.intp)[None, :], shape).copy()
        quantity = np.full(shape, POSITION, dtype=np.intp)
        delay = np.zeros(shape, dtype=np.intp)
        link = np.full(shape, -1, dtype=np.intp)
        weights = np.zeros((2, *shape))
        constant = np.full((2, capacity), np.nan)
        if old[0]:
            c, p, o = old
            for new_rows, old_rows in ((slice(0, p), slice(0, p)),
                                       (slice(n_positions, n_positions + o), slice(p, p + o))):
                target[new_rows, :c] = self._target[old_rows]
                quantity[new_rows, :c] = self._quantity[old_rows]
                delay[new_rows, :c] = self._delay[old_rows]
                link[new_rows, :c] = self._link[old_rows]
                weights[:, new_rows, :c] = self._weights[:, old_rows]
            constant[:, :c] = self._constant
        self._target, self._quantity, self._delay = target, quantity, delay
        self._weights, self._constant = weights, constant
        self._link = link  # per term: the link slot it is received on, -1 where sensed
        self._aged = None
        self._capacity, self._n_positions, self._n_others = capacity, n_positions, n_others
        self._offsets = self._history.plan(target, quantity, delay)
        self._out = np.empty((2, capacity))
        # the last step's (command, spacing error) per slot, the rows of ``_out``
        self.command_mps2, self.spacing_error_m = self._out

    def grow(self) -> None:
        """Follow the history after it was resized to more vehicles."""
        self._resize(self._history.n_vehicles, self._n_positions, self._n_others)

    def assign(self, slot: int, layout, targets: np.ndarray, anchors_m: np.ndarray,
               term_links: np.ndarray | None = None) -> None:
        """Slot ``slot`` runs ``layout``; ``targets[t]`` is the slot of the role's target t
        (``targets[0]`` = ``slot`` itself) and ``anchors_m[t]`` what to add to the target's
        position relative to the slot's own (positions are each vehicle's odometer).
        ``term_links`` (per term of ``layout``): the link slot each term is received on
        (-1: sensed), whose extra age the gather adds to the planned delay."""
        n_pos = layout.n_positions
        n_other = layout.target.size - n_pos
        if n_pos > self._n_positions or n_other > self._n_others:
            self._resize(self._capacity, max(n_pos, self._n_positions),
                         max(n_other, self._n_others))
        if term_links is None:
            term_links = np.full(layout.target.size, -1, dtype=np.intp)
        self._lay(slot, n_pos, np.asarray(targets, dtype=np.intp), layout.target,
                  layout.quantity, layout.delay_steps, term_links, layout.command_weight,
                  layout.error_weight)
        # a layout holds its positions first (core/roles.py), so they are its first n_pos
        anchor = np.asarray(anchors_m, dtype=float)[layout.target[:n_pos]]
        self._constant[0, slot] = layout.constant[0] + layout.command_weight[:n_pos] @ anchor
        self._constant[1, slot] = layout.constant[1] + layout.error_weight[:n_pos] @ anchor

    def clear(self, slot: int) -> None:
        self._lay(slot, 0, _NO_TERMS, _NO_TERMS, _NO_TERMS, _NO_TERMS, _NO_TERMS, _NO_WEIGHTS,
                  _NO_WEIGHTS)
        self._constant[:, slot] = np.nan

    def _lay(self, slot: int, n_pos: int, role_targets, layout_target, layout_quantity,
             layout_delay, term_links, command_weight, error_weight) -> None:
        """One compiled call (``step_kernels.lay_column``): the column emptied, the terms
        laid in, its look-ups planned, as ``StateHistory.plan`` would."""
        history = self._history
        self._aged = None
        deepest = self._kernels.lay_column(
            slot, n_pos, self._n_positions, role_targets, layout_target, layout_quantity,
            layout_delay, np.asarray(term_links, dtype=np.intp), command_weight, error_weight,
            self._target, self._quantity, self._delay, self._link, self._weights,
            self._offsets, POSITION, history.capacity, 3 * history.n_vehicles,
            history.n_vehicles)
        if deepest != -1:  # the kernel says -1 when every delay lies inside
            raise ParameterError(f"a delayed look-up of {deepest} steps exceeds the history "
                                 f"of {history.capacity - 1}")

    def __call__(self, extra_age_steps: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
        """(command, spacing error) of every slot, NaN where no law drives it; reused arrays.

        ``extra_age_steps`` (per link slot, ``LinkTable.advance``): each communicated term
        reads its sample that much older than planned (``comm.surface.AgedLookups``, planned
        again only after a column changed); None: every look-up at its planned delay."""
        history = self._history
        self._kernels.weighted_sum(history.flat, history.newest_base,
                                   self.offsets(extra_age_steps), self._weights,
                                   self._constant, self._n_positions, self._out)
        return self.command_mps2, self.spacing_error_m

    def law_inputs(self) -> tuple:
        """What ``core.step_kernels.shape_and_actuate`` computes this step's laws from, in
        its order (every look-up at its planned delay), and ``out``, whose rows are
        ``command_mps2`` and ``spacing_error_m``: the law's results, which the limiters
        shape in place."""
        history = self._history
        return (history.flat, history.newest_base, self._offsets, self._weights,
                self._constant, self._n_positions, self._out)

    def offsets(self, extra_age_steps: np.ndarray | None = None) -> np.ndarray:
        """The planned look-ups, or with ``extra_age_steps`` the aged ones (see
        ``__call__``)."""
        if extra_age_steps is None:
            return self._offsets
        if self._aged is None:
            history = self._history
            self._aged = AgedLookups(self._offsets, self._delay, self._link,
                                     3 * history.n_vehicles, history.capacity)
        return self._aged(extra_age_steps)
