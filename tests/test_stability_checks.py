"""The stability checks' margins, values and verdicts as numbers, against closed forms.

Independent answers: the polynomials of Eq. 20, 21 and 24 written out here and evaluated
with numpy.polyval on a dense grid; the Routh-Hurwitz inequalities of Eq. 11 and 12 by
hand; the poles by numpy.roots. Every check is run on a platoon where it must hold and on
one where it must fail, and a margin is asserted as a number (1 - the ratio's maximum),
not only its sign."""

from __future__ import annotations

import math

import numpy as np
import pytest

from sumo_platoon.errors import ParameterError
from sumo_platoon.params import CSGains, CTGGains
from sumo_platoon.presets import preset
from sumo_platoon.stability.checks import (
    TOLERANCE,
    CheckResult,
    definition1_eigenvalues,
    definition2_exact,
    definition4_head_to_tail,
    definition5_exact,
    prop1_local_cs,
    prop2_local_ctg,
    prop3_spacing_error,
    prop4_ex_head_to_tail,
    prop5_hybrid,
)
from sumo_platoon.stability.grid import DEFAULT_GRID

W = np.logspace(-3, 2, 200_001)
Z = 1j * W
PHI = 0.5  # Table 1

# a CTG platoon with one predecessor and the same time gap for every member: each vehicle's
# position follows its predecessor's by T(z) = K(z) e^{-g z} / (phi z^3 + (1 + k_a) z^2
# + (k_v + h k_s) z + k_s), so |Delta s_i / Delta s_{i-1}| = |T|, |a_n/a_1| = |T|^(n-1)
# and |a_n/a_0| = |T|^n (the delay has modulus 1)
KS, KV, KA, H = 0.1, 1.67, 0.84, 1.4
CTG_R1 = preset("ctg-r2-5.2").with_(predecessors=1, follower_time_gap_s=H,
                                    ctg=CTGGains(k_s=KS, k_v=KV, k_a=KA, time_gap_s=H))


def _t_ctg(h: float = H) -> np.ndarray:
    return np.abs(np.polyval([KA, KV, KS], Z) / np.polyval([PHI, 1 + KA, KV + h * KS, KS], Z))


def _cs_polys(q1, q3, q4, lam):
    a = np.polyval([(1 + q3) * PHI, 1 + q3, q1 + lam + q4 + q3 * lam, (q1 + q4) * lam], Z)
    b = np.polyval([1, q1 + lam, q1 * lam], Z)
    c = np.polyval([q3, q4 + q3 * lam, q4 * lam], Z)
    return a, b, c


def test_ctg_r1_platoon_holds_definitions_2_4_5_with_the_closed_form_margins():
    t = _t_ctg()
    d2, d4, d5 = definition2_exact(CTG_R1), definition4_head_to_tail(CTG_R1), definition5_exact(CTG_R1)
    assert d2.holds and d4.holds and d5.holds
    for result, power in ((d2, 1), (d4, 4), (d5, 5)):
        worst = (t ** power).max()  # at the low end of the grid: 1 - O(w^2)
        assert result.value == pytest.approx(worst, abs=1e-9)
        assert result.margin == pytest.approx(1.0 - worst, abs=1e-9)
        assert 1e-6 < result.margin < 1e-4
        assert result.worst_frequency_rad_s == pytest.approx(1e-3, rel=1e-6)


def test_ctg_r1_platoon_with_a_short_follower_gap_fails_definition_4_by_its_margin():
    # h_follower 0.262 s (the r = 2 preset's) is too short for one predecessor: |T| peaks > 1
    params = CTG_R1.with_(follower_time_gap_s=0.262)
    d4 = definition4_head_to_tail(params)
    worst = (_t_ctg(0.262) ** 4).max()
    assert not d4.holds and worst > 1.06
    assert d4.margin == pytest.approx(1.0 - worst, abs=1e-8)
    assert d4.value == pytest.approx(worst, abs=1e-8)


def test_definition_2_applies_to_single_predecessor_ctg_only():
    assert definition2_exact(CTG_R1).applicable
    assert definition2_exact(CTG_R1.with_(predecessors=2)).status == "n/a"
    assert definition2_exact(CTG_R1.with_(size=1)).status == "n/a"
    assert definition2_exact(CTG_R1.with_(size=2)).applicable
    assert definition4_head_to_tail(CTG_R1.with_(size=1)).status == "n/a"
    assert definition4_head_to_tail(CTG_R1.with_(size=2)).applicable
    # a two-vehicle CTG platoon: |a_2/a_1| = |T|
    d4 = definition4_head_to_tail(CTG_R1.with_(size=2))
    assert d4.margin == pytest.approx(1.0 - _t_ctg().max(), abs=1e-9)


@pytest.mark.parametrize("name, lam", [("stable-5.1", 0.1), ("unstable-5.1", 0.3)])
def test_prop3_margin_is_one_minus_the_peak_of_b_over_a(name, lam):
    q1, q3, q4 = (0.4, 0.9, 0.6)
    a, b, _ = _cs_polys(q1, q3, q4, lam)
    peak = np.abs(b / a).max()
    p3 = prop3_spacing_error(preset(name))
    assert p3.holds
    assert p3.margin == pytest.approx(1.0 - peak, abs=1e-8)
    assert p3.value == pytest.approx(peak, abs=1e-8)


def test_prop3_fails_by_its_margin_without_leader_terms():
    # q3 = q4 = 0: A = B + phi z^3 and |A|^2 = |B|^2 - 2 (q1 + lam) phi w^4 + phi^2 w^6,
    # so |B/A| > 1 below w^2 = 2 (q1 + lam) / phi = 2 rad^2/s^2
    params = preset("stable-5.1").with_(cs=CSGains(q1=0.4, q3=0.0, q4=0.0, lam=0.1))
    a, b, _ = _cs_polys(0.4, 0.0, 0.0, 0.1)
    peak = np.abs(b / a).max()
    p3 = prop3_spacing_error(params)
    assert not p3.holds and peak > 1.17
    assert p3.margin == pytest.approx(1.0 - peak, abs=1e-8)
    lo, hi = p3.failing_band_rad_s
    assert hi < math.sqrt(2.0) and lo == pytest.approx(1e-3)


def test_prop3_applies_from_two_consecutive_cs_errors():
    hybrid, cs = preset("hybrid-5.2"), preset("cs-5.2")
    assert prop3_spacing_error(hybrid.with_(size=2)).status == "n/a"  # vehicle 2 only is CS
    assert prop3_spacing_error(hybrid.with_(size=3)).applicable
    assert prop3_spacing_error(cs.with_(size=1)).status == "n/a"
    assert prop3_spacing_error(cs.with_(size=2)).applicable
    assert prop3_spacing_error(preset("ctg-r2-5.2")).status == "n/a"


def _eq18_lhs(w, accel_known=True):
    z = 1j * np.asarray(w, dtype=float)
    k = np.polyval([KA if accel_known else 0.0, 0.7, 0.1], z)  # the hybrid presets' CTG gains
    return np.abs(np.polyval([PHI, 1 + 0.84, 0.7 + 1.4 * 0.1, 0.1], z) / k)


@pytest.mark.parametrize("name, lam, holds", [("stable-5.1", 0.1, True), ("unstable-5.1", 0.3, False)])
def test_prop4_value_is_the_left_side_of_eq18_at_the_worst_point(name, lam, holds):
    p4 = prop4_ex_head_to_tail(preset(name))
    a, b, c = _cs_polys(0.4, 0.9, 0.6, lam)
    gap = np.abs(a) - np.abs(b)
    margin = _eq18_lhs(W) - np.maximum(np.abs(c) / gap, 1.0)
    assert p4.holds is holds
    assert p4.margin == pytest.approx(margin.min(), abs=1e-8)
    assert p4.value == pytest.approx(float(_eq18_lhs(p4.worst_frequency_rad_s)), rel=1e-12)
    assert p4.note == ""


def test_prop4_without_the_exogenous_acceleration_drops_k_a_from_gk():
    params = preset("stable-5.1").with_(exogenous_acceleration_known=False)
    p4 = prop4_ex_head_to_tail(params)
    a, b, c = _cs_polys(0.4, 0.9, 0.6, 0.1)
    margin = _eq18_lhs(W, accel_known=False) - np.maximum(np.abs(c) / (np.abs(a) - np.abs(b)), 1.0)
    assert not p4.holds and margin.min() < -0.09
    assert p4.margin == pytest.approx(margin.min(), abs=1e-8)
    assert p4.value == pytest.approx(float(_eq18_lhs(p4.worst_frequency_rad_s, False)), rel=1e-12)
    assert "without k_a" in p4.note


@pytest.mark.parametrize("accel_known", [True, False])
def test_prop4_fails_outright_where_a_is_not_larger_than_b(accel_known):
    # q3 = q4 = 0: |A| < |B| below sqrt(2) rad/s (see the Prop. 3 case): no finite bound
    params = preset("stable-5.1").with_(cs=CSGains(q1=0.4, q3=0.0, q4=0.0, lam=0.1),
                                        exogenous_acceleration_known=accel_known)
    p4 = prop4_ex_head_to_tail(params)
    assert not p4.holds and p4.margin == -math.inf
    w = DEFAULT_GRID.frequencies_rad_s()
    # A: (1 + q3) phi, 1 + q3, q1 + lam, q1 lam; B: 1, q1 + lam, q1 lam
    a = np.polyval([PHI, 1.0, 0.5, 0.04], 1j * w)
    b = np.polyval([1.0, 0.5, 0.04], 1j * w)
    gap = np.abs(a) - np.abs(b)
    k = int(np.argmin(gap))
    assert gap[k] < -0.12
    assert p4.worst_frequency_rad_s == pytest.approx(w[k], rel=1e-12)
    assert f"worst |A|-|B| = {gap[k]:.4g})" in p4.note
    assert p4.note.startswith("GK numerator") is (not accel_known)
    assert p4.interior_margin is None
    p5 = prop5_hybrid(params)
    assert not p5.holds and p5.margin == -math.inf and p5.note == "binding: Eq. 18"


def test_prop5_is_the_binding_part_with_its_numbers():
    for name in ("stable-5.1", "unstable-5.1"):
        params = preset(name)
        p3, p4, p5 = prop3_spacing_error(params), prop4_ex_head_to_tail(params), prop5_hybrid(params)
        assert p5.holds is (p3.holds and p4.holds)
        # near DC Eq. 18's margin -> 0 while Eq. 14's -> q4 / (q1 + q4) = 0.6: Eq. 18 binds
        assert p5.margin == p4.margin < p3.margin
        assert (p5.worst_frequency_rad_s, p5.value, p5.interior_margin) == \
            (p4.worst_frequency_rad_s, p4.value, p4.interior_margin)
        assert p5.interior_frequency_rad_s == p4.interior_frequency_rad_s
        assert p5.failing_band_rad_s == p4.failing_band_rad_s
    two = preset("stable-5.1").with_(size=2)  # Eq. 14 does not apply, Eq. 18 does
    assert prop5_hybrid(two).applicable and prop5_hybrid(two).margin == prop4_ex_head_to_tail(two).margin
    assert prop5_hybrid(two.with_(size=1)).status == "n/a"
    assert prop4_ex_head_to_tail(two.with_(size=1)).status == "n/a"
    assert prop4_ex_head_to_tail(preset("cs-5.2")).status == "n/a"


def test_prop1_margin_is_the_smallest_routh_hurwitz_slack():
    # Eq. 11 for q1 .4, q3 .9, q4 .6, lam .1, phi .5: 1 + q3 = 1.9, (q1 + q4) lam = 0.1,
    # lam (1 + q3) - (lam phi - 1)(q1 + q4) = 0.19 + 0.95 = 1.14
    p1 = prop1_local_cs(preset("stable-5.1"))
    assert p1.holds and p1.margin == pytest.approx(0.1, rel=1e-14)
    # q1 = 5, q4 = 5, lam = 10: 10 * 1.9 - (5 - 1) * 10 = -21
    bad = preset("stable-5.1").with_(cs=CSGains(q1=5.0, q3=0.9, q4=5.0, lam=10.0))
    p1 = prop1_local_cs(bad)
    assert not p1.holds and p1.margin == pytest.approx(-21.0, rel=1e-14)
    assert prop1_local_cs(preset("ctg-r2-5.2")).status == "n/a"
    assert prop1_local_cs(preset("hybrid-5.2").with_(size=1)).status == "n/a"
    assert prop1_local_cs(preset("hybrid-5.2").with_(size=2)).applicable
    assert prop1_local_cs(preset("cs-5.2").with_(size=1)).applicable


def test_prop2_margin_and_definition1_against_the_poles():
    # Eq. 12: 1 + k_a = 1.84, k_s = 0.1, k_v + h k_s = 1.81, 1.84 * 1.81 - 0.5 * 0.1 = 3.2804
    p2 = prop2_local_ctg(CTG_R1)
    assert p2.holds and p2.margin == pytest.approx(0.1, rel=1e-14)
    assert "Definition 1 covers" not in p2.note
    assert "Definition 1 covers" in prop2_local_ctg(CTG_R1.with_(predecessors=2)).note
    assert "Definition 1 covers" in prop2_local_ctg(CTG_R1.with_(predecessors=2, size=2)).note
    assert prop2_local_ctg(preset("cs-5.2")).status == "n/a"
    # k_s < 0: the spacing term pushes the wrong way, slack k_s = -0.05
    bad = CTG_R1.with_(ctg=CTGGains(k_s=-0.05, k_v=KV, k_a=KA, time_gap_s=H), follower_time_gap_s=H)
    p2 = prop2_local_ctg(bad)
    assert not p2.holds and p2.margin == pytest.approx(-0.05, rel=1e-14)
    poles = np.roots([PHI, 1 + KA, KV + H * KS, KS])
    d1 = definition1_eigenvalues(CTG_R1)
    assert d1.holds and d1.margin == pytest.approx(-poles.real.max(), rel=1e-9)
    assert d1.value == pytest.approx(poles.real.max(), rel=1e-9)
    d1 = definition1_eigenvalues(bad)
    bad_poles = np.roots([PHI, 1 + KA, KV - H * 0.05, -0.05])
    assert not d1.holds and d1.margin == pytest.approx(-bad_poles.real.max(), rel=1e-9)


def _result(**kw):
    base = dict(name="x", equation="Eq. 1", applicable=True, holds=True, worst_frequency_rad_s=1.0,
                margin=0.5, description="d")
    base.update(kw)
    return CheckResult(**base)


def test_check_result_refuses_inconsistent_verdicts():
    assert _result().status == "holds"
    assert _result(holds=False, margin=-0.5).status == "fails"
    assert _result(applicable=False, holds=False, margin=None).status == "n/a"
    for bad in (dict(name=""), dict(equation=""), dict(applicable=False, holds=True, margin=None),
                dict(applicable=False, holds=False, margin=0.5), dict(margin=None),
                dict(holds=False), dict(margin=-0.5)):
        with pytest.raises(ParameterError):
            _result(**bad)
    _result(margin=math.nan, holds=False)  # no margin to compare: either verdict
    _result(margin=math.nan, holds=True)
    # frequency checks: the tolerance is 1e-12, rounding below it still holds
    assert TOLERANCE == 1e-12
    _result(margin=-0.99e-12, holds=True)
    _result(margin=-1.005e-12, holds=False)
    with pytest.raises(ParameterError, match="disagrees"):
        _result(margin=-1.005e-12, holds=True)
    with pytest.raises(ParameterError, match="disagrees"):
        _result(margin=-0.99e-12, holds=False)
    # algebraic checks (no frequency) are strict: zero slack fails
    _result(worst_frequency_rad_s=None, margin=0.0, holds=False)
    with pytest.raises(ParameterError, match="disagrees"):
        _result(worst_frequency_rad_s=None, margin=0.0, holds=True)


def test_a_zero_slack_is_not_local_stability():
    # q4 = -q1: (q1 + q4) lam = 0, a CS pole at z = 0 (Prop. 1's second inequality is strict)
    p1 = prop1_local_cs(preset("stable-5.1").with_(cs=CSGains(q1=0.4, q3=0.9, q4=-0.4, lam=0.1)))
    assert p1.margin == 0.0 and not p1.holds and p1.status == "fails"
    # k_s = 0: the CTG characteristic's constant term vanishes, a pole at z = 0
    flat = CTG_R1.with_(ctg=CTGGains(k_s=0.0, k_v=KV, k_a=KA, time_gap_s=H))
    p2 = prop2_local_ctg(flat)
    assert p2.margin == 0.0 and not p2.holds
    d1 = definition1_eigenvalues(flat)
    assert d1.margin == pytest.approx(0.0, abs=1e-12) and d1.holds is (d1.margin > 0)


def test_transfer_functions_against_polyval():
    from sumo_platoon.stability import transfer as tf

    w = np.array([0.05, 0.7, 3.0])
    z = 1j * w
    ctg = CTGGains(k_s=0.1, k_v=0.7, k_a=0.84, time_gap_s=1.4)
    cs = CSGains(q1=0.4, q3=0.9, q4=0.6, lam=0.3)
    np.testing.assert_allclose(tf.jw(w), z)
    np.testing.assert_allclose(tf.vehicle_g(w, PHI), 1 / np.polyval([PHI, 1, 0, 0], z), rtol=1e-14)
    np.testing.assert_allclose(tf.controller_k(w, ctg), np.polyval([0.84, 0.7, 0.1], z), rtol=1e-14)
    np.testing.assert_allclose(tf.controller_k(w, ctg, False), np.polyval([0.7, 0.1], z), rtol=1e-14)
    np.testing.assert_allclose(tf.time_gap_f(w, ctg), 0.1 * z, rtol=1e-14)
    den = np.polyval([PHI, 1.84, 0.7 + 1.4 * 0.1, 0.1], z)
    np.testing.assert_allclose(tf.ctg_characteristic(w, ctg, PHI, 1.4), den, rtol=1e-14)
    # (1 + G K + G F h) / G from its pieces
    g, k, f = tf.vehicle_g(w, PHI), tf.controller_k(w, ctg), tf.time_gap_f(w, ctg)
    np.testing.assert_allclose((1 + g * k + g * f * 1.4) / g, den, rtol=1e-12)
    np.testing.assert_allclose(tf.leader_ratio(w, ctg, PHI, 1.4),
                               np.polyval([0.84, 0.7, 0.1], z) / den, rtol=1e-14)
    np.testing.assert_allclose(tf.leader_ratio(w, ctg, PHI, 1.4, g_s=0.12, accel_known=False),
                               np.polyval([0.7, 0.1], z) / den * np.exp(-0.12 * z), rtol=1e-14)
    a = np.polyval([1.9 * PHI, 1.9, 0.4 + 0.3 + 0.6 + 0.9 * 0.3, 1.0 * 0.3], z)
    np.testing.assert_allclose(tf.cs_a(w, cs, PHI), a, rtol=1e-14)
    np.testing.assert_allclose(tf.cs_b(w, cs), np.polyval([1, 0.7, 0.12], z), rtol=1e-14)
    np.testing.assert_allclose(tf.cs_b(w, cs, False), np.polyval([0.7, 0.12], z), rtol=1e-14)
    np.testing.assert_allclose(tf.cs_c(w, cs), np.polyval([0.9, 0.6 + 0.27, 0.18], z), rtol=1e-14)
    np.testing.assert_allclose(tf.cs_c(w, cs, False), np.polyval([0.87, 0.18], z), rtol=1e-14)
    np.testing.assert_allclose(tf.spacing_error_ratio(w, cs, PHI), np.polyval([1, 0.7, 0.12], z) / a,
                               rtol=1e-14)


def test_a_frequency_check_holds_down_to_minus_the_tolerance():
    from sumo_platoon.stability.checks import _frequency_check

    _result(margin=-1e-12, holds=True)  # exactly at the tolerance: holds
    for level, holds in ((0.0, True), (0.5e-12, True), (-1e-12, True), (-2e-12, False)):
        r = _frequency_check("x", "Eq. 0", "d", lambda w, c=level: np.full_like(w, c),
                             lambda w: np.full_like(w, 7.0), DEFAULT_GRID)
        assert r.holds is holds and r.margin == level and r.value == 7.0


def test_prop4_bound_is_at_least_one():
    # above about 1.6 rad/s |C|/(|A| - |B|) < 1 for the stable instance, so Eq. 18's bound
    # is 1 there: on a 2..10 rad/s grid the margin is min |(1 + GK + GFh)/(GK)| - 1
    from sumo_platoon.stability.grid import FrequencyGrid

    band = np.logspace(np.log10(2.0), 1.0, 20_001)
    a, b, c = (np.polyval(p, 1j * band) for p in (
        [1.9 * PHI, 1.9, 0.4 + 0.1 + 0.6 + 0.09, 0.1], [1, 0.5, 0.04], [0.9, 0.69, 0.06]))
    assert (np.abs(c) / (np.abs(a) - np.abs(b))).max() < 0.9
    lhs = _eq18_lhs(band)
    p4 = prop4_ex_head_to_tail(preset("stable-5.1"), FrequencyGrid(w_min_rad_s=2.0, w_max_rad_s=10.0))
    assert p4.holds and p4.margin == pytest.approx(lhs.min() - 1.0, abs=1e-9)
    assert p4.margin == pytest.approx(1.1482223040583772, abs=1e-9)


# a CTG platoon whose Prop. 2 slack (1 + k_a)(k_v + h k_s) - phi k_s binds on h: its
# h_leader 0.5 s holds (1 x 0.6 - 0.5 x 1 = 0.1), the followers' 0.2 s would not (-0.2)
BINDING_H = preset("ctg-r2-5.2").with_(
    size=2, ctg=CTGGains(k_s=1.0, k_v=0.1, k_a=0.0, time_gap_s=0.5), follower_time_gap_s=0.2)


def test_prop2_is_vehicle_1s_check_with_its_h_leader():
    p2 = prop2_local_ctg(BINDING_H)
    assert p2.holds and p2.margin == pytest.approx(0.1, abs=1e-12)
    hybrid = prop2_local_ctg(preset("hybrid-5.2"))  # vehicle 1 of a hybrid runs CTG
    assert hybrid.applicable and hybrid.margin == pytest.approx(0.1, abs=1e-12)  # k_s binds
