"""``sumo-platoon metrics RUN_DIR``: recompute moe.csv and moe.json from a run's outputs."""

from __future__ import annotations

import argparse
import math
from pathlib import Path


def register(subparsers: argparse._SubParsersAction) -> None:
    from sumo_platoon.measures.outflow import DEFAULT_OUTFLOW_READING, OUTFLOW_READINGS

    p = subparsers.add_parser(
        "metrics", help="recompute a run's measures of effectiveness (moe.csv, moe.json)",
        description="Read a run folder's FCD and detector outputs and write moe.csv and "
                    "moe.json: Q, DR, fuel and emissions, TET, TIT and J_max per platoon and "
                    "for the whole system (docs/measures.md).",
    )
    p.add_argument("run_dir", type=Path, help="run folder written by `sumo-platoon run`")
    p.add_argument("--outflow-reading", choices=OUTFLOW_READINGS, default=DEFAULT_OUTFLOW_READING,
                   help="which passing opens the interval of Eq. 32 (default: %(default)s)")
    p.add_argument("--vtmicro-convention", choices=("physical", "paper"), default="physical",
                   help="VT-Micro units: physical litres and grams, or the paper's Table 4 "
                        "convention (default: %(default)s)")
    p.add_argument("--tit", choices=("paper", "minderhoud"), default="paper",
                   help="TIT form: Eq. 36 or Minderhoud and Bovy's (default: %(default)s)")
    p.add_argument("--at", type=float, default=None, metavar="POS_M", dest="position_m",
                   help="measurement position of Q along the corridor, m (default: the most "
                        "downstream detector; another position is read from the FCD)")
    p.add_argument("--ttc-star", type=float, default=2.0, metavar="S",
                   help="TTC threshold TTC* in s (default: %(default)s)")
    p.add_argument("--jmax-scope", choices=("members", "leader"), default=None,
                   help="J_max over every member or member 1 alone (default: the run's "
                        "convention set, members for 'default')")
    p.add_argument("--jerk-reading", choices=("difference", "lag"), default=None,
                   help="J_max from the samples' difference or as Eq. 3's jerk (u - a)/phi "
                        "(default: the run's convention set, difference for 'default')")
    p.add_argument("--passing-times", choices=("interpolated", "step"), default=None,
                   help="Q's passing times: SUMO's interpolated events or on the step grid "
                        "(default: the run's convention set, interpolated for 'default')")
    p.set_defaults(func=main)


def main(args: argparse.Namespace) -> int:
    from sumo_platoon.errors import ParameterError
    from sumo_platoon.measures.moe import moe_column
    from sumo_platoon.measures.run import MoeConventions, moe_for_run
    from sumo_platoon.rundir import MOE_CSV, MOE_JSON, check_finished

    check_finished(args.run_dir)  # a run under way or a stale one: say so, read nothing

    for flag, value in (("--at", args.position_m), ("--ttc-star", args.ttc_star)):
        # argparse's float() takes "nan" and "inf"; a measure at such a place is no number
        if value is not None and not (math.isfinite(value) and value >= 0):
            raise ParameterError(f"{flag} {value!r}: expected a finite number >= 0")
    given = dict(outflow_reading=args.outflow_reading, vtmicro_convention=args.vtmicro_convention,
                 tit_form=args.tit, ttc_star_s=args.ttc_star)
    # left out when not given: the run's convention set chooses them (measures/run.py)
    given.update({k: v for k, v in (("jmax_scope", args.jmax_scope),
                                    ("passing_times", args.passing_times),
                                    ("jerk_reading", args.jerk_reading)) if v is not None})
    conv = MoeConventions(**given)
    table = moe_for_run(args.run_dir, args.position_m, **given)
    shown = [moe_column(m, conv) for m in ("Q", "DR", "Fuel", "CO2", "TET", "TIT", "Jmax")]
    for row in table.to_dict("records"):
        label = "system" if row["scope"] == "system" else f"platoon {row['platoon']}"
        print(f"{label:>10}: " + "  ".join(f"{c}={row[c]:.4g}" for c in shown))
    print(f"wrote {args.run_dir / MOE_CSV} and {args.run_dir / MOE_JSON}")
    return 0
