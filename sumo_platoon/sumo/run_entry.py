"""One SUMO run with every check a user's run gets: the display for ``gui``, the
pre-check (``sumo_platoon.precheck``), the run folder, the progress bar and the engine's
``RunOptions``. ``api.run`` is this function; the sweep's SUMO backend
(``studies/backends.run_sumo``) calls it here, below the API that also runs sweeps.
"""

from __future__ import annotations

import logging
import re
from collections.abc import Iterable
from datetime import UTC, datetime
from pathlib import Path

from sumo_platoon.precheck import check_before_run, precheck_messages
from sumo_platoon.scenario import load_scenario
from sumo_platoon.scenario.model import Scenario
from sumo_platoon.sumo.engine import ProgressFn, RunOptions, RunResult

logger = logging.getLogger("sumo_platoon.api")  # the name users configure, as before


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
    progress: ProgressFn | bool | None = None,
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
    run, a violated condition only with ``strict`` (``StabilityPrecheckError``). A run in
    which a CAV braked past its vType's emergencyDecel, left the network without arriving
    or collided completes with status "incidents" (``result.status``, ``result.incidents``:
    the counts and the first event; ``result.ok`` stays True, its data are valid); with
    ``strict`` it fails.
    ``progress``: a callback ``(step, steps)``, or True for a tqdm bar (a widget in a
    notebook). The result's ``fcd()``, ``moe()``, ... read the run folder as DataFrames.
    """
    from sumo_platoon.sumo.engine import run_any

    if gui:  # before anything starts: no minute of TraCI retries against no display
        from sumo_platoon.sumo.display import check_display

        check_display()
    if not isinstance(scenario, Scenario):
        scenario = load_scenario(scenario, list(overrides))
    findings = check_before_run(scenario, strict=strict)  # raises StabilityPrecheckError
    warnings = precheck_messages(findings)
    # absolute, so the result's DataFrame accessors work after a notebook changes folder
    run_dir = (Path(out_dir) if out_dir is not None else default_run_dir(scenario)).absolute()
    bar = None
    if progress is True:
        from sumo_platoon.progress import StepBar

        bar = StepBar(int(round(scenario.duration_s / scenario.step_s)), scenario.name, enabled=True)
    callback = bar if bar is not None else (progress or None)
    options = RunOptions(gui=gui, fail_on_collision=fail_on_collision, progress=callback,  # type: ignore[arg-type]
                         sense_method=sense_method, compute_moe=compute_moe,  # type: ignore[arg-type]
                         warnings=tuple(warnings), strict=strict)
    logger.info("run %s into %s", scenario.name, run_dir)
    try:
        return run_any(scenario, run_dir, options)
    finally:
        if bar is not None:
            bar.close()
