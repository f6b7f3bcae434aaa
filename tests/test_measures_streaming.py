"""Post-processing streams the FCD (issue 25, item 6): the same moe.csv, platoon_episodes.csv
and platoon_measures.json as the whole-frame computation on a real SUMO run (flow corridor:
CAVs joining and splitting among human drivers), with chunks small enough that every carry
across a chunk boundary is exercised, and a peak that does not grow with the file."""

from __future__ import annotations

import json
import tracemalloc
from pathlib import Path

import numpy as np
import pandas as pd
import pyarrow as pa
import pyarrow.parquet as pq
import pytest

from sumo_platoon.measures import moe_stream
from sumo_platoon.measures import platoons as P
from sumo_platoon.measures.moe import MoeConventions, compute_moe
from sumo_platoon.measures.platoons_stream import fcd_step_and_span, platoon_stats_chunked
from sumo_platoon.measures.run import (
    _inputs_but_fcd,
    _with_run_set,
    moe_table_for_run,
    run_inputs,
)
from sumo_platoon.outputs.fcd import FCD_COLUMNS, read_fcd
from sumo_platoon.outputs.fcd_chunks import file_columns, iter_fcd_chunks

ROOT = Path(__file__).resolve().parents[1]
TIDY_TO_SUMO = {"time_s": "timestep_time", **{v: f"vehicle_{k}" for k, v in FCD_COLUMNS.items()}}


@pytest.fixture(scope="module")
def flow_run(flow_corridor_150) -> Path:
    """The corridor run for 150 s (conftest: shared with test_engine_dynamic.py)."""
    run = flow_corridor_150
    assert run.returncode == 0, f"run failed ({run.returncode}):\n{run.stderr[-3000:]}"
    return run.run_dir


def _old_moe(run_dir: Path, **kw) -> pd.DataFrame:
    conv = MoeConventions(**_with_run_set(run_dir, {}))
    return compute_moe(**{**run_inputs(run_dir), **kw}, conventions=conv)


def _same(new: pd.DataFrame, old: pd.DataFrame) -> None:
    pd.testing.assert_frame_equal(new, old, check_exact=False, rtol=1e-12, atol=0)


def _chunked(path: Path, rows: int):
    return lambda cols: iter_fcd_chunks(path, cols, rows_per_chunk=rows)


def _write_sumo_parquet(frame: pd.DataFrame, path: Path) -> Path:
    table = pa.Table.from_pandas(frame.rename(columns=TIDY_TO_SUMO), preserve_index=False)
    pq.write_table(table, path)
    return path


def test_the_written_moe_equals_the_whole_frame_computation(flow_run):
    written = pd.read_csv(flow_run / "moe.csv")
    old = _old_moe(flow_run)
    assert len(old) > 5  # many platoons and the system row
    _same(written, pd.read_csv(pd.io.common.StringIO(old.to_csv(index=False))))
    _same(moe_table_for_run(flow_run), old)


@pytest.mark.parametrize("rows", [997, 20_000])
def test_small_chunks_and_a_small_cell_budget_give_the_same_table(flow_run, monkeypatch, rows):
    path = flow_run / "fcd.parquet"
    monkeypatch.setattr(moe_stream, "CELL_BUDGET", 3_000)  # cut chunks by time as well
    inputs = _inputs_but_fcd(flow_run, None)
    conv = MoeConventions(**_with_run_set(flow_run, {}))
    new = moe_stream.compute_moe_chunked(_chunked(path, rows), file_columns(path), **inputs,
                                         conventions=conv)
    old = _old_moe(flow_run)
    _same(new, old)
    assert np.isfinite(old["Jmax_mps3"]).sum() >= 5 and np.isfinite(old["DR"]).any()


def test_crossings_and_accelerations_from_speeds_stream_too(flow_run, tmp_path):
    # no acceleration column (the backward difference of the speeds, across chunks) and Q
    # from positions interpolated across chunk boundaries
    fcd = read_fcd(flow_run / "fcd.parquet").drop(columns=["accel_mps2", "type"])
    path = _write_sumo_parquet(fcd, tmp_path / "fcd.parquet")
    inputs = _inputs_but_fcd(flow_run, None)
    inputs["detector_position_m"] = 1500.0
    conv = MoeConventions(**_with_run_set(flow_run, {}))
    new = moe_stream.compute_moe_chunked(_chunked(path, 1013), file_columns(path), **inputs,
                                         conventions=conv)
    old = compute_moe(fcd, **inputs, conventions=conv)
    _same(new, old)
    assert np.isfinite(old["Q_vehps"]).sum() >= 3


def test_platoon_measures_equal_the_whole_frame_computation(flow_run):
    events = P.read_events(flow_run / P.EVENTS_CSV)
    fcd = read_fcd(flow_run / "fcd.parquet")
    samples = P.membership(events, fcd)
    overrules = pd.read_csv(flow_run / P.OVERRULES_CSV, dtype={"vehicle": str})
    old_episodes = P.episode_table(events, samples, overrules)
    times = fcd["time_s"].to_numpy()
    old = P.corridor_measures(samples, float(times.max() - times.min()))
    assert len(old_episodes) >= 5 and old["platooned_share"] > 0.5
    chunks = _chunked(flow_run / "fcd.parquet", 1009)
    step_s, span, ordered = fcd_step_and_span(chunks)
    assert ordered and step_s == pytest.approx(0.1) and span == float(times.max() - times.min())
    episodes, corridor = platoon_stats_chunked(events, chunks, step_s, span, overrules)
    _same(episodes, old_episodes)
    assert old_episodes["authority"].between(0.0, 1.0).all()
    # without overrules.csv: NaN on both sides
    _same(platoon_stats_chunked(events, chunks, step_s, span)[0],
          P.episode_table(events, samples))
    for key, value in old.items():
        if isinstance(value, dict):
            assert corridor[key].keys() == value.keys()
            assert all(corridor[key][k] == pytest.approx(v, rel=1e-12) for k, v in value.items())
        else:
            assert corridor[key] == pytest.approx(value, rel=1e-12), key
    written = json.loads((flow_run / P.PLATOON_MEASURES_JSON).read_text())
    assert written["cav_km"] == pytest.approx(old["cav_km"], rel=1e-12)
    _same(pd.read_csv(flow_run / P.EPISODES_CSV),
          pd.read_csv(pd.io.common.StringIO(old_episodes.to_csv(index=False))))


def test_chunks_hold_whole_time_steps_and_every_row(flow_run):
    whole = read_fcd(flow_run / "fcd.parquet", ["speed_mps"])
    chunks = list(iter_fcd_chunks(flow_run / "fcd.parquet", ["speed_mps"], rows_per_chunk=997))
    assert len(chunks) > 10
    assert sum(len(c) for c in chunks) == len(whole)
    spans = [(c["time_s"].iloc[0], c["time_s"].iloc[-1]) for c in chunks]
    assert all(a[1] < b[0] for a, b in zip(spans, spans[1:], strict=False))  # no step in two
    joined = pd.concat(chunks, ignore_index=True)
    joined["vehicle"] = joined["vehicle"].astype(str)
    key = ["time_s", "vehicle"]
    merged = joined.sort_values(key).reset_index(drop=True)
    ref = whole.assign(vehicle=whole["vehicle"].astype(str)).sort_values(key).reset_index(drop=True)
    pd.testing.assert_frame_equal(merged[[*key, "speed_mps"]], ref[[*key, "speed_mps"]])


def test_xml_fcd_streams_to_the_same_table(flow_run, tmp_path):
    fcd = read_fcd(flow_run / "fcd.parquet")
    fcd = fcd[fcd["time_s"] <= 60.0]
    lines = ['<fcd-export>']
    for t, step in fcd.groupby("time_s", sort=True):
        lines.append(f'<timestep time="{t:.2f}">')
        for r in step.itertuples():
            lines.append(f'<vehicle id="{r.vehicle}" x="{r.x_m!r}" y="{r.y_m!r}" speed="{r.speed_mps!r}" '
                         f'pos="{r.pos_m!r}" lane="{r.lane}" acceleration="{r.accel_mps2!r}" '
                         f'odometer="{r.odometer_m!r}"/>')
        lines.append("</timestep>")
    lines.append("</fcd-export>")
    path = tmp_path / "fcd.xml"
    path.write_text("\n".join(lines))
    inputs = _inputs_but_fcd(flow_run, None)
    conv = MoeConventions(**_with_run_set(flow_run, {}))
    new = moe_stream.compute_moe_chunked(_chunked(path, 500), file_columns(path), **inputs,
                                         conventions=conv)
    _same(new, compute_moe(read_fcd(path), **inputs, conventions=conv))


def test_several_conventions_share_one_first_pass_and_equal_separate_calls(flow_run):
    """A sweep point's two tables (studies/backends.py): one call, the FCD's first pass made
    once, each table equal to its own call bit for bit."""
    from sumo_platoon.measures.run import streamed_moe, streamed_moes

    path = flow_run / "fcd.parquet"
    inputs = _inputs_but_fcd(flow_run, None)
    own = MoeConventions(**_with_run_set(flow_run, {}))
    paper = MoeConventions(**{**_with_run_set(flow_run, {}), "vtmicro_convention": "paper",
                              "passing_times": "step"})
    passes = []
    first_pass = moe_stream._first_pass

    def counted(*a, **kw):
        passes.append(1)
        return first_pass(*a, **kw)

    moe_stream._first_pass = counted
    try:
        tables = moe_stream.compute_moe_chunked_for(_chunked(path, 997), file_columns(path),
                                                    conventions=[own, paper], **inputs)
    finally:
        moe_stream._first_pass = first_pass
    assert len(passes) == 1 and len(tables) == 2
    for table, conv in zip(tables, (own, paper), strict=True):
        alone = moe_stream.compute_moe_chunked(_chunked(path, 997), file_columns(path),
                                               **inputs, conventions=conv)
        pd.testing.assert_frame_equal(table, alone, check_exact=True)
    for table, conv in zip(streamed_moes(path, [own, paper], **inputs), (own, paper),
                           strict=True):
        pd.testing.assert_frame_equal(table, streamed_moe(path, **inputs, conventions=conv),
                                      check_exact=True)
    assert not tables[0].equals(tables[1])  # the conventions do differ


def test_times_out_of_order_fall_back_to_the_sorted_frame(flow_run, tmp_path):
    fcd = read_fcd(flow_run / "fcd.parquet")
    shuffled = fcd.sample(frac=1.0, random_state=3).reset_index(drop=True)
    d = tmp_path / "run"
    d.mkdir()
    _write_sumo_parquet(shuffled, d / "fcd.parquet")
    (d / "manifest.json").write_text((flow_run / "manifest.json").read_text())
    path = d / "fcd.parquet"
    inputs = _inputs_but_fcd(d, None)
    conv = MoeConventions(**_with_run_set(d, {}))
    assert moe_stream.compute_moe_chunked(_chunked(path, 5000), file_columns(path), **inputs,
                                          conventions=conv) is None
    _same(moe_table_for_run(d), _old_moe(flow_run))
    from sumo_platoon.measures.run import streamed_moes  # several conventions: the same fallback

    (table,) = streamed_moes(path, [conv], **inputs)
    _same(table, _old_moe(flow_run))


# -- memory: the peak of post-processing does not grow with the run -----------------------

def _flow_fcd_run(d: Path, n_steps: int) -> Path:
    """A run folder whose FCD is a flow: a vehicle enters every 4 steps at 0.1 s and stays
    200 steps (50 on the road at once), so vehicles and steps both grow with the run."""
    d.mkdir(parents=True)
    dwell, every = 200, 4
    n_vehicles = n_steps // every
    enter = np.arange(n_vehicles) * every
    k = np.repeat(np.arange(n_vehicles), dwell)
    step = (enter[:, None] + np.arange(dwell)[None, :]).ravel()
    keep = step < n_steps
    k, step = k[keep], step[keep]
    order = np.lexsort((k, step))
    k, step = k[order], step[order]
    age = step - enter[k]
    speed = 25.0 + np.sin(age * 0.05 + k)
    odo = 25.0 * age * 0.1 + 0.02 * k
    table = pa.table({
        "timestep_time": step * 0.1,
        "vehicle_id": pa.array([f"v{i}" for i in k]).dictionary_encode(),
        "vehicle_speed": speed.astype(np.float32),
        "vehicle_acceleration": np.cos(age * 0.05 + k).astype(np.float32),
        "vehicle_odometer": odo.astype(np.float32),
        "vehicle_pos": odo.astype(np.float32),
        "vehicle_lane": pa.array(["e_0"] * k.size).dictionary_encode(),
    })
    pq.write_table(table, d / "fcd.parquet", row_group_size=1 << 16)
    # road order: the latest to enter is the last on the road
    vehicles = [{"id": f"v{i}", "platoon": 0, "member": 0 if i == 0 else 1,
                 "start_position_m": -30.0 * i} for i in range(n_vehicles)]
    (d / "manifest.json").write_text(json.dumps({"vehicles": vehicles, "discretisation": {"step_s": 0.1}}))
    return d


def _peak_mb(run_dir: Path) -> float:
    tracemalloc.start()
    try:
        moe_table_for_run(run_dir)
        return tracemalloc.get_traced_memory()[1] / 1e6
    finally:
        tracemalloc.stop()


def test_post_processing_peak_is_a_chunk_not_the_file(tmp_path):
    short = _peak_mb(_flow_fcd_run(tmp_path / "short", 4_000))
    long = _peak_mb(_flow_fcd_run(tmp_path / "long", 8_000))  # 2,000 vehicles, 400 k rows
    # the whole-frame computation: dense (steps x vehicles) arrays, 8,000 x 2,000 x 8 bytes
    # = 128 MB each; streamed, a chunk's arrays and one row per vehicle of accumulators
    assert long < 150.0, long
    assert long / short < 1.2, (short, long)
