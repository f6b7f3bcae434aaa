"""The first compile of the fleet's kernels: what a fresh install pays once.

Each round runs a new Python process with an empty ``NUMBA_CACHE_DIR`` that imports numba,
then the kernels, then calls ``warm()`` (what ``Fleet`` does when it is built), and reports
its process CPU: importing numba, ``warm()`` and each kernel ``warm()`` compiled (the
first of them, ``remember``, carries numba's own start, about 0.3-0.5 s). With ``--baseline DIR`` the same
is measured for another checkout (a worktree of main) in the same rounds, alternating, so
the two are compared at the same load; a second ``--cached`` pass measures the load from
the cache that the first one wrote.

    python tools/bench_compile.py [--rounds 3] [--baseline ../main] [--cached]
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

CHILD = r"""
import json, os, sys, time
t0 = time.process_time()
import numba
t1 = time.process_time()
from sumo_platoon.core import step_kernels as k
times = {}
for name in dir(k):
    obj = getattr(k, name)
    if hasattr(obj, "py_func") and hasattr(obj, "_compile_for_args"):
        def timed(*a, _orig=obj._compile_for_args, _name=name, **kw):
            s = time.process_time()
            try:
                return _orig(*a, **kw)
            finally:
                times[_name] = times.get(_name, 0.0) + time.process_time() - s
        obj._compile_for_args = timed
t3 = time.process_time()
k.warm()
t4 = time.process_time()
print(json.dumps({"numba_import_s": t1 - t0, "warm_s": t4 - t3,
                  "total_s": t4 - t0, "kernels_s": times, "file": k.__file__}))
"""


def one(tree: Path, cache: str) -> dict:
    env = {key: v for key, v in os.environ.items() if key != "NUMBA_DISABLE_JIT"}
    env.update(NUMBA_CACHE_DIR=cache, PYTHONPATH=str(tree), PYTHONDONTWRITEBYTECODE="1")
    out = subprocess.run([sys.executable, "-c", CHILD], env=env, cwd=tree, check=True,
                         capture_output=True, text=True).stdout
    return json.loads(out.strip().splitlines()[-1])


def summary(label: str, runs: list[dict]) -> str:
    med = {key: statistics.median(r[key] for r in runs)
           for key in ("numba_import_s", "warm_s", "total_s")}
    names = sorted({n for r in runs for n in r["kernels_s"]},
                   key=lambda n: -statistics.median(r["kernels_s"].get(n, 0.0) for r in runs))
    kernels = ", ".join(f"{n} {statistics.median(r['kernels_s'].get(n, 0.0) for r in runs):.2f}"
                        for n in names)
    totals = ", ".join(f"{r['total_s']:.2f}" for r in runs)
    return (f"{label}: total {med['total_s']:.2f} s CPU (rounds {totals}); numba import "
            f"{med['numba_import_s']:.2f}, warm() "
            f"{med['warm_s']:.2f}: {kernels}")


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--baseline", type=Path, help="another checkout, measured in the same rounds")
    ap.add_argument("--cached", action="store_true", help="also the load from the cache")
    args = ap.parse_args(argv)
    trees = {"this tree": ROOT}
    if args.baseline is not None:
        trees["baseline"] = args.baseline.resolve()
    first: dict[str, list[dict]] = {label: [] for label in trees}
    cached: dict[str, list[dict]] = {label: [] for label in trees}
    with tempfile.TemporaryDirectory(prefix="bench-compile-") as tmp:
        for r in range(args.rounds):
            for label, tree in trees.items():
                cache = os.path.join(tmp, f"{label.replace(' ', '-')}-{r}")
                os.mkdir(cache)
                first[label].append(one(tree, cache))
                if args.cached:
                    cached[label].append(one(tree, cache))
    print(f"first compile, empty NUMBA_CACHE_DIR, {args.rounds} rounds, medians "
          f"(load {os.getloadavg()[0]:.1f}):")
    for label in trees:
        print("  " + summary(label, first[label]))
    if args.baseline is not None:
        ratios = [a["total_s"] / b["total_s"]
                  for a, b in zip(first["this tree"], first["baseline"], strict=True)]
        print(f"  this tree / baseline, per round: {', '.join(f'{x:.2f}' for x in ratios)} "
              f"(median {statistics.median(ratios):.2f})")
    if args.cached:
        print("from the cache:")
        for label in trees:
            print("  " + summary(label, cached[label]))


if __name__ == "__main__":
    main()
