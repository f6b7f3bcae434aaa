"""The sensing patterns libsumo offers, side by side, for ``tools/bench.py``.

libsumo has no batch getter or setter, so each step costs one call per vehicle and value.
Each public libsumo function (``libsumo.vehicle.getSpeed``) is a Python wrapper around a
SWIG built-in (``libsumo._libsumo.vehicle_getSpeed``) that does the work; calling the
built-ins through ``map()`` runs the loop in C and skips the wrapper's frame. This module
first carried that path as a drop-in adapter; ``SumoAdapter`` now reads and writes that way
itself (``sense``, ``set_speeds``), so what is left here is the comparison the benchmark
runs: list comprehension over the wrappers, ``map`` over the wrappers, ``map`` over the
built-ins (the adapter's way), lane positions instead of odometers, per-vehicle
subscriptions and a lane context subscription (docs/performance.md has the numbers).

``SensingAdapter`` does not import libsumo itself: it uses the module the adapter opened,
so ``sumo/adapter.py`` stays the only door to SUMO.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np

from sumo_platoon.sumo.adapter import SumoAdapter

SenseFn = Callable[[np.ndarray, np.ndarray], None]


def _builtins(module) -> tuple[Callable, Callable]:
    """(getDistance, getSpeed) as SWIG built-ins when available, else the wrappers."""
    raw = getattr(module, "_libsumo", None)
    v = module.vehicle
    names = ("vehicle_getDistance", "vehicle_getSpeed")
    if raw is not None and all(callable(getattr(raw, n, None)) for n in names):
        return tuple(getattr(raw, n) for n in names)  # type: ignore[return-value]
    return v.getDistance, v.getSpeed


class SensingAdapter(SumoAdapter):
    """``SumoAdapter`` that can also sense by any of ``SENSE_PATTERNS``."""

    # -- the patterns tools/bench.py compares --------------------------------------------
    def sense_pattern(self, pattern: str, vehicle_ids: Sequence[str], lane_ids: Sequence[str] = ()) -> SenseFn:
        """A function filling (odometer_m, speed_mps) by ``pattern`` (see ``SENSE_PATTERNS``).

        Subscribing patterns subscribe here, once; their cost also shows in every later
        simulationStep, which is where SUMO fills the results.
        """
        t = self._t
        v = t.vehicle
        ids = list(vehicle_ids)
        dist, spd = t.constants.VAR_DISTANCE, t.constants.VAR_SPEED
        if pattern == "getters-listcomp":
            def sense(od, sp):
                od[:] = [v.getDistance(x) for x in ids]
                sp[:] = [v.getSpeed(x) for x in ids]
        elif pattern == "getters-map":  # map over the public wrappers
            def sense(od, sp):
                od[:] = list(map(v.getDistance, ids))
                sp[:] = list(map(v.getSpeed, ids))
        elif pattern == "builtins-map":  # map over the SWIG built-ins (SumoAdapter.sense)
            get_distance, get_speed = _builtins(t)

            def sense(od, sp):
                od[:] = list(map(get_distance, ids))
                sp[:] = list(map(get_speed, ids))
        elif pattern == "builtins-fromiter":  # the same calls, no list: numpy reads the map
            get_distance, get_speed = _builtins(t)
            n = len(ids)

            def sense(od, sp):
                od[:] = np.fromiter(map(get_distance, ids), float, count=n)
                sp[:] = np.fromiter(map(get_speed, ids), float, count=n)
        elif pattern == "lanepos-map":  # lane position instead of odometer: no cheaper
            def sense(od, sp):
                od[:] = list(map(v.getLanePosition, ids))
                sp[:] = list(map(v.getSpeed, ids))
        elif pattern == "subscriptions":
            for x in ids:
                v.subscribe(x, (dist, spd))

            def sense(od, sp):
                res = v.getAllSubscriptionResults()
                od[:] = [res[x][dist] for x in ids]
                sp[:] = [res[x][spd] for x in ids]
        elif pattern == "lane-context":
            # one context subscription per lane: SUMO gathers the vehicles around it (range
            # 0 m missed vehicles on a 100 km lane; 1 m includes them)
            for lane in lane_ids:
                t.lane.subscribeContext(lane, t.constants.CMD_GET_VEHICLE_VARIABLE, 1.0, [dist, spd])

            def sense(od, sp):
                res: dict = {}
                for lane in lane_ids:
                    res.update(t.lane.getContextSubscriptionResults(lane))
                od[:] = [res[x][dist] for x in ids]
                sp[:] = [res[x][spd] for x in ids]
        else:
            raise ValueError(f"unknown sensing pattern {pattern!r}; known: {', '.join(SENSE_PATTERNS)}")
        return sense


SENSE_PATTERNS = ("getters-listcomp", "getters-map", "builtins-map", "builtins-fromiter",
                  "lanepos-map", "subscriptions", "lane-context")
