"""The reference integrator: the platoons behind a profile, in pure numpy, no SUMO.

It runs ``ControlLoop`` (core/loop.py: the static controller of a fixed topology) and moves
the vehicles with the position rule of SUMO's step method. The SUMO engine runs the fleet
instead (core/fleet.py, its compiled stages in core/step_kernels.py), which builds the same
laws from each member's role, an independent implementation: the engine's tests hold a
SUMO corridor run equal to this integration (1e-12 m). It is the oracle for the engine
and the fast path for sweeps, not a substitute for SUMO.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import pandas as pd

from sumo_platoon import limits
from sumo_platoon.core.loop import ControlLoop
from sumo_platoon.core.profiles import Profile
from sumo_platoon.core.topology import Topology, build_topology
from sumo_platoon.core.vehicle import LagMethod, StepMethod, next_position_m
from sumo_platoon.errors import ParameterError
from sumo_platoon.params import PlatoonParams


def _parameter_error(key: str | None, message: str) -> ParameterError:
    return ParameterError(f"{key}: {message}" if key else message)


LEADER_ACCELERATIONS = ("sensed", "profile")
COLUMNS = (
    "time_s", "vehicle", "platoon", "member", "position_m", "speed_mps", "accel_mps2",
    "command_mps2", "gap_m", "spacing_error_m",
)


def simulate(
    platoons: Sequence[PlatoonParams] | PlatoonParams,
    profile: Profile,
    duration_s: float,
    step_s: float = 0.1,
    lag_method: LagMethod = "zoh",
    step_method: StepMethod = "ballistic",
    chained: bool = True,
    start_position_m: float = 0.0,
    interpolate_delays: bool = False,
    leader_acceleration: str = "sensed",
    topology: Topology | None = None,
) -> pd.DataFrame:
    """Simulate and return one row per vehicle and step (columns ``COLUMNS``).

    ``leader_acceleration``: "sensed" (the backward difference of vehicle 0's speeds, what
    SUMO reports) or "profile" (the profile's own right-continuous acceleration, broadcast).
    ``topology``: the one already compiled for these platoons (``scenario.corridor``)."""
    if isinstance(platoons, PlatoonParams):
        platoons = [platoons]
    if topology is None:
        topology = build_topology(platoons, chained=chained)
    arrays = integrate(
        topology, profile, duration_s, step_s, lag_method, step_method,
        start_position_m, interpolate_delays, leader_acceleration,
    )
    return to_frame(topology, arrays)


def integrate(
    topology: Topology,
    profile: Profile,
    duration_s: float,
    step_s: float = 0.1,
    lag_method: LagMethod = "zoh",
    step_method: StepMethod = "ballistic",
    start_position_m: float = 0.0,
    interpolate_delays: bool = False,
    leader_acceleration: str = "sensed",
) -> dict[str, np.ndarray]:
    """The integration itself: arrays of shape (steps + 1, vehicles), plus ``time_s``."""
    n_steps = limits.check_steps(duration_s, step_s, fail=_parameter_error)
    limits.check_reference_size(topology.n_vehicles, n_steps, _parameter_error)
    if leader_acceleration not in LEADER_ACCELERATIONS:
        raise ParameterError(f"leader_acceleration {leader_acceleration!r}: must be one of "
                             f"{', '.join(LEADER_ACCELERATIONS)}")
    profile.check(duration_s, step_s)
    times = np.arange(n_steps + 1) * step_s
    leader_speeds = profile.speed_mps(times)
    exo = topology.exogenous
    leader_accels = profile.accel_mps2(times) if leader_acceleration == "profile" else None

    loop = ControlLoop(topology, step_s, lag_method, interpolate_delays)
    v0 = float(leader_speeds[0])
    pos = topology.equilibrium_positions_m(start_position_m, v0)
    speed = np.full(topology.n_vehicles, v0)
    loop.start(pos, speed)

    shape = (n_steps + 1, topology.n_vehicles)
    out = {key: np.empty(shape) for key in ("position_m", "speed_mps", "accel_mps2",
                                            "command_mps2", "spacing_error_m")}
    positions, speeds = out["position_m"], out["speed_mps"]
    positions[0], speeds[0] = pos, speed
    for k in range(n_steps + 1):
        # the state of step k is already in its row; the loop reads it there
        if leader_accels is None:
            result = loop.step(positions[k], speeds[k])
        else:
            result = loop.step(positions[k], speeds[k], leader_accels[k], exo)
        out["accel_mps2"][k] = result.accel_mps2
        out["command_mps2"][k] = result.command_mps2
        out["spacing_error_m"][k] = result.spacing_error_m
        if k == n_steps:
            break
        new_speed = speeds[k + 1]
        new_speed[:] = result.next_speed_mps
        new_speed[exo] = leader_speeds[k + 1]
        next_position_m(positions[k], speeds[k], new_speed, step_s, step_method,
                        out=positions[k + 1])
    out["time_s"] = times
    return out


def to_frame(topology: Topology, arrays: dict[str, np.ndarray]) -> pd.DataFrame:
    times = arrays["time_s"]
    n_steps, n = arrays["position_m"].shape
    pred = topology.predecessor
    has_pred = pred >= 0
    pos = arrays["position_m"]
    gap = np.full_like(pos, np.nan)
    gap[:, has_pred] = pos[:, pred[has_pred]] - pos[:, has_pred] - topology.length_m[pred[has_pred]]
    frame = pd.DataFrame({
        "time_s": np.repeat(times, n),
        "vehicle": np.tile(np.array(topology.vehicle_ids, dtype=object), n_steps),
        "platoon": np.tile(topology.platoon, n_steps),
        "member": np.tile(topology.member, n_steps),
        "position_m": pos.ravel(),
        "speed_mps": arrays["speed_mps"].ravel(),
        "accel_mps2": arrays["accel_mps2"].ravel(),
        "command_mps2": arrays["command_mps2"].ravel(),
        "gap_m": gap.ravel(),
        "spacing_error_m": arrays["spacing_error_m"].ravel(),
    })
    return frame[list(COLUMNS)]
