"""comm/sim.py by hand, on short runs: the look-ups' delays in steps and the links they
read (which pairs, in which order), the refusals, the extra age of an outage step by step,
the gaps at the equilibrium start, and perfect links against the reference integrator.
Written to kill the mutants of comm/sim.py that the long runs of test_comm_sim let
through (docs/testing.md)."""

from __future__ import annotations

import numpy as np
import pytest

from sumo_platoon.comm.params import CommParams
from sumo_platoon.comm.sim import _extra, _Lookups, simulate_comm
from sumo_platoon.core.integrator import integrate
from sumo_platoon.core.profiles import Sinusoid
from sumo_platoon.core.topology import build_topology
from sumo_platoon.errors import ParameterError
from sumo_platoon.params import DelayParams
from sumo_platoon.presets import preset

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
