"""A user's own SUMO scenario: platoons declared by ``<param>`` entries on vTypes or vehicles.

``sumo-platoon run their.sumocfg`` reads the configuration's net-file, route-files and
additional-files, finds every ``<vehicle>`` whose vType or own ``<param>`` entries carry
``platoon.*`` keys (a vehicle's entry overrides its vType's), and forms platoons:

- ``platoon.id`` names the platoon (default ``"0"``); ``platoon.role`` is ``leader`` (the
  platoon's exogenous vehicle 0: SUMO drives it, the platoon only senses it) or ``member``
  (the default: driven by the project's laws).
- Platoon parameters use the scenario file's platoon keys with a ``platoon.`` prefix:
  ``platoon.system``, ``platoon.preset``, ``platoon.r``, ``platoon.follower_time_gap_s``,
  ``platoon.cs_leader``, ``platoon.exogenous_acceleration_known``, and the tables as dotted
  keys (``platoon.ctg.k_s``, ``platoon.cs.lam``, ``platoon.delays.compensation_delay_s``,
  ``platoon.vehicle.actuation_lag_s``, ...). The size n is the number of members.
- Order is lane order: declared vehicles sorted by departPos from the front. Platoons are
  numbered 0.. from the front; members 1..n likewise. Every platoon has its own leader
  (``chained = false``), or only the front one has (``chained = true``: a later platoon's
  vehicle 0 is the tail of the platoon ahead).

The result is a Scenario with ``sumocfg`` and ``vehicle_map`` set; ``--set`` overrides
apply to it as to a scenario file (``platoon.cs.lam=0.3``, ``detectors.positions_m=[800]``).
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

from lxml import etree

from sumo_platoon.errors import ScenarioError
from sumo_platoon.scenario.checks import (
    Checker,
    StepSource,
    check_delay_buffers,
    comm_from_table,
    outputs_spec,
    platoon_spec,
    refuse_keys_of_the_other_reader,
)
from sumo_platoon.scenario.model import DEFAULT_DURATION_S, DetectorSpec, LeaderSpec, Scenario
from sumo_platoon.scenario.overrides import apply_overrides, parse_value
from sumo_platoon.scenario.schema import PLATOON_SCHEMA, SCHEMA, did_you_mean

PREFIX = "platoon."
ROLES = ("leader", "member")
# every key a <param> may carry: platoon.id, platoon.role and the scenario's platoon keys
PARAM_KEYS: tuple[str, ...] = ("platoon.id", "platoon.role", "platoon.n") + tuple(
    f"{PREFIX}{k}" if not isinstance(v, dict) else f"{PREFIX}{k}.{sub}"
    for k, v in PLATOON_SCHEMA.items() if k != "n"
    for sub in (v if isinstance(v, dict) else [None])
)
DEFAULT_MAX_SIZE = 10  # largest platoon a CAV heads unless its vType says platoon.n
_SIZE = PLATOON_SCHEMA["n"]


@dataclass
class _Source:
    """Where a declaration came from, for error messages."""

    file: Path
    kind: str  # "vType" or "vehicle"
    id: str

    def where(self, key: str) -> str:
        return f'{self.kind} {self.id!r}, <param key="{key}">'


@dataclass
class _VType:
    id: str
    vclass: str
    car_following_model: str
    params: dict[str, tuple[str, _Source]]


@dataclass
class _Vehicle:
    id: str
    vtype: str
    depart: str
    depart_lane: str
    depart_pos: str
    depart_speed: str
    edges: tuple[str, ...]
    source: _Source
    params: dict[str, tuple[str, _Source]] = field(default_factory=dict)


def _parse_xml(path: Path, cfg: Path, what: str) -> etree._Element:
    if not path.is_file():
        raise ScenarioError(f"{what} {str(path)!r} does not exist", file=str(cfg), key=what)
    try:
        return etree.parse(str(path)).getroot()
    except etree.XMLSyntaxError as exc:
        raise ScenarioError(f"not well-formed XML: {exc}", file=str(path)) from exc


def _option(root: etree._Element, name: str) -> str | None:
    for element in root.iter(name):
        value = element.get("value")
        if value is not None:
            return value
    return None


def _files(root: etree._Element, name: str, base: Path) -> list[Path]:
    value = _option(root, name)
    if not value:
        return []
    return [base / p.strip() for p in value.replace(";", ",").split(",") if p.strip()]


def sumocfg_additional_files(cfg: str | Path | None) -> tuple[Path, ...]:
    """The additional files a configuration names (none for None or an unreadable one)."""
    if cfg is None:
        return ()
    try:
        root = etree.parse(str(cfg)).getroot()
    except (OSError, etree.XMLSyntaxError):
        return ()
    return tuple(_files(root, "additional-files", Path(cfg).parent))


def _params_of(element: etree._Element, source: _Source) -> dict[str, tuple[str, _Source]]:
    out = {}
    for p in element.findall("param"):
        key = p.get("key", "")
        if not key.startswith(PREFIX):
            continue
        if key not in PARAM_KEYS:
            raise ScenarioError(
                f"unknown platoon parameter {key!r}{did_you_mean(key, PARAM_KEYS)} "
                f"(known: {', '.join(PARAM_KEYS)})",
                file=str(source.file), key=source.where(key),
            )
        out[key] = (p.get("value", ""), source)
    return out


def _read_routes(files: list[Path], cfg: Path) -> tuple[dict[str, _VType], list[_Vehicle]]:
    vtypes: dict[str, _VType] = {}
    vehicles: list[_Vehicle] = []
    routes: dict[str, tuple[str, ...]] = {}
    roots = [(f, _parse_xml(f, cfg, "route-files")) for f in files]
    for f, root in roots:
        for vt in root.iter("vType"):
            cfm = vt.get("carFollowModel")
            for child in vt:
                tag = str(child.tag)
                if tag.startswith("carFollowing-"):
                    cfm = tag.split("-", 1)[1]
            vtypes[vt.get("id", "")] = _VType(
                id=vt.get("id", ""), vclass=vt.get("vClass", "passenger"),
                car_following_model=cfm or "Krauss",
                params=_params_of(vt, _Source(f, "vType", vt.get("id", ""))),
            )
        for r in root.iter("route"):
            if r.get("id"):
                routes[r.get("id")] = tuple(r.get("edges", "").split())
    for f, root in roots:
        for tag in ("vehicle", "flow", "trip"):
            for el in root.iter(tag):
                src = _Source(f, tag, el.get("id", ""))
                vehicles.append(_Vehicle(
                    id=el.get("id", ""), vtype=el.get("type", "DEFAULT_VEHTYPE"),
                    depart=el.get("depart", el.get("begin", "0")),
                    depart_lane=el.get("departLane", ""), depart_pos=el.get("departPos", ""),
                    depart_speed=el.get("departSpeed", ""), edges=(), source=src,
                    params=_params_of(el, src),
                ))
    return vtypes, vehicles


def _params_of_type(vt: _VType | None) -> dict:
    return vt.params if vt is not None else {}


def _number(text: str, what: str, v: _Vehicle, attr: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise ScenarioError(
            f"got {attr}={text!r}; a platoon vehicle needs a numeric {attr} ({what})",
            file=str(v.source.file), key=f"vehicle {v.id!r}",
        ) from None
    if not math.isfinite(value):
        raise ScenarioError(f"got {attr}={text!r}; expected a finite number",
                            file=str(v.source.file), key=f"vehicle {v.id!r}")
    return value


def _merge(members: list[_Vehicle], vtypes: dict[str, _VType]) -> dict[str, tuple[str, _Source]]:
    """The platoon-level keys, identical across the platoon's vehicles."""
    merged: dict[str, tuple[str, _Source]] = {}
    for v in members:
        own = {**_params_of_type(vtypes.get(v.vtype)), **v.params}
        for key, (value, src) in own.items():
            if key in ("platoon.id", "platoon.role"):
                continue
            if key in merged and parse_value(merged[key][0]) != parse_value(value):
                other = merged[key][1]
                raise ScenarioError(
                    f"got {value!r}, but {other.kind} {other.id!r} of the same platoon says "
                    f"{merged[key][0]!r}; a platoon's parameters must agree",
                    file=str(src.file), key=src.where(key),
                )
            merged.setdefault(key, (value, src))
    return merged


def _check_names(params: dict[str, tuple[str, _Source]]) -> None:
    for key, names, what in (("platoon.system", PLATOON_SCHEMA["system"].choices, "platoon system"),
                             ("platoon.preset", PLATOON_SCHEMA["preset"].choices, "preset")):
        if key in params:
            value, src = params[key]
            if value not in names:
                raise ScenarioError(
                    f"unknown {what} {value!r}; expected one of {', '.join(names)}"
                    f"{did_you_mean(value, names)}", file=str(src.file), key=src.where(key))


def _platoon_table(merged: dict[str, tuple[str, _Source]], n: int) -> dict[str, Any]:
    _check_names(merged)
    table: dict[str, Any] = {"n": n}
    for key, (value, _src) in merged.items():
        parts = key[len(PREFIX):].split(".")
        parsed = parse_value(value)
        target = table
        for p in parts[:-1]:
            target = target.setdefault(p, {})
        target[parts[-1]] = parsed
    return table


def sumo_rejection(cfg: Path, timeout_s: float = 60.0) -> str | None:
    """SUMO's own error messages for the configuration, or None if SUMO loads it.

    SUMO (libsumo, in a child process) loads the configuration and runs one step with every
    output redirected into a throw-away folder (sumo/options.py, ``dry_check_config``), so
    the check writes nothing beside the user's files; routes further ahead than SUMO's
    read-ahead are checked at run time.
    """
    from sumo_platoon.sumo.options import dry_check_config

    return dry_check_config(cfg, timeout_s=timeout_s)


def load_sumocfg(path: str | Path, overrides: list[str] | tuple[str, ...] = (),
                 check_with_sumo: bool = True) -> Scenario:
    """The Scenario of a user's .sumocfg: its CAVs are the vehicles whose vType (or own
    ``<param>``) declares ``platoon.*`` keys, whatever their demand (vehicle, trip, flow).

    Every declaring vType is validated here into the parameters of its CAVs, so a typo or a
    bad value fails before SUMO starts, naming the file, the vType and the key.
    ``check_with_sumo`` finally lets SUMO load the configuration and passes its message on.
    """
    cfg = Path(path)
    root = _parse_xml(cfg, cfg, "configuration")
    base = cfg.parent
    net_value = _option(root, "net-file")
    if not net_value:
        raise ScenarioError("no <net-file> in the configuration", file=str(cfg), key="net-file")
    net_path = (base / net_value).resolve()
    route_files = _files(root, "route-files", base) + _files(root, "additional-files", base)
    vtypes, vehicles = _read_routes(route_files, cfg)
    declaring = [vt for vt in vtypes.values() if vt.params]
    own = [v for v in vehicles if v.params]
    if not declaring and not own:
        raise ScenarioError(
            "no vType or vehicle declares a CAV: give a vType <param key=\"platoon.system\" "
            "value=\"hybrid\"/> (see docs/engine.md)", file=str(cfg))
    sources = [(vt.id, vt.params) for vt in declaring
               if vt.params.get("platoon.role", ("member",))[0] != "leader"]
    for v in own:
        merged = {**_params_of_type(vtypes.get(v.vtype)), **v.params}
        role = merged.get("platoon.role", ("member", None))[0]
        if role not in ROLES:
            src = merged["platoon.role"][1]
            raise ScenarioError(f"got {role!r}, expected leader or member"
                                f"{did_you_mean(role, ROLES)}", file=str(src.file),
                                key=src.where("platoon.role"))
        if role == "member" and merged != _params_of_type(vtypes.get(v.vtype)):
            sources.append((v.id, merged))  # a leader is SUMO's: only sensed, never driven
    tables = []
    for _id, params in sources:
        _check_names(params)
        n = DEFAULT_MAX_SIZE
        if "platoon.n" in params:
            text, src = params["platoon.n"]
            n = parse_value(text)
            low, high = _SIZE.minimum, _SIZE.limit
            if isinstance(n, bool) or not isinstance(n, int) or not low <= n <= high:
                raise ScenarioError(f"got {text!r}, expected a whole number of vehicles from "
                                    f"{low} to {high} (the largest platoon a CAV heads)",
                                    file=str(src.file), key=src.where("platoon.n"))
        tables.append(_platoon_table({k: v for k, v in params.items()
                                      if k not in ("platoon.id", "platoon.role", "platoon.n")}, n))
    raw: dict[str, Any] = {"platoon": tables}
    step = _option(root, "step-length")
    raw["step_s"] = _cfg_number(step, cfg, "step-length") if step is not None else 1.0
    begin, end = _option(root, "begin"), _option(root, "end")
    begin_s = _cfg_number(begin, cfg, "begin") if begin is not None else 0.0
    raw["duration_s"] = (_cfg_number(end, cfg, "end") - begin_s if end is not None
                         else DEFAULT_DURATION_S)
    ballistic = _option(root, "step-method.ballistic")
    raw["step_method"] = ("ballistic" if ballistic is not None
                          and ballistic.lower() in ("true", "1", "on") else "euler")
    raw = apply_overrides(raw, list(overrides), file=str(cfg))
    ck = Checker(str(cfg))
    refuse_keys_of_the_other_reader(ck, raw, "sumocfg")
    if not isinstance(raw["platoon"], list) or len(raw["platoon"]) != len(tables):
        # --set platoon={...}: the platoons are the configuration's vTypes, one table each
        raise ck.fail("platoon", f"got {raw['platoon']!r}: the platoons come from the "
                      f"configuration's vTypes and vehicles; set their keys instead "
                      f"(platoon.X, or platoon[k].X for the k-th)")
    step_s = ck.field(raw, "step_s", SCHEMA)
    duration_s = ck.field(raw, "duration_s", SCHEMA)
    interpolate = ck.field(raw, "interpolate_delays", SCHEMA)
    step_source = _step_source(step, overrides)
    specs = []
    for k, table in enumerate(raw["platoon"]):
        try:
            specs.append(platoon_spec(ck, f"platoon[{k}]", table, step_s, interpolate,
                                      step_source))
        except ScenarioError as exc:
            raise _blame_source(exc, k, sources, vtypes, vehicles) from exc
    detectors = raw.get("detectors", {})
    names = [name for name, _ in sources]
    n_types = len(declaring)
    field = functools.partial(ck.field, raw, schema=SCHEMA)
    scenario = Scenario(
        name=ck.value("name", SCHEMA["name"], raw.get("name", cfg.stem)), source=cfg,
        network=net_path, platoons=tuple(specs), step_s=step_s, duration_s=duration_s,
        step_method=field("step_method"), lag_method=field("lag_method"),
        interpolate_delays=interpolate, sumocfg=cfg.resolve(),
        # none unless asked for (the corridor's default, 3,000 m, may be off a user's road)
        detectors=DetectorSpec(positions_m=tuple(ck.value(
            "detectors.positions_m", SCHEMA["detectors"]["positions_m"],
            detectors.get("positions_m", []))),
            interval_s=ck.field(detectors, "interval_s", SCHEMA["detectors"], "detectors")),
        outputs=outputs_spec(ck, raw.get("outputs", {})),
        sumo_args=tuple(field("sumo_args")),
        seed=field("seed"),
        cav_types=tuple((names[k], specs[k].params) for k in range(n_types)),
        cav_vehicles=tuple((names[k], specs[k].params) for k in range(n_types, len(names))),
        leader=LeaderSpec(kind="sumo"),
        # the CAV vTypes of a user's files are classes, not platoons one behind the
        # other: each is checked behind its own leader (chained, a car behind a 12 m bus
        # was refused for a -2 m gap that no road holds)
        chained=False,
        formation_interval_s=field("formation_interval_s"),
        control_lanes=tuple(field("control_lanes")),
        formation_range_m=field("formation_range_m"),
        free_road=field("free_road"),
        lane_change_mode=field("lane_change_mode"),
        speed_mode=field("speed_mode"),
        catch_up_speed_factor=field("catch_up_speed_factor"),
        comm=comm_from_table(ck, raw.get("comm"), step_s, step_source),
    )
    check_delay_buffers(ck, [s.params for s in specs], step_s, scenario.comm, 0)
    if end is None:
        scenario = replace(scenario, description=f"the configuration has no end: the run "
                           f"stops after {duration_s:g} s or when SUMO has no vehicle left")
    if check_with_sumo:
        message = sumo_rejection(cfg)
        if message is not None:
            raise ScenarioError(f"SUMO rejects the configuration: {message}", file=str(cfg))
    return scenario


def _step_source(step: str | None, overrides) -> StepSource:
    """Where the run's step comes from, and how to change it, for the step checks."""
    fix = '--set step_s={step}, or <step-length value="{step}"/> in the configuration\'s <time>'
    if any(str(o).replace(" ", "").startswith("step_s=") for o in overrides):
        return StepSource(" (--set step_s)", fix)
    if step is None:
        return StepSource(" (SUMO's default step-length: the configuration sets none)", fix)
    return StepSource(" (the configuration's step-length)", fix)


def _blame_source(exc: ScenarioError, k: int, sources, vtypes, vehicles) -> ScenarioError:
    """Point an error about ``platoon[k].X`` at the vType or vehicle that declared X (or,
    for a value it left to its preset or the defaults, at the vType or vehicle itself)."""
    key = exc.key or ""
    prefix = f"platoon[{k}]"
    if not key.startswith(prefix):
        return exc
    param = PREFIX + key[len(prefix) + 1:]
    name, params = sources[k]
    message = str(exc).split(f"{key}: ", 1)[-1]
    if param in params:
        src = params[param][1]
        return ScenarioError(message, file=str(src.file), key=src.where(param))
    own = [src for _, src in params.values() if src.id == name] or [
        src for _, src in params.values()]
    if own:
        src = own[0]
        return ScenarioError(message, file=str(src.file),
                             key=f"{src.kind} {src.id!r} ({param} not set)")
    return exc


def _cfg_number(text: str, cfg: Path, option: str) -> float:
    try:
        return float(text)
    except ValueError:
        raise ScenarioError(f"got {text!r}, expected a number of seconds", file=str(cfg),
                            key=option) from None
