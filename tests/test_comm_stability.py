"""The degraded mode's time gap and the delay margins against independent answers."""

import numpy as np
import pytest

from sumo_platoon.params import CTGGains
from sumo_platoon.presets import preset
from sumo_platoon.stability import comm
from sumo_platoon.stability import transfer as tf
from sumo_platoon.stability.platoon import position_ratios, spacing_error_ratios

W = np.logspace(-3, 2, 4001)
PRESETS = ("stable-5.1", "unstable-5.1", "cs-5.2", "ctg-r2-5.2", "ctg-r3-5.2")


@pytest.mark.parametrize("name", ["hybrid-5.2", "ctg-r2-5.2"])
def test_smallest_degraded_gap_against_closed_form_and_transfer_function(name):
    p = preset(name)
    phi = p.vehicle.actuation_lag_s
    h_min = comm.smallest_string_stable_gap_s(p.ctg, phi)
    assert h_min == pytest.approx(comm.sensor_only_gap_closed_form_s(p.ctg, phi), abs=5e-6)
    # |G(jw)| <= 1 everywhere at the gap found, > 1 somewhere just below it
    assert np.max(comm.sensor_only_ratio(W, p.ctg, phi, h_min)) <= 1.0 + 1e-12
    assert np.max(comm.sensor_only_ratio(W, p.ctg, phi, h_min - 0.01)) > 1.0 + 1e-7


def test_closed_form_by_hand_for_the_paper_gains():
    # A = c^2 - k_v^2 - 2 k_s (1 + k_a) = 0 with k_s 0.1, k_v 0.7, k_a 0.84 and B > 0 there:
    # c = sqrt(0.49 + 0.368) = 0.926283, h = (c - 0.7) / 0.1 = 2.26283 s
    assert comm.sensor_only_gap_closed_form_s(CTGGains(0.1, 0.7, 0.84, 1.4), 0.5) == pytest.approx(2.26283, abs=1e-5)


def test_closed_form_branch_where_b_binds():
    # a large lag makes B < 0 at c0: then the gap is set by B^2 = 4 phi^2 A (larger than from A alone)
    gains, phi = CTGGains(0.1, 0.7, 0.84, 1.4), 3.0
    h = comm.smallest_string_stable_gap_s(gains, phi)
    assert h == pytest.approx(comm.sensor_only_gap_closed_form_s(gains, phi), abs=5e-6)
    assert h > 2.26283 + 0.1


def test_degraded_mode_does_not_depend_on_the_look_up_delay():
    p = preset("hybrid-5.2")
    r1 = np.abs(tf.leader_ratio(W, p.ctg, 0.5, 2.4, g_s=0.02, accel_known=False))
    r2 = np.abs(tf.leader_ratio(W, p.ctg, 0.5, 2.4, g_s=0.3, accel_known=False))
    assert np.allclose(r1, r2, rtol=1e-13)


@pytest.mark.parametrize("name", PRESETS)
def test_zero_extra_age_is_the_nominal_platoon(name):
    p = preset(name)
    assert np.allclose(np.abs(comm.comm_position_ratios(p, W)), np.abs(position_ratios(p, W)), atol=1e-12)


def test_extra_age_changes_the_magnitudes():
    p = preset("stable-5.1")
    assert np.max(np.abs(np.abs(comm.comm_position_ratios(p, W, 0.3)[-1]) - np.abs(position_ratios(p, W)[-1]))) > 0.05


def test_generalised_eq14_is_the_exact_spacing_error_ratio():
    # for pairs of CS vehicles whose leader is communicated (i >= 4 in a hybrid platoon:
    # vehicle 2 senses its leader, vehicle 1, which is its predecessor)
    # Delta s_i / Delta s_{i-1} = e^{-g z} B_x / A exactly
    p = preset("stable-5.1")
    x = 0.3
    laws = comm.comm_vehicle_laws(p, x)
    t = comm.ratios_from_laws(laws, W)
    z = 1j * W
    e = np.exp(-p.delays.g_s * z) * t[:-1] - t[1:]
    exact = e[3:] / e[2:-1]  # i = 4, 5
    predicted = 1.0 - comm.eq14_margin(p, x)(W)
    assert np.allclose(np.abs(exact), predicted[None, :], rtol=1e-9)
    # the pair i = 3 is not covered: vehicle 2's leader term is sensed, vehicle 3's is not
    assert not np.allclose(np.abs(e[2] / e[1]), predicted, rtol=1e-3)
    # and at x = 0 it is the project's own exact ratio
    assert np.allclose(np.abs(spacing_error_ratios(p, W)[1:]),
                       1.0 - comm.eq14_margin(p, 0.0)(W)[None, :], rtol=1e-9)


def test_all_degraded_platoon_is_string_stable_at_the_chosen_gap():
    p = preset("hybrid-5.2")
    report = comm.comm_stability_report(p)
    assert report.degraded_gap_s == pytest.approx(report.smallest_degraded_gap_s + 0.1)
    assert report.degraded_tail_ratio <= 1.0 + 1e-12
    below = comm.comm_position_ratios(p, W, 0.0, frozenset(range(1, 6)), report.smallest_degraded_gap_s - 0.05)
    assert np.max(np.abs(below[-1])) > 1.0


def test_delay_margin_brackets_the_condition():
    p = preset("stable-5.1")
    m = comm.delay_margin(p, "definition5_exact")
    assert 0.04 < m.margin_s < 0.08
    inside = np.max(np.abs(comm.comm_position_ratios(p, W, m.margin_s - 0.005)[-1]))
    outside = np.max(np.abs(comm.comm_position_ratios(p, W, m.margin_s + 0.005)[-1]))
    assert inside <= 1.0 + 1e-9 < outside
    assert comm.delay_margin(preset("unstable-5.1"), "definition5_exact").margin_s is None
    with pytest.raises(Exception, match="does not apply"):
        comm.delay_margin(preset("ctg-r2-5.2"), "prop3_spacing_error")
