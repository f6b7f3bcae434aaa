"""Where the suite's CPU goes, from a SUMO_PLATOON_RUN_LOG (tests/conftest.py).

    rm -f /tmp/log.jsonl
    SUMO_PLATOON_RUN_LOG=/tmp/log.jsonl python -m pytest -q -n 2 --dist loadgroup
    python tools/suite_time.py /tmp/log.jsonl

The log holds a line per test (the pytest process's CPU and the processes it waited for)
and a line per run forked from conftest's server (whose CPU no parent waits for). Per file:
CPU seconds (both kinds added), the forked runs' share, wall seconds; then the forked runs
made more than once with the same arguments (the run folder aside), which a shared fixture
could make once; then, per xdist worker, when it started and ended, the wall its tests took
and the wall it stood idle between them, its CPU, and its last files (each file's span):
whether one worker finished long before the other. A machine shared with other work
stretches wall time, not CPU time, so CPU is the number to compare before and after a
change. ``time`` (or any process-tree total) misses the forked runs: the server reaps them
and no pytest process waits for the server; their CPU is only in this log.
"""

from __future__ import annotations

import json
import sys
from collections import defaultdict


def _file(test: str) -> str:
    return test.split("::")[0].split("/")[-1].split("@")[0]


def summary(lines: list[dict]) -> str:
    cpu, runs_cpu, wall = defaultdict(float), defaultdict(float), defaultdict(float)
    same: dict[tuple, list[str]] = defaultdict(list)
    for row in lines:
        name = _file(row["test"])
        cpu[name] += row["cpu_s"]
        if "argv" in row:
            runs_cpu[name] += row["cpu_s"]
            argv = list(row["argv"])
            if "--out" in argv:
                k = argv.index("--out")
                del argv[k:k + 2]
            same[tuple(argv)].append(name)
        else:
            wall[name] += row["wall_s"]
    out = [f"{'cpu_s':>8} {'runs_s':>8} {'wall_s':>8}  file"]
    for name in sorted(cpu, key=lambda n: -cpu[n]):
        out.append(f"{cpu[name]:8.1f} {runs_cpu[name]:8.1f} {wall[name]:8.1f}  {name}")
    out.append(f"{sum(cpu.values()):8.1f} {sum(runs_cpu.values()):8.1f} "
               f"{sum(wall.values()):8.1f}  all ({sum('argv' in r for r in lines)} forked runs)")
    repeated = [(argv, files) for argv, files in same.items() if len(files) > 1]
    if repeated:
        out.append("runs made more than once with the same arguments (their files may differ):")
        out += [f"  {len(files)} x {' '.join(argv)}  ({', '.join(sorted(set(files)))})"
                for argv, files in repeated]
    return "\n".join(out)


def timeline(lines: list[dict], last: int = 8) -> str:
    """Per xdist worker (from the lines' ``end`` and ``worker``): its first start and last
    end against the suite's first start, the wall its tests took, the wall it stood idle
    between them (fixture set-up and teardown between tests count as idle here), its CPU
    (tests and the runs they forked), and the files it ran last (each file's span)."""
    tests = [r for r in lines if "argv" not in r and "end" in r]
    if not tests:
        return "(no per-test end stamps: a log from before they were written)"
    t0 = min(r["end"] - r["wall_s"] for r in tests)
    by_worker: dict[str, list[dict]] = defaultdict(list)
    for r in tests:
        by_worker[r.get("worker") or "main"].append(r)
    runs_cpu: dict[str, float] = defaultdict(float)
    for r in lines:
        if "argv" in r:
            runs_cpu[r.get("worker") or "main"] += r["cpu_s"]
    out = [f"{'worker':>8} {'start':>7} {'end':>7} {'tests_s':>8} {'idle_s':>7} {'cpu_s':>7}"]
    spans: dict[str, list[tuple[float, float, str]]] = {}
    for w in sorted(by_worker):
        rows = sorted(by_worker[w], key=lambda r: r["end"])
        start, end = rows[0]["end"] - rows[0]["wall_s"] - t0, rows[-1]["end"] - t0
        busy = sum(r["wall_s"] for r in rows)
        cpu = sum(r["cpu_s"] for r in rows) + runs_cpu[w]
        out.append(f"{w:>8} {start:7.1f} {end:7.1f} {busy:8.1f} {end - start - busy:7.1f} "
                   f"{cpu:7.1f}")
        files: list[tuple[float, float, str]] = []
        for r in rows:
            name = _file(r["test"])
            a, b = r["end"] - r["wall_s"] - t0, r["end"] - t0
            if files and files[-1][2] == name:
                files[-1] = (files[-1][0], b, name)
            else:
                files.append((a, b, name))
        spans[w] = files
    for w, files in sorted(spans.items()):
        out.append(f"{w}: last files (start-end s):")
        out += [f"  {a:7.1f} {b:7.1f} {b - a:6.1f}  {name}" for a, b, name in files[-last:]]
    return "\n".join(out)


def main(argv: list[str]) -> int:
    if len(argv) != 1:
        print(__doc__, file=sys.stderr)
        return 2
    with open(argv[0], encoding="utf-8") as f:
        lines = [json.loads(line) for line in f if line.strip()]
    print(summary(lines))
    print(timeline(lines))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
