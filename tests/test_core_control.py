"""core/control.py against independent answers: the slot controller's columns against a
direct evaluation of the pure laws on the history, and the layout helpers on hand cases
(the affine read-off itself: tests/test_core_affine.py)."""

from dataclasses import replace

import numpy as np
import pytest

from sumo_platoon.core.affine import AffineTerms
from sumo_platoon.core.control import (
    SlotController,
    _rank_within_row,
    _require_translation_invariance,
)
from sumo_platoon.core.history import ACCEL, POSITION, StateHistory
from sumo_platoon.core.laws import cs_coefficients, cs_command_mps2, ctg_command_mps2
from sumo_platoon.core.roles import cruise_spec, cs_spec, ctg_spec, row_layout
from sumo_platoon.errors import ParameterError
from sumo_platoon.presets import preset

STEP = 0.1


def _history(n, interpolate=False, steps=30, seed=0):
    history = StateHistory(n, 2.0, STEP, interpolate)
    rng = np.random.default_rng(seed)
    base = rng.uniform(500.0, 3000.0, n)  # odometers of several km: relative positions matter
    for _ in range(steps):
        history.push(base + rng.normal(scale=3.0, size=n), 20 + rng.normal(size=n),
                     rng.normal(size=n))
    return history


def _state(history, vehicle, delay_steps):
    p, v, a = history.lookup(np.array([vehicle]), np.array([float(delay_steps)]))
    return p[0], v[0], a[0]


def _direct(history, spec, slot, targets, anchors_m):
    """The law of ``spec`` evaluated directly on the history (command, spacing error)."""
    own_p, own_v, own_a = _state(history, slot, 0)
    own_p += anchors_m[0]
    if spec.law == "cruise":
        return spec.params.ctg.k_v * (spec.desired_speed_mps - own_v), 0.0
    looked = []
    for j, delay_s in enumerate(spec.delay_s, start=1):
        p, v, a = _state(history, targets[j], delay_s / STEP)
        looked.append((p + anchors_m[j], v, a))
    if spec.law == "ctg":
        g = spec.params.ctg
        pred = np.array(looked).T[:, None, :]  # (3, 1, R)
        u, e = ctg_command_mps2(pred[0], pred[1], pred[2], np.array([own_p]), np.array([own_v]),
                                np.array([own_a]), np.array([spec.spacing_m]),
                                np.array([spec.time_gap_s]), np.array([spec.accel_weight]),
                                np.ones((1, len(spec.delay_s)), bool), np.array([g.k_s]),
                                np.array([g.k_v]), np.array([g.k_a]))
        return u[0], e[0]
    cs = spec.params.cs
    c = cs_coefficients(cs.q1, cs.q3, cs.q4, cs.lam, spec.accel_weight[0], spec.accel_weight[1])
    (pp, pv, pa), (lp, lv, la) = looked
    u, e = cs_command_mps2(pp, pv, pa, lp, lv, la, own_p, own_v, spec.spacing_m[0],
                           spec.spacing_m[1], c)
    return u, e


def _specs():
    ctg = preset("ctg-r2-5.2")
    hybrid = preset("hybrid-5.2")
    return {
        "ctg": ctg_spec(ctg, 3, (5.0, 4.5), (1.0, 0.0)),
        "cs": cs_spec(hybrid, 4.5, (4.5, 5.0), 1.0, 1.0),
        "cruise": cruise_spec(ctg, 27.0),
    }


def _assign_and_check(controller, history, spec, slot, targets, anchors, interpolate=False):
    controller.assign(slot, row_layout(spec, STEP, interpolate), np.array(targets),
                      np.array(anchors))
    u, e = controller()
    want_u, want_e = _direct(history, spec, slot, targets, anchors)
    assert u[slot] == pytest.approx(want_u, rel=1e-9, abs=1e-9)
    assert e[slot] == pytest.approx(want_e, rel=1e-9, abs=1e-9)
    return u.copy(), e.copy()


def test_slot_columns_equal_the_laws_evaluated_directly_with_anchors():
    history = _history(7)
    controller = SlotController(history)
    specs = _specs()
    anchors = np.array([0.0, -1800.0, 650.0])  # the targets' odometers relative to the slot's
    _assign_and_check(controller, history, specs["ctg"], 5, [5, 2, 6], anchors)
    _assign_and_check(controller, history, specs["cs"], 3, [3, 0, 1], anchors)
    u, e = _assign_and_check(controller, history, specs["cruise"], 1, [1], anchors[:1])
    # every column still its own law after the others were laid out
    for spec, slot, targets in ((specs["ctg"], 5, [5, 2, 6]), (specs["cs"], 3, [3, 0, 1])):
        want = _direct(history, spec, slot, targets, anchors)
        assert (u[slot], e[slot]) == pytest.approx(want, rel=1e-9, abs=1e-9)
    # the anchors enter as the position weights times the anchor: a nonzero own anchor counts
    shifted = np.array([40.0, -1800.0, 650.0])
    _assign_and_check(controller, history, specs["ctg"], 5, [5, 2, 6], shifted)
    # columns no law drives are NaN in both outputs
    for slot in (0, 2, 4, 6):
        assert np.isnan(u[slot]) and np.isnan(e[slot])
    # and a new push is read: the result follows the history, not a copy of it
    history.push(np.arange(7.0) * 30, np.full(7, 10.0), np.linspace(-1, 1, 7))
    _assign_and_check(controller, history, specs["cs"], 3, [3, 0, 1], anchors)
    want = _direct(history, specs["ctg"], 5, [5, 2, 6], shifted)
    assert controller()[0][5] == pytest.approx(want[0], rel=1e-9, abs=1e-9)


def test_fractional_delays_are_interpolated_in_the_slots():
    history = _history(5, interpolate=True)
    controller = SlotController(history)
    spec = replace(_specs()["ctg"], delay_s=(0.25, 0.47))  # 2.5 and 4.7 steps
    layout = row_layout(spec, STEP, True)
    assert layout.target.size > row_layout(_specs()["ctg"], STEP, False).target.size
    _assign_and_check(controller, history, spec, 4, [4, 0, 2], np.array([0.0, 7.0, -3.0]),
                      interpolate=True)


def test_clear_gives_nan_and_leaves_the_other_columns():
    history = _history(5)
    controller = SlotController(history)
    specs = _specs()
    before_u, before_e = _assign_and_check(controller, history, specs["ctg"], 2, [2, 1, 0],
                                           np.zeros(3))
    _assign_and_check(controller, history, specs["cs"], 4, [4, 2, 0], np.zeros(3))
    controller.clear(4)
    u, e = controller()
    assert np.isnan(u[4]) and np.isnan(e[4])
    assert u[2] == before_u[2] and e[2] == before_e[2]
    # a cleared column reassigned reads its law again
    _assign_and_check(controller, history, specs["cruise"], 4, [4], np.zeros(1))


def test_growth_keeps_earlier_columns_bit_identical():
    history = _history(4)
    # room for no position and one other term: every law below makes it grow
    controller = SlotController(history, n_positions=0, n_others=1)
    specs = _specs()
    u0, e0 = _assign_and_check(controller, history, specs["cruise"], 0, [0], np.zeros(1))
    assert controller.n_slots == 1
    u1, e1 = _assign_and_check(controller, history, specs["ctg"], 3, [3, 2, 1],
                               np.array([0.0, 12.0, 25.0]))
    layout = row_layout(specs["ctg"], STEP, False)
    assert controller.n_slots == layout.target.size  # 3 positions + 6 others
    assert u1[0] == u0[0] and e1[0] == e0[0]
    _assign_and_check(controller, history, specs["cs"], 2, [2, 1, 0], np.array([0.0, 3.0, 9.0]))
    u2, e2 = controller()
    u2, e2 = u2.copy(), e2.copy()
    history.resize(9)
    controller.grow()
    u3, e3 = controller()
    assert u3.shape == (9,)
    for slot in (0, 2, 3):
        assert u3[slot] == u2[slot] and e3[slot] == e2[slot]
    assert np.isnan(u3[[1, 4, 5, 6, 7, 8]]).all() and np.isnan(e3[4:]).all()
    # a new column after growth reads its own law, on a vehicle the history just got
    history.push(np.arange(9.0) * 25, np.full(9, 15.0), np.linspace(-2, 2, 9))
    _assign_and_check(controller, history, specs["ctg"], 8, [8, 3, 0], np.array([0.0, 4.0, 8.0]))
    _assign_and_check(controller, history, specs["cs"], 2, [2, 1, 0], np.array([0.0, 3.0, 9.0]))


def test_links_age_only_the_communicated_terms():
    history = _history(5)
    controller = SlotController(history)
    spec = _specs()["ctg"]
    layout = row_layout(spec, STEP, False)
    targets, anchors = np.array([4, 3, 1]), np.zeros(3)
    links = np.where(layout.target == 2, 0, -1)  # predecessor 2's terms come on link slot 0
    controller.assign(4, layout, targets, anchors, term_links=links)
    perfect = controller()[0][4]
    assert perfect == pytest.approx(_direct(history, spec, 4, targets, anchors)[0], rel=1e-9)
    assert controller(np.array([0]))[0][4] == perfect
    aged = controller(np.array([3]))[0][4]
    aged_spec = replace(spec, delay_s=(spec.delay_s[0], spec.delay_s[1] + 3 * STEP))
    assert aged == pytest.approx(_direct(history, aged_spec, 4, targets, anchors)[0], rel=1e-9)
    assert aged != perfect
    # a column laid out without links (sensed) is not aged, nor is one reassigned so
    cruise = _specs()["cruise"]
    controller.assign(1, row_layout(cruise, STEP, False), np.array([1]), np.zeros(1))
    controller.assign(4, layout, targets, anchors)
    for extra in (np.array([0]), np.array([3])):
        u = controller(extra)[0]
        assert u[4] == perfect
        assert u[1] == pytest.approx(_direct(history, cruise, 1, [1], np.zeros(1))[0], rel=1e-12)


def test_padding_reads_the_newest_own_position_only():
    # a slot's unused terms weigh 0 on its own current position: a vehicle whose past
    # position is unknown (NaN) still gets a finite command from a law that does not read it
    history = _history(4)
    n = 4
    position = np.array([300.0, 270.0, 240.0, 210.0])
    history.push(np.array([300.0, 270.0, np.nan, np.nan]), np.full(n, 20.0), np.zeros(n))
    history.push(position, np.full(n, 20.0), np.zeros(n))
    controller = SlotController(history)
    specs = _specs()
    controller.assign(0, row_layout(specs["ctg"], STEP, False), np.array([0, 1, 1]), np.zeros(3))
    controller.assign(2, row_layout(specs["cruise"], STEP, False), np.array([2]), np.zeros(1))
    u = controller()[0]
    assert u[2] == pytest.approx(specs["cruise"].params.ctg.k_v * (27.0 - 20.0), rel=1e-12)
    controller.clear(3)
    controller.assign(3, row_layout(specs["cruise"], STEP, False), np.array([3]), np.zeros(1))
    assert controller()[0][3] == u[2]


def test_static_padding_reads_the_newest_own_position_only():
    from sumo_platoon.core.control import Controller

    topology = _topology("ctg-r2-5.2", 4)  # member 1 has one predecessor: padded slots
    history = StateHistory(topology.n_vehicles, 0.2, STEP)
    controller = Controller(topology, history, STEP)
    n = topology.n_vehicles
    for k in range(history.capacity):
        p = 1000.0 - 20.0 * np.arange(n) + 2.0 * k
        if k == history.capacity - 2:
            p[1] = np.nan  # member 1's position one step ago: read by no term of its law
        history.push(p, np.full(n, 20.0), np.zeros(n))
    command, _ = controller()
    assert np.isfinite(command[1])


def test_rank_within_row_by_hand():
    row = np.array([2, 0, 2, 1, 0, 2])
    selected = np.array([True, True, False, True, True, True])
    assert _rank_within_row(row, selected, 3).tolist() == [0, 0, -1, 0, 1, 1]
    assert _rank_within_row(row, ~selected, 3).tolist() == [-1, -1, 0, -1, -1, -1]
    assert _rank_within_row(row, np.zeros(6, bool), 4).tolist() == [-1] * 6


def _terms(command, error, quantity=None):
    k = len(command)
    return AffineTerms(row=np.zeros(k, np.intp), vehicle=np.arange(k),
                       quantity=np.full(k, POSITION) if quantity is None else np.array(quantity),
                       delay_steps=np.zeros(k), command_weight=np.array(command, float),
                       error_weight=np.array(error, float))


def test_translation_invariance_both_sides():
    _require_translation_invariance(_terms([0.1, 0.1, -0.2], [1.0, 0.0, -1.0]), 1)
    # rounding: 1e-12 of the weights passes, 1e-8 does not (the bound is 1e-9 of them)
    _require_translation_invariance(_terms([1.0, -1.0 + 2e-12], [1.0, -1.0]), 1)
    with pytest.raises(ValueError, match="absolute positions"):
        _require_translation_invariance(_terms([1.0, -1.0 + 2e-8], [1.0, -1.0]), 1)
    # the bound is relative to the weights' size: 1e-10 of weights of 1e4 passes
    _require_translation_invariance(_terms([1e4, -1e4 + 2e-6], [1.0, -1.0]), 1)
    # and it is 1e-9 of them, not 1 % more: 1.005e-9 of them is refused, 0.995e-9 passes
    with pytest.raises(ValueError, match="absolute positions"):
        _require_translation_invariance(_terms([1.0, -(1.0 - 2.01e-9)], [1.0, -1.0]), 1)
    _require_translation_invariance(_terms([1.0, -(1.0 - 1.99e-9)], [1.0, -1.0]), 1)
    # the spacing error is held to it too, and only position terms count
    with pytest.raises(ValueError, match="absolute positions"):
        _require_translation_invariance(_terms([1.0, -1.0], [1.0, -0.5]), 1)
    _require_translation_invariance(_terms([1.0, -1.0, 3.0], [1.0, -1.0, 2.0],
                                           [POSITION, POSITION, ACCEL]), 1)
    with pytest.raises(ValueError, match="absolute positions"):
        _require_translation_invariance(_terms([1.0, 3.0], [1.0, -1.0], [POSITION, ACCEL]), 1)
    # a row with no position terms at all is invariant
    _require_translation_invariance(_terms([], []), 2)


def test_slot_controller_refuses_a_history_too_short_for_the_controller():
    history = StateHistory(3, 0.2, STEP)  # capacity 4: delays up to 3 steps
    controller = SlotController(history)
    spec = _specs()["ctg"]
    with pytest.raises(ParameterError, match="exceeds the history"):
        controller.assign(2, row_layout(replace(spec, delay_s=(0.1, 0.4)), STEP, False),
                          np.array([2, 1, 0]), np.zeros(3))


# -- the static corridor's Controller: the delay layout ----------------------------------
def _topology(name, size, **delays):
    from sumo_platoon.core.topology import build_topology
    from sumo_platoon.params import DelayParams

    params = preset(name, size=size)
    if delays:
        params = params.with_(delays=DelayParams(**delays))
    return build_topology([params])


def test_zero_delays_need_one_sample_only():
    from sumo_platoon.core.control import Controller

    topology = _topology("cs-5.2", 3, sensor_delay_s=0.0, communication_delay_s=0.0,
                         leader_comm_delay_per_hop_s=0.0)
    history = StateHistory(topology.n_vehicles, 0.0, STEP)
    controller = Controller(topology, history, STEP)
    history.push(np.array([100.0, 80.0, 55.0, 33.0]), np.array([20.0, 21.0, 19.5, 18.0]),
                 np.array([0.5, -0.2, 0.1, 0.3]))
    command, error = controller()
    cs = topology.cs
    p, v, a = history.lookup(np.arange(4), np.zeros(4))
    c = cs_coefficients(cs.q1, cs.q3, cs.q4, cs.lam, cs.pred_accel_weight, cs.leader_accel_weight)
    u, e = cs_command_mps2(p[cs.pred], v[cs.pred], a[cs.pred], p[cs.leader], v[cs.leader],
                           a[cs.leader], p[cs.vehicle], v[cs.vehicle], cs.pred_spacing_m,
                           cs.leader_spacing_m, c)
    np.testing.assert_allclose(command[cs.vehicle], u, rtol=1e-12)
    np.testing.assert_allclose(error[cs.vehicle], e, rtol=1e-12)
    assert np.isnan(command[0]) and np.isnan(error[0])


def test_deepest_delay_against_the_history_both_sides():
    from sumo_platoon.core.control import Controller

    topology = _topology("ctg-r2-5.2", 4)  # delays g = 0.1 s and 2 g: 2 steps deep
    deep = Controller(topology, StateHistory(topology.n_vehicles, 0.1, STEP), STEP)  # capacity 3
    with pytest.raises(ParameterError, match="a delay of 2 steps exceeds the history of 1"):
        Controller(topology, StateHistory(topology.n_vehicles, 0.0, STEP), STEP)
    history = deep._history
    n = topology.n_vehicles
    for k in range(2):
        history.push(np.arange(n) * -20.0 + k, np.full(n, 10.0), np.zeros(n))
        with pytest.raises(ParameterError, match="reaches past the start"):
            deep()
    history.push(np.arange(n) * -20.0 + 2, np.full(n, 10.0), np.zeros(n))
    assert np.isfinite(deep()[0][1:]).all()


def test_terms_of_zero_weight_take_no_slot():
    from sumo_platoon.core.control import Controller, topology_terms

    # r = 2 with members that have one predecessor only: their second terms weigh nothing
    topology = _topology("ctg-r2-5.2", 4)
    families, _ = topology_terms(topology, STEP, False)
    every = AffineTerms.concatenate(families)
    zero = (every.command_weight == 0) & (every.error_weight == 0)
    assert zero.sum() == 3
    controller = Controller(topology, StateHistory(topology.n_vehicles, 0.2, STEP), STEP)
    assert controller.terms.row.size == every.row.size - 3
    kept = controller.terms
    assert np.all((kept.command_weight != 0) | (kept.error_weight != 0))


def test_padding_grown_into_a_column_is_not_aged_by_a_link():
    # slot 2 cruises (its one own-speed term); a CTG column laid out after it grows every
    # column's room, so slot 2 gains padding terms: they read its newest position, never one
    # aged by link slot 0's extra age (one step back its position is NaN)
    history = _history(4)
    n = 4
    history.push(np.array([300.0, 270.0, np.nan, np.nan]), np.full(n, 20.0), np.zeros(n))
    history.push(np.array([300.0, 270.0, 240.0, 210.0]), np.full(n, 20.0), np.zeros(n))
    controller = SlotController(history, n_positions=1, n_others=1)
    specs = _specs()
    controller.assign(2, row_layout(specs["cruise"], STEP, False), np.array([2]), np.zeros(1))
    ctg = row_layout(specs["ctg"], STEP, False)
    assert ctg.n_positions > 1 and ctg.target.size - ctg.n_positions > 1  # the room grows
    controller.assign(0, ctg, np.array([0, 1, 1]), np.zeros(3))
    want = specs["cruise"].params.ctg.k_v * (27.0 - 20.0)
    for extra in (None, np.array([1]), np.array([2])):
        u = controller(extra)[0]
        assert u[2] == pytest.approx(want, rel=1e-12) and np.isfinite(u[0])


# -- the compiled column writer (core/step_kernels.lay_column) on hand numbers ---------------
def _garbage_columns(n_rows, capacity):
    shape = (n_rows, capacity)
    return (np.full(shape, 7, dtype=np.intp), np.full(shape, 2, dtype=np.intp),
            np.full(shape, 9, dtype=np.intp), np.full(shape, 5, dtype=np.intp),
            np.full((2, *shape), 3.5), np.full(shape, -99, dtype=np.intp))


def test_a_column_is_emptied_then_laid_and_planned_by_hand():
    from sumo_platoon.core import step_kernels as k

    target, quantity, delay, link, weights, offsets = _garbage_columns(5, 6)
    # history: capacity 4 steps, 6 vehicles, row of 18 samples; positions in rows 0..2
    deepest = k.lay_column(
        3, 2, 3, np.array([3, 1, 0]), np.array([1, 2, 0]), np.array([0, 0, 1]),
        np.array([1, 3, 0]), np.array([-1, 2, -1]), np.array([0.5, -0.25, 2.0]),
        np.array([1.0, 0.0, -1.0]), target, quantity, delay, link, weights, offsets,
        0, 4, 18, 6)
    assert deepest == -1
    col = slice(None), 3
    assert target[col].tolist() == [1, 0, 3, 3, 3]  # two positions, the own speed in row 3
    assert quantity[col].tolist() == [0, 0, 0, 1, 0]
    assert delay[col].tolist() == [1, 3, 0, 0, 0]
    assert link[col].tolist() == [-1, 2, -1, -1, -1]
    assert weights[0, :, 3].tolist() == [0.5, -0.25, 0.0, 2.0, 0.0]
    assert weights[1, :, 3].tolist() == [1.0, 0.0, 0.0, -1.0, 0.0]
    # (capacity - delay) x row size + quantity x vehicles + target, as StateHistory.plan
    assert offsets[col].tolist() == [3 * 18 + 1, 1 * 18 + 0, 4 * 18 + 3, 4 * 18 + 6 + 3,
                                     4 * 18 + 3]
    # the other columns are untouched
    assert (target[:, [0, 1, 2, 4, 5]] == 7).all() and (offsets[:, [0, 5]] == -99).all()


def test_a_column_reports_a_delay_outside_the_history_both_sides():
    from sumo_platoon.core import step_kernels as k

    def lay(delay_steps):
        target, quantity, delay, link, weights, offsets = _garbage_columns(2, 2)
        return k.lay_column(0, 1, 1, np.array([0, 1]), np.array([1, 0]), np.array([0, 1]),
                            np.array(delay_steps), np.array([-1, -1]), np.ones(2), np.ones(2),
                            target, quantity, delay, link, weights, offsets, 0, 4, 6, 2)

    assert lay([3, 0]) == -1  # capacity - 1: the deepest sample the history holds
    assert lay([4, 0]) == 4
    assert lay([2, 5]) == 5
    assert lay([-1, 0]) == 0  # below zero: outside too (reported by the deepest, 0)


def test_a_history_exactly_deep_enough_takes_the_column():
    history = StateHistory(3, 0.3, STEP)  # capacity 5: delays up to 4 steps
    controller = SlotController(history)
    spec = _specs()["ctg"]
    controller.assign(2, row_layout(replace(spec, delay_s=(0.1, 0.4)), STEP, False),
                      np.array([2, 1, 0]), np.zeros(3))
    assert int(controller._delay[:, 2].max()) == history.capacity - 1
