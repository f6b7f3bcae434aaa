"""Issue 13: the ``paper`` convention set, each option against hand-computed values, and the
stability analysis of the loop as it runs against the reference integrator and SUMO."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from sumo_platoon.conventions import CONVENTION_SETS, expand, measure_conventions
from sumo_platoon.core.integrator import simulate
from sumo_platoon.core.profiles import LargeDecelAccel, PeriodicFluctuation, Sinusoid
from sumo_platoon.core.topology import build_topology
from sumo_platoon.errors import ParameterError, ScenarioError
from sumo_platoon.measures.jerk import max_jerk_by_column_mps3
from sumo_platoon.measures.moe import MoeConventions, compute_moe
from sumo_platoon.measures.outflow import crossing_times_s, quantised_rigid_outflow_vehps
from sumo_platoon.params import DelayParams
from sumo_platoon.presets import PRESETS, preset
from sumo_platoon.scenario import load_scenario
from sumo_platoon.stability.discrete import LoopSetting, discrete_verdict, speed_ratios

ROOT = Path(__file__).resolve().parents[1]
K_A, PHI, STEP_MPS2 = 0.84, 0.5, 2.5


def _jerks(name: str, lag: str, accel: str, n: int = 5) -> np.ndarray:
    p = PRESETS[name].with_(size=n)
    f = simulate(p, LargeDecelAccel(), 120, lag_method=lag, leader_acceleration=accel)
    a = f.pivot(index="time_s", columns="member", values="accel_mps2").to_numpy()
    return max_jerk_by_column_mps3(a, 0.1)


@pytest.mark.parametrize(("name", "expected"), [
    ("ctg-r2-5.2", K_A * STEP_MPS2 / PHI), ("ctg-r3-5.2", K_A * STEP_MPS2 / PHI),
    ("hybrid-5.2", K_A * STEP_MPS2 / PHI), ("cs-5.2", STEP_MPS2 / PHI)])
def test_euler_lag_with_the_broadcast_acceleration_gives_table6_s2(name, expected):
    # vehicle 1 at the first braking step: u jumps by k_a * 2.5 (CTG) or 2.5 (CS: its law
    # carries a_0 with weight (1 + q3) / (1 + q3)), nothing else has moved yet; forward
    # Euler moves a by dt / phi of that, so the jerk is k_a 2.5 / phi = 4.20 or 2.5 / phi = 5.00
    assert expected == pytest.approx(5.0 if name == "cs-5.2" else 4.2)
    j = _jerks(name, "euler", "profile")
    assert j[1] == pytest.approx(expected, rel=1e-3)
    # either choice alone misses it: the ZOH lag scales the first jerk by
    # (1 - exp(-dt/phi)) / (dt/phi) = 0.906, the sensed a_0 arrives with v_0 already 0.25 m/s down
    zoh = _jerks(name, "zoh", "profile")[1]
    assert zoh == pytest.approx(expected * (1 - math.exp(-0.2)) / 0.2, rel=1e-3)
    assert abs(_jerks(name, "euler", "sensed")[1] / expected - 1) > 0.05


def test_lag_jerk_reading_gives_table6_s2_under_the_zoh_lag():
    from sumo_platoon.measures.jerk import lag_jerk_factor
    from sumo_platoon.studies.backends import reference_moe

    # (dt/phi) / (1 - exp(-dt/phi)) at dt = 0.1 s, phi = 0.5 s; 1 for the Euler lag
    assert lag_jerk_factor(0.5, 0.1, "zoh") == pytest.approx(0.2 / (1 - math.exp(-0.2)))
    assert lag_jerk_factor(0.5, 0.1, "euler") == pytest.approx(1.0)
    for label, expected in (("hybrid", K_A * STEP_MPS2 / PHI), ("cs", STEP_MPS2 / PHI)):
        sc = load_scenario(ROOT / "scenarios" / f"scenario2-{label}.toml", ["conventions=paper"])
        moe = reference_moe(sc)["moe"]
        assert moe["Jmax_mps3"].iloc[-1] == pytest.approx(expected, rel=1e-3)
        assert moe["conv_jerk_reading"].iloc[-1] == "lag"
    with pytest.raises(ParameterError, match="needs each vehicle's actuation_lag_s"):
        compute_moe(pd.DataFrame({"time_s": [0.0, 0.1], "vehicle": ["a", "a"], "x_m": [0, 1.0],
                                  "speed_mps": [1.0, 1.0], "accel_mps2": [0.0, 0.0]}),
                    [{"id": "a", "platoon": 0, "member": 1}], jerk_reading="lag")


def test_profile_acceleration_is_right_continuous():
    prof = LargeDecelAccel()
    # at the corners the slope about to be driven (what the leader broadcasts at t)
    assert list(prof.accel_mps2(np.array([29.9, 30.0, 37.9, 38.0, 68.0, 76.0]))) == [
        0.0, -2.5, -2.5, 0.0, 2.5, 0.0]
    s1 = PeriodicFluctuation()
    t = np.array([12.5, 17.5, 95.0])  # a quarter and three quarters into a 10 s period
    np.testing.assert_allclose(s1.accel_mps2(t), [-2.3, 2.3, 0.0], atol=1e-12)
    sin = Sinusoid(amplitude_mps2=0.5, angular_frequency_rad_s=0.5, start_s=2.0)
    np.testing.assert_allclose(sin.accel_mps2(np.array([1.0, 2.0 + math.pi])), [0.0, 0.5])


def test_quantised_cs_outflow_is_table2_s2():
    # n / (floor(n (L + d) / (v dt)) dt), L + d = 10 m, v = 30 m/s, dt = 0.1 s: floor of
    # 13.3, 16.7, 20, 23.3, 26.7, 30, 33.3 steps
    steps = [13, 16, 20, 23, 26, 30, 33]
    got = [quantised_rigid_outflow_vehps(n, 10.0, 30.0, 0.1) for n in range(4, 11)]
    assert got == pytest.approx([n / (s * 0.1) for n, s in zip(range(4, 11), steps, strict=True)])
    paper = [3.07, 3.12, 3.00, 3.04, 3.07, 3.00, 3.03]
    assert np.max(np.abs(np.array(got) - paper)) < 0.01  # the paper truncates to 2 decimals


def test_stepped_passings_of_a_rigid_platoon_give_the_formula():
    # vehicle 0 crosses 0.5 m past a point it reaches on a step; members 10 m apart at 30 m/s
    t = np.arange(0, 60, 0.1)
    for n in range(4, 11):
        x = {k: 1001.0 - 10.0 * k + 30.0 * (t - 16.7) for k in range(n + 1)}
        stepped = [crossing_times_s(t, x[k], 1001.5, "step") for k in range(n + 1)]
        interp = [crossing_times_s(t, x[k], 1001.5) for k in range(n + 1)]
        assert n / (stepped[-1] - stepped[0]) == pytest.approx(
            quantised_rigid_outflow_vehps(n, 10.0, 30.0, 0.1), rel=1e-9)
        assert n / (interp[-1] - interp[0]) == pytest.approx(3.0, rel=1e-9)


def test_jmax_scope_leader_takes_member_1_only():
    t = np.arange(0, 1.0, 0.1)
    accel = {"v0": np.zeros(t.size), "v1": np.r_[0, 0.4, 0.4, np.zeros(7)],
             "v2": np.r_[0, 0, 0, 0.9, np.zeros(6)]}
    fcd = pd.DataFrame([{"time_s": tk, "vehicle": v, "x_m": 100 - 20 * i + tk,
                         "speed_mps": 1.0, "accel_mps2": accel[v][k]}
                        for k, tk in enumerate(t) for i, v in enumerate(accel)])
    vehicles = [{"id": v, "platoon": 0, "member": i} for i, v in enumerate(accel)]
    members = compute_moe(fcd, vehicles, step_s=0.1)
    leader = compute_moe(fcd, vehicles, step_s=0.1, jmax_scope="leader")
    assert members["Jmax_mps3"].iloc[-1] == pytest.approx(9.0)  # 0.9 / 0.1, vehicle 2
    assert leader["Jmax_mps3"].iloc[-1] == pytest.approx(4.0)  # 0.4 / 0.1, vehicle 1
    with pytest.raises(ParameterError, match="jmax_scope 'tail'"):
        MoeConventions(jmax_scope="tail")


def test_paper_set_expands_into_named_options_and_explicit_keys_win():
    assert set(CONVENTION_SETS["paper"]) == {
        "uncompensated_spacing", "communicated_acceleration", "lag_jerk", "cs_vehicle1_leader",
        "jmax_leader", "stepped_passing"}
    assert set(CONVENTION_SETS["paper-euler"]) ^ set(CONVENTION_SETS["paper"]) == {
        "lag_jerk", "euler_lag"}
    sc = load_scenario(ROOT / "scenarios" / "scenario2-cs.toml", ["conventions=paper"])
    p = sc.platoons[0].params
    assert (sc.conventions, sc.lag_method, sc.leader.acceleration, p.cs_leader) == (
        "paper", "zoh", "profile", "first")
    assert p.delays.g_s == 0.0
    assert measure_conventions("paper") == {"jmax_scope": "leader", "passing_times": "step",
                                            "jerk_reading": "lag"}
    euler = load_scenario(ROOT / "scenarios" / "scenario2-cs.toml", ["conventions=paper-euler"])
    assert euler.lag_method == "euler" and "jerk_reading" not in measure_conventions("paper-euler")
    kept = load_scenario(ROOT / "scenarios" / "scenario2-cs.toml",
                         ["conventions=paper-euler", "lag_method=zoh"])
    assert kept.lag_method == "zoh" and kept.leader.acceleration == "profile"
    raw = {"conventions": "paper", "platoon": [{"delays": {"sensor_delay_s": 0.05}}]}
    assert expand(raw)["platoon"][0]["delays"]["sensor_delay_s"] == 0.05
    assert raw == {"conventions": "paper", "platoon": [{"delays": {"sensor_delay_s": 0.05}}]}
    default = load_scenario(ROOT / "scenarios" / "scenario2-cs.toml")
    assert (default.conventions, default.lag_method, default.leader.acceleration) == (
        "default", "zoh", "sensed")


def test_bad_convention_set_names_the_key():
    with pytest.raises(ScenarioError, match=r"conventions.*'papr'.*did you mean 'paper'"):
        load_scenario(ROOT / "scenarios" / "scenario2-cs.toml", ["conventions=papr"])
    with pytest.raises(ScenarioError, match="leader.acceleration"):
        load_scenario(ROOT / "scenarios" / "scenario2-cs.toml", ["leader.acceleration=known"])


def test_zero_delays_put_the_cs_platoon_at_the_uncompensated_spacing():
    p = PRESETS["cs-5.2"].with_(size=6, delays=DelayParams(0, 0, 0, 0))
    topo = build_topology([p])
    gaps = np.diff(-topo.equilibrium_positions_m(1000.0, 30.0))
    np.testing.assert_allclose(gaps, 10.0)  # L + d, not L + d + v g = 13 m


def _steady_ratio(params, w, setting: LoopSetting, periods: int = 12) -> float:
    # a long sinusoidal drive, the last 4 periods after the transient has decayed
    duration = 2 * math.pi / w * periods
    f = simulate(params, Sinusoid(amplitude_mps2=0.5, angular_frequency_rad_s=w,
                                  initial_speed=25.0), duration, step_s=setting.step_s,
                 lag_method=setting.lag_method)
    a = f.pivot(index="time_s", columns="member", values="accel_mps2")
    tail = a[a.index > duration - 4 * 2 * math.pi / w]
    return float(tail.iloc[:, -1].abs().max() / tail.iloc[:, 0].abs().max())


@pytest.mark.parametrize("lag", ["zoh", "euler"])
def test_z_domain_ratio_matches_the_reference_integrator(lag):
    params = preset("unstable-5.1", size=5)
    setting = LoopSetting(0.1, lag)
    w = 0.76
    exact = float(np.abs(speed_ratios(build_topology([params]), np.array([w]), setting)[-1, 0]))
    assert _steady_ratio(params, w, setting) == pytest.approx(exact, rel=2e-3)
    if lag == "zoh":  # the figure: 1.120 sampled against 1.047 continuous
        assert exact == pytest.approx(1.120, abs=1e-3)
        v = discrete_verdict(params, setting)
        assert v.continuous_tail_ratio_max == pytest.approx(1.047, abs=1e-3)
        assert not v.tail_attenuates and v.locally_stable


def test_z_domain_stable_instance_and_interpolated_delays():
    params = preset("stable-5.1", size=5)
    zoh = discrete_verdict(params, LoopSetting(0.1, "zoh"))
    euler = discrete_verdict(params, LoopSetting(0.1, "euler"))
    # the ZOH loop amplifies by 0.19 % near 0.57 rad/s; its steady state shows it
    assert zoh.tail_ratio_max == pytest.approx(1.0019, abs=2e-4) and not zoh.tail_attenuates
    assert _steady_ratio(params, zoh.tail_ratio_w_rad_s, LoopSetting(0.1, "zoh")) == pytest.approx(
        zoh.tail_ratio_max, rel=1e-3)
    assert euler.tail_attenuates
    # a delay of 1.5 steps (interpolated) is between the 1- and 2-step loops at every w
    w = np.array([0.3, 0.8, 2.0])
    ratios = []
    for g in (0.1, 0.15, 0.2):
        p = params.with_(delays=DelayParams(0.02, 0.1, 0.1, g))
        ratios.append(np.abs(speed_ratios(build_topology([p]), w,
                                          LoopSetting(0.05, "zoh", interpolate_delays=True))[-1]))
    lo, mid, hi = ratios
    assert np.all((mid - lo) * (mid - hi) <= 1e-12)


def test_z_domain_ratio_matches_a_short_sumo_run(tmp_path):
    from sumo_platoon import api

    w = 0.76
    sc = load_scenario(ROOT / "scenarios" / "unstable-5.1.toml", [
        "leader.profile={name='sinusoid', amplitude_mps2=0.5, angular_frequency_rad_s=0.76, "
        "initial_speed=25.0}", "duration_s=100", "outputs.engine_log=false"])
    res = api.run(sc, tmp_path / "run", compute_moe=False)
    assert res.ok
    from sumo_platoon.outputs.fcd import find_fcd, read_fcd

    fcd = read_fcd(find_fcd(tmp_path / "run"))
    a = fcd.pivot_table(index="time_s", columns="vehicle", values="accel_mps2", observed=True)
    a = a[a.index > 100 - 4 * 2 * math.pi / w]
    ids = sorted(a.columns)
    ratio = float(a[ids[-1]].abs().max() / a[ids[0]].abs().max())
    exact = float(np.abs(speed_ratios(build_topology([sc.platoons[0].params]), np.array([w]),
                                      LoopSetting(0.1, "zoh"))[-1, 0]))
    assert ratio == pytest.approx(exact, rel=3e-3)


def test_study_points_under_the_paper_set():
    from sumo_platoon.studies.reproduce import PAPER_DETECTORS_M, paper_markers, study_points

    default = study_points("reference", n_values=(4,), platoons=(1,), figure3=False)
    paper = study_points("reference", n_values=(4,), platoons=(1,), figure3=False,
                         conventions="paper")
    assert all(p.measures == {} and "conventions" not in p.overrides for p in default)
    for p in paper:
        assert p.overrides["conventions"] == "paper"
        assert p.measures == measure_conventions("paper")
        s2 = p.values["scenario"] == "S2"
        assert (p.overrides.get("detectors.positions_m") == [PAPER_DETECTORS_M["S2"]]) == s2
    # vehicle 0 reaches 500 + 3k m on a step (30 m/s, 0.1 s): the S2 position is 0.5 m past one
    assert (PAPER_DETECTORS_M["S2"] - 500.0) % 3.0 == pytest.approx(0.5)
    assert paper_markers("default")[0].startswith("<!-- BEGIN GENERATED by `sumo-platoon reproduce`")
    assert "--conventions paper`" in paper_markers("paper")[0]
    with pytest.raises(ParameterError, match="convention set 'nope'"):
        study_points("reference", conventions="nope")


def test_a_sweep_point_under_the_paper_set_is_measured_by_it(tmp_path):
    from sumo_platoon.studies.backends import run_reference
    from sumo_platoon.studies.sweep import SweepPoint

    base = ROOT / "scenarios" / "scenario2-hybrid.toml"
    point = SweepPoint(0, base, {}, {"conventions": "paper", "platoon.n": 4}, "reference")
    moe = run_reference(point, tmp_path)["moe"].iloc[-1]
    assert (moe["conv_jmax_scope"], moe["conv_jerk_reading"], moe["conv_passing_times"]) == (
        "leader", "lag", "step")
    assert moe["Jmax_mps3"] == pytest.approx(K_A * STEP_MPS2 / PHI, rel=1e-3)
    plain = run_reference(SweepPoint(0, base, {}, {"platoon.n": 4}, "reference"), tmp_path)["moe"]
    assert plain.iloc[-1]["conv_jmax_scope"] == "members"
    assert plain.iloc[-1]["Jmax_mps3"] == pytest.approx(4.126, abs=1e-3)  # ZOH, sensed a_0
