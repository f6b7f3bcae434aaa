"""Several MOE tables from one second pass over the FCD (measures/moe_stream.py).

A sweep point computes its MOE under its own conventions and under the paper's; the dense
arrays, gaps, TTC, jerk and DR are computed once for all of them, and only what a
convention changes (VT-Micro's totals, TET and TIT, the stepped passings) once per
reading. Each table must be the one a pass of its own gives, to the bit, on a real SUMO
run (the flow corridor of conftest), and the FCD must be read twice in all, not twice per
convention.
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import pandas as pd
import pytest

from sumo_platoon.measures import moe_stream
from sumo_platoon.measures.moe import MoeConventions
from sumo_platoon.measures.run import _inputs_but_fcd, _with_run_set
from sumo_platoon.outputs.fcd_chunks import file_columns, iter_fcd_chunks


@pytest.fixture(scope="module")
def flow_run(flow_corridor_150) -> Path:
    run = flow_corridor_150
    assert run.returncode == 0, f"run failed ({run.returncode}):\n{run.stderr[-3000:]}"
    return run.run_dir


def test_tables_of_one_shared_pass_equal_a_pass_each_to_the_bit(flow_run):
    path = flow_run / "fcd.parquet"
    inputs = _inputs_but_fcd(flow_run, None)
    own = MoeConventions(**_with_run_set(flow_run, {}))
    conventions = [
        own,
        replace(own, vtmicro_convention="paper"),  # the sweep point's second table
        replace(own, vtmicro_convention="paper", passing_times="step", ttc_star_s=1000.0),
        replace(own, tit_form="minderhoud", jmax_scope="leader", jerk_reading="lag"),
        own,  # the same convention twice: the same table twice
    ]
    reads: list[tuple[str, ...]] = []

    def chunks(cols):
        reads.append(tuple(cols))
        return iter_fcd_chunks(path, cols, rows_per_chunk=997)  # many chunks: every carry

    tables = moe_stream.compute_moe_chunked_for(chunks, file_columns(path), conventions=conventions,
                                                **inputs)
    assert len(reads) == 2  # the first pass and one second pass, for all five tables
    assert len(tables) == 5
    for table, conv in zip(tables, conventions, strict=True):
        alone = moe_stream.compute_moe_chunked(
            lambda cols: iter_fcd_chunks(path, cols, rows_per_chunk=997), file_columns(path),
            **inputs, conventions=conv)
        pd.testing.assert_frame_equal(table, alone, check_exact=True)
    pd.testing.assert_frame_equal(tables[0], tables[4], check_exact=True)
    # and the readings do change what they should, so the comparison above can fail
    assert "fuel_paper" in tables[1].columns and "fuel_paper" not in tables[0].columns
    assert not tables[1]["TET_s"].equals(tables[2]["TET_s"])  # TTC* 1000 s against the default 2 s
    assert not tables[0]["Jmax_mps3"].equals(tables[3]["Jmax_mps3"])  # lag reading, scope
    assert "TIT_s2" in tables[3].columns


def test_tables_of_one_shared_pass_equal_the_whole_frame_computation(flow_run):
    """Each convention's table against compute_moe on the whole frame (a code path of its
    own), so that a wrong shared step, which both sides of the test above share, fails
    too: the detector's passings where the convention reads them, the stepped crossings
    where it does not."""
    from sumo_platoon.measures.moe import compute_moe
    from sumo_platoon.outputs.fcd import read_fcd

    path = flow_run / "fcd.parquet"
    inputs = _inputs_but_fcd(flow_run, None)
    # a detector's passings (this run has no loop): 2 s apart, not where the FCD crosses
    ids = [v["id"] for v in inputs["vehicles"]]
    inputs.update(passing_times_s={vid: 20.0 + 2.0 * k for k, vid in enumerate(ids)},
                  detector_position_m=1500.0)
    own = MoeConventions(**_with_run_set(flow_run, {}))
    assert own.passing_times != "step"
    conventions = [own, replace(own, vtmicro_convention="paper", passing_times="step",
                                ttc_star_s=1000.0, tit_form="minderhoud")]
    tables = moe_stream.compute_moe_chunked_for(
        lambda cols: iter_fcd_chunks(path, cols, rows_per_chunk=997), file_columns(path),
        conventions=conventions, **inputs)
    fcd = read_fcd(path)
    for table, conv in zip(tables, conventions, strict=True):
        whole = compute_moe(fcd, **inputs, conventions=conv)
        pd.testing.assert_frame_equal(table, whole, check_exact=False, rtol=1e-12, atol=0)
    assert not tables[0]["Q_vehps"].equals(tables[1]["Q_vehps"])  # detector against stepped
