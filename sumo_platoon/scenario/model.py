"""The validated scenario: what one SUMO run simulates.

The TOML loader (``scenario/loader.py``) and the user-sumocfg path (``scenario/sumocfg.py``)
both produce a ``Scenario``; the engine consumes nothing else.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal

from sumo_platoon.comm.params import CommParams
from sumo_platoon.params import PlatoonParams

DEFAULT_DURATION_S = 3600.0  # a user .sumocfg without <end> (its reader, sumo/options)


@dataclass(frozen=True)
class LeaderSpec:
    """The exogenous vehicle 0 of the first platoon.

    ``kind = "profile"``: the engine sets its speed each step from ``profile`` (a dict that
    ``core.profiles.profile_from_dict`` turns into a Profile). ``kind = "sumo"``: an
    ordinary SUMO vehicle with the car-following model ``car_following_model`` and vType
    attributes ``car_following_params``; the platoon only senses it.
    """

    kind: Literal["profile", "sumo"] = "profile"
    profile: dict[str, Any] = field(default_factory=lambda: {"name": "scenario2"})
    car_following_model: str = "IDM"
    car_following_params: dict[str, float] = field(default_factory=dict)
    initial_speed_mps: float | None = None  # kind "sumo"; for "profile" the profile decides
    # what the laws receive as vehicle 0's acceleration: "sensed" (backward difference of its
    # speed, as SUMO reports it) or "profile" (the profile's own, broadcast; kind "profile")
    acceleration: Literal["sensed", "profile"] = "sensed"


@dataclass(frozen=True)
class PlatoonSpec:
    params: PlatoonParams
    preset: str | None = None  # the preset it was built from, for the manifest


@dataclass(frozen=True)
class BackgroundTraffic:
    """SUMO-driven general traffic on the lanes that are not the CAV lane."""

    vehicles_per_hour_per_lane: float = 0.0
    speed_mps: float = 25.0
    car_following_model: str = "Krauss"


@dataclass(frozen=True)
class DetectorSpec:
    positions_m: tuple[float, ...] = (3000.0,)  # along the corridor, from its start
    interval_s: float = 10.0  # inductionLoop aggregation period


@dataclass(frozen=True)
class OutputSpec:
    fcd: bool = True
    fcd_format: Literal["parquet", "xml"] = "parquet"
    ssm: bool = False
    precision: int = 6  # SUMO --precision: decimal places of positions and speeds
    engine_log: bool = True


@dataclass(frozen=True)
class VehicleBinding:
    """One SUMO vehicle of a user's .sumocfg and its place in the platoons.

    ``member`` 0 is the platoon's exogenous vehicle (``role = "leader"``: SUMO drives it,
    the platoon only senses it); members 1..n are controlled (``role = "member"``). In a
    chained sumocfg scenario platoon k+1 has no member 0 of its own.
    """

    sumo_id: str
    platoon: int  # 0-based, front platoon first
    member: int  # the paper's index i: 0 = exogenous vehicle, 1..n
    role: Literal["leader", "member"]
    vtype: str | None = None


@dataclass(frozen=True)
class Scenario:
    name: str
    source: Path | None  # the file it was loaded from
    network: Path  # .net.xml
    cav_lane_index: int = 0  # lane index reserved for CAVs (vClass custom1)
    route_edges: tuple[str, ...] = ()  # empty: the network's corridor edges in order
    platoons: tuple[PlatoonSpec, ...] = ()
    chained: bool = True  # platoon k+1's vehicle 0 is the tail of platoon k (Figure 4)
    leader: LeaderSpec = field(default_factory=LeaderSpec)
    background: BackgroundTraffic | None = None
    step_s: float = 0.1
    duration_s: float = 120.0
    start_position_m: float = 200.0  # front bumper of vehicle 0 at t = 0
    lag_method: Literal["zoh", "euler"] = "zoh"
    step_method: Literal["ballistic", "euler"] = "ballistic"
    detectors: DetectorSpec = field(default_factory=DetectorSpec)
    outputs: OutputSpec = field(default_factory=OutputSpec)
    sumo_args: tuple[str, ...] = ()  # extra SUMO options, passed through
    # SUMO's --seed; None: the sumocfg's or sumo_args' seed if any, else 42 (sumo/options.py)
    seed: int | None = None
    sumocfg: Path | None = None  # set on the user-sumocfg path
    # Delays that are not a whole number of steps: False refuses them at load time, True
    # lets the state history interpolate between stored steps.
    interpolate_delays: bool = False
    # User-sumocfg path: which existing SUMO vehicle is which platoon member. Empty on the
    # TOML path, where the engine creates the vehicles and names them p{platoon}.v{member}.
    vehicle_map: tuple[VehicleBinding, ...] = ()
    description: str = ""  # free text from the scenario file, for the manifest
    # User-sumocfg path: the CAVs, by vType id and by vehicle (or flow) id with own params
    cav_types: tuple[tuple[str, PlatoonParams], ...] = ()
    cav_vehicles: tuple[tuple[str, PlatoonParams], ...] = ()
    formation_range_m: float = 150.0  # how far a CAV looks for the vehicle ahead
    # how often SUMO is asked for every CAV's leader (0: every step; None: every step on a
    # user's files, every 1 s on the corridor, whose CAV lane nobody else enters);
    # departures and arrivals are taken every step whatever it is
    formation_interval_s: float | None = None
    # lanes or edges (ids) on which CAVs are the engine's; off them SUMO drives them (a
    # dedicated lane as an option); empty: everywhere
    control_lanes: tuple[str, ...] = ()
    lane_change_mode: int | None = None  # of controlled CAVs; None: strategic only (513)
    free_road: Literal["cruise", "sumo"] = "cruise"  # a head with nothing ahead in range
    speed_mode: int | None = None  # of controlled CAVs; None: 25 (SUMO's safe speed, right
    # of way and red lights kept; 32 switches every SUMO check off)
    # a follower may drive this much above its own limit x speedFactor to close up behind a
    # head at the limit (simpla's catch-up); 1.0: every CAV within its own limit
    catch_up_speed_factor: float = 1.0
    conventions: str = "default"  # the convention set it was built with (sumo_platoon.conventions)
    # the V2V link model and fall-back ([comm]); None: perfect links, no fall-back
    comm: CommParams | None = None
