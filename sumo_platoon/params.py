"""Parameters of vehicles, delays, controllers and platoons, as frozen dataclasses.

Every class checks its values when it is built and raises ``ParameterError`` naming the
field, the value and the rule. Units are in field names (``_s``, ``_m``) or, for the
controller gains, in the docstrings.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, fields, replace
from typing import Literal

from sumo_platoon import limits
from sumo_platoon.errors import ParameterError

System = Literal["hybrid", "ctg", "cs"]
SYSTEMS: tuple[str, ...] = ("hybrid", "ctg", "cs")
CsLeader = Literal["exogenous", "first"]


def _check_finite(obj: object) -> None:
    """Every number finite and within its limit (``limits.bound_of``: a gain of 1e308
    overflowed the laws' matrices, a lag of 1e308 the stability checks)."""
    for f in fields(obj):  # type: ignore[arg-type]
        value = getattr(obj, f.name)
        if isinstance(value, float | int) and not isinstance(value, bool):
            if not math.isfinite(value):
                raise ParameterError(f"{type(obj).__name__}.{f.name} = {value!r}: must be finite")
            reason = limits.check_bounded(type(obj).__name__, f.name, value)
            if reason is not None:
                raise ParameterError(reason)


def _require(condition: bool, obj: object, name: str, rule: str) -> None:
    if not condition:
        value = getattr(obj, name)
        raise ParameterError(f"{type(obj).__name__}.{name} = {value!r}: {rule}")


@dataclass(frozen=True)
class VehicleParams:
    """Vehicle geometry and the actuation lag phi of the third-order model (Eq. 1-3)."""

    length_m: float = 5.0
    standstill_gap_m: float = 5.0
    actuation_lag_s: float = 0.5

    def __post_init__(self) -> None:
        _check_finite(self)
        _require(self.length_m > 0, self, "length_m", "must be > 0")
        _require(self.standstill_gap_m >= 0, self, "standstill_gap_m", "must be >= 0")
        _require(self.actuation_lag_s > 0, self, "actuation_lag_s", "must be > 0 (phi)")


@dataclass(frozen=True)
class DelayParams:
    """Sensor and communication delays and the compensation delay g (Table 1, Eq. 4-9).

    ``leader_comm_delay_per_hop_s`` is the step of theta_{1,i} = per_hop * i, the
    communication delay from the platoon's first vehicle to vehicle i; its difference
    between consecutive vehicles is Delta theta_{1,i} = per_hop. ``compensation_delay_s``
    is g (the same for every vehicle); ``None`` takes the smallest value the paper's rule
    g >= max(delta, theta, Delta theta_{1,i}) allows. The accumulated delay
    sigma_i = sum_{k=2..i} g_k is then (i - 1) * g.
    """

    sensor_delay_s: float = 0.02
    communication_delay_s: float = 0.1
    leader_comm_delay_per_hop_s: float = 0.1
    compensation_delay_s: float | None = None

    def __post_init__(self) -> None:
        _check_finite(self)
        for name in ("sensor_delay_s", "communication_delay_s", "leader_comm_delay_per_hop_s"):
            _require(getattr(self, name) >= 0, self, name, "a delay must be >= 0")
        if self.compensation_delay_s is not None:
            _require(
                self.compensation_delay_s >= self.minimum_compensation_s - 1e-12,
                self,
                "compensation_delay_s",
                f"the paper's rule needs g >= max(delta, theta, Delta theta_1i) = "
                f"{self.minimum_compensation_s:g} s",
            )

    @property
    def minimum_compensation_s(self) -> float:
        return max(self.sensor_delay_s, self.communication_delay_s, self.leader_comm_delay_per_hop_s)

    @property
    def g_s(self) -> float:
        """The compensation delay g used by every vehicle's law, in s."""
        if self.compensation_delay_s is None:
            return self.minimum_compensation_s
        return self.compensation_delay_s

    def sigma_s(self, member: int) -> float:
        """Accumulated delay sigma_i of platoon member i (1-based), in s."""
        if member < 1:
            raise ParameterError(f"platoon member index {member}: must be >= 1")
        return (member - 1) * self.g_s


@dataclass(frozen=True)
class CTGGains:
    """Gains of the delay-compensating CTG law (Eq. 6).

    k_s in 1/s^2 (spacing error), k_v in 1/s (speed difference), k_a dimensionless
    (acceleration difference); the time gap h in s.
    """

    k_s: float = 0.1
    k_v: float = 0.7
    k_a: float = 0.84
    time_gap_s: float = 1.4

    def __post_init__(self) -> None:
        _check_finite(self)
        _require(self.time_gap_s >= 0, self, "time_gap_s", "must be >= 0")


@dataclass(frozen=True)
class CSGains:
    """Gains of the delay-compensating CS law with leader-predecessor topology (Eq. 10).

    q1 and lambda in 1/s, q3 dimensionless, q4 in 1/s (the products q1*lambda and
    q4*lambda multiply spacing errors and so are in 1/s^2).
    """

    q1: float = 0.4
    q3: float = 0.9
    q4: float = 0.6
    lam: float = 0.1

    def __post_init__(self) -> None:
        _check_finite(self)
        _require(self.q3 > -1, self, "q3", "1 + q3 must be > 0 (the law divides by it)")


@dataclass(frozen=True)
class MemberLaw:
    """The law platoon member ``member`` runs and what it reads (``PlatoonParams.member_law``).

    ``targets``: the members the law looks at, nearest first, 0 being the exogenous
    vehicle. The CTG law (Eq. 5-6, multiple-predecessor for r > 1) reads its r_i
    predecessors i-1, ..., i-r_i; the CS law (Eq. 8-10) its predecessor and its leader
    (vehicle 0 for member 1, as both). ``time_gaps_s`` (CTG only): h of the member and of
    the r_i - 1 vehicles ahead of it in its spacing errors, h_i first (the CS law has none).
    ``sensor_only``: the degraded mode's CTG law, which receives no acceleration.
    """

    member: int
    law: Literal["ctg", "cs"]
    targets: tuple[int, ...]
    time_gaps_s: tuple[float, ...] = ()
    sensor_only: bool = False

    @classmethod
    def sensor_only_ctg(cls, member: int, time_gap_s: float) -> MemberLaw:
        """Eq. 6 on the predecessor alone, on sensed position and speed, gap ``time_gap_s``."""
        return cls(member, "ctg", (member - 1,), (float(time_gap_s),), sensor_only=True)

    @property
    def predecessors(self) -> int:
        """r_i: how many vehicles ahead the law's spacing errors reach (1 under CS)."""
        return len(self.targets) if self.law == "ctg" else 1

    @property
    def leader(self) -> int | None:
        """The CS law's leader (0: the exogenous vehicle); None under CTG."""
        return self.targets[1] if self.law == "cs" else None

    @property
    def time_gap_s(self) -> float:
        """h_i, the member's own time gap (0 under CS: its spacing policy is constant)."""
        return self.time_gaps_s[0] if self.time_gaps_s else 0.0

    @property
    def hops(self) -> tuple[int, ...]:
        """Gaps between the member and each target: its look-up delay is hops x g."""
        return tuple(self.member - t for t in self.targets)

    @property
    def spacing_time_gaps_s(self) -> tuple[float, ...]:
        """Per target, the time gaps summed over the gaps in between (H_ij = sum_{m<j}
        h_{i-m}) under CTG, 0 under CS."""
        if self.law == "cs":
            return (0.0,) * len(self.targets)
        return tuple(sum(self.time_gaps_s[:j]) for j in range(1, len(self.targets) + 1))

    def accel_weights(self, exogenous_known: bool) -> tuple[float, ...]:
        """Per target, 1.0 where its acceleration is in the law: not in the sensor-only
        mode, and not vehicle 0's unless it is known (section 3.1)."""
        return tuple(0.0 if self.sensor_only or (t == 0 and not exogenous_known) else 1.0
                     for t in self.targets)


@dataclass(frozen=True)
class PlatoonParams:
    """One platoon: its system, size and every parameter its laws need.

    - ``hybrid``: vehicle 1 runs the CTG law (``ctg``) behind the exogenous vehicle 0,
      vehicles 2..n run the CS law (``cs``) with vehicle 1 as leader.
    - ``ctg``: every vehicle runs the multiple-predecessor CTG law with ``predecessors``
      = r predecessors (vehicle 0 included, fewer where fewer exist); vehicle 1 keeps
      ``ctg.time_gap_s`` (h_leader), vehicles 2..n ``follower_time_gap_s`` (h_follower).
    - ``cs``: every vehicle runs the CS law; vehicle 1 takes vehicle 0 as both leader and
      predecessor; vehicles 2..n take ``cs_leader`` ("exogenous": vehicle 0, "first":
      vehicle 1) as their leader.

    ``exogenous_acceleration_known`` = False drops vehicle 0's acceleration from every
    law (section 3.1: an AV or human-driven vehicle 0 does not broadcast it).
    """

    system: System = "hybrid"
    size: int = 5
    vehicle: VehicleParams = field(default_factory=VehicleParams)
    delays: DelayParams = field(default_factory=DelayParams)
    ctg: CTGGains = field(default_factory=CTGGains)
    cs: CSGains = field(default_factory=CSGains)
    predecessors: int = 2
    follower_time_gap_s: float | None = None
    cs_leader: CsLeader = "exogenous"
    exogenous_acceleration_known: bool = True

    def __post_init__(self) -> None:
        _require(self.system in SYSTEMS, self, "system", f"must be one of {', '.join(SYSTEMS)}")
        _require(
            isinstance(self.size, int) and not isinstance(self.size, bool) and self.size >= 1,
            self, "size", "must be a whole number >= 1",
        )
        _require(
            isinstance(self.predecessors, int) and self.predecessors >= 1,
            self, "predecessors", "r must be a whole number >= 1",
        )
        if self.system == "ctg":
            _require(
                self.predecessors <= self.size,
                self, "predecessors",
                f"r = {self.predecessors} exceeds what a platoon of {self.size} allows "
                f"(vehicle n has n predecessors counting vehicle 0)",
            )
        else:
            _require(
                self.predecessors == 2,
                self, "predecessors",
                "the hybrid and CS systems use the leader-predecessor topology, r = 2",
            )
        if self.follower_time_gap_s is not None:
            _require(
                math.isfinite(self.follower_time_gap_s) and self.follower_time_gap_s >= 0,
                self, "follower_time_gap_s", "must be finite and >= 0",
            )
            reason = limits.check_bounded("PlatoonParams", "follower_time_gap_s",
                                          self.follower_time_gap_s)
            if reason is not None:
                raise ParameterError(reason)
        _require(self.cs_leader in ("exogenous", "first"), self, "cs_leader",
                 "must be 'exogenous' or 'first'")

    @property
    def follower_h_s(self) -> float:
        """Time gap of CTG-based followers (h_follower), in s."""
        if self.follower_time_gap_s is None:
            return self.ctg.time_gap_s
        return self.follower_time_gap_s

    def member_law(self, member: int) -> MemberLaw:
        """The one rule of which law member ``member`` (1..) runs, which vehicles it reads
        and with which time gaps; roles, topology, stability and the fleet all ask it.

        Any member >= 1 is answered, also beyond ``size``: the fleet forms platoons of
        vehicles whose own parameters may say a smaller size.
        """
        if member < 1:
            raise ParameterError(f"platoon member index {member}: must be >= 1")
        if self.system == "cs" or (self.system == "hybrid" and member >= 2):
            exogenous = member == 1 or (self.system == "cs" and self.cs_leader == "exogenous")
            return MemberLaw(member, "cs", (member - 1, 0 if exogenous else 1))
        r = min(self.predecessors, member) if self.system == "ctg" else 1
        # h_leader for the head, h_follower behind it (a hybrid's one CTG member is its head)
        gaps = tuple(self.ctg.time_gap_s if member - m == 1 else self.follower_h_s
                     for m in range(r))
        return MemberLaw(member, "ctg", tuple(member - j for j in range(1, r + 1)), gaps)

    def with_(self, **changes: object) -> PlatoonParams:
        return replace(self, **changes)  # type: ignore[arg-type]
