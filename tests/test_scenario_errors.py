"""Bad scenario input gets a precise ScenarioError: file, key path, value, what was expected.

The table of cases and messages in docs/scenarios.md is generated from CASES below; to
refresh it after changing a message, run ``python tests/test_scenario_errors.py``.
"""

from __future__ import annotations

import copy
import re
import subprocess
import sys
from pathlib import Path

import pytest
import sumolib
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from sumo_platoon.errors import ScenarioError
from sumo_platoon.scenario import load_scenario, scenario_from_dict

ROOT = Path(__file__).resolve().parent.parent
CORRIDOR = ROOT / "networks" / "corridor.net.xml"
DOCS = ROOT / "docs" / "scenarios.md"
FILE = "bad.toml"
BASE = {
    "name": "bad",
    "network": "networks/corridor.net.xml",
    "start_position_m": 500.0,
    "platoon": [{"system": "hybrid", "preset": "hybrid-5.2"}, {"system": "cs"}],
    "leader": {"kind": "profile", "profile": {"name": "scenario2"}},
}


def _set(path: str, value, base: dict | None = None):
    """A raw scenario: BASE with ``path`` (dotted, [k] for arrays) set; value None deletes."""
    raw = copy.deepcopy(BASE if base is None else base)
    parts = re.findall(r"([^.\[\]]+)(?:\[(\d+)\])?", path)
    target = raw
    for name, index in parts[:-1]:
        target = target.setdefault(name, {})
        if index:
            target = target[int(index)]
        if not isinstance(target, dict):
            return raw  # an earlier change replaced the table by a scalar
    name, index = parts[-1]
    if value is None:
        target.pop(name, None)
    elif index:
        target[name][int(index)] = value
    else:
        target[name] = value
    return raw


# (description, raw dict, key the error must name, fragments the message must contain)
CASES = [
    ("misspelt top-level key", _set("duraton_s", 60), "duraton_s", ["did you mean 'duration_s'"]),
    ("misspelt platoon key", _set("platoon[1].sytem", "cs"), "platoon[1].sytem",
     ["did you mean 'system'"]),
    ("misspelt table key", _set("platoon[1].cs", {"lamda": 0.1}), "platoon[1].cs.lamda",
     ["did you mean 'lam'"]),
    ("size as text", _set("platoon[0].n", "five"), "platoon[0].n",
     ["'five' (string)", "expected a whole number"]),
    ("size as a float", _set("platoon[0].n", 5.5), "platoon[0].n", ["5.5", "expected a whole number"]),
    ("number in quotes", _set("duration_s", "60"), "duration_s",
     ["'60' (string)", "without quotes"]),
    ("[platoon] instead of [[platoon]]", _set("platoon", {"system": "cs"}), "platoon",
     ["write [[platoon]]"]),
    ("size zero", _set("platoon[0].n", 0), "platoon[0].n", ["expected a whole number >= 1"]),
    ("boolean for a number", _set("step_s", True), "step_s", ["(boolean)", "expected a number"]),
    ("negative step", _set("step_s", -0.1), "step_s", ["-0.1", "expected a number > 0"]),
    ("infinite gain", _set("platoon[1].cs", {"lam": float("inf")}), "platoon[1].cs.lam",
     ["inf", "finite"]),
    ("NaN duration", _set("duration_s", float("nan")), "duration_s", ["nan", "finite"]),
    ("duration shorter than a step", _set("duration_s", 0.05), "duration_s",
     ["shorter than one step"]),
    ("params rule: 1 + q3 <= 0", _set("platoon[1].cs", {"q3": -2.0}), "platoon[1].cs.q3",
     ["1 + q3 must be > 0"]),
    ("params rule: zero length", _set("platoon[0].vehicle", {"length_m": 0.0}),
     "platoon[0].vehicle.length_m", ["must be > 0"]),
    ("params rule: g below the paper's bound", _set("platoon[0].delays",
     {"compensation_delay_s": 0.05}), "platoon[0].delays.compensation_delay_s", ["g >="]),
    ("r larger than the platoon allows", _set("platoon[1]", {"system": "ctg", "n": 2, "r": 3}),
     "platoon[1].r", ["exceeds", "platoon of 2"]),
    ("r on a hybrid platoon", _set("platoon[0].r", 3), "platoon[0].r", ["leader-predecessor"]),
    ("g not a whole number of steps", _set("platoon[0].delays", {"compensation_delay_s": 0.15}),
     "platoon[0].delays.compensation_delay_s", ["1.5 steps of 0.1 s", "interpolate_delays"]),
    ("default g not a whole number of steps", _set("platoon[0].delays", {"sensor_delay_s": 0.25}),
     "platoon[0].delays.compensation_delay_s", ["g defaults to max", "2.5 steps"]),
    ("unknown system", _set("platoon[0]", {"system": "hybird"}), "platoon[0].system",
     ["'hybird'", "did you mean 'hybrid'"]),
    ("unknown preset", _set("platoon[0].preset", "hybrid-5.3"), "platoon[0].preset",
     ["did you mean 'hybrid-5.2'"]),
    ("system contradicts preset", _set("platoon[0].system", "cs"), "platoon[0].system",
     ["preset 'hybrid-5.2' is a 'hybrid' platoon"]),
    ("platoon without system or preset", _set("platoon[1]", {"n": 3}), "platoon[1]",
     ["needs a system"]),
    ("no platoon", _set("platoon", None), "platoon", ["at least one platoon"]),
    ("platoon not an array", _set("platoon", 5), "platoon", ["expected an array"]),
    ("leader not a table", _set("leader", "fast"), "leader", ["expected a table"]),
    ("unknown profile", _set("leader.profile", {"name": "scenario3"}), "leader.profile.name",
     ["did you mean 'scenario"]),
    ("misspelt profile parameter", _set("leader.profile", {"name": "scenario2", "cruise_sped": 25}),
     "leader.profile.cruise_sped", ["did you mean 'cruise_speed'"]),
    ("profile drives the speed negative", _set("leader.profile",
     {"name": "scenario1", "initial_speed": 2.0}), "leader.profile", ["negative"]),
    ("unknown leader kind", _set("leader.kind", "human"), "leader.kind",
     ["expected one of profile, sumo"]),
    ("car-following model typo", _set("leader", {"kind": "sumo", "car_following_model": "IDN"}),
     "leader.car_following_model", ["did you mean 'IDM'"]),
    ("SUMO options on a profile leader", _set("leader.car_following_model", "IDM"),
     "leader.car_following_model", ["only with leader.kind = 'sumo'"]),
    ("negative SUMO leader speed", _set("leader", {"kind": "sumo", "initial_speed_mps": -1}),
     "leader.initial_speed_mps", ["expected a number >= 0"]),
    ("detector beyond the corridor", _set("detectors", {"positions_m": [9000.0]}),
     "detectors.positions_m[0]", ["9000", "beyond the end of the corridor", "8000 m"]),
    ("negative detector position", _set("detectors", {"positions_m": [1000.0, -5.0]}),
     "detectors.positions_m[1]", ["expected a number >= 0"]),
    ("zero detector interval", _set("detectors", {"interval_s": 0}), "detectors.interval_s",
     ["expected a number > 0"]),
    ("start too close to the corridor's start", _set("start_position_m", 100.0),
     "start_position_m", ["expected start_position_m >="]),
    ("start beyond the corridor", _set("start_position_m", 9000.0), "start_position_m",
     ["beyond the end of the corridor"]),
    ("missing network", _set("network", None), "network", ["missing"]),
    ("network file absent", _set("network", "networks/nowhere.net.xml"), "network",
     ["does not exist"]),
    ("unknown route edge", _set("route_edges", ["corridr"]), "route_edges",
     ["'corridr'", "did you mean 'corridor'"]),
    ("CAV lane index on a general lane", _set("cav_lane_index", 1), "cav_lane_index",
     ["does not allow vClass custom1"]),
    ("unknown FCD format", _set("outputs", {"fcd_format": "csv"}), "outputs.fcd_format",
     ["expected one of parquet, xml"]),
    ("zero output precision", _set("outputs", {"precision": 0}), "outputs.precision",
     ["expected a whole number >= 1"]),
    ("SUMO option the scenario owns", _set("sumo_args", ["--step-length", "0.5"]), "sumo_args[0]",
     ["use step_s"]),
    ("unknown step method", _set("step_method", "rk4"), "step_method",
     ["expected one of ballistic, euler"]),
    ("unit suffix left out", _set("duration", 60), "duration", ["did you mean 'duration_s'"]),
    ("wrong unit suffix", _set("background", {"speed_kmh": 90}), "background.speed_kmh",
     ["did you mean 'speed_mps'"]),
    ("absurdly long run", _set("duration_s", 3.2e9), "duration_s", ["steps", "at most"]),
    ("misspelt [comm] key", _set("comm", {"loss_probabilty": 0.1}), "comm.loss_probabilty",
     ["did you mean 'loss_probability'"]),
    ("loss that never delivers", _set("comm", {"loss_probability": 1.0}), "comm.loss_probability",
     ["1.0", "must be in [0, 1)"]),
    ("timeout shorter than a beacon", _set("comm", {"beacon_period_s": 0.5, "timeout_s": 0.3}),
     "comm.timeout_s", ["0.3", "shorter than one beacon period"]),
]


def _message(raw) -> ScenarioError:
    with pytest.raises(ScenarioError) as info:
        scenario_from_dict(raw, base_dir=ROOT, file=FILE)
    return info.value


@pytest.mark.parametrize(("what", "raw", "key", "fragments"), CASES, ids=[c[0] for c in CASES])
def test_bad_input_gets_a_precise_message(what, raw, key, fragments):
    err = _message(raw)
    assert err.file == FILE and err.key == key, str(err)
    text = str(err)
    assert text.startswith(f"{FILE}: {key}: ")
    for fragment in fragments:
        assert fragment in text, text


def test_the_base_of_the_bad_cases_is_good():
    s = scenario_from_dict(copy.deepcopy(BASE), base_dir=ROOT, file=FILE)
    assert [p.params.system for p in s.platoons] == ["hybrid", "cs"]


def test_network_without_a_cav_lane_is_refused(tmp_path):
    (tmp_path / "n.nod.xml").write_text(
        '<nodes><node id="a" x="0" y="0"/><node id="b" x="1000" y="0"/></nodes>')
    (tmp_path / "n.edg.xml").write_text(
        '<edges><edge id="e" from="a" to="b" numLanes="2" speed="30"/></edges>')
    subprocess.run([sumolib.checkBinary("netconvert"), "-n", "n.nod.xml", "-e", "n.edg.xml",
                    "-o", "n.net.xml"], cwd=tmp_path, check=True, capture_output=True)
    raw = _set("network", str(tmp_path / "n.net.xml"))
    err = _message(raw)
    assert err.key == "network" and "has no lane reserved for CAVs" in str(err)


def test_file_level_errors_name_the_file(tmp_path):
    bad = tmp_path / "syntax.toml"
    bad.write_text('name = "x"\n[[platoon]\n')
    with pytest.raises(ScenarioError, match=r"syntax\.toml: not valid TOML"):
        load_scenario(bad)
    with pytest.raises(ScenarioError, match=r"missing\.toml: cannot read"):
        load_scenario(tmp_path / "missing.toml")
    with pytest.raises(ScenarioError, match=r"expected a \.toml scenario or a \.sumocfg"):
        load_scenario(tmp_path / "x.yaml")
    typo = tmp_path / "typo.toml"
    typo.write_text(f'network = "{CORRIDOR}"\nstart_position_m = 500\n[[platoon]]\n'
                    'system = "hybrid"\nsize = 5\n')
    with pytest.raises(ScenarioError) as info:
        load_scenario(typo)
    assert info.value.file == str(typo) and info.value.key == "platoon[0].size"
    assert "unknown key 'size' in [platoon[0]]" in str(info.value)


_leaf = st.one_of(
    st.none(), st.booleans(), st.integers(-10**6, 10**6),
    st.floats(allow_nan=True, allow_infinity=True), st.text(max_size=8),
    st.lists(st.floats(-1e4, 1e4), max_size=3), st.dictionaries(st.text(max_size=5),
                                                                 st.integers(), max_size=2),
)
_KEYS = ["step_s", "duration_s", "start_position_m", "platoon[0].n", "platoon[0].r",
         "platoon[1].cs", "platoon[0].ctg", "platoon[0].delays", "leader.profile",
         "leader.kind", "detectors", "outputs", "sumo_args", "chained", "platoon[0].system",
         "interpolate_delays", "background"]


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(st.tuples(st.sampled_from(_KEYS), _leaf), min_size=1, max_size=3))
def test_arbitrary_values_give_a_scenario_or_a_scenario_error(changes):
    raw = copy.deepcopy(BASE)
    for key, value in changes:
        raw = _set(key, value, raw)
    try:
        scenario_from_dict(raw, base_dir=ROOT, file=FILE)
    except ScenarioError as err:
        assert str(err).startswith(f"{FILE}: ")


def render_table() -> str:
    rows = ["| bad input | message |", "|---|---|"]
    for what, raw, _key, _fragments in CASES:
        try:
            scenario_from_dict(raw, base_dir=ROOT, file=FILE)
            text = "(accepted)"
        except ScenarioError as err:
            text = str(err).replace(str(ROOT) + "/", "").replace("|", "\\|")
        rows.append(f"| {what} | `{text}` |")
    return "\n".join(rows)


_START, _END = "<!-- bad-inputs:start -->", "<!-- bad-inputs:end -->"


def test_docs_table_of_bad_inputs_is_current():
    text = DOCS.read_text()
    block = text.split(_START, 1)[1].split(_END, 1)[0].strip()
    assert block == render_table(), "run: python tests/test_scenario_errors.py"
    assert len(CASES) >= 25


if __name__ == "__main__":  # regenerate the docs table
    text = DOCS.read_text()
    head, rest = text.split(_START, 1)
    tail = rest.split(_END, 1)[1]
    DOCS.write_text(f"{head}{_START}\n{render_table()}\n{_END}{tail}")
    sys.exit(0)
