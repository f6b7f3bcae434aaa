"""The Python API, mirroring ``sumo-platoon run``.

    from sumo_platoon.api import load_scenario, run
    scenario = load_scenario("scenarios/scenario2-hybrid.toml", ["platoon.n=7"])
    result = run(scenario, out_dir="results/try")
    result.manifest["status"], result.run_dir

libsumo runs one simulation per process at a time: runs in one process go one after the
other (each closes SUMO when it ends); parallel runs need a process each.
"""

from __future__ import annotations

import re
from collections.abc import Iterable
from datetime import UTC, datetime
from pathlib import Path

from sumo_platoon.precheck import check_before_run, precheck, precheck_messages
from sumo_platoon.scenario.loader import load_scenario
from sumo_platoon.scenario.model import Scenario
from sumo_platoon.sumo.engine import ProgressFn, RunOptions, RunResult

__all__ = ["load_scenario", "run", "default_run_dir", "stability_warnings", "RunResult"]


def default_run_dir(scenario: Scenario, root: str | Path = "results") -> Path:
    """``results/<scenario>-<UTC timestamp>``, made unique if that folder exists."""
    stamp = datetime.now(UTC).strftime("%Y%m%d-%H%M%S")
    name = re.sub(r"[^A-Za-z0-9._-]+", "_", scenario.name) or "run"
    base = Path(root) / f"{name}-{stamp}"
    candidate, k = base, 1
    while candidate.exists():
        k += 1
        candidate = base.with_name(f"{base.name}-{k}")
    return candidate


def run(
    scenario: Scenario | str | Path,
    out_dir: str | Path | None = None,
    *,
    overrides: Iterable[str] = (),
    gui: bool = False,
    fail_on_collision: bool = False,
    progress: ProgressFn | None = None,
    sense_method: str = "getters",
    compute_moe: bool = True,
    strict: bool = False,
) -> RunResult:
    """Run one scenario in SUMO and return its run folder and manifest.

    A fault during the run does not raise: the result's manifest has status "failed" and
    the reason (``result.ok`` is False). The run is built beside ``out_dir`` and replaces
    it only when it succeeded; a failed rerun leaves the earlier run and returns the
    attempt's folder, ``OUT.failed-<UTC time>``, as ``result.run_dir``. A non-empty
    ``out_dir`` this tool did not make, or one another run is writing, is refused
    (``rundir.FolderError``) before anything is written. A scenario that cannot start raises its
    ``SumoPlatoonError``; Ctrl-C raises ``KeyboardInterrupt`` after the outputs are kept.
    The pre-check's findings (``sumo_platoon.precheck``: violated stability conditions,
    unsafe starts) go into the manifest's ``warnings``; an unsafe start always refuses the
    run, a violated condition only with ``strict`` (``StabilityPrecheckError``).
    """
    from sumo_platoon.sumo.engine import run_any

    if gui:  # before anything starts: no minute of TraCI retries against no display
        from sumo_platoon.sumo.display import check_display

        check_display()
    if not isinstance(scenario, Scenario):
        scenario = load_scenario(scenario, list(overrides))
    findings = check_before_run(scenario, strict=strict)  # raises StabilityPrecheckError
    warnings = precheck_messages(findings)
    run_dir = Path(out_dir) if out_dir is not None else default_run_dir(scenario)
    options = RunOptions(gui=gui, fail_on_collision=fail_on_collision, progress=progress,
                         sense_method=sense_method, compute_moe=compute_moe,  # type: ignore[arg-type]
                         warnings=tuple(warnings))
    return run_any(scenario, run_dir, options)


def stability_warnings(scenario: Scenario) -> list[str]:
    """One line per finding of the pre-check (Prop. 1-5 of section 4, unsafe starts)."""
    return precheck_messages(precheck(scenario))
