"""Cost of the link model per step, against the control loop it would sit beside.

    python tools/bench_comm.py

Corridor: 100 chained hybrid platoons of 10 (1,001 vehicles, 1,800 communicated links: a CS
follower hears its predecessor's acceleration and its leader, vehicle 1 hears vehicle 0).
Per step of the link model: ``LinkTable.advance`` + ``stale_and_fresh`` + ``AgedLookups``
(the three calls the engine would add); the control loop is ``core.loop.ControlLoop.step``
on the same corridor. Best of 5 repeats of 500 calls each of the process's CPU time, back to back in one
process, so the figures and their ratio hold even on a loaded machine.
"""

from __future__ import annotations

import time
import timeit

import numpy as np

from sumo_platoon.comm import degrade
from sumo_platoon.comm.links import LinkTable
from sumo_platoon.comm.params import CommParams
from sumo_platoon.comm.sim import _Lookups
from sumo_platoon.comm.surface import AgedLookups
from sumo_platoon.core.loop import ControlLoop
from sumo_platoon.core.topology import build_topology
from sumo_platoon.presets import preset

MODELS = {
    "perfect": CommParams(),
    "bernoulli 10 %": CommParams(loss_model="bernoulli", loss_probability=0.1),
    "gilbert 10 %, bursts 5": CommParams(loss_model="gilbert_elliott", loss_probability=0.1, mean_burst_length=5),
    "gilbert + latency 0-0.2 s": CommParams(loss_model="gilbert_elliott", loss_probability=0.1,
                                            mean_burst_length=5, latency_max_s=0.2, timeout_s=0.6),
}


def best_us(fn, number: int = 500) -> float:
    # CPU time of this process: on a shared machine wall time mostly measures the others
    return min(timeit.repeat(fn, number=number, repeat=5, timer=time.process_time)) / number * 1e6


def main() -> None:
    topo = build_topology([preset("hybrid-5.2").with_(size=10)] * 100)
    n = topo.n_vehicles
    loop = ControlLoop(topo, 0.1)
    pos, speed = topo.equilibrium_positions_m(0.0, 20.0), np.full(n, 20.0)
    loop.start(pos, speed)
    look = _Lookups(topo, 0.1)
    loop_us = best_us(lambda: loop.step(pos, speed))
    # 12 slots per vehicle as the slot controller has, 2 of them communicated
    link_of_term = np.full((12, n), -1)
    link_of_term[8:10] = np.arange(2 * n).reshape(2, n) % look.senders.size
    ages = AgedLookups(np.zeros((12, n), np.intp), np.ones((12, n), np.intp), link_of_term, 3 * n, 40)
    print(f"{n} vehicles, {look.senders.size} links; control loop step {loop_us:.1f} us")
    for name, params in MODELS.items():
        links = LinkTable(params, 0.1, capacity=look.senders.size)
        links.add(look.senders, look.receivers)

        def step(links=links):
            x = links.advance()
            degrade.stale_and_fresh(x, links.active, links.receiver, n, 5, 0)
            ages(x)

        us = best_us(step)
        print(f"  {name:28s} {us:7.1f} us per step  ({us / loop_us:.2f} x the control loop)")


if __name__ == "__main__":
    main()
