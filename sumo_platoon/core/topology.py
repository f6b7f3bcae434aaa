"""Who follows whom: platoons compiled into the index arrays the vectorised laws consume.

Vehicles are numbered 0..N-1 in road order from the front. In a chained corridor
(the paper's Figure 4) vehicle 0 of the first platoon is the only exogenous vehicle and
each later platoon's vehicle 0 is the tail of the platoon ahead; otherwise every platoon
has an exogenous vehicle of its own. One platoon of 4 and fifty platoons of 10 give the
same arrays, only longer.

Every law is delay-compensating, so its equilibrium front-to-front distance to the
immediate predecessor is L + d + v (h + g) for a CTG vehicle and L + d + v g for a CS
vehicle (Eq. 5 and 8 at constant speed v). The multiple-predecessor CTG law uses a delay of
j g towards its j-th predecessor and a desired spacing that adds up the time gaps of the
vehicles in between, so that all its r spacing errors vanish at once at steady state.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from sumo_platoon.errors import ParameterError
from sumo_platoon.params import PlatoonParams

DEFAULT_INTER_PLATOON_GAP_M = 200.0  # between unchained platoons (their own vehicle 0)


@dataclass(frozen=True)
class CTGBlock:
    """Rows of the vehicles under a (multiple-predecessor) CTG law; shapes (m,) or (m, R)."""

    vehicle: np.ndarray  # (m,) global index of the controlled vehicle
    pred: np.ndarray  # (m, R) global index of its j-th predecessor (0 where inactive)
    delay_s: np.ndarray  # (m, R) delay of the look-up of predecessor j: j * g
    spacing_m: np.ndarray  # (m, R) sum of (L + d) over the j gaps
    time_gap_s: np.ndarray  # (m, R) sum of the time gaps h of the j vehicles in between
    accel_weight: np.ndarray  # (m, R) 1, or 0 where the predecessor's acceleration is unknown
    active: np.ndarray  # (m, R) bool
    k_s: np.ndarray
    k_v: np.ndarray
    k_a: np.ndarray


@dataclass(frozen=True)
class CSBlock:
    """Rows of the vehicles under the CS law of Eq. 10; every array has shape (m,)."""

    vehicle: np.ndarray
    pred: np.ndarray
    pred_delay_s: np.ndarray  # g_i
    pred_spacing_m: np.ndarray  # L + d
    pred_accel_weight: np.ndarray
    leader: np.ndarray
    leader_delay_s: np.ndarray  # sigma_i: g times the number of gaps to the leader
    leader_spacing_m: np.ndarray  # (L + d) times the number of gaps to the leader
    leader_accel_weight: np.ndarray
    q1: np.ndarray
    q3: np.ndarray
    q4: np.ndarray
    lam: np.ndarray


@dataclass(frozen=True)
class Topology:
    platoons: tuple[PlatoonParams, ...]
    chained: bool
    vehicle_ids: tuple[str, ...]
    platoon: np.ndarray  # per vehicle: platoon number (an exogenous vehicle: the one it leads)
    member: np.ndarray  # per vehicle: member number i, 0 for an exogenous vehicle
    predecessor: np.ndarray  # per vehicle: index of the vehicle ahead, -1 at the head
    controlled: np.ndarray  # indices of platoon members
    exogenous: np.ndarray  # indices of vehicles the laws do not drive
    length_m: np.ndarray  # per vehicle
    lag_s: np.ndarray  # per vehicle (exogenous: their platoon's phi, unused)
    eq_gap_const_m: np.ndarray  # per vehicle: front-to-front equilibrium distance at v = 0
    eq_gap_per_speed_s: np.ndarray  # per vehicle: its growth with speed (h + g, or g)
    ctg: CTGBlock
    cs: CSBlock
    inter_platoon_gap_m: float

    @property
    def n_vehicles(self) -> int:
        return len(self.vehicle_ids)

    @property
    def max_delay_s(self) -> float:
        delays = [0.0]
        if self.ctg.vehicle.size:
            delays.append(float(np.max(self.ctg.delay_s)))
        if self.cs.vehicle.size:
            delays.append(float(np.max(self.cs.pred_delay_s)))
            delays.append(float(np.max(self.cs.leader_delay_s)))
        return max(delays)

    def equilibrium_gaps_m(self, speed_mps: float) -> np.ndarray:
        """Front-to-front distance of every vehicle to its predecessor (NaN at a head)."""
        gaps = self.eq_gap_const_m + self.eq_gap_per_speed_s * speed_mps
        return np.where(self.predecessor >= 0, gaps, np.nan)

    def equilibrium_positions_m(self, front_position_m: float, speed_mps: float) -> np.ndarray:
        """Front-bumper positions with every spacing error zero at constant ``speed_mps``."""
        gaps = self.equilibrium_gaps_m(speed_mps)
        positions = np.empty(self.n_vehicles)
        head = front_position_m
        for k in range(self.n_vehicles):
            if self.predecessor[k] < 0:
                positions[k] = head if k == 0 else positions[k - 1] - self.inter_platoon_gap_m
            else:
                positions[k] = positions[self.predecessor[k]] - gaps[k]
        return positions

    def roles(self) -> list[dict]:
        """One record per vehicle (id, platoon, member, role) for manifests and measures."""
        exo = set(self.exogenous.tolist())
        return [
            {
                "id": vid,
                "platoon": int(self.platoon[k]),
                "member": int(self.member[k]),
                "role": "exogenous" if k in exo else ("leader" if self.member[k] == 1 else "follower"),
                "system": self.platoons[int(self.platoon[k])].system,
            }
            for k, vid in enumerate(self.vehicle_ids)
        ]


def build_topology(
    platoons: Sequence[PlatoonParams],
    chained: bool = True,
    inter_platoon_gap_m: float = DEFAULT_INTER_PLATOON_GAP_M,
) -> Topology:
    if not platoons:
        raise ParameterError("a topology needs at least one platoon")
    ids: list[str] = []
    platoon_of: list[int] = []
    member_of: list[int] = []
    pred_of: list[int] = []
    # index of member i of platoon p, member 0 being that platoon's vehicle 0
    index_of: dict[tuple[int, int], int] = {}
    for p, params in enumerate(platoons):
        if p == 0 or not chained:
            index_of[(p, 0)] = len(ids)
            ids.append(f"p{p}.v0")
            platoon_of.append(p)
            member_of.append(0)
            pred_of.append(-1)
        else:
            index_of[(p, 0)] = index_of[(p - 1, platoons[p - 1].size)]
        for i in range(1, params.size + 1):
            index_of[(p, i)] = len(ids)
            pred_of.append(index_of[(p, i - 1)])
            ids.append(f"p{p}.v{i}")
            platoon_of.append(p)
            member_of.append(i)

    n = len(ids)
    length = np.empty(n)
    lag = np.empty(n)
    gap_const = np.zeros(n)
    gap_per_speed = np.zeros(n)
    ctg_rows: list[dict] = []
    cs_rows: list[dict] = []
    laws = [[pp.member_law(i) for i in range(1, pp.size + 1)] for pp in platoons]
    r_max = max((law.predecessors for members in laws for law in members if law.law == "ctg"),
                default=1)

    for p, params in enumerate(platoons):
        veh, g = params.vehicle, params.delays.g_s
        hop = veh.length_m + veh.standstill_gap_m
        if p == 0 or not chained:  # a platoon's own exogenous vehicle
            length[index_of[(p, 0)]] = veh.length_m
            lag[index_of[(p, 0)]] = veh.actuation_lag_s

        for law in laws[p]:
            k = index_of[(p, law.member)]
            length[k] = veh.length_m
            lag[k] = veh.actuation_lag_s
            gap_const[k] = hop
            weights = law.accel_weights(params.exogenous_acceleration_known)
            if law.law == "ctg":
                gap_per_speed[k] = law.time_gap_s + g
                ctg_rows.append({
                    "vehicle": k,
                    "pred": [index_of[(p, t)] for t in law.targets],
                    "delay_s": [h * g for h in law.hops],
                    "spacing_m": [h * hop for h in law.hops],
                    "time_gap_s": list(law.spacing_time_gaps_s),
                    "accel_weight": list(weights),
                    "gains": (params.ctg.k_s, params.ctg.k_v, params.ctg.k_a),
                })
            else:
                gap_per_speed[k] = g
                hops = law.hops[1]
                cs = params.cs
                cs_rows.append({
                    "vehicle": k,
                    "pred": index_of[(p, law.targets[0])],
                    "pred_delay_s": g,
                    "pred_spacing_m": hop,
                    "pred_accel_weight": weights[0],
                    "leader": index_of[(p, law.leader)],
                    "leader_delay_s": hops * g,
                    "leader_spacing_m": hops * hop,
                    "leader_accel_weight": weights[1],
                    "gains": (cs.q1, cs.q3, cs.q4, cs.lam),
                })

    controlled = np.array([k for k in range(n) if member_of[k] > 0], dtype=np.intp)
    exogenous = np.array([k for k in range(n) if member_of[k] == 0], dtype=np.intp)
    return Topology(
        platoons=tuple(platoons),
        chained=chained,
        vehicle_ids=tuple(ids),
        platoon=np.array(platoon_of, dtype=np.intp),
        member=np.array(member_of, dtype=np.intp),
        predecessor=np.array(pred_of, dtype=np.intp),
        controlled=controlled,
        exogenous=exogenous,
        length_m=length,
        lag_s=lag,
        eq_gap_const_m=gap_const,
        eq_gap_per_speed_s=gap_per_speed,
        ctg=_ctg_block(ctg_rows, r_max),
        cs=_cs_block(cs_rows),
        inter_platoon_gap_m=float(inter_platoon_gap_m),
    )


def _ctg_block(rows: list[dict], r_max: int) -> CTGBlock:
    m = len(rows)

    def padded(key: str, dtype=float) -> np.ndarray:
        out = np.zeros((m, r_max), dtype=dtype)
        for row_index, row in enumerate(rows):
            out[row_index, : len(row[key])] = row[key]
        return out

    active = np.zeros((m, r_max), dtype=bool)
    for row_index, row in enumerate(rows):
        active[row_index, : len(row["pred"])] = True
    gains = np.array([row["gains"] for row in rows], dtype=float).reshape(m, 3)
    return CTGBlock(
        vehicle=np.array([row["vehicle"] for row in rows], dtype=np.intp),
        pred=padded("pred", np.intp),
        delay_s=padded("delay_s"),
        spacing_m=padded("spacing_m"),
        time_gap_s=padded("time_gap_s"),
        accel_weight=padded("accel_weight"),
        active=active,
        k_s=gains[:, 0].copy(),
        k_v=gains[:, 1].copy(),
        k_a=gains[:, 2].copy(),
    )


def _cs_block(rows: list[dict]) -> CSBlock:
    def column(key: str, dtype=float) -> np.ndarray:
        return np.array([row[key] for row in rows], dtype=dtype)

    gains = np.array([row["gains"] for row in rows], dtype=float).reshape(len(rows), 4)
    return CSBlock(
        vehicle=column("vehicle", np.intp),
        pred=column("pred", np.intp),
        pred_delay_s=column("pred_delay_s"),
        pred_spacing_m=column("pred_spacing_m"),
        pred_accel_weight=column("pred_accel_weight"),
        leader=column("leader", np.intp),
        leader_delay_s=column("leader_delay_s"),
        leader_spacing_m=column("leader_spacing_m"),
        leader_accel_weight=column("leader_accel_weight"),
        q1=gains[:, 0].copy(),
        q3=gains[:, 1].copy(),
        q4=gains[:, 2].copy(),
        lam=gains[:, 3].copy(),
    )
