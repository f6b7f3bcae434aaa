"""The engine: CAVs driven inside SUMO, one step at a time, whatever the demand.

    prepare  : the scenario compiled into a Plan (sumo/plan.py): SUMO's command and files,
               which vTypes / vehicles are CAVs, the profile leaders, formation settings
    start    : SUMO up (libsumo); its first step inserts what departs at the start
    each step k (state at t_k, read from SUMO; no shadow simulation), ``Engine._loop``:
        sense       SUMO's departed / arrived / teleported / parking lists: CAVs admitted
                    into the fleet (core/fleet.py) or released ("leave", never a failure);
                    stops and red lights (sumo/road_rules.py); then the odometer and speed
                    of every vehicle the fleet holds
        form        SUMO's leader of each CAV -> formation -> the roles that changed are
                    re-laid (core/formation.py, core/roles.py); events -> platoons.csv.
                    Both membership steps are sumo/membership.py's
        decide      Fleet.step: history, slot controller, transitions, lag -> v[k+1]
        actuate     setSpeed on the controlled CAVs; a profile leader gets profile(t_{k+1})
        advance     simulationStep; collisions; step observers (sumo/observers.py: each
                    may wrap the stages); the StageClock's laps time each stage
    finish   : close SUMO (it flushes), publish its files, write the manifest and measures

On the paper's corridor SUMO moves a vehicle whose speed was set to v[k+1] by its step
method, which is the rule the core's vehicle model uses, so a SUMO run and
``core.integrator`` give the same trajectories. Any fault (a SUMO error, a collision under
``fail_on_collision``, a NaN in the loop, Ctrl-C, SIGTERM) still closes SUMO and publishes
what was written, and the manifest says "failed" and why.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from sumo_platoon import manifest as mf
from sumo_platoon import signals
from sumo_platoon.core.fleet import Fleet
from sumo_platoon.errors import ScenarioError, SimulationError, SumoPlatoonError
from sumo_platoon.manifest import COMPLETED
from sumo_platoon.results import RunFrames
from sumo_platoon.run_files import RunFiles
from sumo_platoon.scenario.model import Scenario
from sumo_platoon.sumo.adapter import (
    SenseMethod,
    SumoAdapter,
    error_messages,
    sumo_version,
)
from sumo_platoon.sumo.gap_opening import GapOpening
from sumo_platoon.sumo.incidents import INCIDENTS, IncidentWatch, first_line
from sumo_platoon.sumo.membership import Membership
from sumo_platoon.sumo.observers import STAGES, StageClock, StepObserver
from sumo_platoon.sumo.overrules import OVERRULES_CSV, OverruleLog
from sumo_platoon.sumo.plan import (
    Plan,
    compile_corridor,
    compile_sumocfg,
)
from sumo_platoon.sumo.road_rules import SPEED_LIMIT_REFRESH_S
from sumo_platoon.sumo.run_logs import EngineLog, PlatoonEventLog
from sumo_platoon.sumo.run_state import RunState
from sumo_platoon.sumo.run_status import status_notes
from sumo_platoon.sumo.run_summary import run_summary, vehicle_records

ProgressFn = Callable[[int, int], None]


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


class Engine:
    def __init__(self, scenario: Scenario, run_dir: Path, options: RunOptions | None = None,
                 observers: Sequence[StepObserver] = ()):
        self.scenario = scenario
        self.files = RunFiles(Path(run_dir))
        self.options = options or RunOptions()
        self.adapter = SumoAdapter(gui=self.options.gui, sense_method=self.options.sense_method)
        self.profile_description: dict | None = None  # the leader's profile, every parameter
        self.observers = list(observers)
        self.members = Membership(self.adapter, scenario)  # who is in the fleet, who follows whom
        self.clock = StageClock()  # the manifest's timing_s
        self._odometer, self._speed = np.zeros(0), np.zeros(0)  # sensed, when not in place
        self._limits_every = 0  # steps between two reads of the CAVs' speed limits
        self._opening_gaps = False  # lanes that end or close: CAVs open gaps for mergers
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
        manifest["vehicles"] = vehicle_records(state)
        manifest["leader_profile"] = self.profile_description
        manifest["detectors"] = [d.as_dict() for d in state.detectors]
        manifest["formation"] = state.plan.describe()
        mf.write_manifest(self.files.run_dir, manifest)
        log = EngineLog(self.files.staged("engine_log.csv"), sc.outputs.engine_log)
        events = PlatoonEventLog(self.files.staged("platoons.csv"))
        self.overrules = OverruleLog(self.files.staged(OVERRULES_CSV))
        ending, closable = state.plan.merge_lanes
        self.gaps = GapOpening(self.adapter, ending, closable)
        self._opening_gaps = bool(self.gaps)  # fixed for the run: no call a step to ask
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
            interrupt = signals.interrupt_behind(exc)
            if interrupt is not None:  # Ctrl-C inside a C call that turned it into an error
                exc = interrupt
                reason = signals.describe(interrupt)
            else:
                reason = f"internal error {exc!r}"
            status, reason, reraise = "failed", self._where(state, reason), exc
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
        manifest["vehicles"] = vehicle_records(state)
        manifest["platoon_events"] = events.counts
        manifest.update(run_summary(state, status, reason, wall_s, step_s=sc.step_s,
                                    options=self.options, gaps=self.gaps,
                                    first_emergency=self.overrules.first_emergency,
                                    timing_s=self.clock.spent_s))
        status = self._incidents(state, watch, manifest)  # "incidents" (sumo/incidents.py)
        manifest["status_notes"] = status_notes(sc, manifest)  # "ok", but ... (run_status.py)
        mf.write_manifest(self.files.run_dir, manifest)
        if status in COMPLETED and self.options.compute_moe:
            manifest.update(_compute_moe(self.files.run_dir))
            mf.write_manifest(self.files.run_dir, manifest)
        if reraise is not None:
            raise reraise
        return RunResult(self.files.run_dir, manifest)

    def _prepare(self) -> RunState:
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
        state = RunState(plan=plan, net=net, fleet=fleet, n_steps=plan.n_steps,
                         detectors=detectors, command=plan.command)
        state.warnings.extend(plan.warnings)
        return state

    def _start(self, state: RunState) -> None:
        plan, ad = state.plan, self.adapter
        ad.start(state.command, self.scenario.step_s)
        ad.step()  # the first step inserts the vehicles departing at the start
        if plan.expected_at_start:
            present = set(ad.vehicle_ids())
            missing = [v for v in plan.expected_at_start if v not in present]
            if missing:
                raise SimulationError(f"SUMO did not insert {', '.join(missing[:5])} at t = 0")
        state.start_time_s = ad.time_s()

    def _loop(self, state: RunState, log: EngineLog, events: PlatoonEventLog) -> None:
        """Each step: sense -> form -> decide -> actuate -> SUMO's step -> after it."""
        step_s, n_steps = self.scenario.step_s, state.n_steps
        progress = self.options.progress
        # a new speed limit where a CAV drives now (user files: their free-road speeds)
        self._limits_every = (max(1, int(round(SPEED_LIMIT_REFRESH_S / step_s)))
                              if state.plan.saturate else 0)
        sense, form, decide, actuate, sumo_step, after_step = self._stages()
        start_s, stop_when_empty = state.start_time_s, state.plan.stop_when_empty
        read = self.clock.read
        # the stage clock's laps, in the order of STAGES: one read at each boundary
        s_sense = s_form = s_decide = s_actuate = s_sumo = s_after = 0.0
        try:
            for k in range(n_steps + 1):
                t = start_s + k * step_s
                t0 = read()
                fleet_changed = sense(state, events, t)
                t1 = read()
                form(state, events, t, k, fleet_changed)
                t2 = read()
                target = decide(state, log, events, t, k)
                t3 = read()
                s_sense += t1 - t0
                s_form += t2 - t1
                s_decide += t3 - t2
                state.steps_done = k
                if progress is not None and k % 50 == 0:
                    progress(k, n_steps)
                    t3 = read()
                if k == n_steps:
                    break
                actuate(state, target, k)
                t4 = read()
                sumo_step()
                t5 = read()
                after_step(state)
                s_after += read() - t5
                s_sumo += t5 - t4
                s_actuate += t4 - t3
                for observer in self.observers:
                    observer.stepped(self, state, k)
                if stop_when_empty and self.adapter.vehicles_expected() == 0:
                    state.steps_done = k + 1
                    state.warnings.append(f"SUMO's demand ended at t = {t + step_s:g} s, "
                                          f"before the planned {n_steps} steps")
                    break
        finally:
            self.clock.add((s_sense, s_form, s_decide, s_actuate, s_sumo, s_after))

    def _stages(self) -> list[Callable]:
        """The loop's stages in the order of ``STAGES``, each as every observer wraps it
        (the stage clock times each stage with its wrappers, sumo/observers.py)."""
        stages = []
        for name, run_stage in zip(STAGES, (self._sense, self._form, self._decide,
                                            self._actuate, self.adapter.step,
                                            self._after_step), strict=True):
            for observer in self.observers:
                wrap = getattr(observer, "wrap", None)  # an observer of the hooks alone
                if wrap is not None:
                    run_stage = wrap(name, run_stage)
            stages.append(run_stage)
        return stages

    def _sense(self, state: RunState, events: PlatoonEventLog, t: float) -> bool:
        """Who came and went, then the odometer and speed of every vehicle the fleet holds;
        True if the fleet changed."""
        fleet_changed = self.members.update(state, events, t)
        fleet, n = state.fleet, len(state.sense_ids)
        if state.sense_slots_contiguous:  # slots 0..n-1: read straight into the fleet
            self.adapter.sense(state.sense_ids, *fleet.sensed_views(n))
        else:
            if self._odometer.size != n:
                self._odometer, self._speed = np.zeros(n), np.zeros(n)
            self.adapter.sense(state.sense_ids, self._odometer, self._speed)
            fleet.set_sensed(state.sense_slots, self._odometer, self._speed)
        return fleet_changed

    def _form(self, state: RunState, events: PlatoonEventLog, t: float, k: int,
              fleet_changed: bool) -> None:
        """Who follows whom (every ``formation_every_steps``, or when the fleet changed);
        the speed limits where the CAVs drive, once a second; the caps of CAVs opening a
        gap for a merger."""
        fleet = state.fleet
        if k % state.plan.formation_every_steps == 0 or fleet_changed:
            self.members.form(state, events, t)
        elif fleet.controlled_changed:  # the usual step: nothing to refresh, no call
            self.members.refresh_controlled(state)
        if self._limits_every and k % self._limits_every == 0 and state.controlled_ids:
            self.members.road.refresh_speed_limits(state)
        if self._opening_gaps:
            fleet.set_merge_caps(*self.gaps.caps(fleet))

    def _decide(self, state: RunState, log: EngineLog, events: PlatoonEventLog, t: float,
                k: int) -> np.ndarray:
        """The fleet's step: the next speed of every controlled CAV; its mode events and
        SUMO's overrules logged."""
        fleet = state.fleet
        if self.options.io_only:  # benchmark of the coupling alone: hold every speed, no law
            return fleet.speed_mps[state.controlled_slots]
        if self.options.comm_outages:
            fleet.silence(self._silent(state, t))
        if state.actor_accels_mps2 is not None:  # a profile leader's own, broadcast
            result = fleet.step(state.actor_accels_mps2[:, k], state.actor_slots)
        else:
            result = fleet.step()
        comm_events = fleet.take_comm_events()
        if comm_events:
            events.add(t, fleet, comm_events)
        if result.overruled.size:
            self.overrules.add(t, fleet, result.overruled, fleet.authority,
                               self.adapter.overrule_context)
        if fleet.controlled_changed:  # a degradation may re-plan inside the step
            self.members.refresh_controlled(state)
        ctrl = state.controlled_slots
        if log.enabled:
            log.add(t, state.controlled_ids, result.command_mps2[ctrl],
                    result.spacing_error_m[ctrl])
        return result.controlled_next_speed_mps

    def _actuate(self, state: RunState, target: np.ndarray, k: int) -> None:
        """The controlled CAVs' next speeds; a profile leader's is its profile's (one
        call to the adapter for both, in that order)."""
        if state.actor_ids:
            self.adapter.set_speeds(state.controlled_ids + state.actor_ids,
                                    target.tolist() + state.actor_speeds_mps[:, k + 1].tolist())
        else:
            self.adapter.set_speeds(state.controlled_ids, target)

    def _silent(self, state: RunState, t: float) -> list[int]:
        """The slots of the scripted outages' senders silent at ``t`` (a few per run)."""
        slot_of = state.fleet.slot_of
        return [slot_of[vid] for vid, start_s, end_s in self.options.comm_outages
                if start_s <= t < end_s and vid in slot_of]

    def _after_step(self, state: RunState) -> None:
        new = self.adapter.new_collisions()
        if new:
            state.collisions.extend(new)
            if self.options.fail_on_collision:
                c = new[0]
                raise SimulationError(
                    f"collision at t = {c.time_s:g} s: {c.collider} ran into {c.victim} on "
                    f"{c.lane} at {c.position_m:.2f} m (--fail-on-collision)")

    def _incidents(self, state: RunState, watch: IncidentWatch, manifest: dict) -> str:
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

    def _where(self, state: RunState, what: str) -> str:
        t = state.start_time_s + state.steps_done * self.scenario.step_s
        return f"{what} at step {state.steps_done} (t = {t:g} s)"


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

