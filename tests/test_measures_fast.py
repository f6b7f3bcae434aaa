"""The vectorised compute_moe against a reference that shares no function with it: every
measure written out here as a direct loop over samples (TTC, TET, TIT, VT-Micro from the
coefficient file itself, J_max, DR, passings and Q), the vehicles grouped here too. On
SUMO's own FCD (tests/data/sumo_small: three vehicles, the followers braking hard behind a
slow leader) and on variants of it that exercise gaps, duplicates, shuffling and chaining."""

from __future__ import annotations

import csv
import math
from collections.abc import Mapping, Sequence
from dataclasses import asdict
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
import pytest

from sumo_platoon.errors import OutputReadError, ParameterError
from sumo_platoon.measures import jerk, ttc, vtmicro
from sumo_platoon.measures.moe import SPECIES_COLUMNS, MoeConventions, compute_moe
from sumo_platoon.outputs.fcd import read_fcd

DATA = Path(__file__).parent / "data" / "sumo_small"
COEFFICIENTS = Path(__file__).parents[1] / "sumo_platoon" / "data" / "vt_micro_coefficients.csv"
SPECIES = ("fuel", "HC", "CO", "NOx", "CO2")


def _wide(fcd: pd.DataFrame, column: str, ids: Sequence[str]) -> pd.DataFrame:
    table = fcd.pivot_table(index="time_s", columns="vehicle", values=column, aggfunc="first",
                            observed=True)
    return table.reindex(columns=list(ids))


def _read_coefficients() -> dict[tuple[str, str], list[list[float]]]:
    """{(species, regime): e[i][j]} read straight from the CSV (not through vtmicro)."""
    out: dict[tuple[str, str], list[list[float]]] = {}
    with COEFFICIENTS.open() as f:
        for row in csv.DictReader(f):
            species = {"fuel": "fuel", "hc": "HC", "co": "CO", "nox": "NOx", "co2": "CO2"}[
                row["species"].lower()]
            e = out.setdefault((species, row["regime"]), [[math.nan] * 4 for _ in range(4)])
            e[int(row["speed_power"])][int(row["accel_power"])] = float(row["coefficient"])
    return out


E = _read_coefficients()


def _clamp(v_kmh: float, a_kmhps: float) -> tuple[float, float]:
    """The envelope of docs/measures.md: 0..120 km/h, -1.5..3.7 m/s^2, a * v <= 50 W/kg."""
    v = min(max(v_kmh, 0.0), 120.0)
    a_max = 3.7 * 3.6 if v == 0.0 else min(3.7 * 3.6, 50.0 * 3.6 * 3.6 / v)
    return v, min(max(a_kmhps, -1.5 * 3.6), a_max)


def _rate(species: str, v: float, a: float) -> float:
    e = E[(species, "L" if a >= 0 else "M")]
    return math.exp(sum(e[i][j] * v ** i * a ** j for i in range(4) for j in range(4)))


def _vtmicro(speeds: list[float], accels: list[float], step: float, convention: str):
    """(totals by species, clamped samples, finite samples), sample by sample."""
    factor = 3.6 if convention == "physical" else 1.0
    totals = dict.fromkeys(SPECIES, 0.0)
    clamped = finite = 0
    for v_si, a_si in zip(speeds, accels, strict=True):
        if math.isnan(v_si) or math.isnan(a_si):
            continue
        v, a = v_si * factor, a_si * factor
        cv, ca = _clamp(v, a)
        finite += 1
        clamped += (cv, ca) != (v, a)
        for s in SPECIES:
            r = _rate(s, cv, ca) * (step if convention == "physical" else 1.0)
            totals[s] += r if s == "fuel" else r / 1000.0
    return totals, clamped, finite


def _crossing(times: Sequence[float], xs: Sequence[float], at: float) -> float:
    samples = sorted((t, x) for t, x in zip(times, xs, strict=True)
                     if math.isfinite(t) and math.isfinite(x))
    for k, (t, x) in enumerate(samples):
        if x >= at:
            if k == 0:
                return t if x == at else math.nan
            t0, x0 = samples[k - 1]
            return t0 + (at - x0) / (x - x0) * (t - t0)
    return math.nan


def _outflow(t: list[float], reading: str) -> float:
    n = len(t) - 1
    count, start = {"exogenous": (n, t[0]), "paper": (n, t[1]), "gaps": (n - 1, t[1]),
                    "inclusive": (n + 1, t[0])}[reading]
    interval = t[-1] - start
    if not math.isfinite(interval) or interval <= 0 or count <= 0:
        return math.nan
    return count / interval


def _dampening(last: Sequence[float], first: Sequence[float]) -> float:
    pairs = [(x, y) for x, y in zip(last, first, strict=True) if math.isfinite(x) and math.isfinite(y)]
    den = sum(y * y for _, y in pairs)
    return math.sqrt(sum(x * x for x, _ in pairs)) / math.sqrt(den) if den > 0 else math.nan


def _ttc(gap: float, follower: float, leader: float) -> float:
    if math.isnan(gap) or math.isnan(follower) or math.isnan(leader):
        return math.nan
    closing = follower - leader
    return max(gap, 0.0) / closing if closing > 0 else math.inf


def _max_jerk(accels: Sequence[float], step: float) -> float:
    a = [x for x in accels if not math.isnan(x)]
    diffs = [abs(a[k + 1] - a[k]) / step for k in range(len(a) - 1)]
    return max(diffs) if diffs else math.nan


def _groups_by_hand(vehicles):
    """(scope, platoon, members, vehicle 0, last) as the module docstring of moe.py says."""
    ids = [str(v["id"]) for v in vehicles]
    platoons = sorted({int(v["platoon"]) for v in vehicles if int(v.get("member", 0)) >= 1})
    out = []
    for p in platoons:
        members = [str(v["id"]) for v in vehicles
                   if int(v["platoon"]) == p and int(v.get("member", 0)) >= 1]
        k1 = ids.index(members[0])
        out.append(("platoon", p, members, ids[k1 - 1] if k1 >= 1 else None, members[-1]))
    every = [vid for vid in ids if any(vid in g[2] for g in out)]
    if every:
        out.append(("system", None, every, ids[0] if ids.index(every[0]) >= 1 else None, ids[-1]))
    return out


def _species_name(s: str, convention: str, per: str = "") -> str:
    if convention == "paper":
        return f"{s}_paper{per}"
    return f"{s}_{'L' if s == 'fuel' else 'g'}{per}"


def _reference_compute_moe(
    fcd: pd.DataFrame,
    vehicles: Sequence[Mapping[str, Any]],
    *,
    passing_times_s: Mapping[str, float] | None = None,
    detector_position_m: float | None = None,
    step_s: float | None = None,
    vehicle_length_m: float | Mapping[str, float] = 5.0,
    conventions: MoeConventions | None = None,
) -> pd.DataFrame:
    """compute_moe written out sample by sample (same arguments, same table)."""
    c = conventions or MoeConventions()
    ids = [str(v["id"]) for v in vehicles]
    fcd = fcd[fcd["vehicle"].astype(str).isin(ids)]
    if step_s is None:
        step_s = float(np.median(np.diff(np.unique(fcd["time_s"].to_numpy(dtype=float)))))
    one_lane = "pos_m" in fcd.columns and "lane" in fcd.columns and fcd["lane"].nunique() <= 1
    pos_col = "pos_m" if one_lane else "x_m"
    pos = _wide(fcd, pos_col, ids)
    speed = _wide(fcd, "speed_mps", ids)
    accel = _wide(fcd, "accel_mps2", ids) if "accel_mps2" in fcd.columns else speed.diff() / step_s
    times = list(pos.index.to_numpy(dtype=float))
    length = {vid: float(vehicle_length_m[vid]) if isinstance(vehicle_length_m, Mapping)
              else float(vehicle_length_m) for vid in ids}
    if passing_times_s is None and detector_position_m is not None:
        passing_times_s = {vid: _crossing(times, list(pos[vid]), detector_position_m) for vid in ids}
    x = {vid: pos[vid].tolist() for vid in ids}
    v = {vid: speed[vid].tolist() for vid in ids}
    ttc_of = {ids[0]: [math.nan] * len(times)}
    for k in range(1, len(ids)):
        ahead, me = ids[k - 1], ids[k]
        ttc_of[me] = [_ttc(x[ahead][r] - length[ahead] - x[me][r], v[me][r], v[ahead][r])
                      for r in range(len(times))]
    rows = []
    for scope, platoon, members, vehicle0, last in _groups_by_hand(vehicles):
        row: dict[str, Any] = {"scope": scope, "platoon": platoon, "n_members": len(members)}
        if passing_times_s is not None and vehicle0 is not None:
            at = [passing_times_s.get(vid, math.nan) for vid in [vehicle0, *members]]
            row["Q_vehps"] = _outflow([float(x) for x in at], c.outflow_reading)
        else:
            row["Q_vehps"] = math.nan
        row["DR"] = (_dampening(list(accel[last]), list(accel[vehicle0]))
                     if vehicle0 is not None else math.nan)
        tot = dict.fromkeys(SPECIES, 0.0)
        clamped = finite = 0
        distance_m = 0.0
        for vid in members:
            t, cl, fi = _vtmicro(list(speed[vid]), list(accel[vid]), step_s, c.vtmicro_convention)
            for s in SPECIES:
                tot[s] += t[s]
            clamped, finite = clamped + cl, finite + fi
            distance_m += sum(u * step_s for u in speed[vid] if not math.isnan(u))
        distance_km = distance_m / 1000.0
        for s in SPECIES:
            row[_species_name(s, c.vtmicro_convention)] = tot[s]
        for s in SPECIES:
            row[_species_name(s, c.vtmicro_convention, "_per_veh")] = tot[s] / len(members)
        if c.vtmicro_convention == "physical":
            for s in SPECIES:
                row[_species_name(s, "physical", "_per_km")] = (
                    tot[s] / distance_km if distance_km > 0 else math.nan)
        row["distance_km"] = distance_km
        row["vtmicro_clamped_share"] = clamped / finite if finite else math.nan
        samples = [x for vid in members for x in ttc_of[vid]]
        exposed = [x for x in samples if 0 < x <= c.ttc_star_s]  # NaN compares False
        row["TET_s"] = len(exposed) * step_s
        if c.tit_form == "paper":
            row["TIT"] = sum(1 / x - 1 / c.ttc_star_s for x in exposed) * step_s
        else:
            row["TIT_s2"] = sum(c.ttc_star_s - x for x in exposed) * step_s
        jerks = [j for j in (_max_jerk(list(accel[vid]), step_s) for vid in members)
                 if not math.isnan(j)]
        row["Jmax_mps3"] = max(jerks) if jerks else math.nan
        finite_ttc = [x for x in samples if math.isfinite(x)]
        row["min_ttc_s"] = min(finite_ttc) if finite_ttc else math.inf
        row.update({f"conv_{k}": val for k, val in asdict(c).items()})
        row["step_s"] = step_s
        rows.append(row)
    table = pd.DataFrame(rows)
    table["platoon"] = table["platoon"].astype("Int64")
    return table


VEHICLES = [
    {"id": "p0.v0", "platoon": 0, "member": 0},
    {"id": "p0.v1", "platoon": 0, "member": 1},
    {"id": "p0.v2", "platoon": 0, "member": 2},
]
CHAINED = [  # p0.v1 is platoon 1's vehicle 0: every group code path at once
    {"id": "p0.v0", "platoon": 0, "member": 0},
    {"id": "p0.v1", "platoon": 0, "member": 1},
    {"id": "p0.v2", "platoon": 1, "member": 1},
]
CONVENTIONS = [
    MoeConventions(),
    MoeConventions(vtmicro_convention="paper", tit_form="minderhoud", ttc_star_s=3.0,
                   outflow_reading="paper"),
]


@pytest.fixture(scope="module")
def sumo_fcd() -> pd.DataFrame:
    return read_fcd(DATA / "fcd.parquet")


def assert_same_table(new: pd.DataFrame, old: pd.DataFrame) -> None:
    assert list(new.columns) == list(old.columns)
    assert len(new) == len(old)
    for col in new.columns:
        a, b = new[col], old[col]
        if pd.api.types.is_float_dtype(a) and pd.api.types.is_float_dtype(b):
            np.testing.assert_allclose(a.to_numpy(), b.to_numpy(), rtol=1e-9, atol=0, err_msg=col)
        else:
            assert a.astype(object).where(a.notna(), None).tolist() == \
                b.astype(object).where(b.notna(), None).tolist(), col


def test_sumo_run_has_what_the_comparison_needs(sumo_fcd):
    # the comparison means something only if TTC exposure, braking and jerk occur
    t = compute_moe(sumo_fcd, VEHICLES, detector_position_m=250.0)
    assert t.iloc[0]["TET_s"] > 0 and t.iloc[0]["TIT"] > 0 and t.iloc[0]["Jmax_mps3"] > 1
    assert t.iloc[0]["vtmicro_clamped_share"] > 0 and np.isfinite(t.iloc[0]["Q_vehps"])


@pytest.mark.parametrize("conv", CONVENTIONS)
@pytest.mark.parametrize("vehicles", [VEHICLES, CHAINED], ids=["one-platoon", "chained"])
def test_same_numbers_as_before_on_sumo_fcd(sumo_fcd, vehicles, conv):
    kw = dict(detector_position_m=250.0, vehicle_length_m={"p0.v0": 5.0, "p0.v1": 4.5, "p0.v2": 5.0})
    assert_same_table(compute_moe(sumo_fcd, vehicles, conventions=conv, **kw),
                      _reference_compute_moe(sumo_fcd, vehicles, conventions=conv, **kw))


def _variants(fcd: pd.DataFrame) -> dict[str, pd.DataFrame]:
    rng = np.random.default_rng(7)
    late = fcd[~((fcd["vehicle"] == "p0.v2") & (fcd["time_s"] < 3.0))]  # enters late
    gaps = fcd.drop(index=rng.choice(fcd.index, size=60, replace=False))  # holes mid-run
    dup = pd.concat([fcd, fcd.iloc[::7].assign(speed_mps=lambda d: d["speed_mps"] + 1.0)])
    nan_first = fcd.copy()
    nan_first.loc[nan_first.index[::5], "accel_mps2"] = np.nan
    nan_first = pd.concat([nan_first, fcd.iloc[::5]])  # a NaN sample, then its duplicate
    stranger = pd.concat([fcd, fcd[fcd["vehicle"] == "p0.v1"].assign(vehicle="other")])
    return {
        "as-read": fcd,
        "shuffled": fcd.sample(frac=1.0, random_state=3),
        "object-ids": fcd.assign(vehicle=fcd["vehicle"].astype(object)),
        "late-entry": late,
        "holes": gaps,
        "duplicates": dup,
        "nan-then-duplicate": nan_first,
        "no-accel": fcd.drop(columns=["accel_mps2"]),
        "foreign-vehicle": stranger,
    }


@pytest.mark.parametrize("name", [
    "as-read", "shuffled", "object-ids", "late-entry", "holes", "duplicates",
    "nan-then-duplicate", "no-accel", "foreign-vehicle"])
def test_same_numbers_as_before_on_variants(sumo_fcd, name):
    fcd = _variants(sumo_fcd)[name]
    for vehicles in (VEHICLES, CHAINED):
        for conv in CONVENTIONS:
            for kw in ({"detector_position_m": 250.0},
                       {"passing_times_s": {"p0.v0": 1.0, "p0.v1": 2.5, "p0.v2": 4.0}, "step_s": 0.1}):
                assert_same_table(compute_moe(fcd, vehicles, conventions=conv, **kw),
                                  _reference_compute_moe(fcd, vehicles, conventions=conv, **kw))


def test_errors_as_before(sumo_fcd):
    with pytest.raises(OutputReadError, match="none of the run"):
        compute_moe(sumo_fcd, [{"id": "x", "platoon": 0, "member": 1}])
    with pytest.raises(ParameterError, match="twice"):
        compute_moe(sumo_fcd, VEHICLES + VEHICLES[:1])
    one_step = sumo_fcd[sumo_fcd["time_s"] == 0.0]
    with pytest.raises(ParameterError, match="fewer than two"):
        compute_moe(one_step, VEHICLES)


def test_per_column_pieces_match_the_single_array_functions(sumo_fcd):
    rng = np.random.default_rng(1)
    v = rng.uniform(0, 40, (300, 4))
    a = rng.uniform(-6, 6, (300, 4))
    v[:20, 1] = np.nan
    a[50:60, 2] = np.nan
    for conv in ("physical", "paper"):
        by_col = vtmicro.totals_by_column(v, a, 0.1, conv)
        clamped, finite = vtmicro.clamped_counts_by_column(v, a, conv)
        for k in range(4):
            tot = vtmicro.totals(v[:, k], a[:, k], 0.1, conv)
            for s in SPECIES_COLUMNS:
                assert by_col[s][k] == pytest.approx(tot[s], rel=1e-12)
            assert clamped[k] / finite[k] == pytest.approx(vtmicro.clamped_share(v[:, k], a[:, k], conv))
    t = np.abs(rng.normal(2, 1.5, (300, 4)))
    t[::9, 0] = np.inf
    t[::11, 3] = np.nan
    assert np.sum(ttc.exposed_counts_by_column(t, 2.0)) * 0.1 == pytest.approx(ttc.tet_s(t, 0.1, 2.0))
    for form in ttc.TIT_FORMS:
        assert np.sum(ttc.tit_sums_by_column(t, 2.0, form)) * 0.1 == pytest.approx(ttc.tit(t, 0.1, 2.0, form))
    jm = jerk.max_jerk_by_column_mps3(a, 0.1)
    for k in range(4):
        col = a[:, k]
        assert jm[k] == jerk.max_jerk_mps3(col[~np.isnan(col)], 0.1)
    assert np.isnan(jerk.max_jerk_by_column_mps3(np.array([[1.0, np.nan]]), 0.1)).all()


def _einsum_rate(species: str, v: np.ndarray, a: np.ndarray) -> np.ndarray:
    """The model as evaluated before (one einsum over stacked powers, both regimes), with
    the coefficients and the envelope of this file, not vtmicro's."""
    def poly(e, v, a):
        vp = np.stack([np.ones_like(v), v, v * v, v * v * v])
        ap = np.stack([np.ones_like(a), a, a * a, a * a * a])
        return np.einsum("ij,in,jn->n", np.array(e), vp, ap)
    v, a = np.vectorize(_clamp)(v, a)
    return np.where(a >= 0, np.exp(poly(E[(species, "L")], v, np.where(a >= 0, a, 0.0))),
                    np.exp(poly(E[(species, "M")], v, np.where(a < 0, a, 0.0))))


def test_horner_rates_equal_the_einsum_rates():
    v, a = np.meshgrid(np.linspace(0, 130, 131), np.linspace(-8, 15, 93))
    v, a = v.ravel(), a.ravel()
    for s in vtmicro.SPECIES:
        np.testing.assert_allclose(vtmicro.rate_from_model_units(s, v, a), _einsum_rate(s, v, a), rtol=1e-12)


def _reference_read_parquet(path: Path) -> pd.DataFrame:
    """read_fcd_parquet as it was: pandas reads everything, then renames, converts, sorts."""
    from sumo_platoon.outputs.fcd import _TEXT_COLUMNS, FCD_COLUMNS

    raw = pd.read_parquet(path)
    rename = {"timestep_time": "time_s"}
    for col in raw.columns:
        if col.startswith("vehicle_"):
            rename[col] = FCD_COLUMNS.get(col[len("vehicle_"):], col[len("vehicle_"):])
    frame = raw.rename(columns=rename)
    frame = frame[frame["vehicle"].notna()].copy()
    for col in frame.columns:
        if col in _TEXT_COLUMNS:
            frame[col] = frame[col].astype(str)
        else:
            frame[col] = pd.to_numeric(frame[col], errors="coerce").astype(np.float64)
    return frame.sort_values(["time_s", "vehicle"], kind="stable").reset_index(drop=True)


def _assert_same_frame(new: pd.DataFrame, old: pd.DataFrame) -> None:
    assert list(new.columns) == list(old.columns) and len(new) == len(old)
    for col in new.columns:
        if col in ("vehicle", "type", "lane", "edge"):
            assert isinstance(new[col].dtype, pd.CategoricalDtype), col
            assert new[col].astype(object).where(new[col].notna(), None).tolist() == \
                old[col].astype(object).where(old[col].notna(), None).tolist(), col
        else:
            assert new[col].dtype == np.float64, col
            np.testing.assert_array_equal(new[col].to_numpy(), old[col].to_numpy(), err_msg=col)


def test_parquet_reader_gives_the_old_frame(tmp_path):
    import pyarrow as pa
    import pyarrow.parquet as pq

    src = DATA / "fcd.parquet"
    _assert_same_frame(read_fcd(src), _reference_read_parquet(src))
    # SUMO's row order is not (time, vehicle); add an empty time step (null vehicle), a
    # vehicle whose id sorts between the others, several row groups with their own
    # dictionaries, and float32 speeds as SUMO 1.28 writes them
    table = pq.read_table(src)
    rng = np.random.default_rng(5)
    table = table.take(rng.permutation(table.num_rows))
    extra = table.slice(0, 40).set_column(
        table.schema.get_field_index("vehicle_id"), "vehicle_id", pa.array(["p0.v10"] * 40))
    empty = pa.table({name: pa.nulls(1, type=table.schema.field(name).type) for name in table.column_names})
    empty = empty.set_column(0, "timestep_time", pa.array([15.1]))
    table = pa.concat_tables([table, extra, empty])
    k = table.schema.get_field_index("vehicle_speed")
    table = table.set_column(k, "vehicle_speed", table.column(k).cast(pa.float32()))
    path = tmp_path / "fcd.parquet"
    pq.write_table(table, path, row_group_size=97)
    new = read_fcd(path)
    _assert_same_frame(new, _reference_read_parquet(path))
    assert list(new["vehicle"].cat.categories) == ["p0.v0", "p0.v1", "p0.v10", "p0.v2"]
    # and the measures are the same from either frame
    assert_same_table(compute_moe(new, VEHICLES, detector_position_m=250.0),
                      compute_moe(_reference_read_parquet(path), VEHICLES, detector_position_m=250.0))
