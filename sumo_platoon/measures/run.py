"""Measures of effectiveness of a run folder: read its outputs, write moe.csv and moe.json.

The engine calls ``moe_for_run(run_dir)`` at the end of every run; ``sumo-platoon metrics``
calls it again with other conventions. Inputs, per docs/architecture.md ("The run folder"):
``manifest.json`` (vehicles in road order with platoon and member; detectors with their
corridor position and instant file; the step), the FCD (``fcd.parquet``, ``fcd.xml`` or
``fcd.xml.gz``) and, for the outflow, the instantInductionLoop output ``instant_<pos>.xml`` at the most downstream detector position
(without it the passings are interpolated from the FCD at that position). Positions along
the road, for gaps and interpolated passings, are each vehicle's route position: its
``start_position_m`` in the manifest plus SUMO's odometer (measures/route_position.py), on
any geometry.
"""

from __future__ import annotations

import json
import math
import re
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from sumo_platoon import limits
from sumo_platoon.atomic import write_text_atomic
from sumo_platoon.errors import OutputReadError
from sumo_platoon.manifest import MANIFEST_NAME
from sumo_platoon.measures.moe import MoeConventions, compute_moe, moe_column
from sumo_platoon.measures.moe_stream import compute_moe_chunked_for
from sumo_platoon.outputs.detectors import instant_passing_times_s
from sumo_platoon.outputs.fcd import find_fcd, read_fcd
from sumo_platoon.outputs.fcd_chunks import file_columns, iter_fcd_chunks
from sumo_platoon.rundir import MOE_CSV, MOE_JSON

_NUMBER = re.compile(r"[-+]?\d+(?:\.\d*)?")


def read_manifest(run_dir: str | Path) -> dict[str, Any]:
    path = Path(run_dir) / MANIFEST_NAME
    if not path.exists():
        raise OutputReadError(f"{path}: file does not exist (not a run folder?)")
    try:
        manifest = limits.read_json_file(
            path, lambda key, message: OutputReadError(f"{key}: {message}" if key else message))
    except (json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise OutputReadError(f"{path}: not valid JSON ({exc})") from exc
    if not isinstance(manifest, dict) or not manifest.get("vehicles"):
        raise OutputReadError(f"{path}: no \"vehicles\" list")
    for k, v in enumerate(manifest["vehicles"]):
        if not isinstance(v, dict) or not {"id", "platoon", "member"} <= set(v):
            raise OutputReadError(f"{path}: vehicles[{k}] lacks id, platoon or member")
        for key in ("platoon", "member"):  # int() of them below: a word gave a traceback
            value = v[key]
            if isinstance(value, bool) or not isinstance(value, int):
                raise OutputReadError(f"{path}: vehicles[{k}].{key} = {value!r}: expected an "
                                      f"integer (the engine writes one)")
    return manifest


def detector_positions_m(manifest: dict[str, Any]) -> list[float]:
    """Detector positions from the manifest: a list of numbers, of {"position_m": x}, or
    a {"positions_m": [...]} mapping."""
    raw = manifest.get("detectors") or []
    if isinstance(raw, dict):
        raw = raw.get("positions_m", raw.get("positions", []))
    out = []
    for item in raw:
        if isinstance(item, dict):
            item = item.get("position_m", item.get("pos_m", item.get("position")))
        if item is not None:
            out.append(float(item))
    return out


def _instant_file(run_dir: Path, position_m: float) -> Path | None:
    for path in sorted(run_dir.glob("instant_*.xml")):
        m = _NUMBER.search(path.stem[len("instant_"):])
        if m and math.isclose(float(m.group()), position_m, abs_tol=1e-6):
            return path
    return None


def _step_s(manifest: dict[str, Any]) -> float | None:
    for holder in (manifest, manifest.get("discretisation"), manifest.get("scenario")):
        if isinstance(holder, dict) and isinstance(holder.get("step_s"), int | float):
            return float(holder["step_s"])
    return None


def vehicle_lengths_m(manifest: dict[str, Any]) -> dict[str, float]:
    """Per vehicle: its own ``length_m``, else its platoon's vehicle length in the resolved
    scenario (the exogenous vehicle 0 of platoon 0 takes platoon 0's), else 5 m."""
    by_platoon: dict[int, float] = {}
    scenario = manifest.get("scenario")
    platoons = scenario.get("platoons") if isinstance(scenario, dict) else None
    for k, spec in enumerate(platoons or []):
        try:
            by_platoon[k] = float(spec["params"]["vehicle"]["length_m"])
        except (KeyError, TypeError, ValueError):
            continue
    out = {}
    for v in manifest["vehicles"]:
        length = v.get("length_m", by_platoon.get(int(v["platoon"]), 5.0))
        out[str(v["id"])] = float(length)
    return out


def vehicle_lags_s(manifest: dict[str, Any]) -> dict[str, float]:
    """Per vehicle, its platoon's actuation lag phi in the resolved scenario (for the "lag"
    jerk reading); vehicles of a platoon without one are left out."""
    scenario = manifest.get("scenario")
    platoons = scenario.get("platoons") if isinstance(scenario, dict) else None
    by_platoon: dict[int, float] = {}
    for k, spec in enumerate(platoons or []):
        try:
            by_platoon[k] = float(spec["params"]["vehicle"]["actuation_lag_s"])
        except (KeyError, TypeError, ValueError):
            continue
    return {str(v["id"]): by_platoon[int(v["platoon"])] for v in manifest["vehicles"]
            if int(v["platoon"]) in by_platoon}


def run_lag_method(manifest: dict[str, Any]) -> str | None:
    for holder in (manifest.get("discretisation"), manifest.get("scenario"), manifest):
        if isinstance(holder, dict) and isinstance(holder.get("lag_method"), str):
            return holder["lag_method"]
    return None


def _downstream_detector(d: Path, manifest: dict[str, Any]) -> tuple[float | None, Path | None]:
    """(position along the corridor, its instantInductionLoop file if there) of the most
    downstream detector."""
    raw = manifest.get("detectors")
    if isinstance(raw, list) and raw and all(isinstance(x, dict) and "position_m" in x for x in raw):
        last = max(raw, key=lambda x: float(x["position_m"]))
        name = last.get("instant")
        path = d / name if name and (d / name).exists() else _instant_file(d, float(last["position_m"]))
        return float(last["position_m"]), path
    positions = detector_positions_m(manifest)
    if not positions:
        return None, None
    return max(positions), _instant_file(d, max(positions))


def run_inputs(run_dir: str | Path, measurement_position_m: float | None = None) -> dict[str, Any]:
    """Everything ``compute_moe`` needs from a run folder, read once, as its keyword
    arguments (``fcd``, ``vehicles``, ``passing_times_s``, ``detector_position_m``,
    ``step_s``, ``vehicle_length_m``): ``compute_moe(**inputs, conventions=...)`` for as
    many conventions as wanted. The outflow is measured at ``measurement_position_m`` (a
    detector position of the run, or any position: then from the FCD), by default at the
    most downstream detector; if the platoon never got there, Q is NaN. The whole FCD in
    one frame: ``moe_table_for_run`` streams it instead."""
    d = Path(run_dir)
    return {"fcd": read_fcd(find_fcd(d)), **_inputs_but_fcd(d, measurement_position_m)}


def _inputs_but_fcd(d: Path, measurement_position_m: float | None) -> dict[str, Any]:
    manifest = read_manifest(d)
    if measurement_position_m is None:
        downstream, instant = _downstream_detector(d, manifest)
    else:
        downstream = float(measurement_position_m)
        instant = _instant_file(d, downstream)
    passing = None
    if instant is not None:
        passing = instant_passing_times_s(instant)
    return {
        "vehicles": manifest["vehicles"], "passing_times_s": passing,
        "detector_position_m": downstream, "step_s": _step_s(manifest),
        "vehicle_length_m": vehicle_lengths_m(manifest),
        "actuation_lag_s": vehicle_lags_s(manifest), "lag_method": run_lag_method(manifest),
    }


def _with_run_set(run_dir: str | Path, conventions: dict[str, Any]) -> dict[str, Any]:
    from sumo_platoon.conventions import CONVENTION_SETS, measure_conventions

    try:
        scenario = read_manifest(run_dir).get("scenario")
    except OutputReadError:
        return dict(conventions)
    name = scenario.get("conventions") if isinstance(scenario, dict) else None
    chosen = measure_conventions(name) if name in CONVENTION_SETS else {}
    return {**chosen, **conventions}


def moe_table_for_run(run_dir: str | Path, measurement_position_m: float | None = None,
                      **conventions: Any) -> pd.DataFrame:
    """The MOE table of a run folder (see ``run_inputs``), without writing it; conventions
    not given come from the run's convention set (``sumo_platoon.conventions``)."""
    conv = MoeConventions(**_with_run_set(run_dir, conventions))
    d = Path(run_dir)
    inputs = _inputs_but_fcd(d, measurement_position_m)  # the manifest first: "not a run folder?"
    return streamed_moe(find_fcd(d), **inputs, conventions=conv)


def streamed_moe(path: Path, **inputs: Any) -> pd.DataFrame:
    """``compute_moe(read_fcd(path), **inputs)`` with the FCD streamed: the peak is a
    chunk's, not the file's (measures/moe_stream.py); a file whose times go back (not
    SUMO's) is read whole and sorted."""
    conventions = inputs.pop("conventions", None) or MoeConventions()
    return streamed_moes(path, [conventions], **inputs)[0]


def streamed_moes(path: Path, conventions: list[MoeConventions], **inputs: Any) -> list[pd.DataFrame]:
    """``streamed_moe`` under each of ``conventions`` (one table each, in order), the FCD's
    first pass made once for all of them."""
    tables = compute_moe_chunked_for(lambda cols: iter_fcd_chunks(path, cols),
                                     file_columns(path), conventions=conventions, **inputs)
    if tables is None:
        fcd = read_fcd(path)
        tables = [compute_moe(fcd, **inputs, conventions=c) for c in conventions]
    return tables


def _jsonable(value: Any) -> Any:
    if value is None or value is pd.NA:
        return None
    if isinstance(value, np.integer):
        return int(value)
    if isinstance(value, float | np.floating):
        f = float(value)
        if math.isnan(f):
            return None
        if math.isinf(f):
            return "inf" if f > 0 else "-inf"
        return f
    return value


def moe_for_run(run_dir: str | Path, measurement_position_m: float | None = None,
                **conventions: Any) -> pd.DataFrame:
    """Compute the run's MOE table and write moe.csv and moe.json (atomically)."""
    d = Path(run_dir)
    conventions = _with_run_set(d, conventions)
    table = moe_table_for_run(d, measurement_position_m, **conventions)
    conv = MoeConventions(**conventions)
    write_text_atomic(d / MOE_CSV, table.to_csv(index=False))
    doc = {
        "conventions": {k: _jsonable(v) for k, v in conv.__dict__.items()},
        "measurement_position_m": _jsonable(measurement_position_m),
        "columns": {name: moe_column(name, conv) for name in
                    ("Q", "DR", "Fuel", "HC", "CO", "NOx", "CO2", "TET", "TIT", "Jmax")},
        "rows": [{k: _jsonable(v) for k, v in row.items()} for row in table.to_dict("records")],
    }
    write_text_atomic(d / MOE_JSON, json.dumps(doc, indent=2) + "\n")
    return table
