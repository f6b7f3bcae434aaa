"""Readers on real SUMO output (tests/data/sumo_small/, made by make_sumo_fixtures.py) and
on missing, empty, truncated and wrong-kind files."""

from __future__ import annotations

import gzip
from pathlib import Path

import numpy as np
import pytest

from sumo_platoon.errors import OutputReadError
from sumo_platoon.outputs import detectors, fcd, ssm

DATA = Path(__file__).parent / "data" / "sumo_small"


@pytest.fixture(scope="module")
def fcd_xml():
    return fcd.read_fcd(DATA / "fcd.xml")


def test_fcd_three_encodings_agree(fcd_xml):
    gz = fcd.read_fcd(DATA / "fcd.xml.gz")
    pq = fcd.read_fcd(DATA / "fcd.parquet")
    assert len(fcd_xml) == len(gz) == len(pq) == 3 * 150  # 3 vehicles, 15 s at 0.1 s
    for col in ("time_s", "x_m", "pos_m", "speed_mps", "accel_mps2"):
        np.testing.assert_array_equal(fcd_xml[col].to_numpy(), gz[col].to_numpy())
        # Parquet keeps full precision (speeds as float32), XML has 4 decimals
        np.testing.assert_allclose(fcd_xml[col].to_numpy(), pq[col].to_numpy(), atol=6e-4)
    assert list(fcd_xml["vehicle"].unique()) == ["p0.v0", "p0.v1", "p0.v2"]
    assert fcd_xml["speed_mps"].dtype == np.float64


def test_fcd_values_are_sumo_physics(fcd_xml):
    v0 = fcd_xml[fcd_xml["vehicle"] == "p0.v0"]
    # the exogenous vehicle cruises at its maxSpeed of 15 m/s from pos 100
    np.testing.assert_allclose(v0["speed_mps"], 15.0)
    np.testing.assert_allclose(v0["pos_m"].to_numpy()[-1], 100 + 15 * 14.9, atol=1e-3)
    v1 = fcd_xml[fcd_xml["vehicle"] == "p0.v1"]
    # SUMO's acceleration is the backward difference of the speeds
    dv = np.diff(v1["speed_mps"].to_numpy()) / 0.1
    np.testing.assert_allclose(v1["accel_mps2"].to_numpy()[1:], dv, atol=2e-3)


def test_e1_intervals():
    e1 = detectors.read_e1(DATA / "e1_250.xml")
    assert list(e1["begin_s"]) == [0, 5, 10]
    assert e1["n_veh_contrib"].sum() == 3
    assert "flow_veh_per_h" in e1.columns and "occupancy_pct" in e1.columns
    # an empty interval has SUMO's speed -1, read as NaN
    assert np.isnan(e1.loc[e1["n_veh_contrib"] == 0, "speed_mps"]).all()


def test_instant_events_and_passing_times():
    inst = detectors.read_instant(DATA / "instant_250.xml")
    assert set(inst["state"]) == {"enter", "stay", "leave"}
    times = detectors.passing_times_s(inst)
    # p0.v0 departs at 100 m at 15 m/s: its front reaches 250 m at exactly 10 s
    assert times["p0.v0"] == pytest.approx(10.0, abs=1e-4)
    assert times["p0.v0"] < times["p0.v1"] < times["p0.v2"]


def test_e2_intervals():
    e2 = detectors.read_e2(DATA / "e2_a.xml")
    assert {"mean_speed_mps", "sampled_s", "max_jam_length_m"} <= set(e2.columns)
    assert e2["n_veh_entered"].sum() == 3


@pytest.mark.parametrize(
    "name, kind",
    [("e1_250.xml", "e1"), ("instant_250.xml", "instant"), ("e2_a.xml", "e2"),
     ("ssm.xml", None), ("fcd.xml", None)],
)
def test_kind_from_content(name, kind, tmp_path):
    renamed = tmp_path / "whatever.out"  # the name says nothing
    renamed.write_bytes((DATA / name).read_bytes())
    assert detectors.detector_kind(renamed) == kind


def test_ssm_trajectories():
    t = ssm.read_ssm_ttc(DATA / "ssm.xml")
    pair = t[(t["ego"] == "p0.v1") & (t["foe"] == "p0.v0")]
    assert (pair["encounter_type"] == ssm.ENCOUNTER_FOLLOWING_FOLLOWER).all()
    # at t = 0: gap 100 - 5 - 65 = 30 m, closing 32 - 15 = 17 m/s
    assert pair["ttc_s"].iloc[0] == pytest.approx(30 / 17, abs=1e-4)
    conflicts = ssm.read_ssm_conflicts(DATA / "ssm.xml")
    row = conflicts[(conflicts["ego"] == "p0.v1") & (conflicts["foe"] == "p0.v0")].iloc[0]
    assert row["min_ttc_s"] == pytest.approx(pair["ttc_s"].min())


# --- broken files -------------------------------------------------------------------

READERS = [
    (fcd.read_fcd, "fcd.xml"),
    (fcd.read_fcd, "fcd.parquet"),
    (detectors.read_e1, "e1_250.xml"),
    (detectors.read_instant, "instant_250.xml"),
    (detectors.read_e2, "e2_a.xml"),
    (ssm.read_ssm_ttc, "ssm.xml"),
]


@pytest.mark.parametrize("reader, name", READERS)
def test_missing_file_is_named(reader, name, tmp_path):
    path = tmp_path / name
    with pytest.raises(OutputReadError, match="does not exist") as info:
        reader(path)
    assert str(path) in str(info.value)


@pytest.mark.parametrize("reader, name", READERS)
def test_empty_file_is_named(reader, name, tmp_path):
    path = tmp_path / name
    path.write_bytes(b"")
    with pytest.raises(OutputReadError, match="empty") as info:
        reader(path)
    assert str(path) in str(info.value)


@pytest.mark.parametrize("reader, name", READERS)
def test_truncated_file_is_named(reader, name, tmp_path):
    data = (DATA / name).read_bytes()
    path = tmp_path / name
    path.write_bytes(data[: len(data) * 2 // 3])
    with pytest.raises(OutputReadError, match="truncated") as info:
        reader(path)
    assert str(path) in str(info.value)


def test_truncated_gzip(tmp_path):
    data = (DATA / "fcd.xml.gz").read_bytes()
    path = tmp_path / "fcd.xml.gz"
    path.write_bytes(data[: len(data) // 2])
    with pytest.raises(OutputReadError, match="truncated"):
        fcd.read_fcd(path)


def test_gzip_detected_by_content(tmp_path):
    path = tmp_path / "fcd_no_suffix"
    path.write_bytes(gzip.compress((DATA / "fcd.xml").read_bytes()))
    assert len(fcd.read_fcd(path)) == 450


def test_wrong_kind_is_refused(tmp_path):
    with pytest.raises(OutputReadError, match="e1"):
        detectors.read_e2(DATA / "e1_250.xml")
    with pytest.raises(OutputReadError, match="root element"):
        fcd.read_fcd_xml(DATA / "e1_250.xml")


def test_header_only_output_is_an_empty_frame(tmp_path):
    path = tmp_path / "fcd.xml"
    path.write_text('<?xml version="1.0"?>\n<fcd-export>\n</fcd-export>\n')
    frame = fcd.read_fcd(path)
    assert frame.empty and "speed_mps" in frame.columns
    path = tmp_path / "instant.xml"
    path.write_text("<instantE1>\n</instantE1>\n")
    assert detectors.read_instant(path).empty


@pytest.mark.parametrize("reader, name", READERS)
def test_any_cut_is_a_clear_error_or_a_frame(reader, name, tmp_path):
    """Cut the file at many points: the reader raises OutputReadError or returns a frame,
    never anything else (SUMO killed at any moment)."""
    data = (DATA / name).read_bytes()
    path = tmp_path / name
    for cut in np.linspace(1, len(data) - 1, 25).astype(int):
        path.write_bytes(data[:cut])
        try:
            frame = reader(path)
        except OutputReadError as exc:
            assert str(path) in str(exc)
        else:
            assert hasattr(frame, "columns")


# --- detector kinds and -1 read by hand ---------------------------------------------


def _detector_file(tmp_path: Path, root: str, record: str) -> Path:
    path = tmp_path / "det.xml"
    path.write_text(f'<?xml version="1.0"?>\n<{root}>\n    {record}\n</{root}>\n')
    return path


@pytest.mark.parametrize("root, record, kind", [
    # each kind told by either of its two attributes alone
    ("detector", '<interval begin="0" end="5" id="d" nVehContrib="2"/>', "e1"),
    ("detector", '<interval begin="0" end="5" id="d" harmonicMeanSpeed="9.5"/>', "e1"),
    ("detector", '<interval begin="0" end="5" id="d" sampledSeconds="3.5"/>', "e2"),
    ("detector", '<interval begin="0" end="5" id="d" meanMaxJamLengthInMeters="0"/>', "e2"),
    ("e3Detector", '<interval begin="0" end="5" id="d" meanTravelTime="12.5"/>', "e3"),
    ("detector", '<interval begin="0" end="5" id="d" vehicleSum="4"/>', "e3"),
    # none of them, another record, another root: not a detector output
    ("detector", '<interval begin="0" end="5" id="d" flow="100"/>', None),
    ("detector", '<edge begin="0" end="5" id="d" nVehContrib="2"/>', None),
    ("meandata", '<interval begin="0" end="5" id="d" nVehContrib="2"/>', None),
])
def test_detector_kind_by_hand(tmp_path, root, record, kind):
    assert detectors.detector_kind(_detector_file(tmp_path, root, record)) == kind


def test_read_detector_gives_the_kind_and_its_frame(tmp_path):
    path = _detector_file(tmp_path, "e3Detector",
                          '<interval begin="0" end="5" id="d" meanTravelTime="12.5" '
                          'meanSpeed="-1" meanTimeLoss="0" vehicleSum="4"/>')
    kind, frame = detectors.read_detector(path)
    assert kind == "e3"
    assert list(frame["mean_travel_time_s"]) == [12.5] and list(frame["vehicle_sum"]) == [4.0]
    assert np.isnan(frame["mean_speed_mps"].iloc[0])  # E3's -1: nothing measured
    assert frame["mean_time_loss_s"].iloc[0] == 0.0
    with pytest.raises(OutputReadError, match="not an E1, instant E1, E2 or E3"):
        detectors.read_detector(DATA / "fcd.xml")


def test_minus_one_is_missing_only_below_0_and_every_mean_column_only_for_e3(tmp_path):
    # E1: speed -1 is "nothing measured"; 0 and 0.5 m/s are speeds
    path = _detector_file(tmp_path, "detector",
                          '<interval begin="0" end="5" id="d" nVehContrib="1" speed="-1"/>\n'
                          '<interval begin="5" end="10" id="d" nVehContrib="1" speed="0"/>\n'
                          '<interval begin="10" end="15" id="d" nVehContrib="1" speed="0.5"/>')
    speeds = detectors.read_e1(path)["speed_mps"].to_numpy()
    assert np.isnan(speeds[0]) and list(speeds[1:]) == [0.0, 0.5]
    # E2's mean_* columns other than the listed two keep -1 (a number there), E3's do not
    path = _detector_file(tmp_path, "detector",
                          '<interval begin="0" end="5" id="d" sampledSeconds="1" '
                          'meanOccupancy="-1" meanHaltingDuration="-1"/>')
    e2 = detectors.read_e2(path)
    assert e2["mean_occupancy_pct"].iloc[0] == -1.0
    assert e2["mean_halting_duration_s"].iloc[0] == -1.0
    path = _detector_file(tmp_path, "e3Detector",
                          '<interval begin="0" end="5" id="d" meanTravelTime="-1" '
                          'meanHaltsPerVehicle="-1" vehicleSum="-1"/>')
    _, e3 = detectors.read_detector(path)
    assert np.isnan(e3["mean_travel_time_s"].iloc[0])
    assert np.isnan(e3["mean_halts_per_vehicle"].iloc[0])
    assert e3["vehicle_sum"].iloc[0] == -1.0  # not a mean_* column
