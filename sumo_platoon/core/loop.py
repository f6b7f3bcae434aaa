"""One step of the control pipeline, shared by the SUMO engine and the reference integrator.

    sense (the caller passes positions and speeds) -> remember (state history)
    -> decide (the laws) -> actuate (actuation lag, next speed)

The caller owns the world: SUMO, or the integrator's own position update. The loop keeps
no shadow state of positions; it only remembers the last speeds, to sense acceleration
exactly as SUMO reports it, (v[k] - v[k-1]) / dt.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from sumo_platoon.core.control import Controller
from sumo_platoon.core.history import StateHistory
from sumo_platoon.core.topology import Topology
from sumo_platoon.core.vehicle import LagMethod, lag_factor
from sumo_platoon.errors import NumericsError


@dataclass
class StepResult:
    """Arrays over all vehicles, reused by the next step (copy to keep)."""

    accel_mps2: np.ndarray  # sensed this step
    command_mps2: np.ndarray  # NaN for exogenous vehicles
    spacing_error_m: np.ndarray  # NaN for exogenous vehicles
    next_speed_mps: np.ndarray  # for controlled vehicles; NaN for exogenous ones


class ControlLoop:
    def __init__(
        self,
        topology: Topology,
        step_s: float,
        lag_method: LagMethod = "zoh",
        interpolate_delays: bool = False,
    ):
        self.topology = topology
        self.step_s = float(step_s)
        self.lag_method = lag_method
        self.history = StateHistory(
            topology.n_vehicles, topology.max_delay_s, step_s, interpolate_delays
        )
        self.controller = Controller(topology, self.history, step_s, interpolate_delays)
        self._controlled = topology.controlled
        # v[k+1] = v[k] + dt a[k+1] = v[k] + dt alpha a[k] + dt (1 - alpha) u[k], per vehicle
        alpha = lag_factor(topology.lag_s, step_s, lag_method)
        self._accel_to_speed = self.step_s * alpha
        self._command_to_speed = self.step_s * (1.0 - alpha)
        n = topology.n_vehicles
        self._prev_speed = np.zeros(n)
        self._accel = np.zeros(n)
        self._told = np.zeros(n)  # what the laws receive when some accelerations are known
        self._next_speed = np.full(n, np.nan)
        self._command_part = np.zeros(n)
        self.steps = 0

    def start(self, positions_m: np.ndarray, speeds_mps: np.ndarray) -> None:
        """Begin at a steady state: the history holds the past of constant speeds."""
        self.history.fill_steady(np.asarray(positions_m, float), np.asarray(speeds_mps, float))
        self._prev_speed[:] = speeds_mps
        self.steps = 0

    def step(self, positions_m: np.ndarray, speeds_mps: np.ndarray,
             known_accel_mps2: np.ndarray | None = None,
             known: np.ndarray | None = None) -> StepResult:
        """``known`` (indices) with ``known_accel_mps2``: vehicles whose acceleration the laws
        receive as communicated state (a profile leader's own) instead of the sensed one;
        the result keeps the sensed value, which is what SUMO reports."""
        np.subtract(speeds_mps, self._prev_speed, out=self._accel)
        self._accel /= self.step_s
        told = self._accel
        if known is not None:
            told = self._told
            told[:] = self._accel
            told[known] = known_accel_mps2
        self.history.push(positions_m, speeds_mps, told)
        command, spacing_error = self.controller()
        # actuate: the lag of Eq. 3 over one step, then the speed it leads to; the command
        # is NaN for exogenous vehicles, so is their next speed
        next_speed = self._next_speed
        np.multiply(self._accel_to_speed, self._accel, out=next_speed)
        np.multiply(self._command_to_speed, command, out=self._command_part)
        next_speed += self._command_part
        next_speed += speeds_mps
        # a speed cannot go below zero: SUMO reads a negative setSpeed as "give control back"
        np.maximum(next_speed, 0.0, out=next_speed)
        if np.count_nonzero(np.isfinite(next_speed)) != self._controlled.size:
            self._raise_non_finite(positions_m, speeds_mps, command)
        self._prev_speed[:] = speeds_mps
        self.steps += 1
        return StepResult(self._accel, command, spacing_error, next_speed)

    def _raise_non_finite(self, positions_m, speeds_mps, command) -> None:
        for name, values in (
            ("position_m", positions_m),
            ("speed_mps", speeds_mps),
            ("accel_mps2", self._accel),
            ("command_mps2", command),
            ("next_speed_mps", self._next_speed),
        ):
            bad = [k for k in self._controlled if not np.isfinite(values[k])]
            if bad:
                vid = self.topology.vehicle_ids[bad[0]]
                raise NumericsError(
                    f"non-finite {name} = {values[bad[0]]!r} for vehicle {vid} at step "
                    f"{self.steps} (t = {self.steps * self.step_s:g} s); nothing was sent to SUMO"
                )
        raise NumericsError(f"non-finite value in the control loop at step {self.steps}")
