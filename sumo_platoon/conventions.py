"""Named convention sets: the readings of the paper that the project offers by one name.

A set is a list of separately named options, each a scenario key (what is simulated) or
a measure convention (how a run is measured). ``default`` is the physically right
reading (docs/measures.md, "Convention sets"); ``paper`` is the reading that reproduces
Tables 2, 3 and 6 (REPRODUCTION.md, its second generated block); ``paper-euler`` is the
same with the Euler lag for the jerk (it misses Table 3's Scenario 2 DR by 0.2 %). A scenario selects a set
with the top-level key ``conventions = "paper"``; every option of the set is then applied
unless the scenario file (or a ``--set``) gives that key itself, so a set is a bundle of
defaults, never a lock.

The options of ``paper``, with the evidence for each (numbers in docs/measures.md):

- ``uncompensated_spacing``: every delay 0 (sensor, communication, per hop, hence g = 0),
  so the platoon sits at the uncompensated spacing L + d (CS) or L + d + h v (CTG): the
  headways that Table 2's Scenario 2 column implies (0.333 s per CS follower at 30 m/s).
- ``communicated_acceleration``: followers receive vehicle 0's acceleration as the state
  its profile gives (``leader.acceleration = "profile"``), not as the backward difference
  of its speed; a controlled vehicle's sensed acceleration already equals its lag state.
- ``lag_jerk``: J_max as the jerk of Eq. 3 at each step, (u - a) / phi (the measure's
  ``jerk_reading = "lag"``), the continuous model's own; with the previous option vehicle
  1's first-step jerk is k_a * 2.5 / phi = 4.20 (CTG, hybrid) and 2.5 / phi = 5.00 (CS),
  Table 6's Scenario 2 values, under the exact (ZOH) lag.
- ``euler_lag`` (in ``paper-euler`` instead of ``lag_jerk``): the actuation lag by forward
  Euler (``lag_method = "euler"``), under which the difference of the samples is that
  jerk; same J_max, but every Scenario 2 DR 1-1.5 % lower than under the ZOH lag.
- ``cs_vehicle1_leader``: CS followers take vehicle 1 as leader (``cs_leader = "first"``).
- ``jmax_leader``: J_max over vehicle 1 only (the measure's ``jmax_scope = "leader"``).
- ``stepped_passing``: Q's passing times on the step grid (``passing_times = "step"``): a
  rigid CS platoon then gives n / (floor(n (L + d) / (v dt)) dt), all seven of Table 2's
  Scenario 2 CS cells (``measures.outflow.quantised_rigid_outflow_vehps``).

Where a scenario's measurement position matters (Scenario 2's Q is read where the platoon
cruises at 30 m/s, before the braking), the study sets it (``studies/reproduce.py``,
``PAPER_DETECTORS_M``); it is not part of a set, since it depends on the profile.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from sumo_platoon.errors import ParameterError

ZERO_DELAYS = {"sensor_delay_s": 0.0, "communication_delay_s": 0.0,
               "leader_comm_delay_per_hop_s": 0.0, "compensation_delay_s": 0.0}


@dataclass(frozen=True)
class Option:
    name: str
    top: tuple[tuple[str, Any], ...] = ()  # top-level scenario keys (dotted for a sub-table)
    platoon: tuple[tuple[str, Any], ...] = ()  # keys of every [[platoon]] (dotted)
    measures: tuple[tuple[str, Any], ...] = ()  # MoeConventions fields


OPTIONS: dict[str, Option] = {
    "uncompensated_spacing": Option(
        "uncompensated_spacing", platoon=tuple((f"delays.{k}", v) for k, v in ZERO_DELAYS.items())),
    "communicated_acceleration": Option(
        "communicated_acceleration", top=(("leader.acceleration", "profile"),)),
    "euler_lag": Option("euler_lag", top=(("lag_method", "euler"),)),
    "cs_vehicle1_leader": Option("cs_vehicle1_leader", platoon=(("cs_leader", "first"),)),
    "jmax_leader": Option("jmax_leader", measures=(("jmax_scope", "leader"),)),
    "stepped_passing": Option("stepped_passing", measures=(("passing_times", "step"),)),
    "lag_jerk": Option("lag_jerk", measures=(("jerk_reading", "lag"),)),
}

CONVENTION_SETS: dict[str, tuple[str, ...]] = {
    "default": (),
    "paper": ("uncompensated_spacing", "communicated_acceleration", "lag_jerk",
              "cs_vehicle1_leader", "jmax_leader", "stepped_passing"),
    # the first composition: the Euler lag instead of the lag-state jerk; it gives
    # the same J_max but every Scenario 2 DR 1-1.5 % lower (REPRODUCTION.md)
    "paper-euler": ("uncompensated_spacing", "communicated_acceleration", "euler_lag",
                    "cs_vehicle1_leader", "jmax_leader", "stepped_passing"),
}


def check_set(name: str) -> tuple[Option, ...]:
    if name not in CONVENTION_SETS:
        raise ParameterError(f"convention set {name!r}: must be one of "
                             f"{', '.join(CONVENTION_SETS)}")
    return tuple(OPTIONS[o] for o in CONVENTION_SETS[name])


def _has(table: dict, dotted: str) -> bool:
    *path, last = dotted.split(".")
    for key in path:
        table = table.get(key)
        if not isinstance(table, dict):
            return False
    return last in table


def _put(table: dict, dotted: str, value: Any) -> None:
    *path, last = dotted.split(".")
    for key in path:
        table = table.setdefault(key, {})
    table[last] = value


def expand(raw: dict) -> dict:
    """A raw scenario dict with its ``conventions`` set's options filled in where the
    scenario does not give the key itself (a copy; ``raw`` is not changed)."""
    import copy

    name = raw.get("conventions", "default")
    options = check_set(name) if isinstance(name, str) else check_set(repr(name))
    out = copy.deepcopy(raw)
    for opt in options:
        sumo_leader = isinstance(out.get("leader"), dict) and out["leader"].get("kind") == "sumo"
        for key, value in opt.top:
            if key.startswith("leader.") and sumo_leader:
                continue  # a SUMO-driven leader's acceleration can only be sensed
            if not _has(out, key):
                _put(out, key, value)
        for table in out.get("platoon", []) if isinstance(out.get("platoon"), list) else []:
            if isinstance(table, dict):
                for key, value in opt.platoon:
                    if not _has(table, key):
                        _put(table, key, value)
    return out


def measure_conventions(name: str) -> dict[str, Any]:
    """The MoeConventions fields a convention set chooses (``{}`` for ``default``)."""
    return {k: v for opt in check_set(name) for k, v in opt.measures}
