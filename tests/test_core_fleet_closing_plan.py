"""The collision check's plan (who is ahead, link minus length) is kept between formations
(``Fleet._closing_fast``): every change of who is ahead, of a link or of the controlled set
must be seen at the next step, never the plan of an earlier one.

Hand cases on hybrid-5.2 without delays: a CAV at 20 m/s behind a human at 10 m/s closes at
10 m/s, so a bumper gap below 30 m is within the 3 s of ``EMERGENCY_TTC_S``.
"""

from __future__ import annotations

import numpy as np

from sumo_platoon.core.fleet import Fleet, VehicleInfo
from sumo_platoon.core.fleet_safety import EMERGENCY_TTC_S
from sumo_platoon.core.formation import NO_VEHICLE
from sumo_platoon.core.transition import TransitionParams
from sumo_platoon.params import DelayParams
from sumo_platoon.presets import preset

STEP_S = 0.1
HYBRID = preset("hybrid-5.2", size=5).with_(delays=DelayParams(0.0, 0.0, 0.0))
NO_TRANSITION = TransitionParams(start_tolerance_m=1e9)
CAR = VehicleInfo(length_m=5.0)


def _fleet_with_a_far_human():
    """A human 100 m ahead (bumper gap 95 m: 9.5 s away) of one CAV; one step done."""
    fleet = Fleet(STEP_S, transition=NO_TRANSITION, collision_braking=True)
    far = fleet.admit_other("far", CAR, 10.0, 600.0)
    cav = np.array([fleet.admit_cav("c", HYBRID, CAR, 20.0, 500.0)])
    fleet.observe(cav, np.array([far]), np.array([100.0]))
    fleet.step()
    assert EMERGENCY_TTC_S == 3.0 and fleet.collision_brakings == 0
    return fleet, cav


def test_a_cut_in_is_seen_at_the_next_step():
    fleet, cav = _fleet_with_a_far_human()
    # a human cuts in 25 m ahead (bumper gap 20 m: 2 s away at 10 m/s closing)
    near = fleet.admit_other("near", CAR, 10.0, 525.0)
    fleet.observe(cav, np.array([near]), np.array([25.0]))
    assert fleet._closing_fast(fleet.controlled_slots).tolist() == [True]
    fleet.step()
    assert fleet.collision_brakings == 1
    # it leaves again: the far human, 95 m, is what counts
    fleet.observe(cav, np.array([fleet.slot_of["far"]]), np.array([100.0]))
    assert fleet._closing_fast(fleet.controlled_slots).tolist() == [False]


def test_a_link_measured_again_is_seen_at_the_next_step():
    fleet, cav = _fleet_with_a_far_human()
    # the same vehicle ahead, its link re-measured 75 m shorter (a merge of two routes)
    fleet.observe(cav, np.array([fleet.slot_of["far"]]), np.array([25.0]))
    assert fleet._bumper_gap_m(cav, fleet.ahead[cav])[0] == 20.0
    assert fleet._closing_fast(fleet.controlled_slots).tolist() == [True]


def test_a_released_vehicle_ahead_and_a_grown_fleet_are_seen():
    fleet, cav = _fleet_with_a_far_human()
    near = fleet.admit_other("near", CAR, 10.0, 525.0)
    fleet.observe(cav, np.array([near]), np.array([25.0]))
    fleet.step()
    fleet.release("near")  # nothing known ahead: nothing to close on
    assert fleet.ahead[cav[0]] == NO_VEHICLE
    assert fleet._closing_fast(fleet.controlled_slots).tolist() == [False]
    # the slots grow past the first capacity; the plan follows the new arrays
    others = [fleet.admit_other(f"h{i}", CAR, 10.0, 1000.0 + 10 * i) for i in range(40)]
    assert fleet.capacity > 40
    fleet.observe(cav, np.array([others[0]]), np.array([500.0]))
    assert fleet._closing_fast(fleet.controlled_slots).tolist() == [False]
    fleet.observe(cav, np.array([others[0]]), np.array([28.0]))  # bumper gap 23 m
    assert fleet._closing_fast(fleet.controlled_slots).tolist() == [True]
