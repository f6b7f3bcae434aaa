"""``sumo-platoon simulate``: the reference integrator (no SUMO) behind a profile, to CSV."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from sumo_platoon import limits
from sumo_platoon.atomic import atomic_path
from sumo_platoon.core.integrator import simulate
from sumo_platoon.core.profiles import profile_from_dict
from sumo_platoon.errors import ParameterError
from sumo_platoon.presets import PRESETS, preset


def _profile_spec(items: list[str], name: str) -> dict:
    spec: dict = {"name": name}
    for item in items:
        key, sep, raw = item.partition("=")
        if not sep:
            raise ParameterError(f"--profile-param {item!r}: expected NAME=VALUE")
        try:
            spec[key] = limits.parse_json_text(raw, f"--profile-param {key}", _fail)
        except json.JSONDecodeError:
            spec[key] = raw
    return spec


def _fail(key: str | None, message: str) -> ParameterError:
    return ParameterError(f"{key}: {message}" if key else message)


def check_sizes(n: int, platoons: int, duration_s: float, step_s: float) -> None:
    """Every size of the command line, before a topology or an array is made."""
    steps = limits.check_steps(duration_s, step_s, duration_key="--duration", step_key="--step",
                               fail=_fail)
    limits.check_at_most("--n", n, limits.MAX_PLATOON_SIZE, "MAX_PLATOON_SIZE", _fail)
    limits.check_at_most("--platoons", platoons, limits.MAX_PLATOONS, "MAX_PLATOONS", _fail)
    vehicles = n * platoons + 1
    limits.check_at_most("--n", vehicles, limits.MAX_VEHICLES, "MAX_VEHICLES", _fail,
                         what=f"vehicles ({platoons} platoon(s) of {n}, and vehicle 0)")
    limits.check_reference_size(vehicles, steps, _fail, key="--duration")


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "simulate",
        help="run the reference integrator (pure numpy, no SUMO) and write a CSV",
        description="Simulate platoons behind an exogenous-leader profile with the reference "
        "integrator, on the same step and discretisation as the SUMO engine.",
    )
    parser.add_argument("--preset", default="hybrid-5.2", choices=sorted(PRESETS))
    parser.add_argument("--n", type=int, default=None, help="platoon size (default: the preset's)")
    parser.add_argument("--platoons", type=int, default=1, help="platoons in a chained corridor")
    parser.add_argument("--profile", default="scenario2",
                        help="constant | sinusoid | scenario1 | scenario2 | csv")
    parser.add_argument("--profile-param", action="append", default=[], metavar="NAME=VALUE",
                        help="a profile parameter, e.g. period_s=8 or path=leader.csv")
    parser.add_argument("--duration", type=float, default=120.0, help="simulated time, s")
    parser.add_argument("--step", type=float, default=0.1, help="time step, s")
    parser.add_argument("--lag-method", choices=("zoh", "euler"), default="zoh")
    parser.add_argument("--step-method", choices=("ballistic", "euler"), default="ballistic")
    parser.add_argument("--out", type=Path, default=Path("results") / "reference.csv",
                        help="CSV to write (default results/reference.csv: results/ is git-ignored)")
    parser.set_defaults(func=_run)


def _run(args: argparse.Namespace) -> int:
    if args.platoons < 1:
        raise ParameterError(f"--platoons {args.platoons}: must be >= 1")
    check_sizes(args.n if args.n is not None else PRESETS[args.preset].size, args.platoons,
                args.duration, args.step)
    params = preset(args.preset, size=args.n)
    profile = profile_from_dict(_profile_spec(args.profile_param, args.profile), Path.cwd())
    frame = simulate(
        [params] * args.platoons, profile, args.duration, step_s=args.step,
        lag_method=args.lag_method, step_method=args.step_method,
    )
    with atomic_path(args.out) as tmp:
        frame.to_csv(tmp, index=False)
    members = frame[frame.member > 0]
    print(
        f"{args.out}: {frame.vehicle.nunique()} vehicles, {frame.time_s.nunique()} steps; "
        f"max |spacing error| {members.spacing_error_m.abs().max():.3f} m, "
        f"min gap {members.gap_m.min():.2f} m",
        file=sys.stderr,
    )
    return 0
