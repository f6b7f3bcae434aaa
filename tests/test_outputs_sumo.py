"""Live SUMO: one small run of the `sumo` binary (netconvert-built road, plain SUMO vehicles)
read back by the readers, the project's TTC checked against SUMO's SSM device on the same
pairs and times, and the metrics / export-detectors / plot subcommands on its run folder."""

from __future__ import annotations

import json
import shutil
import subprocess

import numpy as np
import pandas as pd
import pytest

from sumo_platoon.cli.main import main as cli
from sumo_platoon.measures.outflow import outflow_vehps
from sumo_platoon.measures.run import moe_table_for_run
from sumo_platoon.measures.ttc import tet_s, ttc_s
from sumo_platoon.outputs import detectors, fcd, ssm

pytestmark = pytest.mark.skipif(
    shutil.which("sumo") is None or shutil.which("netconvert") is None,
    reason="needs the sumo and netconvert binaries (pip install eclipse-sumo)",
)

IDS = [f"p0.v{i}" for i in range(5)]
LENGTH_M, MIN_GAP_M = 5.0, 2.5
# a slow exogenous vehicle and four faster followers inserted close behind (no insertion
# checks): they close in, brake, and SSM logs their encounters
ROUTES = f"""<routes>
<vType id="lead" length="{LENGTH_M}" minGap="{MIN_GAP_M}" accel="2.6" decel="4.5" sigma="0" maxSpeed="15" speedFactor="1"/>
<vType id="cav" length="{LENGTH_M}" minGap="{MIN_GAP_M}" accel="2.6" decel="4.5" sigma="0" tau="1.0" maxSpeed="36" speedFactor="1"/>
<vehicle id="p0.v0" type="lead" depart="0" departPos="200" departSpeed="15"><route edges="e"/></vehicle>
<vehicle id="p0.v1" type="cav" depart="0" departPos="165" departSpeed="32" insertionChecks="none"><route edges="e"/></vehicle>
<vehicle id="p0.v2" type="cav" depart="0" departPos="125" departSpeed="30" insertionChecks="none"><route edges="e"/></vehicle>
<vehicle id="p0.v3" type="cav" depart="0" departPos="90" departSpeed="33" insertionChecks="none"><route edges="e"/></vehicle>
<vehicle id="p0.v4" type="cav" depart="0" departPos="55" departSpeed="36" insertionChecks="none"><route edges="e"/></vehicle>
</routes>
"""
# file names that say nothing about the kind: export-detectors must read the XML
ADDITIONAL = """<additional>
<inductionLoop id="loopA" lane="e_0" pos="700" period="10" file="a_out.xml"/>
<instantInductionLoop id="instant_700" lane="e_0" pos="700" file="instant_700.xml"/>
<laneAreaDetector id="areaB" lane="e_0" pos="300" endPos="500" period="10" file="b_out.xml"/>
<entryExitDetector id="zoneC" period="10" file="c_out.xml">
  <detEntry lane="e_0" pos="300"/><detExit lane="e_0" pos="600"/>
</entryExitDetector>
</additional>
"""


@pytest.fixture(scope="module")
def run_dir(tmp_path_factory):
    d = tmp_path_factory.mktemp("sumo_run")
    (d / "n.nod.xml").write_text('<nodes><node id="a" x="0" y="0"/><node id="b" x="2000" y="0"/></nodes>')
    (d / "n.edg.xml").write_text('<edges><edge id="e" from="a" to="b" numLanes="1" speed="40"/></edges>')
    (d / "r.rou.xml").write_text(ROUTES)
    (d / "d.add.xml").write_text(ADDITIONAL)
    subprocess.run(["netconvert", "-n", "n.nod.xml", "-e", "n.edg.xml", "-o", "n.net.xml",
                    "--no-warnings"], cwd=d, check=True, capture_output=True)
    common = ["sumo", "-n", "n.net.xml", "-r", "r.rou.xml", "--step-length", "0.1", "--end", "50",
              "--precision", "6", "--fcd-output.acceleration", "--no-step-log",
              "--collision.action", "warn"]
    subprocess.run(common + [
        "-a", "d.add.xml", "--fcd-output", "fcd.parquet",
        "--device.ssm.probability", "1", "--device.ssm.measures", "TTC",
        "--device.ssm.thresholds", "12", "--device.ssm.range", "100",
        "--device.ssm.trajectories", "true", "--device.ssm.file", "ssm.xml",
    ], cwd=d, check=True, capture_output=True)
    subprocess.run(common + ["--fcd-output", "fcd_copy.xml"], cwd=d, check=True, capture_output=True)
    (d / "manifest.json").write_text(json.dumps({
        "status": "ok", "step_s": 0.1,
        "vehicles": [{"id": v, "platoon": 0, "member": k, "role": "member" if k else "leader"}
                     for k, v in enumerate(IDS)],
        "detectors": [{"position_m": 700.0, "instant": "instant_700.xml"}],
    }))
    return d


@pytest.fixture(scope="module")
def fcd_frame(run_dir):
    return fcd.read_fcd(run_dir / "fcd.parquet")


def _wide(frame, col):
    return frame.pivot(index="time_s", columns="vehicle", values=col)[IDS]


def test_parquet_and_xml_fcd_agree(run_dir, fcd_frame):
    xml = fcd.read_fcd(run_dir / "fcd_copy.xml")
    assert len(xml) == len(fcd_frame) == 5 * 500
    for col in ("pos_m", "speed_mps", "accel_mps2"):
        np.testing.assert_allclose(xml[col], fcd_frame[col], atol=2e-5)  # float32 in Parquet


def _project_ttc(fcd_frame, gap_offset_m=0.0):
    pos, speed = _wide(fcd_frame, "pos_m"), _wide(fcd_frame, "speed_mps")
    out = {}
    for k in range(1, len(IDS)):
        gap = pos[IDS[k - 1]] - LENGTH_M - pos[IDS[k]] - gap_offset_m
        out[IDS[k]] = pd.Series(ttc_s(gap.to_numpy(), speed[IDS[k]].to_numpy(),
                                      speed[IDS[k - 1]].to_numpy()), index=pos.index)
    return out


def _ssm_pairs(run_dir):
    table = ssm.read_ssm_ttc(run_dir / "ssm.xml")
    pairs = {}
    for k in range(1, len(IDS)):  # the follower as ego, its predecessor as foe
        sel = (table["ego"] == IDS[k]) & (table["foe"] == IDS[k - 1])
        pairs[IDS[k]] = table[sel].set_index("time_s")
    return pairs


def test_ttc_agrees_with_sumo_ssm(run_dir, fcd_frame):
    mine = _project_ttc(fcd_frame)
    pairs = _ssm_pairs(run_dir)
    compared = 0
    for vid, sumo in pairs.items():
        assert len(sumo) > 0, f"SSM logged no encounter of {vid} with its predecessor"
        assert (sumo["encounter_type"] == ssm.ENCOUNTER_FOLLOWING_FOLLOWER).all()
        ours = mine[vid].reindex(sumo.index.round(6), method="nearest", tolerance=1e-6)
        finite = sumo["ttc_s"].notna() & (sumo["ttc_s"] < 30)
        np.testing.assert_allclose(ours[finite.to_numpy()], sumo["ttc_s"][finite], rtol=1e-4, atol=1e-4)
        # where SSM has no TTC (NA: not approaching), ours is infinite or beyond any threshold
        na = sumo["ttc_s"].isna().to_numpy()
        assert (ours[na] > 1e3).all()
        compared += int(finite.sum())
    assert compared > 100


def test_ssm_gap_is_bumper_to_bumper_without_min_gap(run_dir, fcd_frame):
    with_min_gap = _project_ttc(fcd_frame, gap_offset_m=MIN_GAP_M)
    sumo = _ssm_pairs(run_dir)["p0.v1"]
    finite = sumo["ttc_s"].notna() & (sumo["ttc_s"] < 30)
    ours = with_min_gap["p0.v1"].reindex(sumo.index.round(6), method="nearest", tolerance=1e-6)
    assert np.abs(ours[finite.to_numpy()] - sumo["ttc_s"][finite]).min() > 0.05


def test_tet_agrees_with_ssm(run_dir, fcd_frame):
    mine = _project_ttc(fcd_frame)
    pairs = _ssm_pairs(run_dir)
    ours = np.concatenate([s.to_numpy() for s in mine.values()])
    theirs = np.concatenate([p["ttc_s"].to_numpy() for p in pairs.values()])
    assert tet_s(ours, 0.1) == pytest.approx(tet_s(theirs, 0.1), abs=0.1 + 1e-9)
    assert tet_s(ours, 0.1) > 0  # the scenario does go below TTC* = 2 s


def test_outflow_from_sumo_events_matches_fcd_interpolation(run_dir, fcd_frame):
    events = detectors.passing_times_s(detectors.read_instant(run_dir / "instant_700.xml"))
    pos = _wide(fcd_frame, "pos_m")
    from sumo_platoon.measures.outflow import crossing_times_s

    interp = [crossing_times_s(pos.index.to_numpy(), pos[v].to_numpy(), 700.0) for v in IDS]
    np.testing.assert_allclose([events[v] for v in IDS], interp, atol=2e-3)
    table = moe_table_for_run(run_dir)
    assert table.iloc[0]["Q_vehps"] == pytest.approx(
        outflow_vehps(np.array([events[v] for v in IDS]), "exogenous"))
    assert table.iloc[0]["TET_s"] > 0
    # followers braking at SUMO's emergency -9 m/s^2 stay in VT-Micro's envelope (clamped)
    assert 0 < table.iloc[0]["fuel_L_per_km"] < 0.2
    # vehicle 0 cruises at 15 m/s throughout: no disturbance, DR undefined
    assert np.isnan(table.iloc[0]["DR"])


def test_metrics_cli(run_dir, capsys):
    assert cli(["metrics", str(run_dir), "--tit", "minderhoud", "--ttc-star", "3"]) == 0
    doc = json.loads((run_dir / "moe.json").read_text())
    assert doc["conventions"] == {"outflow_reading": "exogenous", "vtmicro_convention": "physical",
                                  "tit_form": "minderhoud", "ttc_star_s": 3.0,
                                  # the run's convention set (the default one) chooses these
                                  "jerk_reading": "difference", "jmax_scope": "members",
                                  "passing_times": "interpolated"}
    assert "TIT_s2" in pd.read_csv(run_dir / "moe.csv").columns
    assert "platoon 0" in capsys.readouterr().out
    assert cli(["metrics", str(run_dir / "nowhere")]) == 2


def test_export_detectors_cli(run_dir, tmp_path):
    out = tmp_path / "csv"
    assert cli(["export-detectors", str(run_dir), "--out", str(out)]) == 0
    index = pd.read_csv(out / "index.csv")
    assert set(index["status"]) <= {"exported", "skipped"}
    skipped = index[index["status"] == "skipped"]
    assert skipped["reason"].notna().all()  # every file not exported says why
    index = index[index["status"] == "exported"]
    assert dict(zip(index["source"], index["kind"], strict=True)) == {
        "a_out.xml": "e1", "b_out.xml": "e2", "c_out.xml": "e3", "instant_700.xml": "instant"}
    e1 = pd.read_csv(out / "a_out.csv")
    assert e1["n_veh_contrib"].sum() == 5 and "flow_veh_per_h" in e1.columns
    inst = pd.read_csv(out / "instant_700.csv")
    assert (inst["state"] == "enter").sum() == 5 and "speed_mps" in inst.columns
    assert set(pd.read_csv(out / "b_out.csv")["detector"]) == {"areaB"}
    assert (index["error"].isna()).all()
    e3 = pd.read_csv(out / "c_out.csv")
    assert e3["vehicle_sum"].sum() == 5  # every vehicle crossed the zone
    travel = e3["mean_travel_time_s"].dropna()  # -1 (no vehicle left in the interval) -> NaN
    assert len(travel) and (travel > 300 / 36).all()


def test_plot_cli(run_dir, tmp_path, fcd_frame):
    out = tmp_path / "plots"
    assert cli(["plot", str(run_dir), "--out", str(out)]) == 0
    for name in ("figure3.png", "speed.png", "trajectory.png"):
        data = (out / name).read_bytes()
        assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 10_000
    # with an engine log the spacing error is the engine's own
    log = run_dir / "engine_log.csv"
    frame = fcd_frame[fcd_frame["vehicle"] != "p0.v0"][["time_s", "vehicle"]].copy()
    frame["command_mps2"], frame["spacing_error_m"] = 0.0, 1.0
    frame.to_csv(log, index=False)
    try:
        assert cli(["plot", str(run_dir), "--out", str(out)]) == 0
    finally:
        log.unlink()


def test_export_goes_on_past_a_cut_file(run_dir, tmp_path):
    src = tmp_path / "killed"
    src.mkdir()
    for name in ("a_out.xml", "instant_700.xml"):
        shutil.copy(run_dir / name, src / name)
    data = (run_dir / "b_out.xml").read_bytes()
    (src / "b_out.xml").write_bytes(data[: len(data) // 2])
    assert cli(["export-detectors", str(src)]) == 1
    index = pd.read_csv(src / "detectors_csv" / "index.csv").set_index("source")
    assert "truncated" in index.loc["b_out.xml", "error"]
    assert index.loc["a_out.xml", "rows"] > 0 and (src / "detectors_csv" / "a_out.csv").exists()
    assert not (src / "detectors_csv" / "b_out.csv").exists()
