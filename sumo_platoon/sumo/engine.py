"""The engine: CAVs driven inside SUMO, one step at a time, whatever the demand.

    prepare  : the scenario compiled into a Plan (sumo/plan.py): SUMO's command and files,
               which vTypes / vehicles are CAVs, the profile leaders, formation settings
    start    : SUMO up (libsumo); its first step inserts what departs at the start
    each step k (state at t_k, read from SUMO; no shadow simulation):
        membership  SUMO's departed / arrived / teleported / parking lists: CAVs admitted
                    into the fleet (core/fleet.py) or released ("leave", never a failure)
        sense       odometer and speed of every vehicle the fleet holds
        form        SUMO's leader of each CAV -> formation -> the roles that changed are
                    re-laid (core/formation.py, core/roles.py); events -> platoons.csv
        decide      Fleet.step: history, slot controller, transitions, lag -> v[k+1]
        actuate     setSpeed on the controlled CAVs; a profile leader gets profile(t_{k+1})
        advance     simulationStep; collisions; step observers
    finish   : close SUMO (it flushes), publish its files, write the manifest and measures

On the paper's corridor SUMO moves a vehicle whose speed was set to v[k+1] by its step
method, which is the rule the core's vehicle model uses, so a SUMO run and
``core.integrator`` give the same trajectories. Any fault (a SUMO error, a collision under
``fail_on_collision``, a NaN in the loop, Ctrl-C, SIGTERM) still closes SUMO and publishes
what was written, and the manifest says "failed" and why.
"""

from __future__ import annotations

import contextlib
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from itertools import repeat
from pathlib import Path

import numpy as np

from sumo_platoon import manifest as mf
from sumo_platoon import rundir, signals
from sumo_platoon.core.authority import share
from sumo_platoon.core.fleet import Fleet, VehicleInfo
from sumo_platoon.errors import ScenarioError, SimulationError, SumoPlatoonError
from sumo_platoon.results import RunFrames
from sumo_platoon.scenario.model import Scenario
from sumo_platoon.scenario.network_info import NetworkInfo
from sumo_platoon.sumo import outputs_setup as setup
from sumo_platoon.sumo.adapter import (
    LANE_CHANGE_MODE_NONE,
    Collision,
    SenseMethod,
    SumoAdapter,
    error_messages,
    sumo_version,
)
from sumo_platoon.sumo.csv_log import CsvLog
from sumo_platoon.sumo.gap_opening import GapOpening
from sumo_platoon.sumo.incidents import INCIDENTS, IncidentWatch, first_line
from sumo_platoon.sumo.overrules import OVERRULES_CSV, OverruleLog
from sumo_platoon.sumo.plan import (
    Plan,
    checked_size,
    compile_corridor,
    compile_sumocfg,
    platoon_findings,
)
from sumo_platoon.sumo.road_rules import SPEED_LIMIT_REFRESH_S, RoadRules
from sumo_platoon.sumo.run_status import COMPLETED, status_notes

ProgressFn = Callable[[int, int], None]
LOG_CHUNK_VALUES = 500_000  # per buffer: 4 MB, whatever the number of vehicles


@dataclass(frozen=True)
class RunResult(RunFrames):  # .fcd(), .engine_log(), .moe(), .detectors(), .platoons()
    run_dir: Path
    manifest: dict

    @property
    def ok(self) -> bool:
        """The run completed and its data are valid: status "ok", or "incidents" (a CAV
        braked past its emergencyDecel, left the network without arriving or collided;
        sumo/incidents.py). ``status`` says which."""
        return self.manifest.get("status") in COMPLETED

    @property
    def status(self) -> str:
        return str(self.manifest.get("status"))

    @property
    def incidents(self) -> dict | None:
        """Counts by kind and the first event (time, vehicle, what); None for none."""
        return self.manifest.get("incidents")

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
    # scripted V2V outages (needs a [comm] table): (vehicle id, start_s, end_s) during which
    # that vehicle sends nothing, SUMO time
    comm_outages: tuple[tuple[str, float, float], ...] = ()
    strict: bool = False  # a run with incidents (sumo/incidents.py) is a failure


class EngineLog:
    """engine_log.csv (time, vehicle, command, spacing error of every controlled vehicle),
    written in chunks so memory does not grow with the run.

    pyarrow's CSV writer formats the floats in C++ (shortest round-trip repr); pandas'
    ``to_csv`` spent more time on it than SUMO on the run.
    """

    def __init__(self, path: Path, enabled: bool):
        self.enabled = enabled
        self.path = path
        self._parts: list[tuple] = []  # (time, Arrow ids, commands, errors) per step
        self._ids_of: list[str] | None = None
        self._ids_arrow = None
        self._values = 0
        self._writer = None
        self.error: OSError | None = None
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

    def add(self, time_s: float, vehicles: list[str], command: np.ndarray,
            spacing_error: np.ndarray) -> None:
        """One step; ``vehicles`` is the engine's list of controlled ids, a new list object
        whenever that set changes, so its Arrow copy is made once per change, not per step."""
        if not self.enabled:
            return
        if vehicles is not self._ids_of:
            self._ids_of, self._ids_arrow = vehicles, self._pa.array(vehicles, self._pa.string())
        self._parts.append((time_s, self._ids_arrow, command.copy(), spacing_error.copy()))
        self._values += command.size
        if self._values >= LOG_CHUNK_VALUES:
            self.flush()

    def flush(self) -> None:
        if self._writer is None or not self._parts:
            return
        try:
            self._write_parts()
        except OSError as exc:  # a full disk or the file-size limit: stop logging, keep
            self.error, self._writer = exc, None  # running; outputs/verify.py reports it
            self.enabled, self._parts, self._values = False, [], 0
            with contextlib.suppress(OSError):  # its buffer cannot be written either
                self._fh.close()

    def _write_parts(self) -> None:
        pa = self._pa
        times = np.concatenate([np.full(len(p[1]), p[0]) for p in self._parts])
        vehicles = pa.concat_arrays([p[1] for p in self._parts])
        table = pa.Table.from_arrays(
            [pa.array(times), vehicles,
             pa.array(np.concatenate([p[2] for p in self._parts])),
             pa.array(np.concatenate([p[3] for p in self._parts]))],
            schema=self._schema,
        )
        self._writer.write_table(table)
        self._parts, self._values = [], 0

    def close(self) -> None:
        if self._writer is not None:
            self.flush()
        if self._writer is not None:
            try:
                self._writer.close()
                self._fh.close()
            except OSError as exc:
                self.error = exc
                with contextlib.suppress(OSError):
                    self._fh.close()
            self._writer = None


class PlatoonEventLog(CsvLog):
    """platoons.csv: one row per formation event (docs/engine.md lists the events)."""

    COLUMNS = ("time_s", "vehicle", "platoon", "role", "member", "event", "detail")

    def __init__(self, path: Path):
        super().__init__(path, self.COLUMNS)
        self.counts: dict[str, int] = {}

    def add(self, time_s: float, fleet: Fleet, events, names: dict | None = None,
            details: dict | None = None) -> None:
        """``names``/``details``: slot -> vehicle id / detail, for slots already freed."""
        for e in events:
            vid = fleet.ids[e.slot] if 0 <= e.slot < len(fleet.ids) else None
            if names and e.slot in names:
                vid = names[e.slot]
            detail = getattr(e, "detail", "") or (details or {}).get(e.slot, "")
            self._row((f"{time_s:.6g}", vid or "", e.platoon, e.role, e.member, e.event,
                       detail))
            self.counts[e.event] = self.counts.get(e.event, 0) + 1

    def add_check(self, time_s: float, vehicle: str, platoon: int, size: int, finding) -> None:
        self._row((f"{time_s:.6g}", vehicle, platoon, "leader", size, "unstable", finding))
        self.counts["unstable"] = self.counts.get("unstable", 0) + 1


class StepObserver:
    """A hook into the step loop (timing, tracing, probes): override what you need."""

    def started(self, engine: Engine, state: _State) -> None:  # after SUMO's first step
        pass

    def stepped(self, engine: Engine, state: _State, step: int) -> None:  # after each step
        pass

    def stopped(self, engine: Engine, state: _State) -> None:  # the loop ended, SUMO open
        pass

    def finished(self, engine: Engine, state: _State) -> None:  # SUMO closed
        pass


def _first_places(fleet: Fleet, events):
    for e in events:
        if e.event in ("form", "join") and e.slot >= 0 and fleet.ids[e.slot] is not None:
            yield e.slot, e.platoon, e.member


def _ranges(values: list[int]) -> str:
    """[2, 3, 4, 7] -> "2-4, 7"."""
    runs: list[list[int]] = []
    for v in values:
        if runs and v == runs[-1][-1] + 1:
            runs[-1].append(v)
        else:
            runs.append([v])
    return ", ".join(f"{r[0]}-{r[-1]}" if len(r) > 2 else ", ".join(map(str, r)) for r in runs)


@dataclass
class FindingCount:
    """One stability finding of the platoons formed: where its warning line is, the first
    platoon found so, and every platoon and size (as checked) it concerns."""

    index: int  # in the run's warnings
    first_time_s: float
    first_platoon: int
    platoons: set = field(default_factory=set)
    sizes: set = field(default_factory=set)

    def message(self, finding: str) -> str:
        k = len(self.platoons)
        n = f"n = {_ranges(sorted(self.sizes))}"
        return (f"{finding}: {k} platoon{'s' if k > 1 else ''} formed so ({n} as checked), "
                f"the first, platoon {self.first_platoon}, at t = {self.first_time_s:g} s "
                f"(platoons.csv has an 'unstable' row for each)")


@dataclass
class _State:
    """What the engine holds while a run is under way (the compiled plan and the fleet)."""

    plan: Plan
    net: NetworkInfo | None
    fleet: Fleet
    n_steps: int
    detectors: list[setup.Detector]
    command: list[str] = field(default_factory=list)
    start_time_s: float = 0.0  # SUMO time of loop step 0
    timing_s: dict[str, float] = field(default_factory=lambda: dict.fromkeys(
        ("sense", "form", "decide", "actuate", "sumo_step", "after_step"), 0.0))
    collisions: list[Collision] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)
    steps_done: int = 0
    records: dict[str, dict] = field(default_factory=dict)  # every vehicle the engine drove
    # cached views of the fleet, rebuilt when its membership changes
    sense_ids: list[str] = field(default_factory=list)
    sense_slots: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=np.intp))
    sense_slots_contiguous: bool = True  # sorted distinct slots ending at n - 1: 0..n-1
    cav_ids: list[str] = field(default_factory=list)
    cav_slots: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=np.intp))
    controlled_ids: list[str] = field(default_factory=list)
    controlled_slots: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=np.intp))
    actor_ids: list[str] = field(default_factory=list)  # profile-driven vehicles present
    actor_slots: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=np.intp))
    actor_speeds_mps: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))
    actor_accels_mps2: np.ndarray | None = None
    membership_changed: bool = True
    outside: set = field(default_factory=set)  # CAVs off the controlled lanes: SUMO's own
    checked: set = field(default_factory=set)  # (platoon id, size) already pre-checked
    found: dict = field(default_factory=dict)  # finding -> FindingCount (its warning line)
    stops: dict = field(default_factory=dict)  # CAV -> (edge, end m, start m) of its next stop
    stopping: set = field(default_factory=set)  # CAVs handed to SUMO until their stop ends


class Engine(RoadRules):
    def __init__(self, scenario: Scenario, run_dir: Path, options: RunOptions | None = None,
                 observers: Sequence[StepObserver] = ()):
        self.scenario = scenario
        self.files = setup.RunFiles(Path(run_dir))
        self.options = options or RunOptions()
        self.adapter = SumoAdapter(gui=self.options.gui, sense_method=self.options.sense_method)
        self.profile_description: dict | None = None  # the leader's profile, every parameter
        self.observers = list(observers)
        if self.options.gui:  # CAVs coloured by platoon and role (docs/engine.md, legend)
            from sumo_platoon.sumo.gui_colours import PlatoonColours

            self.observers.append(PlatoonColours())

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
        if state.plan.sumo is not None:  # sumo_command: the replay (run.sumocfg), final paths
            manifest.update(state.plan.sumo.manifest_entries())
        manifest["vehicles"] = self._vehicle_records(state)
        manifest["leader_profile"] = self.profile_description
        manifest["detectors"] = [d.as_dict() for d in state.detectors]
        manifest["formation"] = state.plan.describe()
        mf.write_manifest(self.files.run_dir, manifest)
        log = EngineLog(self.files.staged("engine_log.csv"), sc.outputs.engine_log)
        events = PlatoonEventLog(self.files.staged("platoons.csv"))
        self.overrules = OverruleLog(self.files.staged(OVERRULES_CSV))
        ending, closable = state.plan.merge_lanes
        self.gaps = GapOpening(self.adapter, ending, closable)
        t0 = time.perf_counter()
        status, reason = "ok", None
        reraise: BaseException | None = None
        watch = IncidentWatch()
        self.observers.append(watch)
        try:
            self._start(state)
            for observer in self.observers:
                observer.started(self, state)
            self._loop(state, log, events)
        except KeyboardInterrupt as exc:
            status, reason, reraise = "failed", self._where(state, signals.describe(exc)), exc
        except SumoPlatoonError as exc:
            status, reason = "failed", f"{type(exc).__name__}: {exc}"
        except Exception as exc:  # a bug: record it, keep the outputs, then let it surface
            status, reason, reraise = "failed", self._where(state, f"internal error {exc!r}"), exc
        finally:
            for observer in self.observers:
                observer.stopped(self, state)
            log.close()
            events.close()
            self.overrules.close()
            self.adapter.close()  # SUMO flushes its outputs here
        wall_s = time.perf_counter() - t0
        for observer in self.observers:
            observer.finished(self, state)
        sumo_errors = _sumo_errors(self.files.staged("sumo.log"))
        if status == "failed" and sumo_errors and "SUMO" in (reason or ""):
            reason = f"{reason} | sumo.log: {' / '.join(sumo_errors[-3:])}"
        manifest["files"] = self.files.publish()
        manifest["sumo_counts"] = _sumo_counts(state.plan, self.files.run_dir)
        manifest["vehicles"] = self._vehicle_records(state)
        manifest["platoon_events"] = events.counts
        manifest.update(self._summary(state, status, reason, wall_s))
        status = self._incidents(state, watch, manifest)  # "incidents" (sumo/incidents.py)
        manifest["status_notes"] = status_notes(sc, manifest)  # "ok", but ... (run_status.py)
        mf.write_manifest(self.files.run_dir, manifest)
        if status in COMPLETED and self.options.compute_moe:
            manifest.update(_compute_moe(self.files.run_dir))
            mf.write_manifest(self.files.run_dir, manifest)
        if reraise is not None:
            raise reraise
        return RunResult(self.files.run_dir, manifest)

    def _prepare(self) -> _State:
        sc = self.scenario
        if sc.sumocfg is not None:
            plan, net, detectors = compile_sumocfg(sc, self.files, gui=self.options.gui)
        else:
            plan, net, detectors = compile_corridor(sc, self.files, gui=self.options.gui)
            self.profile_description = plan.profile_description
        if self.options.comm_outages and sc.comm is None:
            raise ScenarioError("comm outages need a link model: add a [comm] table "
                                "(e.g. --set comm.loss_model=none)", key="comm")
        declared = {r["id"] for r in plan.declared_records}
        for vid, _, _ in self.options.comm_outages:
            if declared and vid not in declared:
                raise ScenarioError(f"comm outage of {vid!r}: no such vehicle; the scenario's "
                                    f"are {', '.join(sorted(declared))}", key="comm")
        fleet = Fleet(sc.step_s, sc.lag_method, sc.interpolate_delays, plan.max_delay_s,
                      plan.transition, free_road=plan.free_road, comm=sc.comm,
                      collision_braking=plan.saturate)
        state = _State(plan=plan, net=net, fleet=fleet, n_steps=plan.n_steps,
                       detectors=detectors, command=plan.command)
        state.warnings.extend(plan.warnings)
        return state

    def _start(self, state: _State) -> None:
        plan, ad = state.plan, self.adapter
        ad.start(state.command, self.scenario.step_s)
        ad.step()  # the first step inserts the vehicles departing at the start
        if plan.expected_at_start:
            present = set(ad.vehicle_ids())
            missing = [v for v in plan.expected_at_start if v not in present]
            if missing:
                raise SimulationError(f"SUMO did not insert {', '.join(missing[:5])} at t = 0")
        state.start_time_s = ad.time_s()

    def _loop(self, state: _State, log: EngineLog, events: PlatoonEventLog) -> None:
        sc, ad, fleet = self.scenario, self.adapter, state.fleet
        progress = self.options.progress
        io_only = self.options.io_only
        t0 = state.start_time_s
        clock = time.perf_counter
        spent = state.timing_s
        odometer, speed = np.zeros(0), np.zeros(0)
        every = state.plan.formation_every_steps
        # a new speed limit where a CAV drives now (user files: their free-road speeds)
        limits_every = (max(1, int(round(SPEED_LIMIT_REFRESH_S / sc.step_s)))
                        if state.plan.saturate else 0)
        observers = self.observers
        outages = self.options.comm_outages
        for k in range(state.n_steps + 1):
            t = t0 + k * sc.step_s
            a = clock()
            fleet_changed = self._membership(state, events, t)
            n = len(state.sense_ids)
            if state.sense_slots_contiguous:  # slots 0..n-1: read straight into the fleet
                ad.sense(state.sense_ids, fleet.odometer_m[:n], fleet.speed_mps[:n])
            else:
                if odometer.size != n:
                    odometer, speed = np.zeros(n), np.zeros(n)
                ad.sense(state.sense_ids, odometer, speed)
                fleet.odometer_m[state.sense_slots] = odometer
                fleet.speed_mps[state.sense_slots] = speed
            b = clock()
            if k % every == 0 or fleet_changed:
                self._form(state, events, t)
            else:
                self._refresh_controlled(state)
            if limits_every and k % limits_every == 0 and state.controlled_ids:
                self._refresh_speed_limits(state)
            if self.gaps:
                fleet.set_merge_caps(*self.gaps.caps(fleet))
            c = clock()
            if io_only:  # benchmark of the coupling alone: hold every speed, no law
                target = fleet.speed_mps[state.controlled_slots]
            else:
                if outages:
                    self._mute(state, outages, t)
                if state.actor_accels_mps2 is not None:  # a profile leader's own, broadcast
                    result = fleet.step(state.actor_accels_mps2[:, k], state.actor_slots)
                else:
                    result = fleet.step()
                if fleet.comm_events:
                    events.add(t, fleet, fleet.comm_events)
                    fleet.comm_events.clear()
                if result.overruled.size:
                    self.overrules.add(t, fleet, result.overruled, fleet.authority,
                                       self.adapter.overrule_context)
                self._refresh_controlled(state)  # a degradation may re-plan inside the step
                ctrl = state.controlled_slots
                if log.enabled:
                    log.add(t, state.controlled_ids, result.command_mps2[ctrl],
                            result.spacing_error_m[ctrl])
                target = result.controlled_next_speed_mps
            d = clock()
            state.steps_done = k
            if progress is not None and k % 50 == 0:
                progress(k, state.n_steps)
            spent["sense"] += b - a
            spent["form"] += c - b
            spent["decide"] += d - c
            if k == state.n_steps:
                break
            ad.set_speeds(state.controlled_ids, target)
            if state.actor_ids:
                ad.set_speeds(state.actor_ids, state.actor_speeds_mps[:, k + 1])
            e = clock()
            ad.step()
            f = clock()
            self._after_step(state)
            spent["actuate"] += e - d
            spent["sumo_step"] += f - e
            spent["after_step"] += clock() - f
            for observer in observers:
                observer.stepped(self, state, k)
            if state.plan.stop_when_empty and ad.vehicles_expected() == 0:
                state.steps_done = k + 1
                state.warnings.append(f"SUMO's demand ended at t = {t + sc.step_s:g} s, "
                                      f"before the planned {state.n_steps} steps")
                break

    def _mute(self, state: _State, outages, t: float) -> None:
        """The senders of the scripted outages that are silent at ``t`` (a few per run)."""
        comm, slot_of = state.fleet.comm, state.fleet.slot_of
        comm.muted[:] = False
        for vid, start_s, end_s in outages:
            if start_s <= t < end_s and vid in slot_of:
                comm.muted[slot_of[vid]] = True

    # -- membership: who is in the fleet ------------------------------------------------
    def _membership(self, state: _State, events: PlatoonEventLog, t: float) -> bool:
        """Departures and arrivals of the last step; True if the fleet changed."""
        ad, plan, fleet = self.adapter, state.plan, state.fleet
        gone, came = ad.left_and_entered()
        if gone:
            state.outside.difference_update(gone)
            state.stopping.difference_update(gone)
        for vid in gone:
            state.stops.pop(vid, None)
            if vid in fleet.slot_of:
                self._release(state, vid, events, t)
        if state.stopping or state.stops or state.plan.brake_for_lights:
            self._keep_road_rules(state, events, t)
        for vid in came:
            if vid in fleet.slot_of:
                continue
            params = plan.cav_params(vid, ad.vehicle_type(vid))
            if params is not None:
                self._admit(state, vid, params)
            elif vid in plan.actor_speeds_mps:
                self._admit(state, vid, None, communicates=True)
                state.actor_ids.append(vid)
                ad.take_control([vid], LANE_CHANGE_MODE_NONE)
        changed = state.membership_changed
        if changed:
            self._refresh_views(state)
        return changed

    def _admit(self, state: _State, vid: str, params, communicates: bool = False) -> int:
        ad, fleet = self.adapter, state.fleet
        length, min_gap, accel, decel = ad.vehicle_geometry(vid)
        odo, spd = np.zeros(1), np.zeros(1)
        ad.sense([vid], odo, spd)
        if params is not None:
            limit, factor, vtype_max = ad.free_road_speed(vid)
            info = VehicleInfo(length, min_gap, state.plan.max_accel(accel),
                               state.plan.max_decel(decel),
                               state.plan.max_speed(min(limit * factor, vtype_max)),
                               speed_factor=factor, vtype_max_speed_mps=vtype_max)
            slot = fleet.admit_cav(vid, params, info, float(spd[0]), float(odo[0]))
            stop = ad.next_stop(vid)
            if stop is not None:
                state.stops[vid] = stop
            if abs(ad.action_step_s(vid) - self.scenario.step_s) > 1e-9:
                raise ScenarioError(
                    f"vehicle {vid} has an action step of {ad.action_step_s(vid):g} s; a "
                    f"controlled vehicle must act every step ({self.scenario.step_s:g} s): "
                    f"drop its vType's actionStepLength", file=str(self.scenario.source))
            state.records.setdefault(vid, {"id": vid, "kind": "cav", "system": params.system,
                                           "length_m": length})
        else:
            info = VehicleInfo(length, min_gap, communicates=communicates)
            slot = fleet.admit_other(vid, info, float(spd[0]), float(odo[0]))
            state.records.setdefault(vid, {"id": vid, "kind": "profile" if communicates
                                           else "other", "length_m": length})
        state.membership_changed = True
        return slot

    def _release(self, state: _State, vid: str, events: PlatoonEventLog, t: float,
                 detail: str = "") -> None:
        fleet = state.fleet
        slot = fleet.slot_of[vid]
        events.add(t, fleet, fleet.release(vid), names={slot: vid}, details={slot: detail})
        if vid in state.actor_ids:
            state.actor_ids.remove(vid)
        self.adapter.forget(vid)
        state.membership_changed = True

    def _refresh_controlled(self, state: _State) -> None:
        fleet = state.fleet
        if fleet.controlled_changed:
            state.controlled_slots = fleet.controlled_slots.copy()
            state.controlled_ids = [fleet.ids[s] for s in state.controlled_slots]
            fleet.controlled_changed = False

    def _refresh_views(self, state: _State) -> None:
        fleet = state.fleet
        state.sense_ids, state.sense_slots = fleet.tracked()
        n = state.sense_slots.size
        state.sense_slots_contiguous = bool(n == 0 or state.sense_slots[-1] == n - 1)
        cav = np.array(sorted(s for s in fleet.params), dtype=np.intp)
        state.cav_slots, state.cav_ids = cav, [fleet.ids[s] for s in cav]
        # the profile leaders' speeds (and broadcast accelerations) as (actor, step) tables
        plan, actors = state.plan, state.actor_ids
        state.actor_slots = np.array([fleet.slot_of[v] for v in actors], dtype=np.intp)
        state.actor_speeds_mps = np.array([plan.actor_speeds_mps[v] for v in actors])
        told = plan.actor_accels_mps2
        state.actor_accels_mps2 = (np.array([told[v] for v in actors])
                                   if told and actors else None)
        state.membership_changed = False

    # -- formation: who follows whom ----------------------------------------------------
    def _keep_to_controlled_lanes(self, state: _State, events: PlatoonEventLog, t: float) -> None:
        """``control_lanes``: a CAV is the engine's only on those lanes (or edges); off them
        it is released to SUMO ("leave") and taken over again when it comes back. On a
        junction's internal lane it keeps what it was."""
        ad, fleet, plan = self.adapter, state.fleet, state.plan
        allowed = plan.control_lanes

        def inside(lane: str) -> bool | None:
            if lane.startswith(":"):
                return None
            return lane in allowed or lane.rsplit("_", 1)[0] in allowed

        for vid, lane in zip(state.cav_ids, ad.lane_ids(state.cav_ids), strict=True):
            if inside(lane) is False:
                if fleet.is_controlled[fleet.slot_of[vid]]:
                    ad.release_control([vid])
                self._release(state, vid, events, t)
                state.outside.add(vid)
        back = [v for v, lane in zip(sorted(state.outside), ad.lane_ids(sorted(state.outside)),
                                     strict=True) if inside(lane)]
        for vid in back:
            state.outside.discard(vid)
            self._admit(state, vid, plan.cav_params(vid, ad.vehicle_type(vid)))
        if state.membership_changed:
            self._refresh_views(state)

    def _form(self, state: _State, events: PlatoonEventLog, t: float) -> None:
        ad, fleet, plan = self.adapter, state.fleet, state.plan
        if plan.control_lanes:
            self._keep_to_controlled_lanes(state, events, t)
        if not state.cav_ids:
            self._refresh_controlled(state)  # the last CAV may just have left
            return
        found = ad.leaders(state.cav_ids, plan.range_m)
        slot_of = fleet.slot_of
        # C-level passes only (map, zip): no Python line runs per CAV here
        leader_ids, gap_list = zip(*found, strict=True)
        gaps = np.array(gap_list, dtype=float)
        ahead = np.array(list(map(slot_of.get, leader_ids, repeat(-2, len(found)))), np.intp)
        ahead[gaps > plan.range_m] = -1
        # no leader (''), or one not tracked yet; .nonzero(): np.flatnonzero's wrapper
        # costs more than the test on ~100 CAVs
        unknown = (ahead == -2).nonzero()[0].tolist()
        for j in unknown:
            vid = leader_ids[j]
            if not vid:
                ahead[j] = -1
                continue
            if vid not in slot_of:
                communicates = ad.vehicle_type(vid) in plan.communicating_types
                self._admit(state, vid, None, communicates=communicates)
            ahead[j] = slot_of[vid]
        if state.membership_changed:
            self._refresh_views(state)
        safe = np.where(ahead >= 0, ahead, 0)
        ftf = gaps + fleet.min_gap_m[state.cav_slots] + fleet.length_m[safe]
        new_events, orphans = fleet.observe(state.cav_slots, ahead, ftf)
        for slot in orphans:
            vid = fleet.ids[slot]
            if vid is not None and vid not in state.actor_ids:
                fleet.release(vid)
                state.membership_changed = True
        if state.membership_changed:
            self._refresh_views(state)
        if fleet.taken or fleet.freed:
            ad.take_control([fleet.ids[s] for s in fleet.taken], plan.lane_change_mode,
                            plan.speed_mode, plan.control_tau_s,
                            plan.control_speed_factor_scale)
            ad.release_control([fleet.ids[s] for s in fleet.freed])
            fleet.taken.clear()
            fleet.freed.clear()
        self._refresh_controlled(state)
        if new_events:
            events.add(t, fleet, new_events)
            for slot, pid, member in _first_places(fleet, new_events):
                state.records.get(fleet.ids[slot], {}).setdefault("platoon", pid)
                state.records.get(fleet.ids[slot], {}).setdefault("member", member)
            self._check_platoons(state, new_events, events, t)

    def _check_platoons(self, state: _State, new_events, events: PlatoonEventLog,
                        t: float) -> None:
        """Props 1-5 of every platoon whose composition changed (cached by composition)."""
        if not state.plan.check_stability:
            return
        fleet = state.fleet
        for pid in {e.platoon for e in new_events if e.platoon >= 0}:
            members = fleet.formation.members.get(pid, ())
            size = len(members)
            if size < 2 or (pid, size) in state.checked:
                continue
            state.checked.add((pid, size))
            classes = tuple({fleet.params[s] for s in members})
            checked_n = max(checked_size(c, size) for c in classes)
            for finding in platoon_findings(classes, size):
                events.add_check(t, fleet.ids[min(members)], pid, size, finding)
                # the data keeps every platoon; the warnings, one line per finding
                seen = state.found.setdefault(finding, FindingCount(len(state.warnings), t, pid))
                if seen.index == len(state.warnings):
                    state.warnings.append("")
                seen.platoons.add(pid)
                seen.sizes.add(checked_n)
                state.warnings[seen.index] = seen.message(finding)

    def _after_step(self, state: _State) -> None:
        new = self.adapter.new_collisions()
        if new:
            state.collisions.extend(new)
            if self.options.fail_on_collision:
                c = new[0]
                raise SimulationError(
                    f"collision at t = {c.time_s:g} s: {c.collider} ran into {c.victim} on "
                    f"{c.lane} at {c.position_m:.2f} m (--fail-on-collision)")

    # -- records ----------------------------------------------------------------------
    def _vehicle_records(self, state: _State) -> list[dict]:
        """The declared vehicles (p{platoon}.v{member}) of a corridor scenario, else every
        vehicle the engine drove or looked at, with its first platoon and place."""
        if state.plan.declared_records:
            return [{**r, **(self._authority_record(state, r["id"]) if r["role"] == "member"
                             else {})} for r in state.plan.declared_records]
        return [{"platoon": -1, "member": 0, **r,
                 **(self._authority_record(state, r["id"]) if r["kind"] == "cav" else {})}
                for r in state.records.values()]

    @staticmethod
    def _authority_record(state: _State, vid: str) -> dict:
        commanded, overruled, emergencies = state.fleet.authority_of(vid)
        return {"commanded_steps": commanded, "overruled_steps": overruled,
                "emergency_steps": emergencies, "authority": share(commanded, overruled)}

    def _incidents(self, state: _State, watch: IncidentWatch, manifest: dict) -> str:
        """The run's status once its incidents are known: "incidents" for a completed run
        with any, "failed" with any under ``strict``."""
        self.observers.remove(watch)
        cavs = {r["id"] for r in state.records.values() if r["kind"] == "cav"}
        watch.add_collisions(state.collisions, cavs)
        found = watch.summary()
        if found is None or manifest["status"] != "ok":
            return manifest["status"]
        manifest["incidents"] = found
        if self.options.strict:
            manifest["status"] = "failed"
            manifest["reason"] = f"--strict: {first_line(found)}"
        else:
            manifest["status"] = INCIDENTS
        return manifest["status"]

    def _where(self, state: _State, what: str) -> str:
        t = state.start_time_s + state.steps_done * self.scenario.step_s
        return f"{what} at step {state.steps_done} (t = {t:g} s)"

    def _summary(self, state: _State, status: str, reason: str | None, wall_s: float) -> dict:
        steps = state.steps_done
        n = max(len(state.controlled_ids), 1)
        return {
            "status": status,
            "reason": reason,
            "finished_utc": mf.now_iso(),
            "wall_time_s": wall_s,
            "steps": steps,
            "steps_planned": state.n_steps,
            "simulated_s": steps * self.scenario.step_s,
            "control_start_s": state.start_time_s,
            "vehicles_driven": sum(1 for r in state.records.values() if r["kind"] == "cav"),
            "collision_braking_vehicle_steps": state.fleet.collision_brakings,
            "authority": self._authority_summary(state),
            "gap_opening": {"vehicle_steps": self.gaps.yield_steps,
                            "mergers_helped": len(self.gaps.mergers_helped)},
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
            **({"comm": self._comm_summary(state)} if state.fleet.comm is not None else {}),
        }

    def _authority_summary(self, state: _State) -> dict:
        """The share of the run's driven vehicle-steps whose command SUMO applied, the
        lowest of any vehicle, and SUMO's emergency brakings (overrules.csv has each)."""
        a = state.fleet.authority
        per_vehicle = [share(*state.fleet.authority_of(r["id"])[:2])
                       for r in state.records.values() if r["kind"] == "cav"]
        per_vehicle = [x for x in per_vehicle if x == x]
        return {"run": share(a.total_commanded, a.total_overruled),
                "lowest_vehicle": min(per_vehicle) if per_vehicle else float("nan"),
                "commanded_vehicle_steps": a.total_commanded,
                "overruled_vehicle_steps": a.total_overruled,
                "emergency_vehicle_steps": a.total_emergencies,
                "first_emergency": self.overrules.first_emergency}

    def _comm_summary(self, state: _State) -> dict:
        fleet = state.fleet
        driven = max(fleet.controlled_steps, 1)
        return {"params": {k: v for k, v in fleet.comm.params.__dict__.items()},
                "degraded_vehicle_steps": fleet.degraded_steps,
                "floored_vehicle_steps": fleet.floored_steps,
                "controlled_vehicle_steps": driven,
                "share_degraded": fleet.degraded_steps / driven,
                "outages": [list(o) for o in self.options.comm_outages]}


def _sumo_errors(log_path: Path) -> list[str]:
    if not log_path.is_file():
        return []
    return error_messages(log_path.read_text(encoding="utf-8", errors="replace"))


def _sumo_counts(plan: Plan, run_dir: Path) -> dict | None:
    """SUMO's own counts (inserted, arrived, teleported, collisions) from the run's
    statistic output, None if SUMO wrote none (outputs/statistics.py)."""
    from sumo_platoon.outputs.statistics import run_counts

    outputs = getattr(plan.sumo, "outputs", ())
    name = next((o.name for o in outputs if o.option == "statistic-output"), None)
    return run_counts(run_dir, name) if name is not None else None


def _compute_moe(run_dir: Path) -> dict:
    """The measures of effectiveness of a finished run."""
    from sumo_platoon.measures.platoons import platoon_measures_for_run
    from sumo_platoon.measures.run import moe_for_run

    out: dict = {}
    try:
        corridor = platoon_measures_for_run(run_dir)
        if corridor is not None:
            out["platoon_measures"] = corridor
    except Exception as exc:  # noqa: BLE001 - a failing measure must not fail the run
        out["platoon_measures_error"] = f"{type(exc).__name__}: {exc}"
    try:
        moe_for_run(run_dir)
    except Exception as exc:  # noqa: BLE001 - a failing measure must not fail the run
        return {**out, "moe_error": f"{type(exc).__name__}: {exc}"}
    return {**out, "moe": "moe.json"}


def run_scenario(scenario: Scenario, run_dir: Path, options: RunOptions | None = None) -> RunResult:
    """Run one scenario in SUMO into ``run_dir`` (one libsumo simulation per process),
    built beside it and swapped in when it succeeded (sumo_platoon/rundir.py)."""
    from sumo_platoon.sumo import strays
    from sumo_platoon.sumo.options import watched_folders

    slot = rundir.claim(run_dir)
    before = strays.snapshot(watched_folders(scenario))  # nothing may appear there (strays.py)

    def run(build: Path) -> dict:
        manifest = Engine(scenario, build, options).run().manifest
        return strays.mark_strays(manifest, strays.strays(before))

    where, manifest = slot.finish(run)
    return RunResult(where, manifest)



def run_any(scenario: Scenario, run_dir: Path, options: RunOptions | None = None) -> RunResult:
    """A TOML scenario or a user's sumocfg, whichever ``scenario`` is."""
    return run_scenario(scenario, run_dir, options)
