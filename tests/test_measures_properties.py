"""Property tests: arbitrary finite inputs never crash a measure, and basic invariants hold."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from sumo_platoon.measures import vtmicro
from sumo_platoon.measures.dampening import dampening_ratio
from sumo_platoon.measures.jerk import max_jerk_mps3
from sumo_platoon.measures.outflow import OUTFLOW_READINGS, crossing_times_s, outflow_vehps
from sumo_platoon.measures.ttc import tet_s, tit, ttc_s

finite = st.floats(allow_nan=False, allow_infinity=False, width=64)
steps = st.floats(min_value=1e-3, max_value=10.0)
FAST = settings(max_examples=60, deadline=None)


def series(min_size=0, max_size=30):
    return arrays(np.float64, st.integers(min_size, max_size), elements=finite)


@FAST
@given(series(), st.sampled_from(OUTFLOW_READINGS))
def test_outflow_never_crashes(times, reading):
    q = outflow_vehps(times, reading)
    assert np.isnan(q) or q > 0


def test_a_span_past_the_largest_double_is_no_outflow_and_no_warning():
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("error")  # numpy's overflow warning would fail the test
        assert np.isnan(outflow_vehps(np.array([-1.7e308, 0.0, 1.7e308]), "exogenous"))
    assert outflow_vehps(np.array([0.0, 1.0, 2.0]), "exogenous") == 1.0  # 2 members in 2 s


@FAST
@given(series(1, 20), finite)
def test_crossing_never_crashes(x, at):
    t = np.arange(x.size) * 0.1
    c = crossing_times_s(t, x, at)
    assert np.isnan(c) or t[0] <= c <= t[-1]


@FAST
@given(st.integers(0, 30).flatmap(lambda n: st.tuples(
    arrays(np.float64, n, elements=finite), arrays(np.float64, n, elements=finite))))
def test_dampening_never_crashes(pair):
    a_n, a_0 = pair
    dr = dampening_ratio(a_n, a_0)
    assert np.isnan(dr) or dr >= 0


@FAST
@given(series(), steps)
def test_jerk_never_crashes(a, step):
    j = max_jerk_mps3(a, step)
    assert np.isnan(j) or j >= 0


@FAST
@given(st.integers(0, 20).flatmap(lambda n: st.tuples(*(
    arrays(np.float64, n, elements=finite) for _ in range(3)))), steps,
    st.floats(min_value=0.1, max_value=10.0))
def test_ttc_tet_tit_never_crash(arrs, step, ttc_star):
    gap, v_f, v_l = arrs
    t = ttc_s(gap, v_f, v_l)
    assert t.shape == gap.shape and not np.isnan(t).any() and (t >= 0).all()
    tet = tet_s(t, step, ttc_star)
    assert 0 <= tet <= t.size * step + 1e-9
    assert tit(t, step, ttc_star) >= 0
    assert tit(t, step, ttc_star, "minderhoud") >= 0


@FAST
@given(st.integers(0, 20).flatmap(lambda n: st.tuples(
    arrays(np.float64, n, elements=finite), arrays(np.float64, n, elements=finite))),
    steps, st.sampled_from(vtmicro.VTMICRO_CONVENTIONS))
def test_vtmicro_never_crashes(pair, step, convention):
    v, a = pair
    tot = vtmicro.totals(v, a, step, convention)
    assert set(tot) == set(vtmicro.SPECIES)
    assert all(x >= 0 for x in tot.values())  # exp() of anything, possibly inf
