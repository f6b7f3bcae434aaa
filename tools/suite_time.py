"""Where the suite's CPU goes, from a SUMO_PLATOON_RUN_LOG (tests/conftest.py).

    rm -f /tmp/log.jsonl
    SUMO_PLATOON_RUN_LOG=/tmp/log.jsonl python -m pytest -q -n 2 --dist loadgroup
    python tools/suite_time.py /tmp/log.jsonl

The log holds a line per test (the pytest process's CPU and the processes it waited for)
and a line per run forked from conftest's server (whose CPU no parent waits for). Per file:
CPU seconds (both kinds added), the forked runs' share, wall seconds; then the forked runs
made more than once with the same arguments (the run folder aside), which a shared fixture
could make once. A machine shared with other work stretches wall time, not CPU time, so
CPU is the number to compare before and after a change.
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


def main(argv: list[str]) -> int:
    if len(argv) != 1:
        print(__doc__, file=sys.stderr)
        return 2
    with open(argv[0], encoding="utf-8") as f:
        print(summary([json.loads(line) for line in f if line.strip()]))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
