"""``sumo-platoon comm-sweep``: Scenario 2 under message loss, three systems, one CSV and a figure."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from sumo_platoon.comm.params import comm_params_from_dict
from sumo_platoon.errors import ParameterError


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser(
        "comm-sweep",
        help="Scenario 2 under V2V loss (0-50 %%, independent and bursty) for the three systems",
        description="Run the loss sweep of docs/communication.md through the reference loop with "
                    "communication and write comm_sweep.csv, comm_sweep_summary.csv and comm_sweep.png.",
    )
    p.add_argument("--out", required=True, metavar="DIR", help="output folder (created)")
    p.add_argument("--systems", default="hybrid-5.2,cs-5.2,ctg-r2-5.2", metavar="PRESET,...")
    p.add_argument("--losses", default="0,0.05,0.1,0.2,0.3,0.4,0.5", metavar="P,...")
    p.add_argument("--bursts", default="independent,5,10", metavar="B,...",
                   help="'independent' (Bernoulli) or mean burst lengths in messages")
    p.add_argument("--seeds", type=int, default=3, help="seeds per point (default 3)")
    p.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY=VALUE",
                   help="a [comm] key for every run, e.g. timeout_s=0.3 (repeatable)")
    p.set_defaults(func=run)


def _numbers(text: str, name: str) -> list[float]:
    try:
        return [float(v) for v in text.split(",") if v.strip()]
    except ValueError:
        raise ParameterError(f"--{name} {text!r}: a comma-separated list of numbers") from None


def _value(text: str):
    for cast in (int, float):
        try:
            return cast(text)
        except ValueError:
            pass
    return text


def run(args: argparse.Namespace) -> int:
    from sumo_platoon.plotting.comm_plot import plot_moe_against_loss
    from sumo_platoon.studies.comm_sweep import comm_sweep, summarise

    table = {}
    for item in args.overrides:
        key, sep, text = item.partition("=")
        if not sep:
            raise ParameterError(f"--set {item!r}: must be KEY=VALUE")
        table[key.strip()] = _value(text.strip())
    base = comm_params_from_dict(table, where="--set")
    bursts = [b if b == "independent" else float(b) for b in args.bursts.split(",") if b]
    if any(b != "independent" and b < 1 for b in bursts):
        raise ParameterError(f"--bursts {args.bursts!r}: a burst length is >= 1 message")
    if args.seeds < 1:
        raise ParameterError(f"--seeds {args.seeds}: must be >= 1")
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)

    def progress(done: int, total: int) -> None:
        sys.stderr.write(f"\r{done}/{total} runs")
        if done == total:
            sys.stderr.write("\n")

    rows = comm_sweep([s for s in args.systems.split(",") if s], _numbers(args.losses, "losses"),
                      bursts, range(args.seeds), base, progress=progress)
    summary = summarise(rows)
    rows.to_csv(out / "comm_sweep.csv", index=False)
    summary.to_csv(out / "comm_sweep_summary.csv", index=False)
    plot_moe_against_loss(summary, out / "comm_sweep.png", "Scenario 2 under V2V loss (reference loop)")
    sys.stdout.write(f"{len(rows)} runs; wrote {out / 'comm_sweep.csv'}, comm_sweep_summary.csv, comm_sweep.png\n")
    return 0
