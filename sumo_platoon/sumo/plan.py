"""A scenario compiled once into what the engine runs: the plan.

The plan says how SUMO is started (its command line and the files written for it), which
vehicles are CAVs (by vType, or by a vehicle's own params), which vehicles follow a
disturbance profile (the paper's exogenous leader), how far a CAV looks for the vehicle
ahead, and the bounds of a change of role. Both kinds of scenario compile to it:

- a corridor scenario (TOML): the engine writes the routes, one vType per platoon that
  carries the platoon's parameters, and the profile leaders; every vehicle departs at t = 0
  at its equilibrium place, and the formation from the road finds the declared platoons;
- a user's .sumocfg: SUMO inserts whatever its demand says (vehicles, trips, flows,
  calibrators), and every vehicle whose vType (or own params) declares ``platoon.*`` is a
  CAV from the step it departs to the step it leaves.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, field

import numpy as np

from sumo_platoon.atomic import write_text_atomic
from sumo_platoon.core.transition import TransitionParams
from sumo_platoon.errors import ScenarioError
from sumo_platoon.outputs.vtype_clones import original_vtype
from sumo_platoon.params import PlatoonParams
from sumo_platoon.run_files import RunFiles
from sumo_platoon.scenario.corridor import corridor_of
from sumo_platoon.scenario.junctions import yielding_of
from sumo_platoon.scenario.merge_lanes import merge_lanes_of
from sumo_platoon.scenario.model import Scenario
from sumo_platoon.scenario.network_info import NetworkInfo, read_network
from sumo_platoon.scenario.sumocfg import sumocfg_additional_files
from sumo_platoon.sumo import options
from sumo_platoon.sumo import outputs_setup as setup

DEFAULT_RANGE_M = 150.0  # how far a CAV looks for the vehicle ahead (radar and V2V range)
# On the corridor the CAV lane is the CAVs' own and nobody changes lanes: only departures and
# arrivals (taken every step) change who is ahead, so asking SUMO for 1,000 leaders every step
# would buy nothing; once a second still catches anything unforeseen
CORRIDOR_FORMATION_INTERVAL_S = 1.0
USER_LANE_CHANGE_MODE = 0b10_0000_0001  # strategic changes only, respecting others' gaps
# Speed mode of controlled CAVs on a user's network: 25, SUMO's safe speed (to the leader,
# a lane's end, a closed lane, a junction), right of way and red lights kept, as for every
# other vehicle. The engine's command is what the controller wants; SUMO may lower it, and
# the next step's law continues from the speed SUMO realised (the sensed state), the
# overrule counted as lost controller authority (core/authority.py). 32 (every check off,
# as on the paper's corridor) crashed CAVs where a lane ends: 102 collisions at an on-ramp
# merge, 8 at a lane closure; 25 gave 0 on both. Bit 3 alone does nothing without the
# safe speed (measured: a priority vehicle had to brake at 9 m/s^2). SUMO's safe speed
# assumes a reaction time of USER_CONTROL_TAU_S for them (so a 7.5 m gap behind a leader at
# 30 m/s still allows 30.9 m/s: the platoon's own gaps stay possible).
SAFE_SPEED_MODE = 25
SPEED_MODE_SAFE_BIT = 1
USER_CONTROL_TAU_S = 0.05


@dataclass(frozen=True)
class Plan:
    command: list[str]
    n_steps: int
    cav_types: dict[str, PlatoonParams]  # vType id -> the CAV parameters it declares
    cav_vehicles: dict[str, PlatoonParams] = field(default_factory=dict)  # by vehicle/flow id
    actor_speeds_mps: dict[str, np.ndarray] = field(default_factory=dict)  # profile-driven
    actor_accels_mps2: dict[str, np.ndarray] = field(default_factory=dict)  # their own, broadcast
    communicating_types: frozenset[str] = frozenset()  # non-CAV vTypes that broadcast
    expected_at_start: tuple[str, ...] = ()
    declared_records: tuple[dict, ...] = ()
    range_m: float = DEFAULT_RANGE_M
    formation_every_steps: int = 1  # SUMO's leaders asked every this many steps
    control_lanes: frozenset[str] = frozenset()  # lane or edge ids; empty: everywhere
    # (lanes that end, lanes a rerouter may close): CAVs beside them open gaps for mergers
    merge_lanes: tuple[frozenset[str], frozenset[str]] = (frozenset(), frozenset())
    lane_change_mode: int = 0
    speed_mode: int = 32  # of controlled CAVs: SUMO's checks off (25 keeps its safe speed)
    control_tau_s: float | None = None  # the reaction time SUMO's safe speed assumes for them
    # SUMO's speed limit for them: a follower may drive this much above its own top speed
    # to close up behind a head at the limit where the scenario asks (catch_up_speed_factor,
    # simpla's is 1.1); heads stay at theirs
    control_speed_factor_scale: float = 1.0
    transition: TransitionParams = field(default_factory=TransitionParams)
    saturate: bool = True  # commands within the vType's accel / decel
    check_stability: bool = True  # Props 1-5 of every platoon formed on the road
    brake_for_lights: bool = False  # the network has traffic lights (user files)
    warnings: tuple[str, ...] = ()
    notes: tuple[str, ...] = ()  # choices made where the scenario said nothing (also in warnings)
    free_road: str = "sumo"  # "cruise": the head holds its free-road speed under our law
    stop_when_empty: bool = False  # a configuration without an end: stop with SUMO's demand
    profile_description: dict | None = None
    # sumo.options.SumoRunPlan: SUMO's options, their warnings and notes, the redirected
    # outputs and run.sumocfg (written into the staging area by compile_*)
    sumo: object = None

    @property
    def max_delay_s(self) -> float:
        """The longest delayed look-up any CAV can make (a CS leader ``size`` gaps ahead)."""
        classes = [*self.cav_types.values(), *self.cav_vehicles.values()]
        return max((max(p.size, p.predecessors) * p.delays.g_s for p in classes), default=0.0)

    def cav_params(self, vehicle_id: str, vtype_id: str) -> PlatoonParams | None:
        if self.cav_vehicles:
            own = self.cav_vehicles.get(vehicle_id) or self.cav_vehicles.get(
                vehicle_id.rsplit(".", 1)[0])
            if own is not None:
                return own
        found = self.cav_types.get(vtype_id)
        if found is None:  # SUMO's clone of the vType (outputs/vtype_clones.py), e.g. BUS@bus
            found = self.cav_types.get(original_vtype(vtype_id, vehicle_id))
        return found

    def max_accel(self, vtype_accel_mps2: float) -> float:
        return vtype_accel_mps2 if self.saturate else np.inf

    def max_decel(self, vtype_decel_mps2: float) -> float:
        return vtype_decel_mps2 if self.saturate else np.inf

    def max_speed(self, free_road_speed_mps: float) -> float:
        return free_road_speed_mps if self.saturate else np.inf

    def describe(self) -> dict:
        return {"range_m": self.range_m, "every_steps": self.formation_every_steps,
                "control_lanes": sorted(self.control_lanes),
                "free_road": self.free_road,
                "speed_mode": self.speed_mode, "control_tau_s": self.control_tau_s, "lane_change_mode": self.lane_change_mode,
                "saturate": self.saturate, "check_stability": self.check_stability,
                "notes": list(self.notes), "brake_for_lights": self.brake_for_lights,
                "transition": self.transition.__dict__,
                "cav_types": sorted(self.cav_types), "cav_vehicles": sorted(self.cav_vehicles)}


def compile_corridor(sc: Scenario, files: RunFiles, gui: bool = False):
    """The paper's corridor: platoons inserted in formation behind their leaders at t = 0."""
    if not sc.platoons:
        raise ScenarioError("the scenario has no platoon", key="platoons")
    net = read_network(sc.network, sc.route_edges)
    if not net.lane_allows_cav(sc.cav_lane_index):
        raise ScenarioError(
            f"lane {sc.cav_lane_index} does not admit vClass custom1 on every corridor edge",
            key="cav_lane_index")
    corridor = corridor_of(sc)
    topo = corridor.topology
    n_steps = int(round(sc.duration_s / sc.step_s))
    exo = set(topo.exogenous.tolist())
    description = None
    actors: dict[str, np.ndarray] = {}
    actor_accels: dict[str, np.ndarray] = {}
    if sc.leader.kind == "profile":
        profile = corridor.profile
        profile.check(sc.duration_s, sc.step_s)
        speeds = profile.speed_mps(np.arange(n_steps + 1) * sc.step_s)
        v0 = float(speeds[0])
        actors = {topo.vehicle_ids[k]: speeds for k in sorted(exo)}
        if sc.leader.acceleration == "profile":  # the conventions' communicated acceleration
            accels = profile.accel_mps2(np.arange(n_steps + 1) * sc.step_s)
            actor_accels = {vid: accels for vid in actors}
        description = profile.describe()
    else:
        v0 = sc.leader.initial_speed_mps
        if v0 is None:
            v0 = net.edges[0].lanes[sc.cav_lane_index].speed_mps
    positions = topo.equilibrium_positions_m(sc.start_position_m, v0)
    deps = []
    for k, vid in enumerate(topo.vehicle_ids):
        p = int(topo.platoon[k])
        if k in exo:
            vtype = f"leader_p{p}" if sc.leader.kind == "sumo" else f"profile_p{p}"
        else:
            vtype = f"cav_p{p}"
        deps.append(setup.Departure(vid, vtype, float(positions[k]), float(v0)))
    setup.check_finite_positions(deps)
    factor = setup.speed_factor_for(deps, net, sc.cav_lane_index)
    vtypes = []
    for p, spec in enumerate(sc.platoons):
        length = spec.params.vehicle.length_m
        vtypes.append(setup.cav_vtype(f"cav_p{p}", length, factor, sc.outputs.ssm,
                                      action_step_s=sc.step_s))
        if p == 0 or not sc.chained:
            if sc.leader.kind == "sumo":
                vtypes.append(setup.leader_vtype(f"leader_p{p}", length, sc, float(v0),
                                                 sc.outputs.ssm))
            else:
                vtypes.append(setup.cav_vtype(f"profile_p{p}", length, factor, sc.outputs.ssm,
                                              action_step_s=sc.step_s))
    routes = files.staged("routes.rou.xml")
    write_text_atomic(routes, setup.routes_xml(sc, net, deps, vtypes), make_parent=False)
    detectors = setup.plan_detectors(sc, net)
    add = files.staged("detectors.add.xml")
    write_text_atomic(add, setup.detectors_xml(detectors, sc.detectors.interval_s),
                      make_parent=False)
    warnings = []
    if factor != 1.0:
        warnings.append(
            f"the platoons depart at {v0:g} m/s, above the CAV lane's speed limit: the CAV "
            f"vTypes get speedFactor {factor:g} so that SUMO inserts them")
    records = []
    for k, vid in enumerate(topo.vehicle_ids):
        if k in exo:
            role = "leader-sumo" if sc.leader.kind == "sumo" else "leader-profile"
        else:
            role = "member"
        records.append({"id": vid, "name": vid, "platoon": int(topo.platoon[k]),
                        "member": int(topo.member[k]), "role": role,
                        "start_position_m": float(positions[k]), "start_speed_mps": float(v0)})
    widest = float(np.nanmax(topo.equilibrium_gaps_m(max(v0, 40.0)), initial=0.0))
    sumo = options.plan_sumo_run(sc, files, routes, add, gui=gui)
    options.write_run_files(sumo)
    plan = Plan(
        command=sumo.command,
        sumo=sumo,
        n_steps=n_steps,
        cav_types={f"cav_p{p}": spec.params for p, spec in enumerate(sc.platoons)},
        actor_speeds_mps=actors, actor_accels_mps2=actor_accels,
        communicating_types=frozenset(
            f"leader_p{p}" for p in range(len(sc.platoons)) if sc.leader.kind == "sumo"),
        expected_at_start=tuple(topo.vehicle_ids),
        declared_records=tuple(records),
        range_m=max(DEFAULT_RANGE_M, 2.0 * widest),
        formation_every_steps=_every_steps(sc, default_s=CORRIDOR_FORMATION_INTERVAL_S),
        lane_change_mode=0,
        saturate=False,  # the paper's model has no actuator saturation
        check_stability=False,  # the pre-check judged the declared platoons before the run
        warnings=(*warnings, *sumo.warnings, *sumo.notes),
        profile_description=description,
    )
    return plan, net, detectors


def compile_sumocfg(sc: Scenario, files: RunFiles, gui: bool = False):
    """A user's configuration: SUMO's demand, the CAVs recognised by their params."""
    net: NetworkInfo | None = None
    detectors: list[setup.Detector] = []
    add = None
    if sc.detectors.positions_m:
        net = read_network(sc.network, sc.route_edges)
        detectors = setup.plan_detectors(sc, net)
        add = files.staged("detectors.add.xml")
        write_text_atomic(add, setup.detectors_xml(detectors, sc.detectors.interval_s),
                      make_parent=False)
    speed_mode, why = _user_speed_mode(sc)
    lights = sc.network is not None and yielding_of(sc.network).traffic_lights > 0
    sumo = options.plan_sumo_run(sc, files, None, add, gui=gui)
    options.write_run_files(sumo)
    plan = Plan(
        command=sumo.command,
        sumo=sumo,
        n_steps=int(round((sumo.end_s - sumo.begin_s) / sc.step_s)),
        cav_types=dict(sc.cav_types),
        cav_vehicles=dict(sc.cav_vehicles),
        range_m=sc.formation_range_m,
        formation_every_steps=_every_steps(sc, default_s=0.0),
        control_lanes=frozenset(sc.control_lanes),
        merge_lanes=(merge_lanes_of(sc.network, sumocfg_additional_files(sc.sumocfg))
                     if sc.network is not None else (frozenset(), frozenset())),
        lane_change_mode=USER_LANE_CHANGE_MODE if sc.lane_change_mode is None
        else sc.lane_change_mode,
        # SUMO without an end runs until its demand is exhausted; with one, to that end
        # (calibrators insert vehicles SUMO does not count as expected: measured, a
        # calibrator-only demand looked exhausted at t = 0)
        stop_when_empty=sc.description.startswith("the configuration has no end"),
        free_road=sc.free_road,
        speed_mode=speed_mode,
        control_tau_s=USER_CONTROL_TAU_S if speed_mode & SPEED_MODE_SAFE_BIT else None,
        control_speed_factor_scale=sc.catch_up_speed_factor,
        transition=TransitionParams(catch_up_speed_factor=sc.catch_up_speed_factor),
        # the sumocfg's missing end, the step method, the seed... (sumo/options.py)
        warnings=(*sumo.warnings, *sumo.notes, *why),
        notes=why,
        brake_for_lights=lights,
    )
    return plan, net, detectors


def _user_speed_mode(sc: Scenario) -> tuple[int, tuple[str, ...]]:
    """The scenario's ``speed_mode``, else 25 (SUMO's safe speed, right of way, red lights);
    a mode without the safe-speed bit is the user's choice, said in the notes."""
    if sc.speed_mode is None:
        return SAFE_SPEED_MODE, ()
    if sc.speed_mode & SPEED_MODE_SAFE_BIT:
        return sc.speed_mode, ()
    return sc.speed_mode, (
        f"speed_mode {sc.speed_mode} for the CAVs (the scenario's): SUMO's safe speed is off, "
        f"nothing stops a CAV at a lane's end, a closed lane or a slower leader but its "
        f"law (unset: {SAFE_SPEED_MODE})",)


def _every_steps(sc: Scenario, default_s: float) -> int:
    interval = default_s if sc.formation_interval_s is None else sc.formation_interval_s
    return max(1, int(round(interval / sc.step_s)))


def checked_size(params: PlatoonParams, size: int) -> int:
    """The size a formed platoon of ``size`` is checked at: a CTG law with r predecessors
    is judged on at least r + ... members (its rows exist only from there)."""
    return max(size, params.predecessors if params.system == "ctg" else 1)


@functools.lru_cache(maxsize=1024)
def platoon_findings(classes: tuple[PlatoonParams, ...], size: int) -> tuple[str, ...]:
    """The violated conditions (Props 1-5, as the pre-check chooses them per system) of a
    platoon of ``size`` built from each member parameter set in ``classes``; cached by
    composition. A heterogeneous platoon is judged once per parameter set it contains."""
    from sumo_platoon.precheck import DEFAULT_GRID, _stability_findings

    out = []
    for params in classes:
        n = checked_size(params, size)
        for finding in _stability_findings(0, params.with_(size=n), DEFAULT_GRID):
            out.append(f"members with phi = {params.vehicle.actuation_lag_s:g} s: "
                       f"{finding.equation} ({finding.label}) violated, margin "
                       f"{finding.margin:.3g}"
                       + ("" if finding.worst_frequency_rad_s is None
                          else f" at w = {finding.worst_frequency_rad_s:.3g} rad/s"))
    return tuple(out)
