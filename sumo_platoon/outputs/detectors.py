"""SUMO detector outputs as tidy DataFrames with units in the column names.

- ``read_e1``: ``<inductionLoop>`` output, one row per aggregation interval and detector.
- ``read_instant``: ``<instantInductionLoop>`` output, one row per event
  (``enter``/``stay``/``leave``) of a vehicle at the loop.
- ``read_e2``: ``<laneAreaDetector>`` output, one row per interval and detector.
- ``detector_kind``: which of the three a file holds, decided from its root element and the
  attributes of its first record, never from the file name (so any SUMO run's files work).

SUMO writes -1 for a speed or length of an interval in which no vehicle was seen; those
become NaN. Attributes this module does not know are kept, under their SUMO names, as
numbers when they parse as numbers.
"""

from __future__ import annotations

import re
from typing import Literal

import numpy as np
import pandas as pd

from sumo_platoon.errors import OutputReadError
from sumo_platoon.outputs.xmlstream import PathLike, first_child, iter_records

DetectorKind = Literal["e1", "instant", "e2", "e3"]

E1_COLUMNS: dict[str, str] = {
    "id": "detector",
    "begin": "begin_s",
    "end": "end_s",
    "nVehContrib": "n_veh_contrib",
    "flow": "flow_veh_per_h",
    "occupancy": "occupancy_pct",
    "speed": "speed_mps",
    "harmonicMeanSpeed": "harmonic_mean_speed_mps",
    "length": "length_m",
    "nVehEntered": "n_veh_entered",
}
INSTANT_COLUMNS: dict[str, str] = {
    "id": "detector",
    "time": "time_s",
    "state": "state",
    "vehID": "vehicle",
    "speed": "speed_mps",
    "length": "length_m",
    "type": "type",
    "occupancy": "occupancy_s",  # on "leave": time the vehicle was on the loop
    "gap": "gap_s",
}
E2_COLUMNS: dict[str, str] = {
    "id": "detector",
    "begin": "begin_s",
    "end": "end_s",
    "sampledSeconds": "sampled_s",
    "nVehEntered": "n_veh_entered",
    "nVehLeft": "n_veh_left",
    "nVehSeen": "n_veh_seen",
    "meanSpeed": "mean_speed_mps",
    "meanTimeLoss": "mean_time_loss_s",
    "meanOccupancy": "mean_occupancy_pct",
    "maxOccupancy": "max_occupancy_pct",
    "meanMaxJamLengthInVehicles": "mean_max_jam_length_veh",
    "meanMaxJamLengthInMeters": "mean_max_jam_length_m",
    "maxJamLengthInVehicles": "max_jam_length_veh",
    "maxJamLengthInMeters": "max_jam_length_m",
    "jamLengthInVehiclesSum": "jam_length_veh_sum",
    "jamLengthInMetersSum": "jam_length_m_sum",
    "meanHaltingDuration": "mean_halting_duration_s",
    "maxHaltingDuration": "max_halting_duration_s",
    "haltingDurationSum": "halting_duration_sum_s",
    "meanIntervalHaltingDuration": "mean_interval_halting_duration_s",
    "maxIntervalHaltingDuration": "max_interval_halting_duration_s",
    "intervalHaltingDurationSum": "interval_halting_duration_sum_s",
    "startedHalts": "started_halts",
    "meanVehicleNumber": "mean_vehicle_number",
    "maxVehicleNumber": "max_vehicle_number",
}
E3_COLUMNS: dict[str, str] = {
    "id": "detector",
    "begin": "begin_s",
    "end": "end_s",
    "meanTravelTime": "mean_travel_time_s",
    "meanOverlapTravelTime": "mean_overlap_travel_time_s",
    "meanSpeed": "mean_speed_mps",
    "meanHaltsPerVehicle": "mean_halts_per_vehicle",
    "meanTimeLoss": "mean_time_loss_s",
    "vehicleSum": "vehicle_sum",
    "meanSpeedWithin": "mean_speed_within_mps",
    "meanHaltsPerVehicleWithin": "mean_halts_per_vehicle_within",
    "meanDurationWithin": "mean_duration_within_s",
    "vehicleSumWithin": "vehicle_sum_within",
    "meanIntervalSpeedWithin": "mean_interval_speed_within_mps",
    "meanIntervalHaltsPerVehicleWithin": "mean_interval_halts_per_vehicle_within",
    "meanIntervalDurationWithin": "mean_interval_duration_within_s",
    "meanTimeLossWithin": "mean_time_loss_within_s",
}
_TEXT = {"detector", "state", "vehicle", "type"}
# -1 is SUMO's "nothing measured" for these (E3: every mean_* column)
_MINUS_ONE_IS_MISSING = {
    "speed_mps", "harmonic_mean_speed_mps", "length_m", "mean_speed_mps", "mean_time_loss_s",
}


def _minus_one_is_missing(kind: str, column: str) -> bool:
    return column in _MINUS_ONE_IS_MISSING or (kind == "e3" and column.startswith("mean_"))


_ROOTS: dict[str, tuple[str, ...]] = {
    "e1": ("detector",),
    "e2": ("detector",),
    "instant": ("instantE1",),
    "e3": ("e3Detector", "detector"),
}
_RECORD: dict[str, str] = {"e1": "interval", "e2": "interval", "instant": "instantOut", "e3": "interval"}
_MAPS: dict[str, dict[str, str]] = {
    "e1": E1_COLUMNS, "e2": E2_COLUMNS, "instant": INSTANT_COLUMNS, "e3": E3_COLUMNS,
}


def detector_kind(path: PathLike) -> DetectorKind | None:
    """"e1", "instant", "e2" or "e3" from the file's content; None for any other XML.

    A detector root without any record is read to its end: if it is cut there (SUMO killed
    before its first interval) that is an ``OutputReadError``, not "some other XML"."""
    root, child, attrs = first_child(path)
    if root == "instantE1":
        return "instant"
    if root in ("detector", "e3Detector") and child is None:
        for _ in iter_records(path, ("interval",)):  # raises on a truncated file
            pass
        return None  # a whole file with no interval at all: its kind cannot be told
    if root not in ("detector", "e3Detector") or child != "interval":
        return None
    if "nVehContrib" in attrs or "harmonicMeanSpeed" in attrs:
        return "e1"
    if "sampledSeconds" in attrs or "meanMaxJamLengthInMeters" in attrs:
        return "e2"
    if "meanTravelTime" in attrs or "vehicleSum" in attrs:
        return "e3"
    return None


def _frame(path: PathLike, kind: str) -> pd.DataFrame:
    mapping = _MAPS[kind]
    rows = [
        attrs
        for _tag, attrs, _ctx in iter_records(path, (_RECORD[kind],), expect_root=_ROOTS[kind])
    ]
    frame = pd.DataFrame(rows)
    if frame.empty:
        return pd.DataFrame({name: pd.Series(dtype=object if name in _TEXT else float)
                             for name in mapping.values()})
    frame = frame.rename(columns=mapping)
    for col in frame.columns:
        if col in _TEXT:
            frame[col] = frame[col].astype(str)
            continue
        converted = pd.to_numeric(frame[col], errors="coerce")
        if converted.notna().sum() == frame[col].notna().sum():
            frame[col] = converted.astype(np.float64)
            if _minus_one_is_missing(kind, col):
                frame.loc[frame[col] < 0, col] = np.nan
    return frame


def read_e1(path: PathLike) -> pd.DataFrame:
    """inductionLoop interval aggregates (flow in veh/h, occupancy in %, speeds in m/s)."""
    return _checked(path, "e1")


def read_instant(path: PathLike) -> pd.DataFrame:
    """instantInductionLoop events: ``time_s`` of ``enter`` is when the front bumper
    crossed the loop (SUMO interpolates within the step), ``leave`` when the rear did."""
    return _checked(path, "instant")


def read_e2(path: PathLike) -> pd.DataFrame:
    """laneAreaDetector interval aggregates."""
    return _checked(path, "e2")


def read_detector(path: PathLike) -> tuple[DetectorKind, pd.DataFrame]:
    """(kind, tidy frame) for a detector output of any kind; ``OutputReadError`` otherwise."""
    kind = detector_kind(path)
    if kind is None:
        raise OutputReadError(f"{path}: not an E1, instant E1, E2 or E3 detector output")
    return kind, _frame(path, kind)


def _check_kind(path: PathLike, kind: str) -> None:
    found = detector_kind(path)
    root, child, _ = first_child(path)
    if found is not None and found != kind:
        raise OutputReadError(f"{path}: holds {found} detector output, not {kind}")
    if found is None and child is not None:
        raise OutputReadError(f"{path}: root <{root}> with <{child}> records is not {kind} output")


def _checked(path: PathLike, kind: str) -> pd.DataFrame:
    _check_kind(path, kind)
    return _frame(path, kind)


def passing_times_s(instant: pd.DataFrame) -> pd.Series:
    """First ``enter`` time of each vehicle at the loop(s) of ``instant``, indexed by vehicle."""
    enter = instant[instant["state"] == "enter"]
    return enter.groupby("vehicle")["time_s"].min()


_PLAIN_DECIMAL = re.compile(r"-?[0-9]+(\.[0-9]+)?")


def instant_passing_times_s(path: PathLike) -> dict[str, float]:
    """``passing_times_s(read_instant(path)).to_dict()``, the same file checks and values,
    read straight from the records: the frame and its dtype conversions cost 10 ms of a
    sweep point's 40 ms of measures for a 6 KB file. A record without a time, state or
    vehicle, or with a time that is not a plain decimal (SUMO writes ``12.34``), takes
    the frame's path, so what pandas makes of it stays the answer."""
    _check_kind(path, "instant")
    first: dict[str, float] = {}
    for _tag, attrs, _ctx in iter_records(path, ("instantOut",), expect_root=("instantE1",)):
        time, state, vehicle = attrs.get("time"), attrs.get("state"), attrs.get("vehID")
        if time is None or state is None or vehicle is None or not _PLAIN_DECIMAL.fullmatch(time):
            return passing_times_s(read_instant(path)).to_dict()
        if state != "enter":
            continue
        t = float(time)  # a plain decimal: the value pandas' to_numeric gives it
        # <=: of two equal times the later record's, as the frame's groupby min keeps it
        # (they differ only as 0.0 and -0.0)
        if vehicle not in first or t <= first[vehicle]:
            first[vehicle] = t
    return {vehicle: first[vehicle] for vehicle in sorted(first)}  # groupby's order
