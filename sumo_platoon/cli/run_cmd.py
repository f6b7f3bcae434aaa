"""``sumo-platoon run FILE.toml|FILE.sumocfg``: one SUMO run into a run folder.

Exit codes: 0 the run finished (collisions, if any, are printed); 1 the run failed
mid-way (its outputs and a manifest saying why are kept) or, with ``--fail-on-collision``,
a collision stopped it, or an output could not be written whole; 2 the scenario or the
run folder was refused (a ScenarioError, before SUMO started or after: the failed run's
outputs are then kept); 130 Ctrl-C, 143 SIGTERM, 129 SIGHUP.

The run is built beside ``--out`` and moved there when it succeeded; a failed rerun
leaves the earlier run in place and keeps the attempt in ``OUT.failed-<UTC time>``
(sumo_platoon/rundir.py).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from sumo_platoon.conventions import CONVENTION_SETS


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser(
        "run", help="run a scenario in SUMO (libsumo) and write its outputs",
        description="Run a scenario file (.toml) or a user's SUMO configuration (.sumocfg) "
                    "with the platoons driven by the project's control laws.",
    )
    p.add_argument("scenario", type=Path, help="scenario file (.toml) or SUMO config (.sumocfg)")
    p.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY=VALUE",
                   help="override a scenario field (dotted keys, e.g. platoon.n=7); repeatable")
    p.add_argument("--conventions", default=None, choices=tuple(CONVENTION_SETS),
                   help="convention set (sumo_platoon/conventions.py); same as --set "
                        "conventions=NAME, and the scenario's own keys still win")
    p.add_argument("--out", type=Path, default=None, metavar="DIR",
                   help="run folder (default results/<scenario>-<timestamp>)")
    p.add_argument("--gui", action="store_true", help="watch the run in sumo-gui (TraCI)")
    p.add_argument("--fail-on-collision", action="store_true",
                   help="stop the run at the first collision and mark it failed")
    p.add_argument("--strict", action="store_true",
                   help="refuse to run a platoon that violates a stability condition of section 4 "
                   "(sumo_platoon.precheck lists which, per system), and fail a run with "
                   "incidents (a CAV braking past its vType's emergencyDecel, leaving the "
                   "network without arriving, or colliding: exit 1)")
    p.add_argument("--no-moe", action="store_true",
                   help="skip the measures of effectiveness (moe.csv, moe.json) at the end")
    p.add_argument("--comm-outage", dest="comm_outages", action="append", default=[],
                   metavar="VEHICLE:START_S:END_S",
                   help="the vehicle sends no V2V message from START_S to END_S (SUMO time; "
                        "needs a [comm] table, e.g. --set comm.loss_model=none); repeatable")
    p.add_argument("--sense", choices=("getters", "subscriptions"), default="getters",
                   help=argparse.SUPPRESS)
    p.set_defaults(func=main)


def parse_outage(text: str) -> tuple[str, float, float]:
    """``VEHICLE:START_S:END_S`` -> (vehicle, start_s, end_s), refused with a reason."""
    from sumo_platoon.errors import ScenarioError

    parts = text.rsplit(":", 2)
    try:
        vid, start, end = parts[0], float(parts[1]), float(parts[2])
    except (IndexError, ValueError):
        raise ScenarioError(f"--comm-outage {text!r}: expected VEHICLE:START_S:END_S, e.g. "
                            f"p0.v1:20:40", key="comm-outage") from None
    if not vid or not (0 <= start < end) or end == float("inf"):
        raise ScenarioError(f"--comm-outage {text!r}: need a vehicle id and 0 <= START_S < "
                            f"END_S (finite)", key="comm-outage")
    return vid, start, end


def counts_line(manifest: dict) -> str:
    """SUMO's own counts (statistics.xml) and the CAVs the engine drove; the engine's
    collision count where SUMO wrote no statistics (a run SUMO did not get to close)."""
    from sumo_platoon.outputs.statistics import summary_text

    counts = manifest.get("sumo_counts")
    driven = manifest.get("vehicles_driven")
    cavs = f"; {driven} CAV(s) driven by the engine" if driven is not None else ""
    if not counts:
        return f"{len(manifest.get('collisions', []))} collision(s) (SUMO wrote no statistics){cavs}"
    engine = len(manifest.get("collisions", []))
    differ = ("" if "collisions" not in counts or counts["collisions"] == engine else
              f" (the engine's list in manifest.json has {engine})")
    return f"SUMO: {summary_text(counts)}{differ}{cavs}"


def main(args: argparse.Namespace) -> int:
    from sumo_platoon.sumo.run_entry import run
    from sumo_platoon.sumo.run_status import status_line

    overrides = list(args.overrides)
    if args.conventions is not None:
        overrides.insert(0, f"conventions={args.conventions}")
    warnings: list[str] = []  # the pre-check's lines, printed before the run

    def warn(line: str) -> None:
        warnings.append(line)
        print(line, file=sys.stderr)

    try:
        # prints each finding, then raises StabilityPrecheckError (exit 2) if the run is
        # refused; the outages are read after that (a generator); -q (global, or after the
        # subcommand) turns the bar off; the folder stays as typed, as the messages name it
        result = run(args.scenario, args.out, overrides=overrides, gui=args.gui,
                     fail_on_collision=args.fail_on_collision, progress="auto",
                     sense_method=args.sense, compute_moe=not args.no_moe, strict=args.strict,
                     comm_outages=(parse_outage(text) for text in args.comm_outages),
                     warn=warn, absolute=False)
    except KeyboardInterrupt as exc:  # Ctrl-C, SIGTERM, SIGHUP: say where the attempt is
        where = getattr(exc, "run_dir", None)
        if where is not None:
            print(f"sumo-platoon run: partial outputs kept in {where}", file=sys.stderr)
        raise
    m = result.manifest
    notes = set(m.get("sumo_option_notes", []))  # choices made where the user said nothing
    notes.update((m.get("formation") or {}).get("notes", []))
    for w in m.get("warnings", []):
        if w not in warnings:
            print(f"{'note' if w in notes else 'warning'}: {w}", file=sys.stderr)
    collisions = m.get("collisions", [])
    for c in collisions[:10]:
        print(f"COLLISION t = {c['time_s']:g} s: {c['collider']} ran into {c['victim']} "
              f"on {c['lane']} at {c['position_m']:.2f} m", file=sys.stderr)
    if len(collisions) > 10:
        print(f"... and {len(collisions) - 10} more collisions (manifest.json)", file=sys.stderr)
    if not result.ok:
        print(f"sumo-platoon run: FAILED: {m.get('reason')}", file=sys.stderr)
        print(f"partial outputs kept in {result.run_dir}", file=sys.stderr)
        # a default folder is a new one: only a rerun into --out has an earlier run
        if args.out is not None and Path(result.run_dir) != Path(args.out):
            print(f"the earlier run in {args.out} is unchanged", file=sys.stderr)
        # a scenario the engine could only refuse once SUMO had started (e.g. a sumocfg's
        # vehicle that does not fit its platoon) is still bad input: exit 2, as at load
        return 2 if str(m.get("reason") or "").startswith("ScenarioError") else 1
    for note in m.get("status_notes") or []:
        if note["kind"] != "stability":  # the pre-check's warnings said that one already
            print(f"note: {note['message']}", file=sys.stderr)
    print(f"{m['scenario_name']}: {status_line(m)}: {m['steps']} steps ({m['simulated_s']:g} s "
          f"simulated) in {m['wall_time_s']:.2f} s; {counts_line(m)} -> {result.run_dir}")
    return 0

