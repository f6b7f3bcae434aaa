"""``sumo-platoon reproduce``: the paper's Tables 2-7 and Figures 2-3, beside the paper's.

Exit code 0 when every run finished, 1 when some failed (the tables show n/a there), 130
when interrupted (run the same command again to resume).
"""

from __future__ import annotations

import argparse
import json
import logging
import signal
from pathlib import Path

from sumo_platoon.conventions import CONVENTION_SETS
from sumo_platoon.progress import StudyBar

log = logging.getLogger(__name__)


def _ints(text: str) -> list[int]:
    out = []
    for part in text.split(","):
        if "-" in part:
            lo, hi = part.split("-", 1)
            out.extend(range(int(lo), int(hi) + 1))
        elif part.strip():
            out.append(int(part))
    return out


def _conventions_text(md: str) -> str:
    return ("Scores against the paper's single-platoon tables, reference backend, n = 4, 7, "
            "10, every system: RMS relative deviation per measure (TET: mean absolute "
            "deviation in s); `*` where the four systems come out in the paper's order "
            "(means over n). Only the row's convention differs from the defaults.\n\n" + md)


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser(
        "reproduce", help="rerun the paper's study: Tables 2-7, Figures 2-3, rankings",
        description="Run the paper's numerical study (Scenarios 1 and 2; CS, CTG r=2 and 3, "
                    "hybrid; n = 4..10; one and two platoons) and compare with the paper.",
    )
    p.add_argument("--out", default=None, metavar="DIR",
                   help="output folder (default results/reproduction, or results/reproduction/"
                        "paper with --conventions paper: results/ is git-ignored; the published "
                        "one is --out reproduction)")
    p.add_argument("--jobs", "-j", type=int, default=2, help="runs at once (default 2)")
    p.add_argument("--backend", choices=("sumo", "reference"), default="sumo",
                   help="sumo (default): every run in SUMO; reference: the core integrator")
    p.add_argument("--scheduler", default=None, metavar="ADDRESS",
                   help="run on this Dask distributed scheduler")
    p.add_argument("--n", default="4-10", metavar="LIST",
                   help="platoon sizes, e.g. 4-10 (default) or 4,7")
    p.add_argument("--platoons", default="1,2", metavar="LIST", help="platoon counts (default 1,2)")
    p.add_argument("--scenarios", default="S1,S2", metavar="LIST", help="S1, S2 or both")
    p.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY=VALUE",
                   help="a scenario override applied to every run, e.g. "
                        "leader.profile.period_s=20 (repeatable)")
    p.add_argument("--vtmicro", choices=("paper", "physical"), default="paper",
                   help="VT-Micro convention of the fuel and emission tables (default paper, "
                        "the one Table 4 is comparable with)")
    p.add_argument("--doc", nargs="?", const="REPRODUCTION.md", default=None, metavar="FILE",
                   help="splice the generated report into FILE (bare --doc: REPRODUCTION.md); "
                        "without it no report file is touched")
    p.add_argument("--no-doc", action="store_true",
                   help="do not touch the report file (the default; kept for old scripts)")
    p.add_argument("--conventions", default="default", choices=tuple(CONVENTION_SETS),
                   help="the convention set of every run (default: the physical reading; "
                        "paper: the reading that reproduces Tables 2, 3 and 6, "
                        "sumo_platoon/conventions.py); it has its own block in the report")
    p.add_argument("--convention-study", action="store_true",
                   help="also test the open conventions one by one against the paper's tables "
                        "(reference backend, about a minute; docs/studies.md)")
    p.add_argument("--ablation", action="store_true",
                   help="instead of the study: each option of the paper set on alone and off "
                        "alone against the default, every cell of Tables 2-7 (OUT/ablation; "
                        "with --doc its own block of the report, the others untouched)")
    p.set_defaults(func=run)


def default_out(conventions: str = "default") -> Path:
    """results/reproduction (results/ is git-ignored), or results/reproduction/<set>."""
    base = Path("results") / "reproduction"
    return base if conventions == "default" else base / conventions


def doc_target(args: argparse.Namespace) -> Path | None:
    """The report file to splice into: only when asked (``--doc [FILE]``), never by default,
    so that ``--out elsewhere`` leaves the tracked REPRODUCTION.md alone."""
    return None if args.doc is None or args.no_doc else Path(args.doc)


def run(args: argparse.Namespace) -> int:
    from sumo_platoon.errors import ParameterError
    from sumo_platoon.scenario.overrides import parse_value
    from sumo_platoon.studies.reproduce import generated_markdown, run_reproduction, splice

    if args.jobs < 1:
        raise ParameterError(f"--jobs {args.jobs}: must be >= 1")
    scenarios = [s.strip().upper() for s in args.scenarios.split(",") if s.strip()]
    bad = [s for s in scenarios if s not in ("S1", "S2")]
    if bad:
        raise ParameterError(f"--scenarios: {bad[0]!r} is not S1 or S2")
    fixed = {}
    for item in args.overrides:
        if "=" not in item:
            raise ParameterError(f"--set {item!r}: expected key=value")
        key, value = item.split("=", 1)
        fixed[key.strip()] = parse_value(value)

    def on_sigterm(signum, frame):  # noqa: ARG001
        raise KeyboardInterrupt

    signal.signal(signal.SIGTERM, on_sigterm)
    if args.out is None:
        args.out = str(default_out(args.conventions))
    n_values, platoons = _ints(args.n), _ints(args.platoons)
    if args.ablation:
        return run_ablation_cmd(args, n_values, scenarios, platoons, fixed)
    total = len(n_values) * len(platoons) * len(scenarios) * 4 + 2
    bar = StudyBar(total, label="reproduce")
    try:
        rep = run_reproduction(args.out, jobs=args.jobs, backend=args.backend,
                               scheduler=args.scheduler, n_values=n_values, scenarios=scenarios,
                               platoons=platoons, fixed=fixed, vtmicro=args.vtmicro,
                               conventions=args.conventions,
                               progress=bar.progress, on_status=bar.status)
    finally:
        bar.close()
    out = Path(args.out)
    doc_file = doc_target(args)
    write_doc = doc_file is not None
    if write_doc:
        info = json.loads((out / "timing.json").read_text())
        doc = Path(args.doc)
        from sumo_platoon.studies.tables import comparison

        phys = comparison(rep.outcome.results[rep.outcome.results.get("study") == "tables"],
                          vtmicro="physical")
        from sumo_platoon.studies.reproduce import paper_markers

        begin, end = paper_markers(args.conventions)
        splice(doc, generated_markdown(rep, info, phys, doc_dir=doc.resolve().parent),
               begin=begin, end=end)
    if args.convention_study:
        from sumo_platoon.studies.conventions import write_convention_study
        from sumo_platoon.studies.reproduce import CONVENTIONS_BEGIN, CONVENTIONS_END

        _, md = write_convention_study(out, jobs=args.jobs)
        if write_doc:
            splice(Path(args.doc), _conventions_text(md), begin=CONVENTIONS_BEGIN,
                   end=CONVENTIONS_END)
    o = rep.outcome
    log.info(f"reproduce: {o.n_ok} of {o.n_points} runs ok, {o.n_failed} failed, in "
             f"{rep.wall_s:.0f} s (backend {args.backend}, {args.jobs} jobs); tables in "
             f"{out / 'tables'}" + (f"; report in {args.doc}" if write_doc else ""))
    if o.interrupted:
        log.warning("reproduce: interrupted; run the same command again to resume")
        return 130
    return 1 if o.n_failed else 0


def run_ablation_cmd(args: argparse.Namespace, n_values: list[int], scenarios: list[str],
                     platoons: list[int], fixed: dict) -> int:
    """``reproduce --ablation``: only the ablation (studies/ablation.py), into OUT/ablation;
    the study's own blocks of the report are left as they are."""
    from sumo_platoon.errors import ParameterError
    from sumo_platoon.studies.ablation import BEGIN, END, plan, run_ablation
    from sumo_platoon.studies.reproduce import splice

    if args.conventions != "default" or fixed or args.convention_study or args.scheduler:
        raise ParameterError("--ablation takes no --conventions, --set, --convention-study or "
                             "--scheduler: it varies the paper set's options itself")
    out = Path(args.out) / "ablation"
    bar = StudyBar(len(plan(n_values, scenarios, platoons, args.backend)[2]), label="ablation")
    try:
        abl = run_ablation(out, jobs=args.jobs, backend=args.backend, n_values=n_values,
                           scenarios=scenarios, platoons=platoons, progress=bar.progress,
                           on_status=bar.status)
    finally:
        bar.close()
    doc_file = doc_target(args)
    if doc_file is not None:
        splice(doc_file, abl.markdown, begin=BEGIN, end=END)
    run = abl.doc["run"]
    log.info(f"reproduce --ablation: {run['ok']} of {run['runs']} runs ok in "
             f"{run['wall_s']:.0f} s; {out / 'ablation.md'}"
             + (f"; report in {doc_file}" if doc_file else ""))
    return 1 if run["failed"] else 0
