"""``sumo-platoon plot RUN_DIR``: the paper's Figure 3 for a run, speeds and trajectories."""

from __future__ import annotations

import argparse
from pathlib import Path


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser(
        "plot", help="plot a run: Figure 3 (spacing error, acceleration), speed, trajectories",
        description="Write PNG figures of a run folder: figure3.png (spacing error and "
                    "acceleration of every vehicle against time, as the paper's Figure 3), "
                    "speed.png and trajectory.png (position against time).",
    )
    p.add_argument("run_dir", type=Path, help="run folder written by `sumo-platoon run`")
    p.add_argument("--out", type=Path, default=None, metavar="DIR",
                   help="where to write the PNGs (default RUN_DIR/plots)")
    p.set_defaults(func=main)


def main(args: argparse.Namespace) -> int:
    from sumo_platoon.plotting.platoon_plots import plot_platoons
    from sumo_platoon.plotting.run_plots import plot_run
    from sumo_platoon.rundir import check_finished

    check_finished(args.run_dir)  # a run under way or a stale one: say so, read nothing
    for path in plot_run(args.run_dir, args.out):
        print(f"wrote {path}")
    platoons = plot_platoons(args.run_dir, args.out)
    if platoons is not None:
        print(f"wrote {platoons}")
    return 0
