"""What the fleet hands the engine as values (core/fleet.py, core/fleet_comm.py): the CAVs
whose control changed, the controlled slots when they changed, the comm mode events and
the silent senders. Each is handed over once; nothing of the engine's writes the fleet's
bookkeeping."""

from __future__ import annotations

import numpy as np

from sumo_platoon.comm.params import CommParams
from sumo_platoon.core.fleet import Fleet, VehicleInfo
from sumo_platoon.core.formation import NO_VEHICLE
from sumo_platoon.presets import preset

INFO = VehicleInfo(length_m=5.0)


def _platoon(comm=None):
    """A human ahead of three hybrid CAVs 20 m apart (front to front)."""
    fleet = Fleet(0.1, max_delay_s=1.0, comm=comm)
    p = preset("hybrid-5.2", size=5)
    human = fleet.admit_other("h", VehicleInfo(length_m=4.0, communicates=True), 20.0, 60.0)
    cav = np.array([fleet.admit_cav(f"c{i}", p, INFO, 20.0, 40.0 - 20.0 * i) for i in range(3)])
    return fleet, human, cav


def test_control_taken_is_handed_over_once_and_given_back_when_the_head_runs_free():
    fleet, human, cav = _platoon()
    assert fleet.take_handovers() == ([], [])
    fleet.observe(cav, np.array([human, cav[0], cav[1]]), np.full(3, 20.0))
    taken, freed = fleet.take_handovers()
    assert sorted(taken) == sorted(cav.tolist()) and freed == []
    assert fleet.take_handovers() == ([], [])  # once
    # the human gone from range: the head has nothing ahead, SUMO drives it again
    fleet.observe(cav, np.array([NO_VEHICLE, cav[0], cav[1]]), np.array([0.0, 20.0, 20.0]))
    assert fleet.take_handovers() == ([], [int(cav[0])])
    assert fleet.take_handovers() == ([], [])


def test_the_controlled_slots_are_handed_over_only_when_they_changed():
    fleet, human, cav = _platoon()
    assert fleet.controlled_change() is None  # admitted, not yet placed: nothing controlled
    fleet.observe(cav, np.array([human, cav[0], cav[1]]), np.full(3, 20.0))
    slots = fleet.controlled_change()
    assert slots.tolist() == sorted(cav.tolist())
    assert fleet.controlled_change() is None
    slots[0] = -7  # a copy: the fleet's own list is untouched
    assert fleet.controlled_slots.tolist() == sorted(cav.tolist())
    fleet.release("c2")
    assert fleet.controlled_change().tolist() == sorted(cav[:2].tolist())
    assert fleet.controlled_change() is None


def test_a_silent_head_degrades_its_followers_and_the_events_are_handed_over_once():
    comm = CommParams(loss_model="none")
    fleet, human, cav = _platoon(comm)
    fleet.observe(cav, np.array([human, cav[0], cav[1]]), np.full(3, 20.0))
    assert fleet.take_comm_events() == []
    silent_steps = 0
    for _ in range(30):
        fleet.silence([int(cav[0])])
        assert fleet.comm.muted.tolist() == [s == cav[0] for s in range(fleet.capacity)]
        fleet.step()
        events = fleet.take_comm_events()
        if events:
            break
        silent_steps += 1
    assert sorted(fleet.ids[e.slot] for e in events) == ["c1", "c2"]
    assert {e.event for e in events} == {"degraded"}
    assert fleet.take_comm_events() == []  # once
    assert 0 < silent_steps < 30
    fleet.silence([])
    assert not fleet.comm.muted.any()


def test_sensed_state_is_written_in_place_or_by_slot():
    fleet, _, cav = _platoon()
    odometer, speed = fleet.sensed_views(4)
    odometer[:] = [1.0, 2.0, 3.0, 4.0]
    speed[:] = 7.0
    assert fleet.odometer_m[:4].tolist() == [1.0, 2.0, 3.0, 4.0]
    assert fleet.speed_mps[:4].tolist() == [7.0] * 4
    fleet.set_sensed(cav[[2, 0]], np.array([9.0, 8.0]), np.array([1.5, 2.5]))
    assert fleet.odometer_m[cav].tolist() == [8.0, 3.0, 9.0]
    assert fleet.speed_mps[cav].tolist() == [2.5, 7.0, 1.5]
