"""The shipped networks: equal to a fresh netconvert build, and with the CAV lane as stated."""

from __future__ import annotations

import importlib.util
import subprocess
from pathlib import Path

import pytest
import sumolib
from lxml import etree

ROOT = Path(__file__).resolve().parent.parent
_spec = importlib.util.spec_from_file_location("build_networks", ROOT / "tools" / "build_networks.py")
build_networks = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(build_networks)

NETWORKS = [(d, name) for d in build_networks.SOURCE_DIRS for name in build_networks.network_names(d)]


def test_every_network_is_found():
    names = {name for _, name in NETWORKS}
    assert {"corridor", "short", "example", "ring", "junction"} <= names


@pytest.mark.parametrize(("src_dir", "name"), NETWORKS, ids=[n for _, n in NETWORKS])
def test_shipped_network_equals_fresh_build(src_dir, name, tmp_path):
    shipped = src_dir / f"{name}.net.xml"
    assert shipped.is_file(), f"{shipped} missing: run python tools/build_networks.py"
    fresh = build_networks.build_network(name, tmp_path / f"{name}.net.xml", src_dir)
    assert build_networks.normalised_text(fresh) == build_networks.normalised_text(shipped), (
        f"{shipped.name} is stale: run python tools/build_networks.py"
    )


def test_normalisation_only_drops_the_header(tmp_path):
    text = (ROOT / "networks" / "short.net.xml").read_text()
    body = build_networks.normalised_text(ROOT / "networks" / "short.net.xml")
    assert "generated on" in text and "generated on" not in body
    assert body.count("<lane ") == 4 and len(text) - len(body) < 1500


def _lanes(net_path: Path) -> dict[str, list[dict]]:
    """Lanes per normal edge, read with lxml (independently of sumolib)."""
    root = etree.parse(str(net_path)).getroot()
    return {
        e.get("id"): [dict(lane.attrib) for lane in e.findall("lane")]
        for e in root.findall("edge") if e.get("function") != "internal"
    }


SHARED = {"highway"}  # every lane open to every class: CAVs among human drivers
DEDICATED = [(d, n) for d, n in NETWORKS if n not in SHARED]


@pytest.mark.parametrize(("src_dir", "name"), DEDICATED, ids=[n for _, n in DEDICATED])
def test_lane_zero_is_for_custom1_only_and_the_others_refuse_it(src_dir, name):
    lanes = _lanes(src_dir / f"{name}.net.xml")
    assert lanes
    for edge, ls in lanes.items():
        assert ls[0]["allow"] == "custom1", edge
        for lane in ls[1:]:
            assert lane.get("disallow") == "custom1", (edge, lane)
            assert "allow" not in lane
        assert all(float(lane["speed"]) >= 40.0 for lane in ls)
    net = sumolib.net.readNet(str(src_dir / f"{name}.net.xml"))
    for e in net.getEdges():
        assert e.getLanes()[0].getPermissions() == {"custom1"}
        for lane in e.getLanes()[1:]:
            assert "custom1" not in lane.getPermissions() and "passenger" in lane.getPermissions()


def test_corridor_geometry():
    lanes = _lanes(ROOT / "networks" / "corridor.net.xml")
    assert list(lanes) == ["corridor"]
    assert len(lanes["corridor"]) == 3
    # 120 s at 30 m/s is 3600 m; the corridor leaves room for the start and the measurement
    assert all(float(lane["length"]) == 8000.0 for lane in lanes["corridor"])
    short = _lanes(ROOT / "networks" / "short.net.xml")
    assert [float(ls[0]["length"]) for ls in short.values()] == [1000.0, 500.0]


def _run_sumo(tmp_path: Path, vclass: str, lane: int) -> subprocess.CompletedProcess:
    routes = tmp_path / "r.rou.xml"
    routes.write_text(
        f'<routes><vType id="t" vClass="{vclass}"/><route id="r" edges="corridor"/>'
        f'<vehicle id="v" type="t" route="r" depart="0" departLane="{lane}" departPos="100"/>'
        "</routes>"
    )
    return subprocess.run(
        [sumolib.checkBinary("sumo"), "-n", str(ROOT / "networks" / "corridor.net.xml"),
         "-r", str(routes), "--end", "1", "--no-step-log"],
        capture_output=True, text=True, timeout=60,
    )


@pytest.mark.parametrize(
    ("vclass", "lane", "accepted"),
    [("custom1", 0, True), ("custom1", 1, False), ("passenger", 0, False), ("passenger", 2, True)],
)
def test_sumo_itself_enforces_the_lane_permissions(tmp_path, vclass, lane, accepted):
    proc = _run_sumo(tmp_path, vclass, lane)
    assert (proc.returncode == 0) == accepted, proc.stdout + proc.stderr
    if not accepted:
        assert "Invalid departLane" in proc.stderr


def test_the_shared_highway_restricts_no_lane():
    net = sumolib.net.readNet(str(ROOT / "networks" / "highway.net.xml"))
    edges = net.getEdges()
    assert [e.getID() for e in edges] == ["hw_a", "hw_b"]
    for e in edges:
        assert len(e.getLanes()) == 3 and e.getLength() == pytest.approx(1500.0)
        for lane in e.getLanes():
            assert {"passenger", "truck", "custom1"} <= lane.getPermissions()
