"""The one entry to a SUMO run, which the CLI (``sumo-platoon run``), the API (``api.run``)
and the sweep's SUMO backend (``studies/backends.run_sumo``) all call: the display for
``gui``, the scenario loaded, the pre-check (``sumo_platoon.precheck``), the run folder,
the progress bar and the engine's ``RunOptions``, then ``run_scenario``: the run folder
claimed (``rundir``), the engine run in a build folder beside it and swapped in.
"""

from __future__ import annotations

import logging
import re
from collections.abc import Callable, Iterable
from datetime import UTC, datetime
from pathlib import Path
from typing import Literal

from sumo_platoon import rundir
from sumo_platoon.precheck import check_before_run, precheck_messages
from sumo_platoon.scenario import load_scenario
from sumo_platoon.scenario.model import Scenario
from sumo_platoon.sumo.engine import Engine, ProgressFn, RunOptions, RunResult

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
    progress: ProgressFn | bool | Literal["auto"] | None = None,
    sense_method: str = "getters",
    compute_moe: bool = True,
    strict: bool = False,
    comm_outages: Iterable[tuple[str, float, float]] = (),
    warn: Callable[[str], None] | None = None,
    absolute: bool = True,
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
    notebook), "auto" for a bar unless output is quiet or not a terminal (the CLI's).
    ``comm_outages``: scripted V2V outages (vehicle, start_s, end_s), read once the
    pre-check has passed. ``warn``: called with each pre-check finding's line before the
    run (the CLI prints them). ``absolute``: the run folder made absolute, so the result's
    DataFrame accessors work after a notebook changes folder; False keeps it as given (the
    CLI names it as the user typed it).
    The result's ``fcd()``, ``moe()``, ... read the run folder as DataFrames.
    """
    if gui:  # before anything starts: no minute of TraCI retries against no display
        from sumo_platoon.sumo.display import check_display

        check_display()
    if not isinstance(scenario, Scenario):
        scenario = load_scenario(scenario, list(overrides))
    findings = check_before_run(scenario, strict=strict, warn=warn)  # raises StabilityPrecheckError
    warnings = precheck_messages(findings)
    run_dir = Path(out_dir) if out_dir is not None else default_run_dir(scenario)
    if absolute:
        run_dir = run_dir.absolute()
    bar = None
    if progress is True or progress == "auto":
        from sumo_platoon.progress import StepBar

        bar = StepBar(int(round(scenario.duration_s / scenario.step_s)), scenario.name,
                      enabled=True if progress is True else None)
    callback = bar if bar is not None else (progress or None)
    try:
        options = RunOptions(gui=gui, fail_on_collision=fail_on_collision, progress=callback,  # type: ignore[arg-type]
                             sense_method=sense_method, compute_moe=compute_moe,  # type: ignore[arg-type]
                             warnings=tuple(warnings), comm_outages=tuple(comm_outages),
                             strict=strict)
        logger.info("run %s into %s", scenario.name, run_dir)
        return run_scenario(scenario, run_dir, options)
    finally:
        if bar is not None:
            bar.close()


def run_scenario(scenario: Scenario, run_dir: Path, options: RunOptions | None = None) -> RunResult:
    """Run one scenario (a TOML scenario or a user's sumocfg: the engine's plan tells them
    apart) in SUMO into ``run_dir``, one libsumo simulation per process, without the
    checks of ``run``: built beside it and swapped in when it succeeded (rundir.py)."""
    from sumo_platoon.sumo import strays
    from sumo_platoon.sumo.options import watched_folders

    slot = rundir.claim(run_dir)
    before = strays.snapshot(watched_folders(scenario))  # nothing may appear there (strays.py)

    def run_in(build: Path) -> dict:
        manifest = Engine(scenario, build, options).run().manifest
        return strays.mark_strays(manifest, strays.strays(before))

    where, manifest = slot.finish(run_in)
    return RunResult(where, manifest)
