"""SUMO's other measurement outputs as tidy DataFrames with units in the column names.

- ``edgedata`` / ``lanedata``: ``<edgeData>`` / ``<laneData>`` (``--edgedata-output``, or an
  additional file), traffic measures; ``edge_emissions`` / ``lane_emissions``: the same with
  ``type="emissions"``. One row per interval and edge (lane).
- ``tripinfo``: ``--tripinfo-output``, one row per vehicle, with the ``<emissions>`` child
  (``--device.emissions``) as columns.
- ``summary``: ``--summary-output``, one row per step.
- ``emission``: ``--emission-output``, one row per vehicle and step.

SUMO's units (sumo.dlr.de/docs/Simulation/Output): emission ``*_abs`` and ``*_perVeh``
in mg (fuel too, since SUMO 1.14; electricity in Wh), ``*_normed`` in g/km/h; the
per-step emission output in mg/s (electricity Wh/s, noise dB). Attributes not listed are
kept under their SUMO names, as numbers when they parse as numbers.
"""

from __future__ import annotations

import gzip
from typing import Literal

import numpy as np
import pandas as pd
from lxml import etree

from sumo_platoon.errors import OutputReadError
from sumo_platoon.outputs.vtype_clones import original_vtype
from sumo_platoon.outputs.xmlstream import PathLike, check_file, iter_groups, iter_records

MeasurementKind = Literal["edgedata", "lanedata", "edge_emissions", "lane_emissions",
                          "tripinfo", "summary", "emission"]
KIND_DESCRIPTION = {
    "edgedata": "edgeData traffic measures per interval and edge",
    "lanedata": "laneData traffic measures per interval and lane",
    "edge_emissions": "edgeData emissions per interval and edge",
    "lane_emissions": "laneData emissions per interval and lane",
    "tripinfo": "tripinfo, one row per vehicle",
    "summary": "summary, one row per step",
    "emission": "emission output, per vehicle and step",
}

MEANDATA_TRAFFIC: dict[str, str] = {
    "sampledSeconds": "sampled_s", "traveltime": "travel_time_s",
    "overlapTraveltime": "overlap_travel_time_s", "density": "density_veh_per_km",
    "laneDensity": "lane_density_veh_per_km", "overlapDensity": "overlap_density_veh_per_km", "occupancy": "occupancy_pct",
    "waitingTime": "waiting_time_s", "timeLoss": "time_loss_s", "speed": "speed_mps",
    "speedRelative": "speed_relative", "departed": "n_departed", "arrived": "n_arrived",
    "entered": "n_entered", "left": "n_left", "laneChangedFrom": "n_lane_changed_from",
    "laneChangedTo": "n_lane_changed_to", "teleported": "n_teleported",
}
_SPECIES = ("CO", "CO2", "HC", "PMx", "NOx", "fuel", "electricity")


def _emission_columns(per: str) -> dict[str, str]:
    out = {}
    for s in _SPECIES:
        mass = "Wh" if s == "electricity" else "mg"
        out[f"{s}_abs"] = f"{s}_abs_{mass}"
        out[f"{s}_perVeh"] = f"{s}_per_veh_{mass}"
        out[f"{s}_normed"] = f"{s}_normed_{'Wh' if s == 'electricity' else 'g'}_per_km_h"
        out[s] = f"{s}_{mass}{per}"  # tripinfo emissions (per trip) / emission output (per s)
    return out


MEANDATA_EMISSIONS = {**_emission_columns(""), "sampledSeconds": "sampled_s",
                      "traveltime": "travel_time_s"}
TRIPINFO: dict[str, str] = {
    "id": "vehicle", "depart": "depart_s", "departLane": "depart_lane", "departPos": "depart_pos_m",
    "departSpeed": "depart_speed_mps", "departDelay": "depart_delay_s", "arrival": "arrival_s",
    "arrivalLane": "arrival_lane", "arrivalPos": "arrival_pos_m",
    "arrivalSpeed": "arrival_speed_mps", "duration": "duration_s", "routeLength": "route_length_m",
    "waitingTime": "waiting_time_s", "waitingCount": "waiting_count", "stopTime": "stop_time_s",
    "timeLoss": "time_loss_s", "rerouteNo": "n_reroutes", "devices": "devices", "vType": "type",
    "speedFactor": "speed_factor", "vaporized": "vaporized",
    **_emission_columns(""),
}
SUMMARY: dict[str, str] = {
    "time": "time_s", "loaded": "n_loaded", "inserted": "n_inserted", "running": "n_running",
    "waiting": "n_waiting", "ended": "n_ended", "arrived": "n_arrived",
    "collisions": "n_collisions", "teleports": "n_teleports", "halting": "n_halting",
    "stopped": "n_stopped", "meanWaitingTime": "mean_waiting_time_s",
    "meanTravelTime": "mean_travel_time_s", "meanSpeed": "mean_speed_mps",
    "meanSpeedRelative": "mean_speed_relative", "duration": "wall_duration_ms",
}
EMISSION: dict[str, str] = {
    "id": "vehicle", "eclass": "emission_class", "route": "route", "type": "type",
    "waiting": "waiting_s", "lane": "lane", "pos": "pos_m", "speed": "speed_mps",
    "angle": "angle_deg", "x": "x_m", "y": "y_m", "noise": "noise_dB",
    **_emission_columns("_per_s"),
}
_TEXT = {"detector", "edge", "lane", "vehicle", "depart_lane", "arrival_lane", "devices",
         "type", "vaporized", "emission_class", "route", "interval_id"}


def _peek(path: PathLike, depth: int = 3) -> list[tuple[str, dict[str, str]]]:
    """(tag, attributes) of the first element at each depth 0..depth-1."""
    p = check_file(path)
    found: list[tuple[str, dict[str, str]]] = []
    level = -1
    opener = gzip.open if p.name.endswith(".gz") else open
    try:
        with opener(p, "rb") as fh:
            for event, elem in etree.iterparse(fh, events=("start", "end"), remove_comments=True):
                if event == "start":
                    level += 1
                    if level == len(found):
                        found.append((etree.QName(elem).localname, dict(elem.attrib)))
                    if len(found) == depth:
                        break
                else:
                    level -= 1
                    if level == 0 and len(found) >= 2:  # the first child closed, nothing deeper
                        break
    except (etree.XMLSyntaxError, OSError, EOFError):
        if not found:
            raise
    return found


def measurement_kind(path: PathLike) -> MeasurementKind | None:
    """Which of the outputs above a file holds, from its content; None for anything else."""
    try:
        head = _peek(path)
    except (etree.XMLSyntaxError, OSError, EOFError):
        return None
    if not head:
        return None
    root = head[0][0]
    if root == "tripinfos":
        return "tripinfo"
    if root == "summary":
        return "summary"
    if root == "emission-export":
        return "emission"
    if root == "meandata" and len(head) >= 3 and head[1][0] == "interval" and head[2][0] == "edge":
        edge_attrs = head[2][1]
        lane_level = _has_lanes(path)
        emissions = any(k.endswith("_abs") for k in edge_attrs) or (
            lane_level and any(k.endswith("_abs") for k in _first_lane_attrs(path)))
        if lane_level:
            return "lane_emissions" if emissions else "lanedata"
        return "edge_emissions" if emissions else "edgedata"
    return None


def _first_lane_attrs(path: PathLike) -> dict[str, str]:
    for _tag, attrs, _ctx in iter_records(path, ("lane",)):
        return attrs
    return {}


def _has_lanes(path: PathLike) -> bool:
    try:
        for _tag, _attrs, _ctx in iter_records(path, ("lane",)):
            return True
    except OutputReadError:
        return False
    return False


def _tidy(rows: list[dict[str, str]], mapping: dict[str, str]) -> pd.DataFrame:
    frame = pd.DataFrame(rows)
    frame = frame.rename(columns={k: v for k, v in mapping.items() if k in frame.columns})
    for col in frame.columns:
        if col in _TEXT:
            frame[col] = frame[col].astype(str)
            continue
        converted = pd.to_numeric(frame[col], errors="coerce")
        if converted.notna().sum() == frame[col].notna().sum():
            frame[col] = converted.astype(np.float64)
    return frame


def read_meandata(path: PathLike) -> pd.DataFrame:
    """edgeData / laneData (traffic or emissions): ``begin_s, end_s, interval_id, edge``
    (and ``lane``) then the measures."""
    kind = measurement_kind(path)
    if kind not in ("edgedata", "lanedata", "edge_emissions", "lane_emissions"):
        raise OutputReadError(f"{path}: not an edgeData/laneData output")
    lane_level = kind.startswith("lane")
    mapping = MEANDATA_EMISSIONS if kind.endswith("emissions") else MEANDATA_TRAFFIC
    rows = []
    for _tag, attrs, ctx in iter_records(path, ("lane",) if lane_level else ("edge",),
                                        ("interval", "edge"), expect_root=("meandata",)):
        interval = ctx.get("interval", {})
        row = {"begin_s": interval.get("begin"), "end_s": interval.get("end"),
               "interval_id": interval.get("id", "")}
        if lane_level:
            row["edge"] = ctx.get("edge", {}).get("id", "")
            row["lane"] = attrs.get("id", "")
        else:
            row["edge"] = attrs.get("id", "")
        row.update({k: v for k, v in attrs.items() if k != "id"})
        rows.append(row)
    if not rows:
        return pd.DataFrame(columns=["begin_s", "end_s", "interval_id", "edge"])
    return _tidy(rows, mapping)


def read_tripinfo(path: PathLike) -> pd.DataFrame:
    """One row per ``<tripinfo>``, its ``<emissions>`` child (if any) as columns."""
    trips: list[dict[str, str]] = []
    emissions: dict[str, dict[str, str]] = {}
    for tag, attrs, ctx in iter_records(path, ("tripinfo", "emissions"), ("tripinfo",),
                                        expect_root=("tripinfos",)):
        if tag == "emissions":
            emissions[ctx.get("tripinfo", {}).get("id", "")] = attrs
        else:
            trips.append({**attrs, **emissions.pop(attrs.get("id", ""), {})})
    _original_types(trips, "vType")
    if not trips:
        return pd.DataFrame(columns=list(TRIPINFO.values())[:4])
    return _tidy(trips, TRIPINFO)


def read_summary(path: PathLike) -> pd.DataFrame:
    rows = [attrs for _tag, attrs, _ctx in iter_records(path, ("step",), expect_root=("summary",))]
    if not rows:
        return pd.DataFrame(columns=list(SUMMARY.values()))
    return _tidy(rows, SUMMARY)


def read_emission_output(path: PathLike) -> pd.DataFrame:
    rows = []
    for step, vehicles in iter_groups(path, "timestep", "vehicle", expect_root=("emission-export",)):
        rows += [{"time_s": step.get("time"), **v} for v in vehicles]
    if not rows:
        return pd.DataFrame(columns=["time_s", "vehicle"])
    _original_types(rows, "type")
    return _tidy(rows, EMISSION)


def _original_types(rows: list[dict[str, str]], attr: str) -> None:
    """Each row's vType as the user wrote it: SUMO's clone ``<vType>@<vehicle>`` (any
    per-vehicle vType setter makes one; outputs/vtype_clones.py) named by its vType."""
    for row in rows:
        vtype = row.get(attr)
        if vtype and "@" in vtype:
            row[attr] = original_vtype(vtype, row.get("id", ""))


def read_measurement(path: PathLike) -> tuple[MeasurementKind, pd.DataFrame]:
    kind = measurement_kind(path)
    if kind is None:
        raise OutputReadError(f"{path}: not an edgeData, laneData, tripinfo, summary or emission output")
    reader = {"tripinfo": read_tripinfo, "summary": read_summary,
              "emission": read_emission_output}.get(kind, read_meandata)
    return kind, reader(path)
