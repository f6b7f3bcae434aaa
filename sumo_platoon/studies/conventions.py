"""Testing the conventions the paper leaves open against the paper's own tables.

Each candidate (a Scenario 1 period, a waveform, the CS-based leader choice, the lag
discretisation, a measurement position, an outflow reading, a VT-Micro convention) is run
with the reference backend (the core integrator, which the engine's tests hold SUMO to)
for every system at n = 4, 7, 10, and scored per measure by the RMS relative deviation
from the paper's cells (for TET, whose paper cells are mostly 0: the mean absolute
deviation in s) and by whether the systems come out in the paper's order. Simulations
are shared between the candidates that only change how a run is measured.
"""

from __future__ import annotations

import multiprocessing
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from sumo_platoon.studies.ranking import order_of, rank_text
from sumo_platoon.studies.tables import load_paper_tables

SYSTEMS = (("cs", 2, "cs"), ("ctg", 2, "ctg-r2"), ("ctg", 3, "ctg-r3"), ("hybrid", 2, "hybrid"))
FIT_N = (4, 7, 10)
TABLE_OF = {"Q": 2, "DR": 3, "Fuel": 4, "NOx": 4, "CO2": 4, "TET": 5, "Jmax": 6}
DEFAULT_DETECTOR_M = 2000.0


@dataclass(frozen=True)
class Candidate:
    group: str  # which convention
    label: str
    scenario: str  # "S1" or "S2"
    overrides: tuple[tuple[str, Any], ...] = ()  # scenario overrides (change the simulation)
    detector_m: float = DEFAULT_DETECTOR_M
    outflow_reading: str = "exogenous"
    vtmicro: str = "paper"


def candidates() -> list[Candidate]:
    out = [Candidate(f"{scen} baseline (the defaults)", "defaults", scen) for scen in ("S1", "S2")]
    for period in (5.0, 8.0, 12.0, 16.0, 20.0, 40.0):
        out.append(Candidate("S1 period (sine, decelerate first)", f"{period:g} s", "S1",
                             (("leader.profile.period_s", period),)))
    out.append(Candidate("S1 waveform (period 10 s)", "square acceleration", "S1",
                         (("leader.profile.waveform", "square"),)))
    out.append(Candidate("S1 first half-period (period 10 s)", "accelerate first", "S1",
                         (("leader.profile.first", "accelerate"),)))
    for scen in ("S1", "S2"):
        out.append(Candidate(f"{scen} CS-based leader", "first (vehicle 1)", scen,
                             (("platoon.cs_leader", "first"),)))
        out.append(Candidate(f"{scen} lag discretisation", "euler", scen,
                             (("lag_method", "euler"),)))
        out.append(Candidate(f"{scen} vehicle 0's acceleration", "not broadcast", scen,
                             (("platoon.exogenous_acceleration_known", False),)))
        for pos in (1000.0, 1500.0, 2500.0, 3500.0):
            out.append(Candidate(f"{scen} measurement position (m from the start at 500 m)",
                                 f"{pos - 500:g} m", scen, detector_m=pos))
        for reading in ("paper", "gaps", "inclusive"):
            out.append(Candidate(f"{scen} outflow reading", reading, scen, outflow_reading=reading))
        out.append(Candidate(f"{scen} VT-Micro convention", "physical", scen, vtmicro="physical"))
    return out


def _simulate(job: tuple[str, str, int, tuple]) -> tuple[tuple, dict]:
    from sumo_platoon.core.integrator import simulate
    from sumo_platoon.core.profiles import profile_from_dict
    from sumo_platoon.studies.reproduce import scenarios_dir
    from sumo_platoon.studies.sweep import SweepPoint, point_scenario

    scen, label, n, overrides = job
    base = scenarios_dir() / f"scenario{scen[1]}-{label}.toml"
    sc = point_scenario(SweepPoint(0, base, {}, {"platoon.n": n, **dict(overrides)}, "reference"))
    frame = simulate([p.params for p in sc.platoons], profile_from_dict(dict(sc.leader.profile)),
                     sc.duration_s, step_s=sc.step_s, lag_method=sc.lag_method,
                     step_method=sc.step_method, chained=sc.chained,
                     start_position_m=sc.start_position_m,
                     leader_acceleration=sc.leader.acceleration)
    return job, {"frame": frame, "platoons": [p.params for p in sc.platoons], "step_s": sc.step_s}


def _measure(sim: dict, c: Candidate) -> dict[str, float]:
    from sumo_platoon.core.topology import build_topology
    from sumo_platoon.measures.moe import compute_moe

    frame = sim["frame"]
    topo = build_topology(sim["platoons"])
    fcd = pd.DataFrame({"time_s": frame["time_s"], "vehicle": frame["vehicle"],
                        "x_m": frame["position_m"], "speed_mps": frame["speed_mps"],
                        "accel_mps2": frame["accel_mps2"]})
    moe = compute_moe(fcd, topo.roles(), detector_position_m=c.detector_m, step_s=sim["step_s"],
                      vehicle_length_m=dict(zip(topo.vehicle_ids, topo.length_m.tolist(), strict=True)),
                      outflow_reading=c.outflow_reading, vtmicro_convention=c.vtmicro)
    row = moe[moe["scope"] == "system"].iloc[0]
    sp = "_paper" if c.vtmicro == "paper" else ""
    fuel, nox, co2 = (f"fuel{sp}", f"NOx{sp}", f"CO2{sp}") if sp else ("fuel_L", "NOx_g", "CO2_g")
    return {"Q": row["Q_vehps"], "DR": row["DR"], "Jmax": row["Jmax_mps3"], "TET": row["TET_s"],
            "Fuel": row[fuel], "NOx": row[nox], "CO2": row[co2]}


def run_convention_study(jobs: int = 2, n_values: Sequence[int] = FIT_N,
                         cands: Sequence[Candidate] | None = None) -> pd.DataFrame:
    """One row per candidate and measure: rms_rel_dev (or mean_abs_dev for TET), same_order,
    our order and the paper's (both from the means over ``n_values``)."""
    cands = list(cands or candidates())
    sims_needed = sorted({(c.scenario, label, n, c.overrides)
                          for c in cands for _, _, label in SYSTEMS for n in n_values}, key=str)
    if jobs > 1:
        with multiprocessing.get_context("fork").Pool(jobs) as pool:
            sims = dict(pool.map(_simulate, sims_needed, chunksize=4))
    else:
        sims = dict(map(_simulate, sims_needed))
    paper = load_paper_tables()
    paper = paper[paper["platoons"] == 1].set_index(["table", "moe", "scenario", "system", "r", "n"])["value"]
    rows = []
    for c in cands:
        values: dict[str, dict[tuple[str, int], list[tuple[float, float]]]] = {}
        for system, r, label in SYSTEMS:
            for n in n_values:
                got = _measure(sims[(c.scenario, label, n, c.overrides)], c)
                for moe, v in got.items():
                    p = float(paper.loc[(TABLE_OF[moe], moe, c.scenario, system, r, str(n))])
                    values.setdefault(moe, {}).setdefault((system, r), []).append((float(v), p))
        for moe, per_system in values.items():
            pairs = np.array([vp for vs in per_system.values() for vp in vs])
            ours, ref = pairs[:, 0], pairs[:, 1]
            if moe == "TET":
                score, kind = float(np.nanmean(np.abs(ours - ref))), "mean_abs_dev"
            else:
                score, kind = float(np.sqrt(np.nanmean(((ours - ref) / ref) ** 2))), "rms_rel_dev"
            mean_ours = {k: float(np.mean([a for a, _ in vs])) for k, vs in per_system.items()}
            mean_paper = {k: float(np.mean([b for _, b in vs])) for k, vs in per_system.items()}
            o, p = rank_text(mean_ours, moe), rank_text(mean_paper, moe)
            rows.append({"group": c.group, "candidate": c.label, "scenario": c.scenario,
                         "moe": moe, "score": score, "score_kind": kind,
                         "same_order": order_of(o) == order_of(p), "ours": o, "paper": p})
    return pd.DataFrame(rows)


def convention_markdown(table: pd.DataFrame, measures: Sequence[str] = ("Q", "DR", "Jmax", "Fuel", "NOx", "TET")) -> str:
    """Per candidate, each measure's score, '*' where the systems come out in the paper's
    order. Scores: RMS relative deviation (TET: mean absolute deviation, s)."""
    wide = table.pivot_table(index=["group", "candidate"], columns="moe", values="score",
                             aggfunc="first", sort=False)
    order = table.pivot_table(index=["group", "candidate"], columns="moe", values="same_order",
                              aggfunc="first", sort=False)
    header = ["convention", "candidate"] + list(measures)
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for (group, cand), row in wide.iterrows():
        cells = []
        for m in measures:
            v = row.get(m, np.nan)
            star = "*" if bool(order.loc[(group, cand)].get(m, False)) else ""
            cells.append("n/a" if not np.isfinite(v) else
                         (f"{v:.2f} s{star}" if m == "TET" else f"{100 * v:.0f} %{star}"))
        lines.append("| " + " | ".join([group, cand] + cells) + " |")
    return "\n".join(lines) + "\n"


def write_convention_study(out_dir: Path, jobs: int = 2) -> tuple[pd.DataFrame, str]:
    from sumo_platoon.atomic import write_text_atomic

    table = run_convention_study(jobs=jobs)
    write_text_atomic(Path(out_dir) / "conventions.csv", table.to_csv(index=False))
    md = convention_markdown(table)
    write_text_atomic(Path(out_dir) / "conventions.md", md)
    return table, md
