"""The scenario schema: every key, its type, default, unit, allowed values and limit.

One module that the loader (validation), the overrides (``--set``, sweeps, stability), the
sumocfg reader (``<param key="platoon.*">``) and docs/scenarios.md (the generated key table)
read, and that imports none of them: it used to live in the loader, which made loader,
overrides and sumocfg import one another.

A table is a dict of ``name -> Key | table | [table] | FREE``: ``[table]`` is an array of
tables (``[[platoon]]``), ``FREE`` a table whose keys the schema does not fix (a profile's
parameters, a SUMO vType's attributes). Defaults are read from the dataclasses that hold
them (``scenario.model``, ``params``), so they are written once.
"""

from __future__ import annotations

import dataclasses
import difflib
from collections.abc import Iterable, Iterator, Mapping
from dataclasses import dataclass
from typing import Any, get_args

from sumo_platoon import limits
from sumo_platoon.comm.params import LOSS_MODELS, CommParams
from sumo_platoon.conventions import CONVENTION_SETS
from sumo_platoon.core.profiles import PROFILES
from sumo_platoon.params import (
    SYSTEMS,
    CSGains,
    CsLeader,
    CTGGains,
    DelayParams,
    PlatoonParams,
    VehicleParams,
)
from sumo_platoon.presets import PRESETS
from sumo_platoon.scenario.model import (
    BackgroundTraffic,
    DetectorSpec,
    LeaderSpec,
    OutputSpec,
    Scenario,
)

FREE = "free table"  # a table whose keys the schema does not fix (profile, vType attributes)
PROFILE_NAMES = tuple(PROFILES)  # the leader profiles core/profiles.py builds
# SUMO 1.28 car-following models (carFollowModel attribute of a vType)
CAR_FOLLOWING_MODELS = (
    "Krauss", "KraussOrig1", "KraussPS", "KraussX", "EIDM", "IDM", "IDMM", "Kerner", "BKerner",
    "W99", "Wiedemann", "SmartSK", "Daniel1", "PWagner2009", "PWagner2010", "Rail", "ACC",
    "CACC", "CC",
)
TYPES = ("str", "int", "float", "bool", "list[str]", "list[float]")
_UNITS = (("_mps2", "m/s^2"), ("_mps", "m/s"), ("_per_hour_per_lane", "veh/h/lane"),
          ("_s", "s"), ("_m", "m"))


# How a value past a key's ``maximum`` is refused: "value" by the key's own check ("expected
# a number <= 10"); "size" by limits.check_at_most, which names the constant (a count that
# sizes something; of an array, its length); "owner" by the dataclass that holds it
# (limits.check_bounded in params and CommParams, so Python callers are bounded too)
BOUNDS = ("value", "size", "owner")


@dataclass(frozen=True)
class Key:
    """One leaf of the schema, the one declaration of its type, bounds and choices, which
    the loader's checks (``scenario/checks.py``) walk. ``default`` None: no fixed default
    (required, or derived from other keys: ``doc`` says how); ``maximum`` names a constant
    of sumo_platoon.limits. Of an array, ``minimum`` bounds each item, ``maximum`` the
    length."""

    type: str
    default: Any = None
    unit: str = ""
    choices: tuple[str, ...] = ()
    minimum: float | None = None
    strict: bool = False  # minimum excluded (> rather than >=)
    maximum: str | None = None  # the name of a limits.MAX_* constant
    bound: str = "value"  # how ``maximum`` is enforced, one of BOUNDS
    # "size": what the value counts and why the limit is there, for its message
    what: str = ""
    why: str = ""
    nullable: bool = False  # None (from Python; TOML has no null) means unset
    doc: str = ""

    def __post_init__(self) -> None:
        if self.type not in TYPES:
            raise ValueError(f"Key.type = {self.type!r}: expected one of {', '.join(TYPES)}")
        if self.maximum is not None and self.maximum not in limits.LIMITS:
            raise ValueError(f"Key.maximum = {self.maximum!r}: not a constant of limits")
        if self.bound not in BOUNDS:
            raise ValueError(f"Key.bound = {self.bound!r}: expected one of {', '.join(BOUNDS)}")
        if self.bound == "size" and self.maximum is None:
            raise ValueError("Key.bound = 'size' needs a maximum")
        if self.type.startswith("list") and self.maximum is not None and self.bound != "size":
            raise ValueError("an array's maximum is its length: Key.bound must be 'size'")

    @property
    def limit(self) -> float | None:
        return None if self.maximum is None else limits.LIMITS[self.maximum]


def unit_of(name: str) -> str:
    """The unit a name's suffix says (``_mps2``, ``_s``...); none for a gain ``k_s``, whose
    suffix names the state it weighs, not a unit."""
    if name.startswith("k_"):
        return ""
    return next((unit for suffix, unit in _UNITS if name.endswith(suffix)), "")


def _default(cls: type, name: str) -> Any:
    f = {f.name: f for f in dataclasses.fields(cls)}[name]
    if f.default is not dataclasses.MISSING:
        return f.default
    if f.default_factory is not dataclasses.MISSING:
        return f.default_factory()
    return None


def _fields(cls: type) -> dict[str, Key]:
    """The float fields of a params dataclass, each with its default, unit and limit (the
    dataclass refuses a value beyond it: ``limits.bound_of``)."""
    return {f.name: Key("float", _default(cls, f.name), unit_of(f.name),
                        maximum=limits.bound_of(f.name), bound="owner")
            for f in dataclasses.fields(cls)}


def _scenario(name: str, type_: str, **kw: Any) -> Key:
    default = _default(Scenario, name)
    if isinstance(default, tuple):
        default = list(default)
    return Key(type_, kw.pop("default", default), unit_of(name), **kw)


def _of(cls: type, name: str, type_: str, **kw: Any) -> Key:
    default = _default(cls, name)
    if isinstance(default, tuple):
        default = list(default)
    return Key(type_, default, unit_of(name), **kw)


PLATOON_SCHEMA: dict[str, Any] = {
    "system": Key("str", None, choices=SYSTEMS, doc="the preset's; required without a preset"),
    "n": Key("int", _default(PlatoonParams, "size"), minimum=1, maximum="MAX_PLATOON_SIZE",
             bound="size", doc="members 1..n; the preset's if it has one"),
    "r": Key("int", _default(PlatoonParams, "predecessors"), minimum=1,
             maximum="MAX_PREDECESSORS", bound="size",
             doc="2 for hybrid and CS; at most n for CTG"),
    "preset": Key("str", None, choices=tuple(sorted(PRESETS))),
    "follower_time_gap_s": Key("float", None, "s", minimum=0, maximum="MAX_TIME_CONSTANT_S",
                               bound="owner", doc="h_follower; the CTG time gap h if not set"),
    # PlatoonParams checks its own (params.CsLeader): a choice is a law the fleet runs
    "cs_leader": Key("str", _default(PlatoonParams, "cs_leader"), choices=get_args(CsLeader)),
    "exogenous_acceleration_known": Key("bool", True),
    "vehicle": _fields(VehicleParams), "delays": _fields(DelayParams),
    "ctg": _fields(CTGGains), "cs": _fields(CSGains),
}
SCHEMA: dict[str, Any] = {
    "name": Key("str", None, doc="the file's stem"),
    "description": Key("str", ""),
    "network": Key("str", None, doc="required: the .net.xml, relative to the scenario file"),
    "route_edges": _scenario("route_edges", "list[str]", doc="empty: the traced corridor"),
    "cav_lane_index": Key("int", None, minimum=0, doc="the network's custom1-only lane"),
    "platoon": [PLATOON_SCHEMA],
    "chained": _scenario("chained", "bool"),
    "leader": {
        "kind": _of(LeaderSpec, "kind", "str", choices=("profile", "sumo")),
        "profile": FREE,
        "car_following_model": _of(LeaderSpec, "car_following_model", "str",
                                   choices=CAR_FOLLOWING_MODELS),
        "car_following_params": FREE,
        "initial_speed_mps": Key("float", 30.0, "m/s", minimum=0,
                                 maximum="MAX_LEADER_SPEED_MPS", bound="size",
                                 why="the CAV vTypes' maxSpeed: SUMO would cap the followers "
                                     "there", doc="kind sumo"),
        "acceleration": _of(LeaderSpec, "acceleration", "str", choices=("sensed", "profile"),
                            doc="kind profile: vehicle 0's acceleration as the laws receive it"),
    },
    "background": {
        "vehicles_per_hour_per_lane": _of(BackgroundTraffic, "vehicles_per_hour_per_lane",
                                          "float", minimum=0),
        "speed_mps": _of(BackgroundTraffic, "speed_mps", "float", minimum=0, strict=True),
        "car_following_model": _of(BackgroundTraffic, "car_following_model", "str",
                                   choices=CAR_FOLLOWING_MODELS),
    },
    "step_s": _scenario("step_s", "float", minimum=0, strict=True, maximum="MAX_STEP_S"),
    "duration_s": _scenario("duration_s", "float", minimum=0, strict=True,
                            doc="at most MAX_STEPS steps of step_s"),
    "start_position_m": _scenario("start_position_m", "float", minimum=0),
    "lag_method": _scenario("lag_method", "str", choices=("zoh", "euler")),
    "step_method": _scenario("step_method", "str", choices=("ballistic", "euler")),
    "interpolate_delays": _scenario("interpolate_delays", "bool"),
    # platoons formed on the road (a user's .sumocfg; the corridor inserts them in formation)
    "formation_interval_s": _scenario("formation_interval_s", "float", minimum=0, nullable=True,
                                      doc="leaders asked this often; unset: every step (1 s on the corridor)"),
    "control_lanes": _scenario("control_lanes", "list[str]",
                               doc="lane or edge ids where CAVs are controlled; unset: all"),
    "formation_range_m": _scenario("formation_range_m", "float", minimum=0, strict=True,
                                   doc="how far a CAV looks for the vehicle ahead"),
    "free_road": _scenario("free_road", "str", choices=("cruise", "sumo"),
                           doc="a head with nothing ahead in range: cruise, or SUMO's model"),
    "lane_change_mode": _scenario("lane_change_mode", "int", minimum=0, nullable=True,
                                  doc="of controlled CAVs; unset: 513 (strategic only)"),
    "speed_mode": _scenario("speed_mode", "int", minimum=0, nullable=True,
                            doc="of controlled CAVs; unset: 25 (SUMO's safe speed, right of "
                                "way, red lights); 32: every SUMO check off"),
    "catch_up_speed_factor": _scenario("catch_up_speed_factor", "float", minimum=1.0,
                                       maximum="MAX_CATCH_UP_SPEED_FACTOR",
                                       doc="a follower may exceed its limit x speedFactor "
                                           "so much to close up; unset: 1.0 (never)"),
    "detectors": {"positions_m": _of(DetectorSpec, "positions_m", "list[float]", minimum=0,
                                     maximum="MAX_DETECTORS", bound="size", what="positions"),
                  "interval_s": _of(DetectorSpec, "interval_s", "float", minimum=0,
                                    strict=True)},
    "outputs": {
        "fcd": _of(OutputSpec, "fcd", "bool"),
        "fcd_format": _of(OutputSpec, "fcd_format", "str", choices=("parquet", "xml")),
        "ssm": _of(OutputSpec, "ssm", "bool"),
        "precision": _of(OutputSpec, "precision", "int", minimum=1,
                         maximum="MAX_OUTPUT_PRECISION"),
        "engine_log": _of(OutputSpec, "engine_log", "bool"),
    },
    "sumo_args": _scenario("sumo_args", "list[str]"),
    "seed": _scenario("seed", "int", minimum=0, maximum="MAX_SEED",
                      doc="SUMO's --seed; unset: the sumocfg's or sumo_args' seed, else 42"),
    "conventions": Key("str", "default", choices=tuple(CONVENTION_SETS),
                       doc="a convention set of sumo_platoon/conventions.py"),
    # the V2V link model (docs/communication.md); no [comm] table: every message arrives
    # after its planned delay and no vehicle ever degrades (the paper's assumption)
    "comm": {},  # filled below from CommParams
}


def _comm_key(f: dataclasses.Field) -> Key:
    if f.name == "loss_model":
        return Key("str", f.default, choices=LOSS_MODELS,
                   doc="a [comm] table without it: bernoulli if loss_probability > 0")
    if f.name == "seed":
        return Key("int", f.default, minimum=0, doc="the link model's random stream")
    doc = 'unset or "none": see docs/communication.md' if f.default is None else ""
    return Key("float", f.default, unit_of(f.name), maximum=limits.bound_of(f.name),
               bound="owner", doc=doc)


SCHEMA["comm"] = {f.name: _comm_key(f) for f in dataclasses.fields(CommParams)}

# The top-level keys only one reader takes, and what the other does instead; the other
# refuses them, since accepting them would run something else than the input says. A
# scenario file's corridor inserts its platoons in formation and keeps the paper's model
# (sumo/plan.py compile_corridor); a user's .sumocfg brings its own network, demand and
# vehicles.
READERS = {"toml": "a scenario file (whose corridor the project builds)",
           "sumocfg": "a user's .sumocfg (where CAVs form platoons on the road)"}
ONLY_IN: dict[str, tuple[str, str]] = {
    "control_lanes": ("sumocfg", "the corridor's CAVs are the engine's on their whole route"),
    "formation_range_m": ("sumocfg", "the corridor's range follows its platoons' equilibrium "
                                     "gaps (150 m or twice the widest)"),
    "free_road": ("sumocfg", "every head of the corridor has a vehicle ahead in range (its "
                             "vehicle 0 or the platoon in front)"),
    "lane_change_mode": ("sumocfg", "the corridor's CAVs keep their lane (mode 0)"),
    "speed_mode": ("sumocfg", "the corridor's CAVs run the paper's laws unchecked (speed "
                              "mode 32)"),
    "catch_up_speed_factor": ("sumocfg", "the corridor keeps the paper's model, which no "
                                         "speed limit saturates"),
    "network": ("toml", "the configuration's net-file is the network"),
    "route_edges": ("toml", "each vehicle drives its own route"),
    "cav_lane_index": ("toml", "CAVs are the vehicles whose vType declares platoon.*; "
                               "control_lanes says where the engine drives them"),
    "chained": ("toml", "each platoon formed on the road is checked behind its own leader"),
    "start_position_m": ("toml", "SUMO inserts the vehicles where the demand puts them"),
    "leader": ("toml", "a platoon's leader is a vehicle of the demand "
                       "(<param key=\"platoon.role\" value=\"leader\"/>), driven by SUMO"),
    "background": ("toml", "the demand of the route files is the traffic"),
    "description": ("toml", "the reader writes its own (whether the configuration has an end)"),
    "conventions": ("toml", "the convention sets are choices of the paper's corridor runs"),
}
# TOML key -> PlatoonParams field, where they differ
PLATOON_FIELD_OF_KEY = {"n": "size", "r": "predecessors"}
KEY_OF_PLATOON_FIELD = {v: k for k, v in PLATOON_FIELD_OF_KEY.items()}
# the params dataclass behind each sub-table of a platoon
PLATOON_TABLES = {"vehicle": VehicleParams, "delays": DelayParams, "ctg": CTGGains, "cs": CSGains}


def did_you_mean(word: str, candidates: Iterable[str]) -> str:
    close = difflib.get_close_matches(str(word), list(candidates), n=1, cutoff=0.6)
    return f"; did you mean {close[0]!r}?" if close else ""


def is_table(node: Any) -> bool:
    return isinstance(node, dict)


def is_array_of_tables(node: Any) -> bool:
    return isinstance(node, list)


def leaves(table: Mapping[str, Any] = SCHEMA, prefix: str = "") -> Iterator[tuple[str, Any]]:
    """``(dotted key, Key or FREE)`` of every leaf, in schema order (``platoon.cs.lam``)."""
    for name, node in table.items():
        dotted = f"{prefix}.{name}" if prefix else name
        if is_array_of_tables(node):
            yield from leaves(node[0], dotted)
        elif is_table(node):
            yield from leaves(node, dotted)
        else:
            yield dotted, node


def _type_text(key: Key) -> str:
    words = {"str": "string", "int": "integer", "float": "number", "bool": "boolean",
             "list[str]": "array of strings", "list[float]": "array of numbers"}
    return words[key.type]


def _value_text(value: Any) -> str:
    if value is None:
        return ""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, str):
        return f'"{value}"'
    return f"{value!r}" if not isinstance(value, float) else f"{value:g}"


def _only_text(dotted: str) -> str:
    only = ONLY_IN.get(dotted.split(".")[0])
    if only is None:
        return ""
    return "; a scenario file only" if only[0] == "toml" else "; a user's .sumocfg only"


def markdown_table() -> str:
    """The key reference of docs/scenarios.md (its test regenerates and compares it)."""
    rows = ["| key | type | default | unit | allowed | limit |", "|---|---|---|---|---|---|"]
    for dotted, key in leaves():
        if key == FREE:
            rows.append(f"| `{dotted}` | table | {_only_text(dotted).removeprefix('; ')} | | "
                        "any keys (see below) | |")
            continue
        allowed = ", ".join(f"`{c}`" for c in key.choices)
        if key.minimum is not None:
            allowed = allowed or f"{'>' if key.strict else '>='} {key.minimum:g}"
        default = _value_text(key.default) or key.doc
        if key.doc and _value_text(key.default):
            default += f" ({key.doc})"
        default += _only_text(dotted)
        limit = ""
        if key.maximum:
            shown = f"{key.limit:,}" if isinstance(key.limit, int) else f"{key.limit:,g}"
            limit = f"{key.maximum} = {shown}"
        cells = [f"`{dotted}`", _type_text(key), default, key.unit, allowed, limit]
        rows.append("| " + " | ".join(c.replace("|", "\\|") for c in cells) + " |")
    return "\n".join(rows)
