"""``sumo-platoon plot DIR``: the figures of a run folder, a sweep folder or a reproduction.

- a run folder (``manifest.json``): figure3.png (spacing error and acceleration, as the
  paper's Figure 3), speed.png, trajectory.png and timespace.png (position against time
  coloured by speed), every vehicle in one colour throughout (plotting/colors.py);
- a sweep folder (``results.csv``, as ``sumo-platoon sweep`` writes): each measure against
  the swept size, one line per combination of the other swept keys (plotting/sweep_plots.py);
- a reproduction folder (``comparison.csv``): ``study_table{k}.png``, ours beside the paper's.
"""

from __future__ import annotations

import argparse
import logging
from pathlib import Path

log = logging.getLogger(__name__)


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser(
        "plot", help="plot a run, a sweep or a reproduction folder",
        description="Write PNG figures of a run folder (figure3, speed, trajectory, "
                    "time-space diagram), of a sweep folder (each measure against n) or of "
                    "a reproduction folder (ours beside the paper's, per table).",
    )
    p.add_argument("run_dir", type=Path, metavar="DIR",
                   help="a run folder, a sweep folder (results.csv) or a reproduction folder")
    p.add_argument("--out", type=Path, default=None, metavar="DIR",
                   help="where to write the PNGs (default DIR/plots; a reproduction: DIR)")
    p.set_defaults(func=main)


def main(args: argparse.Namespace) -> int:
    from sumo_platoon.manifest import MANIFEST_NAME

    d = args.run_dir
    if (d / MANIFEST_NAME).exists() or not ((d / "results.csv").exists()
                                              or (d / "comparison.csv").exists()):
        from sumo_platoon.plotting.platoon_plots import plot_platoons
        from sumo_platoon.plotting.run_plots import plot_run
        from sumo_platoon.rundir import check_finished

        check_finished(d)  # a run under way or a stale one: say so, read nothing
        paths = plot_run(d, args.out)
        platoons = plot_platoons(d, args.out)  # platoons.csv of a dynamic run, if any
        if platoons is not None:
            paths.append(platoons)
    elif (d / "results.csv").exists():
        from sumo_platoon.plotting.sweep_plots import plot_sweep

        paths = plot_sweep(d, args.out)
    else:
        import pandas as pd

        from sumo_platoon.errors import OutputReadError
        from sumo_platoon.plotting.sweep_plots import plot_reproduction

        try:
            comp = pd.read_csv(d / "comparison.csv")
        except (pd.errors.ParserError, pd.errors.EmptyDataError) as exc:
            raise OutputReadError(f"{d / 'comparison.csv'}: unreadable CSV ({exc})") from exc
        paths = list(plot_reproduction(comp[comp["ours"].notna()], args.out or d).values())
    for path in paths:
        print(f"wrote {path}")
    return 0
