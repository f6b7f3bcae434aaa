"""Checks made before a run: the stability conditions of each platoon, and a safe start.

A safe start: no platoon member begins with a bumper gap <= 0 at its equilibrium, and the
actuation lag's discretisation is stable (forward Euler needs step_s <= phi).

One call does it all for the command line and the sweeps::

    findings = check_before_run(scenario, strict=args.strict, warn=print_to_stderr)

``precheck`` lists every finding, ``precheck_messages`` turns them into one line each,
``enforce`` raises ``StabilityPrecheckError`` (one line, exit code 2 in the CLI) when the
run must not start: always for an unsafe start (an "error" finding), and with
``strict=True`` for any violated stability condition too (a "warning" finding).

Which conditions are checked (docs/robustness.md says why):

- hybrid: the paper's sufficient conditions, Prop. 1 (Eq. 11), Prop. 2 (Eq. 12), Prop. 3
  (Eq. 14), Prop. 4 (Eq. 18) and Prop. 5 (Eq. 14 + 18). Definition 4 is left out: by
  Appendix B no hybrid platoon satisfies it, so it would warn on every run.
- cs: Prop. 1 (local) and Prop. 3 (Eq. 14, string stable on spacing error), the
  guarantees of the leader-predecessor CS law. Definitions 4 and 5 are left out: the paper
  (section 4.2.2, Appendix B) says a CS platoon does not satisfy them, which is the point
  of the hybrid system, not a setting error.
- ctg: Prop. 2 (vehicle 1), Definition 1 (the eigenvalues of every member: Prop. 2 does
  not cover the multiple-predecessor members) and Definition 5 (Eq. 17: the tail
  attenuates the exogenous vehicle's acceleration, the guarantee a CTG platoon is tuned
  for with its time gaps).
"""

from __future__ import annotations

import functools
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace
from typing import Literal

import numpy as np

from sumo_platoon.core.topology import Topology, build_topology
from sumo_platoon.errors import SumoPlatoonError
from sumo_platoon.params import PlatoonParams
from sumo_platoon.scenario.model import Scenario
from sumo_platoon.stability import checks
from sumo_platoon.stability.grid import DEFAULT_GRID, FrequencyGrid

Severity = Literal["warning", "error"]

# the condition names of sumo_platoon.stability.checks, per system, and how a message names them
PRECHECKS: dict[str, tuple[str, ...]] = {
    "hybrid": ("prop1_local_cs", "prop2_local_ctg", "prop3_spacing_error",
               "prop4_ex_head_to_tail", "prop5_hybrid"),
    "cs": ("prop1_local_cs", "prop3_spacing_error"),
    "ctg": ("prop2_local_ctg", "definition1_eigenvalues", "definition5_exact"),
}
LABELS: dict[str, str] = {
    "prop1_local_cs": "Prop. 1, local stability on spacing error",
    "prop2_local_ctg": "Prop. 2, local stability on acceleration",
    "definition1_eigenvalues": "Definition 1, local stability",
    "prop3_spacing_error": "Prop. 3, string stability on spacing error",
    "prop4_ex_head_to_tail": "Prop. 4, ex-head-to-tail",
    "prop5_hybrid": "Prop. 5, hybrid string stability",
    "definition5_exact": "Definition 5, ex-head-to-tail",
}
# the loop as it runs (stability/discrete.py): the sampled loop's own poles, and for the
# systems whose guarantee is the tail's attenuation (hybrid, ctg) its |a_n / a_0|
DISCRETE_LOCAL = "discrete_local"
DISCRETE_TAIL = "discrete_ex_head_to_tail"
GAP_CONDITION = "equilibrium_gap"
LAG_CONDITION = "euler_lag_step"
_CHECK_FUNCTIONS = {fn.__name__: fn for fn in checks.ALL_CHECKS}


class StabilityPrecheckError(SumoPlatoonError):
    """A platoon's settings fail the pre-check and the run was refused."""

    def __init__(self, findings: Sequence[PrecheckFinding]):
        self.findings = tuple(findings)
        head = f"pre-check refused the run ({len(self.findings)} finding(s)): "
        super().__init__(head + "; ".join(f.message for f in self.findings))


@dataclass(frozen=True)
class PrecheckFinding:
    """One violated condition of one platoon (``platoon`` is 0-based, front first)."""

    platoon: int
    system: str
    size: int
    condition: str  # a check name of stability.checks, or "equilibrium_gap"
    equation: str
    label: str
    worst_frequency_rad_s: float | None  # None for an algebraic condition
    margin: float  # < 0: by how much it is violated (a gap: the bumper gap in m)
    severity: Severity
    message: str
    # what the message names first ("platoon 0 (hybrid, n=5)", "vType 'cav' (...)"); the
    # message is subject + ": " + the finding, so equal findings are told apart from it
    subject: str = ""

    def as_dict(self) -> dict:
        """For a manifest (JSON has no infinity: a non-finite margin becomes its text)."""
        d = dict(self.__dict__)
        if not math.isfinite(d["margin"]):
            d["margin"] = str(d["margin"])
        return d


def _where(index: int, params: PlatoonParams) -> str:
    return f"platoon {index} ({params.system}, n={params.size})"


@functools.lru_cache(maxsize=256)
def _stability_findings(index: int, params: PlatoonParams,
                        grid: FrequencyGrid) -> tuple[PrecheckFinding, ...]:
    # cached: a sweep prechecks the same parameters for many points
    out = []
    for name in PRECHECKS[params.system]:
        fn = _CHECK_FUNCTIONS[name]
        result = fn(params, grid) if fn in checks.FREQUENCY_CHECKS else fn(params)
        if not result.applicable or result.holds:
            continue
        at = ("" if result.worst_frequency_rad_s is None
              else f" at w = {result.worst_frequency_rad_s:.3g} rad/s")
        message = (f"{_where(index, params)}: {result.equation} ({LABELS[name]}) violated{at}, "
                   f"margin {result.margin:.3g}")
        # the note says what binds (Prop. 5), or that a_0 is unknown or |A| <= |B| (Prop. 4)
        if result.note and name in ("prop4_ex_head_to_tail", "prop5_hybrid"):
            message += f" ({result.note})"
        out.append(PrecheckFinding(
            index, params.system, params.size, name, result.equation, LABELS[name],
            result.worst_frequency_rad_s, float(result.margin), "warning", message))
    return tuple(out)


def _gap_findings(platoons: Sequence[PlatoonParams], chained: bool,
                  speed_mps: float | None, topo: Topology | None = None) -> list[PrecheckFinding]:
    at = "at standstill" if speed_mps is None else f"at the initial speed {speed_mps:g} m/s"
    speed_mps = speed_mps or 0.0
    if topo is None:
        topo = build_topology(list(platoons), chained=chained)
    has_pred = topo.predecessor >= 0
    ahead = np.where(has_pred, topo.predecessor, 0)
    # the topology's equilibrium distance is front to front; the vehicle ahead's length
    # (another platoon's, in a chained corridor) comes off it
    bumper_m = topo.equilibrium_gaps_m(speed_mps) - topo.length_m[ahead]
    out = []
    for p, params in enumerate(platoons):
        rows = np.flatnonzero(has_pred & (topo.platoon == p) & (topo.member > 0))
        bad = rows[bumper_m[rows] <= 0]
        if not bad.size:
            continue
        k = int(bad[np.argmin(bumper_m[bad])])
        gap = float(bumper_m[k])
        message = (f"{_where(p, params)}: equilibrium bumper gap of {topo.vehicle_ids[k]} behind "
                   f"{topo.vehicle_ids[topo.predecessor[k]]} is {gap:.3g} m {at} "
                   f"(must be > 0: the vehicles would start overlapping); "
                   f"raise vehicle.standstill_gap_m or the time gap")
        out.append(PrecheckFinding(p, params.system, params.size, GAP_CONDITION,
                                   "Eq. 5/8 at steady speed", "equilibrium bumper gap", None,
                                   gap, "error", message))
    return out


def _lag_findings(platoons: Sequence[PlatoonParams], step_s: float | None,
                  lag_method: str) -> list[PrecheckFinding]:
    # a[k+1] = (1 - dt/phi) a[k] + (dt/phi) u[k] flips sign every step once dt > phi: the
    # engine would refuse it at its first step, after SUMO started
    if lag_method != "euler" or step_s is None:
        return []
    out = []
    for p, params in enumerate(platoons):
        phi = params.vehicle.actuation_lag_s
        if step_s > phi:
            out.append(PrecheckFinding(
                p, params.system, params.size, LAG_CONDITION, "Eq. 3, forward Euler",
                "actuation lag discretisation", None, 1.0 - step_s / phi, "error",
                f"{_where(p, params)}: lag_method 'euler' with step_s = {step_s:g} s > phi = "
                f"vehicle.actuation_lag_s = {phi:g} s gives a[k+1] = {1.0 - step_s / phi:.3g} a[k] "
                f"+ ...: unstable; use lag_method 'zoh' or a step <= phi"))
    return out


def precheck_platoons(platoons: Sequence[PlatoonParams], initial_speed_mps: float | None = None,
                      chained: bool = True, grid: FrequencyGrid = DEFAULT_GRID,
                      step_s: float | None = None, lag_method: str = "zoh",
                      topology: Topology | None = None) -> list[PrecheckFinding]:
    """The findings for bare parameters (a sweep point, the Python API).

    ``initial_speed_mps`` None checks the gaps at 0 m/s, where they are smallest (every
    equilibrium gap grows with speed: h >= 0, g >= 0). ``step_s`` None skips the check of
    the lag discretisation. ``topology``: the one already compiled for these platoons.
    """
    findings: list[PrecheckFinding] = []
    for p, params in enumerate(platoons):
        findings.extend(_stability_findings(p, params, grid))
    findings.extend(_gap_findings(platoons, chained, initial_speed_mps, topology))
    findings.extend(_lag_findings(platoons, step_s, lag_method))
    return findings


def initial_speed_mps(scenario: Scenario) -> float | None:
    """The speed the engine starts the platoons at (None on the user-sumocfg path)."""
    if scenario.sumocfg is not None:
        return scenario.leader.initial_speed_mps
    if scenario.leader.kind == "profile":
        from sumo_platoon.scenario.corridor import corridor_of

        return corridor_of(scenario).profile.initial_speed_mps
    if scenario.leader.initial_speed_mps is not None:
        return scenario.leader.initial_speed_mps
    from sumo_platoon.scenario.network_info import read_network

    net = read_network(scenario.network, scenario.route_edges)
    return net.edges[0].lanes[scenario.cav_lane_index].speed_mps


@functools.lru_cache(maxsize=256)
def _discrete_findings(index: int, params: PlatoonParams, step_s: float, lag_method: str,
                       step_method: str, interpolate: bool,
                       leader_acceleration: str) -> tuple[PrecheckFinding, ...]:
    from sumo_platoon.stability.discrete import LoopSetting, discrete_verdict

    if lag_method == "euler" and step_s > params.vehicle.actuation_lag_s:
        return ()  # the lag finding says it already
    setting = LoopSetting(step_s, lag_method, step_method, interpolate, leader_acceleration)
    try:
        v = discrete_verdict(params, setting)
    except SumoPlatoonError:
        return ()
    where = _where(index, params)
    out = []
    if not v.locally_stable:
        out.append(PrecheckFinding(
            index, params.system, params.size, DISCRETE_LOCAL, "sampled loop, z-domain",
            "local stability of the loop as run", None, 1.0 - v.local_radius, "warning",
            f"{where}: the loop as run (step {step_s:g} s, lag {lag_method}) has a pole of "
            f"modulus {v.local_radius:.4g} >= 1: it diverges"))
    if params.system in ("hybrid", "ctg") and not v.tail_attenuates:
        out.append(PrecheckFinding(
            index, params.system, params.size, DISCRETE_TAIL, "|a_n/a_0| <= 1, sampled loop",
            "ex-head-to-tail of the loop as run", v.tail_ratio_w_rad_s,
            1.0 - v.tail_ratio_max, "warning",
            f"{where}: the loop as run (step {step_s:g} s, lag {lag_method}) amplifies the "
            f"tail: |a_n/a_0| = {v.tail_ratio_max:.4f} at w = {v.tail_ratio_w_rad_s:.3g} rad/s "
            f"(continuous model: {v.continuous_tail_ratio_max:.4f} at "
            f"{v.continuous_tail_ratio_w_rad_s:.3g} rad/s)"))
    return tuple(out)


def precheck(scenario: Scenario, grid: FrequencyGrid = DEFAULT_GRID) -> list[PrecheckFinding]:
    """Every finding for the platoons of ``scenario``, stability first, in platoon order,
    then those of the discretised loop that will run (step, lag and step method, delays,
    the leader's acceleration: ``stability/discrete.py``)."""
    if not scenario.platoons:
        return []
    from sumo_platoon.scenario.corridor import corridor_of

    found = precheck_platoons([s.params for s in scenario.platoons], initial_speed_mps(scenario),
                              scenario.chained, grid, scenario.step_s, scenario.lag_method,
                              corridor_of(scenario).topology)
    accel = getattr(scenario.leader, "acceleration", "sensed")
    for p, spec in enumerate(scenario.platoons):
        found.extend(_discrete_findings(p, spec.params, scenario.step_s, scenario.lag_method,
                                        scenario.step_method, scenario.interpolate_delays,
                                        accel if p == 0 else "sensed"))
    if scenario.sumocfg is not None:  # "platoon 1" would be the second CAV vType
        found = _renamed(found, _sumocfg_subjects(scenario))
    return found


def _subject(f: PrecheckFinding) -> str:
    return f.subject or _where(f.platoon, _Sized(f.system, f.size))


@dataclass(frozen=True)
class _Sized:  # what _where reads of a PlatoonParams
    system: str
    size: int


def precheck_messages(findings: Sequence[PrecheckFinding]) -> list[str]:
    """One line per distinct finding, prefixed by how serious it is: the same violation
    (condition, system, size checked, margin and frequency alike) of several platoons (or
    vTypes) is one line that names them all and says how many."""
    groups: dict[tuple, list[tuple[PrecheckFinding, str]]] = {}
    for k, f in enumerate(findings):
        subject = _subject(f)
        if not f.message.startswith(subject + ": "):
            groups[(k,)] = [(f, subject)]
            continue
        name, _, detail = subject.partition(" (")
        groups.setdefault((f.severity, f.condition, detail, f.message[len(subject) + 2:]),
                          []).append((f, name))
    lines = []
    for key, members in groups.items():
        f = members[0][0]
        if len(members) == 1:
            lines.append(f"{f.severity}: {f.message}")
            continue
        _, _, detail, rest = key
        names = [n for _, n in members]
        kind = names[0].split(" ", 1)[0]
        if all(n.split(" ", 1)[0] == kind and " " in n for n in names):
            label = f"{kind}s " + ", ".join(n.split(" ", 1)[1] for n in names)
        else:
            kind, label = "platoon", ", ".join(names)
        lines.append(f"{f.severity}: {label} ({detail}: {rest} (the same finding for "
                     f"{len(members)} {kind}s)")
    return lines


def _sumocfg_subjects(scenario: Scenario) -> list[str]:
    """What a user's sumocfg calls each of scenario.platoons: the vType (or the vehicle)
    that declares it, with the size checked: the largest platoon such a CAV heads."""
    from sumo_platoon.scenario.sumocfg import DEFAULT_MAX_SIZE

    named = [("vType", n) for n, _ in scenario.cav_types] + [
        ("vehicle", n) for n, _ in scenario.cav_vehicles]
    return [f"{kind} {name!r} ({spec.params.system}, checked at n = {spec.params.size}, the "
            f"largest platoon it heads: platoon.n, {DEFAULT_MAX_SIZE} if unset)"
            for (kind, name), spec in zip(named, scenario.platoons, strict=False)]


def _renamed(findings: list[PrecheckFinding], subjects: list[str]) -> list[PrecheckFinding]:
    out = []
    for f in findings:
        old = _where(f.platoon, _Sized(f.system, f.size))
        if f.platoon < len(subjects) and f.message.startswith(old):
            new = subjects[f.platoon]
            f = replace(f, subject=new, message=new + f.message[len(old):])
        out.append(f)
    return out


def enforce(findings: Sequence[PrecheckFinding], strict: bool = False) -> None:
    """Raise StabilityPrecheckError if the run must not start.

    An unsafe start ("error") always refuses; a violated stability condition ("warning")
    refuses only with ``strict``.
    """
    refused = [f for f in findings if strict or f.severity == "error"]
    if refused:
        raise StabilityPrecheckError(refused)


def check_before_run(scenario: Scenario, strict: bool = False,
                     warn: Callable[[str], None] | None = None) -> list[PrecheckFinding]:
    """precheck + a warning line per finding through ``warn`` + enforce, in one call."""
    findings = precheck(scenario)
    if warn is not None:
        for line in precheck_messages(findings):
            warn(line)
    enforce(findings, strict)
    return findings
