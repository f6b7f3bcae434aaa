"""Bounded inputs (sumo_platoon/limits.py) and the one override mechanism (scenario/schema.py,
scenario/overrides.py): every limit refused just above and accepted at or below it, with the
key, the value and the limit named; no SUMO run here (each case is refused before)."""

from __future__ import annotations

import ast
import json
import math
import os
import time
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from sumo_platoon import limits
from sumo_platoon.core.profiles import profile_from_dict
from sumo_platoon.errors import OutputReadError, ProfileError, ScenarioError, SumoPlatoonError
from sumo_platoon.measures.run import read_manifest
from sumo_platoon.scenario import apply_overrides, load_scenario, scenario_from_dict
from sumo_platoon.scenario.overrides import parse_value
from sumo_platoon.scenario.schema import SCHEMA, leaves, markdown_table
from sumo_platoon.scenario.vtype_attributes import check_car_following_params, known_attributes
from sumo_platoon.studies.runner import settle
from sumo_platoon.studies.sweep import check_points, sweep_from_dict, toml_literal

ROOT = Path(__file__).resolve().parent.parent
GOOD = ROOT / "scenarios" / "scenario2-hybrid.toml"
RAW = {"name": "x", "network": "networks/corridor.net.xml", "start_position_m": 500.0,
       "platoon": [{"preset": "hybrid-5.2"}]}


def _refused(raw: dict) -> ScenarioError:
    with pytest.raises(ScenarioError) as info:
        scenario_from_dict(raw, base_dir=ROOT, file="x.toml")
    return info.value


# --- integers and digits ------------------------------------------------------------------------

@pytest.mark.parametrize("value", [0, 7, -7, 10**15 - 1, 10**15, 2**64, 10**399, -(10**400) + 1])
def test_integer_digits_without_text_agree_with_str(value):
    assert limits.integer_digits(value) == len(str(abs(value)))


def test_an_integer_of_400_digits_is_refused_with_its_key_not_an_overflow():
    err = _refused({**RAW, "duration_s": 10**399})
    assert err.key == "duration_s" and "400 digits" in str(err) and "MAX_INTEGER_DIGITS" in str(err)
    err = _refused({**RAW, "platoon": [{"preset": "hybrid-5.2", "n": 10**23}]})
    assert err.key == "platoon[0].n" and "24 digits" in str(err)


def test_a_5000_digit_integer_in_a_set_value_is_a_message():
    # beyond Python's 4,300-digit limit tomllib itself raises ValueError
    with pytest.raises(ScenarioError) as info:
        load_scenario(GOOD, ["platoon.n=" + "9" * 5000])
    assert info.value.key == "platoon.n" and "5,000 characters" in str(info.value)


# --- sizes of the simulation: both sides of each limit ------------------------------------------

def test_platoon_size_limit_both_sides():
    n = limits.MAX_PLATOON_SIZE
    err = _refused({**RAW, "platoon": [{"preset": "hybrid-5.2", "n": n + 1}]})
    assert err.key == "platoon[0].n" and f"{n + 1:,}" in str(err) and "MAX_PLATOON_SIZE" in str(err)
    # n itself passes the size check (and is then refused by the vehicle total: n + vehicle 0)
    err = _refused({**RAW, "platoon": [{"preset": "hybrid-5.2", "n": n}]})
    assert "MAX_VEHICLES" in str(err) and f"{n + 1:,}" in str(err)


def test_vehicle_total_counts_every_platoon_and_leader():
    tables = [{"preset": "hybrid-5.2", "n": 5000}] * 4  # 20,000 members + 1 leader
    err = _refused({**RAW, "platoon": tables, "start_position_m": 7000.0})
    assert err.key == "platoon" and "20,001" in str(err) and "4 platoon(s)" in str(err)


def test_steps_limit_both_sides():
    step = 0.1
    at = limits.MAX_STEPS * step
    assert limits.check_steps(at, step) == limits.MAX_STEPS
    with pytest.raises(limits.LimitError, match="MAX_STEPS"):
        limits.check_steps(at * 1.001, step)
    err = _refused({**RAW, "duration_s": 1e12})
    assert err.key == "duration_s" and "1e+12 s" in str(err) and "10,000,000 steps" in str(err)


@pytest.mark.parametrize("step", [0.0, -1.0, math.nan, math.inf])
def test_a_step_that_is_not_a_positive_finite_number(step):
    with pytest.raises(limits.LimitError, match="step_s: got"):
        limits.check_steps(10.0, step)


def test_detector_count_and_array_length_both_sides():
    at = [float(k) for k in range(limits.MAX_DETECTORS)]
    err = _refused({**RAW, "detectors": {"positions_m": [*at, 7999.5]}})
    assert err.key == "detectors.positions_m" and "1,001 positions" in str(err)
    assert "MAX_DETECTORS" in str(err)
    accepted = scenario_from_dict({**RAW, "detectors": {"positions_m": at}}, base_dir=ROOT,
                                  file="x.toml")
    assert len(accepted.detectors.positions_m) == limits.MAX_DETECTORS
    limits.check_tree(list(range(limits.MAX_ARRAY_ITEMS)), None)
    with pytest.raises(limits.LimitError, match="MAX_ARRAY_ITEMS"):
        limits.check_tree({"grid": list(range(limits.MAX_ARRAY_ITEMS + 1))}, None)


def test_reference_integrator_size_both_sides():
    limits.check_reference_size(1000, limits.MAX_REFERENCE_VEHICLE_STEPS // 1000 - 1)
    with pytest.raises(limits.LimitError, match="MAX_REFERENCE_VEHICLE_STEPS"):
        limits.check_reference_size(1000, limits.MAX_REFERENCE_VEHICLE_STEPS // 1000)


# --- nesting ------------------------------------------------------------------------------------

def test_toml_nested_thousands_deep_is_refused_not_a_recursion_error(tmp_path):
    arrays = tmp_path / "arrays.toml"
    arrays.write_text("x = " + "[" * 5000 + "]" * 5000 + "\n")
    tables = tmp_path / "tables.toml"
    tables.write_text("[" + ".".join(["a"] * 3000) + "]\nx = 1\n")
    shallow = tmp_path / "shallow.toml"
    shallow.write_text("x = " + "[" * 40 + "]" * 40 + "\n")
    for path in (arrays, tables, shallow):
        t0 = time.perf_counter()
        with pytest.raises(ScenarioError) as info:
            load_scenario(path)
        assert time.perf_counter() - t0 < 2.0
        assert info.value.file == str(path) and "MAX_NESTING_DEPTH" in str(info.value)


def test_nesting_at_the_limit_passes_the_tree_check():
    deep: list = []
    node = deep
    for _ in range(limits.MAX_NESTING_DEPTH - 1):
        node.append([])
        node = node[0]
    limits.check_tree(deep, None)
    with pytest.raises(limits.LimitError, match="MAX_NESTING_DEPTH"):
        limits.check_tree([deep], None)


def test_a_manifest_nested_thousands_deep_or_too_large(tmp_path):
    (tmp_path / "manifest.json").write_text("[" * 100_000 + "]" * 100_000)
    with pytest.raises(OutputReadError, match="nested too deep"):
        read_manifest(tmp_path)
    with open(tmp_path / "manifest.json", "wb") as handle:
        handle.truncate(limits.MAX_JSON_FILE_BYTES + 1)  # sparse: no disk used
    with pytest.raises(OutputReadError, match="MAX_JSON_FILE_BYTES"):
        read_manifest(tmp_path)


def test_done_json_holding_a_number_is_no_record(tmp_path):
    (tmp_path / "done.json").write_text("1")
    doc = settle(tmp_path, returncode=0)
    assert doc["status"] == "failed" and doc["returncode"] == 0


# --- leader profile CSVs ------------------------------------------------------------------------

def _csv(path: Path) -> ProfileError:
    with pytest.raises(ProfileError) as info:
        profile_from_dict({"name": "csv", "path": str(path)}).check(1.0, 0.1)
    return info.value


def test_profile_csv_of_a_gigabyte_or_dev_zero_is_refused_after_a_bounded_read(tmp_path):
    big = tmp_path / "big.csv"
    with open(big, "wb") as handle:
        handle.truncate(2**30)
    for path in (big, Path("/dev/zero")):
        t0 = time.perf_counter()
        err = _csv(path)
        assert time.perf_counter() - t0 < 5.0
        assert str(path) in str(err) and "MAX_PROFILE_CSV_BYTES" in str(err)


def test_profile_csv_field_limit_both_sides(tmp_path):
    long = tmp_path / "long.csv"
    long.write_text("time_s,speed_mps\n0," + "1" * 200_000 + "\n1,20\n")
    err = _csv(long)
    assert "line 2" in str(err) and "MAX_CSV_FIELD_CHARS" in str(err)
    ok = tmp_path / "ok.csv"
    ok.write_text("time_s,speed_mps\n0," + "0" * (limits.MAX_CSV_FIELD_CHARS - 2) + "20\n"
                  "1,20\n")
    profile = profile_from_dict({"name": "csv", "path": str(ok)})
    assert profile.initial_speed_mps == pytest.approx(20.0)


def test_profile_csv_with_a_nul_byte(tmp_path):
    nul = tmp_path / "nul.csv"
    nul.write_bytes(b"time_s,speed_mps\n0,20\n1,\0\n")
    assert "line 3" in str(_csv(nul)) and "NUL" in str(_csv(nul))


def test_leader_speed_limit_both_sides(tmp_path):
    ramp = tmp_path / "ramp.csv"
    ramp.write_text("time_s,speed_mps\n0,20\n100,1000\n")
    with pytest.raises(ProfileError) as info:
        profile_from_dict({"name": "csv", "path": str(ramp)}).check(100.0, 0.1)
    # 20 + 9.8 t m/s passes 60 m/s first at t = 4.1 s (60.18 m/s)
    assert "60.180 m/s at t = 4.1 s" in str(info.value) and "MAX_LEADER_SPEED_MPS" in str(info.value)
    assert "maxSpeed" in str(info.value)
    profile_from_dict({"name": "csv", "path": str(ramp)}).check(4.0, 0.1)  # 59.2 m/s: accepted
    with pytest.raises(ScenarioError, match="MAX_LEADER_SPEED_MPS"):
        scenario_from_dict({**RAW, "leader": {"kind": "sumo", "initial_speed_mps": 61.0}},
                           base_dir=ROOT, file="x.toml")


# --- SUMO car-following attributes from SUMO's XSD ------------------------------------------------

def test_car_following_attributes_come_from_sumos_schema():
    idm, krauss = known_attributes("IDM"), known_attributes("Krauss")
    assert idm is not None and krauss is not None
    assert {"accel", "decel", "tau", "delta", "maxSpeed", "minGap"} <= idm
    assert "sigma" in krauss and "sigma" not in idm and "delta" not in krauss
    with pytest.raises(ScenarioError) as info:
        check_car_following_params("IDM", {"acel": 1.5})
    assert info.value.key == "acel" and "did you mean 'accel'?" in str(info.value)
    check_car_following_params("IDM", {"accel": 1.5, "delta": 4.0, "maxSpeed": 30.0})


def test_misspelt_leader_parameter_is_refused_at_its_key():
    raw = {**RAW, "leader": {"kind": "sumo", "car_following_model": "IDM",
                             "car_following_params": {"acel": 1.5}}}
    err = _refused(raw)
    assert err.key == "leader.car_following_params.acel" and "did you mean 'accel'?" in str(err)


# --- sweeps: every point checked first, a bad one fails alone --------------------------------------

def test_a_sweep_point_past_a_limit_fails_alone(tmp_path):
    spec = sweep_from_dict({"base": str(GOOD), "backend": "reference",
                            "grid": {"platoon.n": [4, 10**23, 30_000, 5]}}, tmp_path / "s.toml")
    points = spec.points()
    errors = check_points(points)
    assert set(errors) == {points[1].point_id, points[2].point_id}
    assert "MAX_INTEGER_DIGITS" in errors[points[1].point_id]
    assert "MAX_PLATOON_SIZE" in errors[points[2].point_id]


def test_a_reference_sweep_point_too_large_for_memory_fails_alone(tmp_path):
    spec = sweep_from_dict({"base": str(GOOD), "backend": "reference",
                            "grid": {"platoon.n": [5, 500]},
                            "fixed": {"duration_s": 3000.0, "start_position_m": 7900.0}},
                           tmp_path / "s.toml")
    points = spec.points()
    errors = check_points(points)
    assert list(errors) == [points[1].point_id]
    assert "MAX_REFERENCE_VEHICLE_STEPS" in errors[points[1].point_id]


def test_sweep_point_count_is_bounded_before_the_product_is_built(tmp_path):
    grid = {f"k{i}": list(range(100)) for i in range(4)}  # 10^8 points
    spec = sweep_from_dict({"base": str(GOOD), "grid": grid}, tmp_path / "s.toml")
    t0 = time.perf_counter()
    with pytest.raises(ScenarioError, match="MAX_SWEEP_POINTS"):
        spec.points()
    assert time.perf_counter() - t0 < 1.0


def test_a_huge_platoons_count_fails_before_the_tables_are_copied(tmp_path):
    spec = sweep_from_dict({"base": str(GOOD), "backend": "reference",
                            "grid": {"platoons": [1, 10**12]}}, tmp_path / "s.toml")
    points = spec.points()
    errors = check_points(points)
    assert list(errors) == [points[1].point_id] and "MAX_PLATOONS" in errors[points[1].point_id]


# --- one override mechanism ------------------------------------------------------------------

_BASE = {"name": "x", "platoon": [{"system": "hybrid", "n": 5}, {"system": "cs", "n": 5}],
         "leader": {"kind": "profile", "profile": {"name": "scenario2"}}}
_VALUES = st.one_of(st.integers(-10**6, 10**6), st.floats(allow_nan=False, width=64),
                    st.booleans(), st.text(alphabet="abcxyz-_ ", min_size=1, max_size=8),
                    st.lists(st.floats(allow_nan=False, allow_infinity=False), max_size=3))
_KEYS = st.sampled_from(["platoon.n", "platoon[1].cs.lam", "duration_s", "detectors.positions_m",
                         "leader.profile.name", "leader.profile.period_s", "outputs.fcd",
                         "background.speed_mps", "name"])


@settings(max_examples=150, deadline=None)
@given(st.dictionaries(_KEYS, _VALUES, max_size=4))
def test_structured_values_equal_their_set_texts(overrides):
    """A sweep's values applied as they are give what the same values typed after --set give
    (the text form is parsed into the very values): the two paths are one mechanism."""
    texts = [f"{k}={toml_literal(v)}" for k, v in overrides.items()]
    expected = apply_overrides(_BASE, texts)
    got = apply_overrides(_BASE, overrides)
    if any(isinstance(v, str) and v != v.strip() for v in overrides.values()):
        return  # a bare text is stripped on the command line, as before
    assert got == expected


def test_a_key_given_twice_keeps_its_last_value_at_its_last_place():
    texts = ["platoon.n=3", "platoon[1].n=4", "platoon.n=6"]
    out = apply_overrides(_BASE, texts)
    assert [p["n"] for p in out["platoon"]] == [6, 6]  # as applied one after the other


def test_overrides_name_key_value_and_did_you_mean_in_both_forms():
    with pytest.raises(ScenarioError) as info:
        apply_overrides(_BASE, {"platoon.nn": 7}, file="x.toml")
    assert info.value.key == "platoon.nn" and "platoon.nn = 7" in str(info.value)
    assert "did you mean 'n'?" in str(info.value)
    with pytest.raises(ScenarioError) as info:
        apply_overrides(_BASE, ["platoon.nn=7"], file="x.toml")
    assert "--set 'platoon.nn=7'" in str(info.value) and "did you mean 'n'?" in str(info.value)


def test_deep_or_huge_override_values_are_refused_before_they_are_copied():
    with pytest.raises(limits.LimitError, match="MAX_NESTING_DEPTH"):
        parse_value("[" * 3000 + "]" * 3000)
    with pytest.raises(ScenarioError, match="MAX_NESTING_DEPTH"):
        apply_overrides(_BASE, {"detectors.positions_m": json.loads("[" * 50 + "]" * 50)})


def test_sumocfg_accepts_structured_overrides():
    cfg = ROOT / "scenarios" / "user_sumocfg_example" / "example.sumocfg"
    a = load_scenario(cfg, {"platoon.cs.lam": 0.2, "duration_s": 30.0})
    b = load_scenario(cfg, ["platoon.cs.lam=0.2", "duration_s=30.0"])
    assert a == b and a.duration_s == 30.0


# --- the schema module ---------------------------------------------------------------------------

def _imports(path: Path) -> set[str]:
    """Every module ``path`` imports, at the top or inside a function."""
    tree = ast.parse(path.read_text())
    found = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.module:
            found.add(node.module)
        elif isinstance(node, ast.Import):
            found.update(a.name for a in node.names)
    return found


def test_schema_and_overrides_import_neither_loader_nor_sumocfg():
    scenario = ROOT / "sumo_platoon" / "scenario"
    loader, sumocfg = "sumo_platoon.scenario.loader", "sumo_platoon.scenario.sumocfg"
    assert not _imports(scenario / "schema.py") & {loader, sumocfg,
                                                   "sumo_platoon.scenario.overrides"}
    assert not _imports(scenario / "overrides.py") & {loader, sumocfg}
    assert "sumo_platoon.scenario.schema" in _imports(scenario / "sumocfg.py")
    stability = scenario / "platoon_overrides.py"  # moved from stability/overrides.py
    assert "sumo_platoon.scenario.overrides" in _imports(stability)
    assert "tomllib" not in _imports(ROOT / "sumo_platoon" / "studies" / "sweep.py")


def test_every_schema_leaf_has_a_type_and_every_limit_exists():
    keys = dict(leaves())
    assert keys["platoon.n"].maximum == "MAX_PLATOON_SIZE" and keys["platoon.n"].default == 5
    assert keys["platoon.cs.lam"].type == "float" and keys["duration_s"].unit == "s"
    assert keys["background.speed_mps"].unit == "m/s"
    assert set(SCHEMA) >= {"platoon", "leader", "duration_s"}


def test_docs_key_table_is_current():
    text = (ROOT / "docs" / "scenarios.md").read_text()
    start, end = "<!-- schema-table:start -->", "<!-- schema-table:end -->"
    block = text.split(start, 1)[1].split(end, 1)[0].strip()
    if os.environ.get("SUMO_PLATOON_REGENERATE_DOCS") == "1":
        head, rest = text.split(start, 1)
        (ROOT / "docs" / "scenarios.md").write_text(
            f"{head}{start}\n{markdown_table()}\n{end}{rest.split(end, 1)[1]}")
        return
    assert block == markdown_table(), "SUMO_PLATOON_REGENERATE_DOCS=1 pytest tests/test_limits.py"


def test_limit_errors_are_package_errors():
    assert issubclass(limits.LimitError, SumoPlatoonError)
