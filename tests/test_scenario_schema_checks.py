"""One declaration in scenario/schema.py drives both what the readers accept and how they
refuse: a choice, a minimum or a limit changed there (and nowhere else) changes what the
TOML loader and the user-sumocfg reader accept, and the message says the new rule.

Every leaf of the schema is walked here on both sides: each choice accepted, a value
outside them refused naming them; a value below the minimum and above the limit refused
naming the bound. The keys only a user's .sumocfg honours are refused in a scenario file
and honoured from a .sumocfg.
"""

from __future__ import annotations

import ast
import copy
import dataclasses
import json
import re
import subprocess
import sys
from pathlib import Path

import pytest

from sumo_platoon import limits
from sumo_platoon.errors import ScenarioError
from sumo_platoon.scenario import load_scenario, scenario_from_dict
from sumo_platoon.scenario.schema import FREE, ONLY_IN, PLATOON_SCHEMA, SCHEMA, Key, leaves
from sumo_platoon.scenario.sumocfg import load_sumocfg
from tests.test_scenario_errors import BASE as ERRORS_BASE

ROOT = Path(__file__).resolve().parent.parent
CFG = ROOT / "scenarios" / "user_sumocfg_example" / "example.sumocfg"
FILE = "schema.toml"
# the good scenario the bad-input cases change: a hybrid preset and a cs platoon
BASE = {**ERRORS_BASE, "name": "schema"}
SUMOCFG_ONLY = [name for name, (reader, _) in ONLY_IN.items() if reader == "sumocfg"]
TOML_ONLY = [name for name, (reader, _) in ONLY_IN.items() if reader == "toml"]


def _raw(dotted: str, value, base: dict = BASE) -> dict:
    """BASE with ``dotted`` set; ``platoon.X`` is set on the second (cs, no preset) platoon,
    ``leader.X`` on a leader of the kind that takes X."""
    raw = copy.deepcopy(base)
    parts = dotted.split(".")
    if parts[0] == "platoon":
        target = raw["platoon"][1]
        if parts[1] == "preset":  # a preset brings its own system
            target.pop("system")
        parts = parts[1:]
    else:
        if parts[0] == "leader" and parts[1] in ("car_following_model", "initial_speed_mps"):
            raw["leader"] = {"kind": "sumo"}
        elif dotted == "leader.kind":
            raw["leader"] = {}
        target = raw
    for part in parts[:-1]:
        target = target.setdefault(part, {})
    target[parts[-1]] = value
    return raw


def _error_key(dotted: str) -> str:
    return dotted.replace("platoon.", "platoon[1].", 1) if dotted.startswith("platoon.") else dotted


def _load(raw: dict):
    return scenario_from_dict(raw, base_dir=ROOT, file=FILE)


def _refusal(raw: dict) -> ScenarioError:
    with pytest.raises(ScenarioError) as info:
        _load(raw)
    return info.value


def _read(dotted: str, scenario):
    """What the Scenario holds for a leaf (``platoon.X``: the second platoon's)."""
    parts = dotted.split(".")
    if parts[0] == "platoon":
        params = scenario.platoons[1].params
        if parts[1] == "preset":
            return scenario.platoons[1].preset
        if parts[1] in PLATOON_SCHEMA and isinstance(PLATOON_SCHEMA[parts[1]], dict):
            return getattr(getattr(params, parts[1]), parts[2])
        return getattr(params, {"n": "size", "r": "predecessors"}.get(parts[1], parts[1]))
    value = scenario
    for part in parts:
        value = getattr(value, part)
    return value


# the TOML loader's leaves that carry a rule (FREE tables, .sumocfg-only keys and the
# [comm] table, which CommParams checks itself, apart)
TOML_LEAVES = [(dotted, key) for dotted, key in leaves() if key != FREE
               and dotted.split(".")[0] not in SUMOCFG_ONLY and not dotted.startswith("comm.")]
CHOICE_LEAVES = [(d, k) for d, k in TOML_LEAVES if k.choices]
MINIMUM_LEAVES = [(d, k) for d, k in TOML_LEAVES if k.minimum is not None]
LIMIT_LEAVES = [(d, k) for d, k in TOML_LEAVES if k.maximum is not None]


@pytest.mark.parametrize(("dotted", "key"), CHOICE_LEAVES, ids=[d for d, _ in CHOICE_LEAVES])
def test_every_declared_choice_is_accepted_and_nothing_else(dotted, key):
    for choice in key.choices:
        assert _read(dotted, _load(_raw(dotted, choice))) == choice
    err = _refusal(_raw(dotted, "not-a-choice"))
    assert err.key == _error_key(dotted)
    assert f"got 'not-a-choice', expected one of {', '.join(key.choices)}" in str(err)


@pytest.mark.parametrize(("dotted", "key"), MINIMUM_LEAVES, ids=[d for d, _ in MINIMUM_LEAVES])
def test_every_declared_minimum_refuses_below_it(dotted, key):
    below = key.minimum if key.strict else key.minimum - 1
    is_list = key.type.startswith("list")
    err = _refusal(_raw(dotted, [float(below)] if is_list else below))
    assert err.key == _error_key(dotted) + ("[0]" if is_list else "")
    sign = ">" if key.strict else ">="
    whole = "whole number" if key.type == "int" else "number"
    bound = f"{key.minimum}" if key.type == "int" else f"{key.minimum:g}"
    assert f"expected a {whole} {sign} {bound}" in str(err), str(err)


@pytest.mark.parametrize(("dotted", "key"), LIMIT_LEAVES, ids=[d for d, _ in LIMIT_LEAVES])
def test_every_declared_limit_refuses_past_it(dotted, key):
    if key.type.startswith("list"):
        value = [float(k) for k in range(int(key.limit) + 1)]
    elif key.type == "int":
        value = int(key.limit) + 1
    else:
        value = key.limit * 2
    err = _refusal(_raw(dotted, value))
    assert err.key == _error_key(dotted), str(err)
    text = str(err)
    if key.bound == "value":  # the key's own wording
        shown = f"{key.limit}" if key.type == "int" else f"{key.limit:g}"
        whole = "whole number" if key.type == "int" else "number"
        assert text.endswith(f"got {value!r}, expected a {whole} <= {shown}"), text
    elif key.bound == "size":  # limits.check_at_most, naming the constant
        assert f"; expected at most {key.limit:,.0f} (limits.{key.maximum})" in text, text
    else:  # the dataclass's own check (limits.check_bounded), not the loader's
        name = dotted.rsplit(".", 1)[1]
        assert f".{name} = {value!r}: expected |{name}| <= " in text, text
        assert text.endswith(f"(limits.{key.maximum})"), text


def test_the_accepted_side_of_the_limits_is_the_limit_itself():
    assert _load(_raw("outputs.precision", limits.MAX_OUTPUT_PRECISION)).outputs.precision == 12
    assert _load(_raw("seed", limits.MAX_SEED)).seed == 2**31 - 1
    assert _load(_raw("step_s", limits.MAX_STEP_S, {**BASE, "duration_s": 20.0,
                                                     "interpolate_delays": True})).step_s == 10
    sumo = _load(_raw("leader.initial_speed_mps", limits.MAX_LEADER_SPEED_MPS))
    assert sumo.leader.initial_speed_mps == 60.0
    at_zero = _load(_raw("detectors", {"positions_m": [0.0, 8000.0]}))
    assert at_zero.detectors.positions_m == (0.0, 8000.0)


# --- the same declaration, changed: both sides follow ------------------------------------------

def _with(monkeypatch, table: dict, name: str, **changes) -> Key:
    key = dataclasses.replace(table[name], **changes)
    monkeypatch.setitem(table, name, key)
    return key


def test_a_choice_added_to_the_schema_is_accepted_and_one_removed_refused(monkeypatch):
    raw = _raw("outputs", {"fcd_format": "csv"})
    assert "expected one of parquet, xml" in str(_refusal(raw))
    _with(monkeypatch, SCHEMA["outputs"], "fcd_format", choices=("parquet", "xml", "csv"))
    assert _load(raw).outputs.fcd_format == "csv"
    first = _raw("platoon.cs_leader", "first")
    assert _load(first).platoons[1].params.cs_leader == "first"
    _with(monkeypatch, PLATOON_SCHEMA, "cs_leader", choices=("exogenous",))
    err = _refusal(first)
    assert err.key == "platoon[1].cs_leader" and "expected one of exogenous" in str(err)


def test_a_bound_changed_in_the_schema_or_in_limits_moves_both_sides(monkeypatch):
    assert _load(_raw("start_position_m", 500.0)).start_position_m == 500.0
    with monkeypatch.context() as patch:
        _with(patch, SCHEMA, "start_position_m", minimum=600.0)
        err = _refusal(_raw("start_position_m", 500.0))
        assert err.key == "start_position_m" and "expected a number >= 600" in str(err)
        assert _load(_raw("start_position_m", 600.0)).start_position_m == 600.0
    monkeypatch.setitem(limits.LIMITS, "MAX_OUTPUT_PRECISION", 8)
    assert "expected a whole number <= 8" in str(_refusal(_raw("outputs.precision", 9)))
    assert _load(_raw("outputs.precision", 8)).outputs.precision == 8
    monkeypatch.setitem(limits.LIMITS, "MAX_DETECTORS", 2)
    err = _refusal(_raw("detectors", {"positions_m": [1.0, 2.0, 3.0]}))
    assert "got 3 positions; expected at most 2 (limits.MAX_DETECTORS)" in str(err)
    assert len(_load(_raw("detectors", {"positions_m": [1.0, 2.0]})).detectors.positions_m) == 2


def test_the_sumocfg_reader_walks_the_same_declaration(monkeypatch):
    assert load_sumocfg(CFG, [("free_road", "sumo")], check_with_sumo=False).free_road == "sumo"
    with pytest.raises(ScenarioError, match="free_road: got 'stop', expected one of cruise, sumo"):
        load_sumocfg(CFG, [("free_road", "stop")], check_with_sumo=False)
    _with(monkeypatch, SCHEMA, "free_road", choices=("cruise", "sumo", "stop"))
    assert load_sumocfg(CFG, [("free_road", "stop")], check_with_sumo=False).free_road == "stop"
    monkeypatch.setitem(limits.LIMITS, "MAX_CATCH_UP_SPEED_FACTOR", 1.2)
    with pytest.raises(ScenarioError, match=r"catch_up_speed_factor: got 1.5, expected a number <= 1.2"):
        load_sumocfg(CFG, [("catch_up_speed_factor", 1.5)], check_with_sumo=False)
    assert load_sumocfg(CFG, [("catch_up_speed_factor", 1.2)],
                        check_with_sumo=False).catch_up_speed_factor == 1.2


def test_the_sumocfg_reader_refuses_what_it_used_to_take_or_crash_on():
    for key, value, message in (
            ("lag_method", "rk4", "lag_method: got 'rk4', expected one of zoh, euler"),
            ("step_method", "rk4", "step_method: got 'rk4', expected one of ballistic, euler"),
            ("sumo_args", [1.0], "sumo_args[0]: got 1.0 (number), expected a string"),
            ("detectors.positions_m", "far", "got 'far' (string), expected an array"),
            ("detectors.positions_m", [-5.0], "positions_m[0]: got -5.0, expected a number >= 0")):
        with pytest.raises(ScenarioError, match=f"example.sumocfg: .*{re.escape(message)}"):
            load_sumocfg(CFG, [(key, value)], check_with_sumo=False)
    with pytest.raises(ScenarioError, match=r"platoon: got \{\}: the platoons come from the "
                                            r"configuration's vTypes"):
        load_sumocfg(CFG, [("platoon", {})], check_with_sumo=False)  # an IndexError before
    ok = load_sumocfg(CFG, [("lag_method", "euler"), ("detectors.positions_m", [100.0])],
                      check_with_sumo=False)
    assert ok.lag_method == "euler" and ok.detectors.positions_m == (100.0,)


# --- the keys only a user's .sumocfg honours -----------------------------------------------------

SUMOCFG_VALUES = {"control_lanes": ["hw_0"], "formation_range_m": 80.0, "free_road": "sumo",
                  "lane_change_mode": 0, "speed_mode": 32, "catch_up_speed_factor": 1.1}


def test_the_sumocfg_only_keys_are_the_formation_keys():
    assert sorted(SUMOCFG_ONLY) == sorted(SUMOCFG_VALUES)


@pytest.mark.parametrize("name", sorted(SUMOCFG_VALUES))
def test_a_scenario_file_refuses_a_sumocfg_only_key_and_a_sumocfg_honours_it(name, tmp_path):
    value = SUMOCFG_VALUES[name]
    err = _refusal(_raw(name, value))
    assert err.file == FILE and err.key == name
    assert str(err) == (f"{FILE}: {name}: only a user's .sumocfg (where CAVs form platoons on "
                        f"the road) takes it; {ONLY_IN[name][1]}")
    # the command line's --set on a scenario file: the same refusal, naming the file
    toml = ROOT / "scenarios" / "scenario2-hybrid.toml"
    with pytest.raises(ScenarioError, match=f"scenario2-hybrid.toml: {name}: only a user's"):
        load_scenario(toml, [f"{name}={value!r}".replace("'", '"')])
    honoured = load_sumocfg(CFG, [(name, value)], check_with_sumo=False)
    expected = tuple(value) if isinstance(value, list) else value
    assert getattr(honoured, name) == expected
    assert getattr(load_sumocfg(CFG, (), check_with_sumo=False), name) != expected


# the keys only a scenario file takes, as a user's .sumocfg is given them by --set
TOML_VALUES = {"network": "other.net.xml", "route_edges": ["corridor"], "cav_lane_index": 0,
               "chained": True, "start_position_m": 300.0, "leader.kind": "profile",
               "background.speed_mps": 20.0, "description": "text", "conventions": "paper"}


def test_the_scenario_file_only_keys_are_those_a_sumocfg_has_no_use_for():
    assert sorted(TOML_ONLY) == sorted(k.split(".")[0] for k in TOML_VALUES)


@pytest.mark.parametrize("dotted", sorted(TOML_VALUES))
def test_a_sumocfg_refuses_a_scenario_file_only_key_and_a_scenario_file_takes_it(dotted):
    name = dotted.split(".")[0]
    with pytest.raises(ScenarioError) as info:
        load_sumocfg(CFG, [(dotted, TOML_VALUES[dotted])], check_with_sumo=False)
    assert info.value.file == str(CFG) and info.value.key == name
    assert str(info.value) == (f"{CFG}: {name}: only a scenario file (whose corridor the "
                               f"project builds) takes it; {ONLY_IN[name][1]}")
    if name != "network":  # the scenario file's side: taken (a network it must find)
        assert _load(_raw(dotted, TOML_VALUES[dotted])) is not None


def test_a_sumocfg_takes_the_seed_outputs_and_detector_interval_it_ignored():
    """The run layer (sumo/options.py) already wrote them into SUMO's options for a
    .sumocfg's Scenario; the reader dropped them, so --set seed=7 ran with the cfg's seed."""
    default = load_sumocfg(CFG, (), check_with_sumo=False)
    assert (default.seed, default.outputs.fcd, default.detectors.interval_s) == (None, True, 10.0)
    given = load_sumocfg(CFG, [("seed", 7), ("outputs.fcd", False), ("outputs.precision", 3),
                               ("detectors.interval_s", 5.0)], check_with_sumo=False)
    assert (given.seed, given.outputs.fcd, given.outputs.precision) == (7, False, 3)
    assert given.detectors.interval_s == 5.0
    with pytest.raises(ScenarioError, match=r"seed: got 2147483648, expected a whole number <= 2147483647"):
        load_sumocfg(CFG, [("seed", 2**31)], check_with_sumo=False)


# --- no rule declared outside the schema ---------------------------------------------------------

READERS = ("loader.py", "sumocfg.py", "checks.py")


@pytest.mark.parametrize("module", READERS)
def test_the_readers_declare_no_choice_or_bound_of_their_own(module):
    """A literal passed as ``choices``, ``minimum`` or ``maximum`` would be a second
    declaration of a key's rule beside the schema's."""
    tree = ast.parse((ROOT / "sumo_platoon" / "scenario" / module).read_text())
    literals = [
        (node.lineno, kw.arg) for node in ast.walk(tree) if isinstance(node, ast.Call)
        for kw in node.keywords if kw.arg in ("choices", "minimum", "maximum")
        and isinstance(kw.value, ast.Constant | ast.Tuple | ast.List | ast.BinOp)
        and not (isinstance(kw.value, ast.Constant) and kw.value.value is None)
    ]
    assert literals == []


def test_a_sumocfg_run_uses_the_seed_and_outputs_it_is_given(tmp_path):
    """Real SUMO on the example configuration (5 s): --set seed and [outputs] reach SUMO's
    options, where the reader used to drop them (seed 42 and an FCD file either way)."""
    out = tmp_path / "run"
    proc = subprocess.run(
        [sys.executable, "-m", "sumo_platoon", "run", str(CFG), "--out", str(out), "--no-moe",
         "--set", "duration_s=5", "--set", "seed=7", "--set", "outputs.fcd=false",
         "--set", "outputs.precision=3"], capture_output=True, text=True, timeout=300, cwd=ROOT)
    assert proc.returncode == 0, proc.stderr
    manifest = json.loads((out / "manifest.json").read_text())
    assert manifest["status"] == "ok" and manifest["seed"] == 7
    assert not list(out.glob("fcd*"))
    options = "".join(p.read_text() for p in out.glob("*.sumocfg"))
    assert '<seed value="7"/>' in options and '<precision value="3"/>' in options


def test_a_key_whose_bound_cannot_be_checked_is_refused_when_declared():
    assert Key("list[float]", maximum="MAX_DETECTORS", bound="size").limit == 1000
    assert Key("int", maximum="MAX_SEED").limit == 2**31 - 1
    with pytest.raises(ValueError, match="an array's maximum is its length"):
        Key("list[float]", maximum="MAX_DETECTORS")
    with pytest.raises(ValueError, match="'size' needs a maximum"):
        Key("int", bound="size")
    with pytest.raises(ValueError, match="Key.bound = 'cap'"):
        Key("int", maximum="MAX_SEED", bound="cap")
    with pytest.raises(ValueError, match="not a constant of limits"):
        Key("int", maximum="MAX_SEEDS")
