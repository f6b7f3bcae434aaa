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


# --- the step a message suggests (checks.suggested_step_s), by hand ------------------------------

def test_the_suggested_step_is_the_largest_listed_step_that_divides_the_delay():
    from sumo_platoon.scenario.checks import suggested_step_s

    assert suggested_step_s(0.3, 0.1) == 0.1  # 3 steps of 0.1
    assert suggested_step_s(0.15, 0.1) == 0.05  # 1.5 of 0.1, 3 of 0.05
    assert suggested_step_s(0.06, 0.05) == 0.02  # 1.2 of 0.05, 3 of 0.02
    assert suggested_step_s(0.03, 0.05) == 0.01  # 0.6, 1.5, then 3 of 0.01
    assert suggested_step_s(0.015, 0.1) == 0.015  # 0.15, 0.3, 0.75, 1.5: none, the delay
    assert suggested_step_s(0.3, 0.05) == 0.05  # 0.1 is longer than the run's step


def test_the_suggested_step_may_exceed_the_runs_step_by_1e_12():
    from sumo_platoon.scenario.checks import suggested_step_s

    step = 0.1 - 1e-12
    assert step + 1e-12 == 0.1  # exactly at the tolerance: 0.1 still allowed
    assert suggested_step_s(0.2, step) == 0.1
    assert suggested_step_s(0.2, 0.1 - 0.995e-12) == 0.1
    assert suggested_step_s(0.2, 0.1 - 1.005e-12) == 0.05  # past it: the next one


def test_the_suggested_step_divides_the_delay_to_1e_9_of_the_steps_or_of_one_step():
    from sumo_platoon.scenario.checks import suggested_step_s

    # relative above one step: 3 steps off by 0.995e-9 x 3 divide, by 1.005e-9 x 3 not (and
    # then no listed step does: 6, 15, 30 steps are off by as much relatively)
    assert suggested_step_s(0.3 * (1 + 0.995e-9), 0.1) == 0.1
    off = 0.3 * (1 + 1.005e-9)
    assert suggested_step_s(off, 0.1) == off
    # absolute 1e-9 of a step at or below one step: 1 step off by 1.5e-9 does not divide
    # (relative to 1, not to 2), 0.5e-9 does
    off = 0.1 * (1 + 1.5e-9)
    assert suggested_step_s(off, 0.1) == off
    assert suggested_step_s(0.1 * (1 + 0.5e-9), 0.1) == 0.1
    # below one step the tolerance is still 1e-9 steps (not 1e-9 of the ratio): a delay of
    # 0.5e-9 steps rounds to 0 steps, and one of exactly 1e-9 steps too
    assert suggested_step_s(0.5e-10, 0.1) == 0.1
    assert 1e-10 / 0.1 == 1e-9
    assert suggested_step_s(1e-10, 0.1) == 0.1


# --- the delays on the step grid, the [comm] table and the delay buffers (scenario/checks.py) ----

def _g(g_s: float):
    from types import SimpleNamespace

    return SimpleNamespace(delays=SimpleNamespace(g_s=g_s))


def _delay_steps_refusal(g_s: float, step_s: float) -> str | None:
    from sumo_platoon.scenario.checks import Checker, _check_delay_steps

    try:
        _check_delay_steps(Checker(FILE), "platoon[0]", _g(g_s), step_s, False, {})
    except ScenarioError as err:
        assert err.key == "platoon[0].delays.compensation_delay_s"
        return str(err)
    return None


def test_g_is_a_whole_number_of_steps_to_1e_9_of_its_steps_or_of_one_step():
    # 3 steps of 0.1 s off by 0.995e-9 x 3 accepted, by 1.005e-9 x 3 refused
    assert _delay_steps_refusal(0.3 * (1 + 0.995e-9), 0.1) is None
    refused = _delay_steps_refusal(0.3 * (1 + 1.005e-9), 0.1)
    assert refused is not None and "is 3 steps of 0.1 s" in refused
    # one step: the tolerance is 1e-9 of a step (not 2e-9): 1.5e-9 off refused, 0.5e-9 not
    assert _delay_steps_refusal(0.1 * (1 + 1.5e-9), 0.1) is not None
    assert _delay_steps_refusal(0.1 * (1 + 0.5e-9), 0.1) is None
    # below one step, still 1e-9 of a step: 0.5e-9 and exactly 1e-9 steps round to 0 steps
    assert _delay_steps_refusal(0.5e-10, 0.1) is None
    assert 1e-10 / 0.1 == 1e-9 and _delay_steps_refusal(1e-10, 0.1) is None
    assert _delay_steps_refusal(0.15, 0.1) is not None  # 1.5 steps
    from sumo_platoon.scenario.checks import Checker, _check_delay_steps

    _check_delay_steps(Checker(FILE), "platoon[0]", _g(0.15), 0.1, True, {})  # interpolated


def _comm(table: dict, step_s: float = 0.1):
    from sumo_platoon.scenario.checks import Checker, comm_from_table

    return comm_from_table(Checker(FILE), table, step_s)


def _comm_refusal(table: dict, step_s: float = 0.1) -> ScenarioError:
    with pytest.raises(ScenarioError) as info:
        _comm(table, step_s)
    return info.value


def test_a_loss_probability_without_a_loss_model_means_independent_loss():
    assert _comm({}).loss_model == "none"  # neither given: no loss
    assert _comm({"loss_probability": 0}).loss_model == "none"
    assert _comm({"loss_probability": 0.0}).loss_model == "none"
    given = _comm({"loss_probability": 0.2})
    assert (given.loss_model, given.loss_probability) == ("bernoulli", 0.2)
    # 1 is a loss probability too (Bernoulli's refusal, not loss model none's)
    err = _comm_refusal({"loss_probability": 1.0})
    assert err.key == "comm.loss_probability" and "must be in [0, 1)" in str(err)
    err = _comm_refusal({"loss_probability": 1})
    assert "must be in [0, 1)" in str(err)
    # a loss model given is kept: none with a probability is refused, not made Bernoulli
    err = _comm_refusal({"loss_model": "none", "loss_probability": 0.1})
    assert err.key == "comm.loss_probability" and "loss_model 'none' loses nothing" in str(err)


def test_a_comm_error_without_a_field_names_the_comm_table():
    err = _comm_refusal({}, step_s=0.0)  # CommParams.steps' own refusal of the step
    assert err.key == "comm" and str(err) == f"{FILE}: comm: step_s = 0.0: must be finite and > 0"


def test_only_a_beacon_between_two_steps_gets_the_suggested_step():
    err = _comm_refusal({"beacon_period_s": 0.15})
    assert err.key == "comm.beacon_period_s"
    assert str(err).endswith(
        "must be a whole number (>= 1) of steps of 0.1 s; the run's step is 0.1 s: run at a "
        "step that divides it (--set step_s=0.05, or step_s = 0.05 in the scenario file)")
    err = _comm_refusal({"beacon_period_s": -0.1})  # another beacon error: no step to suggest
    assert err.key == "comm.beacon_period_s"
    assert str(err).endswith("must be > 0 (or none: every step)")
    err = _comm_refusal({"timeout_s": 0.1, "beacon_period_s": 0.2})  # another key
    assert err.key == "comm.timeout_s" and "run at a step" not in str(err)


def _params(size: int, g_s: float):
    from types import SimpleNamespace

    return SimpleNamespace(size=size, predecessors=1, delays=SimpleNamespace(g_s=g_s))


def test_the_delay_buffers_count_at_least_the_fleets_first_64_slots():
    import inspect

    from sumo_platoon.core.fleet import Fleet
    from sumo_platoon.scenario.checks import FLEET_START_CAPACITY, Checker, check_delay_buffers

    assert FLEET_START_CAPACITY == inspect.signature(Fleet).parameters["capacity"].default == 64
    ck = Checker(FILE)
    # 64 slots x (156,249 s / 0.5 s + 2) steps = 20,000,000 cells: exactly the limit
    check_delay_buffers(ck, [_params(1, 156_249.0)], 0.5, None, vehicles=1)
    with pytest.raises(ScenarioError, match=r"would hold 64 vehicles x 312,501 steps = "
                                            r"20,000,064 cells"):
        check_delay_buffers(ck, [_params(1, 156_249.5)], 0.5, None, vehicles=1)
    with pytest.raises(ScenarioError, match=r"would hold 65 vehicles x 312,500 steps"):
        check_delay_buffers(ck, [_params(1, 156_249.0)], 0.5, None, vehicles=65)


def test_the_delay_buffers_without_a_platoon_hold_two_steps():
    from sumo_platoon.scenario.checks import Checker, check_delay_buffers

    ck = Checker(FILE)
    check_delay_buffers(ck, [], 1.0, None, vehicles=10_000_000)  # 2 steps: 20,000,000 cells
    with pytest.raises(ScenarioError) as info:
        check_delay_buffers(ck, [], 1.0, None, vehicles=10_000_001)
    assert info.value.key == "platoon[0].delays.compensation_delay_s"
    assert ("the state history (look-ups of up to 0 s) would hold 10,000,001 vehicles x 2 "
            "steps = 20,000,002 cells") in str(info.value)


def test_the_delay_buffers_round_a_look_up_up_past_1e_9_of_a_step():
    from sumo_platoon.scenario.checks import Checker, check_delay_buffers

    ck = Checker(FILE)
    # 1 + 0.995e-9 steps is one step (3 rows with the 2 spare): 6,000,000 x 3 = 18,000,000
    check_delay_buffers(ck, [_params(1, 1 + 0.995e-9)], 1.0, None, vehicles=6_000_000)
    # 1 + 1.005e-9 steps needs a second one: 6,000,000 x 4 = 24,000,000, refused
    with pytest.raises(ScenarioError, match=r"6,000,000 vehicles x 4 steps"):
        check_delay_buffers(ck, [_params(1, 1 + 1.005e-9)], 1.0, None, vehicles=6_000_000)


def test_the_delay_buffers_add_the_links_timeout_and_two_steps():
    from sumo_platoon.comm.params import CommParams
    from sumo_platoon.scenario.checks import Checker, check_delay_buffers

    ck, comm = Checker(FILE), CommParams()  # timeout 0.5 s: 5 steps of 0.1 s
    # g = 1 s: 10 steps + 2, and the timeout's 5 + 2: 19 steps
    check_delay_buffers(ck, [_params(1, 1.0)], 0.1, comm, vehicles=1_052_631)  # 19,999,989
    with pytest.raises(ScenarioError) as info:
        check_delay_buffers(ck, [_params(1, 1.0)], 0.1, comm, vehicles=1_052_632)
    assert info.value.key == "platoon[0].delays.compensation_delay_s"
    assert ("(look-ups of up to 1 s plus the link's timeout, 0.5 s) would hold 1,052,632 "
            "vehicles x 19 steps = 20,000,008 cells") in str(info.value)


def test_the_link_ring_holds_two_links_a_slot_for_the_largest_latency_and_one_step():
    from sumo_platoon.comm.params import CommParams
    from sumo_platoon.scenario.checks import Checker, check_delay_buffers

    ck = Checker(FILE)

    def comm(latency_s):  # at 0.01 s: 156,249 and 156,250 steps of latency, 156,300 timeout
        return CommParams(latency_max_s=latency_s, timeout_s=1563.0)

    # 2 x 64 links x (156,249 + 1) steps = 20,000,000 cells: exactly the limit
    check_delay_buffers(ck, [_params(1, 1.0)], 0.01, comm(1562.49), vehicles=1)
    with pytest.raises(ScenarioError) as info:
        check_delay_buffers(ck, [_params(1, 1.0)], 0.01, comm(1562.5), vehicles=1)
    assert info.value.key == "comm.latency_max_s"
    assert ("the link model's ring of messages in flight would hold 128 links x 156,251 steps "
            "= 20,000,128 cells") in str(info.value)


def test_the_history_refusal_names_the_timeout_only_when_it_needs_more_steps_than_the_delays():
    from sumo_platoon.comm.params import CommParams
    from sumo_platoon.scenario.checks import Checker, check_delay_buffers

    ck = Checker(FILE)
    # g = 1 s: 10 + 2 steps; a 1 s timeout: 10 + 2 as many, so the platoon's delay is named
    with pytest.raises(ScenarioError) as info:
        check_delay_buffers(ck, [_params(1, 1.0)], 0.1, CommParams(timeout_s=1.0),
                            vehicles=833_334)
    assert info.value.key == "platoon[0].delays.compensation_delay_s"
    assert "833,334 vehicles x 24 steps" in str(info.value)
    with pytest.raises(ScenarioError) as info:  # 1.1 s: 11 + 2 steps, more than 12
        check_delay_buffers(ck, [_params(1, 1.0)], 0.1, CommParams(timeout_s=1.1),
                            vehicles=833_334)
    assert info.value.key == "comm.timeout_s"
    assert "833,334 vehicles x 25 steps" in str(info.value)
