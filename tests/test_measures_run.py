"""What measures/run.py reads from a run folder, piece by piece, against hand-written
manifests: every form the detector list may take, the step, the vehicle lengths, which
instantInductionLoop file belongs to which position, and how the JSON is written."""

from __future__ import annotations

import json
import math

import numpy as np
import pandas as pd
import pytest

from sumo_platoon.errors import OutputReadError
from sumo_platoon.measures import run
from tests.test_measures_moe import VEHICLES, _write_run


def _manifest(tmp_path, doc) -> dict:
    (tmp_path / "manifest.json").write_text(doc if isinstance(doc, str) else json.dumps(doc))
    return run.read_manifest(tmp_path)


def test_read_manifest_refuses_what_is_not_a_run_manifest(tmp_path):
    with pytest.raises(OutputReadError, match="does not exist"):
        run.read_manifest(tmp_path)
    with pytest.raises(OutputReadError, match="not valid JSON"):
        _manifest(tmp_path, "{not json")
    for doc in ([1, 2], {"vehicles": []}, {"status": "ok"}):
        with pytest.raises(OutputReadError, match='no "vehicles" list'):
            _manifest(tmp_path, doc)
    with pytest.raises(OutputReadError, match=r"vehicles\[1\] lacks id, platoon or member"):
        _manifest(tmp_path, {"vehicles": [VEHICLES[0], {"id": "x", "platoon": 0}]})
    with pytest.raises(OutputReadError, match=r"vehicles\[0\] lacks"):
        _manifest(tmp_path, {"vehicles": ["p0.v0"]})
    assert _manifest(tmp_path, {"vehicles": VEHICLES})["vehicles"][2]["id"] == "p0.v2"
    bare = [{"id": "a", "platoon": 0, "member": 1}]  # exactly the keys needed
    assert _manifest(tmp_path, {"vehicles": bare})["vehicles"] == bare


@pytest.mark.parametrize("key, value", [("platoon", "x"), ("member", 1.0), ("member", True),
                                        ("platoon", None)])
def test_read_manifest_refuses_a_platoon_or_member_that_is_not_an_integer(tmp_path, key, value):
    # a bool is an int to Python, but not a platoon number the engine writes
    vehicles = [dict(VEHICLES[0]), dict(VEHICLES[1], **{key: value})]
    with pytest.raises(OutputReadError, match=rf"vehicles\[1\]\.{key} = {value!r}: expected an "
                                              r"integer \(the engine writes one\)"):
        _manifest(tmp_path, {"vehicles": vehicles})


@pytest.mark.parametrize("detectors, positions", [
    ([100, 250.5], [100.0, 250.5]),
    ([{"position_m": 100}, {"pos_m": 200}, {"position": 300}, {"name": "x"}], [100.0, 200.0, 300.0]),
    ({"positions_m": [50.0, 3000.0]}, [50.0, 3000.0]),
    ({"positions": [7]}, [7.0]),
    (None, []),
])
def test_detector_positions_in_every_form(detectors, positions):
    assert run.detector_positions_m({"detectors": detectors}) == positions


def test_instant_file_matches_the_position_to_a_micrometre(tmp_path):
    for name in ("instant_100.5.xml", "instant_250.xml", "instant_x.xml"):
        (tmp_path / name).write_text("<instantE1/>")
    assert run._instant_file(tmp_path, 250.0).name == "instant_250.xml"
    assert run._instant_file(tmp_path, 100.5).name == "instant_100.5.xml"
    assert run._instant_file(tmp_path, 250.0000009).name == "instant_250.xml"
    assert run._instant_file(tmp_path, 250.000001005) is None  # beyond 1e-6 m
    assert run._instant_file(tmp_path, 300.0) is None


def test_step_from_the_manifest():
    assert run._step_s({"step_s": 0.05}) == 0.05
    assert run._step_s({"discretisation": {"step_s": 0.2}}) == 0.2
    assert run._step_s({"scenario": {"step_s": 1}}) == 1.0
    assert run._step_s({"step_s": "0.1", "scenario": {"step_s": 0.3}}) == 0.3  # a string is no step
    assert run._step_s({"scenario": "s.yaml"}) is None


def test_vehicle_lengths_own_then_platoon_then_five_metres():
    manifest = {
        "vehicles": [{"id": "a", "platoon": 0, "member": 0}, {"id": "b", "platoon": 0, "member": 1},
                     {"id": "c", "platoon": 1, "member": 1, "length_m": 12.5},
                     {"id": "d", "platoon": 1, "member": 2}, {"id": "e", "platoon": 2, "member": 1}],
        "scenario": {"platoons": [{"params": {"vehicle": {"length_m": 4.2}}},
                                  {"params": {"vehicle": {"length_m": 7}}},
                                  {"params": {}}]},
    }
    assert run.vehicle_lengths_m(manifest) == {"a": 4.2, "b": 4.2, "c": 12.5, "d": 7.0, "e": 5.0}
    assert run.vehicle_lengths_m({"vehicles": manifest["vehicles"][:2]}) == {"a": 5.0, "b": 5.0}


def test_the_most_downstream_detector_and_its_file(tmp_path):
    (tmp_path / "instant_3000.xml").write_text("<instantE1/>")
    (tmp_path / "mine.xml").write_text("<instantE1/>")
    listed = {"detectors": [{"position_m": 3000.0, "instant": "mine.xml"}, {"position_m": 50.0}]}
    assert run._downstream_detector(tmp_path, listed) == (3000.0, tmp_path / "mine.xml")
    missing = {"detectors": [{"position_m": 3000.0, "instant": "gone.xml"}, {"position_m": 50.0}]}
    assert run._downstream_detector(tmp_path, missing) == (3000.0, tmp_path / "instant_3000.xml")
    plain = {"detectors": {"positions_m": [3000.0, 50.0]}}
    assert run._downstream_detector(tmp_path, plain) == (3000.0, tmp_path / "instant_3000.xml")
    assert run._downstream_detector(tmp_path, {"detectors": [50.0]}) == (50.0, None)
    assert run._downstream_detector(tmp_path, {}) == (None, None)


def test_jsonable():
    assert run._jsonable(None) is None and run._jsonable(pd.NA) is None
    assert run._jsonable(np.int64(3)) == 3 and type(run._jsonable(np.int64(3))) is int
    assert run._jsonable(np.float32(0.5)) == 0.5 and type(run._jsonable(np.float32(0.5))) is float
    assert run._jsonable(math.nan) is None
    assert run._jsonable(math.inf) == "inf" and run._jsonable(-math.inf) == "-inf"
    assert run._jsonable("x") == "x"


def test_moe_json_is_two_space_indented_and_ends_with_a_newline(tmp_path):
    folder = tmp_path / "run"
    _write_run(folder)
    table = run.moe_for_run(folder, measurement_position_m=50.0)
    text = (folder / "moe.json").read_text()
    doc = json.loads(text)
    assert text == json.dumps(doc, indent=2) + "\n"
    assert doc["measurement_position_m"] == 50.0
    # at 50 m every vehicle is already beyond: no passing, no outflow
    assert math.isnan(table.iloc[0]["Q_vehps"]) and doc["rows"][0]["Q_vehps"] is None
    inputs = run.run_inputs(folder)
    assert inputs["detector_position_m"] == 3000.0 and inputs["step_s"] == 0.1
    assert inputs["passing_times_s"] == {"p0.v0": 10.0, "p0.v1": 12.0, "p0.v2": 13.5}
    assert inputs["vehicle_length_m"] == {"p0.v0": 5.0, "p0.v1": 5.0, "p0.v2": 5.0}
    # p0.v0 passes 103.5 m at 0.35 s, the members never do: no outflow
    table = run.moe_table_for_run(folder, measurement_position_m=103.5)
    assert math.isnan(table.iloc[0]["Q_vehps"])


def test_vehicle_lags_and_the_lag_method_from_the_manifest():
    manifest = {
        "vehicles": [{"id": "a", "platoon": 0, "member": 0}, {"id": "b", "platoon": 1, "member": 1}],
        "scenario": {"platoons": [{"params": {"vehicle": {"actuation_lag_s": 0.5}}}, {"params": {}}],
                     "lag_method": "euler"},
        "discretisation": {"lag_method": "zoh"},
    }
    assert run.vehicle_lags_s(manifest) == {"a": 0.5}  # platoon 1 gives none: left out
    assert run.run_lag_method(manifest) == "zoh"  # the discretisation first
    del manifest["discretisation"]
    assert run.run_lag_method(manifest) == "euler"
    assert run.run_lag_method({"vehicles": []}) is None
