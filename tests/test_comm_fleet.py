"""The link model inside the dynamic fleet, without SUMO.

Oracle: ``comm.sim.simulate_comm``, the reference loop that reads every communicated
look-up at its planned delay plus its link's extra age by direct indexing. With an outage
shorter than the timeout nobody degrades, so the fleet (links opened from its roles, aged
offsets in the slot controller's gather) must drive the platoon exactly as that loop does.
"""

from __future__ import annotations

import numpy as np
import pytest

from sumo_platoon.comm.params import CommParams
from sumo_platoon.comm.sim import simulate_comm
from sumo_platoon.core.fleet import Fleet, VehicleInfo
from sumo_platoon.core.profiles import LargeDecelAccel
from sumo_platoon.core.topology import build_topology
from sumo_platoon.core.vehicle import next_position_m
from sumo_platoon.presets import preset
from sumo_platoon.stability.comm import sensor_only_gap_closed_form_s

STEP_S = 0.1


def _drive(params, duration_s, comm=None, outage=None, odometer_offsets_m=None):
    """One platoon behind the Scenario 2 profile; ``outage`` (vehicle id, start_s, end_s);
    odometers as SUMO reports them: true position + an arbitrary offset per vehicle."""
    topo = build_topology([params], chained=True)
    profile = LargeDecelAccel()
    n_steps = int(round(duration_s / STEP_S))
    v_lead = profile.speed_mps(np.arange(n_steps + 1) * STEP_S)
    pos = topo.equilibrium_positions_m(1000.0, float(v_lead[0]))
    speed = np.full(topo.n_vehicles, float(v_lead[0]))
    offsets = np.zeros(topo.n_vehicles) if odometer_offsets_m is None else odometer_offsets_m
    fleet = Fleet(STEP_S, max_delay_s=topo.max_delay_s, comm=comm)
    slots = []
    for k, vid in enumerate(topo.vehicle_ids):
        info = VehicleInfo(length_m=float(topo.length_m[k]), communicates=True)
        if topo.member[k] == 0:
            slots.append(fleet.admit_other(vid, info, speed[k], pos[k] + offsets[k]))
        else:
            slots.append(fleet.admit_cav(vid, params, info, speed[k], pos[k] + offsets[k]))
    slots = np.array(slots)
    cav = np.flatnonzero(topo.member > 0)
    positions = np.empty((n_steps + 1, topo.n_vehicles))
    events, transitions = [], []
    for k in range(n_steps + 1):
        positions[k] = pos
        fleet.odometer_m[slots] = pos + offsets
        fleet.speed_mps[slots] = speed
        fleet.observe(slots[cav], slots[topo.predecessor[cav]],
                      pos[topo.predecessor[cav]] - pos[cav])
        if outage is not None:
            vid, t0, t1 = outage
            fleet.comm.muted[fleet.slot_of[vid]] = t0 <= k * STEP_S < t1
        result = fleet.step()
        events += [(k * STEP_S, fleet.ids[e.slot], e.event, e.detail) for e in fleet.comm_events]
        fleet.comm_events.clear()
        transitions.append(set(fleet.transitions.active_slots.tolist()))
        if k == n_steps:
            break
        new_speed = speed.copy()
        new_speed[cav] = result.next_speed_mps[slots[cav]]
        new_speed[topo.exogenous] = v_lead[k + 1]
        pos = next_position_m(pos, speed, new_speed, STEP_S, "ballistic")
        speed = new_speed
    return topo, positions, fleet, events, transitions


@pytest.mark.parametrize("name", ["hybrid-5.2", "ctg-r2-5.2"])
def test_aged_look_ups_in_the_fleet_equal_the_reference_loop(name):
    # vehicle 1 silent for 2 s inside the braking (26-28 s): its followers read its state
    # up to 20 steps older than planned; the timeout (5 s) keeps everyone nominal
    params = preset(name, size=5)
    comm = CommParams(timeout_s=5.0)
    outage = ("p0.v1", 26.0, 28.0)
    _, positions, fleet, events, _ = _drive(params, 40.0, comm, outage)
    reference = simulate_comm(params, LargeDecelAccel(), 40.0, comm=comm, outages=[outage])
    assert not reference.degraded.any() and events == []
    assert np.max(np.abs(positions - 1000.0 - reference.position_m)) < 1e-9
    # and the outage did change the run: the ages were used
    _, lossless, _, _, _ = _drive(params, 40.0)
    assert np.max(np.abs(positions - lossless)) > 1e-3
    assert fleet.degraded_steps == 0


def test_a_perfect_link_changes_nothing():
    params = preset("hybrid-5.2", size=5)
    _, with_links, fleet, _, _ = _drive(params, 30.0, CommParams(seed=4))
    _, without, _, _, _ = _drive(params, 30.0)
    assert np.array_equal(with_links, without)
    # the links the roles need: every follower hears vehicle 1 (its CS leader) and its
    # predecessor's acceleration (hybrid members 3..5), vehicle 2 hears vehicle 1 once,
    # vehicle 1 hears vehicle 0's acceleration
    assert int(fleet.comm.links.active.sum()) == 1 + 1 + 2 * 3


def test_silent_leader_degrades_followers_through_transitions_and_they_recover():
    params = preset("hybrid-5.2", size=5)
    comm = CommParams()  # timeout 0.5 s, recovery 3 s
    _, positions, fleet, events, transitions = _drive(params, 45.0, comm, ("p0.v1", 20.0, 30.0))
    degraded = [(t, v) for t, v, e, _ in events if e == "degraded"]
    recovered = [(t, v) for t, v, e, _ in events if e == "recovered"]
    # the last message left at 19.9 s; at 20.5 s it is 6 steps old, above the 5-step timeout
    assert degraded == [(pytest.approx(20.5), f"p0.v{i}") for i in (2, 3, 4, 5)]
    # messages again from 30.0 s; 30 fresh steps in a row at 32.9 s
    assert recovered == [(pytest.approx(32.9), f"p0.v{i}") for i in (2, 3, 4, 5)]
    assert all("from p0.v1 extra age 0.6 s" in d for _, _, e, d in events if e == "degraded")
    # the sensor-only law's gap: the closed form's smallest string-stable gap + 0.1 s
    h = sensor_only_gap_closed_form_s(params.ctg, params.vehicle.actuation_lag_s) + 0.1
    assert all(f"time gap {h:.4g} s" in d for _, _, e, d in events if e == "degraded")
    # the switch hid the new gap behind a transition on every follower, at both switches
    followers = {fleet.slot_of[f"p0.v{i}"] for i in (2, 3, 4, 5)}
    assert followers <= transitions[205] and followers <= transitions[329]
    assert fleet.degraded_steps == 4 * (329 - 205)
    # the gaps opened while degraded: vehicle 5's bumper gap at 30 s beyond the nominal run's
    _, nominal, _, _, _ = _drive(params, 30.0)
    assert positions[300, 4] - positions[300, 5] > nominal[300, 4] - nominal[300, 5] + 3.0


def test_range_loss_reads_the_distance_along_the_platoon():
    # front-to-front at 30 m/s (hybrid-5.2): vehicle 0 is 55 m ahead of vehicle 1 (CTG
    # gap), vehicle 1 is 13, 26, 39, 52 m ahead of vehicles 2..5 (CS gaps); every message
    # over 35 m is lost, none under 30 m. Odometers carry offsets of hundreds of metres,
    # so only the links' anchors give the distances
    params = preset("hybrid-5.2", size=5)
    comm = CommParams(loss_model="bernoulli", loss_probability=0.0, range_loss_start_m=30.0,
                      range_loss_end_m=35.0)
    offsets = np.random.default_rng(5).uniform(-800.0, 800.0, 6)
    _, _, fleet, events, _ = _drive(params, 5.0, comm, odometer_offsets_m=offsets)
    own = {fleet.ids[s] for s in np.flatnonzero(fleet.comm.own)}
    assert own == {"p0.v1", "p0.v4", "p0.v5"}
    # links open fresh at t = 0; 6 steps without a message exceed the 5-step timeout; 2
    # and 3 hear everyone but are behind vehicle 1: sensor-only too
    assert [(t, v) for t, v, e, _ in events] == [(pytest.approx(0.6), f"p0.v{i}")
                                                 for i in range(1, 6)]
    causes = {v: d.split(":")[0] for _, v, _, d in events}
    assert causes == {"p0.v1": "own links", "p0.v2": "behind a degraded vehicle",
                      "p0.v3": "behind a degraded vehicle", "p0.v4": "own links",
                      "p0.v5": "own links"}
