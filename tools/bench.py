"""Benchmark: the engine against SUMO's native CACC, the coupling cost, the integrator.

For each corridor size (K chained platoons of 10 on the CAV lane behind one profile-driven
vehicle 0, so 10 K CAVs and 10 K + 1 SUMO vehicles) it times, in this one process, run
after run and interleaved (round r runs every mode once before round r + 1 starts), the
same vehicles over the same simulated time:

  a         SUMO alone, every vehicle a native carFollowModel="CACC" vType (the floor)
  b-hybrid  the engine, hybrid system (also b-ctg, b-cs: the other two systems)
  c         the engine's SUMO I/O alone (RunOptions(io_only=True)): sense odometer and
            speed, setSpeed, step, collisions and arrivals, no control law (the coupling)
  d         the reference integrator (core.integrator.integrate), same platoons
  e         core.loop.ControlLoop.step alone on fixed arrays: the reference integrator's loop,
            not the engine's (the engine runs the fleet; tools/bench_fleet_step.py times
            Fleet.step alone)

The time is that of the step loop only (SUMO start-up, route parsing and file writing
excluded; they are reported separately as total_s): microseconds per vehicle-step =
loop seconds / (steps x SUMO vehicles), by two clocks: process CPU time (libsumo runs in
this process; on a shared machine the figure to read) and wall time. Peak memory per run is the process's VmHWM after
resetting it (/proc/self/clear_refs) just before the run; ru_maxrss, which never goes
down, is reported once for the whole process. A separate probe runs the engine under
tracemalloc to show whether Python memory grows with the number of steps.

Further parts: the sensing patterns libsumo offers (getters, SWIG built-ins, subscriptions,
a lane context subscription; sumo/fast_io.py), and the Python lines executed per step at
two sizes (sys.settrace), which shows whether anything loops over vehicles in Python.

Every engine run switches off FCD, detectors and the engine log (the floor writes nothing
either); the post-processing part then runs one 1,000-CAV, 600 s engine run with FCD
Parquet and times reading it and computing every measure.

The corridor is a straight 3-lane edge generated with netconvert into the cache folder,
long enough for each size at the chosen speed (8 km is too short for 500 platoons:
at 20 m/s a hybrid platoon of 10 spans about 150 m, 500 of them about 75 km).

    python tools/bench.py                 # full: 10, 100, 1000, 5000 CAVs, 5 rounds
    python tools/bench.py --quick         # 20 CAVs, 2 rounds, small post-processing: < 1 min
    python tools/bench.py --sizes 1,100 --repeats 3 --modes a,b-hybrid,c
Writes BENCH.json and BENCH.md into --out (default bench_results/).
"""

from __future__ import annotations

import argparse
import gc
import json
import math
import os
import platform
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
import tracemalloc
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from sumo_platoon.atomic import write_text_atomic  # noqa: E402
from sumo_platoon.core.integrator import integrate  # noqa: E402
from sumo_platoon.core.loop import ControlLoop  # noqa: E402
from sumo_platoon.core.profiles import ConstantSpeed  # noqa: E402
from sumo_platoon.core.topology import build_topology  # noqa: E402
from sumo_platoon.presets import preset  # noqa: E402
from sumo_platoon.run_files import RunFiles  # noqa: E402
from sumo_platoon.scenario.model import (  # noqa: E402
    DetectorSpec,
    LeaderSpec,
    OutputSpec,
    PlatoonSpec,
    Scenario,
)
from sumo_platoon.scenario.network_info import read_network  # noqa: E402
from sumo_platoon.sumo import outputs_setup as setup  # noqa: E402
from sumo_platoon.sumo.adapter import SumoAdapter, sumo_version  # noqa: E402
from sumo_platoon.sumo.engine import Engine, RunOptions, StepObserver  # noqa: E402
from sumo_platoon.sumo.fast_io import SENSE_PATTERNS, SensingAdapter  # noqa: E402
from sumo_platoon.sumo.options import plan_sumo_run  # noqa: E402

ADAPTER_PATTERN = "builtins-map"  # what SumoAdapter.sense does

PLATOON_SIZE = 10
STEP_S = 0.1
SYSTEM_PRESETS = {"hybrid": "hybrid-5.2", "ctg": "ctg-r2-5.2", "cs": "cs-5.2"}
ALL_MODES = ("a", "b-hybrid", "b-ctg", "b-cs", "c", "d", "e")
MODE_LABELS = {
    "a": "SUMO native CACC",
    "b-hybrid": "engine, hybrid",
    "b-ctg": "engine, CTG (r = 2)",
    "b-cs": "engine, CS",
    "c": "engine SUMO I/O only",
    "d": "reference integrator",
    "e": "ControlLoop.step alone (the integrator's loop)",
}
LANE_SPEED_MPS = 40.0
START_MARGIN_M = 100.0
END_MARGIN_M = 500.0
# SUMO's CACC keeps minGap + tau v to its leader; started there it cruises without a
# transient (at the engine's tighter CS gaps it would brake hard in its first step)
CACC_LENGTH_M, CACC_MIN_GAP_M, CACC_TAU_S = 5.0, 2.0, 0.6
CACC_VTYPE = (
    f'    <vType id="cacc" vClass="custom1" carFollowModel="CACC" length="{CACC_LENGTH_M}" '
    f'minGap="{CACC_MIN_GAP_M}" tau="{CACC_TAU_S}" maxSpeed="60" speedFactor="1" speedDev="0"/>'
)


def cacc_positions_m(front_m: float, n_vehicles: int, speed_mps: float) -> np.ndarray:
    spacing = CACC_LENGTH_M + CACC_MIN_GAP_M + CACC_TAU_S * speed_mps
    return front_m - spacing * np.arange(n_vehicles)


def log(msg: str) -> None:
    sys.stderr.write(f"[bench {time.strftime('%H:%M:%S')}] {msg}\n")
    sys.stderr.flush()


# -- memory ------------------------------------------------------------------------------
def _status_kb(field: str) -> float:
    try:
        for line in Path("/proc/self/status").read_text().splitlines():
            if line.startswith(field + ":"):
                return float(line.split()[1])
    except OSError:
        pass
    return math.nan


def reset_peak_rss() -> bool:
    """Reset the kernel's peak-RSS mark (VmHWM) of this process; False where unsupported."""
    try:
        Path("/proc/self/clear_refs").write_text("5")
        return True
    except OSError:
        return False


def rss_mb() -> float:
    return _status_kb("VmRSS") / 1024.0


def peak_rss_mb() -> float:
    return _status_kb("VmHWM") / 1024.0


# -- corridors ---------------------------------------------------------------------------
def corridor_network(length_m: float, cache_dir: Path) -> Path:
    """A straight 3-lane corridor of ``length_m`` (lane 0 custom1 only), built once."""
    length_m = float(math.ceil(length_m / 1000.0) * 1000.0)
    out = cache_dir / f"bench_corridor_{int(length_m)}m.net.xml"
    if out.exists():
        return out
    cache_dir.mkdir(parents=True, exist_ok=True)
    work = Path(tempfile.mkdtemp(dir=cache_dir))
    (work / "c.nod.xml").write_text(
        f'<nodes><node id="start" x="0" y="0" type="priority"/>'
        f'<node id="end" x="{length_m:.2f}" y="0" type="priority"/></nodes>\n')
    (work / "c.edg.xml").write_text(
        f'<edges><edge id="corridor" from="start" to="end" priority="10" numLanes="3" '
        f'speed="{LANE_SPEED_MPS:.2f}"><lane index="0" allow="custom1"/>'
        f'<lane index="1" disallow="custom1"/><lane index="2" disallow="custom1"/></edge></edges>\n')
    netconvert = shutil.which("netconvert")
    if netconvert is None:
        import sumolib

        netconvert = sumolib.checkBinary("netconvert")
    tmp_out = work / "net.xml"
    subprocess.run(
        [netconvert, "-n", "c.nod.xml", "-e", "c.edg.xml", "--no-internal-links",
         "--no-turnarounds", "--offset.disable-normalization", "-o", tmp_out.name],
        cwd=work, check=True, capture_output=True)
    os.replace(tmp_out, out)
    shutil.rmtree(work, ignore_errors=True)
    return out


def platoon_extent_m(n_platoons: int, system: str, speed_mps: float) -> float:
    topo = build_topology([preset(SYSTEM_PRESETS[system], PLATOON_SIZE)] * n_platoons)
    pos = topo.equilibrium_positions_m(0.0, speed_mps)
    return float(-pos.min() + topo.length_m.max())


@dataclass(frozen=True)
class Size:
    n_platoons: int
    steps: int
    speed_mps: float
    start_position_m: float
    network: Path

    @property
    def n_cavs(self) -> int:
        return self.n_platoons * PLATOON_SIZE

    @property
    def n_vehicles(self) -> int:
        return self.n_cavs + 1

    @property
    def duration_s(self) -> float:
        return self.steps * STEP_S


def plan_size(n_platoons: int, steps: int, speed_mps: float, cache_dir: Path) -> Size:
    extent = max(platoon_extent_m(n_platoons, s, speed_mps) for s in SYSTEM_PRESETS)
    n = n_platoons * PLATOON_SIZE + 1
    extent = max(extent, float(-cacc_positions_m(0.0, n, speed_mps).min()) + CACC_LENGTH_M)
    start = math.ceil(extent + START_MARGIN_M)
    length = start + speed_mps * steps * STEP_S + END_MARGIN_M
    return Size(n_platoons, steps, speed_mps, float(start), corridor_network(length, cache_dir))


def scenario_for(size: Size, system: str, fcd: bool = False, engine_log: bool = False) -> Scenario:
    params = preset(SYSTEM_PRESETS[system], PLATOON_SIZE)
    return Scenario(
        name=f"bench-{system}-{size.n_cavs}",
        source=None,
        network=size.network,
        platoons=tuple(PlatoonSpec(params, SYSTEM_PRESETS[system]) for _ in range(size.n_platoons)),
        chained=True,
        leader=LeaderSpec(kind="profile", profile={"name": "constant", "speed": size.speed_mps}),
        step_s=STEP_S,
        duration_s=size.duration_s,
        start_position_m=size.start_position_m,
        detectors=DetectorSpec(positions_m=()),
        outputs=OutputSpec(fcd=fcd, fcd_format="parquet", engine_log=engine_log),
    )


# -- the modes ---------------------------------------------------------------------------
class LoopTimer(StepObserver):
    """Times the engine's step loop through its public hooks (start-up, SUMO's close,
    outputs and manifest excluded): from ``started`` to ``stopped``. The first loop step,
    which takes over every vehicle present at the start (admission, formation, the role
    layouts), is timed on its own as the take-over: f9a961b did that work before its
    loop, and it is a one-off, not a cost per step."""

    loop_s = math.nan
    loop_cpu_s = math.nan
    takeover_s = math.nan
    takeover_cpu_s = math.nan

    def started(self, engine, state):
        self._t0, self._c0 = time.perf_counter(), time.process_time()

    def stepped(self, engine, state, step):
        if step == 0:
            self.takeover_s = time.perf_counter() - self._t0
            self.takeover_cpu_s = time.process_time() - self._c0
            self._t0, self._c0 = time.perf_counter(), time.process_time()

    def stopped(self, engine, state):
        self.loop_s = time.perf_counter() - self._t0
        self.loop_cpu_s = time.process_time() - self._c0
        self.steps_timed = max(state.steps_done - 1, 1)  # the steps after the take-over


class LineTracer(StepObserver):
    """Counts the Python lines the step loop executes (sys.settrace between the hooks)."""

    counter: _LineCounter | None = None

    def started(self, engine, state):
        self.counter = _LineCounter()
        sys.settrace(self.counter)

    def stopped(self, engine, state):
        sys.settrace(None)


def _timed_engine(scenario, run_dir: Path, options: RunOptions) -> tuple[Engine, LoopTimer]:
    timer = LoopTimer()
    return Engine(scenario, run_dir, options, observers=[timer]), timer


def run_engine(size: Size, system: str, work: Path, io_only=False) -> dict:
    run_dir = Path(tempfile.mkdtemp(dir=work, prefix="run-"))
    eng, timer = _timed_engine(scenario_for(size, system), run_dir,
                               RunOptions(compute_moe=False, io_only=io_only))
    t0 = time.perf_counter()
    result = eng.run()
    total = time.perf_counter() - t0
    if not result.ok:
        raise RuntimeError(f"engine run failed: {result.manifest.get('reason')}")
    if result.manifest.get("n_collisions"):
        raise RuntimeError(f"engine run had {result.manifest['n_collisions']} collisions")
    shutil.rmtree(run_dir, ignore_errors=True)
    # the engine's own wall-clock split of its loop, when it reports one
    stages = result.manifest.get("timing_us_per_vehicle_step") or {}
    # the steady loop, scaled to the size's steps so every mode shares one denominator
    scale = size.steps / timer.steps_timed
    return {"loop_s": timer.loop_s * scale, "loop_cpu_s": timer.loop_cpu_s * scale,
            "total_s": total, "takeover_s": timer.takeover_s,
            "takeover_cpu_s": timer.takeover_cpu_s,
            "stages_us": {k: float(v) for k, v in stages.items()}}


def run_native(size: Size, work: Path) -> dict:
    """SUMO with every vehicle a native CACC at its own equilibrium: SUMO's own control."""
    sc = scenario_for(size, "hybrid")
    net = read_network(sc.network, sc.route_edges)
    topo = build_topology([p.params for p in sc.platoons])
    pos = cacc_positions_m(sc.start_position_m, topo.n_vehicles, size.speed_mps)
    deps = [setup.Departure(vid, "cacc", float(pos[k]), size.speed_mps)
            for k, vid in enumerate(topo.vehicle_ids)]
    run_dir = Path(tempfile.mkdtemp(dir=work, prefix="native-"))
    files = RunFiles(run_dir)
    files.prepare()
    # vehicle 0 cruises: a CACC with no leader keeps its desired speed, here the profile's
    leader_type = CACC_VTYPE.replace('id="cacc"', 'id="cacc_leader"').replace(
        'maxSpeed="60"', f'maxSpeed="{size.speed_mps!r}"')
    deps[0] = replace(deps[0], vtype="cacc_leader")
    routes = files.staged("routes.rou.xml")
    write_text_atomic(routes, setup.routes_xml(sc, net, deps, [CACC_VTYPE, leader_type]),
                      make_parent=False)
    command = plan_sumo_run(sc, files, routes, None).command
    ad = SumoAdapter()
    t_start = time.perf_counter()
    ad.start(command, STEP_S)
    try:
        ad.step()  # t = 0: insertion, as in the engine
        present = len(ad.vehicle_ids())
        if present != size.n_vehicles:
            raise RuntimeError(f"native run inserted {present} of {size.n_vehicles} vehicles")
        step = ad.step
        t0, c0 = time.perf_counter(), time.process_time()
        for _ in range(size.steps):
            step()
        loop_s = time.perf_counter() - t0
        loop_cpu_s = time.process_time() - c0
        left = len(ad.vehicle_ids())
    finally:
        ad.close()
    total = time.perf_counter() - t_start
    shutil.rmtree(run_dir, ignore_errors=True)
    if left != size.n_vehicles:
        raise RuntimeError(f"native run lost vehicles: {left} of {size.n_vehicles} remain")
    return {"loop_s": loop_s, "loop_cpu_s": loop_cpu_s, "total_s": total}


def run_integrator(size: Size) -> dict:
    topo = build_topology([preset(SYSTEM_PRESETS["hybrid"], PLATOON_SIZE)] * size.n_platoons)
    t0, c0 = time.perf_counter(), time.process_time()
    integrate(topo, ConstantSpeed(speed=size.speed_mps), size.duration_s, STEP_S)
    loop_s = time.perf_counter() - t0
    return {"loop_s": loop_s, "loop_cpu_s": time.process_time() - c0, "total_s": loop_s}


def run_loop_only(size: Size) -> dict:
    topo = build_topology([preset(SYSTEM_PRESETS["hybrid"], PLATOON_SIZE)] * size.n_platoons)
    loop = ControlLoop(topo, STEP_S)
    pos = topo.equilibrium_positions_m(size.start_position_m, size.speed_mps)
    speed = np.full(topo.n_vehicles, size.speed_mps)
    loop.start(pos, speed)
    step = loop.step
    t0, c0 = time.perf_counter(), time.process_time()
    for _ in range(size.steps + 1):
        step(pos, speed)
    loop_s = time.perf_counter() - t0
    return {"loop_s": loop_s, "loop_cpu_s": time.process_time() - c0, "total_s": loop_s}


def run_mode(mode: str, size: Size, work: Path) -> dict:
    if mode == "a":
        return run_native(size, work)
    if mode in ("b-hybrid", "b-ctg", "b-cs"):
        return run_engine(size, mode[2:], work)
    if mode == "c":
        return run_engine(size, "hybrid", work, io_only=True)
    if mode == "d":
        return run_integrator(size)
    if mode == "e":
        return run_loop_only(size)
    raise ValueError(f"unknown mode {mode!r}; known: {', '.join(ALL_MODES)}")


def spread(values: list[float]) -> dict:
    return {"min": min(values), "median": statistics.median(values), "max": max(values),
            "runs": values}


def bench_size(size: Size, modes: list[str], repeats: int, work: Path) -> dict:
    runs: dict[str, list[dict]] = {m: [] for m in modes}
    for r in range(repeats):
        order = modes if r % 2 == 0 else list(reversed(modes))  # no mode always goes first
        for mode in order:
            gc.collect()
            base = rss_mb()
            reset_peak_rss()
            rec = run_mode(mode, size, work)
            rec["peak_rss_mb"] = peak_rss_mb()
            rec["base_rss_mb"] = base
            rec["us_per_vehicle_step"] = 1e6 * rec["loop_s"] / (size.steps * size.n_vehicles)
            rec["cpu_us_per_vehicle_step"] = 1e6 * rec["loop_cpu_s"] / (size.steps * size.n_vehicles)
            rec["load_1min"] = os.getloadavg()[0]
            runs[mode].append(rec)
            log(f"{size.n_cavs:>5} CAVs round {r + 1}/{repeats} {mode:9s} "
                f"{rec['us_per_vehicle_step']:7.3f} us/veh-step wall, "
                f"{rec['cpu_us_per_vehicle_step']:7.3f} cpu, peak {rec['peak_rss_mb']:.0f} MB, "
                f"load {rec['load_1min']:.1f}"
                + (f", take-over {1e3 * rec['takeover_cpu_s']:.1f} ms cpu"
                   if "takeover_cpu_s" in rec else ""))
    out = {}
    for mode, recs in runs.items():
        out[mode] = {
            "label": MODE_LABELS[mode],
            "us_per_vehicle_step": spread([x["us_per_vehicle_step"] for x in recs]),
            "cpu_us_per_vehicle_step": spread([x["cpu_us_per_vehicle_step"] for x in recs]),
            "loop_s": spread([x["loop_s"] for x in recs]),
            "loop_cpu_s": spread([x["loop_cpu_s"] for x in recs]),
            "total_s": spread([x["total_s"] for x in recs]),
            "peak_rss_mb": spread([x["peak_rss_mb"] for x in recs]),
            "base_rss_mb": spread([x["base_rss_mb"] for x in recs]),
            "load_1min": [x["load_1min"] for x in recs],
        }
        if all("takeover_cpu_s" in x for x in recs):  # engine modes: the first loop step
            out[mode]["takeover_cpu_s"] = spread([x["takeover_cpu_s"] for x in recs])
        stages = [x["stages_us"] for x in recs if x.get("stages_us")]
        if stages:  # the engine's split of its loop (wall clock), median over rounds
            out[mode]["engine_stages_us_per_vehicle_step"] = {
                k: statistics.median(st[k] for st in stages) for k in stages[0]}
    return out


RATIO_DEFS = {  # name: (numerator mode, denominator mode, kind)
    "b_over_a": ("b-hybrid", "a", "ratio"),
    "b_ctg_over_a": ("b-ctg", "a", "ratio"),
    "b_cs_over_a": ("b-cs", "a", "ratio"),
    "c_over_a": ("c", "a", "ratio"),
    "law_share_b_minus_c_over_b": ("b-hybrid", "c", "share"),
    "b_over_d": ("b-hybrid", "d", "ratio"),
    "e_over_b": ("e", "b-hybrid", "ratio"),
}
CLOCKS = {"cpu": "cpu_us_per_vehicle_step", "wall": "us_per_vehicle_step"}


def _ratio(x: float, y: float, kind: str) -> float:
    return (x - y) / x if kind == "share" else x / y


def ratios(modes: dict) -> dict:
    """Per clock (process CPU time, wall time): ratios of the medians, of the minima (the
    least disturbed runs) and "paired", the median over rounds of the ratio within a
    round (the two runs of a round are close in time, so slow drifts of the machine's
    load cancel)."""
    out: dict = {}
    for clock, key in CLOCKS.items():
        out[clock] = {stat: {} for stat in ("median", "min", "paired")}
        for name, (num, den, kind) in RATIO_DEFS.items():
            if num not in modes or den not in modes:
                for stat in out[clock]:
                    out[clock][stat][name] = None
                continue
            x, y = modes[num][key], modes[den][key]
            out[clock]["median"][name] = _ratio(x["median"], y["median"], kind)
            out[clock]["min"][name] = _ratio(x["min"], y["min"], kind)
            per_round = [_ratio(p, q, kind) for p, q in zip(x["runs"], y["runs"], strict=True)]
            out[clock]["paired"][name] = statistics.median(per_round)
    return out


# -- sensing patterns --------------------------------------------------------------------
def bench_sensing(size: Size, steps: int, repeats: int, work: Path,
                  patterns: tuple[str, ...] = SENSE_PATTERNS) -> dict:
    """Per pattern, one SUMO run of ``steps`` steps: sense, setSpeed and step, each timed."""
    sc = scenario_for(size, "hybrid")
    net = read_network(sc.network, sc.route_edges)
    lanes = [f"{e}_{sc.cav_lane_index}" for e in net.edge_ids]
    topo = build_topology([p.params for p in sc.platoons])
    pos = topo.equilibrium_positions_m(sc.start_position_m, size.speed_mps)
    result: dict[str, dict] = {}
    samples: dict[str, dict[str, list]] = {
        p: {"sense": [], "set": [], "step": [], "wall": []} for p in patterns}
    failed: dict[str, str] = {}
    for r in range(repeats):
        for pattern in patterns if r % 2 == 0 else tuple(reversed(patterns)):
            if pattern in failed:
                continue
            run_dir = Path(tempfile.mkdtemp(dir=work, prefix="sense-"))
            files = RunFiles(run_dir)
            files.prepare()
            factor = 1.0
            vt = setup.cav_vtype("cav", 5.0, factor, False)
            deps = [setup.Departure(vid, "cav", float(pos[k]), size.speed_mps)
                    for k, vid in enumerate(topo.vehicle_ids)]
            routes = files.staged("routes.rou.xml")
            write_text_atomic(routes, setup.routes_xml(sc, net, deps, [vt]), make_parent=False)
            ad = SensingAdapter()
            ad.start(plan_sumo_run(sc, files, routes, None).command, STEP_S)
            try:
                ad.step()
                ids = list(topo.vehicle_ids)
                ad.take_control(ids)
                sense = ad.sense_pattern(pattern, ids, lanes)
                ad.step()  # subscriptions are filled by a step
                try:
                    sense(np.zeros(len(ids)), np.zeros(len(ids)))
                except KeyError as exc:  # a pattern that misses vehicles is reported, not timed
                    failed[pattern] = f"vehicle {exc.args[0]} missing from the results"
                    continue
                od, sp = np.zeros(len(ids)), np.zeros(len(ids))
                target = np.full(len(ids), size.speed_mps)
                t_sense = t_set = t_step = 0.0
                clock = time.process_time  # CPU time: the shared machine's load stays out
                w0 = time.perf_counter()
                for _ in range(steps):
                    t0 = clock()
                    sense(od, sp)
                    t1 = clock()
                    ad.set_speeds(ids, target)
                    t2 = clock()
                    ad.step()
                    t3 = clock()
                    t_sense += t1 - t0
                    t_set += t2 - t1
                    t_step += t3 - t2
                wall = time.perf_counter() - w0
                if not np.allclose(sp, size.speed_mps):
                    raise RuntimeError(f"pattern {pattern} read wrong speeds")
            finally:
                ad.close()
                shutil.rmtree(run_dir, ignore_errors=True)
            scale = 1e6 / (steps * len(ids))
            for key, val in (("sense", t_sense), ("set", t_set), ("step", t_step), ("wall", wall)):
                samples[pattern][key].append(val * scale)
    for pattern, s in samples.items():
        if pattern in failed:
            result[pattern] = {"error": failed[pattern]}
            continue
        total = [a + b + c for a, b, c in zip(s["sense"], s["set"], s["step"], strict=True)]
        result[pattern] = {k: spread(v) for k, v in s.items()} | {"total": spread(total)}
    return {"vehicles": size.n_vehicles, "steps": steps, "us_per_vehicle_step": result,
            "note": "process CPU time per part; wall = wall-clock time of the whole loop. set = "
                    "setSpeed through FastSumoAdapter (map) in every pattern; the pattern "
                    "changes sense, and through subscriptions also step"}


# -- memory growth -----------------------------------------------------------------------
def bench_memory(size: Size, work: Path, fcd: bool) -> dict:
    """The engine under tracemalloc: traced Python memory and RSS sampled every 50 steps."""
    # preallocated, so that the probe's own bookkeeping does not show up as growth
    samples = np.full((size.steps // 50 + 2, 3), np.nan)
    count = [0]

    def progress(k, n):
        cur, _ = tracemalloc.get_traced_memory()
        samples[count[0]] = (k, cur / 1e6, rss_mb())
        count[0] += 1

    run_dir = Path(tempfile.mkdtemp(dir=work, prefix="mem-"))
    gc.collect()
    tracemalloc.start()
    try:
        eng, _ = _timed_engine(scenario_for(size, "hybrid", fcd=fcd), run_dir,
                               RunOptions(compute_moe=False, progress=progress))
        result = eng.run()
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    shutil.rmtree(run_dir, ignore_errors=True)
    if not result.ok:
        raise RuntimeError(f"memory probe failed: {result.manifest.get('reason')}")
    k, traced, rss = samples[: count[0]].T
    half = k >= k.max() / 4  # skip the first quarter: caches and the first log chunk fill

    def slope(y):
        return float(np.polyfit(k[half], y[half], 1)[0]) * 1000.0 if half.sum() >= 2 else math.nan

    topo = build_topology([preset(SYSTEM_PRESETS["hybrid"], PLATOON_SIZE)] * size.n_platoons)
    hist = ControlLoop(topo, STEP_S).history
    return {
        "vehicles": size.n_vehicles, "steps": size.steps, "fcd_parquet": fcd,
        # the ring buffer's length is set by the longest delay, not by the run
        "history_rows": hist.capacity, "longest_delay_s": topo.max_delay_s,
        "history_mb": 3 * hist.capacity * topo.n_vehicles * 8 / 1e6,
        "tracemalloc_peak_mb": peak / 1e6,
        "traced_mb_first_last": [float(traced[0]), float(traced[-1])],
        "traced_growth_kb_per_1000_steps": slope(traced) * 1000.0,
        "rss_mb_first_last": [float(rss[0]), float(rss[-1])],
        "rss_growth_mb_per_1000_steps": slope(rss),
        "note": "slopes fitted over the last three quarters of the run; tracemalloc sees "
                "Python allocations only, RSS also SUMO's",
    }


# -- Python loops over vehicles ----------------------------------------------------------
class _LineCounter:
    """sys.settrace hook counting executed Python lines (list comprehensions included)."""

    def __init__(self):
        self.lines = 0

    def __call__(self, frame, event, arg):
        if event == "line":
            self.lines += 1
        return self


def bench_python_loops(sizes_k: tuple[int, ...], steps: int, speed_mps: float, cache: Path,
                       work: Path) -> dict:
    """Python lines executed per step by ControlLoop.step and by the engine's step loop, at
    two corridor sizes. A Python loop over vehicles (a for loop, a list comprehension)
    executes lines in proportion to the vehicles; C-level loops (numpy, map over SWIG
    built-ins) execute none. Equal counts at both sizes: no Python loop over vehicles."""
    out: dict = {"steps": steps, "by_vehicles": {}}
    for k in sizes_k:
        size = plan_size(k, steps, speed_mps, cache)
        topo = build_topology([preset(SYSTEM_PRESETS["hybrid"], PLATOON_SIZE)] * k)
        loop = ControlLoop(topo, STEP_S)
        pos = topo.equilibrium_positions_m(size.start_position_m, speed_mps)
        speed = np.full(topo.n_vehicles, speed_mps)
        loop.start(pos, speed)
        counter = _LineCounter()
        sys.settrace(counter)
        try:
            for _ in range(steps):
                loop.step(pos, speed)
        finally:
            sys.settrace(None)
        engine_lines = []
        for n_steps in (steps, 2 * steps):  # the difference drops the loop's one-off set-up
            run_dir = Path(tempfile.mkdtemp(dir=work, prefix="lines-"))
            tracer = LineTracer()
            eng = Engine(replace(scenario_for(size, "hybrid"), duration_s=n_steps * STEP_S),
                         run_dir, RunOptions(compute_moe=False), observers=[tracer])
            if not eng.run().ok:
                raise RuntimeError("traced engine run failed")
            shutil.rmtree(run_dir, ignore_errors=True)
            engine_lines.append(tracer.counter.lines)
        out["by_vehicles"][str(size.n_vehicles)] = {
            "control_loop_lines_per_step": counter.lines / steps,
            "engine_loop_lines_per_step": (engine_lines[1] - engine_lines[0]) / steps,
            "engine_loop_setup_lines": 2 * engine_lines[0] - engine_lines[1],
        }
    counts = list(out["by_vehicles"].values())
    out["law_lines_independent_of_vehicles"] = len(
        {c["control_loop_lines_per_step"] for c in counts}) == 1
    out["engine_lines_independent_of_vehicles"] = len(
        {c["engine_loop_lines_per_step"] for c in counts}) == 1
    return out


# -- post-processing ---------------------------------------------------------------------
def bench_postprocessing(n_platoons: int, duration_s: float, speed_mps: float, cache: Path,
                         work: Path) -> dict:
    steps = int(round(duration_s / STEP_S))
    size = plan_size(n_platoons, steps, speed_mps, cache)
    run_dir = work / f"post-{size.n_cavs}"
    shutil.rmtree(run_dir, ignore_errors=True)
    sc = scenario_for(size, "hybrid", fcd=True, engine_log=False)
    sc = replace(sc, detectors=DetectorSpec(positions_m=(size.start_position_m + 0.5 * speed_mps * duration_s,)))
    eng, timer = _timed_engine(sc, run_dir, RunOptions(compute_moe=False))
    gc.collect()
    reset_peak_rss()
    base = rss_mb()
    t0 = time.perf_counter()
    res = eng.run()
    run_s = time.perf_counter() - t0
    run_peak = peak_rss_mb()
    if not res.ok:
        raise RuntimeError(f"post-processing run failed: {res.manifest.get('reason')}")
    from sumo_platoon.outputs.fcd import find_fcd, read_fcd

    fcd_path = find_fcd(run_dir)
    gc.collect()
    reset_peak_rss()
    read_base = rss_mb()
    t0 = time.perf_counter()
    frame = read_fcd(fcd_path)
    read_s = time.perf_counter() - t0
    rows = len(frame)
    frame_mb = float(frame.memory_usage(deep=True).sum()) / 1e6
    del frame
    read_peak = peak_rss_mb()
    out = {
        "cavs": size.n_cavs, "simulated_s": duration_s, "fcd_rows": rows,
        "fcd_mb": fcd_path.stat().st_size / 1e6, "engine_run_s": run_s,
        "engine_loop_s": timer.loop_s, "read_fcd_s": read_s,
        "engine_run_rss_mb_before_peak": [base, run_peak],
        "read_fcd_rss_mb_before_peak": [read_base, read_peak],
        "fcd_frame_mb": frame_mb,
    }
    try:
        from sumo_platoon.measures.run import moe_for_run
    except ImportError as exc:
        out["moe_error"] = f"measures not available: {exc}"
        return out
    gc.collect()
    reset_peak_rss()
    moe_base = rss_mb()
    t0 = time.perf_counter()
    try:
        table = moe_for_run(run_dir)
        out["moe_rows"] = len(table)
    except Exception as exc:  # noqa: BLE001 - report, do not hide the timings we have
        out["moe_error"] = f"{type(exc).__name__}: {exc}"
    out["read_and_moe_s"] = time.perf_counter() - t0  # moe_for_run reads the FCD itself
    out["moe_rss_mb_before_peak"] = [moe_base, peak_rss_mb()]
    shutil.rmtree(run_dir, ignore_errors=True)
    return out


# -- report ------------------------------------------------------------------------------
TARGETS = {
    "b_over_a_at_1000": "(b)/(a) <= 4 at 1,000 CAVs (aim 3)",
    "law_share_at_1000": "(b-c)/b <= 10% at 1,000 CAVs",
    "flat_100_to_5000": "cost per vehicle-step of (b) flat within 20% from 100 to 5,000 CAVs",
    "integrator_20x_at_1000": "integrator >= 20x faster than (b) at 1,000 CAVs",
}


def evaluate_targets(sizes: list[dict]) -> dict:
    by_cavs = {s["cavs"]: s for s in sizes}
    out: dict[str, dict] = {}
    s1000 = by_cavs.get(1000)
    if s1000:
        rm = s1000["ratios"]["cpu"]["median"]
        if rm["b_over_a"] is not None:
            out["b_over_a_at_1000"] = {"value": rm["b_over_a"], "met": rm["b_over_a"] <= 4}
        if rm["law_share_b_minus_c_over_b"] is not None:
            v = rm["law_share_b_minus_c_over_b"]
            out["law_share_at_1000"] = {"value": v, "met": v <= 0.10}
        if rm["b_over_d"] is not None:
            out["integrator_20x_at_1000"] = {"value": rm["b_over_d"], "met": rm["b_over_d"] >= 20}
    costs = {c: s["modes"]["b-hybrid"]["cpu_us_per_vehicle_step"]["median"]
             for c, s in by_cavs.items() if 100 <= c <= 5000 and "b-hybrid" in s["modes"]}
    if len(costs) >= 2:
        ratio = max(costs.values()) / min(costs.values())
        out["flat_100_to_5000"] = {"value": ratio, "met": ratio <= 1.2, "costs": costs}
    for key, text in TARGETS.items():
        out.setdefault(key, {"value": None, "met": None})
        out[key]["target"] = text
    return out


def _fmt(spread_: dict) -> str:
    return f"{spread_['median']:.3f} ({spread_['min']:.3f}–{spread_['max']:.3f})"


def _num(x, pct=False) -> str:
    if x is None:
        return "–"
    return f"{100 * x:.1f}%" if pct else f"{x:.2f}"


def _cost_table(doc: dict, key: str, title: str) -> list[str]:
    sizes = doc["sizes"]
    modes = [m for m in ALL_MODES if any(m in s["modes"] for s in sizes)]
    lines = [f"### {title}: µs per vehicle-step, median (min–max) over "
             f"{doc['meta']['repeats']} interleaved rounds", "",
             "| mode | " + " | ".join(f"{s['cavs']} CAVs ({s['steps']} steps)" for s in sizes) + " |",
             "|---|" + "---:|" * len(sizes)]
    for m in modes:
        cells = [_fmt(s["modes"][m][key]) if m in s["modes"] else "–" for s in sizes]
        lines.append(f"| {m}: {MODE_LABELS[m]} | " + " | ".join(cells) + " |")
    return lines + [""]


RATIO_COLUMNS = (("b/a", "b_over_a", False), ("c/a", "c_over_a", False),
                 ("(b-c)/b", "law_share_b_minus_c_over_b", True),
                 ("b-ctg/a", "b_ctg_over_a", False), ("b-cs/a", "b_cs_over_a", False),
                 ("b/d", "b_over_d", False))


def _ratio_table(doc: dict, clock: str) -> list[str]:
    lines = [f"### Ratios, {clock} time: median of per-round ratios [ratio of minima]", "",
             "| CAVs | " + " | ".join(c[0] for c in RATIO_COLUMNS) + " |",
             "|---:|" + "---:|" * len(RATIO_COLUMNS)]
    for s in doc["sizes"]:
        rp, rn = s["ratios"][clock]["paired"], s["ratios"][clock]["min"]
        cells = [f"{_num(rp[k], pct)} [{_num(rn[k], pct)}]" for _, k, pct in RATIO_COLUMNS]
        lines.append(f"| {s['cavs']} | " + " | ".join(cells) + " |")
    return lines + [""]


def markdown(doc: dict) -> str:
    lines = _cost_table(doc, "cpu_us_per_vehicle_step", "Process CPU time")
    lines += _ratio_table(doc, "cpu")
    lines += _cost_table(doc, "us_per_vehicle_step", "Wall-clock time")
    lines += _ratio_table(doc, "wall")
    lines += ["### Peak resident memory per run (MB, VmHWM reset before each run; max over rounds)", "",
              "| CAVs | " + " | ".join(m for m in ALL_MODES) + " |", "|---:|" + "---:|" * len(ALL_MODES)]
    for s in doc["sizes"]:
        cells = [f"{s['modes'][m]['peak_rss_mb']['max']:.0f}" if m in s["modes"] else "–" for m in ALL_MODES]
        lines.append(f"| {s['cavs']} | " + " | ".join(cells) + " |")
    taken = [(s["cavs"], m, s["modes"][m]["takeover_cpu_s"]) for s in doc["sizes"]
             for m in ALL_MODES if "takeover_cpu_s" in s["modes"].get(m, {})]
    if taken:
        lines += ["", "### The take-over: the engine's first loop step (every vehicle present "
                  "admitted, platoons formed, roles laid out), process CPU ms, median (min–max); "
                  "not in the per-step figures above", "",
                  "| CAVs | mode | take-over (ms) |", "|---:|---|---:|"]
        for cavs, m, t in taken:
            lines.append(f"| {cavs} | {m} | {1e3 * t['median']:.1f} "
                         f"({1e3 * t['min']:.1f}–{1e3 * t['max']:.1f}) |")
    staged = [(s["cavs"], m, s["modes"][m]["engine_stages_us_per_vehicle_step"])
              for s in doc["sizes"] for m in ("b-hybrid", "c")
              if "engine_stages_us_per_vehicle_step" in s["modes"].get(m, {})]
    if staged:
        keys = list(staged[0][2])
        lines += ["", "### The engine's own split of its step loop (wall clock, µs per vehicle-step, median)", "",
                  "| CAVs | mode | " + " | ".join(keys) + " |", "|---:|---|" + "---:|" * len(keys)]
        for cavs, m, st in staged:
            lines.append(f"| {cavs} | {m} | " + " | ".join(f"{st[k]:.3f}" for k in keys) + " |")
    if doc.get("targets"):
        lines += ["", "### Targets (process CPU time, ratios of medians)", "",
                  "| target | measured | met |", "|---|---:|:---:|"]
        for t in doc["targets"].values():
            v = t.get("value")
            met = {True: "yes", False: "**no**", None: "not measured"}[t.get("met")]
            lines.append(f"| {t['target']} | {'–' if v is None else f'{v:.3g}'} | {met} |")
    pl = doc.get("python_loops")
    if pl and "error" not in pl:
        lines += ["", f"### Python lines executed per step (sys.settrace, {pl['steps']} steps)", "",
                  "| vehicles | ControlLoop.step | engine step loop |", "|---:|---:|---:|"]
        for n, c in pl["by_vehicles"].items():
            lines.append(f"| {n} | {c['control_loop_lines_per_step']:.1f} | {c['engine_loop_lines_per_step']:.1f} |")
        lines.append("")
        lines.append("Independent of the number of vehicles: law "
                     f"{'yes' if pl['law_lines_independent_of_vehicles'] else '**no**'}, engine loop "
                     f"{'yes' if pl['engine_lines_independent_of_vehicles'] else '**no**'}.")
    if doc.get("sensing") and "error" not in doc["sensing"]:
        sn = doc["sensing"]
        lines += ["", f"### Sensing patterns ({sn['vehicles']} vehicles, {sn['steps']} steps; "
                      "process CPU µs per vehicle-step, median (min–max))", "",
                  "| pattern | sense | setSpeed | simulationStep | total |", "|---|---:|---:|---:|---:|"]
        for p, v in sn["us_per_vehicle_step"].items():
            if "error" in v:
                lines.append(f"| {p} | failed: {v['error']} | | | |")
                continue
            lines.append(f"| {p} | {_fmt(v['sense'])} | {_fmt(v['set'])} | {_fmt(v['step'])} | {_fmt(v['total'])} |")
    if isinstance(doc.get("sensing_scaling"), list):
        lines += ["", f"### The adapter's coupling ({ADAPTER_PATTERN}) at every size: process CPU "
                      "µs per vehicle-step, median (min–max)", "",
                  "| vehicles | steps | sense (2 getters) | setSpeed | simulationStep | total |",
                  "|---:|---:|---:|---:|---:|---:|"]
        for sn in doc["sensing_scaling"]:
            v = sn["us_per_vehicle_step"][ADAPTER_PATTERN]
            if "error" in v:
                lines.append(f"| {sn['vehicles']} | {sn['steps']} | failed: {v['error']} | | | |")
                continue
            lines.append(f"| {sn['vehicles']} | {sn['steps']} | {_fmt(v['sense'])} | {_fmt(v['set'])} "
                         f"| {_fmt(v['step'])} | {_fmt(v['total'])} |")
    if isinstance(doc.get("memory"), list):
        lines += ["", "### Memory growth with the run (engine, hybrid, under tracemalloc)", "",
                  "| vehicles | steps | FCD | traced growth (kB / 1000 steps) | RSS growth (MB / 1000 steps) | RSS first → last (MB) |",
                  "|---:|---:|:---:|---:|---:|---:|"]
        for m in doc["memory"]:
            a, b = m["rss_mb_first_last"]
            lines.append(f"| {m['vehicles']} | {m['steps']} | {'parquet' if m['fcd_parquet'] else 'off'} | "
                         f"{m['traced_growth_kb_per_1000_steps']:.1f} | {m['rss_growth_mb_per_1000_steps']:.2f} | "
                         f"{a:.0f} → {b:.0f} |")
    if doc.get("postprocessing") and "error" not in doc["postprocessing"]:
        p = doc["postprocessing"]
        lines += ["", "### Post-processing", "",
                  f"{p['cavs']} CAVs, {p['simulated_s']:g} s: FCD Parquet {p['fcd_mb']:.0f} MB, "
                  f"{p['fcd_rows']:,} rows; read_fcd {p['read_fcd_s']:.2f} s; "
                  + (f"read + every measure (moe_for_run) {p['read_and_moe_s']:.2f} s"
                     if "read_and_moe_s" in p and "moe_error" not in p else f"measures: {p.get('moe_error')}")
                  + f"; the engine run itself {p['engine_run_s']:.1f} s.",
                  "",
                  "Peak RSS (MB, before → peak): engine run with FCD "
                  + " → ".join(f"{x:.0f}" for x in p["engine_run_rss_mb_before_peak"])
                  + "; read_fcd " + " → ".join(f"{x:.0f}" for x in p["read_fcd_rss_mb_before_peak"])
                  + f" (the frame itself {p['fcd_frame_mb']:.0f} MB)"
                  + ("; moe_for_run " + " → ".join(f"{x:.0f}" for x in p["moe_rss_mb_before_peak"])
                     if "moe_rss_mb_before_peak" in p else "") + "."]
    m = doc["meta"]
    lines += ["", f"Machine: {m['cpu']} ({m['cpus']} CPUs), Python {m['python']}, SUMO {m['sumo']}, "
                  f"load average {m['load_before']} before / {m['load_after']} after; "
                  f"process ru_maxrss {m['ru_maxrss_mb']:.0f} MB (whole process, monotone)."]
    return "\n".join(lines) + "\n"


def _cpu_name() -> str:
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def parse_args(argv=None) -> argparse.Namespace:
    ap = argparse.ArgumentParser(
        prog="tools/bench.py",
        description=__doc__,
        epilog="Modes: " + "; ".join(f"{k} = {v}" for k, v in MODE_LABELS.items())
               + ". See docs/performance.md.",
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    ap.add_argument("--sizes", default="1,10,100,500",
                    help="numbers of platoons of 10 (default 1,10,100,500: 10 to 5,000 CAVs); "
                         "'none' runs only the other parts")
    ap.add_argument("--repeats", type=int, default=5, help="interleaved rounds (default 5)")
    ap.add_argument("--vehicle-steps", type=float, default=1.5e6,
                    help="vehicle-steps per run; steps = this / vehicles, clamped (default 1.5e6)")
    ap.add_argument("--min-steps", type=int, default=600)
    ap.add_argument("--max-steps", type=int, default=3000)
    ap.add_argument("--speed", type=float, default=20.0, help="cruise speed in m/s (default 20)")
    ap.add_argument("--modes", default=",".join(ALL_MODES), help="comma-separated subset of " + ",".join(ALL_MODES))
    ap.add_argument("--no-sensing", action="store_true", help="skip the sensing-pattern comparison")
    ap.add_argument("--no-loops", action="store_true",
                    help="skip the count of Python lines per step (Python loops over vehicles)")
    ap.add_argument("--sensing-platoons", type=int, default=100)
    ap.add_argument("--no-memory", action="store_true", help="skip the tracemalloc probe")
    ap.add_argument("--memory-platoons", type=int, default=100)
    ap.add_argument("--memory-steps", type=int, default=3000)
    ap.add_argument("--no-post", action="store_true", help="skip the post-processing timing")
    ap.add_argument("--post-platoons", type=int, default=100)
    ap.add_argument("--post-duration", type=float, default=600.0)
    ap.add_argument("--quick", action="store_true",
                    help="CI smoke: 2 platoons, 300 steps, 2 rounds, small probes (< 1 min)")
    ap.add_argument("--out", type=Path, default=ROOT / "bench_results")
    ap.add_argument("--cache", type=Path, default=Path(tempfile.gettempdir()) / "sumo_platoon_bench")
    args = ap.parse_args(argv)
    if args.quick:
        args.sizes, args.repeats = "2", 2
        args.min_steps = args.max_steps = 300
        args.sensing_platoons, args.memory_platoons, args.memory_steps = 2, 2, 400
        args.post_platoons, args.post_duration = 2, 30.0
    return args


def _meta(args, modes, load_before, t_all, argv) -> dict:
    return {
        "date_utc": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
        "cpu": _cpu_name(), "cpus": os.cpu_count(), "python": platform.python_version(),
        "sumo": sumo_version(), "numpy": np.__version__, "repeats": args.repeats,
        "platoon_size": PLATOON_SIZE, "step_s": STEP_S, "speed_mps": args.speed,
        "modes": {m: MODE_LABELS[m] for m in modes},
        "load_before": [round(x, 2) for x in load_before],
        "load_after": [round(x, 2) for x in os.getloadavg()],
        "ru_maxrss_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0,
        "peak_rss_method": "VmHWM after writing 5 to /proc/self/clear_refs before each run",
        "wall_s": time.perf_counter() - t_all,
        "argv": sys.argv[1:] if argv is None else list(argv),
    }


def main(argv=None) -> int:
    args = parse_args(argv)
    modes = [m.strip() for m in args.modes.split(",") if m.strip()]
    bad = [m for m in modes if m not in ALL_MODES]
    if bad:
        sys.stderr.write(f"unknown mode {bad[0]!r}; known: {', '.join(ALL_MODES)}\n")
        return 2
    sizes_k = [] if args.sizes == "none" else [int(x) for x in args.sizes.split(",")]
    args.out.mkdir(parents=True, exist_ok=True)
    work = Path(tempfile.mkdtemp(prefix="bench-work-"))
    load_before = os.getloadavg()
    t_all = time.perf_counter()
    doc: dict = {"sizes": []}

    def write() -> None:  # after every part, so a late failure loses nothing
        doc["meta"] = _meta(args, modes, load_before, t_all, argv)
        doc["targets"] = evaluate_targets(doc["sizes"])
        (args.out / "BENCH.json").write_text(json.dumps(doc, indent=2) + "\n")
        (args.out / "BENCH.md").write_text(markdown(doc))

    def section(name: str, fn) -> None:
        try:
            doc[name] = fn()
        except Exception as exc:  # noqa: BLE001 - one failed part must not lose the others
            log(f"{name} failed: {type(exc).__name__}: {exc}")
            doc[name] = {"error": f"{type(exc).__name__}: {exc}"}
        write()

    try:
        for k in sizes_k:
            n = k * PLATOON_SIZE + 1
            steps = int(min(args.max_steps, max(args.min_steps, round(args.vehicle_steps / n))))
            size = plan_size(k, steps, args.speed, args.cache)
            log(f"size {size.n_cavs} CAVs: {steps} steps, corridor {size.network.name}")
            modes_out = bench_size(size, modes, args.repeats, work)
            doc["sizes"].append({
                "platoons": k, "cavs": size.n_cavs, "vehicles": size.n_vehicles, "steps": steps,
                "simulated_s": size.duration_s, "speed_mps": args.speed,
                "network": size.network.name, "modes": modes_out, "ratios": ratios(modes_out),
            })
            write()
        if not args.no_loops:
            log("Python lines per step at two sizes")
            section("python_loops", lambda: bench_python_loops(
                (1, 10) if args.quick else (1, 100), 20, args.speed, args.cache, work))
        if not args.no_sensing:
            sz = plan_size(args.sensing_platoons, 300, args.speed, args.cache)
            log(f"sensing patterns at {sz.n_vehicles} vehicles")
            section("sensing", lambda: bench_sensing(sz, 200 if args.quick else 500, args.repeats, work))
            log("the adapter's sensing at every size")
            section("sensing_scaling", lambda: [
                bench_sensing(plan_size(k, 300, args.speed, args.cache), 100 if args.quick else 300,
                              min(args.repeats, 3), work, patterns=(ADAPTER_PATTERN,))
                for k in sizes_k])
        if not args.no_memory:
            sm = plan_size(args.memory_platoons, args.memory_steps, args.speed, args.cache)
            log(f"memory probe at {sm.n_vehicles} vehicles, {sm.steps} steps")
            section("memory", lambda: [bench_memory(sm, work, fcd=False), bench_memory(sm, work, fcd=True)])
        if not args.no_post:
            log(f"post-processing: {args.post_platoons * PLATOON_SIZE} CAVs, {args.post_duration:g} s")
            section("postprocessing", lambda: bench_postprocessing(
                args.post_platoons, args.post_duration, args.speed, args.cache, work))
    finally:
        shutil.rmtree(work, ignore_errors=True)
    write()
    log(f"wrote {args.out / 'BENCH.json'} and BENCH.md in {doc['meta']['wall_s']:.0f} s")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
