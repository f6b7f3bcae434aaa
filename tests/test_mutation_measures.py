"""TTC, TET, TIT, jerk and outflow against hand computations, on inputs chosen so that a
wrong operator, comparison or constant changes the number: closing speeds below 1 m/s, a
TTC exactly at TTC*, more time steps than vehicles, a vehicle moving less than 1 m per
sample. Written to kill the mutants of measures/ that survived the earlier tests
(docs/testing.md)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from sumo_platoon.errors import ParameterError
from sumo_platoon.measures import jerk, outflow, ttc

NAN, INF = math.nan, math.inf


# --- TTC, TET, TIT ----------------------------------------------------------------------

def test_ttc_by_hand_with_slow_closing_speeds():
    gap = np.array([10.0, 10.0, 3.0, -1.0, 5.0, NAN, 5.0, 5.0])
    follower = np.array([20.5, 20.25, 21.0, 22.0, 19.0, 20.0, NAN, 20.0])
    leader = np.array([20.0, 20.0, 20.0, 20.0, 20.0, 19.0, 19.0, 20.0])
    # 10 / 0.5, 10 / 0.25, 3 / 1, overlapping and closing: 0, opening: inf, NaN, NaN, equal: inf
    np.testing.assert_array_equal(ttc.ttc_s(gap, follower, leader),
                                  [20.0, 40.0, 3.0, 0.0, INF, NAN, NAN, INF])


def test_tet_and_both_tit_forms_by_hand():
    # TTC* = 2 s, step 0.1 s; exposed: 0 < TTC <= 2, so 0.5, 1, 2 (at the bound) but not
    # 0 (an overlap), 2.5, inf or NaN
    t = np.array([[0.5, 2.5], [1.0, INF], [2.0, 0.0], [NAN, 4.0]])
    assert ttc.tet_s(t, 0.1) == pytest.approx(0.3, rel=1e-15)
    assert ttc.tet_s(t, 0.1, ttc_star_s=3.0) == pytest.approx(0.4, rel=1e-15)  # 2.5 joins
    # paper: (1/0.5 - 1/2) + (1/1 - 1/2) + (1/2 - 1/2) = 1.5 + 0.5 + 0 = 2, times 0.1
    assert ttc.tit(t, 0.1) == pytest.approx(0.2, rel=1e-14)
    # Minderhoud: (2 - 0.5) + (2 - 1) + (2 - 2) = 2.5, times 0.1 s
    assert ttc.tit(t, 0.1, form="minderhoud") == pytest.approx(0.25, rel=1e-14)
    # per column, before the step: column 0 holds the three exposed samples
    np.testing.assert_array_equal(ttc.exposed_counts_by_column(t), [3, 0])
    np.testing.assert_allclose(ttc.tit_sums_by_column(t), [2.0, 0.0], rtol=1e-14)
    np.testing.assert_allclose(ttc.tit_sums_by_column(t, form="minderhoud"), [2.5, 0.0], rtol=1e-14)
    # TTC* = 3 s: column 1's 2.5 adds 1/2.5 - 1/3 = 1/15 (paper) or 0.5 (Minderhoud)
    np.testing.assert_allclose(ttc.tit_sums_by_column(t, 3.0),
                               [(2 - 1 / 3) + (1 - 1 / 3) + (0.5 - 1 / 3), 1 / 15], rtol=1e-14)
    np.testing.assert_allclose(ttc.tit_sums_by_column(t, 3.0, "minderhoud"), [2.5 + 2.0 + 1.0, 0.5],
                               rtol=1e-14)
    # a TTC* below 1 s is a TTC* too: 1/0.25 - 1/0.5 = 2 and 0.5 - 0.25
    short = np.array([[0.25], [0.75]])
    np.testing.assert_allclose(ttc.tit_sums_by_column(short, 0.5), [2.0], rtol=1e-15)
    np.testing.assert_allclose(ttc.tit_sums_by_column(short, 0.5, "minderhoud"), [0.25], rtol=1e-15)
    assert ttc.tit(short, 0.1, 0.5) == pytest.approx(0.2, rel=1e-14)


@pytest.mark.parametrize("bad", [0.0, -0.1, NAN, INF])
def test_ttc_measures_refuse_a_bad_step_or_ttc_star(bad):
    t = np.array([1.0])
    with pytest.raises(ParameterError, match="step_s"):
        ttc.tet_s(t, bad)
    with pytest.raises(ParameterError, match="step_s"):
        ttc.tit(t, bad)
    with pytest.raises(ParameterError, match="TTC\\*"):
        ttc.tet_s(t, 0.1, bad)
    with pytest.raises(ParameterError, match="TTC\\*"):
        ttc.tit_sums_by_column(t, bad)
    with pytest.raises(ParameterError, match="TIT form"):
        ttc.tit(t, 0.1, form="zheng")
    with pytest.raises(ParameterError, match="TIT form"):
        ttc.tit_sums_by_column(t, form="zheng")


# --- jerk -------------------------------------------------------------------------------

def test_max_jerk_by_column_has_one_value_per_vehicle():
    # five time steps, two vehicles; step 0.5 s
    a = np.array([[0.0, 1.0], [1.0, NAN], [0.5, 2.0], [0.5, 2.5], [2.0, 2.5]])
    jm = jerk.max_jerk_by_column_mps3(a, 0.5)
    # vehicle 0: |1 - 0|, |0.5 - 1|, 0, |2 - 0.5| over 0.5 s -> 3; vehicle 1 (NaN dropped):
    # 1 -> 2 -> 2.5 -> 2.5, largest |2 - 1| / 0.5 = 2
    assert jm.shape == (2,)
    np.testing.assert_allclose(jm, [3.0, 2.0], rtol=1e-15)
    assert jerk.max_jerk_mps3(a[:, 0], 0.5) == pytest.approx(3.0, rel=1e-15)
    np.testing.assert_allclose(jerk.jerk_mps3(a[:, 0], 0.5), [2.0, -1.0, 0.0, 3.0], rtol=1e-15)


def test_max_jerk_does_not_take_a_difference_across_two_vehicles():
    # vehicle 0 ends at 10, vehicle 1 starts at -10: a difference of 20 between them is no jerk
    a = np.array([[0.0, -10.0], [0.1, -10.0], [10.0, -10.1]])
    np.testing.assert_allclose(jerk.max_jerk_by_column_mps3(a, 0.1), [99.0, 1.0], rtol=1e-12)
    # a vehicle with one sample has no difference: NaN, the other keeps its value
    one = np.array([[1.0, 0.0], [NAN, 0.3], [NAN, 0.0]])
    out = jerk.max_jerk_by_column_mps3(one, 0.1)
    assert math.isnan(out[0]) and out[1] == pytest.approx(3.0, rel=1e-12)
    assert np.isnan(jerk.max_jerk_by_column_mps3(np.array([[1.0, 2.0]]), 0.1)).all()
    # two samples in all, both of one vehicle: one difference, |2 - 1| / 0.5
    two = jerk.max_jerk_by_column_mps3(np.array([[1.0, NAN], [2.0, NAN]]), 0.5)
    assert two[0] == pytest.approx(2.0, rel=1e-15) and math.isnan(two[1])
    # one sample in all, or none
    assert np.isnan(jerk.max_jerk_by_column_mps3(np.array([[NAN, 1.0]]), 0.1)).all()
    assert jerk.max_jerk_by_column_mps3(np.full((3, 2), NAN), 0.1).shape == (2,)
    assert math.isnan(jerk.max_jerk_mps3(np.array([1.0]), 0.1))


@pytest.mark.parametrize("bad", [0.0, -0.1, NAN, INF])
def test_jerk_refuses_a_bad_step(bad):
    with pytest.raises(ParameterError, match="step_s"):
        jerk.jerk_mps3(np.zeros(3), bad)
    with pytest.raises(ParameterError, match="step_s"):
        jerk.max_jerk_by_column_mps3(np.zeros((3, 2)), bad)


# --- outflow ----------------------------------------------------------------------------

def test_crossing_is_interpolated_when_moving_less_than_a_metre_per_sample():
    t = np.array([0.0, 0.1, 0.2, 0.3])
    x = np.array([99.0, 99.5, 100.0, 100.5])  # 0.5 m per sample
    assert outflow.crossing_times_s(t, x, 99.8) == pytest.approx(0.16, rel=1e-12)
    assert outflow.crossing_times_s(t, x, 100.0) == pytest.approx(0.2, rel=1e-12)  # on a sample
    assert outflow.crossing_times_s(t, x, 99.25) == pytest.approx(0.05, rel=1e-12)
    # samples out of order and a NaN sample are sorted out first
    order = [2, 0, 3, 1]
    xs = x[order].copy()
    assert outflow.crossing_times_s(np.r_[t[order], 0.35], np.r_[xs, NAN], 99.8) == \
        pytest.approx(0.16, rel=1e-12)
    assert math.isnan(outflow.crossing_times_s(t, x, 101.0))  # never gets there
    assert math.isnan(outflow.crossing_times_s(t, x, 98.0))  # already beyond at the start
    assert outflow.crossing_times_s(t, x, 99.0) == 0.0  # exactly there at the first sample
    assert math.isnan(outflow.crossing_times_s(np.array([NAN]), np.array([1.0]), 0.0))
    # a single sample passes only if it is exactly at the position
    assert outflow.crossing_times_s(np.array([5.0]), np.array([10.0]), 10.0) == 5.0
    assert math.isnan(outflow.crossing_times_s(np.array([5.0]), np.array([10.0]), 9.0))


def test_outflow_readings_by_hand():
    times = np.array([10.0, 12.0, 13.5, 15.0])  # vehicle 0, then members 1..3
    assert outflow.outflow_vehps(times) == pytest.approx(3 / 5.0, rel=1e-15)  # exogenous
    assert outflow.outflow_vehps(times, "paper") == pytest.approx(3 / 3.0, rel=1e-15)
    assert outflow.outflow_vehps(times, "gaps") == pytest.approx(2 / 3.0, rel=1e-15)
    assert outflow.outflow_vehps(times, "inclusive") == pytest.approx(4 / 5.0, rel=1e-15)
    # one member: "paper" and "gaps" have no interval (t_1 - t_1 = 0) or no count
    assert outflow.outflow_vehps(np.array([1.0, 3.0])) == pytest.approx(0.5, rel=1e-15)
    assert outflow.outflow_vehps(np.array([1.0, 3.0]), "inclusive") == pytest.approx(1.0, rel=1e-15)
    assert math.isnan(outflow.outflow_vehps(np.array([1.0, 3.0]), "paper"))
    assert math.isnan(outflow.outflow_vehps(np.array([1.0, 3.0]), "gaps"))
    assert math.isnan(outflow.outflow_vehps(np.array([1.0])))  # no member
    for reading in outflow.OUTFLOW_READINGS:  # whatever the reading: no t_1 to read
        assert math.isnan(outflow.outflow_vehps(np.array([1.0]), reading))
    # an interval under 1 s: 2 members in 0.8 s
    assert outflow.outflow_vehps(np.array([0.0, 0.4, 0.8])) == pytest.approx(2.5, rel=1e-15)
    assert math.isnan(outflow.outflow_vehps(np.array([1.0, NAN])))  # did not pass
    assert math.isnan(outflow.outflow_vehps(np.array([3.0, 3.0])))  # interval 0
    assert math.isnan(outflow.outflow_vehps(np.array([3.0, 2.0])))  # interval < 0
    # headways 2, 1.5, 1.5 s give the same passings from 0
    assert outflow.equilibrium_outflow_vehps(np.array([2.0, 1.5, 1.5])) == pytest.approx(0.6, rel=1e-15)
    assert outflow.equilibrium_outflow_vehps(np.array([2.0, 1.5, 1.5]), "paper") == \
        pytest.approx(1.0, rel=1e-15)
    with pytest.raises(ParameterError, match="outflow reading 'last'"):
        outflow.outflow_vehps(times, "last")


# --- VT-Micro, per column -----------------------------------------------------------------

def _rate_by_hand(species, v_kmh, a_kmhps):
    from sumo_platoon.measures import vtmicro

    e = vtmicro.coefficients()[(species, "L" if a_kmhps >= 0 else "M")]
    return math.exp(sum(e[i, j] * v_kmh ** i * a_kmhps ** j for i in range(4) for j in range(4)))


@pytest.mark.parametrize("convention", ["physical", "paper"])
def test_vtmicro_totals_and_clamped_counts_by_column_by_hand(convention):
    from sumo_platoon.measures import vtmicro

    # column 0: cruising, braking, accelerating; column 1: a NaN sample, a sample braking
    # beyond -1.5 m/s^2 (clamped in either convention: -9 < -5.4), one at rest
    v = np.array([[20.0, NAN], [15.0, 10.0], [16.0, 0.0]])
    a = np.array([[0.0, 0.0], [-1.0, -9.0], [1.0, 0.0]])
    f = 3.6 if convention == "physical" else 1.0
    step = 0.1 if convention == "physical" else 1.0  # the paper convention sums rates
    tot = vtmicro.totals_by_column(v, a, 0.1, convention)
    for s in vtmicro.SPECIES:
        unit = 1.0 if s == "fuel" else 1e-3
        col0 = sum(_rate_by_hand(s, v[k, 0] * f, a[k, 0] * f) for k in range(3)) * step * unit
        col1 = (_rate_by_hand(s, 10.0 * f, -5.4) + _rate_by_hand(s, 0.0, 0.0)) * step * unit
        np.testing.assert_allclose(tot[s], [col0, col1], rtol=1e-12, err_msg=s)
    clamped, finite = vtmicro.clamped_counts_by_column(v, a, convention)
    np.testing.assert_array_equal(clamped, [0, 1])
    np.testing.assert_array_equal(finite, [3, 2])
    with pytest.raises(ParameterError, match="step_s"):
        vtmicro.totals_by_column(v, a, 0.0, convention)
    with pytest.raises(ParameterError, match="convention"):
        vtmicro.totals_by_column(v, a, 0.1, "metric")


# --- dampening ratio ----------------------------------------------------------------------

def test_dampening_ratio_where_the_scaled_norms_are_exactly_one():
    from sumo_platoon.measures.dampening import dampening_ratio, l2_norm

    # the largest magnitude is exactly 1 (the scale), and a_0's scaled norm is exactly 1
    assert dampening_ratio(np.array([0.0, 1.0]), np.array([0.5, 0.5])) == pytest.approx(
        1 / math.sqrt(0.5), rel=1e-15)
    assert dampening_ratio(np.array([0.0, 1.0, 0.0]), np.array([0.0, 2.0, 0.0])) == pytest.approx(0.5)
    assert dampening_ratio(np.array([1e300, 0.0]), np.array([0.0, 2e300])) == pytest.approx(0.5)
    # an a_0 of rounding noise (<= 1e-6 m/s^2) is no disturbance; just above it is one
    assert math.isnan(dampening_ratio(np.array([0.0, 5e-7]), np.array([1e-6, 0.0])))
    assert dampening_ratio(np.array([0.0, 1e-6]), np.array([2e-6, 0.0])) == pytest.approx(0.5)
    assert dampening_ratio(np.array([0.0, 1.005e-6]), np.array([1.005e-6, 0.0])) == pytest.approx(1.0)
    assert dampening_ratio(np.array([0.0, 4e-6]), np.array([2e-6, 0.0])) == pytest.approx(2.0)
    assert l2_norm(np.array([3.0, NAN, 4.0])) == pytest.approx(5.0, rel=1e-15)  # step 1 by default


@pytest.mark.parametrize("n_cols", [1, 3, 5])
def test_vtmicro_column_passes_in_small_chunks(monkeypatch, n_cols):
    """Chunks of 4 samples (instead of 2^20): every row is counted once, whatever the
    number of columns (5 columns: fewer than one row per chunk, still one row a chunk)."""
    from sumo_platoon.measures import vtmicro

    monkeypatch.setattr(vtmicro, "_CHUNK_SAMPLES", 4)
    rng = np.random.default_rng(3)
    v = rng.uniform(5.0, 25.0, (7, n_cols))
    a = rng.uniform(-1.0, 1.0, (7, n_cols))
    a[2, 0] = -9.0  # one clamped sample
    tot = vtmicro.totals_by_column(v, a, 0.1)
    clamped, finite = vtmicro.clamped_counts_by_column(v, a)
    for c in range(n_cols):
        fuel = sum(_rate_by_hand("fuel", v[k, c] * 3.6, max(a[k, c] * 3.6, -5.4)) for k in range(7))
        assert tot["fuel"][c] == pytest.approx(fuel * 0.1, rel=1e-12)
        assert finite[c] == 7 and clamped[c] == (1 if c == 0 else 0)


def test_vtmicro_clamped_share_at_the_power_bound():
    from sumo_platoon.measures import vtmicro

    # paper convention (numbers put in as km/h and km/h/s): at 100 km/h the bound is
    # 50 * 3.6^2 / 100 = 6.48 km/h/s: 6.0 is inside, 6.6 outside; 121 km/h is outside
    assert vtmicro.clamped_share(np.array([100.0, 100.0]), np.array([6.0, 6.6]), "paper") == 0.5
    assert vtmicro.clamped_share(np.array([119.0, 121.0]), np.array([0.0, 0.0]), "paper") == 0.5
    # physical: 30 m/s = 108 km/h, bound 6 km/h/s = 1.667 m/s^2
    assert vtmicro.clamped_share(np.array([30.0, 30.0]), np.array([1.6, 1.7])) == 0.5


def test_vtmicro_small_accelerations_zero_columns_and_bad_steps():
    from sumo_platoon.measures import vtmicro

    # 0 < a < 1 km/h/s is the L set at that acceleration (not at 0)
    for a in (0.3, 0.9):
        assert vtmicro.rate_from_model_units("fuel", 50.0, a) == pytest.approx(
            _rate_by_hand("fuel", 50.0, a), rel=1e-12)
        assert vtmicro.rate_from_model_units("fuel", 50.0, a) != vtmicro.rate_from_model_units(
            "fuel", 50.0, 0.0)
    # no vehicle at all: empty columns, no division by zero
    tot = vtmicro.totals_by_column(np.zeros((3, 0)), np.zeros((3, 0)), 0.1)
    assert all(tot[s].shape == (0,) for s in vtmicro.SPECIES)
    clamped, finite = vtmicro.clamped_counts_by_column(np.zeros((3, 0)), np.zeros((3, 0)))
    assert clamped.shape == finite.shape == (0,)
    for bad in (0.0, -0.1, NAN, INF):
        with pytest.raises(ParameterError, match="step_s"):
            vtmicro.totals(np.ones(3), np.zeros(3), bad)
