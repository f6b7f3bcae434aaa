"""Peak memory of a run and of its post-processing against the length of the run.

The shipped flow corridor (scenarios/flow_corridor: CAVs, trucks and human drivers on a
three-lane road, step 0.1 s) with its flows lasting the whole run, so the number of
vehicles and of FCD rows grows linearly with the duration, run for each duration
(600, 1,800 and 3,600 s by default):

  run      ``sumo-platoon run`` (simulation, the engine's files, moe.csv, platoon measures)
  metrics  ``sumo-platoon metrics`` alone on that run folder (post-processing only)

Each is a fresh child process. Its peak RSS is measured two ways: the kernel's
``ru_maxrss`` of the child (``os.wait4``: the largest peak of any process of its tree that
was waited for) and the largest sum of RSS over the process tree, sampled from /proc
every 20 ms (what the machine must hold at once). The growth per doubling of the duration
is (peak_b / peak_a) ** (1 / log2(duration_b / duration_a)) between consecutive durations;
the target is <= 1.2 (docs/performance.md, "Memory against run length").

    python tools/bench_memory.py                       # 600, 1800, 3600 s; about 10 min
    python tools/bench_memory.py --durations 300,600 --out /tmp/bm
Prints one table and writes BENCH_MEMORY.json into --out (default bench_results/).
"""

from __future__ import annotations

import argparse
import json
import math
import os
import re
import subprocess
import sys
import threading
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
SCENARIO = REPO / "scenarios" / "flow_corridor"


def corridor_for(duration_s: float, folder: Path) -> Path:
    """A copy of the shipped flow corridor whose flows run for ``duration_s``."""
    folder.mkdir(parents=True, exist_ok=True)
    routes = (SCENARIO / "flow.rou.xml").read_text()
    routes = re.sub(r'(<flow [^>]*?end=")[^"]*(")', rf"\g<1>{duration_s:g}\g<2>", routes)
    (folder / "flow.rou.xml").write_text(routes)
    cfg = (SCENARIO / "flow.sumocfg").read_text()
    net = (SCENARIO / "../../networks/highway.net.xml").resolve()
    cfg = cfg.replace('"../../networks/highway.net.xml"', f'"{net}"')
    cfg = re.sub(r'(<end value=")[^"]*(")', rf"\g<1>{duration_s:g}\g<2>", cfg)
    (folder / "flow.sumocfg").write_text(cfg)
    return folder / "flow.sumocfg"


def _tree_rss_kb(root: int) -> int:
    """Sum of VmRSS over ``root`` and its descendants (0 once it is gone)."""
    children: dict[int, list[int]] = {}
    rss: dict[int, int] = {}
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            text = Path(f"/proc/{entry}/status").read_text()
        except OSError:
            continue
        ppid = re.search(r"^PPid:\s+(\d+)", text, re.M)
        vm = re.search(r"^VmRSS:\s+(\d+)", text, re.M)
        pid = int(entry)
        children.setdefault(int(ppid.group(1)) if ppid else 0, []).append(pid)
        rss[pid] = int(vm.group(1)) if vm else 0
    total, todo = 0, [root]
    while todo:
        pid = todo.pop()
        total += rss.get(pid, 0)
        todo.extend(children.get(pid, []))
    return total


def measure(argv: list[str], env: dict[str, str]) -> dict[str, float]:
    """Run ``argv``; its wall time, exit code, ru_maxrss and the peak tree RSS (MB)."""
    start = time.perf_counter()
    proc = subprocess.Popen(argv, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    peak = [0]
    done = threading.Event()

    def sample() -> None:
        while not done.is_set():
            peak[0] = max(peak[0], _tree_rss_kb(proc.pid))
            done.wait(0.02)

    sampler = threading.Thread(target=sample, daemon=True)
    sampler.start()
    out = proc.stdout.read() if proc.stdout else b""
    _, status, usage = os.wait4(proc.pid, 0)
    done.set()
    sampler.join()
    proc.returncode = os.waitstatus_to_exitcode(status)
    return {"wall_s": time.perf_counter() - start, "exit": proc.returncode,
            "ru_maxrss_MB": usage.ru_maxrss / 1024.0, "tree_peak_MB": peak[0] / 1024.0,
            "tail": out.decode(errors="replace").strip().splitlines()[-1:]}


def growth(a: tuple[float, float], b: tuple[float, float]) -> float:
    """Peak ratio per doubling of the duration between points (duration, peak)."""
    return (b[1] / a[1]) ** (1.0 / math.log2(b[0] / a[0]))


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--durations", default="600,1800,3600", help="seconds, comma-separated")
    ap.add_argument("--out", type=Path, default=Path("bench_results"))
    ap.add_argument("--keep", action="store_true", help="keep the run folders")
    args = ap.parse_args(argv)
    durations = [float(x) for x in args.durations.split(",")]
    work = args.out / "memory_runs"
    env = {**os.environ, "PYTHONPATH": str(REPO) + os.pathsep + os.environ.get("PYTHONPATH", "")}
    cli = [sys.executable, "-m", "sumo_platoon", "-q"]
    results = []
    for duration in durations:
        cfg = corridor_for(duration, work / f"scenario_{duration:g}")
        run_dir = work / f"run_{duration:g}"
        run = measure([*cli, "run", str(cfg), "--out", str(run_dir)], env)
        metrics = measure([*cli, "metrics", str(run_dir)], env)
        fcd = run_dir / "fcd.parquet"
        row = {"duration_s": duration, "run": run, "metrics": metrics,
               "fcd_MB": fcd.stat().st_size / 1e6 if fcd.exists() else float("nan")}
        try:
            import pyarrow.parquet as pq
            row["fcd_rows"] = pq.ParquetFile(fcd).metadata.num_rows
        except Exception:  # no Parquet FCD: the row count is only informative
            row["fcd_rows"] = None
        results.append(row)
        print(f"{duration:>6g} s: run {run['tree_peak_MB']:.0f} MB (ru_maxrss "
              f"{run['ru_maxrss_MB']:.0f}, {run['wall_s']:.0f} s, exit {run['exit']}), metrics "
              f"{metrics['tree_peak_MB']:.0f} MB (ru_maxrss {metrics['ru_maxrss_MB']:.0f}, "
              f"{metrics['wall_s']:.0f} s, exit {metrics['exit']}), fcd {row['fcd_MB']:.0f} MB "
              f"{row['fcd_rows']} rows", flush=True)
        if run["exit"] or metrics["exit"]:
            print(f"  run: {run['tail']}  metrics: {metrics['tail']}", flush=True)
    print("\n| duration (s) | FCD rows | FCD (MB) | run peak (MB) | metrics peak (MB) |")
    print("|---:|---:|---:|---:|---:|")
    for r in results:
        print(f"| {r['duration_s']:g} | {r['fcd_rows']} | {r['fcd_MB']:.0f} | "
              f"{r['run']['tree_peak_MB']:.0f} | {r['metrics']['tree_peak_MB']:.0f} |")
    for a, b in zip(results, results[1:], strict=False):
        for part in ("run", "metrics"):
            g = growth((a["duration_s"], a[part]["tree_peak_MB"]),
                       (b["duration_s"], b[part]["tree_peak_MB"]))
            print(f"growth per doubling, {part}, {a['duration_s']:g} -> {b['duration_s']:g} s: "
                  f"{g:.3f}x {'(<= 1.2: ok)' if g <= 1.2 else '(> 1.2: over target)'}")
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "BENCH_MEMORY.json").write_text(json.dumps(results, indent=2) + "\n")
    if not args.keep:
        import shutil
        shutil.rmtree(work, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
