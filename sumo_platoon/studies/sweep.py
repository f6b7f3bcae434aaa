"""Sweep files (TOML): a base scenario, a grid of scenario keys, and the points it spans.

A sweep file::

    name = "size-and-lambda"
    base = "../scenario1-hybrid.toml"     # relative to the sweep file
    backend = "reference"                 # or "sumo" (the default): one SUMO run per point

    [fixed]                               # overrides applied to every point
    duration_s = 60.0

    [grid]                                # Cartesian product of these lists
    "platoon.n" = [4, 6, 8]
    "platoon.cs.lam" = [0.1, 0.3]
    platoons = [1, 2]                     # number of chained platoons (copies of the first)

    [[case]]                              # optional: each case is a set of overrides,
    label = "cs"                          # crossed with the grid
    "platoon.preset" = "cs-5.2"

    [measures]                            # optional MoeConventions fields
    vtmicro_convention = "physical"

Keys are the dotted keys of ``--set`` (scenario/overrides.py); a nested TOML table
(``[grid.platoon]``, or an unquoted ``platoon.n = [...]``) is read as the same dotted key.
Three keys are the sweep's own: ``platoons`` (how many platoons: the first ``[[platoon]]``
is repeated, later tables dropped), ``base`` (another base scenario file) and ``label``.
Setting a platoon's ``preset`` without its ``system`` lets the preset decide the system,
so a grid over presets can switch between hybrid, CTG and CS platoons.
"""

from __future__ import annotations

import copy
import functools
import hashlib
import itertools
import json
import math
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from sumo_platoon import limits
from sumo_platoon.errors import ScenarioError, SumoPlatoonError

BACKENDS = ("sumo", "reference")
SWEEP_KEYS = {"name", "description", "base", "backend", "fixed", "grid", "case", "measures"}
OWN_KEYS = ("platoons", "base", "label")


def _flatten(table: Mapping[str, Any], prefix: str = "") -> dict[str, Any]:
    out: dict[str, Any] = {}
    for key, value in table.items():
        dotted = f"{prefix}.{key}" if prefix else str(key)
        if isinstance(value, dict):
            out.update(_flatten(value, dotted))
        else:
            out[dotted] = value
    return out


def toml_literal(value: Any) -> str:
    """``value`` as it reads in a TOML file, for messages only: the values themselves go to
    ``apply_overrides`` as they are (no round trip through text)."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if math.isnan(value):
            return "nan"
        if math.isinf(value):
            return "inf" if value > 0 else "-inf"
        return repr(value)
    if isinstance(value, str):
        return json.dumps(value)
    if isinstance(value, list | tuple):
        return "[" + ", ".join(toml_literal(v) for v in value) + "]"
    return limits.show(value)


@dataclass(frozen=True)
class SweepPoint:
    """One run of a sweep: the base file and every override, in the order they apply."""

    index: int
    base: Path
    values: dict[str, Any]  # the swept values (grid and case keys), for results.csv
    overrides: dict[str, Any]  # fixed, case and grid overrides (dotted key -> value)
    backend: str
    measures: dict[str, Any] = field(default_factory=dict)
    # where each override was written, for messages only (not part of point_id): the sweep
    # file and, per key, its section ("fixed", "grid", "case[0]")
    sweep_file: Path | None = None
    origins: dict[str, str] = field(default_factory=dict)

    @functools.cached_property
    def content(self) -> dict[str, Any]:
        """What the point computes, by content: the digest of its resolved scenario (the
        base file with every override applied) and of the bytes of every file it names
        (network, a CSV leader profile, files in sumo_args). A base that does not resolve
        (an invalid point) is keyed by its path, bytes and overrides."""
        try:
            raw = apply_point(_read_base(self.base), self.overrides, file=str(self.base))
        except (SumoPlatoonError, OSError, ValueError, RecursionError):
            raw = {"base": str(self.base.resolve()), "base_sha256": file_digest(self.base),
                   "overrides": self.overrides}
        files = {key: {"path": str(path), "sha256": file_digest(path)}
                 for key, path in scenario_input_files(raw, self.base.parent)}
        text = json.dumps(raw, sort_keys=True, default=str)
        return {"scenario_sha256": hashlib.sha256(text.encode()).hexdigest(), "files": files}

    @functools.cached_property
    def point_id(self) -> str:
        """A name that depends only on what the point computes (``content``), so a resumed
        sweep finds the folders of the points it already ran even if the grid grew around
        them, and computes again a point whose base or input files changed since."""
        doc = {"content": self.content, "backend": self.backend, "measures": self.measures}
        digest = hashlib.sha1(json.dumps(doc, sort_keys=True, default=str).encode()).hexdigest()
        return f"pt-{digest[:12]}"

    def to_json(self) -> dict[str, Any]:
        return {"index": self.index, "point_id": self.point_id, "base": str(self.base.resolve()),
                "values": self.values, "overrides": self.overrides, "backend": self.backend,
                "measures": self.measures, "content": self.content,
                "sweep_file": str(self.sweep_file.resolve()) if self.sweep_file else None}

    @classmethod
    def from_json(cls, doc: Mapping[str, Any]) -> SweepPoint:
        point = cls(index=int(doc["index"]), base=Path(doc["base"]), values=dict(doc["values"]),
                    overrides=dict(doc["overrides"]), backend=str(doc["backend"]),
                    measures=dict(doc.get("measures", {})))
        # the id the scheduler gave it (its folder's name), not one from files read again
        if isinstance(doc.get("point_id"), str):
            point.__dict__["point_id"] = doc["point_id"]
        if isinstance(doc.get("content"), dict):
            point.__dict__["content"] = doc["content"]
        return point


_DIGESTS: dict[tuple, str] = {}
_BASES: dict[tuple, dict] = {}


def _stat_key(path: Path) -> tuple | None:
    try:
        st = path.stat()
    except OSError:
        return None
    return (str(path.resolve()), st.st_ino, st.st_size, st.st_mtime_ns)


def file_digest(path: Path) -> str:
    """SHA-256 of a file's bytes ("missing" if it cannot be read), cached by its stat: a
    network shared by 1,000 points is read once."""
    key = _stat_key(Path(path))
    if key is None:
        return "missing"
    if key not in _DIGESTS:
        h = hashlib.sha256()
        try:
            with open(path, "rb") as fh:
                for block in iter(lambda: fh.read(1 << 20), b""):
                    h.update(block)
        except OSError:
            return "missing"
        _DIGESTS[key] = h.hexdigest()
    return _DIGESTS[key]


def _read_base(base: Path) -> dict:
    from sumo_platoon.scenario.loader import read_toml

    key = _stat_key(base)
    if key is None or key not in _BASES:
        raw = read_toml(base)
        if key is None:
            return raw
        _BASES[key] = raw
    return _BASES[key]


def scenario_input_files(raw: Mapping[str, Any], base_dir: Path) -> list[tuple[str, Path]]:
    """(key, absolute path) of every file a raw scenario names: its network, a CSV leader
    profile, and the input files of its sumo_args (SUMO resolves those against the working
    directory)."""
    out: list[tuple[str, Path]] = []
    if isinstance(raw.get("network"), str):
        out.append(("network", (base_dir / raw["network"]).resolve()))
    leader = raw.get("leader") if isinstance(raw.get("leader"), dict) else {}
    profile = leader.get("profile")
    if isinstance(profile, dict) and profile.get("name") == "csv" and isinstance(profile.get("path"), str):
        out.append(("leader.profile.path", (base_dir / profile["path"]).resolve()))
    args = raw.get("sumo_args")
    if isinstance(args, list) and args:
        try:
            from sumo_platoon.scenario.option_catalog import option_catalog, parse_sumo_args

            catalog = option_catalog()
            for k, (name, value) in enumerate(parse_sumo_args([str(a) for a in args])):
                info = catalog.options[name]
                if info.is_file and not info.is_output:
                    out += [(f"sumo_args[{k}]", (Path.cwd() / v).resolve())
                            for v in value.split(",") if v]
        except (SumoPlatoonError, ImportError, OSError):
            pass  # the point's own validation says what is wrong with them
    return out


@dataclass(frozen=True)
class SweepSpec:
    name: str
    source: Path | None
    base: Path
    backend: str
    fixed: dict[str, Any]
    grid: dict[str, list[Any]]
    cases: tuple[dict[str, Any], ...] = ()
    measures: dict[str, Any] = field(default_factory=dict)
    notes: tuple[str, ...] = ()  # said to the user: repeated grid values folded into one

    def points(self) -> list[SweepPoint]:
        keys = list(self.grid)
        count = math.prod(len(v) for v in self.grid.values()) * max(1, len(self.cases))
        if count > limits.MAX_SWEEP_POINTS:
            raise ScenarioError(
                f"{count:,} points ({' x '.join(str(len(v)) for v in self.grid.values())}"
                f"{f' x {len(self.cases)} cases' if self.cases else ''}); expected at most "
                f"{limits.MAX_SWEEP_POINTS:,} (limits.MAX_SWEEP_POINTS)",
                file=str(self.source) if self.source else None, key="grid")
        combos = list(itertools.product(*(self.grid[k] for k in keys))) if keys else [()]
        cases = self.cases or ({},)
        points: list[SweepPoint] = []
        seen: set[str] = set()
        for case_index, case in enumerate(cases):
            origins = {**{k: "fixed" for k in self.fixed},
                       **{k: f"case[{case_index}]" for k in case}, **{k: "grid" for k in keys}}
            for combo in combos:
                values = {**case, **dict(zip(keys, combo, strict=True))}
                overrides = {**self.fixed, **{k: v for k, v in values.items() if k != "label"}}
                base = self.base
                if "base" in overrides:
                    base = Path(overrides.pop("base"))
                    if not base.is_absolute() and self.source is not None:
                        base = self.source.parent / base
                same = json.dumps([str(base), overrides], sort_keys=True, default=str)
                if same in seen:  # two cases that set the same: one point, one folder
                    continue
                seen.add(same)
                points.append(SweepPoint(index=len(points), base=base, values=values,
                                         overrides=overrides, backend=self.backend,
                                         measures=dict(self.measures), sweep_file=self.source,
                                         origins=origins))
        return points


def _fail(file: str | None, key: str | None, message: str) -> ScenarioError:
    return ScenarioError(message, file=file, key=key)


def sweep_from_dict(raw: Mapping[str, Any], source: Path | None = None) -> SweepSpec:
    """Validate a parsed sweep file. Scenario keys themselves are checked per point, by the
    scenario loader, when a point's scenario is built (``check_points``)."""
    from sumo_platoon.scenario.loader import did_you_mean

    file = str(source) if source else None
    for key in raw:
        if key not in SWEEP_KEYS:
            raise _fail(file, key, f"unknown key {key!r} in a sweep file"
                        f"{did_you_mean(key, SWEEP_KEYS)} (known keys: {', '.join(sorted(SWEEP_KEYS))})")
    if "base" not in raw or not isinstance(raw["base"], str):
        raise _fail(file, "base", "missing or not a string; expected the path of the base "
                    "scenario (.toml), relative to the sweep file")
    base = Path(raw["base"])
    if not base.is_absolute() and source is not None:
        base = source.parent / base
    if not base.exists():
        raise _fail(file, "base", f"{base}: the base scenario does not exist")
    backend = raw.get("backend", "sumo")
    if backend not in BACKENDS:
        raise _fail(file, "backend", f"got {backend!r}, expected one of {', '.join(BACKENDS)}"
                    f"{did_you_mean(str(backend), BACKENDS)}")
    for key in ("fixed", "grid", "measures"):
        if key in raw and not isinstance(raw[key], dict):
            raise _fail(file, key, f"got {raw[key]!r}, expected a table [{key}]")
    fixed = _flatten(raw.get("fixed", {}))
    grid = _flatten(raw.get("grid", {}))
    notes = []
    for key, values in grid.items():
        if not isinstance(values, list) or not values:
            raise _fail(file, f"grid.{key}", f"got {values!r}, expected a non-empty array of values")
        keys = [_value_key(v) for v in values]
        unique = [v for k, v in enumerate(values) if keys.index(keys[k]) == k]
        if len(unique) < len(values):  # [3, 3, 4]: one point each, not two runs into one folder
            repeated = sorted({toml_literal(v) for k, v in enumerate(values) if keys.count(keys[k]) > 1})
            notes.append(f"grid.{key}: {', '.join(repeated)} given more than once: one point each")
            grid[key] = unique
    cases_raw = raw.get("case", [])
    if not isinstance(cases_raw, list) or not all(isinstance(c, dict) for c in cases_raw):
        raise _fail(file, "case", "expected an array of tables [[case]]")
    cases = tuple(_flatten(c) for c in cases_raw)
    for k, case in enumerate(cases):
        clash = sorted(set(case) & set(grid))
        if clash:
            raise _fail(file, f"case[{k}].{clash[0]}", "set both in a case and in [grid]; "
                        "expected each key in one place")
    for key, value in {**fixed, **{k: v[0] for k, v in grid.items()}}.items():
        if key == "platoons" and (isinstance(value, bool) or not isinstance(value, int) or value < 1):
            raise _fail(file, key, f"got {value!r}, expected a whole number of platoons >= 1")
    for key, values in grid.items():
        if key == "platoons":
            for v in values:
                if isinstance(v, bool) or not isinstance(v, int) or v < 1:
                    raise _fail(file, "grid.platoons", f"got {v!r}, expected whole numbers >= 1")
    measures = dict(raw.get("measures", {}))
    if measures:
        from sumo_platoon.errors import ParameterError
        from sumo_platoon.measures.moe import MoeConventions

        try:
            MoeConventions(**measures)
        except (TypeError, ParameterError) as exc:
            raise _fail(file, "measures", str(exc)) from exc
    default_name = source.stem if source else "sweep"
    name = raw.get("name", default_name)
    return SweepSpec(name=str(name), source=source, base=base, backend=backend, fixed=fixed,
                     grid=grid, cases=cases, measures=measures, notes=tuple(notes))


def _value_key(value: Any) -> str:
    return json.dumps([type(value).__name__, value], sort_keys=True, default=str)


def load_sweep(path: str | Path) -> SweepSpec:
    from sumo_platoon.scenario.loader import read_toml

    path = Path(path)
    return sweep_from_dict(read_toml(path, "sweep file"), source=path)


def _where_written(exc: ScenarioError, overrides: Mapping[str, Any], sweep_file: Path | None,
                   origins: Mapping[str, str]) -> ScenarioError | None:
    """An override's error restated at its place in the sweep file (the user wrote a
    [grid] key, not a --set on the base scenario); None if it is not about one override."""
    key = (exc.key or "").strip()
    if sweep_file is None or key not in overrides or key not in origins:
        return None
    reason = str(exc)
    prefix = ": ".join(p for p in (exc.file, exc.key) if p) + ": "
    reason = reason[len(prefix):] if reason.startswith(prefix) else reason
    reason = reason.removeprefix(f"{_written(key, overrides[key])}: ")
    base = f" (applied to the base scenario {exc.file})" if exc.file else ""
    return ScenarioError(f"{key} = {toml_literal(overrides[key])}: {reason}{base}",
                         file=str(sweep_file), key=f"{origins[key]}.{key}")


def apply_point(raw: dict, overrides: Mapping[str, Any], file: str | None = None, *,
                sweep_file: Path | None = None, origins: Mapping[str, str] | None = None) -> dict:
    """The raw scenario dict of a point: ``platoons`` first, then the scenario overrides.
    With ``sweep_file`` and ``origins`` an override that does not apply is reported at its
    key in the sweep file."""
    from sumo_platoon.scenario.overrides import apply_overrides

    out = copy.deepcopy(raw)
    rest = dict(overrides)
    count = rest.pop("platoons", None)
    rest.pop("label", None)
    rest.pop("base", None)
    if count is not None:
        tables = out.get("platoon") or []
        if not tables:
            raise ScenarioError("platoons: the base scenario has no [[platoon]] to repeat",
                                file=file, key="platoons")
        limits.check_at_most("platoons", count, limits.MAX_PLATOONS, "MAX_PLATOONS",
                             lambda key, message: ScenarioError(message, file=file, key=key))
        out["platoon"] = [copy.deepcopy(tables[0]) for _ in range(int(count))]
    _drop_system_where_preset_set(out, rest)
    try:
        return apply_overrides(out, rest, file=file,
                               written={k: _written(k, v) for k, v in rest.items()})
    except ScenarioError as exc:
        restated = _where_written(exc, rest, sweep_file, origins or {})
        if restated is None:
            raise
        raise restated from exc


def _written(key: str, value: Any) -> str:
    return f"{key} = {toml_literal(value)}"


def _drop_system_where_preset_set(raw: dict, overrides: Mapping[str, Any]) -> None:
    # A preset carries its system; the base file's system would contradict a new preset.
    tables = raw.get("platoon") or []
    for key in overrides:
        head, _, tail = key.partition(".")
        if tail != "preset" or not head.startswith("platoon"):
            continue
        system_key = f"{head}.system"
        if system_key in overrides:
            continue
        if head == "platoon":
            targets = tables
        else:
            try:
                targets = [tables[int(head[len("platoon["):-1])]]
            except (ValueError, IndexError):
                continue  # apply_overrides reports the bad index in its own words
        for t in targets:
            if isinstance(t, dict):
                t.pop("system", None)


def point_scenario(point: SweepPoint):
    """The validated Scenario of a point (raises ScenarioError naming the point's keys)."""
    from sumo_platoon.scenario.loader import read_toml, scenario_from_dict

    raw = apply_point(read_toml(point.base), point.overrides, file=str(point.base),
                      sweep_file=point.sweep_file, origins=point.origins)
    return scenario_from_dict(raw, base_dir=point.base.parent, file=str(point.base),
                              default_name=point.base.stem)


def check_points(points: Iterable[SweepPoint]) -> dict[str, str]:
    """Build every point's scenario before anything runs: {point_id: error} of the points
    that do not validate. If none validates (a typo in a key, say), the first error is
    raised at once rather than reported as a column of failed points."""
    points = list(points)
    errors: dict[str, str] = {}
    first: SumoPlatoonError | None = None
    for p in points:
        try:
            scenario = point_scenario(p)
            if p.backend == "reference":  # it holds every vehicle-step in memory
                leaders = 1 if scenario.chained else len(scenario.platoons)
                vehicles = sum(s.params.size for s in scenario.platoons) + leaders
                limits.check_reference_size(
                    vehicles, int(round(scenario.duration_s / scenario.step_s)),
                    lambda key, message, base=str(p.base): ScenarioError(message, file=base, key=key))
        except SumoPlatoonError as exc:
            errors[p.point_id] = str(exc)
            first = first or exc
    if points and len(errors) == len(points) and first is not None:
        raise first
    return errors
