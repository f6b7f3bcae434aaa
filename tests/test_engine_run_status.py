"""A step the laws cannot use is refused naming the vType, the step-length and the fix; a
run that completes says in its status line what "ok" alone would hide (issue 22, item 5).

Real SUMO on tests/data/late_flow (a flow of four hybrid CAVs, platoon.n = 5), its cfg
copied without <step-length> (SUMO's default 1 s), and a cfg whose CAVs all depart
outside [begin, end].
"""

from __future__ import annotations

import shutil

import pytest
from conftest import REPO, run_cli, run_engine

from sumo_platoon.api import load_scenario
from sumo_platoon.errors import ScenarioError
from sumo_platoon.scenario.checks import suggested_step_s
from sumo_platoon.scenario.sumocfg import load_sumocfg
from sumo_platoon.sumo.run_status import status_line

LATE = REPO / "tests" / "data" / "late_flow"


def _late_flow(tmp_path, step_length: str | None):
    folder = tmp_path / "late_flow"
    shutil.copytree(LATE, folder)
    cfg = folder / "late_flow.sumocfg"
    text = cfg.read_text().replace("../../../networks", str(REPO / "networks"))
    step = "" if step_length is None else f'<step-length value="{step_length}"/>'
    cfg.write_text(text.replace('<step-length value="0.1"/>', step))
    return cfg


def test_the_suggested_step_divides_the_delay_and_is_no_longer_than_the_step():
    assert suggested_step_s(0.1, 1.0) == 0.1
    assert suggested_step_s(0.15, 0.1) == 0.05
    assert suggested_step_s(0.25, 0.1) == 0.05
    assert suggested_step_s(0.2, 0.1) == 0.1
    assert suggested_step_s(0.013, 0.1) == 0.013  # none of 0.1 .. 0.01 divides it


def test_sumos_default_step_is_refused_naming_the_vtype_the_step_length_and_the_fix(tmp_path):
    cfg = _late_flow(tmp_path, None)
    with pytest.raises(ScenarioError) as err:
        load_sumocfg(cfg)
    e = err.value
    assert e.file == str(cfg.parent / "late_flow.rou.xml")  # where the vType is
    assert e.key == "vType 'cav' (platoon.delays.compensation_delay_s not set)"
    text = str(e)
    assert ("the compensation delay g = 0.1 s is 0.1 steps of 1 s (SUMO's default "
            "step-length: the configuration sets none)") in text
    assert ('run at a step that divides it (--set step_s=0.1, or <step-length value="0.1"/> '
            "in the configuration's <time>)") in text
    assert "interpolate_delays = true" in text
    # the CLI: one line, exit 2, before any run folder
    proc = run_cli(["run", str(cfg), "--out", str(tmp_path / "run"), "--quiet"])
    assert proc.returncode == 2
    assert "vType 'cav'" in proc.stderr and "--set step_s=0.1" in proc.stderr
    assert "Traceback" not in proc.stderr and not (tmp_path / "run").exists()


def test_the_same_files_at_the_step_the_message_names_load(tmp_path):
    assert load_sumocfg(_late_flow(tmp_path, "0.1")).step_s == 0.1
    assert load_sumocfg(_late_flow(tmp_path / "b", None), ["step_s=0.1"]).step_s == 0.1


def test_a_step_given_by_set_is_named_so(tmp_path):
    with pytest.raises(ScenarioError) as err:
        load_sumocfg(_late_flow(tmp_path, None), ["step_s=0.3"])
    assert "0.3333 steps of 0.3 s (--set step_s)" in str(err.value)
    assert "--set step_s=0.1," in str(err.value)


def test_a_scenario_file_names_its_own_fix():
    with pytest.raises(ScenarioError) as err:
        load_scenario(REPO / "scenarios" / "scenario1-hybrid.toml",
                      ["platoon[0].delays.compensation_delay_s=0.15"])
    assert err.value.key == "platoon[0].delays.compensation_delay_s"
    assert "is 1.5 steps of 0.1 s;" in str(err.value)
    assert "(--set step_s=0.05, or step_s = 0.05 in the scenario file)" in str(err.value)


def test_a_beacon_between_two_steps_names_the_step_and_the_fix(tmp_path):
    with pytest.raises(ScenarioError) as err:
        load_sumocfg(_late_flow(tmp_path, None),
                     ["interpolate_delays=true", "comm.beacon_period_s=0.1"])
    assert err.value.key == "comm.beacon_period_s"
    assert ("the run's step is 1 s (SUMO's default step-length: the configuration sets none): "
            'run at a step that divides it (--set step_s=0.1, or <step-length value="0.1"/>')\
        in str(err.value)


def test_a_run_the_precheck_finds_unstable_at_its_step_says_so(tmp_path):
    cfg = _late_flow(tmp_path, None)
    run = run_engine(cfg, tmp_path / "run", overrides=("interpolate_delays=true",))
    m = run.manifest
    assert m["status"] == "ok"  # the data are valid: an unstable platoon is a study
    assert m["discretisation"]["step_s"] == 1.0
    assert [n["kind"] for n in m["status_notes"]] == ["stability"]
    note = m["status_notes"][0]
    assert note["short"] == "the loop as run at step 1 s amplifies the tail, |a_n/a_0| = 2.094"
    assert "|a_n/a_0| = 2.0942 at w = 3.14 rad/s" in note["message"]
    summary = run.stdout.strip().splitlines()[-1]
    assert summary.startswith("late_flow: ok, but the loop as run at step 1 s amplifies the "
                              "tail, |a_n/a_0| = 2.094: 60 steps (60 s simulated)")
    assert m["vehicles_driven"] == 4


def test_the_same_run_with_a_loop_the_precheck_passes_is_plain_ok(tmp_path):
    cfg = _late_flow(tmp_path, None)
    run = run_engine(cfg, tmp_path / "run",
                     overrides=("interpolate_delays=true", "platoon[0].preset=cs-5.2"))
    assert run.manifest["status_notes"] == []
    assert run.stdout.strip().splitlines()[-1].startswith("late_flow: ok: 60 steps")


def test_a_run_that_drove_no_cav_says_so(tmp_path):
    (tmp_path / "r.rou.xml").write_text("""<routes>
    <vType id="cav" length="5" minGap="2.5" accel="2.6" decel="4.5" maxSpeed="30" speedDev="0" sigma="0">
        <param key="platoon.preset" value="cs-5.2"/>
    </vType>
    <vType id="human" length="5" sigma="0"/>
    <route id="main" edges="hw_a hw_b"/>
    <vehicle id="early" type="cav" route="main" depart="5" departSpeed="20"/>
    <vehicle id="h" type="human" route="main" depart="12" departSpeed="20"/>
    <vehicle id="late" type="cav" route="main" depart="80" departSpeed="20"/>
</routes>
""")
    cfg = tmp_path / "c.sumocfg"
    cfg.write_text(f"""<configuration>
    <input>
        <net-file value="{REPO / 'networks' / 'highway.net.xml'}"/>
        <route-files value="r.rou.xml"/>
    </input>
    <time>
        <begin value="10"/>
        <end value="40"/>
        <step-length value="0.1"/>
    </time>
</configuration>
""")
    run = run_engine(cfg, tmp_path / "run")
    m = run.manifest
    assert m["status"] == "ok" and m["vehicles_driven"] == 0
    assert [n["kind"] for n in m["status_notes"]] == ["no_cav_driven"]
    assert m["status_notes"][0]["message"].startswith(
        "no CAV was driven: no vehicle of the CAV declarations (cav) was in the network from "
        "t = 10 s to 40 s")
    assert run.stdout.strip().splitlines()[-1].startswith("c: ok, but no CAV driven: 300 steps")
    assert "note: no CAV was driven" in run.stderr
    # the other side: a run that drove its CAVs has no such note
    other = run_engine(_late_flow(tmp_path / "b", "0.1"), tmp_path / "run_b",
                       overrides=("platoon[0].preset=cs-5.2",))
    assert other.manifest["vehicles_driven"] == 4
    assert other.manifest["status_notes"] == []


def test_the_status_line():
    assert status_line({"status": "ok", "status_notes": []}) == "ok"
    assert status_line({"status": "ok"}) == "ok"
    assert status_line({"status": "ok", "status_notes": [{"short": "a"}, {"short": "b"}]}) \
        == "ok, but a; b"
