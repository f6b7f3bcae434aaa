"""The user-sumocfg path: platoons declared with <param> entries, read into a Scenario."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from sumo_platoon.errors import ScenarioError
from sumo_platoon.scenario import load_scenario

ROOT = Path(__file__).resolve().parent.parent
EXAMPLE = ROOT / "scenarios" / "user_sumocfg_example"


@pytest.fixture()
def example(tmp_path):
    dst = tmp_path / "ex"
    shutil.copytree(EXAMPLE, dst)
    return dst


def _patch(folder: Path, old: str, new: str, name: str = "example.rou.xml") -> None:
    path = folder / name
    text = path.read_text()
    assert old in text, old
    path.write_text(text.replace(old, new, 1))


def _error(folder: Path, overrides=()) -> ScenarioError:
    with pytest.raises(ScenarioError) as info:
        load_scenario(folder / "example.sumocfg", overrides)
    return info.value


def test_overrides_apply_on_the_sumocfg_path(example):
    s = load_scenario(example / "example.sumocfg",
                      ["platoon[1].cs.lam=0.3", "detectors.positions_m=[1500]"])
    assert s.platoons[1].params.cs.lam == 0.3 and s.detectors.positions_m == (1500.0,)


CASES = [
    ("unknown system", '<param key="platoon.system" value="cs"/>',
     '<param key="platoon.system" value="constant-spacing"/>',
     "vType 'cav_cs', <param key=\"platoon.system\">", ["unknown platoon system 'constant-spacing'"]),
    ("unknown key", '<param key="platoon.cs.lam" value="0.2"/>',
     '<param key="platoon.cs.lamda" value="0.2"/>',
     "vType 'cav_cs', <param key=\"platoon.cs.lamda\">", ["did you mean 'platoon.cs.lam'"]),
    ("bad gain", '<param key="platoon.cs.lam" value="0.2"/>',
     '<param key="platoon.cs.lam" value="-inf"/>',
     "vType 'cav_cs', <param key=\"platoon.cs.lam\">", ["finite"]),
    ("bad rule", '<param key="platoon.cs.lam" value="0.2"/>',
     '<param key="platoon.cs.q3" value="-3"/>',
     "vType 'cav_cs', <param key=\"platoon.cs.q3\">", ["1 + q3 must be > 0"]),
    ("unknown preset", '<param key="platoon.preset" value="cs-5.2"/>',
     '<param key="platoon.preset" value="cs-5.3"/>',
     "vType 'cav_cs', <param key=\"platoon.preset\">", ["did you mean 'cs-5.2'"]),
    ("unknown role", '<param key="platoon.role" value="leader"/>',
     '<param key="platoon.role" value="head"/>',
     "vehicle 'lead_a', <param key=\"platoon.role\">", ["expected leader or member"]),
    ("not custom1", 'vClass="custom1" carFollowModel="IDM"', 'vClass="passenger" carFollowModel="IDM"',
     "vehicle 'lead_a'", ["vClass 'passenger'", "custom1"]),
    ("symbolic departPos", 'departPos="640"', 'departPos="random"', "vehicle 'a2'",
     ["numeric departPos"]),
    ("staggered departure", 'id="a3" type="cav_hybrid" route="east" depart="0"',
     'id="a3" type="cav_hybrid" route="east" depart="5"', "vehicle 'a3'", ["starts together"]),
    ("leader behind members", 'departPos="652.5"', 'departPos="752.5"',
     "vehicle 'lead_a', <param key=\"platoon.role\">", ["needs exactly one leader"]),
    ("interleaved platoons", 'departPos="395"', 'departPos="645"', "vehicle 'a2'",
     ["cut off from the rest of platoon 'A' by 'b2' of platoon 'B'"]),
    ("flow with platoon vType", 'type="car" route="east" begin="0"',
     'type="cav_cs" route="east" begin="0"', "flow 'cars'", ["cannot be a platoon member"]),
    ("general lane", 'departPos="640"', 'departPos="640" departLane="1"', "vehicle 'a2'",
     ["CAV lane 0"]),
]
# refusals of the declared-convoy model that platoons formed on the road made obsolete
OBSOLETE = {"not custom1", "symbolic departPos", "staggered departure", "leader behind members",
            "interleaved platoons", "flow with platoon vType", "general lane"}
CASES = [c for c in CASES if c[0] not in OBSOLETE]


@pytest.mark.parametrize(("what", "old", "new", "key", "fragments"), CASES,
                         ids=[c[0] for c in CASES])
def test_bad_declarations_name_the_file_the_element_and_the_key(example, what, old, new, key,
                                                                fragments):
    if what == "general lane":
        _patch(example, 'departLane="0" departPos="640"', 'departPos="640"')
    _patch(example, old, new)
    err = _error(example)
    assert err.key == key, str(err)
    assert err.file == str(example / "example.rou.xml")
    for fragment in fragments:
        assert fragment in str(err), str(err)


def test_configuration_level_errors(example):
    _patch(example, '<net-file value="example.net.xml"/>', '', "example.sumocfg")
    err = _error(example)
    assert err.key == "net-file" and "no <net-file>" in str(err)


def test_a_configuration_sumo_rejects_gets_sumos_message(example):
    _patch(example, 'type="car" route="east" begin="0"', 'type="car" route="nowhere" begin="0"')
    err = _error(example)
    assert err.file == str(example / "example.sumocfg")
    assert "SUMO rejects the configuration: Error: The route 'nowhere' for flow 'cars' is not known." in str(err)


def test_no_declaration_at_all(example):
    text = (example / "example.rou.xml").read_text()
    (example / "example.rou.xml").write_text(text.replace('key="platoon.', 'key="other.'))
    err = _error(example)
    assert "no vType or vehicle declares a CAV" in str(err)


def test_the_comm_table_on_the_sumocfg_path():
    from sumo_platoon.scenario.sumocfg import load_sumocfg

    cfg = Path(__file__).resolve().parents[1] / "scenarios" / "user_sumocfg_example" / "example.sumocfg"
    assert load_sumocfg(cfg, [], check_with_sumo=False).comm is None
    sc = load_sumocfg(cfg, ["comm.loss_probability=0.1", "comm.seed=4"], check_with_sumo=False)
    assert (sc.comm.loss_model, sc.comm.loss_probability, sc.comm.seed) == ("bernoulli", 0.1, 4)
    with pytest.raises(ScenarioError) as info:
        load_sumocfg(cfg, ["comm.beacon_period_s=0.15"], check_with_sumo=False)
    assert info.value.key == "comm.beacon_period_s" and "whole number" in str(info.value)
