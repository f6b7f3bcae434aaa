"""docs/api.md executed as a notebook would: every fenced python block in order, in one
namespace, from a folder laid out like the repository root; then its numbers checked
against independent answers (a hand computation of the Scenario 2 profile, the FCD for the
detector's passings, the core integrator for SUMO's dampening ratio)."""

from __future__ import annotations

import os
import re
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

REPO = Path(__file__).resolve().parents[1]
DOC = REPO / "docs" / "api.md"


def _blocks(text: str) -> list[str]:
    return re.findall(r"```python\n(.*?)```", text, flags=re.S)


@pytest.fixture(scope="module")
def notebook(tmp_path_factory):
    root = tmp_path_factory.mktemp("notebook")
    for name in ("scenarios", "networks"):
        (root / name).symlink_to(REPO / name)
    blocks = _blocks(DOC.read_text())
    assert len(blocks) >= 5, "the example lost its blocks"
    ns: dict = {"__name__": "__notebook__"}
    cwd = os.getcwd()
    os.chdir(root)
    try:
        for k, code in enumerate(blocks):
            exec(compile(code, f"{DOC}:block{k}", "exec"), ns)  # noqa: S102 - the doc's own code
    finally:
        os.chdir(cwd)
    ns["_root"] = root
    return ns


def test_the_run_frames_hold_what_sumo_did(notebook):
    ns = notebook
    fcd = ns["fcd"]
    assert list(fcd.columns) == ["time_s", "vehicle", "speed_mps", "accel_mps2"]
    assert set(fcd["vehicle"].astype(str)) == {f"p0.v{k}" for k in range(5)}
    # Scenario 2 by hand: 30 m/s for 30 s, then braking at 2.5 m/s^2: 17.5 m/s at t = 35 s
    assert ns["lead_speed_35s"] == pytest.approx(30.0 - 2.5 * 5.0, abs=0.26)
    assert ns["speed_range"].loc["p0.v0", "max"] == pytest.approx(30.0, abs=1e-6)
    # the platoon starts at equilibrium: no spacing error before the braking at 30 s
    log = ns["log"]
    assert set(log["vehicle"].astype(str)) == {f"p0.v{k}" for k in range(1, 5)}
    early = log[log["time_s"] < 29.0]["spacing_error_m"].abs().max()
    assert early < 1e-6 and ns["worst_spacing_error_m"].max() > 0.1
    system = ns["system"]
    assert int(system["n_members"]) == 4
    assert "fuel_paper" in ns["moe_paper"].columns and "fuel_paper" not in ns["moe"].columns
    # the four members form one platoon at t = 0: member 1 leads it, 2-4 join
    events = ns["events"]
    assert list(events.columns[:6]) == ["time_s", "vehicle", "platoon", "role", "member", "event"]
    at0 = events[events["time_s"] == 0]
    assert sorted(zip(at0["vehicle"], at0["member"], strict=True)) == [(f"p0.v{m}", m) for m in range(1, 5)]
    assert set(at0["platoon"]) == {0} and set(at0["event"]) <= {"form", "join"}


def test_the_detector_passings_agree_with_the_fcd(notebook):
    ns = notebook
    full = ns["result"].fcd()
    # every vehicle whose front bumper reached 900 m along the road (its lane position on
    # the corridor, which starts at 0 m) entered the loop exactly once
    col = "kilometrage_m" if "kilometrage_m" in full.columns else "x_m"
    reached = set(full[full[col] >= 900.0]["vehicle"].astype(str))
    entered = ns["entered"]
    assert sorted(entered["vehicle"].astype(str)) == sorted(reached) and len(reached) >= 4
    assert set(ns["passings"]["kind"]) == {"instant"}


def test_the_sweep_table_and_sumo_agree(notebook):
    ns = notebook
    table = ns["table"]
    assert table.attrs["n_ok"] == 4 and table.attrs["n_failed"] == 0
    assert len(table) == 4 and (table["status"] == "ok").all()
    assert sorted(zip(table["platoon.n"], table["platoons"], strict=True)) == [(4, 1), (4, 2), (6, 1), (6, 2)]
    # the core integrator's DR against SUMO's run of the same scenario (docs/engine.md: the
    # two agree to well under 2 % on Scenario 2)
    sumo_dr = float(ns["system"]["DR"])
    assert ns["reference_dr"] == pytest.approx(sumo_dr, rel=0.02)
    assert (ns["_root"] / "notebook-demo" / "sweep" / "plots" / "moe_vs_platoon_n.png").stat().st_size > 10_000
    # each row is its point's moe.csv system row
    for row in table.to_dict("records"):
        moe = pd.read_csv(Path(row["run_dir"]) / "moe.csv")
        np.testing.assert_allclose(moe[moe["scope"] == "system"]["DR"], row["DR"], rtol=1e-12)


def test_the_reproduction_compares_with_the_paper(notebook):
    ns = notebook
    cells = ns["dr_cells"]
    assert len(cells) == 4 * 2 and set(cells["scenario"]) == {"S2"}  # four systems, n = 4, 5
    # the paper's numbers are the printed Table 3 (the shipped transcription), each cell's
    # deviation is ours against it
    paper = pd.read_csv(REPO / "sumo_platoon" / "data" / "paper_tables.csv")
    printed = paper[(paper["table"] == 3) & (paper["scenario"] == "S2")]
    for cell in cells.to_dict("records"):
        row = printed[(printed["system"] == cell["system"]) & (printed["r"] == cell["r"])
                      & (printed["n"].astype(str) == str(cell["n"]))]
        assert float(row["value"].iloc[0]) == pytest.approx(float(cell["paper"]))
        assert cell["rel_diff"] == pytest.approx(cell["ours"] / cell["paper"] - 1.0)
    # one study plot per single-platoon table (no two-platoon runs: no Table 7)
    assert ns["study_plots"] == [f"study_table{k}.png" for k in (2, 3, 4, 5, 6)]
    for name in ns["study_plots"]:
        assert (ns["_root"] / "notebook-demo" / "repro" / name).stat().st_size > 10_000


def test_bad_or_missing_files_are_named(notebook, tmp_path):
    from sumo_platoon import api
    from sumo_platoon.errors import OutputReadError

    result = notebook["result"]
    with pytest.raises(OutputReadError, match=r"fcd.parquet: no FCD column speed_kmh"):
        result.fcd(columns=["speed_kmh"])
    # a copy of the run folder without its engine log, with a platoons.csv of its own
    import shutil

    copy = tmp_path / "run"
    shutil.copytree(result.run_dir, copy)
    (copy / "engine_log.csv").unlink()
    (copy / "platoons.csv").unlink(missing_ok=True)
    opened = api.open_run(copy)
    assert opened.platoons().empty  # no platoons.csv: the documented columns, no rows
    assert list(opened.platoons().columns) == ["time_s", "vehicle", "platoon", "role", "member", "event"]
    with pytest.raises(OutputReadError, match=r"engine_log.csv: no engine log.*outputs.engine_log"):
        opened.engine_log()
    (copy / "platoons.csv").write_text("time_s,vehicle,platoon,role,member,event\n"
                                       "12.5,p0.v3,1,leader,0,split\n")
    events = opened.platoons()
    assert events.to_dict("records") == [{"time_s": 12.5, "vehicle": "p0.v3", "platoon": 1,
                                          "role": "leader", "member": 0, "event": "split"}]
    (copy / "platoons.csv").write_text("time_s,vehicle\n1.0,p0.v1\n")
    with pytest.raises(OutputReadError, match=r"platoons.csv: lacks the column\(s\) platoon, role"):
        opened.platoons()
    assert opened.detectors(kind="e2").empty and set(opened.detectors()["kind"]) == {"e1", "instant"}


def test_the_run_plots_are_written(notebook, tmp_path):
    from sumo_platoon.cli.main import main

    assert main(["-q", "plot", str(notebook["result"].run_dir), "--out", str(tmp_path)]) == 0
    names = sorted(p.name for p in tmp_path.glob("*.png"))
    # timespace_platoons.png: the dynamic engine's membership plot (plotting/platoon_plots.py)
    assert names == ["figure3.png", "speed.png", "timespace.png", "timespace_platoons.png",
                     "trajectory.png"]
    assert all((tmp_path / n).stat().st_size > 20_000 for n in names)
