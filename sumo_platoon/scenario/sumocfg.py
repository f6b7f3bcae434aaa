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

import math
import subprocess
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

from lxml import etree

from sumo_platoon.errors import ScenarioError
from sumo_platoon.params import SYSTEMS
from sumo_platoon.presets import PRESETS
from sumo_platoon.scenario.loader import scenario_from_dict
from sumo_platoon.scenario.model import Scenario, VehicleBinding
from sumo_platoon.scenario.network_info import CAV_VCLASS, read_network
from sumo_platoon.scenario.overrides import apply_overrides, parse_value
from sumo_platoon.scenario.schema import CAR_FOLLOWING_MODELS, PLATOON_SCHEMA, did_you_mean

PREFIX = "platoon."
ROLES = ("leader", "member")
# every key a <param> may carry: platoon.id, platoon.role and the scenario's platoon keys
PARAM_KEYS: tuple[str, ...] = ("platoon.id", "platoon.role") + tuple(
    f"{PREFIX}{k}" if not isinstance(v, dict) else f"{PREFIX}{k}.{sub}"
    for k, v in PLATOON_SCHEMA.items() if k != "n"
    for sub in (v if isinstance(v, dict) else [None])
)
DEFAULT_SUMO_SPEED_MPS = 30.0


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
        for tag in ("flow", "trip"):
            for el in root.iter(tag):
                src = _Source(f, tag, el.get("id", ""))
                if _params_of(el, src) or _params_of_type(vtypes.get(el.get("type", ""))):
                    raise ScenarioError(
                        f"a {tag} cannot be a platoon member; declare each platoon vehicle "
                        f"as a <vehicle> with a route and a numeric departPos",
                        file=str(f), key=f"{tag} {el.get('id', '')!r}",
                    )
        for el in root.iter("vehicle"):
            route = el.get("route")
            nested = el.find("route")
            edges = routes.get(route, ()) if route else (
                tuple(nested.get("edges", "").split()) if nested is not None else ())
            src = _Source(f, "vehicle", el.get("id", ""))
            vehicles.append(_Vehicle(
                id=el.get("id", ""), vtype=el.get("type", "DEFAULT_VEHTYPE"),
                depart=el.get("depart", "0"), depart_lane=el.get("departLane", ""),
                depart_pos=el.get("departPos", ""), depart_speed=el.get("departSpeed", ""),
                edges=edges, source=src, params=_params_of(el, src),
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
    for key, names, what in (("platoon.system", SYSTEMS, "platoon system"),
                             ("platoon.preset", sorted(PRESETS), "preset")):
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

    Runs the ``sumo`` binary (not libsumo: no simulation is opened in this process) up to
    the configuration's begin time, so the network, the vTypes and the first routes are
    parsed by SUMO itself; routes further ahead than SUMO's read-ahead are checked at run time.
    """
    import sumolib

    try:
        proc = subprocess.run(
            [sumolib.checkBinary("sumo"), "-c", str(cfg), "--end", _begin_of(cfg),
             "--no-step-log", "--duration-log.disable", "--no-warnings"],
            capture_output=True, text=True, timeout=timeout_s,
        )
    except (OSError, subprocess.TimeoutExpired) as exc:
        return f"could not run sumo to check it: {exc}"
    if proc.returncode == 0:
        return None
    lines = [ln.strip() for ln in (proc.stderr + proc.stdout).splitlines()
             if ln.strip() and not ln.startswith("Quitting")]
    return " / ".join(lines) or f"sumo exited with code {proc.returncode}"


def _begin_of(cfg: Path) -> str:
    try:
        return _option(etree.parse(str(cfg)).getroot(), "begin") or "0"
    except etree.XMLSyntaxError:
        return "0"


def load_sumocfg(path: str | Path, overrides: list[str] | tuple[str, ...] = (),
                 check_with_sumo: bool = True) -> Scenario:
    """The Scenario that a user's .sumocfg declares through platoon.* params.

    ``check_with_sumo`` finally lets SUMO load the configuration and passes its message on
    as a ScenarioError, so a file SUMO refuses fails here rather than inside the engine.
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
    for vt in vtypes.values():  # a bad declaration on an unused vType is still a typo
        _check_names(vt.params)
    declared = [v for v in vehicles if v.params or _params_of_type(vtypes.get(v.vtype))]
    if not declared:
        raise ScenarioError(
            "no vehicle declares a platoon: give a vType or vehicle <param key=\"platoon.system\" "
            "value=\"hybrid\"/> (see docs/scenarios.md)", file=str(cfg))
    for v in declared:
        vt = vtypes.get(v.vtype)
        if vt is None and v.vtype != "DEFAULT_VEHTYPE":
            raise ScenarioError(f"vType {v.vtype!r} is not defined in the route or additional "
                                "files", file=str(v.source.file), key=f"vehicle {v.id!r}")
        if vt is None or vt.vclass != CAV_VCLASS:
            raise ScenarioError(
                f"vType {v.vtype!r} has vClass {vt.vclass if vt else 'passenger'!r}; platoon "
                f"vehicles drive on the CAV lane, which only vClass {CAV_VCLASS!r} may use",
                file=str(v.source.file), key=f"vehicle {v.id!r}")
    info = _role_and_id(declared, vtypes)
    edge0 = declared[0].edges[:1]
    for v in declared:
        if not v.edges:
            raise ScenarioError("a platoon vehicle needs a route (route=\"...\" or a nested "
                                "<route edges=\"...\"/>)", file=str(v.source.file),
                                key=f"vehicle {v.id!r}")
        if v.edges[:1] != edge0:
            raise ScenarioError(f"departs on edge {v.edges[0]!r}, but {declared[0].id!r} on "
                                f"{edge0[0]!r}; a platoon's vehicles start on one edge",
                                file=str(v.source.file), key=f"vehicle {v.id!r}")
    try:
        net = read_network(net_path, declared[0].edges)
    except ScenarioError as exc:
        where = "net-file" if exc.key == "network" else f"vehicle {declared[0].id!r} route"
        raise ScenarioError(str(exc), file=str(cfg), key=where) from exc
    cav_lane = net.cav_lane_index
    if cav_lane is None:
        raise ScenarioError(f"network {net_path.name} has no CAV lane (a lane that only "
                            f"vClass {CAV_VCLASS!r} may use) along the platoon's route "
                            f"{' '.join(declared[0].edges)}", file=str(cfg), key="net-file")
    pos = {v.id: _number(v.depart_pos, "its place in the platoon", v, "departPos")
           for v in declared}
    depart = {v.id: _number(v.depart, "the platoon departs together", v, "depart")
              for v in declared}
    for v in declared:
        if v.depart_lane not in ("", "best", "first", "free", "allowed", "random", str(cav_lane)):
            raise ScenarioError(f"got departLane={v.depart_lane!r}; platoon vehicles start on "
                                f"the CAV lane {cav_lane}", file=str(v.source.file),
                                key=f"vehicle {v.id!r}")
        if depart[v.id] != depart[declared[0].id]:
            raise ScenarioError(f"got depart={v.depart!r}, but {declared[0].id!r} departs at "
                                f"{declared[0].depart!r}; a platoon starts together",
                                file=str(v.source.file), key=f"vehicle {v.id!r}")
    ordered = sorted(declared, key=lambda v: -pos[v.id])
    groups: list[tuple[str, list[_Vehicle]]] = []
    for v in ordered:
        pid = info[v.id][0]
        if groups and groups[-1][0] == pid:
            groups[-1][1].append(v)
        elif any(g[0] == pid for g in groups):
            between = groups[-1][1][0]
            raise ScenarioError(
                f"is cut off from the rest of platoon {pid!r} by {between.id!r} of platoon "
                f"{groups[-1][0]!r}; a platoon's vehicles must be consecutive on the lane "
                f"(by departPos)", file=str(v.source.file), key=f"vehicle {v.id!r}")
        else:
            groups.append((pid, [v]))
    has_leader = []
    for pid, vs in groups:
        leaders = [v for v in vs if info[v.id][1] == "leader"]
        if len(leaders) > 1 or (leaders and leaders[0] is not vs[0]):
            bad = leaders[1] if len(leaders) > 1 else leaders[0]
            raise ScenarioError(
                f"platoon {pid!r} needs exactly one leader, its front vehicle "
                f"({vs[0].id!r} is in front)", file=str(bad.source.file),
                key=bad.source.where("platoon.role"))
        if len(vs) == len(leaders):
            raise ScenarioError(f"platoon {pid!r} has a leader but no members",
                                file=str(vs[0].source.file), key=f"vehicle {vs[0].id!r}")
        has_leader.append(bool(leaders))
    if not has_leader[0]:
        raise ScenarioError(
            f"the front platoon {groups[0][0]!r} has no leader: give its front vehicle "
            f"<param key=\"platoon.role\" value=\"leader\"/>", file=str(cfg),
            key=f"vehicle {groups[0][1][0].id!r}")
    if not (all(has_leader) or not any(has_leader[1:])):
        k = has_leader.index(False)
        raise ScenarioError(
            f"platoon {groups[k][0]!r} has no leader while others behind the front one do; "
            f"give every platoon a leader, or only the front one (a chained corridor)",
            file=str(cfg), key=f"vehicle {groups[k][1][0].id!r}")
    chained = len(groups) > 1 and not any(has_leader[1:])
    bindings: list[VehicleBinding] = []
    tables = []
    for k, (_pid, vs) in enumerate(groups):
        members = [v for v in vs if info[v.id][1] == "member"]
        tables.append(_platoon_table(_merge(vs, vtypes), len(members)))
        if has_leader[k]:
            bindings.append(VehicleBinding(vs[0].id, k, 0, "leader", vs[0].vtype))
        bindings += [VehicleBinding(v.id, k, i, "member", v.vtype)
                     for i, v in enumerate(members, start=1)]
    lead = groups[0][1][0]
    raw = _scenario_dict(root, cfg, net_path, lead, vtypes, tables, chained,
                         pos[lead.id] + net.edge_offsets_m[0])
    raw = apply_overrides(raw, list(overrides), file=str(cfg))
    try:
        scenario = scenario_from_dict(raw, base_dir=base, file=str(cfg),
                                      default_name=cfg.stem, check_start=False)
    except ScenarioError as exc:
        raise _blame(exc, groups, vtypes, info) from exc
    if check_with_sumo:
        message = sumo_rejection(cfg)
        if message is not None:
            raise ScenarioError(f"SUMO rejects the configuration: {message}", file=str(cfg))
    return replace(scenario, sumocfg=cfg.resolve(), source=cfg, vehicle_map=tuple(bindings))


def _role_and_id(declared: list[_Vehicle], vtypes: dict[str, _VType]) -> dict[str, tuple[str, str]]:
    out = {}
    for v in declared:
        own = {**_params_of_type(vtypes.get(v.vtype)), **v.params}
        pid, _ = own.get("platoon.id", ("0", None))
        role, src = own.get("platoon.role", ("member", None))
        if role not in ROLES:
            raise ScenarioError(f"got {role!r}, expected leader or member"
                                f"{did_you_mean(role, ROLES)}", file=str(src.file),
                                key=src.where("platoon.role"))
        out[v.id] = (str(pid), role)
    return out


def _scenario_dict(root, cfg: Path, net_path: Path, lead: _Vehicle, vtypes: dict[str, _VType],
                   tables: list[dict], chained: bool, start_m: float) -> dict[str, Any]:
    raw: dict[str, Any] = {"name": cfg.stem, "network": str(net_path), "platoon": tables,
                           "chained": chained, "route_edges": list(lead.edges),
                           "start_position_m": start_m, "detectors": {"positions_m": []}}
    step = _option(root, "step-length")
    if step is not None:
        raw["step_s"] = _cfg_number(step, cfg, "step-length")
    begin, end = _option(root, "begin"), _option(root, "end")
    if end is not None:
        raw["duration_s"] = _cfg_number(end, cfg, "end") - (
            _cfg_number(begin, cfg, "begin") if begin is not None else 0.0)
    ballistic = _option(root, "step-method.ballistic")
    if ballistic is not None:
        raw["step_method"] = "ballistic" if ballistic.lower() in ("true", "1", "on") else "euler"
    vt = vtypes.get(lead.vtype)
    model = vt.car_following_model if vt else "Krauss"
    try:
        speed = float(lead.depart_speed)
    except ValueError:
        speed = DEFAULT_SUMO_SPEED_MPS  # "max", "desired", ... : not known before SUMO runs
    raw["leader"] = {"kind": "sumo", "initial_speed_mps": speed,
                     "car_following_model": model if model in CAR_FOLLOWING_MODELS else "Krauss"}
    return raw


def _cfg_number(text: str, cfg: Path, option: str) -> float:
    try:
        return float(text)
    except ValueError:
        raise ScenarioError(f"got {text!r}, expected a number of seconds", file=str(cfg),
                            key=option) from None


def _blame(exc: ScenarioError, groups, vtypes, info) -> ScenarioError:
    """Point an error about ``platoon[k].X`` at the vType or vehicle that declared X."""
    key = exc.key or ""
    if not key.startswith("platoon["):
        return exc
    k = int(key[len("platoon["):key.index("]")])
    param = PREFIX + key[key.index("]") + 2:]
    if k < len(groups):
        for v in groups[k][1]:
            own = {**_params_of_type(vtypes.get(v.vtype)), **v.params}
            if param in own:
                src = own[param][1]
                message = str(exc).split(f"{key}: ", 1)[-1]
                return ScenarioError(message, file=str(src.file), key=src.where(param))
    return exc
