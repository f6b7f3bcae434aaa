"""The cost of one ``Fleet.step`` on its own, no SUMO: a profile leader and hybrid CAVs.

Two set-ups: the paper's (laws only) and a user scenario's (collision braking on, a top
speed per CAV, so the limiter stages run too). The state is held at the platoon's
equilibrium, so every step does the same work; process CPU per step, median of rounds.

    python tools/bench_fleet_step.py [--cavs 10] [--steps 20000] [--rounds 5]
"""

from __future__ import annotations

import argparse
import statistics
import time

import numpy as np

from sumo_platoon.core.fleet import Fleet, VehicleInfo
from sumo_platoon.core.topology import build_topology
from sumo_platoon.presets import preset


def build(n_cavs: int, user: bool) -> Fleet:
    platoons = [preset("hybrid-5.2", size=n_cavs)]
    topo = build_topology(platoons, chained=True)
    speed = 20.0
    pos = topo.equilibrium_positions_m(1000.0, speed)
    fleet = Fleet(0.1, max_delay_s=topo.max_delay_s, collision_braking=user,
                  free_road="cruise" if user else "sumo")
    slots = []
    for k, vid in enumerate(topo.vehicle_ids):
        info = VehicleInfo(length_m=float(topo.length_m[k]), communicates=True,
                           max_accel_mps2=2.6 if user else np.inf,
                           max_decel_mps2=4.5 if user else np.inf,
                           max_speed_mps=33.0 if user else np.inf)
        if topo.member[k] == 0:
            slots.append(fleet.admit_other(vid, info, speed, pos[k]))
        else:
            slots.append(fleet.admit_cav(vid, platoons[0], info, speed, pos[k]))
    slots = np.array(slots)
    cav = np.flatnonzero(topo.member > 0)
    fleet.odometer_m[slots] = pos
    fleet.speed_mps[slots] = speed
    fleet.observe(slots[cav], slots[topo.predecessor[cav]],
                  pos[topo.predecessor[cav]] - pos[cav])
    for vehicle in slots[cav]:
        fleet.is_controlled[vehicle] = True
    fleet._derive_controlled()
    return fleet


def time_steps(fleet: Fleet, steps: int) -> float:
    fleet.step()  # compiles (numba) or warms the caches
    t0 = time.process_time()
    for _ in range(steps):
        fleet.step()
    return (time.process_time() - t0) / steps * 1e6


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cavs", type=int, default=10)
    ap.add_argument("--steps", type=int, default=20000)
    ap.add_argument("--rounds", type=int, default=5)
    a = ap.parse_args(argv)
    for user in (False, True):
        fleet = build(a.cavs, user)
        costs = [time_steps(fleet, a.steps) for _ in range(a.rounds)]
        label = "user scenario (collision braking, top speed)" if user else "paper (laws only)"
        print(f"{a.cavs} CAVs, {label}: {statistics.median(costs):.1f} us per Fleet.step "
              f"(min {min(costs):.1f}, max {max(costs):.1f}, {a.rounds} rounds of {a.steps})")


if __name__ == "__main__":
    main()
