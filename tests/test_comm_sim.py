"""The reference loop with communication: perfect links, a silent leader, the delay margin."""

from __future__ import annotations

import numpy as np
import pytest

from sumo_platoon.comm import degrade
from sumo_platoon.comm.params import CommParams
from sumo_platoon.comm.sim import _extra, _Lookups, simulate_comm
from sumo_platoon.core.integrator import integrate
from sumo_platoon.core.profiles import Sinusoid, profile_from_dict
from sumo_platoon.core.topology import build_topology
from sumo_platoon.errors import ParameterError
from sumo_platoon.params import DelayParams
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


# comm/sim.py by hand, on short runs: the look-ups' delays in steps and the links they
# read (which pairs, in which order), the refusals, the extra age of an outage step by step,
# the gaps at the equilibrium start, and perfect links against the reference integrator.


WAVE = Sinusoid(amplitude_mps2=1.0, angular_frequency_rad_s=1.0, initial_speed=20.0)


def test_look_ups_of_a_hybrid_platoon_by_hand():
    # vehicle 0 (exogenous), 1 (CTG on 0), 2 (CS: predecessor and leader 1), 3 (CS:
    # predecessor 2, leader 1). g = 0.1 s = 1 step; the CS leader 2 hops ahead: 2 g
    topo = build_topology([preset("hybrid-5.2", size=3)])
    look = _Lookups(topo, 0.1)
    assert look.ctg_delay.tolist() == [[1]]
    assert look.cs_pred_delay.tolist() == [1, 1] and look.cs_lead_delay.tolist() == [1, 2]
    assert look.max_planned == 2
    # links in the order they are first needed: 0 -> 1 (the exogenous acceleration), 1 -> 2
    # (predecessor's acceleration; its leader is the same vehicle: the same link), 2 -> 3,
    # 1 -> 3 (the leader, not the predecessor: every term of it is sent)
    assert list(zip(look.senders.tolist(), look.receivers.tolist(), strict=True)) == [
        (0, 1), (1, 2), (2, 3), (1, 3)]
    assert look.ctg_link.tolist() == [[0]]
    assert look.cs_pred_link.tolist() == [1, 2] and look.cs_lead_link.tolist() == [1, 3]
    assert look.cs_lead_sensed.tolist() == [True, False]
    # without the exogenous acceleration vehicle 1 reads nothing from a message
    blind = _Lookups(build_topology([preset("hybrid-5.2", size=3).with_(
        exogenous_acceleration_known=False)]), 0.1)
    assert blind.ctg_link.tolist() == [[-1]]
    assert list(zip(blind.senders.tolist(), blind.receivers.tolist(), strict=True)) == [
        (1, 2), (2, 3), (1, 3)]


def test_look_ups_of_a_ctg_platoon_over_two_predecessors():
    # vehicle 2 looks at 1 (sensed position and speed, sent acceleration) and at 0 (every
    # term sent): two links, even where the acceleration weight is 0
    topo = build_topology([preset("ctg-r2-5.2", size=2).with_(exogenous_acceleration_known=False)])
    look = _Lookups(topo, 0.1)
    assert topo.ctg.pred.tolist()[1] == [1, 0]
    assert look.ctg_link.tolist() == [[-1, -1], [0, 1]]
    assert list(zip(look.senders.tolist(), look.receivers.tolist(), strict=True)) == [(1, 2), (0, 2)]
    # vehicle 1 has one predecessor (its second column inactive, delay 0): g; vehicle 2 g, 2 g
    assert look.ctg_delay.tolist() == [[1, 0], [1, 2]]
    assert look.max_planned == 2


def test_planned_delays_must_be_whole_steps():
    topo = build_topology([preset("hybrid-5.2", size=2)])
    with pytest.raises(ParameterError, match="a planned delay is not a whole number of steps of 0.03 s"):
        _Lookups(topo, 0.03)
    # 0.1 s at 0.05 s: 2 steps. A g of 0.1 + 0.5e-10 s is 1 + 0.5e-9 steps of 0.1 s: one
    # step (tolerance 1e-9); 0.1 + 1.005e-10 s is 1 + 1.005e-9 steps: refused
    assert _Lookups(topo, 0.05).ctg_delay.tolist() == [[2]]
    assert _Lookups(topo, 0.05).cs_lead_delay.tolist() == [2]
    near = preset("hybrid-5.2", size=1).with_(delays=DelayParams(0.02, 0.1, 0.1, 0.1 + 0.5e-10))
    assert _Lookups(build_topology([near]), 0.1).ctg_delay.tolist() == [[1]]
    off = preset("hybrid-5.2", size=1).with_(delays=DelayParams(0.02, 0.1, 0.1, 0.1 + 1.005e-10))
    with pytest.raises(ParameterError, match="not a whole number"):
        _Lookups(build_topology([off]), 0.1)


def test_extra_of_a_link_and_none():
    np.testing.assert_array_equal(_extra(np.array([3, 5]), np.array([[1, -1], [0, 1]])),
                                  [[5, 0], [3, 5]])


def test_refusals():
    p = preset("hybrid-5.2", size=2)
    for bad in (0.0, -1.0, np.nan, np.inf):
        with pytest.raises(ParameterError, match="duration_s = .*: must be finite and > 0"):
            simulate_comm(p, WAVE, bad)
    for bad in (0.05, -0.1, 0.1 + 1.005e-9):
        with pytest.raises(ParameterError, match=r"extra_age_s = .*: a whole number >= 0 of steps of 0.1 s"):
            simulate_comm(p, WAVE, 0.5, extra_age_s=bad)
    simulate_comm(p, WAVE, 0.5, extra_age_s=0.1 + 0.5e-9)  # within the 1e-9 tolerance
    with pytest.raises(ParameterError, match=r"extra_age_s is for runs without a link model"):
        simulate_comm(p, WAVE, 0.5, comm=CommParams(), extra_age_s=0.1)
    simulate_comm(p, WAVE, 0.5, comm=CommParams(), extra_age_s=0.0)
    with pytest.raises(ParameterError, match=r"outages need a link model \(comm\)"):
        simulate_comm(p, WAVE, 0.5, outages=[("p0.v1", 0.0, 1.0)])
    with pytest.raises(ParameterError, match=r"outage of 'p0.v9': no such vehicle; vehicles: "
                                             r"p0.v0, p0.v1, p0.v2"):
        simulate_comm(p, WAVE, 0.5, comm=CommParams(), outages=[("p0.v9", 0.0, 1.0)])


@pytest.mark.parametrize("name", ["hybrid-5.2", "cs-5.2", "ctg-r2-5.2"])
def test_perfect_links_are_the_reference_integrator_on_a_short_wave(name):
    p = preset(name, size=3)
    ref = integrate(build_topology([p]), WAVE, 4.0)
    run = simulate_comm(p, WAVE, 4.0)
    np.testing.assert_allclose(run.position_m, ref["position_m"], rtol=0, atol=1e-9)
    np.testing.assert_allclose(run.speed_mps, ref["speed_mps"], rtol=0, atol=1e-10)
    np.testing.assert_allclose(run.accel_mps2[1:], ref["accel_mps2"][1:], rtol=0, atol=1e-8)
    np.testing.assert_array_equal(run.time_s, np.arange(41) * 0.1)
    perfect = simulate_comm(p, WAVE, 4.0, comm=CommParams(seed=3))
    np.testing.assert_array_equal(perfect.position_m, run.position_m)
    assert perfect.extra_age_steps.max() == 0 and not perfect.degraded.any()
    assert not perfect.floored.any() and not perfect.limited.any() and perfect.weight.max() == 0.0
    for method in ("euler",):
        ref = integrate(build_topology([p]), WAVE, 2.0, lag_method=method, step_method="euler")
        run = simulate_comm(p, WAVE, 2.0, lag_method=method, step_method="euler")
        np.testing.assert_allclose(run.position_m, ref["position_m"], rtol=0, atol=1e-9)


def test_a_constant_extra_age_is_a_longer_communication_delay():
    # 0.2 s of extra age on every communicated look-up = the integrator with the
    # communicated look-ups 2 steps older: for a CS platoon whose leader is its
    # predecessor (cs_leader "first", size 1) only the acceleration is sent, read at g + 0.2
    p = preset("hybrid-5.2", size=1)
    base = simulate_comm(p, WAVE, 3.0)
    aged = simulate_comm(p, WAVE, 3.0, extra_age_s=0.2)
    assert np.max(np.abs(aged.position_m - base.position_m)) > 1e-4
    # vehicle 1's CTG law by hand at step 20 from the logged states: the predecessor's
    # position and speed 1 step back (g), its acceleration 3 steps back (g + 0.2 s)
    k = 20
    x, v, a = aged.position_m, aged.speed_mps, aged.accel_mps2
    c = p.ctg
    e = x[k - 1, 0] - x[k, 1] - 5.0 - 5.0 - c.time_gap_s * v[k, 1]
    u = c.k_s * e + c.k_v * (v[k - 1, 0] - v[k, 1]) + c.k_a * (a[k - 3, 0] - a[k, 1])
    assert aged.command_mps2[k, 1] == pytest.approx(u, rel=1e-9)


def test_an_outage_ages_the_messages_from_its_start_to_its_end_step_by_step():
    # vehicle 1 silent for t in [1.0, 1.5): its last message leaves at 0.9 s, so the
    # receivers' extra age is 1, 2, 3, 4, 5 steps at 1.0 ... 1.4 s and 0 from 1.5 s
    p = preset("hybrid-5.2", size=3)
    run = simulate_comm(p, WAVE, 2.0, comm=CommParams(timeout_s=5.0), outages=[("p0.v1", 1.0, 1.5)])
    assert run.extra_age_steps[8:18, 2].tolist() == [0, 0, 1, 2, 3, 4, 5, 0, 0, 0]
    assert run.extra_age_steps[8:18, 3].tolist() == [0, 0, 1, 2, 3, 4, 5, 0, 0, 0]
    assert run.extra_age_steps[:, 1].max() == 0  # vehicle 1 hears vehicle 0, not muted
    assert not run.degraded.any()


def test_gaps_at_the_equilibrium_start_by_hand():
    # hybrid-5.2 at 20 m/s: the laws read the predecessor g = 0.1 s back, so each gap holds
    # the v g = 2 m it drove since: vehicle 1 (CTG) s0 + h v + v g = 5 + 28 + 2 = 35 m
    # bumper to bumper, the CS members s0 + v g = 7 m; no gap for vehicle 0
    run = simulate_comm(preset("hybrid-5.2", size=3), WAVE, 0.5)
    gap = run.gap_m()
    assert np.isnan(gap[:, 0]).all()
    np.testing.assert_allclose(gap[0, 1:], [35.0, 7.0, 7.0], rtol=0, atol=1e-9)
    np.testing.assert_allclose(gap[:, 1:], run.position_m[:, :-1] - run.position_m[:, 1:] - 5.0,
                               rtol=0, atol=1e-12)


def test_a_delay_of_exactly_the_tolerance_rounds_to_no_step():
    # 1 ns delays at a 1 s step: 1e-9 steps, |d - 0| = 1e-9 is within the tolerance:
    # every look-up reads the present sample (0 steps)
    tiny = preset("hybrid-5.2", size=2).with_(delays=DelayParams(1e-9, 1e-9, 1e-9, None))
    look = _Lookups(build_topology([tiny]), 1.0)
    assert look.ctg_delay.tolist() == [[0]] and look.cs_pred_delay.tolist() == [0]
    assert look.max_planned == 0


def test_a_platoon_that_reads_no_message_runs_with_an_empty_link_table():
    # one CS vehicle behind an exogenous leader whose acceleration it does not use: every
    # look-up is sensed, no link; with a link model it is the integrator's run all the same
    p = preset("cs-5.2", size=1).with_(exogenous_acceleration_known=False)
    look = _Lookups(build_topology([p]), 0.1)
    assert look.senders.size == 0
    assert look.cs_pred_link.tolist() == [-1] and look.cs_lead_link.tolist() == [-1]
    ref = integrate(build_topology([p]), WAVE, 2.0)
    run = simulate_comm(p, WAVE, 2.0, comm=CommParams())
    np.testing.assert_allclose(run.position_m, ref["position_m"], rtol=0, atol=1e-9)
    assert run.extra_age_steps.max() == 0 and not run.degraded.any()


def test_look_ups_of_a_cs_platoon_led_by_a_vehicle_whose_acceleration_is_unknown():
    # cs-5.2: both members take vehicle 0 as leader. Vehicle 1: predecessor = leader = 0,
    # weight 0: all sensed, no link. Vehicle 2: its predecessor 1's acceleration (link 0)
    # and the leader's position and speed, sent although its acceleration is not used
    # (link 1, 2 hops: 2 g)
    p = preset("cs-5.2", size=2).with_(exogenous_acceleration_known=False)
    look = _Lookups(build_topology([p]), 0.1)
    assert look.cs_pred_link.tolist() == [-1, 0] and look.cs_lead_link.tolist() == [-1, 1]
    assert list(zip(look.senders.tolist(), look.receivers.tolist(), strict=True)) == [(1, 2), (0, 2)]
    assert look.cs_lead_sensed.tolist() == [True, False]
    assert look.cs_lead_delay.tolist() == [1, 2]


def test_an_extra_age_of_exactly_the_tolerance_is_no_extra_age():
    p = preset("hybrid-5.2", size=1)
    np.testing.assert_array_equal(simulate_comm(p, WAVE, 1.0, extra_age_s=1e-9).position_m,
                                  simulate_comm(p, WAVE, 1.0).position_m)


def test_the_run_s_link_table_holds_exactly_its_links():
    # one link (vehicle 0's acceleration to vehicle 1) under 50 % Bernoulli loss: the
    # random stream is drawn one block as wide as the table a step, so the run's ages are
    # those of a table of that one link alone, step by step
    from sumo_platoon.comm.links import LinkTable

    p = preset("hybrid-5.2", size=1)
    comm = CommParams(loss_model="bernoulli", loss_probability=0.5, seed=11, timeout_s=5.0)
    run = simulate_comm(p, WAVE, 3.0, comm=comm)
    table = LinkTable(comm, 0.1, capacity=1)
    table.add(np.array([0]), np.array([1]))
    ages = [int(table.advance()[0]) for _ in range(31)]
    assert run.extra_age_steps[:, 1].tolist() == ages
    assert max(ages) >= 2  # the loss did act


def test_the_extra_age_read_is_capped_where_the_nominal_law_no_longer_counts():
    # a silent leader for 4 s: the ages read grow to timeout + blend + 1 = 5 + 10 + 1 = 16
    # steps and stay there; by then the blend has handed the command to the sensor-only
    # law entirely (its weight 1)
    p = preset("hybrid-5.2", size=2)
    run = simulate_comm(p, WAVE, 6.0, comm=CommParams(), outages=[("p0.v1", 1.0, 5.0)])
    age = run.extra_age_steps[:, 2]
    assert age.max() == 16
    assert age[10:26].tolist() == list(range(1, 17))  # 1.0 s ... 2.5 s
    assert (age[25:50] == 16).all()
    # the blend: degraded at age 6 (1.5 s), the sensor-only law's weight up 0.1 a step,
    # 1 from age 15 on: the nominal law reads ages up to 14, below the cap, and at the
    # cap it has no weight left
    assert run.weight[14:25, 2].round(12).tolist() == [round(0.1 * i, 12) for i in range(11)]
    assert (run.weight[age == 16, 2] == 1.0).all()


def test_a_constant_extra_age_on_a_cs_law_by_hand():
    # cs-5.2, one member: predecessor and leader are vehicle 0, its position and speed
    # sensed (1 step back, g), its acceleration received (link 0): 1 + 2 steps back
    from sumo_platoon.core.laws import cs_coefficients, cs_command_mps2

    p = preset("cs-5.2", size=1)
    topo = build_topology([p])
    cs = topo.cs
    aged = simulate_comm(p, WAVE, 3.0, extra_age_s=0.2)
    assert np.max(np.abs(aged.position_m - simulate_comm(p, WAVE, 3.0).position_m)) > 1e-5
    x, v, a = aged.position_m, aged.speed_mps, aged.accel_mps2
    coef = cs_coefficients(cs.q1, cs.q3, cs.q4, cs.lam, cs.pred_accel_weight, cs.leader_accel_weight)
    for k in (10, 20, 29):
        u, _ = cs_command_mps2(x[k - 1, :1], v[k - 1, :1], a[k - 3, :1], x[k - 1, :1], v[k - 1, :1],
                               a[k - 3, :1], x[k, 1:], v[k, 1:], cs.pred_spacing_m, cs.leader_spacing_m,
                               coef)
        assert aged.command_mps2[k, 1] == pytest.approx(float(u[0]), rel=1e-9, abs=1e-12)


def test_a_standing_platoon_stays_standing():
    # behind a leader at 0 m/s, at the equilibrium of v = 0 (gaps s0, no v g): every law
    # asks 0 and no speed goes below 0: nothing moves, as the integrator says
    from sumo_platoon.core.profiles import ConstantSpeed

    p = preset("hybrid-5.2", size=3)
    run = simulate_comm(p, ConstantSpeed(speed=0.0), 1.0, comm=CommParams())
    ref = integrate(build_topology([p]), ConstantSpeed(speed=0.0), 1.0)
    np.testing.assert_array_equal(run.speed_mps, np.zeros_like(run.speed_mps))
    np.testing.assert_allclose(run.position_m, ref["position_m"], rtol=0, atol=1e-12)
    np.testing.assert_allclose(run.gap_m()[:, 1:], 5.0, rtol=0, atol=1e-12)
