"""What a finished run's "ok" does not say by itself: the status notes.

A run that completes is "ok" (its data are valid), but two outcomes are not what a user who
only reads the status line would assume, so the manifest's ``status_notes`` (and the CLI's
summary line) name them:

- ``stability``: the pre-check finds the loop as it runs, at the run's step, unstable (a
  pole of the sampled loop outside the unit circle) or amplifying the tail
  (|a_n/a_0| > 1; precheck.py, ``discrete_*``). Measured: interpolated delays at SUMO's
  default 1 s step gave |a_n/a_0| = 12.9 and 18 collisions under a plain "ok".
- ``no_cav_driven``: the engine drove no CAV at all (every CAV departs after the end, or
  before ``begin``, where SUMO drops it), so the run measured SUMO alone.

An unstable platoon is a legitimate study and an empty one a legitimate check, so neither
fails the run; both are said.
"""

from __future__ import annotations

from sumo_platoon.errors import SumoPlatoonError
from sumo_platoon.manifest import COMPLETED


def stability_notes(scenario) -> list[dict]:
    """The pre-check's findings on the loop as run at the scenario's step, as notes."""
    from sumo_platoon.precheck import DISCRETE_LOCAL, DISCRETE_TAIL, precheck

    try:
        findings = precheck(scenario)
    except SumoPlatoonError:  # the pre-check refuses nothing here: the run already ran
        return []
    found = [f for f in findings if f.condition in (DISCRETE_LOCAL, DISCRETE_TAIL)]
    if not found:
        return []
    worst = min(found, key=lambda f: f.margin)
    what = ("diverges" if worst.condition == DISCRETE_LOCAL else
            f"amplifies the tail, |a_n/a_0| = {1.0 - worst.margin:.4g}")
    return [{"kind": "stability",
             "short": f"the loop as run at step {scenario.step_s:g} s {what}",
             "message": "the pre-check finds the loop as run unstable at the run's step: "
                        + "; ".join(f.message for f in found),
             "findings": [f.condition for f in found]}]


def no_cav_note(scenario, manifest: dict) -> list[dict]:
    """A note when the engine drove no CAV."""
    if manifest.get("vehicles_driven", 0) > 0:
        return []
    declared = sorted(name for name, _ in (*scenario.cav_types, *scenario.cav_vehicles))
    who = (f"no vehicle of the CAV declarations ({', '.join(declared)})" if declared
           else "no CAV")
    begin = manifest.get("control_start_s")
    when = "" if begin is None else (
        f" from t = {begin:g} s to {begin + manifest.get('simulated_s', 0.0):g} s")
    return [{"kind": "no_cav_driven", "short": "no CAV driven",
             "message": f"no CAV was driven: {who} was in the network{when} (SUMO drops a "
                        f"vehicle that departs before begin; one that departs after the end "
                        f"never comes); the run measured SUMO's own drivers only"}]


def status_notes(scenario, manifest: dict) -> list[dict]:
    """The notes of a completed run (empty for a failed one: its reason says it)."""
    if manifest.get("status") not in COMPLETED:
        return []
    return [*stability_notes(scenario), *no_cav_note(scenario, manifest)]


def status_line(manifest: dict) -> str:
    """``ok``, or ``ok, but`` and each note's short form: the status the CLI prints; a run
    with incidents says ``incidents`` and the first one (sumo/incidents.py)."""
    from sumo_platoon.sumo.incidents import first_line

    notes = manifest.get("status_notes") or []
    status = str(manifest.get("status"))
    if status == "incidents" and isinstance(manifest.get("incidents"), dict):
        status = first_line(manifest["incidents"])
    if not notes:
        return status
    return f"{status}, but " + "; ".join(n["short"] for n in notes)
