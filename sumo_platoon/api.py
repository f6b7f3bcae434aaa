"""The Python API, mirroring ``sumo-platoon run``, ``sweep`` and ``reproduce``.

    from sumo_platoon import api
    scenario = api.load_scenario("scenarios/scenario2-hybrid.toml", ["platoon.n=7"])
    result = api.run(scenario, out_dir="results/try")
    result.ok, result.run_dir
    result.fcd(columns=["speed_mps"])      # pandas DataFrames of the run folder
    result.moe(); result.engine_log(); result.detectors(); result.platoons()
    table = api.sweep("scenarios/sweeps/size-reference.toml", "sweeps/size", jobs=2)
    rep = api.reproduce("repro", n=[4, 7], backend="reference")

A worked example, executed by tests/test_api_notebook.py: docs/api.md.

libsumo runs one simulation per process at a time: runs in one process go one after the
other (each closes SUMO when it ends); parallel runs need a process each.
"""

from __future__ import annotations

import logging
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

import pandas as pd

from sumo_platoon.precheck import precheck, precheck_messages
from sumo_platoon.scenario import load_scenario
from sumo_platoon.scenario.model import Scenario
from sumo_platoon.sumo.engine import RunResult
from sumo_platoon.sumo.run_entry import default_run_dir, run

logger = logging.getLogger(__name__)

if TYPE_CHECKING:
    from sumo_platoon.studies.reproduce import Reproduction
    from sumo_platoon.studies.sweep import SweepPoint, SweepSpec

__all__ = ["load_scenario", "run", "open_run", "sweep", "reproduce", "default_run_dir",
           "stability_warnings", "RunResult"]


def open_run(run_dir: str | Path) -> RunResult:
    """A run folder written before (by ``run``, the CLI or a sweep point's ``run/``) as a
    ``RunResult``, for its DataFrames."""
    from sumo_platoon.measures.run import read_manifest

    return RunResult(run_dir=Path(run_dir).absolute(), manifest=read_manifest(run_dir))


def sweep(
    spec: SweepSpec | str | Path,
    out_dir: str | Path | None = None,
    *,
    jobs: int = 1,
    backend: str | None = None,
    scheduler: str | None = None,
    dask_client: Any = None,
    retry_failed: bool = True,
    fetch_runs: bool | Callable[[SweepPoint], bool] = False,
    progress: bool | None = None,
    plots: bool = False,
) -> pd.DataFrame:
    """Run a sweep file (docs/studies.md) and return its results table (``results.csv``:
    one row per point, the swept values, ``status``, ``error``, ``run_dir`` and the
    measures; ``p{k}.`` columns per platoon). ``df.attrs`` holds ``out_dir``, ``n_ok``,
    ``n_failed``, ``n_reused``, ``wall_s`` and ``interrupted``.

    Resumable like the CLI: points completed in ``out_dir`` are read, not run. ``scheduler``
    (an address) or ``dask_client`` runs the points on a Dask cluster; ``progress`` None
    draws a bar on a terminal or in a notebook, True always, False never; ``plots`` also
    writes the study plots into ``out_dir/plots``. A sweep whose every point fails to
    validate raises the loader's ``ScenarioError``."""
    from dataclasses import replace

    from sumo_platoon.errors import ParameterError
    from sumo_platoon.progress import StudyBar
    from sumo_platoon.studies.runner import run_points
    from sumo_platoon.studies.sweep import SweepSpec, check_points, load_sweep

    if jobs < 1:
        raise ParameterError(f"jobs = {jobs}: must be >= 1")
    spec = spec if isinstance(spec, SweepSpec) else load_sweep(spec)
    if backend is not None:
        spec = replace(spec, backend=backend)
    points = spec.points()
    invalid = check_points(points)
    out = (Path(out_dir) if out_dir is not None else Path("sweeps") / spec.name).absolute()
    bar = StudyBar(len(points), label=f"sweep {spec.name}", enabled=progress)
    try:
        outcome = run_points(points, out, jobs=jobs, scheduler=scheduler, dask_client=dask_client,
                             progress=bar.progress, on_status=bar.status, invalid=invalid,
                             retry_failed=retry_failed, fetch_runs=fetch_runs)
    finally:
        bar.close()
    if plots and outcome.n_ok:
        from sumo_platoon.plotting.sweep_plots import plot_sweep

        plot_sweep(out)
    table = outcome.results.copy()
    table.attrs.update(out_dir=str(out), n_ok=outcome.n_ok, n_failed=outcome.n_failed,
                       n_reused=outcome.n_reused, wall_s=outcome.wall_s,
                       interrupted=outcome.interrupted)
    return table


def reproduce(
    out_dir: str | Path = "reproduction-run",
    *,
    jobs: int = 2,
    backend: str = "sumo",
    scheduler: str | None = None,
    n: Sequence[int] = tuple(range(4, 11)),
    platoons: Sequence[int] = (1, 2),
    scenarios: Sequence[str] = ("S1", "S2"),
    overrides: dict[str, Any] | None = None,
    vtmicro: str = "paper",
    conventions: str = "default",
    progress: bool | None = None,
) -> Reproduction:
    """The paper's reproduction (``sumo-platoon reproduce`` without touching
    REPRODUCTION.md): ``rep.comparison`` is the long DataFrame of every cell (table, moe,
    scenario, system, n, paper, ours, rel_diff), ``rep.ranking`` the systems' order per
    measure, ``rep.files`` the tables and figures written under ``out_dir`` (the study
    plots ``study_table{k}.png`` among them), ``rep.outcome.results`` the runs.
    ``conventions``: a named convention set (``sumo_platoon.conventions``)."""
    from sumo_platoon.progress import StudyBar
    from sumo_platoon.studies.reproduce import run_reproduction

    total = len(n) * len(platoons) * len(scenarios) * 4 + 2
    bar = StudyBar(total, label="reproduce", enabled=progress)
    try:
        return run_reproduction(out_dir, jobs=jobs, backend=backend, scheduler=scheduler,
                                n_values=tuple(n), scenarios=tuple(scenarios),
                                platoons=tuple(platoons), fixed=dict(overrides or {}),
                                vtmicro=vtmicro, conventions=conventions,
                                progress=bar.progress, on_status=bar.status)
    finally:
        bar.close()


def stability_warnings(scenario: Scenario) -> list[str]:
    """One line per finding of the pre-check (Prop. 1-5 of section 4, unsafe starts)."""
    return precheck_messages(precheck(scenario))
