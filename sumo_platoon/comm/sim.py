"""A reference loop with imperfect communication: platoons behind a profile, pure numpy.

It is the reference integrator (``core/integrator.py``) with the laws of ``core/laws.py``
evaluated directly, each look-up at its own delay: sensed quantities (the predecessor's
position and speed) at the planned delay, communicated ones (accelerations, a
non-adjacent leader, the j >= 2 predecessors of a CTG law) at the planned delay plus the
link's extra age. It moves the vehicles with the same lag and position rules, so with a
perfect link it reproduces ``integrator.integrate`` to rounding (tested). It is the
oracle of the fleet's link model (core/fleet_comm.py, comm/fleet_links.py): with an outage
shorter than the timeout the fleet drives a platoon as this loop does, to 1e-9 m
(tests/test_comm_fleet.py).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from sumo_platoon.comm.fallback import Fallback
from sumo_platoon.comm.links import LinkTable
from sumo_platoon.comm.params import CommParams
from sumo_platoon.core.laws import cs_coefficients, cs_command_mps2, ctg_command_mps2
from sumo_platoon.core.profiles import Profile
from sumo_platoon.core.topology import Topology, build_topology
from sumo_platoon.core.vehicle import LagMethod, StepMethod, lag_factor, next_position_m
from sumo_platoon.errors import ParameterError
from sumo_platoon.params import PlatoonParams


@dataclass(frozen=True)
class CommRun:
    """Arrays (steps + 1, vehicles) of the run, and the logged mode changes."""

    topology: Topology
    time_s: np.ndarray
    position_m: np.ndarray
    speed_mps: np.ndarray
    accel_mps2: np.ndarray
    command_mps2: np.ndarray
    degraded: np.ndarray  # bool
    time_gap_s: np.ndarray  # the degraded law's time gap (NaN where nominal)
    extra_age_steps: np.ndarray  # largest extra age over the vehicle's links (0 without links)
    weight: np.ndarray  # of the degraded law in the command (0 nominal, 1 degraded)
    limited: np.ndarray  # bool: the command was rate limited (a transition)
    floored: np.ndarray  # bool: the braking floor set the command
    events: tuple[dict, ...]  # {"time_s", "vehicle", "event": "degraded"|"recovered", ...}

    def gap_m(self) -> np.ndarray:
        """Bumper-to-bumper gap to the vehicle ahead (NaN at a head)."""
        pred = self.topology.predecessor
        has = pred >= 0
        gap = np.full_like(self.position_m, np.nan)
        gap[:, has] = (self.position_m[:, pred[has]] - self.position_m[:, has]
                       - self.topology.length_m[pred[has]])
        return gap


class _Lookups:
    """The law inputs as index arrays into the history, planned delays in steps."""

    def __init__(self, topology: Topology, step_s: float):
        def steps(delay_s):
            d = np.asarray(delay_s, dtype=float) / step_s
            if np.any(np.abs(d - np.round(d)) > 1e-9):
                raise ParameterError(f"a planned delay is not a whole number of steps of {step_s:g} s")
            return np.round(d).astype(np.intp)

        ctg, cs = topology.ctg, topology.cs
        self.ctg_delay = steps(ctg.delay_s)
        self.cs_pred_delay = steps(cs.pred_delay_s)
        self.cs_lead_delay = steps(cs.leader_delay_s)
        pairs: dict[tuple[int, int], int] = {}

        def link(sender: int, receiver: int) -> int:
            return pairs.setdefault((int(sender), int(receiver)), len(pairs))

        # -1: no link (the look-up is sensed, or its weight is 0)
        self.ctg_link = np.full(ctg.pred.shape, -1, dtype=np.intp)
        for r, j in zip(*np.nonzero(ctg.active), strict=True):
            if j > 0 or ctg.accel_weight[r, j] != 0:
                self.ctg_link[r, j] = link(ctg.pred[r, j], ctg.vehicle[r])
        self.cs_pred_link = np.array([link(p, v) if w != 0 else -1 for p, v, w in
                                      zip(cs.pred, cs.vehicle, cs.pred_accel_weight, strict=True)], dtype=np.intp)
        self.cs_lead_link = np.array([link(ld, v) if (ld != p or w != 0) else -1 for ld, p, v, w in
                                      zip(cs.leader, cs.pred, cs.vehicle, cs.leader_accel_weight, strict=True)],
                                     dtype=np.intp)
        self.cs_lead_sensed = cs.leader == cs.pred
        self.senders = np.array([s for s, _ in pairs], dtype=np.intp)
        self.receivers = np.array([r for _, r in pairs], dtype=np.intp)
        self.max_planned = int(max([0, *self.ctg_delay.ravel(), *self.cs_pred_delay, *self.cs_lead_delay]))


def _extra(extra_of_link: np.ndarray, link: np.ndarray) -> np.ndarray:
    return np.where(link >= 0, extra_of_link[np.maximum(link, 0)], 0)


def simulate_comm(
    platoons: Sequence[PlatoonParams] | PlatoonParams,
    profile: Profile,
    duration_s: float,
    comm: CommParams | None = None,
    step_s: float = 0.1,
    lag_method: LagMethod = "zoh",
    step_method: StepMethod = "ballistic",
    chained: bool = True,
    extra_age_s: float = 0.0,
    outages: Sequence[tuple[str, float, float]] = (),
) -> CommRun:
    """Run the platoons; ``comm`` None: perfect links and no fall-back.

    ``extra_age_s`` adds a constant age to every communicated look-up (the delay margin's
    experiment; a whole number of steps, without ``comm``). ``outages``: (vehicle id,
    start_s, end_s) during which that vehicle sends nothing (needs ``comm``).
    """
    if isinstance(platoons, PlatoonParams):
        platoons = [platoons]
    if not (np.isfinite(duration_s) and duration_s > 0):
        raise ParameterError(f"duration_s = {duration_s!r}: must be finite and > 0")
    topo = build_topology(platoons, chained=chained)
    look = _Lookups(topo, step_s)
    n, n_steps = topo.n_vehicles, int(round(duration_s / step_s))
    profile.check(duration_s, step_s)
    times = np.arange(n_steps + 1) * step_s
    lead_speed = profile.speed_mps(times)
    const_extra = int(round(extra_age_s / step_s))
    if abs(const_extra * step_s - extra_age_s) > 1e-9 or const_extra < 0:
        raise ParameterError(f"extra_age_s = {extra_age_s!r}: a whole number >= 0 of steps of {step_s:g} s")
    if comm is not None and const_extra:
        raise ParameterError("extra_age_s is for runs without a link model (comm None)")

    links = steps = None
    clamp = const_extra
    if comm is not None:
        steps = comm.steps(step_s)
        links = LinkTable(comm, step_s, capacity=max(1, look.senders.size))
        links.add(look.senders, look.receivers)
        # beyond this the nominal law's weight is 0 wherever it is read (see the docs)
        clamp = steps.timeout + int(np.ceil(comm.blend_s / step_s)) + 1
    elif outages:
        raise ParameterError("outages need a link model (comm)")
    ids = {vid: k for k, vid in enumerate(topo.vehicle_ids)}
    for vid, _, _ in outages:
        if vid not in ids:
            raise ParameterError(f"outage of {vid!r}: no such vehicle; vehicles: {', '.join(topo.vehicle_ids)}")
    outage_rows = [(ids[vid], float(t0), float(t1)) for vid, t0, t1 in outages]
    pad = look.max_planned + clamp + 2
    hp = np.empty((pad + n_steps + 1, n))
    hv, ha = np.empty_like(hp), np.zeros_like(hp)
    v0 = float(lead_speed[0])
    pos0 = topo.equilibrium_positions_m(0.0, v0)
    past = (np.arange(pad + 1) - pad) * step_s * v0  # the steady past of a cruise at v0
    hp[: pad + 1] = pos0[None, :] + past[:, None]
    hv[: pad + 1] = v0

    ctrl = topo.controlled
    cs_c = topo.cs
    cs_coef = cs_coefficients(cs_c.q1, cs_c.q3, cs_c.q4, cs_c.lam, cs_c.pred_accel_weight,
                              cs_c.leader_accel_weight)
    row_of = np.full(n, -1, dtype=np.intp)
    row_of[ctrl] = np.arange(ctrl.size)
    ctg_rows, cs_rows = row_of[topo.ctg.vehicle], row_of[cs_c.vehicle]

    alpha = lag_factor(topo.lag_s, step_s, lag_method)
    accel_to_speed, command_to_speed = step_s * alpha, step_s * (1.0 - alpha)
    out = {k: np.full((n_steps + 1, n), np.nan) for k in ("command", "time_gap")}
    degraded_log = np.zeros((n_steps + 1, n), dtype=bool)
    age_log = np.zeros((n_steps + 1, n), dtype=np.int64)
    weight_log = np.zeros((n_steps + 1, n))
    limited_log = np.zeros((n_steps + 1, n), dtype=bool)
    floored_log = np.zeros((n_steps + 1, n), dtype=bool)
    fallback = Fallback(topo, comm, steps, step_s) if comm is not None else None
    exo = topo.exogenous

    for k in range(n_steps + 1):
        row = pad + k
        if k > 0:
            ha[row] = (hv[row] - hv[row - 1]) / step_s

        def at(delay, idx, hist, row=row):
            return hist[row - delay, idx]

        if links is not None:
            muted = None
            if outages:
                muted = np.zeros(links.capacity, dtype=bool)
                for sender, t0, t1 in outage_rows:
                    if t0 <= times[k] < t1:
                        muted |= links.active & (links.sender == sender)
            extra_links = np.minimum(links.advance(muted=muted), clamp)
            x_ctg = _extra(extra_links, look.ctg_link)
            x_pred = _extra(extra_links, look.cs_pred_link)
            x_lead = _extra(extra_links, look.cs_lead_link)
        else:
            extra_links = None
            x_ctg = np.where(look.ctg_link >= 0, const_extra, 0)
            x_pred = np.where(look.cs_pred_link >= 0, const_extra, 0)
            x_lead = np.where(look.cs_lead_link >= 0, const_extra, 0)

        command = np.empty(ctrl.size)
        c = topo.ctg
        if c.vehicle.size:
            d_sense = look.ctg_delay.copy()
            d_comm = look.ctg_delay + x_ctg
            d_sense[:, 1:] = d_comm[:, 1:]  # beyond the immediate predecessor everything is sent
            own = c.vehicle
            u, _ = ctg_command_mps2(at(d_sense, c.pred, hp), at(d_sense, c.pred, hv), at(d_comm, c.pred, ha),
                                    hp[row, own], hv[row, own], ha[row, own], c.spacing_m, c.time_gap_s,
                                    c.accel_weight, c.active, c.k_s, c.k_v, c.k_a)
            command[ctg_rows] = u
        if cs_c.vehicle.size:
            own = cs_c.vehicle
            dp, dl = look.cs_pred_delay, look.cs_lead_delay
            dl_pos = np.where(look.cs_lead_sensed, dl, dl + x_lead)
            u, _ = cs_command_mps2(at(dp, cs_c.pred, hp), at(dp, cs_c.pred, hv), at(dp + x_pred, cs_c.pred, ha),
                                   at(dl_pos, cs_c.leader, hp), at(dl_pos, cs_c.leader, hv),
                                   at(dl + x_lead, cs_c.leader, ha), hp[row, own], hv[row, own],
                                   cs_c.pred_spacing_m, cs_c.leader_spacing_m, cs_coef)
            command[cs_rows] = u

        if fallback is not None:
            pred, g = fallback.pred, fallback.g_steps
            sensed = {"pred_pos_m": at(g, pred, hp), "pred_speed_mps": at(g, pred, hv),
                      "own_pos_m": hp[row, ctrl], "own_speed_mps": hv[row, ctrl], "own_accel_mps2": ha[row, ctrl],
                      "pred_now_pos_m": hp[row, pred], "pred_now_speed_mps": hv[row, pred]}
            command = fallback.step(float(times[k]), extra_links, links.active,
                                    row_of[links.receiver.clip(0)], command, sensed)
            degraded_log[k, ctrl], out["time_gap"][k, ctrl] = fallback.degraded, fallback.gap_s
            weight_log[k, ctrl], limited_log[k, ctrl] = fallback.weight, fallback.limiting
            floored_log[k, ctrl] = fallback.floored
            np.maximum.at(age_log[k], links.receiver[links.active], extra_links[links.active])
        out["command"][k, ctrl] = command
        if k == n_steps:
            break
        nxt = accel_to_speed[ctrl] * ha[row, ctrl]
        nxt += command_to_speed[ctrl] * command
        nxt += hv[row, ctrl]
        hv[row + 1, ctrl] = np.maximum(nxt, 0.0)
        hv[row + 1, exo] = lead_speed[k + 1]
        hp[row + 1] = next_position_m(hp[row], hv[row], hv[row + 1], step_s, step_method)

    sl = slice(pad, pad + n_steps + 1)
    return CommRun(topo, times, hp[sl].copy(), hv[sl].copy(), ha[sl].copy(), out["command"],
                   degraded_log, out["time_gap"], age_log, weight_log, limited_log, floored_log,
                   tuple(fallback.events) if fallback is not None else ())
