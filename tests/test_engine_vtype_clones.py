"""SUMO's vType clones (``BUS@bus``, ``car@car.0``) resolve to the vType the user wrote.

Under speed mode 25 the engine sets each CAV's tau and speed factor; a per-vehicle setter
makes SUMO clone the vehicle's vType as ``<vType>@<vehicle>`` (MSBaseVehicle::
getSingularType). Before the fix the plan looked the CAV's params up by the clone's name,
found none, and never took a bus back after its first stop; the FCD named the CAVs by the
clones. Real SUMO on tests/data/cav_bus (a CAV bus with two stops, a CAV car of a flow).
"""

from __future__ import annotations

import pandas as pd
import pytest
from conftest import REPO, run_engine

from sumo_platoon.outputs.fcd import read_fcd
from sumo_platoon.outputs.vtype_clones import original_vtype
from sumo_platoon.params import PlatoonParams
from sumo_platoon.sumo.plan import Plan

CFG = REPO / "tests" / "data" / "cav_bus" / "cav_bus.sumocfg"


def test_the_clone_suffix_is_the_vehicle_id_after_an_at_sign():
    assert original_vtype("BUS@bus", "bus") == "BUS"
    assert original_vtype("car@mixed.22", "mixed.22") == "car"
    assert original_vtype("a@b@b", "b") == "a@b"  # only the vehicle's own suffix goes
    assert original_vtype("BUS@bus", "bus2") == "BUS@bus"  # another vehicle's: kept
    assert original_vtype("BUS", "bus") == "BUS"
    assert original_vtype("@bus", "bus") == "@bus"  # nothing would be left: not a clone


def test_the_plan_finds_a_clones_params_under_its_vtype():
    params = PlatoonParams()
    plan = Plan(command=[], n_steps=1, cav_types={"BUS": params})
    assert plan.cav_params("bus", "BUS@bus") is params
    assert plan.cav_params("bus", "BUS") is params
    assert plan.cav_params("bus", "CAR@bus") is None
    assert plan.cav_params("other", "BUS@bus") is None  # not that vehicle's clone


def test_fcd_xml_types_are_the_vtypes_written(tmp_path):
    xml = tmp_path / "fcd.xml"
    xml.write_text(
        '<fcd-export>\n<timestep time="0.00">\n'
        '<vehicle id="bus" x="0" y="0" angle="90" type="BUS" speed="1" pos="5" lane="e_0" slope="0"/>\n'
        '<vehicle id="h" x="0" y="0" angle="90" type="a@b" speed="1" pos="9" lane="e_0" slope="0"/>\n'
        '</timestep>\n<timestep time="0.10">\n'
        '<vehicle id="bus" x="0" y="0" angle="90" type="BUS@bus" speed="1" pos="5.1" lane="e_0" slope="0"/>\n'
        '<vehicle id="car.0" x="0" y="0" angle="90" type="car@car.0" speed="1" pos="2" lane="e_0" slope="0"/>\n'
        '<vehicle id="h" x="0" y="0" angle="90" type="a@b" speed="1" pos="9.1" lane="e_0" slope="0"/>\n'
        '</timestep>\n</fcd-export>\n')
    fcd = read_fcd(xml)
    assert list(zip(fcd["vehicle"].astype(str), fcd["type"].astype(str), strict=True)) == [
        ("bus", "BUS"), ("h", "a@b"), ("bus", "BUS"), ("car.0", "car"), ("h", "a@b")]
    assert list(fcd["type"].cat.categories) == ["BUS", "a@b", "car"]


@pytest.fixture(scope="module")
def bus_run(tmp_path_factory):
    run = run_engine(CFG, tmp_path_factory.mktemp("cav_bus") / "run",
                     overrides=("speed_mode=25",))
    assert run.manifest["status"] == "ok"
    events = pd.read_csv(run.run_dir / "platoons.csv")
    log = pd.read_csv(run.run_dir / "engine_log.csv")
    return run, events, log


def test_a_cav_bus_is_driven_again_after_each_of_its_stops(bus_run):
    run, events, log = bus_run
    assert run.manifest["n_collisions"] == 0
    raw = pd.read_parquet(run.run_dir / "fcd.parquet")
    bus = raw[raw["vehicle_id"] == "bus"]
    # SUMO did clone the bus's vType: the case the fix is about
    assert set(bus["vehicle_type"]) == {"BUS", "BUS@bus"}
    mine = events[events["vehicle"] == "bus"]
    stops = mine[(mine["event"] == "leave") & mine["detail"].astype(str).str.startswith("stop")]
    assert list(stops["detail"]) == ["stop at hw_a 700 m: SUMO holds it there",
                                     "stop at hw_b 600 m: SUMO holds it there"]
    forms = mine[mine["event"] == "form"]["time_s"].tolist()
    # formed at 0, and again 10 s (the stop's duration) after each stop began
    assert len(forms) == 3
    for start, back in zip(stops["time_s"], forms[1:], strict=True):
        assert back - start == pytest.approx(10.0, abs=0.15)
    rows = log[log["vehicle"] == "bus"]["time_s"]
    first_stop, second_stop = stops["time_s"].tolist()
    after_first = rows[(rows > first_stop) & (rows < second_stop)]
    after_second = rows[rows > second_stop]
    assert len(after_first) > 500  # driven the ~85 s between the stops at 0.1 s
    assert len(after_second) > 300
    assert run.manifest["vehicles_driven"] == 2


def test_the_fcd_names_the_cavs_by_the_vtype_in_the_file(bus_run):
    run, _, _ = bus_run
    fcd = read_fcd(run.run_dir / "fcd.parquet")
    types = fcd.groupby("vehicle", observed=True)["type"].agg(lambda s: set(s.astype(str)))
    assert types.to_dict() == {"bus": {"BUS"}, "car.0": {"car"}}
    raw = pd.read_parquet(run.run_dir / "fcd.parquet")
    assert "car@car.0" in set(raw["vehicle_type"])  # SUMO's own file keeps the clone


def test_tripinfo_and_emission_types_are_the_vtypes_written(tmp_path):
    from sumo_platoon.outputs.measurements import read_emission_output, read_tripinfo

    trips = tmp_path / "tripinfo.xml"
    trips.write_text(
        '<tripinfos>\n'
        '<tripinfo id="bus" depart="0.00" arrival="196.10" duration="196.10" vType="BUS@bus"/>\n'
        '<tripinfo id="car.0" depart="0.00" arrival="99.60" duration="99.60" vType="car@car.0"/>\n'
        '<tripinfo id="h" depart="1.00" arrival="99.00" duration="98.00" vType="a@b"/>\n'
        '</tripinfos>\n')
    assert read_tripinfo(trips)["type"].astype(str).tolist() == ["BUS", "car", "a@b"]
    emission = tmp_path / "emission.xml"
    emission.write_text(
        '<emission-export>\n<timestep time="0.00">\n'
        '<vehicle id="bus" eclass="HBEFA3/PC_G_EU4" CO2="1" type="BUS@bus" speed="1" lane="e_0" pos="1"/>\n'
        '<vehicle id="h" eclass="HBEFA3/PC_G_EU4" CO2="1" type="human" speed="1" lane="e_0" pos="1"/>\n'
        '</timestep>\n</emission-export>\n')
    assert read_emission_output(emission)["type"].astype(str).tolist() == ["BUS", "human"]
