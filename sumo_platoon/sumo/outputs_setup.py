"""What SUMO is started with: the generated routes and detector files and the command line.

Every file SUMO writes goes first into the run folder's staging directory ``.incomplete/``
and is moved into the run folder only once SUMO has closed it (``RunFiles.publish``), so a
run that is killed never leaves a truncated ``fcd.parquet`` that looks complete. The
detector file names its outputs by bare file name: SUMO resolves them next to the
additional file, so the same ``detectors.add.xml`` is valid in both places.

The SUMO options and command line (which are the user's, which the project's, and why)
are ``sumo/options.plan_sumo_run``; the run folder's paths, ``run_files.RunFiles``.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from xml.sax.saxutils import quoteattr

import numpy as np

from sumo_platoon.errors import ScenarioError
from sumo_platoon.scenario.model import Scenario
from sumo_platoon.scenario.network_info import NetworkInfo

CAV_VCLASS = "custom1"
CAV_MAX_SPEED_MPS = 60.0
# Speed mode 32 ignores accel/decel, but SUMO still warns of "emergency braking" beyond
# emergencyDecel: a value no control law reaches keeps sumo.log for real problems. decel
# (and so apparentDecel) stays physical because SUMO-driven followers of a CAV read it.
CAV_ACCEL_MPS2 = 100.0
CAV_DECEL_MPS2 = 9.0
CAV_EMERGENCY_DECEL_MPS2 = 1000.0


def position_label(position_m: float) -> str:
    """3000.0 -> '3000', 1234.5 -> '1234.5': the detector's part of a file name."""
    if float(position_m).is_integer():
        return str(int(position_m))
    return f"{position_m:.3f}".rstrip("0")


@dataclass(frozen=True)
class Detector:
    position_m: float  # along the corridor
    lane: str
    lane_position_m: float
    e1_id: str
    instant_id: str
    e1_file: str
    instant_file: str

    def as_dict(self) -> dict:
        return {
            "position_m": self.position_m, "lane": self.lane,
            "lane_position_m": self.lane_position_m, "e1": self.e1_file,
            "instant": self.instant_file,
        }


# -- detectors --------------------------------------------------------------------------
def plan_detectors(scenario: Scenario, net: NetworkInfo) -> list[Detector]:
    out = []
    for pos in scenario.detectors.positions_m:
        try:
            edge, lane_pos = net.edge_at(float(pos))
        except ValueError:
            raise ScenarioError(
                f"detector position {pos} m is off the corridor (0..{net.length_m:g} m)",
                file=str(scenario.source) if scenario.source else None,
                key="detectors.positions_m",
            ) from None
        label = position_label(float(pos))
        out.append(Detector(
            position_m=float(pos), lane=f"{edge}_{scenario.cav_lane_index}",
            lane_position_m=float(lane_pos), e1_id=f"e1_{label}", instant_id=f"instant_{label}",
            e1_file=f"e1_{label}.xml", instant_file=f"instant_{label}.xml",
        ))
    return out


def detectors_xml(detectors: Sequence[Detector], interval_s: float) -> str:
    lines = ["<additional>"]
    for d in detectors:
        lines.append(
            f'    <inductionLoop id="{d.e1_id}" lane="{d.lane}" pos="{d.lane_position_m!r}" '
            f'period="{interval_s!r}" file="{d.e1_file}"/>'
        )
        lines.append(
            f'    <instantInductionLoop id="{d.instant_id}" lane="{d.lane}" '
            f'pos="{d.lane_position_m!r}" file="{d.instant_file}"/>'
        )
    lines.append("</additional>")
    return "\n".join(lines) + "\n"


# -- routes -----------------------------------------------------------------------------
@dataclass(frozen=True)
class Departure:
    """One vehicle the engine inserts at t = 0."""

    vehicle_id: str
    vtype: str
    position_m: float  # corridor position of the front bumper
    speed_mps: float


def _attrs(d: dict) -> str:
    return " ".join(f"{k}={quoteattr(str(v))}" for k, v in d.items())


def cav_vtype(vtype_id: str, length_m: float, speed_factor: float, ssm: bool, *,
              action_step_s: float | None = None) -> str:
    """A CAV vType; ``action_step_s`` (the step) pins SUMO's action step so that no
    ``--default.action-step-length`` can make SUMO apply the speeds only every few steps."""
    attrs = {
        "id": vtype_id, "vClass": CAV_VCLASS, "length": repr(float(length_m)), "minGap": "0",
        "maxSpeed": repr(CAV_MAX_SPEED_MPS), "accel": repr(CAV_ACCEL_MPS2),
        "decel": repr(CAV_DECEL_MPS2), "emergencyDecel": repr(CAV_EMERGENCY_DECEL_MPS2),
        "speedFactor": repr(speed_factor), "speedDev": "0", "sigma": "0",
    }
    if action_step_s is not None:
        attrs["actionStepLength"] = repr(float(action_step_s))
    inner = '        <param key="has.ssm.device" value="true"/>\n' if ssm else ""
    return f"    <vType {_attrs(attrs)}>\n{inner}    </vType>" if inner else f"    <vType {_attrs(attrs)}/>"


def leader_vtype(vtype_id: str, length_m: float, scenario: Scenario, speed_mps: float,
                 ssm: bool) -> str:
    """The SUMO-driven exogenous vehicle: its own car-following model, on the CAV lane."""
    attrs: dict = {
        "id": vtype_id, "vClass": CAV_VCLASS, "length": repr(float(length_m)),
        # by default it cruises at its initial speed; car_following_params may say otherwise
        "maxSpeed": repr(float(speed_mps)), "speedFactor": "1", "speedDev": "0",
        "carFollowModel": scenario.leader.car_following_model,
    }
    attrs.update({k: v for k, v in scenario.leader.car_following_params.items()})
    inner = '        <param key="has.ssm.device" value="true"/>\n' if ssm else ""
    return f"    <vType {_attrs(attrs)}>\n{inner}    </vType>" if inner else f"    <vType {_attrs(attrs)}/>"


def speed_factor_for(departures: Sequence[Departure], net: NetworkInfo, cav_lane: int) -> float:
    """1, unless a CAV departs faster than the CAV lane's limit (SUMO refuses that)."""
    limit = min(e.lanes[cav_lane].speed_mps for e in net.edges)
    fastest = max((d.speed_mps for d in departures), default=0.0)
    return 1.0 if fastest <= limit else math.ceil(100.0 * fastest / limit) / 100.0 + 0.01


def routes_xml(
    scenario: Scenario,
    net: NetworkInfo,
    departures: Sequence[Departure],
    vtypes: Sequence[str],
) -> str:
    edges = " ".join(net.edge_ids)
    lines = ["<routes>", *vtypes, f'    <route id="corridor" edges="{edges}"/>']
    bg = scenario.background
    if bg is not None and bg.vehicles_per_hour_per_lane > 0:
        lines.append(
            f'    <vType id="background" vClass="passenger" maxSpeed="{bg.speed_mps!r}" '
            f'carFollowModel={quoteattr(bg.car_following_model)}/>'
        )
    edge_index = {e: k for k, e in enumerate(net.edge_ids)}
    for d in departures:
        try:
            edge, lane_pos = net.edge_at(d.position_m)
        except ValueError:
            raise ScenarioError(
                f"vehicle {d.vehicle_id} would start at {d.position_m:.2f} m, off the corridor "
                f"(0..{net.length_m:g} m): move start_position_m or shorten the platoons",
                file=str(scenario.source) if scenario.source else None, key="start_position_m",
            ) from None
        lines.append(
            f'    <vehicle id="{d.vehicle_id}" type="{d.vtype}" route="corridor" depart="0" '
            f'departEdge="{edge_index[edge]}" departPos="{lane_pos!r}" '
            f'departSpeed="{d.speed_mps!r}" departLane="{scenario.cav_lane_index}" '
            f'insertionChecks="none"/>'
        )
    if bg is not None and bg.vehicles_per_hour_per_lane > 0:
        for lane in net.general_lane_indices():
            lines.append(
                f'    <flow id="bg{lane}" type="background" route="corridor" begin="0" '
                f'end="{scenario.duration_s!r}" vehsPerHour="{bg.vehicles_per_hour_per_lane!r}" '
                f'departLane="{lane}" departSpeed="max" departPos="base"/>'
            )
    lines.append("</routes>")
    return "\n".join(lines) + "\n"


def check_finite_positions(departures: Sequence[Departure]) -> None:
    bad = [d for d in departures if not (np.isfinite(d.position_m) and np.isfinite(d.speed_mps))]
    if bad:
        raise ScenarioError(f"vehicle {bad[0].vehicle_id}: non-finite start state")
