"""Outflow Q (Eq. 32): the readings on hand-made passing times, the edge cases, and the
reading that reproduces Table 2 at equilibrium."""

from __future__ import annotations

import math
from importlib import resources

import numpy as np
import pandas as pd
import pytest

from sumo_platoon.errors import ParameterError
from sumo_platoon.measures import outflow
from sumo_platoon.measures.outflow import (
    OUTFLOW_READINGS,
    crossing_times_s,
    equilibrium_outflow_vehps,
    outflow_vehps,
)

NAN = math.nan

# vehicle 0 at 10 s, members 1..4 at 12, 13, 14, 15 s
TIMES = np.array([10.0, 12.0, 13.0, 14.0, 15.0])


@pytest.mark.parametrize(
    "reading, expected",
    [("exogenous", 4 / 5), ("paper", 4 / 3), ("gaps", 3 / 3), ("inclusive", 5 / 5)],
)
def test_readings_by_hand(reading, expected):
    assert outflow_vehps(TIMES, reading) == pytest.approx(expected)


def test_no_vehicle_passed_is_nan():
    assert np.isnan(outflow_vehps(np.full(5, np.nan)))
    assert np.isnan(outflow_vehps(np.array([10.0, 12.0, 13.0, 14.0, np.nan])))  # tail missing
    assert np.isnan(outflow_vehps(np.array([])))


def test_one_member():
    t = np.array([10.0, 11.5])
    assert outflow_vehps(t, "exogenous") == pytest.approx(1 / 1.5)
    assert np.isnan(outflow_vehps(t, "paper"))  # t_n - t_1 = 0: no interval
    assert np.isnan(outflow_vehps(t, "gaps"))
    assert np.isnan(outflow_vehps(np.array([10.0]), "exogenous"))  # no member at all


def test_unknown_reading_refused():
    with pytest.raises(ParameterError, match="exogenous"):
        outflow_vehps(TIMES, "first")


def test_crossing_time_interpolates():
    t = np.array([0.0, 0.1, 0.2, 0.3])
    x = np.array([0.0, 2.0, 4.0, 6.0])
    assert crossing_times_s(t, x, 3.0) == pytest.approx(0.15)
    assert crossing_times_s(t, x, 0.0) == 0.0
    assert np.isnan(crossing_times_s(t, x, 7.0))  # never reached


def _table2():
    text = resources.files("sumo_platoon.data").joinpath("paper_tables.csv").read_text()
    from io import StringIO

    tab = pd.read_csv(StringIO(text))
    q = tab[(tab["table"] == 2) & (tab["n"] != "average")].copy()
    q["n"] = q["n"].astype(int)
    return q


def equilibrium_headways_s(system: str, r: int, n: int, speed_mps: float) -> np.ndarray:
    """Front-to-front spacing / speed of members 1..n at equilibrium (L = d = 5 m, g = 0.1 s)."""
    length, d, g = 5.0, 5.0, 0.1
    h_first, h_rest = {"cs": (0.0, 0.0), "hybrid": (1.4, 0.0)}.get(
        system, (0.594, {2: 0.262, 3: 0.198}.get(r, np.nan)))
    spacing = [length + d + speed_mps * (h_first + g)] + [length + d + speed_mps * (h_rest + g)] * (n - 1)
    return np.array(spacing) / speed_mps


def _errors(scenario: str, reading: str, speed_mps: float) -> np.ndarray:
    q = _table2()
    q = q[q["scenario"] == scenario]
    return np.array([
        equilibrium_outflow_vehps(equilibrium_headways_s(row.system, row.r, row.n, speed_mps), reading)
        - row.value
        for row in q.itertuples()
    ])


def test_exogenous_reading_at_30_mps_reproduces_table2_scenario1():
    err = _errors("S1", "exogenous", 30.0)
    assert err.size == 28
    assert np.sqrt(np.mean(err**2)) < 0.03
    assert np.abs(err).max() < 0.1  # the worst is CS n = 4: 2.31 against 2.22


def test_hybrid_rise_and_cs_flat_at_equilibrium():
    hybrid = [equilibrium_outflow_vehps(equilibrium_headways_s("hybrid", 2, n, 30.0)) for n in (4, 10)]
    assert hybrid == pytest.approx([1.277, 1.744], abs=2e-3)  # Table 2: 1.29 -> 1.75
    cs = {round(equilibrium_outflow_vehps(equilibrium_headways_s("cs", 2, n, 30.0)), 6) for n in range(4, 11)}
    assert cs == {round(30 / 13, 6)}  # flat at v / (L + d + v g); Table 2: 2.22 .. 2.33


@pytest.mark.parametrize("reading", [r for r in OUTFLOW_READINGS if r != "exogenous"])
def test_other_readings_do_not_reproduce_table2(reading):
    for speed in (30.0, 10.0):
        assert np.sqrt(np.mean(_errors("S1", reading, speed) ** 2)) > 0.25


def test_the_quantised_rigid_outflow_of_table2_s2_cs_by_hand():
    from sumo_platoon.measures.outflow import quantised_rigid_outflow_vehps

    # n / (floor(n s / (v dt)) dt) with s = 10 m, v = 30 m/s, dt = 0.1 s: n s / (v dt) = n 10/3
    # floors to 13, 16, 20, 23, 26, 30, 33 for n = 4..10 (20 and 30 exactly: the guard)
    expected = [4 / 1.3, 5 / 1.6, 6 / 2.0, 7 / 2.3, 8 / 2.6, 9 / 3.0, 10 / 3.3]
    got = [quantised_rigid_outflow_vehps(n, 10.0, 30.0, 0.1) for n in range(4, 11)]
    assert got == pytest.approx(expected, rel=1e-12)
    assert [round(q, 2) for q in got] == [3.08, 3.12, 3.0, 3.04, 3.08, 3.0, 3.03]  # Table 2


def test_the_step_reading_takes_the_first_sample_beyond_even_between_samples():
    from sumo_platoon.measures.outflow import crossing_times_s

    t = np.array([0.0, 0.1, 0.2, 0.3])
    x = np.array([0.0, 1.0, 2.0, 3.0])
    assert crossing_times_s(t, x, 1.5, "step") == pytest.approx(0.2)
    assert crossing_times_s(t, x, 1.5, "interpolated") == pytest.approx(0.15)


# Passings and the four outflow readings by hand, a vehicle moving less than 1 m per sample.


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
