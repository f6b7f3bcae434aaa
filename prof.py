import sys, time, cProfile, pstats
from dataclasses import replace
from pathlib import Path
from sumo_platoon.scenario import load_scenario
from sumo_platoon.sumo.engine import Engine, RunOptions, StepObserver
mode, dur = sys.argv[1], float(sys.argv[2])
cfg = f"/tmp/prof/work/{mode}/run.sumocfg"
sets = [f"duration_s={dur}"] + (["formation_interval_s=1.0"] if mode == "engine-1hz" else [])
sc = load_scenario(cfg, sets)
sc = replace(sc, outputs=replace(sc.outputs, fcd=False, engine_log=False))
class Probe(StepObserver):
    def started(self, engine, state):
        self.cpu = time.process_time(); self.t=engine.adapter._t; self.n=0
        if len(sys.argv) > 3: self.p = cProfile.Profile(); self.p.enable()
    def stepped(self, engine, state, step):
        self.n += self.t.vehicle.getIDCount()
    def stopped(self, engine, state):
        if hasattr(self, "p"): self.p.disable()
        self.cpu = time.process_time() - self.cpu
        self.timing = dict(state.timing_s)
probe = Probe()
import shutil; shutil.rmtree("/tmp/prof/run", ignore_errors=True)
r = Engine(sc, Path("/tmp/prof/run"), RunOptions(compute_moe=False), observers=[probe]).run()
print(mode, "cpu", round(probe.cpu,2), "veh-steps", probe.n, "us/veh-step", round(probe.cpu/probe.n*1e6,3))
print({k: round(v,2) for k,v in probe.timing.items()})
if hasattr(probe, "p"):
    pstats.Stats(probe.p).sort_stats("tottime").print_stats(25)
