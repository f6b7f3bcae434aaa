"""core/roles.py by hand through its public functions: the CTG spec of a member asking
its member law (refusing another law), the sensor-only spec, the specs' delays, spacings and time gaps, and a role's layout against the pure laws
evaluated directly (commands, spacing errors and the sensitivity to the desired spacing)."""

from __future__ import annotations

import numpy as np
import pytest

from sumo_platoon.core.history import ACCEL, POSITION, SPEED
from sumo_platoon.core.laws import cs_coefficients, cs_command_mps2, ctg_command_mps2
from sumo_platoon.core.roles import (
    OWN,
    cruise_spec,
    cs_spec,
    ctg_spec,
    row_layout,
    sensor_only_spec,
)
from sumo_platoon.presets import preset

STEP = 0.1
CTG3 = preset("ctg-r3-5.2")  # h_leader 0.594 s, h_follower 0.198 s, L = d = 5 m, g = 0.1 s
HYBRID = preset("hybrid-5.2")


def test_ctg_spec_asks_the_member_law_and_refuses_another_law():
    # the CTG time gaps come from PlatoonParams.member_law (tests/test_member_law.py)
    assert ctg_spec(HYBRID, 1, (4.0,), (1.0,)).time_gap_s == (HYBRID.ctg.time_gap_s,)
    with pytest.raises(ValueError, match="runs the cs law"):
        ctg_spec(HYBRID, 2, (4.0,), (1.0,))  # a hybrid follower runs the CS law
    with pytest.raises(ValueError, match="on 2 vehicle"):
        ctg_spec(CTG3, 2, (4.0, 4.0, 4.0), (1.0, 1.0, 1.0))  # member 2 has 2 ahead, not 3
    assert len(ctg_spec(CTG3, 2, (4.0, 4.0), (1.0, 1.0)).time_gap_s) == 2


def test_sensor_only_spec_is_eq6_on_the_predecessor_without_its_acceleration():
    cs = preset("cs-5.2")  # any system: the degraded law is CTG whatever the platoon runs
    spec = sensor_only_spec(cs, 2.5, 4.0)
    assert spec.law == "ctg" and spec.n_targets == 2
    assert spec.delay_s == (cs.delays.g_s,) and spec.accel_weight == (0.0,)
    assert spec.spacing_m == (4.0 + cs.vehicle.standstill_gap_m,) and spec.time_gap_s == (2.5,)
    # the vType's own CTG gains, the time gap replaced
    assert spec.params.ctg.time_gap_s == 2.5 and spec.params.ctg.k_v == cs.ctg.k_v
    assert spec.params.system == "cs" and spec.params.cs == cs.cs


def test_ctg_spec_sums_lengths_gaps_and_time_gaps_over_the_gaps_in_between():
    spec = ctg_spec(CTG3, 3, (4.0, 6.0, 7.0), (1.0, 0.0, 1.0))
    assert spec.law == "ctg" and spec.n_targets == 4
    assert spec.delay_s == pytest.approx((0.1, 0.2, 0.3))
    # to predecessor j: lengths of the j vehicles ahead + j standstill gaps of 5 m
    assert spec.spacing_m == pytest.approx((4 + 5, 10 + 10, 17 + 15))
    # member 3: its own h_follower, + member 2's, + the head's h_leader
    assert spec.time_gap_s == pytest.approx((0.198, 0.396, 0.396 + 0.594))
    assert spec.accel_weight == (1.0, 0.0, 1.0)
    head = ctg_spec(CTG3, 1, (4.0,), (1.0,))
    assert head.time_gap_s == pytest.approx((0.594,)) and head.n_targets == 2


def test_cs_and_cruise_specs():
    spec = cs_spec(HYBRID, 4.0, (4.0, 6.0, 8.0), 1.0, 0.0)
    # predecessor 1 step of g away, the leader 3 hops: 3 g; lengths 4 + 6 + 8 and 3 gaps
    assert spec.delay_s == pytest.approx((0.1, 0.3))
    d = HYBRID.vehicle.standstill_gap_m
    assert spec.spacing_m == pytest.approx((4.0 + d, 18.0 + 3 * d))
    assert spec.time_gap_s == (0.0, 0.0) and spec.accel_weight == (1.0, 0.0)
    cruise = cruise_spec(HYBRID, 27)
    assert cruise.desired_speed_mps == 27.0 and isinstance(cruise.desired_speed_mps, float)
    assert cruise.n_targets == 1 and cruise.law == "cruise"


def _evaluate(layout, states):
    """The layout's command and spacing error on states[target][quantity] (delays ignored)."""
    values = np.array([states[t][q] for t, q in zip(layout.target, layout.quantity, strict=True)])
    return (layout.command_weight @ values + layout.constant[0],
            layout.error_weight @ values + layout.constant[1])


def _states(rng, n_targets):
    return [{POSITION: rng.uniform(-50, 50), SPEED: rng.uniform(0, 30), ACCEL: rng.uniform(-2, 2)}
            for _ in range(n_targets)]


def test_ctg_layout_against_eq_6_evaluated_directly():
    spec = ctg_spec(CTG3, 3, (4.0, 6.0, 7.0), (1.0, 0.0, 1.0))
    layout = row_layout(spec, STEP, False)
    # own position, own speed, own accel; each predecessor's position, speed (and accel if
    # received): positions first, as the controller's slots expect
    assert layout.n_positions == 4
    assert (layout.quantity[:4] == POSITION).all() and (layout.quantity[4:] != POSITION).all()
    assert set(layout.target[layout.quantity == POSITION]) == {OWN, 1, 2, 3}
    assert sorted(layout.delay_steps[layout.target == 3].tolist()) == [3, 3, 3]
    # 11 terms: own position, speed, acceleration; each predecessor's position and speed, and
    # the accelerations of the two that are received (predecessor 2's weighs 0: dropped)
    assert layout.target.size == 11 and (layout.command_weight != 0).all()
    assert sorted(layout.target[layout.quantity == ACCEL].tolist()) == [0, 1, 3]
    rng = np.random.default_rng(1)
    for _ in range(3):
        s = _states(rng, 4)
        g = CTG3.ctg
        col = np.array
        u, e = ctg_command_mps2(
            col([[s[j][POSITION] for j in (1, 2, 3)]]), col([[s[j][SPEED] for j in (1, 2, 3)]]),
            col([[s[j][ACCEL] for j in (1, 2, 3)]]), col([s[0][POSITION]]), col([s[0][SPEED]]),
            col([s[0][ACCEL]]), col([spec.spacing_m]), col([spec.time_gap_s]), col([spec.accel_weight]),
            np.ones((1, 3), bool), col([g.k_s]), col([g.k_v]), col([g.k_a]))
        cmd, err = _evaluate(layout, s)
        assert cmd == pytest.approx(u[0], abs=1e-9) and err == pytest.approx(e[0], abs=1e-9)
    # a metre more desired spacing to any predecessor lowers the command by k_s
    assert layout.gap_sensitivity == pytest.approx([-CTG3.ctg.k_s] * 3)


@pytest.mark.parametrize("pred_w, lead_w", [(1.0, 1.0), (1.0, 0.0), (0.0, 1.0)])
def test_cs_layout_against_eq_10_evaluated_directly(pred_w, lead_w):
    # the predecessor's and the leader's accelerations received or not, independently
    spec = cs_spec(HYBRID, 4.0, (4.0, 6.0), pred_w, lead_w)
    layout = row_layout(spec, STEP, False)
    c = HYBRID.cs
    coef = cs_coefficients(np.array([c.q1]), np.array([c.q3]), np.array([c.q4]), np.array([c.lam]),
                           np.array([pred_w]), np.array([lead_w]))
    rng = np.random.default_rng(2)

    def direct(s, extra=(0.0, 0.0)):
        u, e = cs_command_mps2(*(np.array([s[1][q]]) for q in (POSITION, SPEED, ACCEL)),
                               *(np.array([s[2][q]]) for q in (POSITION, SPEED, ACCEL)),
                               np.array([s[0][POSITION]]), np.array([s[0][SPEED]]),
                               np.array([spec.spacing_m[0] + extra[0]]),
                               np.array([spec.spacing_m[1] + extra[1]]), coef)
        return u[0], e[0]

    for _ in range(3):
        s = _states(rng, 3)
        u, e = direct(s)
        cmd, err = _evaluate(layout, s)
        assert cmd == pytest.approx(u, abs=1e-9) and err == pytest.approx(e, abs=1e-9)
    # the sensitivity to each desired spacing, by differences of the law itself
    s = _states(rng, 3)
    base = direct(s)[0]
    want = [direct(s, (1.0, 0.0))[0] - base, direct(s, (0.0, 1.0))[0] - base]
    assert layout.gap_sensitivity == pytest.approx(want, abs=1e-9)
    assert all(abs(w) > 1e-3 for w in want)
    assert layout.n_positions == 3 and sorted(layout.delay_steps[layout.target == 2]) == [2] * \
        int(np.sum(layout.target == 2))
    # an acceleration not received has no term
    assert {int(t) for t in layout.target[layout.quantity == ACCEL]} == \
        {t for t, w in ((1, pred_w), (2, lead_w)) if w}


def test_cruise_layout_holds_the_desired_speed():
    layout = row_layout(cruise_spec(HYBRID, 27.0), STEP, False)
    # k_v (v_d - v): at 25 m/s, 2 m/s short
    s = [{POSITION: 0.0, SPEED: 25.0, ACCEL: 0.0}]
    cmd, _ = _evaluate(layout, s)
    assert cmd == pytest.approx(HYBRID.ctg.k_v * 2.0) and layout.n_positions == 0
    assert layout.gap_sensitivity.size == 0
