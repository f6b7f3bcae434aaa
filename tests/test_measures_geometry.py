"""TTC on a ring and through a junction equals SUMO's SSM device (issue 12).

Plain SUMO drives three vehicles (a slow leader, two faster followers that close in and
brake: SUMO's Krauss model, sigma 0) on the shipped ring (radius 200 m, internal lanes) and
through the 4-arm junction (a right turn over an internal lane). SUMO's SSM device logs the
followers' TTC; the project's TTC from the FCD (route position = start + odometer,
measures/route_position.py) must match it sample by sample, and ``compute_moe``'s
``min_ttc_s`` must be SSM's minimum. x (the old rule for a multi-lane FCD) gives TTC 0 on
both roads, and is now refused.
"""

from __future__ import annotations

import subprocess
from pathlib import Path

import numpy as np
import pytest
import sumolib

from sumo_platoon.errors import OutputReadError
from sumo_platoon.measures.moe import along_road_column, compute_moe
from sumo_platoon.measures.route_position import route_positions_m
from sumo_platoon.measures.ttc import ttc_s
from sumo_platoon.outputs.fcd import read_fcd
from sumo_platoon.outputs.ssm import ENCOUNTER_FOLLOWING_FOLLOWER, read_ssm_ttc

ROOT = Path(__file__).resolve().parent.parent
IDS = ["a", "b", "c"]
LENGTH_M = {"a": 5.0, "b": 4.5, "c": 4.5}
# SSM range 500 m (default 50): every approach is an encounter, from the first step.
# XML at precision 6 rounds speeds and positions to 5e-7: over samples with TTC < 100 s
# (closing speed >= 0.05 m/s at gaps >= 5 m) the relative TTC error stays below 2e-5
REL_TOL = 1e-4
ROUTES = {"ring": "EN NW WS SE EN NW WS SE EN NW WS SE", "junction": "WC CS"}
DEPART_M = {"ring": (200, 100, 10), "junction": (250, 150, 50)}


def _run(tmp_path: Path, net: str) -> tuple[Path, Path]:
    pa, pb, pc = DEPART_M[net]
    ssm = '<param key="has.ssm.device" value="true"/>'
    (tmp_path / "r.rou.xml").write_text(
        f'<routes><vType id="slow" vClass="custom1" length="5" maxSpeed="10" sigma="0">{ssm}</vType>'
        f'<vType id="fast" vClass="custom1" length="4.5" maxSpeed="20" sigma="0">{ssm}</vType>'
        f'<route id="r" edges="{ROUTES[net]}"/>'
        f'<vehicle id="a" type="slow" route="r" depart="0" departPos="{pa}" departSpeed="10" departLane="0"/>'
        f'<vehicle id="b" type="fast" route="r" depart="0" departPos="{pb}" departSpeed="20" departLane="0"/>'
        f'<vehicle id="c" type="fast" route="r" depart="0" departPos="{pc}" departSpeed="20" departLane="0"/>'
        "</routes>")
    fcd, ssm_file = tmp_path / "fcd.xml", tmp_path / "ssm.xml"
    subprocess.run(
        [sumolib.checkBinary("sumo"), "-n", str(ROOT / "networks" / f"{net}.net.xml"),
         "-r", str(tmp_path / "r.rou.xml"), "--end", "60", "--step-length", "0.1",
         "--fcd-output", str(fcd), "--fcd-output.attributes", "x,y,speed,pos,lane,odometer,acceleration",
         "--precision", "6", "--device.ssm.measures", "TTC", "--device.ssm.thresholds", "1e6",
         "--device.ssm.trajectories", "true", "--device.ssm.range", "500",
         "--device.ssm.file", str(ssm_file), "--no-step-log"],
        check=True, capture_output=True, timeout=60)
    return fcd, ssm_file


def _wide(fcd, col):
    return fcd.pivot_table(index="time_s", columns="vehicle", values=col, observed=True).reindex(columns=IDS)


@pytest.fixture(scope="module", params=["ring", "junction"])
def run(request, tmp_path_factory):
    fcd_path, ssm_path = _run(tmp_path_factory.mktemp(request.param), request.param)
    fcd = read_fcd(fcd_path)
    fcd.attrs["path"] = str(fcd_path)
    ssm = read_ssm_ttc(ssm_path)
    ssm = ssm[ssm["encounter_type"] == ENCOUNTER_FOLLOWING_FOLLOWER].dropna(subset=["ttc_s"])
    col = {vid: k for k, vid in enumerate(IDS)}
    ego = ssm["ego"].map(col).to_numpy()
    foe = ssm["foe"].map(col).to_numpy()
    # the vehicle just ahead (road order), and a TTC that is a real approach, not SUMO's
    # 1e7 s for a closing speed of 1e-9 m/s
    ssm = ssm[(foe == ego - 1) & (ssm["ttc_s"].to_numpy() < 100.0)]
    return request.param, fcd, ssm


def _project_ttc(fcd, ssm):
    fcd = fcd.assign(lane_code=fcd["lane"].cat.codes.astype(float))
    pos = route_positions_m(_wide(fcd, "odometer_m").to_numpy(), _wide(fcd, "pos_m").to_numpy(),
                            _wide(fcd, "lane_code").to_numpy())
    times = _wide(fcd, "speed_mps").index.to_numpy()
    speed = _wide(fcd, "speed_mps").to_numpy()
    lanes = _wide(fcd, "lane_code").to_numpy()
    k = np.searchsorted(times, ssm["time_s"].to_numpy() - 1e-9)
    col = {vid: j for j, vid in enumerate(IDS)}
    e = ssm["ego"].map(col).to_numpy()
    f = ssm["foe"].map(col).to_numpy()
    gap = pos[k, f] - np.array([LENGTH_M[v] for v in ssm["foe"]]) - pos[k, e]
    return ttc_s(gap, speed[k, e], speed[k, f]), lanes[k, e] != lanes[k, f], pos


def test_ttc_from_route_positions_equals_ssm(run):
    net, fcd, ssm = run
    assert len(ssm) > 100, f"{net}: too few approaching samples to compare"
    mine, apart, _ = _project_ttc(fcd, ssm)
    theirs = ssm["ttc_s"].to_numpy()
    assert np.max(np.abs(mine - theirs) / theirs) < REL_TOL
    # the comparison covers pairs on different lanes: across edges and internal lanes,
    # where a lane position alone cannot give the gap
    assert apart.sum() >= 10, f"{net}: only {apart.sum()} samples with the pair on two lanes"


def test_min_ttc_of_compute_moe_is_ssm_minimum(run):
    net, fcd, ssm = run
    vehicles = [{"id": v, "platoon": 0, "member": k} for k, v in enumerate(IDS)]
    table = compute_moe(fcd, vehicles, step_s=0.1, vehicle_length_m=LENGTH_M)
    system = table[table["scope"] == "system"].iloc[0]
    assert system["min_ttc_s"] == pytest.approx(float(ssm["ttc_s"].min()), rel=REL_TOL)
    assert system["min_ttc_s"] > 2.0  # nobody came close: the bug of issue 12 gave 0.0


def test_x_is_not_a_road_position_here(run):
    net, fcd, ssm = run
    # the old rule (x for a multi-lane FCD) makes TTC 0 somewhere: gap from x < 0
    x = _wide(fcd, "x_m").to_numpy()
    speed = _wide(fcd, "speed_mps").to_numpy()
    x_gap = x[:, :-1] - np.array([LENGTH_M[v] for v in IDS[:-1]]) - x[:, 1:]
    x_ttc = ttc_s(x_gap, speed[:, 1:], speed[:, :-1])
    assert np.nanmin(x_ttc) == 0.0
    with pytest.raises(OutputReadError, match="not straight along x"):
        along_road_column(fcd.drop(columns=["odometer_m"]))


def test_route_position_grows_by_v_dt_where_x_does_not(run):
    net, fcd, ssm = run
    _, _, pos = _project_ttc(fcd, ssm)
    speed = _wide(fcd, "speed_mps").to_numpy()
    x = _wide(fcd, "x_m").to_numpy()
    for k in range(len(IDS)):
        ok = np.isfinite(pos[:, k])
        # SUMO's default Euler step: x[k+1] = x[k] + v[k+1] dt, along the lanes
        step = np.diff(pos[ok, k]) - speed[ok, k][1:] * 0.1
        assert np.max(np.abs(step)) < 2e-6, (net, IDS[k])  # two 5e-7 roundings + v dt's
        # while x goes back (ring) or stops growing (after the turn south)
        assert np.min(np.diff(x[ok, k])) < -0.1 or np.ptp(x[ok, k]) < pos[ok, k][-1] - pos[ok, k][0] - 50


def test_plots_use_the_route_position(run, tmp_path, monkeypatch):
    import json

    from sumo_platoon.measures import route_position
    from sumo_platoon.plotting.run_plots import plot_run

    net, fcd, ssm = run
    d = tmp_path / net
    d.mkdir()
    vehicles = [{"id": v, "platoon": 0, "member": k, "length_m": LENGTH_M[v]} for k, v in enumerate(IDS)]
    (d / "manifest.json").write_text(json.dumps({"vehicles": vehicles, "step_s": 0.1}))
    fcd_xml = Path(fcd.attrs["path"])
    (d / "fcd.xml").write_bytes(fcd_xml.read_bytes())
    drawn = {}
    real = route_position.route_position_frame

    def spy(frame, vs):
        drawn["pos"] = real(frame, vs)
        return drawn["pos"]

    monkeypatch.setattr("sumo_platoon.plotting.run_plots.route_position_frame", spy)
    written = plot_run(d)
    assert {p.name for p in written} == {"figure3.png", "speed.png", "trajectory.png", "timespace.png"}
    _, _, pos = _project_ttc(fcd, ssm)
    np.testing.assert_allclose(drawn["pos"].to_numpy(), pos, rtol=0, atol=1e-9)
