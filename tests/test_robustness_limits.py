"""Sizes that would exhaust the machine, through the real command line (issue 14, item 3).

The same machinery as tests/test_robustness_table.py (its Case, its checks: exit code, no
traceback, one ``sumo-platoon CMD: error:`` line naming key, value and limit), on cases
that need no SUMO run: each is refused before anything of its size is allocated, and each
must be refused within a few seconds and a bounded amount of memory. The second table of
docs/robustness.md is generated from these cases; to rewrite it:

    SUMO_PLATOON_REGENERATE_DOCS=1 python -m pytest tests/test_robustness_limits.py
"""

from __future__ import annotations

import resource
import subprocess
import time
from pathlib import Path

import pandas as pd
import pytest
from conftest import check_doc_block, run_cli
from test_robustness_table import GOOD, C, Case, message_of, problems, run_in_process

ROOT = Path(__file__).resolve().parent.parent
DOCS = ROOT / "docs" / "robustness.md"
_START, _END = "<!-- limits-table:start -->", "<!-- limits-table:end -->"
BIG = "100000000000000000000000"  # 10^23, as an integer

CASES: list[Case] = [
    # --- run -------------------------------------------------------------------------------
    C("platoon of 10^23 vehicles", f"run good.toml --set platoon.n={BIG}",
      ["platoon.n", BIG, "24 digits", "MAX_INTEGER_DIGITS"]),
    C("platoon above the size limit", "run good.toml --set platoon.n=30000",
      ["platoon[0].n", "30,000", "MAX_PLATOON_SIZE"]),
    C("too many vehicles in all", "run two_big.toml",
      ["two_big.toml", "platoon", "38,006 vehicles in 3 platoon(s)", "MAX_VEHICLES"]),
    C("an integer of 400 digits in the file", "run int400.toml",
      ["int400.toml", "duration_s", "400 digits", "MAX_INTEGER_DIGITS"]),
    C("a --set value of 5,000 digits", ["run", "good.toml", "--set", "duration_s=" + "9" * 5000],
      ["duration_s", "5,000 characters", "MAX_INTEGER_DIGITS"]),
    C("arrays nested 5,000 deep", "run deep_arrays.toml",
      ["deep_arrays.toml", "nested", "MAX_NESTING_DEPTH"]),
    C("tables nested 3,000 deep", "run deep_tables.toml",
      ["deep_tables.toml", "nested", "MAX_NESTING_DEPTH"]),
    C("duration of 10^12 s", "run good.toml --set duration_s=1e12",
      ["duration_s", "1e+12 s", "10,000,000 steps", "MAX_STEPS"]),
    C("leader CSV at /dev/zero",
      ["run", "good.toml", "--set", 'leader.profile={name="csv", path="/dev/zero"}'],
      ["leader.profile", "/dev/zero", "MAX_PROFILE_CSV_BYTES"]),
    C("leader CSV of 1 GB", ["run", "good.toml", "--set", 'leader.profile={name="csv", path="big.csv"}'],
      ["leader.profile", "big.csv", "MAX_PROFILE_CSV_BYTES"]),
    C("leader CSV with a 200 kB field",
      ["run", "good.toml", "--set", 'leader.profile={name="csv", path="field.csv"}'],
      ["field.csv", "line 2", "MAX_CSV_FIELD_CHARS"]),
    C("profile ramping to 1000 m/s",
      ["run", "good.toml", "--set", "duration_s=100", "--set", 'leader.profile={name="csv", path="ramp.csv"}'],
      ["leader.profile", "60.180 m/s at t = 4.1 s", "MAX_LEADER_SPEED_MPS", "maxSpeed"]),
    C("misspelt car-following parameter of the SUMO-driven leader (did-you-mean)",
      "run sumo_leader.toml --set leader.car_following_params.acel=1.5",
      ["leader.car_following_params.acel", "'acel'", "did you mean 'accel'", "route.xsd"]),
    # --- simulate ---------------------------------------------------------------------------
    C("duration of 10^12 s", "simulate --duration 1e12", ["--duration", "1e+12 s", "MAX_STEPS"]),
    C("step 0", "simulate --step 0", ["--step", "0.0", "> 0"]),
    C("step nan", "simulate --step nan", ["--step", "nan", "finite"]),
    C("platoon above the size limit", "simulate --n 100000000000",
      ["--n", "100,000,000,000", "MAX_PLATOON_SIZE"]),
    C("more vehicle-steps than the integrator holds", "simulate --n 1000 --platoons 10",
      ["--duration", "12,011,201 vehicle-steps", "MAX_REFERENCE_VEHICLE_STEPS"]),
    C("leader CSV at /dev/zero", "simulate --profile csv --profile-param path=/dev/zero",
      ["/dev/zero", "MAX_PROFILE_CSV_BYTES"]),
    C("profile parameter nested 5,000 deep",
      ["simulate", "--profile", "sinusoid", "--profile-param", "period_s=" + "[" * 5000],
      ["--profile-param period_s", "nested", "MAX_NESTING_DEPTH"]),
    # --- stability --------------------------------------------------------------------------
    C("platoon of 10^11", "stability --n 100000000000",
      ["--n", "100,000,000,000", "MAX_PLATOON_SIZE"]),
    C("platoon x frequencies above the report's limit", "stability --n 5000",
      ["--n/size", "5000 vehicles x 2001 points", "MAX_STABILITY_CELLS"]),
    C("frequency points above the limit", "stability --points 100000000",
      ["--points", "100,000,000", "MAX_FREQUENCY_POINTS"]),
    C("--set size of 10^11", "stability --set size=100000000000",
      ["100,000,000,000", "MAX_PLATOON_SIZE"]),
    # --- metrics ----------------------------------------------------------------------------
    C("measurement position nan", "metrics nowhere_dir --at nan", ["--at nan", "finite"]),
    C("manifest nested 100,000 deep", "metrics r_deep",
      ["r_deep/manifest.json", "nested too deep", "MAX_NESTING_DEPTH"]),
    # --- sweep ------------------------------------------------------------------------------
    C("every point of 10^23 vehicles", "sweep sweep_big.toml --out sw_big",
      ["sweep_big.toml", "grid.platoon.n", BIG, "MAX_INTEGER_DIGITS"]),
    C("a grid of 10^8 points", "sweep sweep_many.toml --out sw_many",
      ["sweep_many.toml", "grid", "100,000,000 points", "MAX_SWEEP_POINTS"]),
]


def build_workspace(ws: Path) -> None:
    (ws / "corridor.net.xml").symlink_to(ROOT / "networks" / "corridor.net.xml")
    (ws / "good.toml").write_text(GOOD)
    (ws / "two_big.toml").write_text(GOOD + '[[platoon]]\npreset = "hybrid-5.2"\nn = 19000\n'
                                     + '[[platoon]]\npreset = "hybrid-5.2"\nn = 19000\n')
    (ws / "sumo_leader.toml").write_text(GOOD.replace(
        'kind = "profile"\nprofile = { name = "scenario2" }', 'kind = "sumo"'))
    (ws / "int400.toml").write_text(GOOD.replace("duration_s = 5.0", "duration_s = 1" + "0" * 399))
    (ws / "deep_arrays.toml").write_text(GOOD + "x = " + "[" * 5000 + "]" * 5000 + "\n")
    (ws / "deep_tables.toml").write_text(GOOD + "[" + ".".join(["a"] * 3000) + "]\nx = 1\n")
    with open(ws / "big.csv", "wb") as handle:
        handle.truncate(2**30)  # sparse: 1 GB to read, no disk used
    (ws / "field.csv").write_text("time_s,speed_mps\n0," + "1" * 200_000 + "\n1,20\n")
    (ws / "ramp.csv").write_text("time_s,speed_mps\n0,20\n100,1000\n")
    (ws / "r_deep").mkdir()
    (ws / "r_deep" / "manifest.json").write_text("[" * 100_000 + "]" * 100_000)
    sweep = 'name = "s"\nbase = "good.toml"\nbackend = "reference"\n'
    (ws / "sweep_big.toml").write_text(sweep + f'[grid]\n"platoon.n" = [{BIG}]\n')
    (ws / "sweep_many.toml").write_text(
        sweep + "[grid]\n" + "".join(f'"k{i}" = [{", ".join(map(str, range(100)))}]\n'
                                    for i in range(4)))
    (ws / "sweep_alone.toml").write_text(
        sweep + f'[grid]\n"platoon.n" = [4, {BIG}, 30000, 5]\n')
    (ws / "sweep_done.toml").write_text(sweep + '[grid]\n"platoon.n" = [4]\n')


@pytest.fixture(scope="module")
def workspace(tmp_path_factory) -> Path:
    ws = tmp_path_factory.mktemp("limits")
    build_workspace(ws)
    return ws


@pytest.fixture(scope="module")
def outcomes(workspace):
    results = {}
    for case in CASES:
        t0 = time.perf_counter()
        results[case.id] = run_in_process(case, workspace)
        results[case.id].extra["wall_s"] = time.perf_counter() - t0
    return results


def test_case_ids_are_unique_and_cover_every_command():
    assert len({c.id for c in CASES}) == len(CASES)
    assert {c.command for c in CASES} >= {"run", "simulate", "stability", "sweep", "metrics"}


@pytest.mark.parametrize("case", CASES, ids=[c.id for c in CASES])
def test_size_refused_quickly_with_key_value_and_limit(case, outcomes, workspace):
    outcome = outcomes[case.id]
    found = problems(case, outcome, workspace)
    assert not found, f"{case.id}: {'; '.join(found)}\n{outcome.stderr}"
    assert outcome.extra["wall_s"] < 10.0, f"{case.id}: took {outcome.extra['wall_s']:.1f} s"


def test_the_refusals_stayed_small_in_memory(outcomes):
    # every case ran in this process: its peak RSS bounds what any of them allocated
    peak_mb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    assert peak_mb < 1500, f"peak RSS {peak_mb:.0f} MB"


def _sweep(ws: Path, *argv: str) -> subprocess.CompletedProcess:
    return run_cli(["sweep", *argv], timeout_s=300, cwd=ws)  # this tree's package (conftest)


def test_a_sweep_point_past_a_limit_fails_alone_and_the_others_run(workspace):
    proc = _sweep(workspace, "sweep_alone.toml", "--out", "sw_alone")
    assert proc.returncode == 1, proc.stderr
    results = pd.read_csv(workspace / "sw_alone" / "results.csv", dtype={"platoon.n": str})
    status = dict(zip(results["platoon.n"], results["status"], strict=True))
    assert status == {"4": "ok", BIG: "failed", "30000": "failed", "5": "ok"}
    errors = dict(zip(results["platoon.n"], results["error"], strict=True))
    assert "MAX_INTEGER_DIGITS" in errors[BIG] and "MAX_PLATOON_SIZE" in errors["30000"]
    assert (results.loc[results.status == "ok", "n_members"] == [4, 5]).all()


def test_a_done_json_holding_a_number_is_run_again(workspace):
    first = _sweep(workspace, "sweep_done.toml", "--out", "sw_done")
    assert first.returncode == 0, first.stderr
    (done,) = (workspace / "sw_done").rglob("done.json")
    done.write_text("1")
    again = _sweep(workspace, "sweep_done.toml", "--out", "sw_done")
    assert again.returncode == 0, again.stderr
    assert "1 ok (0 from before)" in again.stderr  # not reused, not a traceback


def render_table(outcomes, ws: Path) -> str:
    rows = ["| command | size | command line | exit | message |", "|---|---|---|---|---|"]
    for case in CASES:
        o = outcomes[case.id]
        argv = [a if len(a) <= 60 else a[:40] + f"...({len(a):,} characters)" for a in case.argv]
        line = " ".join(a if " " not in a else f"'{a}'" for a in argv)
        message = message_of(case, o, ws) or "(nothing)"
        cells = [case.command, case.what, f"`sumo-platoon {line}`", str(o.code), f"`{message}`"]
        rows.append("| " + " | ".join(c.replace("|", "\\|") for c in cells) + " |")
    return "\n".join(rows)


def test_docs_table_is_current(outcomes, workspace):
    table = render_table(outcomes, workspace)
    check_doc_block(DOCS, _START, _END, table, "tests/test_robustness_limits.py")
