"""``sumo-platoon stability``: the section-4 checks of one platoon, as a table or JSON.

Exit code 0 even when a condition fails (it is a report); ``--strict`` exits 1 if any
applicable check that is shown fails (``--checks`` narrows what is shown).
"""

from __future__ import annotations

import argparse
import sys

from sumo_platoon import limits
from sumo_platoon.errors import ParameterError
from sumo_platoon.presets import PRESETS, preset
from sumo_platoon.scenario.platoon_overrides import apply_overrides
from sumo_platoon.stability.checks import ALL_CHECKS
from sumo_platoon.stability.grid import FrequencyGrid
from sumo_platoon.stability.report import StabilityReport, stability_report

CHECK_NAMES = tuple(fn.__name__ for fn in ALL_CHECKS)


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser(
        "stability",
        help="local, string, ex-head-to-tail and hybrid stability checks (section 4)",
        description="Check the stability conditions of section 4 for a preset or given parameters.",
    )
    p.add_argument("--preset", default="stable-5.1", metavar="NAME",
                   help=f"parameter preset (default stable-5.1); one of {', '.join(sorted(PRESETS))}")
    p.add_argument("--n", type=int, default=None, metavar="N", help="platoon size n (members 1..n)")
    p.add_argument("--set", dest="overrides", action="append", default=[], metavar="FIELD=VALUE",
                   help="override a parameter, e.g. cs.lam=0.3, ctg.k_v=0.7, "
                        "delays.compensation_delay_s=0.2 (repeatable)")
    p.add_argument("--checks", default=None, metavar="NAME,...",
                   help=f"only these checks; of {', '.join(CHECK_NAMES)}")
    p.add_argument("--w-min", type=float, default=1e-3, help="lowest frequency, rad/s (default 1e-3)")
    p.add_argument("--w-max", type=float, default=1e2, help="highest frequency, rad/s (default 1e2)")
    p.add_argument("--points", type=int, default=2001, help="log-spaced grid points (default 2001)")
    p.add_argument("--json", action="store_true", help="print the report as JSON")
    p.add_argument("--plot", default=None, metavar="FILE.png",
                   help="draw Figure 2 (|e_i/e_{i-1}| and |a_n/a_0| against w) to this PNG")
    p.add_argument("--compare", action="append", default=[], metavar="NAME",
                   help="with --plot: add a panel for this preset (same --n and --set), e.g. "
                        "--preset stable-5.1 --compare unstable-5.1 draws both panels of Figure 2")
    p.add_argument("--step", type=float, default=None, metavar="DT",
                   help="also analyse the loop as it runs on this step (exact z-domain: local "
                        "poles and |a_n/a_0| beside the continuous verdict)")
    p.add_argument("--lag-method", choices=("zoh", "euler"), default="zoh",
                   help="with --step: the lag discretisation (default zoh)")
    p.add_argument("--step-method", choices=("ballistic", "euler"), default="ballistic",
                   help="with --step: SUMO's position update (default ballistic)")
    p.add_argument("--interpolate-delays", action="store_true",
                   help="with --step: interpolate delays that are not whole steps")
    p.add_argument("--leader-acceleration", choices=("sensed", "profile"), default="sensed",
                   help="with --step: vehicle 0's acceleration as sensed or broadcast")
    p.add_argument("--strict", action="store_true", help="exit 1 if any applicable check fails")
    p.add_argument("--comm", action="store_true",
                   help="also the degraded (sensor-only CTG) mode and the delay margins of the "
                        "communicated look-ups (docs/communication.md); with --json both reports "
                        "under 'stability' and 'communication'")
    p.set_defaults(func=run)


def _fail(key: str | None, message: str) -> ParameterError:
    return ParameterError(f"{key}: {message}" if key else message)


def _select(report: StabilityReport, spec: str | None) -> StabilityReport:
    if spec is None:
        return report
    wanted = [s.strip() for s in spec.split(",") if s.strip()]
    unknown = [s for s in wanted if s not in CHECK_NAMES]
    if unknown or not wanted:
        raise ParameterError(f"--checks {spec!r}: unknown check(s) {', '.join(unknown) or '(none given)'}; "
                             f"known: {', '.join(CHECK_NAMES)}")
    kept = tuple(c for c in report.checks if c.name in wanted)
    return StabilityReport(report.params, report.grid, kept, report.label)


def run(args: argparse.Namespace) -> int:
    if args.n is not None:  # before preset() builds anything of that size
        limits.check_at_most("--n", args.n, limits.MAX_PLATOON_SIZE, "MAX_PLATOON_SIZE", _fail)
    limits.check_at_most("--points", args.points, limits.MAX_FREQUENCY_POINTS,
                         "MAX_FREQUENCY_POINTS", _fail)
    params = preset(args.preset, size=args.n)
    params = apply_overrides(params, args.overrides)
    for p in [params, *(preset(name, size=args.n) for name in args.compare)]:
        limits.check_at_most("--n/size", p.size, limits.MAX_PLATOON_SIZE, "MAX_PLATOON_SIZE",
                             _fail)
        limits.check_at_most(
            "--n/size", p.size * args.points, limits.MAX_STABILITY_CELLS, "MAX_STABILITY_CELLS",
            _fail, what=f"vehicle-frequencies ({p.size} vehicles x {args.points} points)",
            why="the report holds a transfer ratio per vehicle and frequency; fewer --points")
    grid = FrequencyGrid(w_min_rad_s=args.w_min, w_max_rad_s=args.w_max, points=args.points)
    label = args.preset + (" (modified)" if args.overrides else "")
    report = _select(stability_report(params, grid, label=label), args.checks)
    if args.plot:
        from sumo_platoon.plotting.stability_plot import plot_figure2  # matplotlib only when asked

        panels = [(label, params)]
        for name in args.compare:
            other = apply_overrides(preset(name, size=args.n), args.overrides)
            panels.append((name + (" (modified)" if args.overrides else ""), other))
        plot_figure2(panels, args.plot, grid)
    verdict = _discrete(args, params)
    if args.json:
        import json

        doc = report.to_dict()
        if verdict is not None:
            doc["discrete"] = verdict.as_dict()
        out = json.dumps(doc, indent=2, allow_nan=False)
    else:
        out = report.to_table() + ("" if verdict is None else "\n" + _discrete_text(verdict))
    if args.comm:
        import json

        from sumo_platoon.stability.comm import comm_stability_report

        extra = comm_stability_report(params, grid=grid)
        if args.json:
            out = json.dumps({"stability": json.loads(out), "communication": extra.to_dict()},
                             indent=2, allow_nan=False)
        else:
            out = out + "\n\n" + extra.to_table()
    sys.stdout.write(out + "\n")
    if args.plot and not args.json:
        sys.stdout.write(f"Figure 2 written to {args.plot}\n")
    held = report.all_hold and (verdict is None or (verdict.locally_stable and
                                                    (params.system == "cs" or verdict.tail_attenuates)))
    return 1 if args.strict and not held else 0


def _discrete(args: argparse.Namespace, params):
    if args.step is None:
        return None
    from sumo_platoon.stability.discrete import LoopSetting, discrete_verdict

    if not args.step > 0:
        raise ParameterError(f"--step {args.step!r}: must be > 0")
    setting = LoopSetting(args.step, args.lag_method, args.step_method, args.interpolate_delays,
                          args.leader_acceleration)
    return discrete_verdict(params, setting)


def _discrete_text(v) -> str:
    ok = "holds" if v.tail_attenuates else "FAILS"
    return "\n".join([
        f"loop as run (step {v.step_s:g} s, lag {v.lag_method}; exact z-domain):",
        f"  local: largest own-loop |pole| {v.local_radius:.4f} "
        f"({'stable' if v.locally_stable else 'UNSTABLE'})",
        f"  |a_n/a_0| <= 1: {ok}, max {v.tail_ratio_max:.4f} at w = {v.tail_ratio_w_rad_s:.3g} rad/s"
        f" (continuous model: {v.continuous_tail_ratio_max:.4f} at "
        f"{v.continuous_tail_ratio_w_rad_s:.3g} rad/s)"])
