"""export-detectors on a plain ``sumo`` run that writes every measurement output (issue 12).

SUMO (no platoon engine) runs 10 passenger cars over the two-edge short network with an
E1, an instant E1, an E2, an E3, edgeData and laneData (traffic and emissions), tripinfo
(with the emissions device), summary, the emission output and FCD. Every CSV is
spot-checked against the XML (read here with lxml, not with the project's readers), and the
totals against each other (the same emitted mass, in mg, per edge, per lane, per trip, per step).
"""

from __future__ import annotations

import subprocess
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import sumolib
from lxml import etree

from sumo_platoon.cli.main import main as cli

NET = Path(__file__).resolve().parent.parent / "networks" / "short.net.xml"
N_CARS = 10
ADDITIONAL = """<additional>
  <inductionLoop id="loop" lane="short_a_1" pos="500" period="10" file="e1.xml"/>
  <instantInductionLoop id="inst" lane="short_a_1" pos="500" file="instant.xml"/>
  <laneAreaDetector id="area" lane="short_a_1" pos="100" endPos="400" period="10" file="e2.xml"/>
  <entryExitDetector id="zone" period="10" file="e3.xml">
    <detEntry lane="short_a_1" pos="100"/><detExit lane="short_b_1" pos="100"/>
  </entryExitDetector>
  <edgeData id="ed" period="10" file="edges.xml"/>
  <laneData id="ld" period="10" file="lanes.xml"/>
  <edgeData id="ee" type="emissions" period="10" file="edge_em.xml"/>
  <laneData id="le" type="emissions" period="10" file="lane_em.xml"/>
</additional>
"""
ROUTES = """<routes><vType id="car" vClass="passenger" sigma="0"/><route id="r" edges="short_a short_b"/>
<flow id="f" type="car" route="r" begin="0" end="30" period="3" departLane="1" departSpeed="max"/></routes>
"""
EXPORTED = {"e1.xml": "e1", "instant.xml": "instant", "e2.xml": "e2", "e3.xml": "e3",
            "edges.xml": "edgedata", "lanes.xml": "lanedata", "edge_em.xml": "edge_emissions",
            "lane_em.xml": "lane_emissions", "trips.xml": "tripinfo", "summary.xml": "summary",
            "emission.xml": "emission"}


@pytest.fixture(scope="module")
def run(tmp_path_factory) -> Path:
    d = tmp_path_factory.mktemp("every_output")
    (d / "a.add.xml").write_text(ADDITIONAL)
    (d / "r.rou.xml").write_text(ROUTES)
    subprocess.run([sumolib.checkBinary("sumo"), "-n", str(NET), "-r", "r.rou.xml", "-a", "a.add.xml",
                    "--end", "80", "--tripinfo-output", "trips.xml", "--device.emissions.probability", "1",
                    "--summary-output", "summary.xml", "--emission-output", "emission.xml",
                    "--fcd-output", "fcd.xml", "--no-step-log"], cwd=d, check=True,
                   capture_output=True, timeout=60)
    return d


@pytest.fixture(scope="module")
def exported(run) -> tuple[Path, pd.DataFrame]:
    out = run / "csv"
    assert cli(["export-detectors", str(run), "--out", str(out)]) == 0
    return out, pd.read_csv(out / "index.csv").set_index("source")


def _xml(path: Path, tag: str) -> list[dict]:
    return [dict(e.attrib) for e in etree.parse(str(path)).getroot().iter(tag)]


def test_every_output_is_exported_and_the_rest_is_listed_with_a_reason(exported):
    _, index = exported
    ok = index[index["status"] == "exported"]
    assert dict(ok["kind"]) == EXPORTED
    skipped = index[index["status"] == "skipped"]
    assert set(skipped.index) == {"fcd.xml", "r.rou.xml", "a.add.xml"}
    assert "FCD" in skipped.loc["fcd.xml", "reason"] and "input" in skipped.loc["r.rou.xml", "reason"]
    assert (index["status"] != "unreadable").all()


def test_edgedata_and_lanedata_equal_the_xml(run, exported):
    out, _ = exported
    edges = pd.read_csv(out / "edges.csv")
    xml = etree.parse(str(run / "edges.xml")).getroot()
    n = 0
    for interval in xml.iter("interval"):
        for edge in interval.iter("edge"):
            row = edges[(edges["begin_s"] == float(interval.get("begin"))) & (edges["edge"] == edge.get("id"))]
            assert len(row) == 1
            assert row["sampled_s"].iloc[0] == float(edge.get("sampledSeconds"))
            if edge.get("speed") is not None:
                assert row["speed_mps"].iloc[0] == float(edge.get("speed"))
            assert row["n_entered"].iloc[0] == float(edge.get("entered"))
            n += 1
    assert n == len(edges) == 8 * 2  # 8 intervals x 2 edges
    lanes = pd.read_csv(out / "lanes.csv")
    assert len(lanes) == 8 * 4 and set(lanes["lane"]) == {"short_a_0", "short_a_1", "short_b_0", "short_b_1"}
    # every car entered short_b once, on lane 1
    assert lanes.loc[lanes["lane"] == "short_b_1", "n_entered"].sum() == N_CARS


def test_emissions_per_edge_add_up_to_the_trips(run, exported):
    out, _ = exported
    edge_em = pd.read_csv(out / "edge_em.csv")
    lane_em = pd.read_csv(out / "lane_em.csv")
    trips = pd.read_csv(out / "trips.csv")
    per_step = pd.read_csv(out / "emission.csv")
    assert len(trips) == N_CARS
    first = _xml(run / "edge_em.xml", "edge")[0]
    assert edge_em["CO2_abs_mg"].iloc[0] == float(first["CO2_abs"])
    for frame, name, tag, attr, col in ((edge_em, "edge_em.xml", "edge", "CO2_abs", "CO2_abs_mg"),
                                        (lane_em, "lane_em.xml", "lane", "NOx_abs", "NOx_abs_mg"),
                                        (trips, "trips.xml", "emissions", "fuel_abs", "fuel_abs_mg"),
                                        (per_step, "emission.xml", "vehicle", "CO2", "CO2_mg_per_s")):
        assert frame[col].sum() == pytest.approx(sum(float(e[attr]) for e in _xml(run / name, tag)),
                                                 rel=1e-12), name
    # the same mass in the same unit (mg) in all three: SUMO books the steps around insertion
    # and arrival differently in each (measured: edges 3.5 %, per step 2.3 % below the trips),
    # so a unit mistake (g for mg: 1000x) shows, rounding does not
    total_trips_mg = trips["CO2_abs_mg"].sum()
    assert edge_em["CO2_abs_mg"].sum() == pytest.approx(total_trips_mg, rel=0.05)
    assert lane_em["CO2_abs_mg"].sum() == pytest.approx(edge_em["CO2_abs_mg"].sum(), abs=0.5)
    assert per_step["CO2_mg_per_s"].sum() * 1.0 == pytest.approx(total_trips_mg, rel=0.05)
    assert trips["fuel_abs_mg"].gt(0).all() and "electricity_abs_Wh" in edge_em.columns


def test_tripinfo_and_summary_equal_the_xml(run, exported):
    out, _ = exported
    trips = pd.read_csv(out / "trips.csv").set_index("vehicle")
    for t in _xml(run / "trips.xml", "tripinfo"):
        row = trips.loc[t["id"]]
        assert row["route_length_m"] == float(t["routeLength"])
        assert row["arrival_s"] == float(t["arrival"]) and row["duration_s"] == float(t["duration"])
    summary = pd.read_csv(out / "summary.csv")
    assert summary["time_s"].tolist() == list(np.arange(80.0))
    assert summary["n_arrived"].iloc[-1] == N_CARS
    last = _xml(run / "summary.xml", "step")[-1]
    assert summary["mean_travel_time_s"].iloc[-1] == float(last["meanTravelTime"])
    e1 = pd.read_csv(out / "e1.csv")
    assert e1["n_veh_contrib"].sum() == N_CARS


def test_an_unreadable_file_is_the_only_exit_1(run, tmp_path):
    d = tmp_path / "cut"
    d.mkdir()
    for name in ("edges.xml", "trips.xml", "fcd.xml"):
        (d / name).write_bytes((run / name).read_bytes())
    data = (run / "summary.xml").read_bytes()
    (d / "summary.xml").write_bytes(data[: len(data) // 2])
    assert cli(["export-detectors", str(d)]) == 1
    index = pd.read_csv(d / "detectors_csv" / "index.csv").set_index("source")
    assert index.loc["summary.xml", "status"] == "unreadable"
    assert "truncated" in index.loc["summary.xml", "error"]
    assert index.loc["edges.xml", "status"] == "exported" and index.loc["fcd.xml", "status"] == "skipped"
    (d / "summary.xml").unlink()
    assert cli(["export-detectors", str(d)]) == 0  # skipped files alone never fail it
