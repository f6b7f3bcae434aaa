"""Why libsumo's simulationStep costs more in the engine's process (issue 24): probes.

On the dynamic corridor of ``tools/bench_dynamic.py`` (its ``engine`` demand), each probe
runs in its own process, rounds interleaved, and reports the process CPU of its
``simulationStep`` calls summed (the first step, which inserts the vehicles of t = 0, not
counted) and the median step:

- ``bare``: the bare-leader loop (getDistance, getSpeed, getLeader, setSpeed per CAV);
- ``bare+numpy``: the same plus ``--numpy-calls`` numpy calls on 20-element arrays between
  two steps (no allocation above 512 B: numpy's machinery, not the heap);
- ``bare+numba``: the same plus one call of a small compiled function between two steps;
- ``engine``: ``Engine.run`` (hybrid-5.2 on every CAV, platoons formed every step, outputs
  off);
- ``engine-setup``: the engine's whole set-up (compile, the forked one-step check, outputs,
  the fleet), then the bare loop in place of the engine's loop;
- ``replay``: a bare process replaying the engine's own libsumo calls in order (recorded
  once, at the SWIG module, by an untimed engine run): the same SUMO trajectory, without
  the engine's Python between the steps.

    python tools/probe_sumo_step.py [--duration 300] [--rounds 4] [--probes bare,engine,...]

docs/performance.md ("SUMO's own step in the engine's process") has the findings.
"""

from __future__ import annotations

import argparse
import json
import os
import pickle
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

TOOLS = Path(__file__).resolve().parent
PROBES = ("bare", "bare+numpy", "bare+numba", "engine", "engine-setup", "replay")


def _corridor(work: Path, duration: float) -> tuple[Path, Path]:
    sys.path.insert(0, str(TOOLS))
    import bench_dynamic

    demand = argparse.Namespace(cav_vph=1800, human_vph_per_lane=900, duration=duration)
    cfg, extra = bench_dynamic.prepare(work, "engine", demand)
    return cfg, Path(extra)


def _timed_step(step, times: list[float]):
    clock = time.process_time

    def timed(*args):
        t0 = clock()
        step(*args)
        times.append(clock() - t0)

    return timed


def _numpy_work(n_calls: int):
    import numpy as np

    x = np.linspace(0.0, 1.0, 20)
    y = x[::-1].copy()
    order = np.argsort(y)
    calls = (lambda: np.maximum(x, y), lambda: np.minimum(x, y), lambda: x * 2.0 + y,
             lambda: np.where(x > 0.5, x, y), lambda: np.cumsum(x), lambda: x.sum(),
             lambda: (x > 0.5).any(), lambda: x[order], lambda: np.flatnonzero(x > 0.5),
             lambda: np.concatenate((x, y)), lambda: np.clip(x, 0.1, 0.9),
             lambda: np.unique(np.round(x, 1)), lambda: np.abs(x - y).max())
    chosen = [calls[i % len(calls)] for i in range(n_calls)]

    def work():
        for call in chosen:
            call()

    return work


def _numba_work():
    import numba
    import numpy as np

    @numba.njit(cache=True)
    def kernel(x, y, out):
        acc = 0.0
        for j in range(x.size):
            acc += x[j] if abs(x[j] - y[j]) > 0.5 else y[j]
            out[j] = min(max(acc, 0.1), 0.9)
        return acc

    x = np.linspace(0.0, 1.0, 20)
    y, out = x[::-1].copy(), np.empty(20)
    kernel(x, y, out)  # compiled (or loaded from numba's cache) before SUMO starts
    return lambda: kernel(x, y, out)


def _bare_loop(step, n_steps: int, between=None) -> None:
    import libsumo

    v = libsumo.vehicle
    get_distance, get_speed, get_leader, set_speed = (v.getDistance, v.getSpeed, v.getLeader,
                                                      v.setSpeed)
    ids: list[str] = []
    for k in range(n_steps):
        step()
        if between is not None:
            between()
        if k % 10 == 0:
            ids = [vid for vid in v.getIDList() if vid.startswith("cavs.")]
        for vid in ids:
            try:
                get_distance(vid)
                speed = get_speed(vid)
                get_leader(vid, 150.0)
                set_speed(vid, speed)
            except libsumo.TraCIException:  # arrived since the list was read
                pass


def _child_bare(probe: str, cfg: Path, args) -> list[float]:
    import libsumo

    between = {"bare": None, "bare+numpy": _numpy_work(args.numpy_calls),
               "bare+numba": _numba_work() if probe == "bare+numba" else None}[probe]
    libsumo.start(["sumo", "-c", str(cfg), "--no-step-log", "--no-warnings",
                   "--end", str(args.duration + 1)])
    libsumo.simulationStep()
    times: list[float] = []
    _bare_loop(_timed_step(libsumo.simulationStep, times), int(round(args.duration / 0.1)),
               between)
    libsumo.close()
    return times


def _record_calls(calls: list) -> None:
    """Every libsumo function of the SWIG module logs (name, args) before it runs."""
    import libsumo._libsumo as swig

    def wrap(name, function):
        def logged(*a, **kw):
            calls.append((name, a, kw))
            return function(*a, **kw)
        return logged

    domains = ("vehicle", "simulation", "lane", "edge", "vehicletype", "person", "route")
    for name in dir(swig):
        function = getattr(swig, name)
        if (name.split("_")[0] in domains and callable(function)
                and not name.startswith("simulation_is")):
            setattr(swig, name, wrap(name, function))


def _child_engine(probe: str, cfg: Path, run_dir: Path, args) -> list[float]:
    import shutil
    from dataclasses import replace

    from sumo_platoon.scenario import load_scenario
    from sumo_platoon.sumo import engine as engine_module
    from sumo_platoon.sumo.engine import Engine, RunOptions, StepObserver

    calls: list = []
    if probe == "record":
        _record_calls(calls)
    sc = load_scenario(cfg, [f"duration_s={args.duration}"])
    sc = replace(sc, outputs=replace(sc.outputs, fcd=False, engine_log=False))
    shutil.rmtree(run_dir, ignore_errors=True)
    times: list[float] = []

    class Timing(StepObserver):
        def started(self, engine, state):
            ad = engine.adapter
            ad._simulation_step = _timed_step(ad._simulation_step, times)

    if probe == "engine-setup":
        def loop(self, state, log, events):
            _bare_loop(lambda: self.adapter.step(), state.n_steps)
            state.steps_done = state.n_steps
        engine_module.Engine._loop = loop
    result = Engine(sc, run_dir, RunOptions(compute_moe=False), observers=[Timing()]).run()
    if not result.ok:
        raise SystemExit(f"the engine's run failed: {result.manifest.get('reason')}")
    if probe == "record":
        stats = (run_dir / "statistics.xml").read_text(encoding="utf-8")
        with open(args.calls, "wb") as fh:
            pickle.dump({"run_dir": str(run_dir), "calls": calls, "statistics": stats}, fh,
                        protocol=5)
    return times


def _trip_statistics(xml_text: str) -> dict:
    """SUMO's statistic output without its timing and its options: what the run did."""
    import xml.etree.ElementTree as ET

    return {child.tag: child.attrib for child in ET.fromstring(xml_text)
            if child.tag != "performance" and child.tag is not ET.Comment}


def _child_replay(args) -> list[float]:
    import shutil

    import libsumo
    import libsumo._libsumo as swig

    with open(args.calls, "rb") as fh:
        recorded = pickle.load(fh)
    names = [c[0] for c in recorded["calls"]]
    first = names.index("simulation_start")
    out = tempfile.mkdtemp(prefix="probe-replay-")
    os.makedirs(os.path.join(out, ".incomplete"))
    # the engine's outputs (log, statistics) go to a scratch folder, not over its run's
    command = [a.replace(recorded["run_dir"], out) for a in recorded["calls"][first][1][0]]
    calls = [(getattr(swig, n), n == "simulation_step", a, kw)
             for n, a, kw in recorded["calls"][first + 1:] if n != "simulation_close"]
    engine_counts = _trip_statistics(recorded["statistics"])
    del recorded, names
    libsumo.start(command)
    times: list[float] = []
    clock = time.process_time
    for function, is_step, a, kw in calls:
        if is_step:
            t0 = clock()
            function(*a)
            times.append(clock() - t0)
        else:
            try:
                function(*a, **kw)
            except libsumo.TraCIException:  # as the engine met it
                pass
    libsumo.close()
    replayed = _trip_statistics(Path(out, ".incomplete", "statistics.xml").read_text("utf-8"))
    shutil.rmtree(out, ignore_errors=True)
    if replayed != engine_counts:  # the probe's premise: SUMO did the engine's run again
        raise SystemExit(f"the replay drove another run than the engine's: {replayed} "
                         f"against {engine_counts}")
    return times[1:]  # the engine's first step is its _start's, not timed there either


def child(args) -> None:
    work = Path(args.work)
    work.mkdir(parents=True, exist_ok=True)
    cfg, run_dir = _corridor(work, args.duration)
    if args.child.startswith("bare"):
        times = _child_bare(args.child, cfg, args)
    elif args.child == "replay":
        times = _child_replay(args)
    else:
        times = _child_engine(args.child, cfg, run_dir, args)
    print(json.dumps({"step_s": sum(times), "median_us": statistics.median(times) * 1e6,
                      "steps": len(times)}))


def run(probe: str, args) -> dict:
    cmd = [sys.executable, __file__, "--child", probe, "--work", args.work, "--duration",
           str(args.duration), "--numpy-calls", str(args.numpy_calls), "--calls", args.calls]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode != 0:
        raise SystemExit(f"{probe} failed:\n{proc.stderr[-3000:]}")
    return json.loads(proc.stdout.strip().splitlines()[-1])


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--duration", type=float, default=300.0)
    ap.add_argument("--rounds", type=int, default=4)
    ap.add_argument("--probes", default=",".join(PROBES))
    ap.add_argument("--numpy-calls", type=int, default=17)
    ap.add_argument("--work", default=None, help="corridor files (default: a temp folder)")
    ap.add_argument("--calls", default=None, help=argparse.SUPPRESS)
    ap.add_argument("--child", default=None, help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if args.child is not None:
        return child(args)
    probes = [p for p in args.probes.split(",") if p]
    unknown = sorted(set(probes) - set(PROBES))
    if unknown or "bare" not in probes:
        ap.error(f"--probes: {', '.join(unknown) or 'bare is missing'} (probes: "
                 f"{', '.join(PROBES)}; bare is the reference)")
    with tempfile.TemporaryDirectory(prefix="probe-sumo-step-") as tmp:
        args.work = args.work or tmp
        args.calls = os.path.join(tmp, "calls.pickle")
        if "replay" in probes:
            run("record", args)
        load = [os.getloadavg()[0]]
        results: dict[str, list[dict]] = {p: [] for p in probes}
        for r in range(args.rounds):
            for probe in probes:
                results[probe].append(run(probe, args))
            print(f"round {r + 1}: " + ", ".join(f"{p} {results[p][-1]['step_s']:.3f}"
                                                  for p in probes), flush=True)
        load.append(os.getloadavg()[0])
    bare = [x["step_s"] for x in results["bare"]]
    print(f"\nsimulationStep CPU, s ({args.rounds} rounds, {results['bare'][0]['steps']} steps "
          f"of 0.1 s; load {load[0]:.1f} -> {load[1]:.1f})")
    print(f"{'probe':14s} {'min':>7s} {'median':>7s} {'x bare (min)':>13s} "
          f"{'x bare (median)':>16s} {'median step us':>15s}")
    for probe in probes:
        s = [x["step_s"] for x in results[probe]]
        us = statistics.median(x["median_us"] for x in results[probe])
        print(f"{probe:14s} {min(s):7.3f} {statistics.median(s):7.3f} {min(s) / min(bare):13.3f} "
              f"{statistics.median(s) / statistics.median(bare):16.3f} {us:15.0f}")


if __name__ == "__main__":
    main()
