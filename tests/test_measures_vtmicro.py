"""VT-Micro (Eq. 34): the design notes' sanity values, the regimes, the clamp, the two
conventions and the paper's Table 4 magnitudes."""

from __future__ import annotations

import math

import numpy as np
import pytest

from sumo_platoon.errors import ParameterError
from sumo_platoon.measures import vtmicro
from sumo_platoon.measures.vtmicro import rate_from_model_units, rates, totals

NAN, INF = math.nan, math.inf


@pytest.mark.parametrize(
    "species, expected, rel",
    [("fuel", 2.303e-3, 5e-4), ("CO2", 5319.0, 2e-4), ("HC", 2.00, 2e-3),
     ("CO", 35.99, 5e-4), ("NOx", 7.87, 2e-3)],
)
def test_sanity_100_kmh_cruise(species, expected, rel):
    assert rate_from_model_units(species, 100.0, 0.0) == pytest.approx(expected, rel=rel)


def test_sanity_accelerating_and_idle():
    assert rate_from_model_units("fuel", 50.0, 3.6) == pytest.approx(4.08e-3, rel=1e-3)
    assert rate_from_model_units("fuel", 0.0, 0.0) == pytest.approx(4.375e-4, rel=1e-3)
    # SI inputs: 100/3.6 m/s at 1 m/s^2 is 100 km/h at 3.6 km/h/s
    assert rates(np.array([100 / 3.6]), np.array([0.0]))["CO2"][0] == pytest.approx(5319.0, rel=2e-4)


def test_co2_per_litre_near_2_3_kg():
    for v, a in [(30, 0), (60, 2), (100, 0), (80, -3)]:
        ratio = rate_from_model_units("CO2", v, a) / rate_from_model_units("fuel", v, a) / 1e6
        assert 2.0 < ratio < 2.6


def test_zero_acceleration_is_the_l_regime():
    e_l = vtmicro.coefficients()[("fuel", "L")]
    e_m = vtmicro.coefficients()[("fuel", "M")]
    v = 60.0
    by_hand_l = np.exp(sum(e_l[i, 0] * v**i for i in range(4)))
    assert rate_from_model_units("fuel", v, 0.0) == pytest.approx(by_hand_l, rel=1e-12)
    # just below zero the M set applies; its a^0 terms happen to be close but not equal
    by_hand_m = np.exp(sum(e_m[i, j] * v**i * (-1e-9) ** j for i in range(4) for j in range(4)))
    assert rate_from_model_units("fuel", v, -1e-9) == pytest.approx(by_hand_m, rel=1e-12)


def test_speed_and_acceleration_clamped_to_fitted_envelope():
    assert rate_from_model_units("fuel", 150.0, 0.0) == rate_from_model_units("fuel", 120.0, 0.0)
    assert rate_from_model_units("fuel", -5.0, 0.0) == rate_from_model_units("fuel", 0.0, 0.0)
    edge = rate_from_model_units("fuel", 50.0, -5.4)
    assert rate_from_model_units("fuel", 50.0, -32.4) == edge  # SUMO's emergency braking
    assert rate_from_model_units("fuel", 50.0, -32.4, clamp=False) > 1e12  # the runaway
    assert edge == pytest.approx(6.8e-4, rel=0.05)  # close to coasting, below cruising
    assert edge < rate_from_model_units("fuel", 50.0, 0.0)
    assert rate_from_model_units("NOx", 20.0, 20.0) == rate_from_model_units("NOx", 20.0, 13.32)
    # the power bound: at 108 km/h (30 m/s) at most 50/30 m/s^2 = 6 km/h/s
    assert rate_from_model_units("NOx", 108.0, 10.0) == pytest.approx(
        rate_from_model_units("NOx", 108.0, 6.0), rel=1e-12)
    assert rate_from_model_units("NOx", 108.0, 6.0) < 200  # mg/s; unclamped at 10: 1e6
    assert rate_from_model_units("NOx", 108.0, 10.0, clamp=False) > 1e6


def test_clamped_share():
    v = np.array([30.0, 30.0, 10.0, 10.0])
    a = np.array([0.0, 2.3, 2.3, -9.0])  # inside, above the power bound, inside, braking
    assert vtmicro.clamped_share(v, a) == pytest.approx(0.5)
    assert vtmicro.clamped_share(v, a, "paper") == pytest.approx(0.25)  # -9 < -5.4 only
    assert np.isnan(vtmicro.clamped_share(np.array([]), np.array([])))


def test_physical_totals_integrate():
    v = np.full(1000, 100 / 3.6)  # 100 s at 100 km/h
    tot = totals(v, np.zeros(1000), 0.1)
    assert tot["fuel"] == pytest.approx(2.303e-3 * 100, rel=5e-4)  # litres
    assert tot["CO2"] == pytest.approx(5319.0 * 100 / 1000, rel=2e-4)  # grams
    # 2.303e-3 L/s at 27.8 m/s: 8.29 L/100 km
    assert tot["fuel"] / (v.sum() * 0.1 / 1000) * 100 == pytest.approx(8.29, abs=0.01)


def test_paper_convention_by_hand():
    # speed 30 and acceleration 0 put in as km/h and km/h/s; 1200 rates summed, no step
    tot = totals(np.full(1200, 30.0), np.zeros(1200), 0.1, "paper")
    assert tot["fuel"] == pytest.approx(1200 * rate_from_model_units("fuel", 30.0, 0.0))
    assert tot["NOx"] == pytest.approx(1200 * rate_from_model_units("NOx", 30.0, 0.0) / 1000)


def _scenario2_leader():
    t = np.arange(1200) * 0.1
    v = np.full_like(t, 30.0)
    a = np.zeros_like(t)
    down = (t >= 30) & (t < 38)
    v[down], a[down] = 30 - 2.5 * (t[down] - 30), -2.5
    v[(t >= 38) & (t < 68)] = 10.0
    up = (t >= 68) & (t < 76)
    v[up], a[up] = 10 + 2.5 * (t[up] - 68), 2.5
    return v, a


def test_paper_convention_fits_table4_and_physical_does_not():
    # Table 4, Scenario 2, hybrid: per added member (slope over n = 4..10)
    table4_per_vehicle = {"fuel": 1.000, "HC": 0.975, "CO": 10.84, "NOx": 0.754, "CO2": 2309.0}
    v, a = _scenario2_leader()  # one vehicle driving Scenario 2 exactly
    paper = totals(v, a, 0.1, "paper")
    physical = totals(v, a, 0.1, "physical")
    for s in ("fuel", "HC", "CO", "CO2"):
        assert paper[s] == pytest.approx(table4_per_vehicle[s], rel=0.1)
    assert paper["NOx"] == pytest.approx(table4_per_vehicle["NOx"], rel=0.3)  # followers damp it
    # physically NOx per litre of fuel is ~3.8 g/L in this drive; Table 4 has ~0.75
    assert physical["NOx"] / physical["fuel"] > 3 * paper["NOx"] / paper["fuel"]
    assert physical["NOx"] / physical["fuel"] == pytest.approx(3.8, abs=0.2)
    assert physical["fuel"] == pytest.approx(0.34, abs=0.01)  # litres, a third of Table 4's


def test_bad_names():
    with pytest.raises(ParameterError):
        rate_from_model_units("SO2", 10.0, 0.0)
    with pytest.raises(ParameterError):
        totals(np.ones(3), np.zeros(3), 0.1, "metric")


def _ln_rate_by_hand(species: str, regime: str, v_kmh: float, a_kmhps: float) -> float:
    """sum_ij e_ij v^i a^j straight from the shipped CSV (no code of the module)."""
    import csv
    from pathlib import Path

    path = Path(vtmicro.__file__).resolve().parents[1] / "data" / "vt_micro_coefficients.csv"
    total = 0.0
    with path.open() as fh:
        for row in csv.DictReader(fh):
            if row["species"] == species and row["regime"] == regime:
                total += (float(row["coefficient"]) * v_kmh ** int(row["speed_power"])
                          * a_kmhps ** int(row["accel_power"]))
    return total


def test_rounding_noise_of_a_steady_speed_is_cruising_and_a_real_deceleration_is_not():
    v = 25.0  # m/s = 90 km/h
    cruise_l = np.exp(_ln_rate_by_hand("fuel", "L", 90.0, 0.0)) * 0.1
    cruise_m = np.exp(_ln_rate_by_hand("fuel", "M", 90.0, 0.0)) * 0.1
    assert cruise_m / cruise_l - 1 == pytest.approx(0.0211, abs=5e-4)  # the sets' jump at a = 0
    tol = vtmicro.NUMERICAL_ZERO_ACCEL_MPS2
    assert tol == 1e-9
    for noise in (1e-13, -1e-13, -0.99e-9, 0.99e-9):  # rounding noise: L at a = 0 exactly
        assert totals(np.array([v]), np.array([noise]), 0.1)["fuel"] == pytest.approx(
            cruise_l, rel=1e-12)
    # at the threshold itself it is no longer rounding noise: the M set
    at_tol = totals(np.array([v]), np.array([-tol]), 0.1)["fuel"]
    assert at_tol == pytest.approx(np.exp(_ln_rate_by_hand("fuel", "M", 90.0, -tol * 3.6)) * 0.1,
                                   rel=1e-12)
    # just past the numerical zero it is a deceleration, the M set at that acceleration
    decel = -1.01e-9
    got = totals(np.array([v]), np.array([decel]), 0.1)["fuel"]
    assert got == pytest.approx(np.exp(_ln_rate_by_hand("fuel", "M", 90.0, decel * 3.6)) * 0.1,
                                rel=1e-12)
    assert got / cruise_l - 1 == pytest.approx(0.0211, abs=5e-4)
    # the column pass and the per-sample rates apply the same rule
    speed = np.full((1, 4), v)
    accel = np.array([[1e-13, -1e-13, decel, 0.0]])
    by_column = vtmicro.totals_by_column(speed, accel, 0.1)["fuel"]
    assert by_column == pytest.approx([cruise_l, cruise_l, got, cruise_l], rel=1e-12)
    per_sample = rates(speed.ravel(), accel.ravel())["fuel"] * 0.1
    assert per_sample == pytest.approx(by_column, rel=1e-12)
    # the paper convention (m/s taken as km/h) uses the same SI threshold
    paper = totals(np.array([v]), np.array([-1e-13]), 0.1, convention="paper")["fuel"]
    assert paper == pytest.approx(np.exp(_ln_rate_by_hand("fuel", "L", 25.0, 0.0)), rel=1e-12)


# VT-Micro per-column totals from the coefficient table by hand, in small chunks, at the
# power bound.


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
