"""``sumo-platoon sweep FILE``: every point of a sweep file in its own process.

Exit code 0 when every point finished ok, 1 when some failed (their errors are in
results.csv), 130 when interrupted (run the same command again to resume), 2 for a bad
sweep file.
"""

from __future__ import annotations

import argparse
import logging
import signal
from pathlib import Path

from sumo_platoon.conventions import CONVENTION_SETS
from sumo_platoon.progress import StudyBar

log = logging.getLogger(__name__)


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser(
        "sweep", help="run a sweep file: a grid over scenario keys, one process per point",
        description="Run every point of a sweep file (docs/studies.md), each in its own "
                    "process; resumable: points already completed in OUT are not run again.",
    )
    p.add_argument("file", help="the sweep file (.toml)")
    p.add_argument("--jobs", "-j", type=int, default=1, help="points run at once (default 1)")
    p.add_argument("--conventions", default=None, choices=tuple(CONVENTION_SETS),
                   help="convention set of every point (as fixed.conventions; a grid or case "
                        "key still wins)")
    p.add_argument("--out", default=None, metavar="DIR",
                   help="output folder (default results/sweeps/<sweep name>: results/ is git-ignored)")
    p.add_argument("--scheduler", default=None, metavar="ADDRESS",
                   help="run on this Dask distributed scheduler (e.g. tcp://host:8786); the "
                        "workers need no shared disk: each point's scenario and input files "
                        "travel with it and its results come back")
    p.add_argument("--fetch-runs", action="store_true",
                   help="with --scheduler: bring every run folder back whole (FCD, SUMO "
                        "outputs), not only its MOE tables and manifest")
    p.add_argument("--shared-inputs", action="store_true",
                   help="with --scheduler: the workers read the input files at the client's "
                        "paths (a shared disk) instead of receiving them")
    p.add_argument("--backend", choices=("sumo", "reference"), default=None,
                   help="override the sweep file's backend")
    p.add_argument("--no-retry-failed", action="store_true",
                   help="on resume, keep points that failed before as failed")
    p.add_argument("--progress", action="store_true", default=None,
                   help="draw the progress bar even when stderr is not a terminal")
    p.add_argument("--no-plots", action="store_true",
                   help="do not write the study plots (OUT/plots/, as `plot OUT` does)")
    p.set_defaults(func=run)


def _interrupt_on_sigterm() -> None:
    def handler(signum, frame):  # noqa: ARG001 - signal handler signature
        raise KeyboardInterrupt

    signal.signal(signal.SIGTERM, handler)


def run(args: argparse.Namespace) -> int:
    from dataclasses import replace

    from sumo_platoon.errors import ParameterError
    from sumo_platoon.studies.runner import run_points
    from sumo_platoon.studies.sweep import check_points, load_sweep

    if args.jobs < 1:
        raise ParameterError(f"--jobs {args.jobs}: must be >= 1")
    spec = load_sweep(args.file)
    if args.backend:
        spec = replace(spec, backend=args.backend)
    if args.conventions is not None:
        spec = replace(spec, fixed={"conventions": args.conventions, **spec.fixed})
    points = spec.points()
    for note in spec.notes:
        log.info(f"note: {note}")
    invalid = check_points(points)
    out = Path(args.out) if args.out else Path("results") / "sweeps" / spec.name
    bar = StudyBar(len(points), label=f"sweep {spec.name}", enabled=args.progress)
    _interrupt_on_sigterm()
    try:
        outcome = run_points(points, out, jobs=args.jobs, scheduler=args.scheduler,
                             progress=bar.progress, on_status=bar.status,
                             retry_failed=not args.no_retry_failed, invalid=invalid,
                             fetch_runs=args.fetch_runs, ship_inputs=not args.shared_inputs)
    finally:
        bar.close()
    for note in outcome.notes:
        log.warning(f"sweep {spec.name}: {note}")
    table = outcome.results
    with_incidents = (int((table["run_status"] == "incidents").sum())
                      if "run_status" in table else 0)
    if with_incidents:  # computed, data valid, but a CAV did what no vehicle does
        log.warning(f"sweep {spec.name}: {with_incidents} point(s) with incidents (results.csv: "
                    f"run_status, incidents)")
    log.info(f"sweep {spec.name}: {outcome.n_ok} ok ({outcome.n_reused} from before), "
             f"{outcome.n_failed} failed, of {outcome.n_points} points in {outcome.wall_s:.1f} s; "
             f"results in {out / 'results.csv'}")
    if outcome.interrupted:
        log.warning(f"sweep {spec.name}: interrupted; run the same command again to resume")
        return 130
    if not args.no_plots and outcome.n_ok:
        from sumo_platoon.errors import OutputReadError
        from sumo_platoon.plotting.sweep_plots import plot_sweep

        try:
            for path in plot_sweep(out):
                log.info(f"wrote {path}")
        except OutputReadError as exc:  # the sweep's results stand without their plot
            log.warning(f"sweep {spec.name}: no study plot: {exc}")
    return 1 if outcome.n_failed else 0
