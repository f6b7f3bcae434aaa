"""The reference loop with communication: perfect links, a silent leader, the delay margin."""

import numpy as np
import pytest

from sumo_platoon.comm import degrade
from sumo_platoon.comm.params import CommParams
from sumo_platoon.comm.sim import simulate_comm
from sumo_platoon.core.integrator import integrate
from sumo_platoon.core.profiles import profile_from_dict
from sumo_platoon.core.topology import build_topology
from sumo_platoon.errors import ParameterError
from sumo_platoon.presets import preset
from sumo_platoon.stability import comm as scomm

SCENARIO2 = profile_from_dict({"name": "scenario2"})


@pytest.mark.parametrize("name", ["hybrid-5.2", "cs-5.2", "ctg-r3-5.2"])
def test_perfect_link_reproduces_the_reference_integrator(name):
    p = preset(name)
    ref = integrate(build_topology([p]), SCENARIO2, 120.0)
    lossless = simulate_comm(p, SCENARIO2, 120.0)
    # the integrator sums the laws' products in its slot order, this loop in the laws' order
    assert np.max(np.abs(lossless.position_m - ref["position_m"])) < 1e-9
    assert np.max(np.abs(lossless.speed_mps - ref["speed_mps"])) < 1e-10
    perfect = simulate_comm(p, SCENARIO2, 120.0, comm=CommParams(seed=7))
    assert np.array_equal(perfect.position_m, lossless.position_m)  # p = 0: exactly the lossless run
    assert not perfect.degraded.any() and not perfect.events


def test_silent_leader_degrades_opens_the_gap_and_recovers():
    p = preset("hybrid-5.2")
    c = CommParams()
    run = simulate_comm(p, SCENARIO2, 120.0, comm=c, outages=[("p0.v1", 20.0, 60.0)])
    h_deg = scomm.smallest_string_stable_gap_s(p.ctg, 0.5) + c.degraded_gap_margin_s
    followers = [f"p0.v{i}" for i in range(2, 6)]
    degraded = [e for e in run.events if e["event"] == "degraded"]
    closing = [e for e in run.events if e["event"] == "closing"]
    recovered = [e for e in run.events if e["event"] == "recovered"]
    # every follower of vehicle 1 degrades once the timeout (0.5 s) has passed, and only they
    assert sorted(e["vehicle"] for e in degraded) == followers
    assert all(e["time_s"] == pytest.approx(20.5) for e in degraded)
    # starts closing after recovery_s (3 s) of fresh messages once the outage ends, and is
    # back on the nominal law when the time gap has closed from h_deg to 0 at 0.1 s/s
    assert sorted(e["vehicle"] for e in closing) == followers == sorted(e["vehicle"] for e in recovered)
    assert all(e["time_s"] == pytest.approx(60.0 + 3.0 - 0.1) for e in closing)
    t_back = 62.9 + np.ceil(h_deg / (c.gap_closing_rate * 0.1)) * 0.1
    assert all(e["time_s"] == pytest.approx(t_back, abs=0.11) for e in recovered)
    k = int(round(59.0 / 0.1))
    assert np.allclose(run.time_gap_s[k, 2:], h_deg)
    gap = run.gap_m()
    # the gap opened during the braking of Scenario 2 (30-38 s) without collision
    assert np.nanmin(gap[:, 1:]) > 7.9
    # at 10 m/s the degraded law's equilibrium bumper gap is d + v (h + g) = 29.6 m; k_s = 0.1
    # makes it slow (time constant (k_v + h k_s)/k_s = 9.4 s), so 21 s after the braking every
    # follower is within 4 m of it
    eq = 5.0 + 10.0 * (h_deg + 0.1)
    assert np.all(np.abs(gap[k, 2:] - eq) < 4.0)
    # on the way back to the CS gap d + v g = 8 m at 30 m/s by the end (within 2.5 m, closing)
    k100 = int(round(100.0 / 0.1))
    assert np.all((gap[-1, 2:] > 8.0) & (gap[-1, 2:] < 10.5) & (gap[-1, 2:] < gap[k100, 2:]))
    # and smoothly: no follower accelerates harder than 3.5 m/s^2 (vehicle 0 brakes at 2.5)
    assert np.max(np.abs(run.accel_mps2[:, 2:])) < 3.5
    # the commanded jerk of every rate-limited step is within the bound
    du = np.abs(np.diff(run.command_mps2, axis=0)) / 0.1
    limited = run.limited[1:]
    assert limited[:, 2:].any() and np.max(du[limited]) <= c.transition_jerk_mps3 + 1e-9
    # vehicle 1 (CTG on the exogenous vehicle, whose messages keep coming) never degrades
    assert not run.degraded[:, 1].any()


def test_without_the_fallback_the_silent_leader_is_followed_blind():
    # the same outage with a timeout longer than the run: the CS followers keep reading
    # vehicle 1's last message and their spacing error grows, the leader-following term
    # pulls them by ever older positions
    p = preset("hybrid-5.2")
    blind = simulate_comm(p, SCENARIO2, 60.0, comm=CommParams(timeout_s=100.0, blend_s=0.1),
                          outages=[("p0.v1", 20.0, 60.0)])
    assert not blind.degraded.any()
    assert np.nanmin(blind.gap_m()[:, 2:]) < 0.0  # collision


def test_propagate_down_by_hand():
    own = np.array([False, True, False, False, False, False, False, True])
    platoon = np.array([0, 0, 0, 0, 1, 1, 1, 1])
    assert degrade.first_rows(platoon).tolist() == [0, 0, 0, 0, 4, 4, 4, 4]
    assert degrade.propagate_down(own, degrade.first_rows(platoon)).tolist() == [False, True, True, True, False, False, False, True]


def test_mode_hysteresis_by_hand():
    degraded, run = np.array([False]), np.array([0])
    seq = []
    for stale, fresh in [(1, 0), (0, 1), (0, 1), (1, 0), (0, 1), (0, 1), (0, 1)]:
        degraded, run, _, _ = degrade.update_mode(degraded, run, np.array([bool(stale)]),
                                                  np.array([bool(fresh)]), 3)
        seq.append(bool(degraded[0]))
    assert seq == [True, True, True, True, True, True, False]


def test_rate_limit_by_hand():
    cmd, limiting = degrade.transition_command_mps2(
        np.array([0.0, 0.0, 0.0]), np.array([1.0, 1.0, 1.0]), np.array([-2.0, -2.0, -2.0]),
        np.array([0.0, 0.5, 1.0]), np.array([0.0, 0.4, 1.0]), np.array([False, False, True]), 0.25)
    # row 0 nominal, untouched; row 1 blends to -0.5 but moves by 0.25 at most; row 2 still
    # catching up after its transition
    assert cmd.tolist() == [1.0, -0.25, -0.25] and limiting.tolist() == [False, True, True]


def test_outage_needs_a_known_vehicle():
    with pytest.raises(ParameterError, match="no such vehicle"):
        simulate_comm(preset("hybrid-5.2"), SCENARIO2, 10.0, comm=CommParams(), outages=[("v9", 1.0, 2.0)])


def _amplitude(signal, t, w):
    basis = np.c_[np.sin(w * t), np.cos(w * t), np.ones_like(t)]
    c = np.linalg.lstsq(basis, signal, rcond=None)[0]
    return float(np.hypot(c[0], c[1]))


def test_delay_margin_against_the_integration():
    # CTG r = 2 platoon: Definition 5 holds up to an extra message age of 0.307 s; at
    # dt = 0.02 s a run 0.05 s inside keeps |a_5/a_0| < 1 at its worst interior frequency,
    # a run 0.05 s outside amplifies at its worst frequency, each as the transfer function says
    p = preset("ctg-r2-5.2")
    margin = scomm.delay_margin(p, "definition5_exact").margin_s
    assert margin == pytest.approx(0.3074, abs=1e-3)
    w = np.linspace(0.3, 2.0, 1701)
    for x, amplifies in ((0.26, False), (0.36, True)):
        ratio = np.abs(scomm.comm_position_ratios(p, w, x)[-1])
        w_star = float(w[np.argmax(ratio)])
        profile = profile_from_dict({"name": "sinusoid", "amplitude_mps2": 0.3,
                                     "angular_frequency_rad_s": w_star, "initial_speed": 25.0})
        run = simulate_comm(p, profile, 120.0, step_s=0.02, extra_age_s=x)
        late = run.time_s > 60.0
        measured = (_amplitude(run.accel_mps2[late, -1], run.time_s[late], w_star)
                    / _amplitude(run.accel_mps2[late, 0], run.time_s[late], w_star))
        assert measured == pytest.approx(ratio.max(), rel=3e-3)
        assert (measured > 1.0) == amplifies


@pytest.mark.parametrize("below_the_gap", [False, True])
def test_all_degraded_platoon_against_the_sensor_only_transfer_function(below_the_gap):
    # every vehicle silent from the start: all five run the sensor-only law; at the chosen
    # gap |a_5/a_0| = |K0/D|^5 < 1, at h = 1 s (below the smallest string-stable 2.26 s) > 1
    p = preset("hybrid-5.2")
    h_min = scomm.smallest_string_stable_gap_s(p.ctg, 0.5)
    h, w = (1.0, 0.16) if below_the_gap else (h_min + 0.1, 0.3)
    predicted = float(scomm.sensor_only_ratio(np.array([w]), p.ctg, 0.5, h)[0] ** 5)
    profile = profile_from_dict({"name": "sinusoid", "amplitude_mps2": 0.2, "angular_frequency_rad_s": w,
                                 "initial_speed": 25.0, "start_s": 40.0})
    run = simulate_comm(p, profile, 180.0, comm=CommParams(degraded_time_gap_s=h, gap_opening_rate=1.0),
                        step_s=0.05, outages=[(f"p0.v{i}", 0.0, 1e9) for i in range(6)])
    late = run.time_s > 110.0
    assert run.degraded[late][:, 1:].all() and not run.floored[late].any()
    measured = (_amplitude(run.accel_mps2[late, -1], run.time_s[late], w)
                / _amplitude(run.accel_mps2[late, 0], run.time_s[late], w))
    assert measured == pytest.approx(predicted, rel=0.015)
    assert (measured > 1.0) == below_the_gap
