"""The engine: platoons driven inside SUMO, one step at a time.

    prepare  : topology, equilibrium start, routes + detector files, SUMO command line
    start    : SUMO up (libsumo), the first step inserts every vehicle at t = 0,
               speed mode 32 / lane change mode 0 on the driven ones, the loop starts
               from the steady past
    each step k (state at t_k = k dt, read from SUMO; no shadow simulation):
        sense    position = start position + SUMO's odometer, speed        (adapter)
        decide   ControlLoop.step: remember, laws, actuation lag -> v[k+1]  (core)
        log      command and spacing error of every controlled vehicle
        actuate  setSpeed(v[k+1]) on members; a profile leader gets profile(t_{k+1})
        advance  simulationStep; read collisions and arrivals
    finish   : close SUMO (it flushes), publish its files, write the manifest

SUMO moves a vehicle whose speed was set to v[k+1] by its step method, which is the rule
the core's vehicle model uses, so a SUMO run and ``core.integrator`` give the same
trajectories. Any fault (a SUMO error, a vehicle that vanished, a collision under
``fail_on_collision``, a NaN in the loop, Ctrl-C) still closes SUMO and publishes what was
written, and the manifest says "failed" and why.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from sumo_platoon.core.loop import ControlLoop
from sumo_platoon.core.profiles import profile_from_dict
from sumo_platoon.core.topology import Topology, build_topology
from sumo_platoon.errors import ScenarioError, SimulationError, SumoPlatoonError
from sumo_platoon.results import RunFrames
from sumo_platoon.scenario.model import Scenario
from sumo_platoon.scenario.network_info import NetworkInfo, read_network
from sumo_platoon.sumo import manifest as mf
from sumo_platoon.sumo import outputs_setup as setup
from sumo_platoon.sumo.adapter import (
    Collision,
    SenseMethod,
    SumoAdapter,
    error_messages,
    sumo_version,
)

ProgressFn = Callable[[int, int], None]
LOG_CHUNK_VALUES = 500_000  # per buffer: 4 MB, whatever the number of vehicles


@dataclass(frozen=True)
class RunResult(RunFrames):  # .fcd(), .engine_log(), .moe(), .detectors(), .platoons()
    run_dir: Path
    manifest: dict

    @property
    def ok(self) -> bool:
        return self.manifest.get("status") == "ok"

    @property
    def collisions(self) -> list[dict]:
        return list(self.manifest.get("collisions", []))


@dataclass
class RunOptions:
    gui: bool = False
    fail_on_collision: bool = False
    sense_method: SenseMethod = "getters"
    progress: ProgressFn | None = None
    compute_moe: bool = True
    io_only: bool = False  # benchmarks: sense and set speeds, no control law (issue 6, c)
    warnings: tuple[str, ...] = ()  # e.g. the stability pre-check's, kept in the manifest


class EngineLog:
    """engine_log.csv, written in chunks so memory does not grow with the run.

    pyarrow's CSV writer formats the floats in C++ (shortest round-trip repr); pandas'
    ``to_csv`` spent more time on it than SUMO on the run.
    """

    def __init__(self, path: Path, vehicle_ids: list[str], enabled: bool):
        self.enabled = enabled
        self.path = path
        self.ids = np.array(vehicle_ids, dtype=object)
        m = len(vehicle_ids)
        self._chunk = max(1, min(500, LOG_CHUNK_VALUES // max(m, 1)))
        self._time = np.empty(self._chunk)
        self._cmd = np.empty((self._chunk, m))
        self._err = np.empty((self._chunk, m))
        self._n = 0
        self._writer = None
        if enabled:
            import pyarrow as pa
            import pyarrow.csv as pacsv

            self._pa = pa
            self._schema = pa.schema([("time_s", pa.float64()), ("vehicle", pa.string()),
                                      ("command_mps2", pa.float64()),
                                      ("spacing_error_m", pa.float64())])
            self._fh = open(path, "wb")  # noqa: SIM115 - closed in close()
            self._fh.write(b"time_s,vehicle,command_mps2,spacing_error_m\n")
            options = pacsv.WriteOptions(include_header=False, quoting_style="none")
            self._writer = pacsv.CSVWriter(self._fh, self._schema, write_options=options)
            self._ids_arrow = pa.array(vehicle_ids, pa.string())

    def add(self, time_s: float, command: np.ndarray, spacing_error: np.ndarray) -> None:
        if not self.enabled:
            return
        self._time[self._n] = time_s
        self._cmd[self._n] = command
        self._err[self._n] = spacing_error
        self._n += 1
        if self._n == self._chunk:
            self.flush()

    def flush(self) -> None:
        if self._writer is None or self._n == 0:
            return
        pa = self._pa
        n, m = self._n, len(self.ids)
        vehicles = pa.concat_arrays([self._ids_arrow] * n) if m else pa.array([], pa.string())
        table = pa.Table.from_arrays(
            [pa.array(np.repeat(self._time[:n], m)), vehicles,
             pa.array(self._cmd[:n].ravel()), pa.array(self._err[:n].ravel())],
            schema=self._schema,
        )
        self._writer.write_table(table)
        self._n = 0

    def close(self) -> None:
        if self._writer is not None:
            self.flush()
            self._writer.close()
            self._writer = None
            self._fh.close()


@dataclass
class _State:
    """What the engine holds while a run is under way."""

    topology: Topology
    net: NetworkInfo
    sumo_ids: list[str]  # per topology index
    driven: np.ndarray  # topology indices whose speed the engine sets each step
    profile_driven: np.ndarray  # exogenous vehicles that follow the profile
    leader_speeds_mps: np.ndarray | None  # profile at t_k, k = 0..n_steps
    start_position_m: np.ndarray
    start_speed_mps: np.ndarray
    n_steps: int
    detectors: list[setup.Detector]
    command: list[str] = field(default_factory=list)
    start_time_s: float = 0.0  # SUMO time of loop step 0 (0, or when a sumocfg platoon is in)
    timing_s: dict[str, float] = field(default_factory=lambda: dict.fromkeys(
        ("sense", "decide", "actuate", "sumo_step", "after_step"), 0.0))
    collisions: list[Collision] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)
    steps_done: int = 0


class Engine:
    def __init__(self, scenario: Scenario, run_dir: Path, options: RunOptions | None = None):
        self.scenario = scenario
        self.files = setup.RunFiles(Path(run_dir))
        self.options = options or RunOptions()
        self.adapter = SumoAdapter(gui=self.options.gui, sense_method=self.options.sense_method)
        self.profile_description: dict | None = None  # the leader's profile, every parameter

    # -- the pipeline -----------------------------------------------------------------
    def run(self) -> RunResult:
        sc = self.scenario
        existed = self.files.run_dir.exists()
        self.files.prepare()
        try:
            state = self._prepare()
            state.warnings.extend(self.options.warnings)
        except BaseException:  # refused before SUMO started: leave no half-made run folder
            self.files.discard(remove_run_dir=not existed)
            raise
        manifest = mf.base_manifest(sc, sumo_version(), state.command)
        manifest["vehicles"] = self._vehicle_records(state)
        manifest["leader_profile"] = self.profile_description
        manifest["detectors"] = [d.as_dict() for d in state.detectors]
        mf.write_manifest(self.files.run_dir, manifest)
        log = EngineLog(self.files.staged("engine_log.csv"),
                        [state.sumo_ids[k] for k in state.topology.controlled],
                        sc.outputs.engine_log)
        t0 = time.perf_counter()
        status, reason = "ok", None
        reraise: BaseException | None = None
        try:
            self._start(state)
            self._loop(state, log)
        except KeyboardInterrupt as exc:
            status, reason, reraise = "failed", self._where(state, "interrupted (Ctrl-C)"), exc
        except SumoPlatoonError as exc:
            status, reason = "failed", f"{type(exc).__name__}: {exc}"
        except Exception as exc:  # a bug: record it, keep the outputs, then let it surface
            status, reason, reraise = "failed", self._where(state, f"internal error {exc!r}"), exc
        finally:
            log.close()
            self.adapter.close()  # SUMO flushes its outputs here
        wall_s = time.perf_counter() - t0
        sumo_errors = _sumo_errors(self.files.staged("sumo.log"))
        if status == "failed" and sumo_errors and "SUMO" in (reason or ""):
            reason = f"{reason} | sumo.log: {' / '.join(sumo_errors[-3:])}"
        manifest["files"] = self.files.publish()
        manifest["vehicles"] = self._vehicle_records(state)
        manifest.update(self._summary(state, status, reason, wall_s))
        mf.write_manifest(self.files.run_dir, manifest)
        if status == "ok" and self.options.compute_moe:
            manifest.update(_compute_moe(self.files.run_dir))
            mf.write_manifest(self.files.run_dir, manifest)
        if reraise is not None:
            raise reraise
        return RunResult(self.files.run_dir, manifest)

    def _prepare(self) -> _State:
        sc = self.scenario
        if sc.sumocfg is not None:
            return self._prepare_sumocfg()
        if not sc.platoons:
            raise ScenarioError("the scenario has no platoon", key="platoons")
        net = read_network(sc.network, sc.route_edges)
        if not net.lane_allows_cav(sc.cav_lane_index):
            raise ScenarioError(
                f"lane {sc.cav_lane_index} does not admit vClass custom1 on every corridor edge",
                key="cav_lane_index")
        topo = build_topology([p.params for p in sc.platoons], chained=sc.chained)
        n_steps = int(round(sc.duration_s / sc.step_s))
        exo = topo.exogenous
        if sc.leader.kind == "profile":
            base = sc.source.parent if sc.source else None
            profile = profile_from_dict(dict(sc.leader.profile), base)
            profile.check(sc.duration_s, sc.step_s)
            leader_speeds = profile.speed_mps(np.arange(n_steps + 1) * sc.step_s)
            v0 = float(leader_speeds[0])
            profile_driven = exo
            self.profile_description = profile.describe()
        else:
            leader_speeds = None
            v0 = sc.leader.initial_speed_mps
            if v0 is None:
                v0 = net.edges[0].lanes[sc.cav_lane_index].speed_mps
            profile_driven = np.empty(0, dtype=int)
        positions = topo.equilibrium_positions_m(sc.start_position_m, v0)
        speeds = np.full(topo.n_vehicles, float(v0))
        driven = np.union1d(topo.controlled, profile_driven).astype(int)
        deps = []
        exo_set = set(exo.tolist())
        for k, vid in enumerate(topo.vehicle_ids):
            sumo_kind = sc.leader.kind == "sumo" and k in exo_set
            vtype = f"leader_p{topo.platoon[k]}" if sumo_kind else f"cav_p{topo.platoon[k]}"
            deps.append(setup.Departure(vid, vtype, float(positions[k]), float(speeds[k])))
        setup.check_finite_positions(deps)
        factor = setup.speed_factor_for(deps, net, sc.cav_lane_index)
        vtypes = []
        ssm = sc.outputs.ssm
        for p, spec in enumerate(sc.platoons):
            length = spec.params.vehicle.length_m
            vtypes.append(setup.cav_vtype(f"cav_p{p}", length, factor, ssm,
                                          action_step_s=sc.step_s))
            if sc.leader.kind == "sumo" and (p == 0 or not sc.chained):
                vtypes.append(setup.leader_vtype(f"leader_p{p}", length, sc, float(v0), ssm))
        routes = self.files.staged("routes.rou.xml")
        setup.write_atomic(routes, setup.routes_xml(sc, net, deps, vtypes))
        detectors = setup.plan_detectors(sc, net)
        add = self.files.staged("detectors.add.xml")
        setup.write_atomic(add, setup.detectors_xml(detectors, sc.detectors.interval_s))
        command = setup.sumo_command(sc, self.files, routes, add, gui=self.options.gui)
        state = _State(
            topology=topo, net=net, sumo_ids=list(topo.vehicle_ids), driven=driven,
            profile_driven=profile_driven, leader_speeds_mps=leader_speeds,
            start_position_m=positions, start_speed_mps=speeds, n_steps=n_steps,
            detectors=detectors, command=command,
        )
        if factor != 1.0:
            state.warnings.append(
                f"the platoons depart at {v0:g} m/s, above the CAV lane's speed limit: the CAV "
                f"vTypes get speedFactor {factor:g} so that SUMO inserts them")
        return state

    def _prepare_sumocfg(self) -> _State:
        """A user's sumocfg: SUMO inserts the vehicles; the vehicle map says who is who."""
        sc = self.scenario
        net = read_network(sc.network, sc.route_edges)
        topo = build_topology([p.params for p in sc.platoons], chained=sc.chained)
        by_place = {(b.platoon, b.member): b.sumo_id for b in sc.vehicle_map}
        sumo_ids = []
        for k, vid in enumerate(topo.vehicle_ids):
            key = (int(topo.platoon[k]), int(topo.member[k]))
            if key not in by_place:
                raise ScenarioError(f"no SUMO vehicle is declared as {vid}", file=str(sc.source))
            sumo_ids.append(by_place[key])
        detectors = setup.plan_detectors(sc, net)
        add = None
        if detectors:
            add = self.files.staged("detectors.add.xml")
            setup.write_atomic(add, setup.detectors_xml(detectors, sc.detectors.interval_s))
        command = setup.sumo_command(sc, self.files, None, add, gui=self.options.gui)
        n = topo.n_vehicles
        return _State(
            topology=topo, net=net, sumo_ids=sumo_ids, driven=topo.controlled.astype(int),
            profile_driven=np.empty(0, dtype=int), leader_speeds_mps=None,
            start_position_m=np.full(n, np.nan), start_speed_mps=np.full(n, np.nan),
            n_steps=int(round(sc.duration_s / sc.step_s)), detectors=detectors, command=command,
        )

    def _start(self, state: _State) -> None:
        if self.scenario.sumocfg is not None:
            return self._start_sumocfg(state)
        self.adapter.start(state.command, self.scenario.step_s)
        self.adapter.step()  # the step at t = 0 inserts every vehicle, nobody moves yet
        present = set(self.adapter.vehicle_ids())
        missing = [v for v in state.sumo_ids if v not in present]
        if missing:
            raise SimulationError(f"SUMO did not insert {', '.join(missing[:5])} at t = 0")
        self.adapter.take_control([state.sumo_ids[k] for k in state.driven])
        self.adapter.subscribe(state.sumo_ids)

    def _start_sumocfg(self, state: _State) -> None:
        """Step SUMO until every declared vehicle is in, then take the platoons over."""
        sc, ad = self.scenario, self.adapter
        ad.start(state.command, sc.step_s)
        wanted = set(state.sumo_ids)
        while True:
            ad.step()
            if wanted <= set(ad.vehicle_ids()):
                break
            if ad.time_s() >= sc.duration_s:
                missing = sorted(wanted - set(ad.vehicle_ids()))
                raise SimulationError(
                    f"declared vehicles {', '.join(missing[:5])} never entered the simulation "
                    f"before its end ({sc.duration_s:g} s)")
        state.start_time_s = ad.time_s()
        state.n_steps = int(round((sc.duration_s - state.start_time_s) / sc.step_s))
        topo = state.topology
        edges = set(state.net.edge_ids)
        odometer, speed = np.zeros(topo.n_vehicles), np.zeros(topo.n_vehicles)
        ad.sense(state.sumo_ids, odometer, speed)
        driven = set(state.driven.tolist())
        for k, sid in enumerate(state.sumo_ids):
            lane, lane_pos = ad.lane_position(sid)
            edge = lane.rsplit("_", 1)[0]
            if edge not in edges:
                raise SimulationError(f"vehicle {sid} is on {lane}, off the platoon's route")
            if k in driven and abs(ad.action_step_s(sid) - sc.step_s) > 1e-9:
                raise ScenarioError(
                    f"vehicle {sid} has an action step of {ad.action_step_s(sid):g} s; a "
                    f"controlled vehicle must act every step ({sc.step_s:g} s): drop its "
                    f"vType's actionStepLength", file=str(sc.source))
            length = ad.vehicle_length_m(sid)
            if abs(length - float(topo.length_m[k])) > 1e-9:
                raise ScenarioError(
                    f"vehicle {sid} is {length:g} m long in SUMO but its platoon's "
                    f"vehicle.length_m is {float(topo.length_m[k]):g} m; make them agree",
                    file=str(sc.source))
            # position = corridor position now + distance driven from now on
            state.start_position_m[k] = state.net.corridor_position_m(edge, lane_pos) - odometer[k]
        state.start_speed_mps[:] = speed
        ad.take_control([state.sumo_ids[k] for k in state.driven])
        ad.subscribe(state.sumo_ids)

    def _loop(self, state: _State, log: EngineLog) -> None:
        sc, topo, ad = self.scenario, state.topology, self.adapter
        n = topo.n_vehicles
        loop = ControlLoop(topo, sc.step_s, sc.lag_method, getattr(sc, "interpolate_delays", False))
        odometer, speed, pos = np.zeros(n), np.zeros(n), np.zeros(n)
        ids = state.sumo_ids
        driven = state.driven
        driven_ids = [ids[k] for k in driven]
        # where in `driven` the profile leaders sit, so one array carries every setSpeed
        is_profile = np.isin(driven, state.profile_driven)
        ctrl = topo.controlled
        ours = set(ids)
        progress = self.options.progress
        io_only = self.options.io_only
        t0 = state.start_time_s
        clock = time.perf_counter
        spent = state.timing_s
        for k in range(state.n_steps + 1):
            a = clock()
            ad.sense(ids, odometer, speed)
            np.add(state.start_position_m, odometer, out=pos)
            b = clock()
            if k == 0:
                loop.start(pos, speed)
            if io_only:  # benchmark of the coupling alone: hold every speed, no law
                target = speed[driven]
            else:
                result = loop.step(pos, speed)
                log.add(t0 + k * sc.step_s, result.command_mps2[ctrl], result.spacing_error_m[ctrl])
                target = result.next_speed_mps[driven]
            c = clock()
            state.steps_done = k
            if progress is not None and k % 50 == 0:
                progress(k, state.n_steps)
            if k == state.n_steps:
                spent["sense"] += b - a
                spent["decide"] += c - b
                break
            if state.leader_speeds_mps is not None:
                target[is_profile] = state.leader_speeds_mps[k + 1]
            ad.set_speeds(driven_ids, target)
            d = clock()
            ad.step()
            e = clock()
            self._after_step(state, ours)
            spent["sense"] += b - a
            spent["decide"] += c - b
            spent["actuate"] += d - c
            spent["sumo_step"] += e - d
            spent["after_step"] += clock() - e

    def _after_step(self, state: _State, ours: set[str]) -> None:
        new = self.adapter.new_collisions()
        if new:
            state.collisions.extend(new)
            if self.options.fail_on_collision:
                c = new[0]
                raise SimulationError(
                    f"collision at t = {c.time_s:g} s: {c.collider} ran into {c.victim} on "
                    f"{c.lane} at {c.position_m:.2f} m (--fail-on-collision)")
        gone = [v for v in self.adapter.arrived_ids() if v in ours]
        if gone:
            raise SimulationError(
                f"vehicle {gone[0]} left the simulation at t = {self.adapter.time_s():g} s "
                f"(end of the corridor reached? the corridor is {state.net.length_m:g} m long)")

    # -- records ----------------------------------------------------------------------
    def _vehicle_records(self, state: _State) -> list[dict]:
        topo = state.topology
        exo = set(topo.exogenous.tolist())
        recs = []
        for k, vid in enumerate(topo.vehicle_ids):
            if k in exo:
                role = "leader-sumo" if self.scenario.leader.kind == "sumo" else "leader-profile"
            else:
                role = "member"
            # "id" is the name in SUMO's outputs; "name" the p{platoon}.v{member} of the
            # topology (the same on the TOML path, the user's ids on the sumocfg path)
            recs.append({
                "id": state.sumo_ids[k], "name": vid, "platoon": int(topo.platoon[k]),
                "member": int(topo.member[k]), "role": role,
                "start_position_m": float(state.start_position_m[k]),
                "start_speed_mps": float(state.start_speed_mps[k]),
            })
        return recs

    def _where(self, state: _State, what: str) -> str:
        t = state.start_time_s + state.steps_done * self.scenario.step_s
        return f"{what} at step {state.steps_done} (t = {t:g} s)"

    def _summary(self, state: _State, status: str, reason: str | None, wall_s: float) -> dict:
        steps = state.steps_done
        n = state.topology.n_vehicles
        return {
            "status": status,
            "reason": reason,
            "finished_utc": mf.now_iso(),
            "wall_time_s": wall_s,
            "steps": steps,
            "steps_planned": state.n_steps,
            "simulated_s": steps * self.scenario.step_s,
            "control_start_s": state.start_time_s,
            "us_per_vehicle_step": 1e6 * wall_s / max(steps * n, 1),
            "sense_method": self.options.sense_method,
            "io_only": self.options.io_only,
            # seconds spent in each stage of the step loop, and per vehicle-step in us
            "timing_s": dict(state.timing_s),
            "timing_us_per_vehicle_step": {
                key: 1e6 * value / max(steps * n, 1) for key, value in state.timing_s.items()},
            "collisions": [c.__dict__ for c in state.collisions],
            "n_collisions": len(state.collisions),
            "warnings": state.warnings,
        }


def _sumo_errors(log_path: Path) -> list[str]:
    if not log_path.is_file():
        return []
    return error_messages(log_path.read_text(encoding="utf-8", errors="replace"))


def _compute_moe(run_dir: Path) -> dict:
    """The measures of effectiveness, when the measures package offers them."""
    try:
        from sumo_platoon.measures.run import moe_for_run
    except ImportError:
        return {}
    try:
        moe_for_run(run_dir)
    except Exception as exc:  # noqa: BLE001 - a failing measure must not fail the run
        return {"moe_error": f"{type(exc).__name__}: {exc}"}
    return {"moe": "moe.json"}


def run_scenario(scenario: Scenario, run_dir: Path, options: RunOptions | None = None) -> RunResult:
    """Run one scenario in SUMO into ``run_dir`` (one libsumo simulation per process)."""
    return Engine(scenario, run_dir, options).run()



def run_any(scenario: Scenario, run_dir: Path, options: RunOptions | None = None) -> RunResult:
    """A TOML scenario or a user's sumocfg, whichever ``scenario`` is."""
    return run_scenario(scenario, run_dir, options)
