"""The cost of the link model in the SUMO engine, at 1,000 CAVs (issue 15, item 5).

The static corridor of tools/bench.py (K chained hybrid platoons of 10 behind one vehicle
0 at constant speed on a straight 3-lane edge; FCD, detectors and engine log off) run by
the engine without a link model and with 10 % independent loss (``[comm]`` loss_model
"bernoulli", loss_probability 0.1), in this one process, interleaved (round r runs both
before round r + 1; the order alternates), a few rounds. The figure is the step loop's
process CPU time per vehicle-step (SUMO start-up and file writing excluded), the one to
read on a shared machine; wall time is reported beside it.

    python tools/bench_comm_engine.py                       # 100 platoons, 600 steps, 4 rounds
    python tools/bench_comm_engine.py --platoons 10 --steps 200 --repeats 2   # a quick look
Writes BENCH_COMM.json into --out (default bench_results/).
"""

from __future__ import annotations

import argparse
import dataclasses
import gc
import json
import os
import shutil
import statistics
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "tools"))

from bench import _TimedEngine, plan_size, scenario_for  # noqa: E402

from sumo_platoon.comm.params import CommParams  # noqa: E402
from sumo_platoon.sumo.engine import RunOptions  # noqa: E402

MODES = {
    "lossless": None,
    "loss-10": CommParams(loss_model="bernoulli", loss_probability=0.1, seed=1),
}


def run_once(size, comm, work: Path) -> dict:
    scenario = dataclasses.replace(scenario_for(size, "hybrid"), comm=comm)
    run_dir = Path(tempfile.mkdtemp(dir=work, prefix="run-"))
    engine = _TimedEngine(scenario, run_dir, RunOptions(compute_moe=False))
    result = engine.run()
    if not result.ok:
        raise RuntimeError(f"engine run failed: {result.manifest.get('reason')}")
    n = size.steps * size.n_vehicles
    out = {"cpu_us_per_vehicle_step": 1e6 * engine.loop_cpu_s / n,
           "wall_us_per_vehicle_step": 1e6 * engine.loop_s / n,
           "collisions": result.manifest["n_collisions"],
           "decide_us_per_vehicle_step": result.manifest["timing_us_per_vehicle_step"]["decide"],
           "load_1min": os.getloadavg()[0]}
    if "comm" in result.manifest:
        c = result.manifest["comm"]
        out["share_degraded"] = c["share_degraded"]
    shutil.rmtree(run_dir, ignore_errors=True)
    return out


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--platoons", type=int, default=100)
    ap.add_argument("--steps", type=int, default=600)
    ap.add_argument("--speed", type=float, default=20.0)
    ap.add_argument("--repeats", type=int, default=4)
    ap.add_argument("--out", type=Path, default=ROOT / "bench_results")
    args = ap.parse_args()
    cache = Path(tempfile.gettempdir()) / "sumo_platoon_bench_cache"
    cache.mkdir(parents=True, exist_ok=True)
    size = plan_size(args.platoons, args.steps, args.speed, cache)
    work = Path(tempfile.mkdtemp(prefix="bench-comm-"))
    runs: dict[str, list[dict]] = {m: [] for m in MODES}
    try:
        for r in range(args.repeats):
            order = list(MODES) if r % 2 == 0 else list(reversed(MODES))
            for mode in order:
                gc.collect()
                rec = run_once(size, MODES[mode], work)
                runs[mode].append(rec)
                print(f"{size.n_cavs} CAVs round {r + 1}/{args.repeats} {mode:9s} "
                      f"{rec['cpu_us_per_vehicle_step']:.3f} us/veh-step cpu, "
                      f"{rec['wall_us_per_vehicle_step']:.3f} wall, decide "
                      f"{rec['decide_us_per_vehicle_step']:.3f}, load {rec['load_1min']:.1f}",
                      flush=True)
    finally:
        shutil.rmtree(work, ignore_errors=True)
    summary = {}
    for mode, recs in runs.items():
        summary[mode] = {k: {"median": statistics.median(x[k] for x in recs),
                             "min": min(x[k] for x in recs), "runs": [x[k] for x in recs]}
                         for k in ("cpu_us_per_vehicle_step", "wall_us_per_vehicle_step",
                                   "decide_us_per_vehicle_step")}
        summary[mode]["collisions"] = sum(x["collisions"] for x in recs)
    ratio = {k: summary["loss-10"][k]["median"] / summary["lossless"][k]["median"]
             for k in ("cpu_us_per_vehicle_step", "wall_us_per_vehicle_step")}
    ratio_min = summary["loss-10"]["cpu_us_per_vehicle_step"]["min"] / \
        summary["lossless"]["cpu_us_per_vehicle_step"]["min"]
    doc = {"n_cavs": size.n_cavs, "steps": size.steps, "repeats": args.repeats,
           "modes": summary, "ratio_median": ratio, "ratio_cpu_min": ratio_min,
           "share_degraded": [x.get("share_degraded") for x in runs["loss-10"]],
           "finished": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime())}
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "BENCH_COMM.json").write_text(json.dumps(doc, indent=2))
    print(f"10 % loss / lossless, CPU per vehicle-step: median {ratio['cpu_us_per_vehicle_step']:.3f}, "
          f"best-of {ratio_min:.3f}; wall median {ratio['wall_us_per_vehicle_step']:.3f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
