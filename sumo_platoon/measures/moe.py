"""All measures of effectiveness of one run, as one tidy table.

``compute_moe`` turns a run's FCD (and, when available, SUMO's passing events at the
measurement position) and the vehicle roles into one row per platoon plus one row for the
whole system. Which vehicles each measure uses:

- the platoon's members 1..n (``member >= 1``) carry fuel, emissions, TET, TIT and J_max
  (Table 4's totals grow by one vehicle's worth per member, so vehicle 0 is not in them);
- the platoon's vehicle 0 is the vehicle just ahead of member 1 in road order: the
  exogenous vehicle, or in a chained corridor the tail of the platoon ahead. It opens the
  outflow interval and is the reference of DR (a_n / a_0);
- every member's TTC is taken to its predecessor (the vehicle just ahead in road order);
- the system row takes every member of every platoon, vehicle 0 of the first platoon and
  the last vehicle of the corridor.

Road order is the order of ``vehicles`` (front first), as the run manifest lists them.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np
import pandas as pd

from sumo_platoon.errors import OutputReadError, ParameterError
from sumo_platoon.measures import jerk, outflow, ttc, vtmicro
from sumo_platoon.measures.dampening import dampening_ratio
from sumo_platoon.measures.route_position import route_positions_m, start_positions_from_manifest

SPECIES_COLUMNS = vtmicro.SPECIES
JMAX_SCOPES = ("members", "leader")


@dataclass(frozen=True)
class MoeConventions:
    """The choices the paper leaves open, with their defaults (docs/measures.md)."""

    outflow_reading: str = outflow.DEFAULT_OUTFLOW_READING
    vtmicro_convention: str = "physical"
    tit_form: str = "paper"
    ttc_star_s: float = ttc.DEFAULT_TTC_STAR_S
    # J_max (Eq. 37) over every member ("members") or over member 1 alone ("leader", the
    # reading under which Table 6's Scenario 1 order is the paper's; docs/measures.md)
    jmax_scope: str = "members"
    # passing times of Q: SUMO's interpolated detector events, or on the step grid ("step",
    # from the FCD; the reading of Table 2's Scenario 2 column, docs/measures.md)
    passing_times: str = "interpolated"
    # J_max from the difference of the accelerations ("difference", Eq. 37 on the samples)
    # or as the jerk of Eq. 3 at each step, (u - a) / phi ("lag"; needs each member's lag)
    jerk_reading: str = "difference"

    def __post_init__(self) -> None:
        if self.jmax_scope not in JMAX_SCOPES:
            raise ParameterError(f"jmax_scope {self.jmax_scope!r}: must be one of "
                                 f"{', '.join(JMAX_SCOPES)}")
        outflow.check_reading(self.outflow_reading)
        outflow.check_passing(self.passing_times)
        if self.jerk_reading not in jerk.JERK_READINGS:
            raise ParameterError(f"jerk_reading {self.jerk_reading!r}: must be one of "
                                 f"{', '.join(jerk.JERK_READINGS)}")
        vtmicro.check_convention(self.vtmicro_convention)
        if self.tit_form not in ttc.TIT_FORMS:
            raise ParameterError(f"TIT form {self.tit_form!r}: must be one of {', '.join(ttc.TIT_FORMS)}")
        if not (np.isfinite(self.ttc_star_s) and self.ttc_star_s > 0):
            raise ParameterError(f"ttc_star_s = {self.ttc_star_s!r}: TTC* must be finite and > 0")


def moe_column(name: str, conventions: MoeConventions | None = None) -> str:
    """Column of ``compute_moe``'s table holding the paper's measure ``name``
    (Q, DR, Fuel, HC, CO, NOx, CO2, TET, TIT, Jmax), under ``conventions``."""
    c = conventions or MoeConventions()
    fixed = {"Q": "Q_vehps", "DR": "DR", "TET": "TET_s", "Jmax": "Jmax_mps3",
             "TIT": "TIT" if c.tit_form == "paper" else "TIT_s2"}
    if name in fixed:
        return fixed[name]
    species = {"fuel": "fuel", "hc": "HC", "co": "CO", "nox": "NOx", "co2": "CO2"}.get(name.lower())
    if species is None:
        raise ParameterError(f"unknown measure {name!r}")
    return _species_column(species, c.vtmicro_convention)


def _species_column(species: str, convention: str, per: str = "") -> str:
    if convention == "paper":
        return f"{species}_paper{per}"
    return f"{species}_{'L' if species == 'fuel' else 'g'}{per}"


def infer_step_s(time_s: np.ndarray) -> float:
    t = np.unique(np.asarray(time_s, dtype=float))
    if t.size < 2:
        raise ParameterError("cannot infer the step from fewer than two time steps; pass step_s")
    return float(np.median(np.diff(t)))


ROUTE_POSITION = "route_pos_m"  # computed from odometer_m (measures/route_position.py)


def along_road_column(fcd: pd.DataFrame) -> str:
    """Column giving each vehicle's front-bumper position along the road.

    ``route_pos_m`` (start + SUMO's odometer, measures/route_position.py) whenever the FCD
    has ``odometer_m``: right on any geometry. Without an odometer (an FCD written without
    it, or a reference-integrator frame): ``pos_m`` when the whole run is on one lane;
    ``x_m`` only when the road is straight along x (no ``y_m``, or one y for every sample);
    anything else is refused rather than measured wrong (x on a ring goes up and down).
    """
    if "odometer_m" in fcd.columns:
        return ROUTE_POSITION
    if "pos_m" in fcd.columns and "lane" in fcd.columns and fcd["lane"].nunique() <= 1:
        return "pos_m"
    if "x_m" in fcd.columns:
        y = fcd["y_m"].to_numpy(dtype=float) if "y_m" in fcd.columns else np.zeros(1)
        y = y[np.isfinite(y)]
        if y.size == 0 or float(np.ptp(y)) <= 1e-6:
            return "x_m"
        raise OutputReadError(
            f"FCD has no odometer and the road is not straight along x (y spans "
            f"{float(np.ptp(y)):.3g} m): x is not a position along the road; write the FCD "
            "with --fcd-output.attributes ...,odometer (the engine does)")
    raise OutputReadError("FCD has neither odometer_m, a single-lane pos_m nor x_m to measure gaps with")


def _time_rows(time_s: np.ndarray) -> tuple[np.ndarray, np.ndarray, float]:
    """(sorted distinct finite times, row of each sample (-1 for a NaN time), inferred step).

    FCD read by ``read_fcd`` is sorted by time, so the distinct times are the change points
    (no sort of the 6 M samples of a corridor run); anything else goes through np.unique."""
    t = np.asarray(time_s, dtype=float)
    if t.size and not np.isnan(t[0]) and bool(np.all(t[1:] >= t[:-1])):
        new = np.empty(t.size, dtype=bool)
        new[0] = True
        np.not_equal(t[1:], t[:-1], out=new[1:])
        times = t[new]
        rows = np.cumsum(new) - 1
    else:
        times, rows = np.unique(t, return_inverse=True)
        rows = rows.ravel()
    finite = ~np.isnan(times)
    if not finite.all():  # np.unique puts the NaN time last
        rows = np.where(rows >= int(finite.sum()), -1, rows)
        times = times[finite]
    # from the finite times only: a NaN time made the inferred step NaN, and compute_moe
    # then refused the run for a step nobody gave
    step = infer_step_s(times) if times.size >= 2 else np.nan
    return times, rows, step


def _vehicle_columns(vehicle: pd.Series, ids: Sequence[str]) -> np.ndarray:
    """Column (road order) of every sample's vehicle, -1 for a vehicle not in ``ids``."""
    index = pd.Index(ids)
    if isinstance(vehicle.dtype, pd.CategoricalDtype):  # what read_fcd gives: map the few categories
        of_category = np.append(index.get_indexer(vehicle.cat.categories.astype(str)), -1)
        return of_category[vehicle.cat.codes.to_numpy()].astype(np.int64)  # code -1 (NaN) -> -1
    return index.get_indexer(vehicle.astype(str)).astype(np.int64)


class _Scatter:
    """Samples of the long FCD put into dense (time x vehicle) arrays, the vehicles in road
    order: what pivot_table(aggfunc="first").reindex(ids) gave, by one fancy assignment."""

    def __init__(self, rows: np.ndarray, cols: np.ndarray, shape: tuple[int, int]) -> None:
        self.shape = shape
        self.flat = rows.astype(np.int64) * shape[1] + cols
        counts = np.bincount(self.flat, minlength=shape[0] * shape[1])
        self.duplicates = bool(counts.max(initial=0) > 1)

    def dense(self, values: np.ndarray) -> np.ndarray:
        out = np.full(self.shape, np.nan)
        flat_out = out.reshape(-1)
        if not self.duplicates:
            flat_out[self.flat] = values
            return out
        # a (time, vehicle) written twice: the first non-NaN sample wins, as "first" did
        ok = ~np.isnan(values)
        where, first = np.unique(self.flat[ok], return_index=True)
        flat_out[where] = values[ok][first]
        return out


@dataclass(frozen=True)
class _Group:
    scope: str
    platoon: int | None
    members: list[str]  # road order
    vehicle0: str | None
    last: str | None


def _groups(vehicles: Sequence[Mapping[str, Any]]) -> list[_Group]:
    ids = [str(v["id"]) for v in vehicles]
    index = {vid: k for k, vid in enumerate(ids)}
    members_of: dict[int, list[str]] = {}
    for v in vehicles:
        if int(v.get("member", 0)) >= 1:
            members_of.setdefault(int(v["platoon"]), []).append(str(v["id"]))
    groups = []
    for p in sorted(members_of):
        members = sorted(members_of[p], key=index.__getitem__)
        k1 = index[members[0]]
        groups.append(_Group("platoon", p, members, ids[k1 - 1] if k1 >= 1 else None, members[-1]))
    every = [m for g in groups for m in g.members]
    if every:
        every = sorted(every, key=index.__getitem__)
        first0 = ids[0] if index[every[0]] >= 1 else None
        groups.append(_Group("system", None, every, first0, ids[-1]))
    return groups


def compute_moe(
    fcd: pd.DataFrame,
    vehicles: Sequence[Mapping[str, Any]],
    *,
    passing_times_s: Mapping[str, float] | None = None,
    detector_position_m: float | None = None,
    step_s: float | None = None,
    vehicle_length_m: float | Mapping[str, float] = 5.0,
    position_column: str | None = None,
    conventions: MoeConventions | None = None,
    actuation_lag_s: Mapping[str, float] | None = None,
    lag_method: str | None = None,
    **convention_kw: Any,
) -> pd.DataFrame:
    """One row per platoon and one for the system (see the module docstring).

    ``passing_times_s``: vehicle -> time its front bumper passed the measurement position
    (SUMO's instantInductionLoop ``enter`` events); without it, the passings are
    interpolated from the FCD at ``detector_position_m``; with neither, Q is NaN.
    Conventions come as ``conventions=MoeConventions(...)`` or as its fields by keyword.
    """
    if conventions is None:
        conventions = MoeConventions(**convention_kw)
    elif convention_kw:
        raise ParameterError("give either conventions= or convention keywords, not both")
    if not vehicles:
        raise ParameterError("compute_moe: no vehicles given")
    ids = [str(v["id"]) for v in vehicles]
    if len(set(ids)) != len(ids):
        raise ParameterError("compute_moe: a vehicle id appears twice in the vehicle list")
    # one integer code per sample (its column in road order, -1: not a run vehicle), so
    # nothing below touches the 6 M vehicle strings again
    cols = _vehicle_columns(fcd["vehicle"], ids)
    keep = cols >= 0
    if not keep.any():
        raise OutputReadError(f"FCD holds none of the run's vehicles ({', '.join(ids[:3])}, ...)")
    every_row = bool(keep.all())

    def column(name: str) -> np.ndarray:
        values = fcd[name].to_numpy(dtype=float)
        return values if every_row else values[keep]

    times, rows, inferred_step_s = _time_rows(column("time_s"))
    if step_s is None:
        if times.size < 2:
            infer_step_s(times)  # raises: fewer than two time steps
        step_s = inferred_step_s
    if position_column is None:
        where_cols = [c for c in ("odometer_m", "pos_m", "lane", "x_m", "y_m") if c in fcd.columns]
        pos_col = along_road_column(fcd[where_cols] if every_row else fcd.loc[keep, where_cols])
    else:
        pos_col = position_column
    cols = cols if every_row else cols[keep]
    timed = rows >= 0
    every_time = bool(timed.all())
    scatter = (_Scatter(rows, cols, (times.size, len(ids))) if every_time
               else _Scatter(rows[timed], cols[timed], (times.size, len(ids))))
    del rows, cols

    def wide(name: str) -> np.ndarray:
        return scatter.dense(column(name) if every_time else column(name)[timed])

    if pos_col == ROUTE_POSITION and ROUTE_POSITION not in fcd.columns:
        lane_code = None
        if "lane" in fcd.columns and "pos_m" in fcd.columns:
            codes = fcd["lane"].astype("category").cat.codes.to_numpy().astype(float)
            codes = np.where(codes < 0, np.nan, codes)
            codes = codes if every_row else codes[keep]
            lane_code = scatter.dense(codes if every_time else codes[timed])
        pos = route_positions_m(
            wide("odometer_m"), wide("pos_m") if lane_code is not None else None, lane_code,
            start_positions_from_manifest(list(vehicles)))
    else:
        pos = wide(pos_col)
    speed = wide("speed_mps")
    if "accel_mps2" in fcd.columns:
        accel = wide("accel_mps2")
    else:  # what SUMO itself would report: backward difference of the speeds
        accel = np.full_like(speed, np.nan)
        accel[1:] = np.diff(speed, axis=0) / step_s
    length = np.array([float(vehicle_length_m[vid]) if isinstance(vehicle_length_m, Mapping)
                       else float(vehicle_length_m) for vid in ids])

    stepped = conventions.passing_times == "step"
    if (passing_times_s is None or stepped) and detector_position_m is not None:
        passing_times_s = {vid: outflow.crossing_times_s(times, pos[:, k], detector_position_m,
                                                         conventions.passing_times)
                           for k, vid in enumerate(ids)}

    # TTC of every vehicle to the one ahead (column k: vehicle k behind vehicle k-1)
    gap = np.full_like(pos, np.nan)
    gap[:, 1:] = pos[:, :-1] - length[:-1] - pos[:, 1:]
    leader_speed = np.full_like(speed, np.nan)
    leader_speed[:, 1:] = speed[:, :-1]
    closing_ttc = ttc.ttc_s(gap, speed, leader_speed)
    del gap, leader_speed

    groups = _groups(vehicles)
    if not groups:
        raise ParameterError("compute_moe: no platoon member (member >= 1) among the vehicles")
    per_vehicle = _per_vehicle(speed, accel, closing_ttc, step_s, conventions)

    def dr_of(last: int, vehicle0: int) -> float:
        return dampening_ratio(accel[:, last], accel[:, vehicle0])

    return moe_rows(vehicles, groups, per_vehicle, passing_times_s, dr_of, step_s, conventions,
                    actuation_lag_s, lag_method)


def moe_rows(vehicles: Sequence[Mapping[str, Any]], groups: list[_Group],
             per_vehicle: dict[str, np.ndarray], passing_times_s: Mapping[str, float] | None,
             dr_of: Callable[[int, int], float], step_s: float, c: MoeConventions,
             actuation_lag_s: Mapping[str, float] | None, lag_method: str | None) -> pd.DataFrame:
    """The table from the per-vehicle pieces (``_per_vehicle``) and the DR of a pair of
    columns (last, vehicle 0): shared by the whole-frame and the streamed computation."""
    ids = [str(v["id"]) for v in vehicles]
    if c.jerk_reading == "lag":
        if actuation_lag_s is None or lag_method is None:
            raise ParameterError("jerk_reading 'lag' needs each vehicle's actuation_lag_s and "
                                 "the run's lag_method")
        factor = np.array([jerk.lag_jerk_factor(float(actuation_lag_s[vid]), step_s, lag_method)
                           if vid in actuation_lag_s else np.nan for vid in ids])
        per_vehicle["jmax"] = per_vehicle["jmax"] * factor
    column_of = {vid: k for k, vid in enumerate(ids)}
    first_members = {str(v["id"]) for v in vehicles if int(v.get("member", 0)) == 1}
    rows_out = []
    for g in groups:
        m = np.array([column_of[vid] for vid in g.members], dtype=np.intp)
        row: dict[str, Any] = {"scope": g.scope, "platoon": g.platoon, "n_members": len(g.members)}
        if passing_times_s is not None and g.vehicle0 is not None:
            at = [passing_times_s.get(g.vehicle0, np.nan)] + [passing_times_s.get(v, np.nan) for v in g.members]
            row["Q_vehps"] = outflow.outflow_vehps(np.asarray(at, dtype=float), c.outflow_reading)
        else:
            row["Q_vehps"] = np.nan
        if g.vehicle0 is not None and g.last is not None:
            row["DR"] = dr_of(column_of[g.last], column_of[g.vehicle0])
        else:
            row["DR"] = np.nan
        tot = {s: float(np.sum(per_vehicle[s][m])) for s in SPECIES_COLUMNS}
        distance_km = float(np.sum(per_vehicle["speed_sum_mps"][m]) * step_s / 1000.0)
        for s in SPECIES_COLUMNS:
            row[_species_column(s, c.vtmicro_convention)] = tot[s]
        for s in SPECIES_COLUMNS:
            row[_species_column(s, c.vtmicro_convention, "_per_veh")] = tot[s] / len(g.members)
        if c.vtmicro_convention == "physical":
            for s in SPECIES_COLUMNS:
                row[_species_column(s, "physical", "_per_km")] = (
                    tot[s] / distance_km if distance_km > 0 else np.nan
                )
        row["distance_km"] = distance_km
        finite = int(np.sum(per_vehicle["finite"][m]))
        row["vtmicro_clamped_share"] = (float(np.sum(per_vehicle["clamped"][m])) / finite
                                        if finite else float("nan"))
        row["TET_s"] = float(np.sum(per_vehicle["exposed"][m]) * step_s)
        row[moe_column("TIT", c)] = float(np.sum(per_vehicle["tit"][m]) * step_s)
        jerks = per_vehicle["jmax"][m]
        if c.jmax_scope == "leader":  # member 1 of each platoon in the group
            jerks = per_vehicle["jmax"][[column_of[vid] for vid in g.members
                                         if vid in first_members]]
        known = jerks[~np.isnan(jerks)]
        row["Jmax_mps3"] = float(known.max()) if known.size else np.nan
        row["min_ttc_s"] = (float(per_vehicle["min_ttc"][m].min())
                            if per_vehicle["ttc_finite"][m].any() else np.inf)
        row.update({f"conv_{k}": val for k, val in asdict(c).items()})
        row["step_s"] = step_s
        rows_out.append(row)
    table = pd.DataFrame(rows_out)
    table["platoon"] = table["platoon"].astype("Int64")
    return table


def _per_vehicle(speed: np.ndarray, accel: np.ndarray, closing_ttc: np.ndarray, step_s: float,
                 c: MoeConventions) -> dict[str, np.ndarray]:
    """Every additive (or max/min) piece of the measures, once per vehicle column: a group
    row then only sums its members' pieces (the system row reuses the platoons' work)."""
    if not (np.isfinite(step_s) and step_s > 0):
        raise ParameterError(f"step_s = {step_s!r}: must be finite and > 0")
    out: dict[str, np.ndarray] = dict(vtmicro.totals_by_column(speed, accel, step_s, c.vtmicro_convention))
    out["clamped"], out["finite"] = vtmicro.clamped_counts_by_column(speed, accel, c.vtmicro_convention)
    out["speed_sum_mps"] = np.nansum(speed, axis=0)
    out["exposed"] = ttc.exposed_counts_by_column(closing_ttc, c.ttc_star_s)
    out["tit"] = ttc.tit_sums_by_column(closing_ttc, c.ttc_star_s, c.tit_form)
    out["jmax"] = jerk.max_jerk_by_column_mps3(accel, step_s)
    with np.errstate(invalid="ignore"):
        out["min_ttc"] = np.where(np.isnan(closing_ttc), np.inf, closing_ttc).min(axis=0, initial=np.inf)
    out["ttc_finite"] = np.isfinite(closing_ttc).any(axis=0)
    return out
