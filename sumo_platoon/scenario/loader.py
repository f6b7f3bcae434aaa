"""Scenario files (TOML) validated into a ``Scenario``; the schema is in docs/scenarios.md.

Every refusal is a ``ScenarioError`` naming the file, the key path (``platoon[1].cs.lam``,
0-based platoon index), the value and what was expected. The keys, types, defaults and
limits are in ``scenario/schema.py``, which the ``--set`` overrides read too; every size is
bounded by a constant of ``sumo_platoon.limits`` before anything of that size is built.
"""

from __future__ import annotations

import dataclasses
import math
import re
import tomllib
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from sumo_platoon import limits
from sumo_platoon.comm.params import COMM_KEYS, CommParams, comm_params_from_dict
from sumo_platoon.conventions import CONVENTION_SETS
from sumo_platoon.conventions import expand as expand_conventions
from sumo_platoon.core.vehicle import lag_factor
from sumo_platoon.errors import ParameterError, ScenarioError, SumoPlatoonError
from sumo_platoon.params import PlatoonParams
from sumo_platoon.presets import PRESETS
from sumo_platoon.scenario.model import (
    BackgroundTraffic,
    DetectorSpec,
    LeaderSpec,
    OutputSpec,
    PlatoonSpec,
    Scenario,
)
from sumo_platoon.scenario.network_info import NetworkInfo, read_network
from sumo_platoon.scenario.schema import (  # noqa: F401 - FREE, PROFILE_NAMES re-exported
    CAR_FOLLOWING_MODELS,
    FREE,
    KEY_OF_PLATOON_FIELD,
    PLATOON_FIELD_OF_KEY,
    PLATOON_SCHEMA,
    PROFILE_NAMES,
    SCHEMA,
    SYSTEMS,
    did_you_mean,
)
from sumo_platoon.scenario.vtype_attributes import check_car_following_params

# SUMO options the scenario sets itself: passing them in sumo_args would contradict it
OWNED_SUMO_OPTIONS = {
    "-n": "network", "--net-file": "network", "--step-length": "step_s",
    "--step-method.ballistic": "step_method", "-e": "duration_s", "--end": "duration_s",
}
DEFAULT_SUMO_LEADER_SPEED_MPS = 30.0
MAX_STEPS = limits.MAX_STEPS  # kept here for callers that read it from the loader
_PLATOON_FIELD_OF_KEY = PLATOON_FIELD_OF_KEY
_KEY_OF_PLATOON_FIELD = KEY_OF_PLATOON_FIELD


def _unquote_hint(value: Any) -> str:
    if isinstance(value, str):
        try:
            float(value)
        except ValueError:
            return ""
        return " (write the number without quotes)"
    return ""


def _type_name(value: Any) -> str:
    return {bool: "boolean", int: "integer", float: "number", str: "string", dict: "table",
            list: "array"}.get(type(value), type(value).__name__)


class Checker:
    """Type and range checks that raise ScenarioError with the file and the key path."""

    def __init__(self, file: str | None):
        self.file = file

    def fail(self, key: str | None, message: str) -> ScenarioError:
        return ScenarioError(message, file=self.file, key=key)

    def keys(self, key: str, table: Any, schema: Mapping[str, Any]) -> dict:
        where = f"in [{key}]" if key else "at the top level"
        if not isinstance(table, dict):
            raise self.fail(key, f"got {limits.show(table)} ({_type_name(table)}), expected a table")
        for k in table:
            if k not in schema:
                raise self.fail(
                    f"{key}.{k}" if key else k,
                    f"unknown key {k!r} {where}{did_you_mean(k, schema)} "
                    f"(known keys: {', '.join(schema)})",
                )
        return table

    def number(self, key: str, value: Any, *, minimum: float | None = None,
               strict: bool = False, maximum: float | None = None) -> float:
        if isinstance(value, bool) or not isinstance(value, int | float):
            raise self.fail(key, f"got {limits.show(value)} ({_type_name(value)}), expected a "
                            f"number{_unquote_hint(value)}")
        if isinstance(value, int):  # before float(), which overflows past 308 digits
            limits.check_integer(key, value, self.fail)
        if not math.isfinite(value):
            raise self.fail(key, f"got {value!r}, expected a finite number")
        if minimum is not None and (value <= minimum if strict else value < minimum):
            raise self.fail(key, f"got {value!r}, expected a number {'>' if strict else '>='} {minimum:g}")
        if maximum is not None and value > maximum:
            raise self.fail(key, f"got {value!r}, expected a number <= {maximum:g}")
        return float(value)

    def integer(self, key: str, value: Any, *, minimum: int | None = None,
                maximum: int | None = None) -> int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise self.fail(key, f"got {limits.show(value)} ({_type_name(value)}), expected a "
                            f"whole number{_unquote_hint(value)}")
        limits.check_integer(key, value, self.fail)
        if minimum is not None and value < minimum:
            raise self.fail(key, f"got {value!r}, expected a whole number >= {minimum}")
        if maximum is not None and value > maximum:
            raise self.fail(key, f"got {value!r}, expected a whole number <= {maximum}")
        return value

    def size(self, key: str, value: Any, limit_name: str, *, minimum: int = 1) -> int:
        """A whole number that sizes something, at most ``limits.<limit_name>``."""
        value = self.integer(key, value, minimum=minimum)
        limits.check_at_most(key, value, limits.LIMITS[limit_name], limit_name, self.fail)
        return value

    def boolean(self, key: str, value: Any) -> bool:
        if not isinstance(value, bool):
            raise self.fail(key, f"got {value!r} ({_type_name(value)}), expected true or false")
        return value

    def string(self, key: str, value: Any, choices: Iterable[str] | None = None) -> str:
        if not isinstance(value, str):
            raise self.fail(key, f"got {value!r} ({_type_name(value)}), expected a string")
        if choices is not None:
            choices = list(choices)
            if value not in choices:
                raise self.fail(
                    key, f"got {value!r}, expected one of {', '.join(choices)}"
                    f"{did_you_mean(value, choices)}"
                )
        elif not value:
            raise self.fail(key, "got an empty string, expected a non-empty string")
        return value

    def array(self, key: str, value: Any) -> list:
        if not isinstance(value, list):
            raise self.fail(key, f"got {value!r} ({_type_name(value)}), expected an array")
        return value


def _params(ck: Checker, key: str, table: Any, base: Any) -> Any:
    """A params dataclass: ``base`` with the table's numbers replaced, ParameterError rewrapped."""
    cls = type(base)
    ck.keys(key, table, {f.name: f for f in dataclasses.fields(cls)})
    values = {k: ck.number(f"{key}.{k}", v) for k, v in table.items()}
    try:
        return dataclasses.replace(base, **values)
    except ParameterError as exc:
        raise _rewrap(ck, key, exc) from exc


_PARAM_ERROR_RE = re.compile(r"^(\w+)\.(\w+) = ")


def _rewrap(ck: Checker, key: str, exc: ParameterError) -> ScenarioError:
    match = _PARAM_ERROR_RE.match(str(exc))
    if match:
        name = _KEY_OF_PLATOON_FIELD.get(match.group(2), match.group(2))
        sub = {"VehicleParams": "vehicle", "DelayParams": "delays", "CTGGains": "ctg",
               "CSGains": "cs"}.get(match.group(1))
        if sub and not key.endswith(f".{sub}"):
            key = f"{key}.{sub}"
        key = f"{key}.{name}"
    return ck.fail(key, str(exc))


@dataclass(frozen=True)
class StepSource:
    """Where a run's step comes from, for the message at a step the laws cannot use:
    ``where`` follows the step's value, ``fix`` says how to choose another (``{step}``
    is the step suggested)."""

    where: str = ""
    fix: str = "--set step_s={step}, or step_s = {step} in the scenario file"


SCENARIO_STEP = StepSource()
# the steps a message suggests, largest first: the first that divides g and is no longer
# than the run's step
_SUGGESTED_STEPS_S = (0.1, 0.05, 0.02, 0.01)


def suggested_step_s(delay_s: float, step_s: float) -> float:
    """The largest of 0.1, 0.05, 0.02, 0.01 s (else the delay itself) that is at most
    ``step_s`` and makes ``delay_s`` a whole number of steps."""
    for s in _SUGGESTED_STEPS_S:
        ratio = delay_s / s
        if s <= step_s + 1e-12 and abs(ratio - round(ratio)) <= 1e-9 * max(1.0, ratio):
            return s
    return delay_s


def _platoon(ck: Checker, key: str, table: Any, step_s: float, interpolate: bool,
             step_source: StepSource = SCENARIO_STEP) -> PlatoonSpec:
    ck.keys(key, table, PLATOON_SCHEMA)
    preset_name = table.get("preset")
    base = None
    if preset_name is not None:
        preset_name = ck.string(f"{key}.preset", preset_name, choices=sorted(PRESETS))
        base = PRESETS[preset_name]
    system = table.get("system")
    if system is None and base is None:
        raise ck.fail(key, "a platoon needs a system (hybrid, ctg, cs) or a preset")
    if system is not None:
        system = ck.string(f"{key}.system", system, choices=SYSTEMS)
        if base is not None and base.system != system:
            raise ck.fail(
                f"{key}.system",
                f"got {system!r}, but preset {preset_name!r} is a {base.system!r} platoon "
                f"(set system to {base.system!r} or drop it, or choose another preset)",
            )
    if base is None:
        base = PlatoonParams(system=system)  # type: ignore[arg-type]
    changes: dict[str, Any] = {
        sub: _params(ck, f"{key}.{sub}", table[sub], getattr(base, sub))
        for sub in ("vehicle", "delays", "ctg", "cs") if sub in table
    }
    if "n" in table:
        changes["size"] = ck.size(f"{key}.n", table["n"], "MAX_PLATOON_SIZE")
    if "r" in table:
        changes["predecessors"] = ck.size(f"{key}.r", table["r"], "MAX_PREDECESSORS")
    if "follower_time_gap_s" in table:
        changes["follower_time_gap_s"] = ck.number(
            f"{key}.follower_time_gap_s", table["follower_time_gap_s"], minimum=0)
    if "cs_leader" in table:
        changes["cs_leader"] = ck.string(f"{key}.cs_leader", table["cs_leader"],
                                         choices=("exogenous", "first"))
    if "exogenous_acceleration_known" in table:
        changes["exogenous_acceleration_known"] = ck.boolean(
            f"{key}.exogenous_acceleration_known", table["exogenous_acceleration_known"])
    try:
        params = dataclasses.replace(base, system=system or base.system, **changes)
    except ParameterError as exc:
        raise _rewrap(ck, key, exc) from exc
    _check_delay_steps(ck, key, params, step_s, interpolate, table, step_source)
    return PlatoonSpec(params=params, preset=preset_name)


def _check_delay_steps(ck: Checker, key: str, params: PlatoonParams, step_s: float,
                       interpolate: bool, table: dict,
                       step_source: StepSource = SCENARIO_STEP) -> None:
    # Every delayed look-up of the compensating laws is at g or sigma_i = (i-1) g, so g is
    # the one delay that must fall on the state history's grid.
    g_s = params.delays.g_s
    steps = g_s / step_s
    if interpolate or abs(steps - round(steps)) <= 1e-9 * max(1.0, steps):
        return
    given = "compensation_delay_s" in table.get("delays", {})
    how = "" if given else (
        f" (g defaults to max(sensor, communication, per-hop delay) = {g_s:g} s)")
    fix = step_source.fix.format(step=f"{suggested_step_s(g_s, step_s):g}")
    raise ck.fail(
        f"{key}.delays.compensation_delay_s",
        f"the compensation delay g = {g_s:g} s is {steps:.4g} steps of {step_s:g} s"
        f"{step_source.where}{how}; the laws look up delayed states on the step grid, so g "
        f"must be a whole number of steps: run at a step that divides it ({fix}), set "
        f"compensation_delay_s to a multiple of the step, or interpolate_delays = true",
    )


def _profile(ck: Checker, table: Any, base_dir: Path | None, duration_s: float,
             step_s: float) -> tuple[dict, float | None]:
    """The profile table, checked by the core if it is there; returns (table, initial speed)."""
    key = "leader.profile"
    if isinstance(table, str):  # shorthand: profile = "sinusoid"
        table = {"name": table}
    if not isinstance(table, dict):
        raise ck.fail(key, f"got {table!r} ({_type_name(table)}), expected a table with a name")
    if "name" not in table:
        raise ck.fail(key, f"a profile needs a name, one of {', '.join(PROFILE_NAMES)}")
    ck.string(f"{key}.name", table["name"], choices=PROFILE_NAMES)
    try:
        from sumo_platoon.core import profiles as core_profiles
    except ImportError:
        return dict(table), None
    known = getattr(core_profiles, "PROFILES", {}).get(table["name"])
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


def _leader(ck: Checker, table: Any, base_dir: Path | None, duration_s: float,
            step_s: float) -> tuple[LeaderSpec, float | None]:
    ck.keys("leader", table, SCHEMA["leader"])
    kind = ck.string("leader.kind", table.get("kind", "profile"), choices=("profile", "sumo"))
    if kind == "profile":
        for k in ("car_following_model", "car_following_params", "initial_speed_mps"):
            if k in table:
                raise ck.fail(f"leader.{k}", "only with leader.kind = 'sumo' (a profile "
                              "leader's speed comes from its profile)")
        profile, speed = _profile(ck, table.get("profile", {"name": "scenario2"}), base_dir,
                                  duration_s, step_s)
        accel = ck.string("leader.acceleration", table.get("acceleration", "sensed"),
                          choices=("sensed", "profile"))
        return LeaderSpec(kind="profile", profile=profile, acceleration=accel), speed  # type: ignore[arg-type]
    if "profile" in table:
        raise ck.fail("leader.profile", "only with leader.kind = 'profile' (a SUMO-driven "
                      "leader follows its car-following model)")
    if table.get("acceleration", "sensed") != "sensed":
        raise ck.fail("leader.acceleration", f"got {table['acceleration']!r}: a SUMO-driven "
                      "leader's acceleration can only be sensed (use leader.kind = 'profile')")
    model = ck.string("leader.car_following_model", table.get("car_following_model", "IDM"),
                      choices=CAR_FOLLOWING_MODELS)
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
    speed = ck.number("leader.initial_speed_mps",
                      table.get("initial_speed_mps", DEFAULT_SUMO_LEADER_SPEED_MPS), minimum=0)
    limits.check_at_most("leader.initial_speed_mps", speed, limits.MAX_LEADER_SPEED_MPS,
                         "MAX_LEADER_SPEED_MPS", ck.fail,
                         why="the CAV vTypes' maxSpeed: SUMO would cap the followers there")
    return LeaderSpec(kind="sumo", profile={}, car_following_model=model,
                      car_following_params=params, initial_speed_mps=speed), speed


def _background(ck: Checker, table: Any, net: NetworkInfo) -> BackgroundTraffic:
    ck.keys("background", table, SCHEMA["background"])
    if not net.general_lane_indices():
        raise ck.fail("background", f"network {net.path.name} has no general lanes "
                      "(lanes that refuse custom1) to put background traffic on")
    d = BackgroundTraffic()
    return BackgroundTraffic(
        vehicles_per_hour_per_lane=ck.number(
            "background.vehicles_per_hour_per_lane",
            table.get("vehicles_per_hour_per_lane", d.vehicles_per_hour_per_lane), minimum=0),
        speed_mps=ck.number("background.speed_mps", table.get("speed_mps", d.speed_mps),
                            minimum=0, strict=True),
        car_following_model=ck.string(
            "background.car_following_model",
            table.get("car_following_model", d.car_following_model), choices=CAR_FOLLOWING_MODELS),
    )


def _detectors(ck: Checker, table: Any, net: NetworkInfo) -> DetectorSpec:
    ck.keys("detectors", table, SCHEMA["detectors"])
    d = DetectorSpec()
    raw = ck.array("detectors.positions_m", table.get("positions_m", list(d.positions_m)))
    limits.check_at_most("detectors.positions_m", len(raw), limits.MAX_DETECTORS,
                         "MAX_DETECTORS", ck.fail, what="positions")
    positions = []
    for k, v in enumerate(raw):
        key = f"detectors.positions_m[{k}]"
        pos = ck.number(key, v, minimum=0)
        if pos > net.length_m:
            raise ck.fail(key, f"got {pos:g} m, beyond the end of the corridor of "
                          f"{net.path.name} ({net.length_m:g} m long)")
        if pos in positions:
            raise ck.fail(key, f"got {pos:g} m twice; expected distinct positions")
        positions.append(pos)
    interval = ck.number("detectors.interval_s", table.get("interval_s", d.interval_s),
                         minimum=0, strict=True)
    return DetectorSpec(positions_m=tuple(sorted(positions)), interval_s=interval)


def _outputs(ck: Checker, table: Any) -> OutputSpec:
    ck.keys("outputs", table, SCHEMA["outputs"])
    d = OutputSpec()
    return OutputSpec(
        fcd=ck.boolean("outputs.fcd", table.get("fcd", d.fcd)),
        fcd_format=ck.string("outputs.fcd_format", table.get("fcd_format", d.fcd_format),  # type: ignore[arg-type]
                             choices=("parquet", "xml")),
        ssm=ck.boolean("outputs.ssm", table.get("ssm", d.ssm)),
        precision=ck.integer("outputs.precision", table.get("precision", d.precision),
                             minimum=1, maximum=12),
        engine_log=ck.boolean("outputs.engine_log", table.get("engine_log", d.engine_log)),
    )


_COMM_ERROR_RE = re.compile(r"CommParams\.(\w+) = ")


def comm_from_table(ck: Checker, table: Any, step_s: float,
                    step_source: StepSource = SCENARIO_STEP) -> CommParams | None:
    """The ``[comm]`` table as ``CommParams`` (None without one), checked against the step.

    A table that gives ``loss_probability`` but no ``loss_model`` means independent loss
    (so ``--set comm.loss_probability=0.1`` alone turns it on). The link model's own errors
    (``comm_params_from_dict``, ``CommParams.steps``) come back as ScenarioErrors naming
    ``comm.<key>``."""
    if table is None:
        return None
    ck.keys("comm", table, SCHEMA["comm"])
    table = dict(table)
    if "loss_model" not in table and table.get("loss_probability", 0) not in (0, 0.0, "none"):
        table["loss_model"] = "bernoulli"
    if "seed" in table:
        ck.integer("comm.seed", table["seed"], minimum=0)
    try:
        params = comm_params_from_dict(table)
        params.steps(step_s)
    except ParameterError as exc:
        match = _COMM_ERROR_RE.search(str(exc))
        key = f"comm.{match.group(1)}" if match and match.group(1) in COMM_KEYS else "comm"
        message = str(exc).removeprefix("[comm]: ")
        if key == "comm.beacon_period_s" and "whole number" in message:  # between two steps
            step = suggested_step_s(float(table["beacon_period_s"]), step_s)
            message += (f"; the run's step is {step_s:g} s{step_source.where}: run at a step "
                        f"that divides it ({step_source.fix.format(step=f'{step:g}')})")
        raise ck.fail(key, message) from exc
    return params


def _sumo_args(ck: Checker, value: Any, file: str | None = None) -> tuple[str, ...]:
    args = ck.array("sumo_args", value)
    for k, a in enumerate(args):
        ck.string(f"sumo_args[{k}]", a)
        option = a.split("=", 1)[0]
        if option in OWNED_SUMO_OPTIONS:
            raise ck.fail(f"sumo_args[{k}]", f"got {a!r}: the scenario sets this option "
                          f"itself; use {OWNED_SUMO_OPTIONS[option]}")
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
        from sumo_platoon.core.topology import build_topology
    except ImportError:
        return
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
    conventions = ck.string("conventions", raw.get("conventions", "default"),
                            choices=CONVENTION_SETS)
    raw = expand_conventions(raw)
    base_dir = base_dir or Path.cwd()
    d = Scenario(name="", source=None, network=Path())
    name = ck.string("name", raw.get("name", default_name))
    description = ck.string("description", raw["description"]) if "description" in raw else ""
    if "network" not in raw:
        raise ck.fail("network", "missing; expected the path of a .net.xml (relative to the "
                      "scenario file), e.g. network = \"../networks/corridor.net.xml\"")
    network = base_dir / ck.string("network", raw["network"])
    route = tuple(ck.string(f"route_edges[{k}]", e)
                  for k, e in enumerate(ck.array("route_edges", raw.get("route_edges", []))))
    try:
        net = read_network(network, route)
    except ScenarioError as exc:
        raise ck.fail(exc.key, str(exc)) from exc
    cav_lane = net.cav_lane_index
    if "cav_lane_index" in raw:
        cav_lane = ck.integer("cav_lane_index", raw["cav_lane_index"], minimum=0)
        if not net.lane_allows_cav(cav_lane):
            raise ck.fail("cav_lane_index", f"got {cav_lane}: lane {cav_lane} of "
                          f"{net.path.name} does not allow vClass custom1 on every corridor edge")
    elif cav_lane is None:
        raise ck.fail("network", f"{net.path.name} has no lane reserved for CAVs (a lane whose "
                      "allow is exactly custom1 on every corridor edge); set cav_lane_index")
    step_s = ck.number("step_s", raw.get("step_s", d.step_s), minimum=0, strict=True,
                       maximum=limits.MAX_STEP_S)
    duration_s = ck.number("duration_s", raw.get("duration_s", d.duration_s), minimum=0, strict=True)
    limits.check_steps(duration_s, step_s, fail=ck.fail)
    interpolate = ck.boolean("interpolate_delays", raw.get("interpolate_delays", False))
    chained = ck.boolean("chained", raw.get("chained", d.chained))
    if isinstance(raw.get("platoon"), dict):
        raise ck.fail("platoon", "got a single [platoon] table; write [[platoon]] (an array of "
                      "tables, one per platoon)")
    tables = ck.array("platoon", raw.get("platoon", []))
    if not tables:
        raise ck.fail("platoon", "no [[platoon]] table; expected at least one platoon")
    limits.check_at_most("platoon", len(tables), limits.MAX_PLATOONS, "MAX_PLATOONS", ck.fail,
                         what="[[platoon]] tables")
    platoons = [_platoon(ck, f"platoon[{k}]", t, step_s, interpolate) for k, t in enumerate(tables)]
    _check_vehicles(ck, platoons, chained)
    lag_method = ck.string("lag_method", raw.get("lag_method", d.lag_method), choices=("zoh", "euler"))
    _check_lag(ck, platoons, step_s, lag_method)
    leader, speed = _leader(ck, raw.get("leader", {}), base_dir, duration_s, step_s)
    comm = comm_from_table(ck, raw.get("comm"), step_s)
    leaders = 1 if chained else len(platoons)
    check_delay_buffers(ck, [p.params for p in platoons], step_s, comm,
                        sum(p.params.size for p in platoons) + leaders)
    start_m = ck.number("start_position_m", raw.get("start_position_m", d.start_position_m),
                        minimum=0)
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
        lag_method=lag_method,  # type: ignore[arg-type]
        step_method=ck.string("step_method", raw.get("step_method", d.step_method),  # type: ignore[arg-type]
                              choices=("ballistic", "euler")),
        detectors=_detectors(ck, raw.get("detectors", {}), net),
        outputs=_outputs(ck, raw.get("outputs", {})),
        sumo_args=_sumo_args(ck, raw.get("sumo_args", []), file),
        seed=ck.integer("seed", raw["seed"], minimum=0, maximum=2**31 - 1) if "seed" in raw else None,
        interpolate_delays=interpolate,
        description=description,
        formation_interval_s=(None if raw.get("formation_interval_s") is None else
                              ck.number("formation_interval_s", raw["formation_interval_s"],
                                        minimum=0)),
        conventions=conventions,
        comm=comm,
    )


FLEET_START_CAPACITY = 64  # core/fleet.py: the slots its history holds before it grows


def check_delay_buffers(ck: Checker, params: list, step_s: float, comm: CommParams | None,
                        vehicles: int) -> None:
    """The state history (every vehicle for the longest delayed look-up, n * g, plus the
    link's timeout) and the link ring (every link for its latency) within
    ``limits.MAX_HISTORY_CELLS``, before either is allocated. The history is not cut to the
    run's length: a look-up older than t = 0 reads the steady state extrapolated back."""
    slots = max(FLEET_START_CAPACITY, int(vehicles))
    worst_s, worst = max(((max(p.size, p.predecessors) * p.delays.g_s, k)
                          for k, p in enumerate(params)), default=(0.0, 0))
    steps = math.ceil(worst_s / step_s - 1e-9) + 2
    extra = 0
    if comm is not None:
        link = comm.steps(step_s)
        extra = link.timeout + 2
        limits.check_history(2 * slots, link.latency_max + 1, "comm.latency_max_s", ck.fail,
                             what="the link model's ring of messages in flight", unit="links")
    key = ("comm.timeout_s" if extra > steps else
           f"platoon[{worst}].delays.compensation_delay_s")
    limits.check_history(slots, steps + extra, key, ck.fail,
                         what=f"the state history (look-ups of up to {worst_s:g} s"
                              + (f" plus the link's timeout, {comm.timeout_s:g} s" if comm else "")
                              + ")")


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
