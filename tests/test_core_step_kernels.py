"""The fleet's compiled stages (core/step_kernels.py), each alone on hand-made arrays.

Every stage is checked on numbers worked out by hand, on both sides of its condition, and
the arithmetic against numpy's own where the numpy step used it (NaN rules, sums in
index order). The whole pipeline is checked through the fleet against the reference
integrator in tests/test_core_fleet.py; here only the pieces.
"""

from __future__ import annotations

import math
import os
from types import SimpleNamespace as NS

import numpy as np
import pytest

from sumo_platoon.core import authority, fleet_safety
from sumo_platoon.core import step_kernels as k

NAN = np.nan


def test_the_kernels_constants_are_the_fleets():
    assert k.EMERGENCY_TTC_S == fleet_safety.EMERGENCY_TTC_S
    assert k.EMERGENCY_GAP_M == fleet_safety.EMERGENCY_GAP_M
    assert k.STOP_DECEL_MPS2 == fleet_safety.STOP_DECEL_MPS2
    assert k.STOP_SHORT_M == fleet_safety.STOP_SHORT_M
    assert k.CRUISE_ACCEL_MPS2 == fleet_safety.CRUISE_ACCEL_MPS2
    assert k.OVERSPEED_DECEL_MPS2 == fleet_safety.OVERSPEED_DECEL_MPS2
    assert k.OVERRULE_TOLERANCE_MPS == authority.OVERRULE_TOLERANCE_MPS


def test_every_named_limiter_is_a_stage_called_in_its_order():
    import inspect

    pipeline = getattr(k.shape_and_actuate, "py_func", k.shape_and_actuate)
    body = inspect.getsource(pipeline).split('"""')[2]  # after the docstring
    at = [body.find(f" {name}(") for name in k.LIMITERS]
    assert all(a >= 0 for a in at), dict(zip(k.LIMITERS, at, strict=True))
    assert at == sorted(at) and body.find("next_speed(") > at[-1]
    for name in k.LIMITERS:
        assert callable(getattr(k, name)), name


@pytest.mark.parametrize("a, b", [(1.0, 2.0), (2.0, 1.0), (NAN, 1.0), (1.0, NAN), (-np.inf, 3.0),
                                  (NAN, NAN)])
def test_min_and_max_follow_numpy_with_nan(a, b):
    assert np.array_equal(k._min(a, b), np.minimum(a, b), equal_nan=True)
    assert np.array_equal(k._max(a, b), np.maximum(a, b), equal_nan=True)


def test_the_overrule_check_counts_told_overruled_and_emergencies():
    speed = np.array([10.0, 20.0, 5.0, 7.0])
    previous = np.array([10.0, 21.0, 6.0, 7.0])
    told = np.array([10.0005, 20.5, 6.0, NAN])  # within tolerance, off, off, not told
    max_decel = np.array([4.5, 4.5, 4.5, 4.5])
    commanded, overruled, emergencies = (np.zeros(4, dtype=np.int64) for _ in range(3))
    off = np.ones(4, dtype=bool)
    assert k.overrule_check(speed, told, commanded, off) == (3, 2)
    assert off.tolist() == [False, True, True, False] and commanded.tolist() == [1, 1, 1, 0]
    slots, told_at, accel_at = np.empty(2, dtype=np.intp), np.empty(2), np.empty(2)
    emergency = np.zeros(2, dtype=bool)
    k.overruled_slots(off, speed, previous, 0.1, told, max_decel, overruled, emergencies, slots,
                      told_at, accel_at, emergency)
    assert slots.tolist() == [1, 2] and told_at.tolist() == [20.5, 6.0]
    assert accel_at == pytest.approx([-10.0, -10.0])  # (20 - 21) / 0.1, (5 - 6) / 0.1
    assert emergency.tolist() == [True, True]  # 10 m/s^2 > 4.5
    assert overruled.tolist() == [0, 1, 1, 0] and emergencies.tolist() == [0, 1, 1, 0]
    # a braking within the vehicle's own limit is no emergency
    max_decel[:] = 20.0
    k.overruled_slots(off, speed, previous, 0.1, told, max_decel, overruled, emergencies, slots,
                      told_at, accel_at, emergency)
    assert emergency.tolist() == [False, False] and emergencies.tolist() == [0, 1, 1, 0]
    # nothing told, nothing overruled
    told[:] = NAN
    assert k.overrule_check(speed, told, commanded, off) == (0, 0) and not off.any()


def test_the_history_row_is_written_twice_with_the_known_accelerations():
    rows = np.zeros((6, 3, 3))  # capacity 3
    k.history_row(rows, 1, 3, np.array([1.0, 2.0, 3.0]), np.array([4.0, 5.0, 6.0]),
                  np.array([7.0, 8.0, 9.0]), np.array([2]), np.array([-1.5]))
    assert rows[1].tolist() == [[1, 2, 3], [4, 5, 6], [7, 8, -1.5]]
    assert np.array_equal(rows[4], rows[1])
    assert not rows[[0, 2, 3, 5]].any()


def test_the_weighted_sum_reads_positions_relative_to_the_own_one():
    # two columns, two slots: slot 0 a position (vehicle 1's), slot 1 a speed (vehicle 0's)
    n = 2
    flat = np.zeros(2 * 3 * n)
    flat[0:2] = [100.0, 130.0]  # positions
    flat[2:4] = [20.0, 21.0]  # speeds
    offsets = np.array([[1, 0], [2, 3]])  # row 0: pos of 1, pos of 0; row 1: speed 0, speed 1
    weights = np.zeros((2, 2, n))
    weights[0, :, 0] = [0.5, 2.0]
    weights[1, :, 0] = [1.0, 0.0]
    weights[0, :, 1] = [1.0, -1.0]
    constant = np.array([[-1.0, 0.0], [-10.0, NAN]])
    out = np.empty((2, n))
    k.weighted_sum(flat, 0, offsets, weights, constant, 1, out)
    # column 0: 0.5 (130 - 100) + 2 x 20 - 1 = 54; error 30 - 10 = 20
    # column 1: 1 x (100 - 130) - 21 + 0 = -51; error NaN (no law)
    assert out[:, 0].tolist() == [54.0, 20.0]
    assert out[0, 1] == -51.0 and math.isnan(out[1, 1])
    # from another row's base, the same offsets read that row
    flat2 = np.concatenate([np.zeros(6), flat])
    out2 = np.empty((2, n))
    k.weighted_sum(flat2, 6, offsets, weights, constant, 1, out2)
    assert np.array_equal(out, out2, equal_nan=True)


def test_the_weighted_sum_adds_in_einsum_order():
    rng = np.random.default_rng(7)
    n, t = 40, 9
    flat = rng.normal(size=3 * n) * 1e3
    offsets = rng.integers(0, 3 * n, size=(t, n))
    weights = rng.normal(size=(2, t, n)) * rng.choice([1e-3, 1.0, 1e3], size=(2, t, n))
    constant = rng.normal(size=(2, n))
    out = np.empty((2, n))
    k.weighted_sum(flat, 0, offsets, weights, constant, 4, out)
    samples = flat[offsets]
    samples[:4] -= flat[:n]
    expected = np.einsum("qtn,tn->qn", weights, samples) + constant
    assert np.array_equal(out, expected)


def test_the_cruise_pace_bounds_only_the_cruising_slots_braking():
    command = np.array([-3.0, -3.0, -1.0, NAN])
    k.cruise_pace(command, np.array([0, 2, 3]))
    assert command[:3].tolist() == [-1.5, -3.0, -1.0] and math.isnan(command[3])


def _road():
    """Slot 0 ahead of slot 1 ahead of slot 2 (lengths 5 m, links 0); slot 3 alone."""
    position = np.array([100.0, 80.0, 40.0, 0.0])
    ahead = np.array([-1, 0, 1, -1])
    link = np.array([NAN, 0.0, 0.0, NAN])
    length = np.full(4, 5.0)
    return position, ahead, link, length


def test_closing_fast_within_the_time_to_collision_or_the_gap():
    position, ahead, link, length = _road()
    speed = np.array([10.0, 15.0, 20.0, 30.0])
    urgent = np.ones(4, dtype=bool)
    # slot 1: gap 15 m, closing 5 m/s -> 3 s: not within (<); slot 2: gap 35, closing 5: no
    k.closing_fast(np.array([1, 2, 3]), ahead, position, link, length, speed, urgent)
    assert urgent.tolist() == [True, False, False, False]  # slot 0 not asked, kept
    speed[1] = 15.1  # 15 m at 5.1 m/s: 2.94 s
    k.closing_fast(np.array([1]), ahead, position, link, length, speed, urgent)
    assert urgent[1]
    position[1] = 94.5  # 0.5 m behind at the same speed: within EMERGENCY_GAP_M
    speed[1] = 10.0
    k.closing_fast(np.array([1]), ahead, position, link, length, speed, urgent)
    assert urgent[1]


def test_collision_braking_brakes_the_urgent_to_the_needed_deceleration():
    position, ahead, link, length = _road()
    speed = np.array([10.0, 20.0, 20.0, 0.0])
    command = np.array([0.0, 1.0, 1.0, 0.0])
    urgent = np.array([False, True, False, False])
    n = k.collision_braking(command, np.array([1, 2]), urgent, ahead, position, link, length,
                            speed)
    # slot 1: gap 15, closing 10: 100 / (2 x 13) m/s^2
    assert n == 1 and command[1] == -100.0 / 26.0 and command[2] == 1.0
    command[1] = -9.0  # already braking harder: kept
    k.collision_braking(command, np.array([1]), urgent, ahead, position, link, length, speed)
    assert command[1] == -9.0


def test_stop_braking_engages_at_the_comfortable_deceleration_and_holds():
    speed = np.array([10.0, 10.0, 10.0])
    command = np.zeros(3)
    engaged = np.zeros(3, dtype=bool)
    controlled = np.array([True, True, False])
    # slot 0: 100 m ahead: 100 / (2 x 99.9) = 0.5 m/s^2 < 1.5: not yet; slot 1: 20 m: 2.5
    n = k.stop_braking(command, np.array([0, 1, 2]), np.array([100.0, 20.0, 20.0]), engaged,
                       controlled, speed)
    assert n == 1 and command.tolist() == [0.0, -100.0 / 39.8, 0.0]
    assert engaged.tolist() == [False, True, True]  # slot 2 engaged, not driven
    # engaged, it keeps braking below the threshold (0.5 m/s^2 at 100 m)
    command[:] = 0.0
    k.stop_braking(command, np.array([1]), np.array([100.0]), engaged, controlled, speed)
    assert command[1] == -100.0 / 199.8


def test_stop_braking_engages_at_exactly_the_comfortable_deceleration():
    # 3 m/s, 3.1 m to the stop: 9 / (2 x 3.0) = 1.5 m/s^2 exactly (and 1 cm farther: not)
    command, engaged = np.zeros(2), np.zeros(2, dtype=bool)
    n = k.stop_braking(command, np.array([0, 1]), np.array([3.1, 3.11]), engaged,
                       np.array([True, True]), np.array([3.0, 3.0]))
    assert n == 1 and command.tolist() == [-1.5, 0.0] and engaged.tolist() == [True, False]


def test_merge_cap_accel_bounds_and_top_speed():
    command = np.array([3.0, -9.0, 1.0, NAN])
    k.merge_cap(command, np.array([0]), np.array([0.5]))
    assert command[0] == 0.5
    k.accel_bounds(command, np.array([-4.5, -4.5, -4.5, -4.5]), np.array([2.6, 2.6, 0.8, 2.6]))
    assert command[:3].tolist() == [0.5, -4.5, 0.8] and math.isnan(command[3])
    # top 20 m/s, at 19.9 with a = 0: room 0.1 m/s in one step of dt (1 - alpha) = 0.05 s
    command = np.array([5.0, 5.0])
    speed = np.array([19.9, 25.0])
    k.top_speed(command, np.array([0, 1]), np.array([20.0, 20.0]), np.array([1.0, 1.0]), speed,
                np.array([0.05, 0.05]), np.zeros(2), np.array([0.05, 0.05]))
    assert command[0] == pytest.approx(2.0) and command[1] == -k.OVERSPEED_DECEL_MPS2


def test_next_speed_is_the_lag_relation_never_below_zero():
    out = np.empty(3)
    k.next_speed(np.array([0.05, 0.05, 0.05]), np.array([1.0, -2.0, NAN]), np.array([0.05] * 3),
                 np.array([1.0, -300.0, 0.0]), np.array([10.0, 10.0, 10.0]), out)
    assert out[0] == 0.05 * 1.0 + 0.05 * 1.0 + 10.0 and out[1] == 0.0 and math.isnan(out[2])


def test_told_speeds_keeps_what_was_told_and_flags_non_finite():
    told, out = np.array([1.0, 2.0, 3.0]), np.full(2, -1.0)
    assert k.told_speeds(np.array([2, 0]), np.array([7.0, NAN, 9.0]), told, out)
    assert out.tolist() == [9.0, 7.0]
    assert told[0] == 7.0 and math.isnan(told[1]) and told[2] == 9.0
    assert not k.told_speeds(np.array([1]), np.array([7.0, np.inf, 9.0]), told, out[:1])
    assert out.tolist() == [np.inf, 7.0]


def test_the_braking_ceiling_binds_outside_transitions_only():
    command = np.array([0.0, 0.0, NAN])
    k.braking_ceiling(command, np.array([-1.0, -1.0, -1.0]), np.array([False, True, False]))
    assert command[:2].tolist() == [-1.0, 0.0] and math.isnan(command[2])


def _drive_a_fleet(comm=None) -> None:
    from sumo_platoon.core.fleet import Fleet, VehicleInfo
    from sumo_platoon.presets import preset

    f = Fleet(0.1, collision_braking=True, free_road="cruise", comm=comm)
    lead = f.admit_other("l", VehicleInfo(5.0, communicates=True), 20.0, 100.0)
    cav = f.admit_cav("c", preset("hybrid-5.2", size=2), VehicleInfo(5.0, max_speed_mps=30.0),
                      20.0, 70.0)
    f.observe(np.array([cav]), np.array([lead]), np.array([30.0]))
    f.set_stop_distances(np.array([cav]), np.array([500.0]))
    f.set_merge_caps(np.array([cav]), np.array([1.0]))
    for _ in range(3):
        f.step(np.array([0.5]), np.array([lead]))
        f.step()
    assert f.controlled_slots.tolist() == [cav]


@pytest.mark.skipif(os.environ.get("NUMBA_DISABLE_JIT") == "1", reason="nothing compiled")
def test_warm_compiles_the_signatures_the_fleet_uses():
    k.warm()
    before = {f: len(getattr(k, f).signatures) for f in ("remember", "overruled_slots",
                                                         "shape_and_actuate")}
    _drive_a_fleet()
    after = {name: len(getattr(k, name).signatures) for name in before}
    assert after == before and all(n == 1 for n in after.values())


@pytest.mark.skipif(os.environ.get("NUMBA_DISABLE_JIT") == "1", reason="nothing compiled")
def test_warm_with_a_link_model_compiles_the_law_and_the_limiters_apart():
    from sumo_platoon.comm.params import CommParams

    k.warm(comm=True)
    names = ("remember", "weighted_sum", "cruise_pace", "shape_and_actuate")
    before = {f: len(getattr(k, f).signatures) for f in names}
    _drive_a_fleet(CommParams())
    after = {name: len(getattr(k, name).signatures) for name in before}
    assert after == before and all(n == 1 for n in after.values())


def test_only_what_builds_a_fleet_imports_the_compiler():
    """Every command's parser is built (the scenario loader and the fleet's module come
    with it) and the stability analysis runs: numba is not imported until a fleet is."""
    import subprocess
    import sys

    code = (
        "import sys\n"
        "from sumo_platoon.cli.main import main\n"
        "assert main(['stability', '--preset', 'hybrid-5.2', '--n', '4', '-q']) == 0\n"
        "assert 'numba' not in sys.modules, 'numba imported by stability'\n"
        "from sumo_platoon.core.fleet import Fleet\n"
        "Fleet(0.1)\n"
        "print('numba' in sys.modules)\n"
        # a fleet without a link model compiles the limiters with the law inside only
        "from sumo_platoon.comm.params import CommParams\n"
        "from sumo_platoon.core import step_kernels as k\n"
        "def count(): return [len(f.signatures) for f in (k.shape_and_actuate,\n"
        "                                                 k.weighted_sum, k.cruise_pace)]\n"
        "print(count())\n"
        "Fleet(0.1, comm=CommParams())\n"
        "print(count())\n"
    )
    env = {key: v for key, v in os.environ.items() if key != "NUMBA_DISABLE_JIT"}
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env,
                          timeout=300)
    assert proc.returncode == 0, proc.stderr
    imported, alone, with_links = proc.stdout.strip().splitlines()[-3:]
    assert imported == "True"
    assert alone == "[1, 0, 0]"
    assert with_links == "[1, 1, 1]"


DRIVE = """
import json, sys
import numpy as np
from sumo_platoon.core.fleet import Fleet, VehicleInfo
from sumo_platoon.core.profiles import LargeDecelAccel
from sumo_platoon.core.topology import build_topology
from sumo_platoon.core.vehicle import next_position_m
from sumo_platoon.presets import preset

platoons = [preset("hybrid-5.2", size=4)]
topo = build_topology(platoons, chained=True)
v_lead = LargeDecelAccel().speed_mps(np.arange(601) * 0.1)
pos = topo.equilibrium_positions_m(1000.0, float(v_lead[0]))
pos[2:] -= 6.0  # out of formation: transitions begin
speed = np.full(topo.n_vehicles, float(v_lead[0]))
fleet = Fleet(0.1, max_delay_s=topo.max_delay_s, collision_braking=True)
slots = []
for k, vid in enumerate(topo.vehicle_ids):
    info = VehicleInfo(length_m=float(topo.length_m[k]), communicates=True,
                       max_accel_mps2=2.6, max_decel_mps2=4.5, max_speed_mps=33.0)
    if topo.member[k] == 0:
        slots.append(fleet.admit_other(vid, info, speed[k], pos[k]))
    else:
        slots.append(fleet.admit_cav(vid, platoons[0], info, speed[k], pos[k]))
slots = np.array(slots)
cav = np.flatnonzero(topo.member > 0)
out = []
for k in range(600):
    fleet.odometer_m[slots] = pos
    fleet.speed_mps[slots] = speed
    fleet.observe(slots[cav], slots[topo.predecessor[cav]], pos[topo.predecessor[cav]] - pos[cav])
    result = fleet.step()
    new_speed = speed.copy()
    new_speed[cav] = result.next_speed_mps[slots[cav]]
    new_speed[topo.exogenous] = v_lead[k + 1]
    pos = next_position_m(pos, speed, new_speed, 0.1, "ballistic")
    speed = new_speed
    out.append([float(x) for x in result.command_mps2[slots[cav]]])
print(json.dumps({"commands": out, "transitions": int(fleet.transitions.any_active),
                  "collisions": fleet.collision_brakings}))
"""


def test_the_compiled_step_and_the_pure_python_one_agree_to_the_bit():
    """The same 60 s (Scenario 2's braking, a platoon started 6 m out of formation, so that
    its transitions run, with every limiter of a user scenario) compiled and under
    NUMBA_DISABLE_JIT=1: every command equal, bit for bit (no fused multiply-add, no
    reordered sum in the compiled code)."""
    import json
    import subprocess
    import sys

    runs = []
    for disable in ("0", "1"):
        env = dict(os.environ, NUMBA_DISABLE_JIT=disable)
        proc = subprocess.run([sys.executable, "-c", DRIVE], capture_output=True, text=True,
                              env=env, timeout=600)
        assert proc.returncode == 0, proc.stderr
        runs.append(json.loads(proc.stdout.strip().splitlines()[-1]))
    compiled, python = runs
    assert compiled == python
    commands = np.array(compiled["commands"])
    assert np.isfinite(commands).all() and np.ptp(commands) > 1.0  # it braked and recovered


# --- the tolerances of the overrule check, on both sides ------------------------------------

def test_a_speed_exactly_the_tolerance_off_what_was_told_is_not_overruled():
    speed = np.array([0.001, 0.00101, 0.00099])  # told 0: off by 1e-3 exactly, more, less
    told = np.zeros(3)
    commanded = np.zeros(3, dtype=np.int64)
    off = np.zeros(3, dtype=bool)
    assert k.overrule_check(speed, told, commanded, off) == (3, 1)
    assert off.tolist() == [False, True, False]


def test_an_emergency_is_a_braking_past_the_vehicles_deceleration_by_more_than_1e_9():
    # (10 - 12.25) / 0.5 = -4.5 m/s^2 realised by each slot
    speed, previous = np.full(4, 10.0), np.full(4, 12.25)
    told = np.full(4, 12.0)
    off = np.ones(4, dtype=bool)
    exactly = 4.5 - 1e-9
    assert exactly + 1e-9 == 4.5
    max_decel = np.array([4.5, exactly, 4.5 - 1.005e-9, 4.5 - 0.995e-9])
    overruled, emergencies = np.zeros(4, dtype=np.int64), np.zeros(4, dtype=np.int64)
    told[3] = 11.0
    slots, told_at = np.zeros(4, dtype=np.intp), np.zeros(4)
    accel_at, emergency = np.zeros(4), np.zeros(4, dtype=bool)
    k.overruled_slots(off, speed, previous, 0.5, told, max_decel, overruled, emergencies,
                      slots, told_at, accel_at, emergency)
    assert accel_at.tolist() == [-4.5] * 4
    assert slots.tolist() == [0, 1, 2, 3] and told_at.tolist() == [12.0, 12.0, 12.0, 11.0]
    # at its deceleration, at exactly 1e-9 past it and 0.995e-9 past: none; 1.005e-9: one
    assert emergency.tolist() == [False, False, True, False]
    assert emergencies.tolist() == [0, 0, 1, 0] and overruled.tolist() == [1, 1, 1, 1]


def _transition(offset, rate, sensitivity, command, previous, *, urgent=False, ceiling=None,
                max_decel=4.0, limits=(2.5, 2.0, 2.0, 0.5, 0.1)):
    """One limiter step on one slot in transition; returns its arrays after it."""
    offset = np.array(offset, dtype=float).reshape(-1, 1)
    rate = np.array(rate, dtype=float).reshape(-1, 1)
    sensitivity = np.array(sensitivity, dtype=float).reshape(-1, 1)
    command, error = np.array([command], dtype=float), np.array([0.0])
    previous = np.array([previous], dtype=float)
    done = np.zeros(1, dtype=bool)
    k.transition(command, error, np.array([0]), offset, rate, sensitivity, previous,
                 np.array([max_decel]), np.array([urgent]), ceiling is not None,
                 np.array([ceiling if ceiling is not None else 0.0]), *limits, done)
    return NS(offset=offset[:, 0], rate=rate[:, 0], command=command[0], error=error[0],
              previous=previous[0], done=bool(done[0]))


def test_a_nan_hidden_gap_is_dropped_after_one_step_as_numpys_sign_rule_did():
    # np.sign(NaN) is NaN, and NaN != NaN: the step the numpy limiter took counted a NaN gap
    # as crossed, so it was zero from the next step on
    after = _transition([NAN], [0.0], [0.5], 1.0, 0.0)
    assert after.offset.tolist() == [0.0] and after.rate.tolist() == [0.0]
    assert math.isnan(after.command) and math.isnan(after.error) and not after.done


def test_collision_braking_counts_the_link_in_the_gap():
    # 100 - 80 odometers, link 3 m, length 5 m ahead: a bumper gap of 18 m; closing 10 m/s:
    # 100 / (2 x (18 - 2)) = 3.125 m/s^2 (a link taken off instead: 12 m, 5 m/s^2)
    position, ahead = np.array([100.0, 80.0]), np.array([-1, 0])
    link, length = np.array([NAN, 3.0]), np.array([5.0, 5.0])
    command = np.array([0.0, 0.0])
    n = k.collision_braking(command, np.array([1]), np.array([False, True]), ahead, position,
                            link, length, np.array([10.0, 20.0]))
    assert n == 1 and command[1] == -3.125


def _slot_table(**rows) -> np.ndarray:
    """The fleet's per-slot rows (step_kernels.SLOT_ROWS), each given by name."""
    assert sorted(rows) == sorted(k.SLOT_ROWS)
    return np.array([rows[name] for name in k.SLOT_ROWS], dtype=float)


def test_the_slot_rows_are_the_fleets_arrays_views_of_one_table_after_a_resize():
    from sumo_platoon.core.fleet import Fleet, VehicleInfo

    f = Fleet(0.1, capacity=2)
    for j in range(3):  # the third outgrows the two slots: the arrays double
        f.admit_other(f"v{j}", VehicleInfo(4.0 + j, max_speed_mps=30.0 + j), 10.0 + j, 50.0 * j)
    assert f.capacity == 4 and f._slot_table.shape == (len(k.SLOT_ROWS), 4)
    for row, name in enumerate(k.SLOT_ROWS):
        a = getattr(f, name)
        assert a.base is f._slot_table and np.shares_memory(a, f._slot_table[row])
    # what each slot was given survived the doubling, in its row
    assert f._slot_table[k.LENGTH_ROW, :3].tolist() == [4.0, 5.0, 6.0]
    assert f._slot_table[k.SPEED_ROW, :3].tolist() == [10.0, 11.0, 12.0]
    assert f._slot_table[k.MAX_SPEED_ROW].tolist() == [30.0, 31.0, 32.0, np.inf]
    assert np.isnan(f._slot_table[k.LINK_ROW]).all()
    assert [k.SLOT_ROWS[r] for r in (k.POSITION_ROW, k.PREVIOUS_SPEED_ROW, k.NEXT_ROW)] == [
        "odometer_m", "_prev_speed", "_next"]


# the law's inputs of a call that does not run it (run_law False): never read
_NO_LAW = (np.zeros(0), 0, np.zeros((0, 2), dtype=np.intp), np.zeros((2, 0, 2)),
           np.zeros((2, 2)), 0)


def _pipeline(command, *, check_urgent=True, urgent=(False, False), is_controlled=(False, True),
              position=(100.0, 0.0), speed=(20.0, 20.0), previous=0.0, offset=0.0, rate=0.0,
              sensitivity=0.0):
    """shape_and_actuate on two slots: 0 a leader, 1 a CAV in transition behind it (one
    hidden gap ``offset`` at ``rate``, its limiter's last command ``previous``; jerk 2.5
    m/s^3, accel 2 m/s^2, gap rate 1.5 m/s and accel 0.5 m/s^2 at 0.1 s), no ceiling, stop,
    merge or top speed; returns (command, urgent, offset, rate) after it."""
    i = np.intp
    command = np.array(command, dtype=float)
    urgent = np.array(urgent, dtype=bool)
    tr_offset, tr_rate = np.array([[offset]]), np.array([[rate]])
    none_i, none_f = np.zeros(0, dtype=i), np.zeros(0)
    table = _slot_table(odometer_m=position, speed_mps=speed, link_m=(NAN, 0.0),
                        length_m=(5.0, 5.0), max_accel=(2.6, 2.6), _neg_max_decel=(-4.5, -4.5),
                        max_speed=(30.0, 30.0), _top_speed_factor=(1.0, 1.0),
                        _accel_to_speed=(0.05, 0.05), _accel=(0.0, 0.0),
                        _command_to_speed=(0.05, 0.05), _next=(0.0, 0.0), _prev_speed=speed)
    out = np.stack([command, np.zeros(2)])  # the law's command and error, shaped in place
    k.shape_and_actuate(
        False, *_NO_LAW, out, none_i, np.array([1], dtype=i), check_urgent, False, urgent,
        np.array([-1, 0], dtype=i), table,
        np.array([1], dtype=i), tr_offset, tr_rate, np.array([[sensitivity]]),
        np.array([previous]), np.full(2, 4.5), np.array([2.5, 2.0, 1.5, 0.5, 0.1]),
        np.zeros(1, dtype=bool), np.zeros(1, dtype=bool), False, none_f, np.zeros(2, dtype=bool),
        none_i, none_f, np.zeros(2, dtype=bool), np.array(is_controlled, dtype=bool),
        none_i, none_f, none_i, np.full(2, NAN), np.zeros(1))
    return out[0], urgent, tr_offset[0, 0], tr_rate[0, 0]


def test_a_transition_brakes_at_once_only_where_the_step_found_it_closing_fast():
    # 95 m behind at the same speed: not urgent, so the law's -3 comes at bounded jerk
    command, urgent, *_ = _pipeline([NAN, -3.0])
    assert command[1] == -0.25 and not urgent[1]
    # 5 m behind (a bumper gap of 0 m): urgent, the -3 at once
    command, urgent, *_ = _pipeline([NAN, -3.0], position=(100.0, 95.0))
    assert command[1] == -3.0 and urgent[1]
    # the step did not check (no collision watch, no transition urgency): a stale urgent flag
    # is not read
    command, *_ = _pipeline([NAN, -3.0], check_urgent=False, urgent=(False, True))
    assert command[1] == -0.25
    # nor is one of a slot SUMO drives (not controlled)
    command, *_ = _pipeline([NAN, -3.0], position=(100.0, 95.0), is_controlled=(False, False))
    assert command[1] == -0.25


def test_the_pipeline_hands_the_transition_its_limits_in_order():
    # jerk: 0.25 a step up from 1.0; accel: 2.0 m/s^2 caps 1.9 + 0.25 (before the vType's 2.6)
    assert _pipeline([NAN, 3.0], previous=1.0)[0][1] == 1.25
    assert _pipeline([NAN, 3.0], previous=1.9)[0][1] == 2.0
    # a 10 m hidden gap at -1.48 m/s: the curve's sqrt(2 x 0.5 x 10) = 3.16 is above the
    # 1.5 m/s gap rate, reached within the 0.05 m/s a step of 0.5 m/s^2: -1.5, 10 - 0.15 m
    *_, offset, rate = _pipeline([NAN, 0.0], offset=10.0, rate=-1.48)
    assert rate == pytest.approx(-1.5, abs=1e-15) and offset == pytest.approx(9.85, abs=1e-12)
    # from rest: 0.05 m/s a step, 0.005 m moved
    *_, offset, rate = _pipeline([NAN, 0.0], offset=10.0)
    assert rate == -0.05 and offset == pytest.approx(9.995, abs=1e-12)


def _limiter_inputs(urgent_close: bool) -> tuple:
    """shape_and_actuate's arguments after the law's inputs and ``out`` (see
    ``_pipeline``): slot 0 a leader, slot 1 a CAV in transition behind it (a hidden gap of
    -3 m; 5 m behind when ``urgent_close``)."""
    i = np.intp
    none_i, none_f = np.zeros(0, dtype=i), np.zeros(0)
    speed = (20.0, 19.0)
    table = _slot_table(odometer_m=(100.0, 95.0 if urgent_close else 60.0), speed_mps=speed,
                        link_m=(NAN, 0.0), length_m=(5.0, 5.0), max_accel=(2.6, 2.6),
                        _neg_max_decel=(-4.5, -4.5), max_speed=(30.0, 30.0),
                        _top_speed_factor=(1.0, 1.0), _accel_to_speed=(0.05, 0.05),
                        _accel=(0.1, -0.2), _command_to_speed=(0.05, 0.05), _next=(0.0, 0.0),
                        _prev_speed=speed)
    return (none_i, np.array([1], dtype=i), True, True, np.zeros(2, dtype=bool),
            np.array([-1, 0], dtype=i), table, np.array([1], dtype=i), np.array([[-3.0]]),
            np.array([[0.5]]), np.array([[0.25]]), np.array([0.3]), np.full(2, 4.5),
            np.array([2.5, 2.0, 1.5, 0.5, 0.1]), np.zeros(1, dtype=bool),
            np.zeros(1, dtype=bool), False, none_f, np.zeros(2, dtype=bool), none_i, none_f,
            np.zeros(2, dtype=bool), np.array([False, True]), none_i, none_f,
            np.array([1], dtype=i), np.full(2, NAN), np.full(1, -7.0))


@pytest.mark.parametrize("urgent_close", [False, True])
def test_the_law_run_by_the_limiters_call_is_the_law_called_alone_to_the_bit(urgent_close):
    import copy

    n = 2
    rng = np.random.default_rng(7)
    flat = np.concatenate([[100.0, 60.0], [20.0, 19.0], [0.1, -0.2]])
    offsets = np.array([[0, 1], [0, 2], [2, 3]])  # slot 1 reads slot 0's position and speed
    weights = rng.normal(size=(2, 3, n))
    constant = rng.normal(size=(2, n))
    apart = copy.deepcopy(_limiter_inputs(urgent_close))
    out_apart = np.empty((2, n))
    k.weighted_sum(flat, 0, offsets, weights, constant, 2, out_apart)
    # the link model's path: the law from Python, then the limiters (NaN law inputs: unread)
    unread = (np.full(6, NAN), 0, offsets, np.full((2, 3, n), NAN), np.full((2, n), NAN), 2)
    result_apart = k.shape_and_actuate(False, *unread, out_apart, *apart)
    together = copy.deepcopy(_limiter_inputs(urgent_close))
    out_together = np.empty((2, n))
    result_together = k.shape_and_actuate(True, flat, 0, offsets, weights, constant, 2,
                                          out_together, *together)
    assert result_together == result_apart
    assert np.array_equal(out_together, out_apart, equal_nan=True)
    # the spacing error the step reports: the law's, less the hidden gap of slot 1's
    # transition (-3 m); slot 0, in none, keeps the law's
    law_only = np.empty((2, n))
    k.weighted_sum(flat, 0, offsets, weights, constant, 2, law_only)
    assert out_together[1, 1] == law_only[1, 1] - (-3.0) != law_only[1, 1]
    assert out_together[1, 0] == law_only[1, 0]
    for a, b in zip(apart, together, strict=True):  # every array the limiters write
        assert np.array_equal(np.asarray(a), np.asarray(b), equal_nan=True)
    # what SUMO is told: the CAV's next speed, there and in the overrule check's record
    told_out, told, table = together[-1], together[-2], together[6]
    assert told_out[0] == table[k.NEXT_ROW, 1] == told[1] != -7.0
    assert math.isnan(told[0])
    assert together[4][1] == urgent_close  # the urgent flag the step found
