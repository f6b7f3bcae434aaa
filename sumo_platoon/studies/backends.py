"""What one sweep point computes: a SUMO run (``sumo``) or the core integrator (``reference``),
then the measures, into the point's run folder.

Both backends write ``moe.csv`` (the MOE table of ``measures.compute_moe`` under the
point's conventions) and ``moe_paper.csv`` (the same with the paper's VT-Micro convention,
which Tables 4 and 7 are compared against), so the reproduction never has to rerun a
point to see the other convention.
"""

from __future__ import annotations

import time
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from sumo_platoon.atomic import atomic_path, write_json_atomic, write_text_atomic
from sumo_platoon.errors import ScenarioError
from sumo_platoon.manifest import MANIFEST_NAME
from sumo_platoon.rundir import MOE_CSV, MOE_PAPER_CSV, TRACE_PARQUET
from sumo_platoon.studies.sweep import SweepPoint, point_scenario


def _paper_conventions(measures: dict[str, Any]) -> dict[str, Any]:
    return {**measures, "vtmicro_convention": "paper"}


def reference_moe(scenario: Any, measures: dict[str, Any] | None = None,
                  base_dir: Path | None = None) -> dict[str, Any]:
    """The core integrator on ``scenario``, measured like a SUMO run folder (in memory):
    {"moe", "moe_paper", "trace", "vehicles", "profile", "simulate_wall_s"}."""
    from sumo_platoon.conventions import measure_conventions
    from sumo_platoon.core.integrator import simulate
    from sumo_platoon.measures.moe import compute_moe
    from sumo_platoon.scenario.corridor import corridor_of

    measures = {**measure_conventions(getattr(scenario, "conventions", "default")), **(measures or {})}
    if scenario.leader.kind != "profile":
        raise ScenarioError("the reference backend needs a profile leader (leader.kind = "
                            "\"profile\"); use backend = \"sumo\" for a SUMO-driven leader",
                            key="leader.kind")
    if getattr(scenario, "comm", None) is not None:
        # the core integrator has no link model: a [comm] table here would be ignored
        raise ScenarioError("the reference backend has no link model; use backend = \"sumo\" "
                            "for a [comm] table (or sumo-platoon comm-sweep, which runs the "
                            "reference loop with links)", key="comm")
    params = [p.params for p in scenario.platoons]
    corridor = corridor_of(scenario, base_dir)
    topology, profile = corridor.topology, corridor.profile
    t0 = time.perf_counter()
    frame = simulate(params, profile, scenario.duration_s, step_s=scenario.step_s,
                     lag_method=scenario.lag_method, step_method=scenario.step_method,
                     chained=scenario.chained, start_position_m=scenario.start_position_m,
                     interpolate_delays=scenario.interpolate_delays,
                     leader_acceleration=scenario.leader.acceleration, topology=topology)
    sim_s = time.perf_counter() - t0
    vehicles = topology.roles()
    lengths = dict(zip(topology.vehicle_ids, topology.length_m.tolist(), strict=True))
    fcd = pd.DataFrame({"time_s": frame["time_s"], "vehicle": frame["vehicle"],
                        "x_m": frame["position_m"], "speed_mps": frame["speed_mps"],
                        "accel_mps2": frame["accel_mps2"]})
    detector_m = max(scenario.detectors.positions_m) if scenario.detectors.positions_m else None
    kw = dict(detector_position_m=detector_m, step_s=scenario.step_s, vehicle_length_m=lengths,
              actuation_lag_s=dict(zip(topology.vehicle_ids, topology.lag_s.tolist(), strict=True)),
              lag_method=scenario.lag_method)
    trace = frame[["time_s", "vehicle", "platoon", "member", "speed_mps", "accel_mps2",
                   "spacing_error_m"]]
    return {"moe": compute_moe(fcd, vehicles, **kw, **measures),
            "moe_paper": compute_moe(fcd, vehicles, **kw, **_paper_conventions(measures)),
            "trace": trace, "vehicles": vehicles, "profile": profile,
            "simulate_wall_s": sim_s}


def run_reference(point: SweepPoint, run_dir: Path, scenario: Any = None,
                  base_dir: Path | None = None) -> dict[str, Any]:
    """The core integrator on the point's scenario, written like a SUMO run folder."""
    scenario = scenario or point_scenario(point)
    out = reference_moe(scenario, point.measures, base_dir=base_dir or point.base.parent)
    with atomic_path(run_dir / TRACE_PARQUET) as tmp:
        out["trace"].to_parquet(tmp, index=False)
    write_text_atomic(run_dir / MOE_CSV, out["moe"].to_csv(index=False))
    write_text_atomic(run_dir / MOE_PAPER_CSV, out["moe_paper"].to_csv(index=False))
    write_json_atomic(run_dir / MANIFEST_NAME, {
        "backend": "reference", "status": "ok", "scenario": scenario.name,
        "vehicles": out["vehicles"], "step_s": scenario.step_s,
        "duration_s": scenario.duration_s,
        "detectors": {"positions_m": list(scenario.detectors.positions_m)},
        "profile": out["profile"].describe(), "simulate_wall_s": out["simulate_wall_s"],
    })
    return out


def _run_folder_moe(run_dir: Path, measures: dict[str, Any]) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Both MOE tables of a SUMO run folder from one read of its outputs (what
    ``measures.run.moe_table_for_run`` does, once for two conventions)."""
    from sumo_platoon.conventions import measure_conventions
    from sumo_platoon.measures.moe import MoeConventions
    from sumo_platoon.measures.run import (
        detector_positions_m,
        read_manifest,
        run_lag_method,
        streamed_moes,
        vehicle_lags_s,
    )
    from sumo_platoon.outputs.detectors import instant_passing_times_s
    from sumo_platoon.outputs.fcd import find_fcd

    manifest = read_manifest(run_dir)
    measures = {**measure_conventions(_manifest_conventions(manifest)), **measures}
    vehicles = manifest["vehicles"]
    fcd = find_fcd(run_dir)  # streamed (measures/moe_stream.py), its first pass once for both
    positions = detector_positions_m(manifest)
    downstream = max(positions) if positions else None
    passing = None
    if downstream is not None:
        for path in sorted(run_dir.glob("instant_*.xml")):
            try:
                at_m = float(path.stem[len("instant_"):])
            except ValueError:
                continue
            if abs(at_m - downstream) < 1e-6:
                passing = instant_passing_times_s(path)
    lengths = {str(v["id"]): float(v.get("length_m", 5.0)) for v in vehicles}
    step_s = manifest.get("step_s") or (manifest.get("scenario") or {}).get("step_s")
    kw = dict(passing_times_s=passing, detector_position_m=downstream, step_s=step_s,
              vehicle_length_m=lengths, actuation_lag_s=vehicle_lags_s(manifest),
              lag_method=run_lag_method(manifest))
    moe, moe_paper = streamed_moes(fcd, [MoeConventions(**measures),
                                         MoeConventions(**_paper_conventions(measures))],
                                   vehicles=vehicles, **kw)
    return moe, moe_paper


def _manifest_conventions(manifest: dict[str, Any]) -> str:
    """The convention set a run folder's scenario was built with (``default`` if unsaid)."""
    scenario = manifest.get("scenario")
    name = scenario.get("conventions") if isinstance(scenario, dict) else None
    return name if isinstance(name, str) else "default"


def run_sumo(point: SweepPoint, run_dir: Path, scenario: Any = None,
             base_dir: Path | None = None) -> dict[str, Any]:
    """A real SUMO run through the engine API, then both MOE tables of its run folder."""
    from sumo_platoon.errors import SimulationError
    from sumo_platoon.sumo.run_entry import run

    del base_dir  # the scenario's paths are resolved already
    scenario = scenario or point_scenario(point)
    result = run(scenario, run_dir, compute_moe=False)
    if not result.ok:
        raise SimulationError(f"the SUMO run failed: {result.manifest.get('reason')}")
    moe, moe_paper = _run_folder_moe(Path(result.run_dir), point.measures)
    write_text_atomic(Path(result.run_dir) / MOE_CSV, moe.to_csv(index=False))
    write_text_atomic(Path(result.run_dir) / MOE_PAPER_CSV, moe_paper.to_csv(index=False))
    return {"moe": moe, "moe_paper": moe_paper}


BACKEND_FUNCTIONS = {"reference": run_reference, "sumo": run_sumo}


def run_point(point: SweepPoint, run_dir: Path, scenario: Any = None,
              base_dir: Path | None = None) -> dict[str, Any]:
    """Run a point into ``run_dir``; ``scenario`` (and the folder its relative paths start
    from) when the point arrived packed, without its base file (studies/bundle.py)."""
    run_dir = Path(run_dir)
    run_dir.mkdir(parents=True, exist_ok=True)
    return BACKEND_FUNCTIONS[point.backend](point, run_dir, scenario, base_dir)


def finite_or_none(value: Any) -> Any:
    if isinstance(value, float | np.floating) and not np.isfinite(value):
        return None if np.isnan(value) else float(value)
    return value
