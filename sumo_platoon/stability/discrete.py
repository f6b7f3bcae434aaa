"""Stability of the loop as it runs: the exact z-domain transfer of the discretised platoon.

Section 4 analyses the continuous model. The simulation runs a sampled loop: the command
u[k] of every vehicle is the weighted sum of history samples that ``core.control`` lays
out (whole-step delays, or two neighbouring steps for an interpolated delay), the lag is
a[k+1] = alpha a[k] + (1 - alpha) u[k] (ZOH: alpha = exp(-dt/phi); Euler: 1 - dt/phi), the
speed v[k+1] = v[k] + dt a[k+1] and the position follows SUMO's step method. Taking the
z-transform of exactly that, with V_i the transform of vehicle i's speed samples:

    A_i = (z - 1) / (dt z) V_i              (the sensed acceleration, = the lag state)
    P_i = dt (z + 1) / (2 (z - 1)) V_i      (ballistic; Euler: dt z / (z - 1) V_i)
    V_i = dt z (1 - alpha) / ((z - 1)(z - alpha)) U_i
    U_i = sum over the layout's terms  w z^-d X_src   (X = P, V or A of the source)

At z = exp(j w dt) the ratios V_i / V_0 are a_i / a_0 of the sampled loop in a sinusoidal
steady state (the sensed accelerations share the factor (z - 1)/(dt z)); a profile leader
whose acceleration is broadcast contributes its own A_0 = j w V_0 instead. The layout is
read off ``ControlLoop``, the reference integrator's loop, which the engine's tests hold
equal to the fleet SUMO runs, so the analysis cannot drift from what runs.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from sumo_platoon.core.history import ACCEL, POSITION, SPEED
from sumo_platoon.core.loop import ControlLoop
from sumo_platoon.core.topology import Topology, build_topology
from sumo_platoon.core.vehicle import lag_factor
from sumo_platoon.errors import ParameterError
from sumo_platoon.params import PlatoonParams


@dataclass(frozen=True)
class LoopSetting:
    """How the loop is discretised: the scenario's step_s, lag_method, step_method,
    interpolate_delays and leader acceleration ("sensed" or "profile")."""

    step_s: float = 0.1
    lag_method: str = "zoh"
    step_method: str = "ballistic"
    interpolate_delays: bool = False
    leader_acceleration: str = "sensed"

    def __post_init__(self) -> None:
        if not (np.isfinite(self.step_s) and self.step_s > 0):
            raise ParameterError(f"step_s = {self.step_s!r}: must be finite and > 0")
        if self.step_method not in ("ballistic", "euler"):
            raise ParameterError(f"step_method {self.step_method!r}: must be ballistic or euler")
        if self.leader_acceleration not in ("sensed", "profile"):
            raise ParameterError(f"leader_acceleration {self.leader_acceleration!r}: must be "
                                 "sensed or profile")

    @property
    def nyquist_rad_s(self) -> float:
        return float(np.pi / self.step_s)


def _quantity_factors(z: np.ndarray, w: np.ndarray, s: LoopSetting) -> dict[int, np.ndarray]:
    dt = s.step_s
    pos = dt * (z + 1) / (2 * (z - 1)) if s.step_method == "ballistic" else dt * z / (z - 1)
    return {POSITION: pos, SPEED: np.ones_like(z), ACCEL: (z - 1) / (dt * z)}


def _terms(topology: Topology, s: LoopSetting):
    loop = ControlLoop(topology, s.step_s, s.lag_method, s.interpolate_delays)  # type: ignore[arg-type]
    return loop.controller.terms


def speed_ratios(topology: Topology, w_rad_s: np.ndarray, setting: LoopSetting) -> np.ndarray:
    """V_i / V_0 = a_i / a_0 of the sampled loop at z = exp(j w dt), shape (vehicles, len(w)),
    V_0 the first exogenous vehicle's speed (the other exogenous ones held still)."""
    w = np.atleast_1d(np.asarray(w_rad_s, dtype=float))
    if np.any(w <= 0) or np.any(w >= setting.nyquist_rad_s):
        raise ParameterError(f"frequencies must lie in (0, pi/dt) = (0, {setting.nyquist_rad_s:.4g}) rad/s")
    z = np.exp(1j * w * setting.step_s)
    q = _quantity_factors(z, w, setting)
    n = topology.n_vehicles
    exo = topology.exogenous
    known = setting.leader_acceleration == "profile"
    alpha = lag_factor(topology.lag_s, setting.step_s, setting.lag_method)  # type: ignore[arg-type]
    m = np.zeros((w.size, n, n), dtype=complex)
    b = np.zeros((w.size, n), dtype=complex)
    m[:, np.arange(n), np.arange(n)] = 1.0
    b[:, exo[0]] = 1.0
    t = _terms(topology, setting)
    if t is not None:
        for row, src, quantity, delay, weight in zip(t.row, t.vehicle, t.quantity, t.delay_steps,
                                                     t.command_weight, strict=True):
            factor = q[int(quantity)]
            if int(quantity) == ACCEL and known and src in exo:
                factor = 1j * w  # the profile's own acceleration, broadcast
            h = setting.step_s * z * (1 - alpha[row]) / ((z - 1) * (z - alpha[row]))
            m[:, row, src] -= h * weight * factor * z ** (-float(delay))
    v = np.linalg.solve(m, b[..., None])[..., 0]
    return v.T / v[:, exo[0]][None, :]


def own_loop_radius(topology: Topology, setting: LoopSetting) -> np.ndarray:
    """Per vehicle, the largest |pole| of its own discretised loop (NaN for exogenous
    vehicles): < 1 is local stability of the sampled loop. Poles are the roots of
    (z - 1)^2 (z - alpha) z^(D+1) - dt (1 - alpha) z N(z), N collecting the own terms."""
    t = _terms(topology, setting)
    out = np.full(topology.n_vehicles, np.nan)
    if t is None:
        return out
    alpha = lag_factor(topology.lag_s, setting.step_s, setting.lag_method)  # type: ignore[arg-type]
    dt = setting.step_s
    zp = np.polynomial.polynomial
    pos = [dt / 2, dt / 2] if setting.step_method == "ballistic" else [0.0, dt]
    # each quantity times (z - 1) z, as a polynomial in z (lowest power first)
    qpoly = {POSITION: zp.polymul(pos, [0.0, 1.0]), SPEED: zp.polymul([-1.0, 1.0], [0.0, 1.0]),
             ACCEL: zp.polymul([-1.0, 1.0], [-1.0, 1.0]) / dt}
    for v in topology.controlled:
        own = (t.row == v) & (t.vehicle == v)
        depth = int(t.delay_steps[own].max(initial=0))
        num = np.zeros(1)
        for quantity, delay, weight in zip(t.quantity[own], t.delay_steps[own],
                                           t.command_weight[own], strict=True):
            shifted = zp.polymul(qpoly[int(quantity)], [0.0] * (depth - int(delay)) + [1.0])
            num = zp.polyadd(num, weight * shifted)
        lhs = zp.polymul(zp.polymul([-1.0, 1.0], [-1.0, 1.0]), [-alpha[v], 1.0])
        lhs = zp.polymul(lhs, [0.0] * (depth + 1) + [1.0])
        char = zp.polysub(lhs, zp.polymul([0.0, dt * (1 - alpha[v])], num))
        roots = zp.polyroots(np.trim_zeros(char, "b"))
        out[v] = float(np.max(np.abs(roots))) if roots.size else 0.0
    return out


@dataclass(frozen=True)
class DiscreteVerdict:
    step_s: float
    lag_method: str
    local_radius: float  # the largest own-loop |pole| over the members
    locally_stable: bool
    tail_ratio_max: float  # max over w of |a_n / a_0|, sampled loop
    tail_ratio_w_rad_s: float
    continuous_tail_ratio_max: float  # the same of the continuous model (section 4)
    continuous_tail_ratio_w_rad_s: float
    tail_attenuates: bool  # max |a_n / a_0| <= 1 (Definition 5 on the loop as run)

    def as_dict(self) -> dict:
        return dict(self.__dict__)


def default_frequencies(setting: LoopSetting, points: int = 1500) -> np.ndarray:
    return np.geomspace(1e-3, 0.999 * setting.nyquist_rad_s, points)


def discrete_verdict(params: PlatoonParams | list[PlatoonParams], setting: LoopSetting,
                     w_rad_s: np.ndarray | None = None, chained: bool = True) -> DiscreteVerdict:
    """Local stability and |a_n/a_0| of the sampled loop, beside the continuous |a_n/a_0|
    (of the first platoon, from ``stability.platoon``)."""
    from sumo_platoon.stability.platoon import position_ratios

    plist = [params] if isinstance(params, PlatoonParams) else list(params)
    topo = build_topology(plist, chained=chained)
    w = default_frequencies(setting) if w_rad_s is None else np.asarray(w_rad_s, dtype=float)
    radius = own_loop_radius(topo, setting)
    ratios = np.abs(speed_ratios(topo, w, setting))
    tail = topo.n_vehicles - 1
    k = int(np.argmax(ratios[tail]))
    cont = np.abs(position_ratios(plist[0], w)[-1])
    kc = int(np.argmax(cont))
    r = float(np.nanmax(radius))
    return DiscreteVerdict(setting.step_s, setting.lag_method, r, bool(r < 1.0),
                           float(ratios[tail, k]), float(w[k]), float(cont[kc]), float(w[kc]),
                           bool(ratios[tail, k] <= 1.0 + 1e-9))
