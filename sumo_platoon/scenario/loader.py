"""Scenario files (TOML) validated into a ``Scenario``; the schema is in docs/scenarios.md.

Every refusal is a ``ScenarioError`` naming the file, the key path (``platoon[1].cs.lam``,
0-based platoon index), the value and what was expected. Each key's type, bounds and
choices are declared once, in ``scenario/schema.py``, which the ``--set`` overrides read
too; the checks walk it (``scenario/checks.py``, shared with the user-sumocfg reader).
Every size is bounded by a constant of ``sumo_platoon.limits`` before anything of that
size is built. What is checked here is what needs more than one key: the network, the
leader's kind, the profile, the platoons' start and vehicles.
"""

from __future__ import annotations

import dataclasses
import tomllib
from pathlib import Path
from typing import Any

from sumo_platoon import limits
from sumo_platoon.conventions import expand as expand_conventions
from sumo_platoon.core import profiles as core_profiles
from sumo_platoon.core.topology import build_topology
from sumo_platoon.core.vehicle import lag_factor
from sumo_platoon.errors import ParameterError, ScenarioError, SumoPlatoonError
from sumo_platoon.scenario.checks import (
    Checker,
    check_delay_buffers,
    comm_from_table,
    outputs_spec,
    platoon_spec,
    refuse_keys_of_the_other_reader,
    type_name,
)
from sumo_platoon.scenario.model import (
    BackgroundTraffic,
    DetectorSpec,
    LeaderSpec,
    PlatoonSpec,
    Scenario,
)
from sumo_platoon.scenario.network_info import NetworkInfo, read_network
from sumo_platoon.scenario.schema import (  # noqa: F401 - FREE, PROFILE_NAMES re-exported
    FREE,
    PROFILE_NAMES,
    SCHEMA,
    did_you_mean,
)
from sumo_platoon.scenario.vtype_attributes import check_car_following_params

# SUMO options the scenario sets itself: passing them in sumo_args would contradict it
OWNED_SUMO_OPTIONS = {
    "-n": "network", "--net-file": "network", "--step-length": "step_s",
    "--step-method.ballistic": "step_method", "-e": "duration_s", "--end": "duration_s",
}


def _profile(ck: Checker, table: Any, base_dir: Path | None, duration_s: float,
             step_s: float) -> tuple[dict, float | None]:
    """The profile table, checked by the core; returns (table, initial speed)."""
    key = "leader.profile"
    if isinstance(table, str):  # shorthand: profile = "sinusoid"
        table = {"name": table}
    if not isinstance(table, dict):
        raise ck.fail(key, f"got {table!r} ({type_name(table)}), expected a table with a name")
    if "name" not in table:
        raise ck.fail(key, f"a profile needs a name, one of {', '.join(PROFILE_NAMES)}")
    ck.string(f"{key}.name", table["name"], choices=PROFILE_NAMES)
    known = core_profiles.PROFILES.get(table["name"])
    if known is not None and dataclasses.is_dataclass(known):
        names = [f.name for f in dataclasses.fields(known)]
        for k in table:
            if k != "name" and k not in names:
                raise ck.fail(
                    f"{key}.{k}",
                    f"profile {table['name']!r} has no parameter {k!r}{did_you_mean(k, names)} "
                    f"(its parameters: {', '.join(names)})",
                )
    try:
        profile = core_profiles.profile_from_dict(dict(table), base_dir=base_dir)
        profile.check(duration_s, step_s)
        speed = float(profile.initial_speed_mps)
    except SumoPlatoonError as exc:
        raise ck.fail(key, str(exc)) from exc
    except (TypeError, ValueError) as exc:
        raise ck.fail(key, f"cannot build the profile: {exc}") from exc
    resolved = dict(table)
    if table["name"] == "csv" and "path" in table and base_dir is not None:
        resolved["path"] = str((base_dir / str(table["path"])).resolve())
    return resolved, speed


LEADER = SCHEMA["leader"]


def _leader(ck: Checker, table: Any, base_dir: Path | None, duration_s: float,
            step_s: float) -> tuple[LeaderSpec, float | None]:
    ck.keys("leader", table, LEADER)
    kind = ck.value("leader.kind", LEADER["kind"], table.get("kind", LEADER["kind"].default))
    if kind == "profile":
        for k in ("car_following_model", "car_following_params", "initial_speed_mps"):
            if k in table:
                raise ck.fail(f"leader.{k}", "only with leader.kind = 'sumo' (a profile "
                              "leader's speed comes from its profile)")
        profile, speed = _profile(ck, table.get("profile", LeaderSpec().profile), base_dir,
                                  duration_s, step_s)
        accel = ck.field(table, "acceleration", LEADER, "leader")
        return LeaderSpec(kind="profile", profile=profile, acceleration=accel), speed
    if "profile" in table:
        raise ck.fail("leader.profile", "only with leader.kind = 'profile' (a SUMO-driven "
                      "leader follows its car-following model)")
    sensed = LEADER["acceleration"].default
    if table.get("acceleration", sensed) != sensed:
        raise ck.fail("leader.acceleration", f"got {table['acceleration']!r}: a SUMO-driven "
                      "leader's acceleration can only be sensed (use leader.kind = 'profile')")
    model = ck.field(table, "car_following_model", LEADER, "leader")
    raw_params = table.get("car_following_params", {})
    if not isinstance(raw_params, dict):
        raise ck.fail("leader.car_following_params",
                      f"got {raw_params!r}, expected a table of vType attributes")
    try:
        check_car_following_params(model, raw_params)
    except ScenarioError as exc:
        raise ck.fail(f"leader.car_following_params.{exc.key}",
                      str(exc).removeprefix(f"{exc.key}: ")) from exc
    params = {k: ck.number(f"leader.car_following_params.{k}", v) for k, v in raw_params.items()}
    speed = ck.field(table, "initial_speed_mps", LEADER, "leader")
    return LeaderSpec(kind="sumo", profile={}, car_following_model=model,
                      car_following_params=params, initial_speed_mps=speed), speed


def _background(ck: Checker, table: Any, net: NetworkInfo) -> BackgroundTraffic:
    schema = SCHEMA["background"]
    ck.keys("background", table, schema)
    if not net.general_lane_indices():
        raise ck.fail("background", f"network {net.path.name} has no general lanes "
                      "(lanes that refuse custom1) to put background traffic on")
    return BackgroundTraffic(**{name: ck.field(table, name, schema, "background")
                                for name in schema})


def _detectors(ck: Checker, table: Any, net: NetworkInfo) -> DetectorSpec:
    schema = SCHEMA["detectors"]
    ck.keys("detectors", table, schema)
    positions: list[float] = []
    raw = table.get("positions_m", schema["positions_m"].default)
    for key, pos in ck.items("detectors.positions_m", schema["positions_m"], raw):
        if pos > net.length_m:
            raise ck.fail(key, f"got {pos:g} m, beyond the end of the corridor of "
                          f"{net.path.name} ({net.length_m:g} m long)")
        if pos in positions:
            raise ck.fail(key, f"got {pos:g} m twice; expected distinct positions")
        positions.append(pos)
    interval = ck.field(table, "interval_s", schema, "detectors")
    return DetectorSpec(positions_m=tuple(sorted(positions)), interval_s=interval)


def _sumo_args(ck: Checker, value: Any, file: str | None = None) -> tuple[str, ...]:
    args = []
    for key, a in ck.items("sumo_args", SCHEMA["sumo_args"], value):
        option = a.split("=", 1)[0]
        if option in OWNED_SUMO_OPTIONS:
            raise ck.fail(key, f"got {a!r}: the scenario sets this option "
                          f"itself; use {OWNED_SUMO_OPTIONS[option]}")
        args.append(a)
    if args:  # SUMO's own option list: an unknown option or a bad value fails here, at load
        from sumo_platoon.scenario.option_catalog import parse_sumo_args

        parse_sumo_args(args, file=file)
    return tuple(args)


def _check_start(ck: Checker, start_m: float, platoons: list[PlatoonSpec], chained: bool,
                 speed_mps: float | None, net: NetworkInfo) -> None:
    if start_m > net.length_m:
        raise ck.fail("start_position_m", f"got {start_m:g} m, beyond the end of the corridor "
                      f"({net.length_m:g} m)")
    try:
        topo = build_topology([p.params for p in platoons], chained=chained)
    except SumoPlatoonError as exc:  # a combination the topology cannot compile
        raise ck.fail("platoon", str(exc)) from exc
    if speed_mps is None:
        return
    positions = topo.equilibrium_positions_m(start_m, speed_mps)
    tail_rear_m = float(min(positions)) - platoons[-1].params.vehicle.length_m
    if tail_rear_m < 0:
        raise ck.fail(
            "start_position_m",
            f"got {start_m:g} m, but at equilibrium at {speed_mps:g} m/s the platoons stretch "
            f"{start_m - tail_rear_m:g} m behind vehicle 0's front bumper; expected "
            f"start_position_m >= {start_m - tail_rear_m:g} so the last vehicle is on the road",
        )


def scenario_from_dict(raw: dict, *, base_dir: Path | None = None, file: str | None = None,
                       default_name: str = "scenario", check_start: bool = True) -> Scenario:
    """Validate a raw scenario dict (a parsed TOML file, overrides applied) into a Scenario.

    ``check_start`` refuses a start position too close to the corridor's start for the
    platoons at equilibrium (off on the user-sumocfg path, where SUMO inserts the vehicles
    where the user put them)."""
    ck = Checker(file)
    limits.check_tree(raw, None, ck.fail)  # depth and digits, before anything recurses
    ck.keys("", raw, SCHEMA)
    refuse_keys_of_the_other_reader(ck, raw, "toml")
    conventions = ck.field(raw, "conventions", SCHEMA)
    raw = expand_conventions(raw)
    base_dir = base_dir or Path.cwd()
    name = ck.value("name", SCHEMA["name"], raw.get("name", default_name))
    description = ck.field(raw, "description", SCHEMA)
    if "network" not in raw:
        raise ck.fail("network", "missing; expected the path of a .net.xml (relative to the "
                      "scenario file), e.g. network = \"../networks/corridor.net.xml\"")
    network = base_dir / ck.field(raw, "network", SCHEMA)
    route = tuple(ck.field(raw, "route_edges", SCHEMA))
    try:
        net = read_network(network, route)
    except ScenarioError as exc:
        raise ck.fail(exc.key, str(exc)) from exc
    cav_lane = net.cav_lane_index
    if "cav_lane_index" in raw:
        cav_lane = ck.field(raw, "cav_lane_index", SCHEMA)
        if not net.lane_allows_cav(cav_lane):
            raise ck.fail("cav_lane_index", f"got {cav_lane}: lane {cav_lane} of "
                          f"{net.path.name} does not allow vClass custom1 on every corridor edge")
    elif cav_lane is None:
        raise ck.fail("network", f"{net.path.name} has no lane reserved for CAVs (a lane whose "
                      "allow is exactly custom1 on every corridor edge); set cav_lane_index")
    step_s = ck.field(raw, "step_s", SCHEMA)
    duration_s = ck.field(raw, "duration_s", SCHEMA)
    limits.check_steps(duration_s, step_s, fail=ck.fail)
    interpolate = ck.field(raw, "interpolate_delays", SCHEMA)
    chained = ck.field(raw, "chained", SCHEMA)
    if isinstance(raw.get("platoon"), dict):
        raise ck.fail("platoon", "got a single [platoon] table; write [[platoon]] (an array of "
                      "tables, one per platoon)")
    tables = ck.array("platoon", raw.get("platoon", []))
    if not tables:
        raise ck.fail("platoon", "no [[platoon]] table; expected at least one platoon")
    limits.check_at_most("platoon", len(tables), limits.MAX_PLATOONS, "MAX_PLATOONS", ck.fail,
                         what="[[platoon]] tables")
    platoons = [platoon_spec(ck, f"platoon[{k}]", t, step_s, interpolate)
                for k, t in enumerate(tables)]
    _check_vehicles(ck, platoons, chained)
    lag_method = ck.field(raw, "lag_method", SCHEMA)
    _check_lag(ck, platoons, step_s, lag_method)
    leader, speed = _leader(ck, raw.get("leader", {}), base_dir, duration_s, step_s)
    comm = comm_from_table(ck, raw.get("comm"), step_s)
    leaders = 1 if chained else len(platoons)
    check_delay_buffers(ck, [p.params for p in platoons], step_s, comm,
                        sum(p.params.size for p in platoons) + leaders)
    start_m = ck.field(raw, "start_position_m", SCHEMA)
    _check_start(ck, start_m, platoons, chained, speed if check_start else None, net)
    background = _background(ck, raw["background"], net) if "background" in raw else None
    return Scenario(
        name=name,
        source=Path(file) if file else None,
        network=network.resolve(),
        cav_lane_index=cav_lane,
        route_edges=net.edge_ids,
        platoons=tuple(platoons),
        chained=chained,
        leader=leader,
        background=background,
        step_s=step_s,
        duration_s=duration_s,
        start_position_m=start_m,
        lag_method=lag_method,
        step_method=ck.field(raw, "step_method", SCHEMA),
        detectors=_detectors(ck, raw.get("detectors", {}), net),
        outputs=outputs_spec(ck, raw.get("outputs", {})),
        sumo_args=_sumo_args(ck, raw.get("sumo_args", []), file),
        seed=ck.field(raw, "seed", SCHEMA),
        interpolate_delays=interpolate,
        description=description,
        formation_interval_s=ck.field(raw, "formation_interval_s", SCHEMA),
        conventions=conventions,
        comm=comm,
    )


def _check_vehicles(ck: Checker, platoons: list[PlatoonSpec], chained: bool) -> None:
    """Every vehicle the scenario makes, before the topology allocates for them."""
    leaders = 1 if chained else len(platoons)
    total = sum(p.params.size for p in platoons) + leaders
    key = "platoon" if len(platoons) > 1 else "platoon[0].n"
    limits.check_at_most(key, total, limits.MAX_VEHICLES, "MAX_VEHICLES", ck.fail,
                         what=f"vehicles in {len(platoons)} platoon(s), vehicle 0 included")


def _check_lag(ck: Checker, platoons: list[PlatoonSpec], step_s: float, lag_method: str) -> None:
    """The discrete lag must be stable on this step (forward Euler needs step <= phi): found
    here rather than once SUMO has started and a run folder was made."""
    for k, spec in enumerate(platoons):
        try:
            lag_factor(spec.params.vehicle.actuation_lag_s, step_s, lag_method)  # type: ignore[arg-type]
        except ParameterError as exc:
            raise ck.fail(
                f"platoon[{k}].vehicle.actuation_lag_s",
                f"lag_method {lag_method!r}, step_s = {step_s:g} s, phi = "
                f"{spec.params.vehicle.actuation_lag_s:g} s: {exc}") from exc


def read_toml(path: Path, kind: str = "scenario file") -> dict:
    """The TOML table of ``path``; ``kind`` says in the messages what the file is for."""
    def fail(key: str | None, message: str) -> ScenarioError:
        return ScenarioError(message, file=str(path), key=key)

    try:
        data = limits.read_bounded(path, limits.MAX_TEXT_FILE_BYTES, "MAX_TEXT_FILE_BYTES")
        text = data.decode("utf-8")
    except OSError as exc:
        raise ScenarioError(f"cannot read the {kind} ({exc.strerror})", file=str(path)) from exc
    except UnicodeDecodeError as exc:
        raise ScenarioError(f"not UTF-8 text ({exc.reason})", file=str(path)) from exc
    except limits.LimitError as exc:
        raise ScenarioError(f"the {kind} is {str(exc).removeprefix(f'{path}: ')}",
                            file=str(path)) from exc
    try:
        # integers are checked by the key that reads them (a sweep point fails alone)
        return limits.parse_toml_text(text, None, fail, digits=False)
    except tomllib.TOMLDecodeError as exc:
        raise ScenarioError(f"not valid TOML: {exc}", file=str(path)) from exc
