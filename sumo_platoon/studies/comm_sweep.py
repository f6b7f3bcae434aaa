"""The loss sweep of issue 15: Scenario 2, three systems, loss 0-50 %, independent and bursty.

Every run goes through the reference loop with communication (``comm/sim.py``), not SUMO:
the SUMO engine's controller does not read message ages yet (docs/communication.md says
what it needs). Each run's MOEs follow the paper's definitions over members 1..n with the
project's measure functions: DR (a_n against a_0), fuel and emissions (VT-Micro,
physical convention), TET/TIT (TTC* of ``measures.ttc``), J_max, outflow Q (reading
"exogenous", at the position vehicle 0 reaches at ``q_at_s``), plus collisions, the
smallest gap and the share of vehicle-time degraded.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import pandas as pd

from sumo_platoon.comm.params import CommParams
from sumo_platoon.comm.sim import CommRun, simulate_comm
from sumo_platoon.core.profiles import profile_from_dict
from sumo_platoon.errors import ParameterError
from sumo_platoon.measures import jerk, outflow, ttc, vtmicro
from sumo_platoon.measures.dampening import dampening_ratio
from sumo_platoon.presets import preset

SYSTEMS = ("hybrid-5.2", "cs-5.2", "ctg-r2-5.2")
LOSSES = (0.0, 0.05, 0.1, 0.2, 0.3, 0.4, 0.5)
BURSTS = ("independent", 5.0, 10.0)  # mean burst length in messages (Gilbert chain)
MOE_COLUMNS = ("DR", "fuel", "CO2", "NOx", "TET_s", "TIT", "Jmax_mps3", "Q_vehps", "collisions",
               "min_gap_m", "degraded_share")


@dataclass(frozen=True)
class SweepPoint:
    system: str
    loss: float
    burst: str | float
    seed: int

    def comm(self, base: CommParams) -> CommParams:
        fields = {k: getattr(base, k) for k in base.__dataclass_fields__}
        fields["seed"] = self.seed
        if self.loss == 0.0:
            fields.update(loss_model="none", loss_probability=0.0)
        elif self.burst == "independent":
            fields.update(loss_model="bernoulli", loss_probability=self.loss)
        else:
            fields.update(loss_model="gilbert_elliott", loss_probability=self.loss,
                          mean_burst_length=float(self.burst))
        return CommParams(**fields)


def run_moe(run: CommRun, step_s: float, q_at_m: float) -> dict[str, float]:
    """The MOEs of one single-platoon run (vehicle 0 exogenous, members 1..n)."""
    members = run.topology.controlled
    speed, accel = run.speed_mps[:, members], run.accel_mps2[:, members]
    gap = run.gap_m()[:, members]
    pred = run.topology.predecessor[members]
    t = ttc.ttc_s(gap, run.speed_mps[:, members], run.speed_mps[:, pred])
    totals = vtmicro.totals(speed, accel, step_s)
    passing = [outflow.crossing_times_s(run.time_s, run.position_m[:, k], q_at_m)
               for k in [int(run.topology.exogenous[0]), *members.tolist()]]
    return {
        "DR": dampening_ratio(run.accel_mps2[:, members[-1]], run.accel_mps2[:, run.topology.exogenous[0]]),
        "fuel": totals["fuel"], "CO2": totals["CO2"], "NOx": totals["NOx"],
        "TET_s": ttc.tet_s(t, step_s), "TIT": ttc.tit(t, step_s),
        "Jmax_mps3": float(np.nanmax(jerk.max_jerk_by_column_mps3(accel, step_s))),
        "Q_vehps": outflow.outflow_vehps(np.array(passing)),
        "collisions": int(np.count_nonzero(np.nanmin(gap, axis=0) < 0.0)),
        "min_gap_m": float(np.nanmin(gap)),
        "degraded_share": float(run.degraded[:, members].mean()),
    }


def comm_sweep(systems: Sequence[str] = SYSTEMS, losses: Sequence[float] = LOSSES,
               bursts: Sequence[str | float] = BURSTS, seeds: Sequence[int] = (0, 1, 2),
               base: CommParams | None = None, duration_s: float = 120.0, step_s: float = 0.1,
               q_at_s: float = 100.0, progress=None) -> pd.DataFrame:
    """One row per (system, loss, burst, seed) with the MOEs of ``MOE_COLUMNS``.

    Loss 0 is run once per system and seed (no burst to speak of), labelled burst "none".
    """
    base = base or CommParams()
    for loss in losses:
        if not 0.0 <= loss < 1.0:
            raise ParameterError(f"loss {loss!r}: must be in [0, 1)")
    profile = profile_from_dict({"name": "scenario2"})
    points = []
    for system in systems:
        preset(system)  # unknown names refused before any run
        for seed in seeds:
            for loss in losses:
                for burst in (("none",) if loss == 0.0 else bursts):
                    points.append(SweepPoint(system, float(loss), burst, int(seed)))
    rows = []
    for n, point in enumerate(points):
        run = simulate_comm(preset(point.system), profile, duration_s, point.comm(base), step_s)
        # vehicle 0 drives the same profile in every run, so the position is the same for all
        q_at_m = float(np.interp(q_at_s, run.time_s, run.position_m[:, run.topology.exogenous[0]]))
        rows.append({"system": point.system, "loss": point.loss, "burst": str(point.burst),
                     "seed": point.seed, **run_moe(run, step_s, q_at_m),
                     "degrade_events": sum(e["event"] == "degraded" for e in run.events)})
        if progress is not None:
            progress(n + 1, len(points))
    return pd.DataFrame(rows)


def summarise(table: pd.DataFrame) -> pd.DataFrame:
    """Mean over seeds per (system, burst, loss); the loss-0 rows are repeated under every burst."""
    zero = table[table["burst"] == "none"]
    parts = [table[table["burst"] != "none"]]
    for burst in table.loc[table["burst"] != "none", "burst"].unique():
        parts.append(zero.assign(burst=burst))
    full = pd.concat(parts, ignore_index=True)
    cols = [*MOE_COLUMNS, "degrade_events"]
    return (full.groupby(["system", "burst", "loss"], sort=True)[cols].mean().reset_index())
