"""The manifest's summary of a run: its status and counts, the authority of its commands,
its communication and timing, its vehicles, and the stability findings of the platoons it
formed (one warning line per finding)."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING

from sumo_platoon import manifest as mf
from sumo_platoon.core.authority import share

if TYPE_CHECKING:
    from sumo_platoon.sumo.engine import RunOptions
    from sumo_platoon.sumo.gap_opening import GapOpening
    from sumo_platoon.sumo.run_state import RunState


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


def vehicle_records(state: RunState) -> list[dict]:
    """The declared vehicles (p{platoon}.v{member}) of a corridor scenario, else every
    vehicle the engine drove or looked at, with its first platoon and place."""
    if state.plan.declared_records:
        return [{**r, **(_authority_record(state, r["id"]) if r["role"] == "member" else {})}
                for r in state.plan.declared_records]
    return [{"platoon": -1, "member": 0, **r,
             **(_authority_record(state, r["id"]) if r["kind"] == "cav" else {})}
            for r in state.records.values()]


def _authority_record(state: RunState, vid: str) -> dict:
    commanded, overruled, emergencies = state.fleet.authority_of(vid)
    return {"commanded_steps": commanded, "overruled_steps": overruled,
            "emergency_steps": emergencies, "authority": share(commanded, overruled)}


def run_summary(state: RunState, status: str, reason: str | None, wall_s: float, *,
                step_s: float, options: RunOptions, gaps: GapOpening,
                first_emergency: dict | None, timing_s: dict[str, float]) -> dict:
    """The manifest's entries of a finished run (``timing_s``: seconds per loop stage)."""
    steps = state.steps_done
    n = max(len(state.controlled_ids), 1)
    return {
        "status": status,
        "reason": reason,
        "finished_utc": mf.now_iso(),
        "wall_time_s": wall_s,
        "steps": steps,
        "steps_planned": state.n_steps,
        "simulated_s": steps * step_s,
        "control_start_s": state.start_time_s,
        "vehicles_driven": sum(1 for r in state.records.values() if r["kind"] == "cav"),
        "collision_braking_vehicle_steps": state.fleet.collision_brakings,
        "authority": _authority_summary(state, first_emergency),
        "gap_opening": {"vehicle_steps": gaps.yield_steps,
                        "mergers_helped": len(gaps.mergers_helped)},
        "us_per_vehicle_step": 1e6 * wall_s / max(steps * n, 1),
        "sense_method": options.sense_method,
        "io_only": options.io_only,
        # seconds spent in each stage of the step loop, and per vehicle-step in us
        "timing_s": dict(timing_s),
        "timing_us_per_vehicle_step": {
            key: 1e6 * value / max(steps * n, 1) for key, value in timing_s.items()},
        "collisions": [c.__dict__ for c in state.collisions],
        "n_collisions": len(state.collisions),
        "warnings": state.warnings,
        **({"comm": _comm_summary(state, options.comm_outages)}
           if state.fleet.comm is not None else {}),
    }


def _authority_summary(state: RunState, first_emergency: dict | None) -> dict:
    """The share of the run's driven vehicle-steps whose command SUMO applied, the lowest
    of any vehicle, and SUMO's emergency brakings (overrules.csv has each)."""
    a = state.fleet.authority
    per_vehicle = [share(*state.fleet.authority_of(r["id"])[:2])
                   for r in state.records.values() if r["kind"] == "cav"]
    per_vehicle = [x for x in per_vehicle if x == x]
    return {"run": share(a.total_commanded, a.total_overruled),
            "lowest_vehicle": min(per_vehicle) if per_vehicle else float("nan"),
            "commanded_vehicle_steps": a.total_commanded,
            "overruled_vehicle_steps": a.total_overruled,
            "emergency_vehicle_steps": a.total_emergencies,
            "first_emergency": first_emergency}


def _comm_summary(state: RunState, outages) -> dict:
    fleet = state.fleet
    driven = max(fleet.controlled_steps, 1)
    return {"params": {k: v for k, v in fleet.comm.params.__dict__.items()},
            "degraded_vehicle_steps": fleet.degraded_steps,
            "floored_vehicle_steps": fleet.floored_steps,
            "controlled_vehicle_steps": driven,
            "share_degraded": fleet.degraded_steps / driven,
            "outages": [list(o) for o in outages]}
