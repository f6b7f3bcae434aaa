"""Benchmark on a dynamic corridor: the engine against SUMO's CACC and simpla, same demand.

An 8 km three-lane road (netconvert); CAVs from a flow on lane 0, human drivers (Krauss)
on lanes 1 and 2; every mode runs the same demand in its own process (libsumo runs one
simulation per process), rounds interleaved (every second one in the reverse order of
modes), and reports process CPU per vehicle-step of its step loop (start-up and outputs
excluded), with the vehicles present counted the same way in every mode (one
``vehicle.getIDCount`` per step):

- ``native``: the CAV vType is SUMO's own CACC model; plain ``simulationStep`` loop;
- ``engine``: sumo-platoon, hybrid-5.2 laws on every CAV every step, platoons formed from
  SUMO's leader every step (outputs off);
- ``engine-1hz``: the same, with platoons formed once a second (``formation_interval_s = 1``,
  simpla's control rate) and the laws still on every CAV every step;
- ``simpla-1hz`` / ``simpla-step``: SUMO's simpla at controlRate 1 s / every step, with a
  catch-up vType tight enough to close simpla's 15 m platoon gap at 30 m/s;
- ``bare``: getSpeed + getDistance + setSpeed per CAV (the floor of any Python control);
- ``bare-leader``: the same plus one getLeader per CAV.

    python tools/bench_dynamic.py [--duration 900] [--rounds 3] [--cav-vph 1800]

Writes bench_results/dynamic.json and prints a table (ratios to native of the medians).
Platoon sizes: the platoon-weighted mean size (simpla's own getAveragePlatoonLength; the
engine's from its formation) sampled every 10 s.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import textwrap
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
MODES = ("native", "engine", "engine-1hz", "simpla-1hz", "simpla-step", "bare", "bare-leader")
STEP_S = 0.1

NODES = """<nodes>
    <node id="s" x="0" y="0"/>
    <node id="m" x="4000" y="0"/>
    <node id="e" x="8000" y="0"/>
</nodes>
"""
EDGES = """<edges>
    <edge id="a" from="s" to="m" numLanes="3" speed="33.33"/>
    <edge id="b" from="m" to="e" numLanes="3" speed="33.33"/>
</edges>
"""
CAV_ATTRS = 'length="5" minGap="2.5" accel="2.6" decel="4.5" maxSpeed="33" speedDev="0" sigma="0"'
CATCHUP_ATTRS = CAV_ATTRS.replace('maxSpeed="33"', 'maxSpeed="40"')


def routes(mode: str, cav_vph: float, human_vph_per_lane: float, duration_s: float) -> str:
    if mode == "native":
        cav = f'<vType id="cav" {CAV_ATTRS} carFollowModel="CACC"/>'
    elif mode.startswith("engine"):
        cav = (f'<vType id="cav" {CAV_ATTRS}><param key="platoon.preset" value="hybrid-5.2"/>'
               f'<param key="platoon.n" value="10"/></vType>')
    elif mode.startswith("simpla"):
        cav = "\n".join([
            f'<vType id="cav" {CAV_ATTRS}/>',
            f'<vType id="cav_leader" {CAV_ATTRS}/>',
            f'<vType id="cav_follower" {CAV_ATTRS} tau="0.3"/>',
            # simpla's default catch-up cannot close a 15 m gap at 30 m/s: a tighter one
            f'<vType id="cav_catchup" {CATCHUP_ATTRS} tau="0.3" speedFactor="1.2"/>',
            f'<vType id="cav_catchup_follower" {CAV_ATTRS} tau="0.3"/>',
        ])
    else:
        cav = f'<vType id="cav" {CAV_ATTRS}/>'
    return textwrap.dedent(f"""\
        <routes>
            {cav}
            <vType id="human" length="4.5" minGap="2.5" accel="2.6" decel="4.5" sigma="0.5" speedDev="0.1"/>
            <route id="r" edges="a b"/>
            <flow id="cavs" type="cav" route="r" begin="0" end="{duration_s}" vehsPerHour="{cav_vph}" departLane="0" departSpeed="max"/>
            <flow id="h1" type="human" route="r" begin="0" end="{duration_s}" vehsPerHour="{human_vph_per_lane}" departLane="1" departSpeed="max"/>
            <flow id="h2" type="human" route="r" begin="0" end="{duration_s}" vehsPerHour="{human_vph_per_lane}" departLane="2" departSpeed="max"/>
        </routes>
        """)


SIMPLA_CFG = """<configuration>
    <vTypeMapFile value="{map}"/>
    <controlRate value="{rate}"/>
    <vehicleSelectors value="cav"/>
    <maxVehicles value="10"/>
    <maxPlatoonGap value="15.0"/>
    <catchupDist value="50.0"/>
    <verbosity value="0"/>
</configuration>
"""

RUNNER = r'''
import json, os, sys, time
mode, cfg, duration, extra = sys.argv[1], sys.argv[2], float(sys.argv[3]), sys.argv[4]
steps = int(round(duration / 0.1))
present = 0
sizes = []
if mode.startswith("engine"):
    from dataclasses import replace
    from pathlib import Path
    from sumo_platoon.scenario import load_scenario
    from sumo_platoon.sumo.engine import Engine, RunOptions, StepObserver
    sets = [f"duration_s={duration}"] + (["formation_interval_s=1.0"] if mode == "engine-1hz" else [])
    sc = load_scenario(cfg, sets)
    sc = replace(sc, outputs=replace(sc.outputs, fcd=False, engine_log=False))
    class Probe(StepObserver):
        def started(self, engine, state):
            self.t = engine.adapter._t
            self.cpu = time.process_time()
        def stepped(self, engine, state, step):
            global present
            present += self.t.vehicle.getIDCount()
            if step % 100 == 0:
                s = [v for v in state.fleet.formation._size.values() if v > 0]
                if s:
                    sizes.append(sum(s) / len(s))
        def finished(self, engine, state):
            self.cpu = time.process_time() - self.cpu
    probe = Probe()
    result = Engine(sc, Path(extra), RunOptions(compute_moe=False), observers=[probe]).run()
    assert result.ok, result.manifest["reason"]
    cpu = probe.cpu
else:
    import libsumo
    sys.modules["traci"] = libsumo
    libsumo.start(["sumo", "-c", cfg, "--no-step-log", "--no-warnings", "--end", str(duration + 1)])
    t = libsumo
    if mode.startswith("simpla"):
        import simpla
        simpla.load(extra)
    ids_cav = []
    getd, gets, sets, getl = (t.vehicle.getDistance, t.vehicle.getSpeed, t.vehicle.setSpeed,
                              t.vehicle.getLeader)
    cpu = time.process_time()
    for k in range(steps):
        t.simulationStep()
        present += t.vehicle.getIDCount()
        if mode.startswith("bare"):
            ids_cav = [v for v in t.vehicle.getIDList() if v.startswith("cavs.")] if k % 10 == 0 else ids_cav
            live = set(t.vehicle.getIDList()) if k % 10 == 0 else None
            for v in ids_cav:
                try:
                    d = getd(v); s = gets(v)
                    if mode == "bare-leader":
                        getl(v, 150.0)
                    sets(v, s)
                except libsumo.TraCIException:
                    pass
        if mode.startswith("simpla") and k % 100 == 0:
            sizes.append(simpla._mgr.getAveragePlatoonLength() if simpla._mgr._platoons else 0.0)
    cpu = time.process_time() - cpu
    libsumo.close()
print(json.dumps({"cpu_s": cpu, "vehicle_steps": present,
                  "mean_platoon_size": (sum(sizes) / len(sizes)) if sizes else None}))
'''


def prepare(work: Path, mode: str, args) -> tuple[Path, str]:
    import sumolib

    net = work / "road.net.xml"
    if not net.is_file():
        (work / "road.nod.xml").write_text(NODES)
        (work / "road.edg.xml").write_text(EDGES)
        subprocess.run([sumolib.checkBinary("netconvert"), "-n", "road.nod.xml", "-e",
                        "road.edg.xml", "-o", net.name, "--no-turnarounds"], cwd=work,
                       check=True, capture_output=True)
    folder = work / mode
    folder.mkdir(exist_ok=True)
    (folder / "demand.rou.xml").write_text(
        routes(mode, args.cav_vph, args.human_vph_per_lane, args.duration))
    cfg = folder / "run.sumocfg"
    cfg.write_text(f"""<configuration><input><net-file value="../road.net.xml"/>
<route-files value="demand.rou.xml"/></input><time><begin value="0"/>
<end value="{args.duration + 1}"/><step-length value="{STEP_S}"/></time></configuration>""")
    extra = str(folder / "engine_run")
    if mode.startswith("simpla"):
        (folder / "types.map").write_text("cav:cav_leader:cav_follower:cav_catchup:cav_catchup_follower\n")
        rate = 1.0 if mode == "simpla-1hz" else STEP_S
        (folder / "simpla.cfg.xml").write_text(SIMPLA_CFG.format(map="types.map", rate=rate))
        extra = str(folder / "simpla.cfg.xml")
    return cfg, extra


BASELINE_SUFFIX = "@baseline"


def run_mode(mode: str, cfg: Path, extra: str, duration: float,
             baseline: Path | None = None) -> dict:
    """One run of ``mode``; ``mode@baseline``: the same mode on the package of another
    checkout (``--baseline``), so that before and after share the rounds."""
    import sumo

    root = ROOT
    if mode.endswith(BASELINE_SUFFIX):
        mode, root = mode[: -len(BASELINE_SUFFIX)], baseline
    env = dict(os.environ, SUMO_HOME=sumo.SUMO_HOME,
               PYTHONPATH=os.pathsep.join([str(root), os.path.join(sumo.SUMO_HOME, "tools")]))
    proc = subprocess.run([sys.executable, "-c", RUNNER, mode, str(cfg), str(duration), extra],
                          capture_output=True, text=True, env=env, cwd=cfg.parent, timeout=3600)
    if proc.returncode != 0:
        raise RuntimeError(f"{mode} failed: {proc.stderr[-2000:]}")
    return json.loads(proc.stdout.strip().splitlines()[-1])


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--duration", type=float, default=900.0, help="simulated s (default 900)")
    p.add_argument("--rounds", type=int, default=3)
    p.add_argument("--cav-vph", type=float, default=1800.0)
    p.add_argument("--human-vph-per-lane", type=float, default=900.0)
    p.add_argument("--modes", default=",".join(MODES))
    p.add_argument("--out", type=Path, default=ROOT / "bench_results" / "dynamic.json")
    p.add_argument("--baseline", type=Path, default=None,
                   help="another checkout (e.g. a worktree of main): its engine modes run too, "
                        "as engine@baseline and engine-1hz@baseline, in the same rounds")
    p.add_argument("--membership", action="store_true",
                   help="only the cost of membership changes (Fleet.observe, no SUMO)")
    args = p.parse_args(argv)
    if args.membership:
        rows = membership_cost()
        print("| CAVs | vehicles whose vehicle ahead changes | observe CPU (ms) | per change (ms) |")
        print("|---:|---:|---:|---:|")
        for r in rows:
            print(f"| {r['cavs']} | {r['changes']} | {r['observe_ms']:.2f} | "
                  f"{r['observe_ms'] / r['changes']:.3f} |")
        return 0
    modes = args.modes.split(",")
    if args.baseline is not None:
        modes += [m + BASELINE_SUFFIX for m in modes if m.startswith("engine")]
    results: dict[str, list[dict]] = {m: [] for m in modes}
    with tempfile.TemporaryDirectory(prefix="bench-dynamic-") as tmp:
        work = Path(tmp)
        prepared = {m: prepare(work, m.removesuffix(BASELINE_SUFFIX), args) for m in modes}
        for r in range(args.rounds):
            # every second round in the reverse order: on a machine whose speed drifts
            # within a round, a fixed order favoured the modes run last (docs/performance.md,
            # "Sixth pass")
            for m in (modes if r % 2 == 0 else modes[::-1]):
                cfg, extra = prepared[m]
                if m.startswith("engine"):  # a fresh run folder each round
                    extra = f"{extra}-{r}{'-base' if m.endswith(BASELINE_SUFFIX) else ''}"
                res = run_mode(m, cfg, extra, args.duration, args.baseline)
                res["us_per_vehicle_step"] = 1e6 * res["cpu_s"] / max(res["vehicle_steps"], 1)
                results[m].append(res)
                print(f"round {r + 1} {m:12s} {res['us_per_vehicle_step']:.3f} us/veh-step "
                      f"({res['vehicle_steps'] / (args.duration / STEP_S):.0f} present)",
                      file=sys.stderr, flush=True)
    summary = {}
    native = statistics.median(x["us_per_vehicle_step"] for x in results[modes[0]])
    for m in modes:
        cost = [x["us_per_vehicle_step"] for x in results[m]]
        sizes = [x["mean_platoon_size"] for x in results[m] if x["mean_platoon_size"]]
        summary[m] = {"us_per_vehicle_step_median": statistics.median(cost),
                      "min": min(cost), "max": max(cost),
                      "ratio_to_native": statistics.median(cost) / native,
                      # paired: each round's run against that round's native floor
                      "ratio_per_round": [c / x["us_per_vehicle_step"]
                                          for c, x in zip(cost, results[modes[0]], strict=True)],
                      "mean_platoon_size": statistics.median(sizes) if sizes else None,
                      "vehicles_present_mean": results[m][0]["vehicle_steps"]
                      / (args.duration / STEP_S)}
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps({"args": {k: str(v) for k, v in vars(args).items()},
                                    "runs": results, "summary": summary}, indent=2))
    print("| mode | us per vehicle-step, median (min-max) | x native | x native, per round "
          "| mean platoon size |")
    print("|---|---:|---:|---:|---:|")
    for m in modes:
        s = summary[m]
        size = f"{s['mean_platoon_size']:.2f}" if s["mean_platoon_size"] else "-"
        rounds = ", ".join(f"{x:.2f}" for x in s["ratio_per_round"])
        print(f"| {m} | {s['us_per_vehicle_step_median']:.3f} ({s['min']:.3f}-{s['max']:.3f}) "
              f"| {s['ratio_to_native']:.2f} | {rounds} | {size} |")
    return 0



def membership_cost(sizes=(100, 1000, 5000), changes=(1, 10, 100), repeats=5) -> list[dict]:
    """CPU of one Fleet.observe that changes the vehicle ahead of k CAVs in a fleet of N
    (platoons of 10 in a chain): the cost of membership changes, without SUMO."""
    import time

    import numpy as np

    sys.path.insert(0, str(ROOT))
    from sumo_platoon.core.fleet import Fleet, VehicleInfo
    from sumo_platoon.presets import preset

    rows = []
    params = preset("hybrid-5.2", size=10)
    for n in sizes:
        for k in changes:
            if k > n // 10:
                continue
            times = []
            for rep in range(repeats):
                fleet = Fleet(0.1, max_delay_s=1.0, capacity=2 * n + 16)
                info = VehicleInfo(length_m=5.0, communicates=True)
                lead = fleet.admit_other("lead", info, 20.0, 0.0)
                cav = np.array([fleet.admit_cav(f"c{i}", params, info, 20.0, -13.0 * (i + 1))
                                for i in range(n)])
                ahead = np.concatenate([[lead], cav[:-1]])
                ftf = np.full(n, 13.0)
                fleet.observe(cav, ahead, ftf)
                fleet.step()
                humans = np.array([fleet.admit_other(f"h{j}", info, 20.0, 0.0) for j in range(k)])
                rng = np.random.default_rng(rep)
                hit = rng.choice(np.arange(1, n), size=k, replace=False)  # cut-ins
                changed = ahead.copy()
                changed[hit] = humans
                t = time.process_time()
                fleet.observe(cav, changed, ftf)
                times.append(time.process_time() - t)
            rows.append({"cavs": n, "changes": k, "observe_ms": 1e3 * statistics.median(times)})
    return rows


if __name__ == "__main__":
    raise SystemExit(main())
