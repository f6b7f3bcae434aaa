"""Smoke test of tools/bench.py --quick: it runs real SUMO (libsumo, in a subprocess) and
writes a JSON report with every field docs/performance.md describes.

Timings are not asserted against targets (a loaded CI machine would fail them); what is
checked is that the numbers exist, are consistent with each other and with counts known
independently (vehicles, FCD rows of a run of known length).
"""

from __future__ import annotations

import json
import math
import subprocess
import sys
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
BENCH = ROOT / "tools" / "bench.py"
MODES = ("a", "b-hybrid", "b-ctg", "b-cs", "c", "d", "e")
SPREAD_KEYS = {"min", "median", "max", "runs"}
RATIO_KEYS = {
    "b_over_a", "b_ctg_over_a", "b_cs_over_a", "c_over_a", "law_share_b_minus_c_over_b",
    "b_over_d", "e_over_b",
}


@pytest.fixture(scope="module")
def quick_report(tmp_path_factory):
    out = tmp_path_factory.mktemp("bench")
    t0 = time.perf_counter()
    proc = subprocess.run(
        [sys.executable, str(BENCH), "--quick", "--out", str(out), "--cache", str(out / "cache")],
        capture_output=True, text=True, timeout=180, cwd=ROOT,
    )
    elapsed = time.perf_counter() - t0
    assert proc.returncode == 0, proc.stderr[-3000:]
    doc = json.loads((out / "BENCH.json").read_text())
    return doc, (out / "BENCH.md").read_text(), elapsed


def _check_spread(sp: dict, what: str) -> None:
    assert SPREAD_KEYS <= set(sp), what
    runs = sp["runs"]
    assert all(math.isfinite(x) and x > 0 for x in runs), what
    assert sp["min"] == min(runs) and sp["max"] == max(runs), what
    assert sp["min"] <= sp["median"] <= sp["max"], what


def test_quick_runs_under_a_minute(quick_report):
    doc, _, elapsed = quick_report
    assert elapsed < 60, f"--quick took {elapsed:.0f} s"
    assert doc["meta"]["repeats"] == 2


def test_every_mode_is_timed_with_its_spread(quick_report):
    doc, _, _ = quick_report
    (size,) = doc["sizes"]
    assert size["cavs"] == 20 and size["vehicles"] == 21  # 2 platoons of 10 + vehicle 0
    assert set(size["modes"]) == set(MODES)
    for mode, rec in size["modes"].items():
        for key in ("us_per_vehicle_step", "cpu_us_per_vehicle_step", "loop_s", "loop_cpu_s",
                    "total_s", "peak_rss_mb", "base_rss_mb"):
            _check_spread(rec[key], f"{mode}.{key}")
            assert len(rec[key]["runs"]) == 2
        # the per-vehicle-step figure is the loop time over steps x vehicles, run by run
        for us, loop_s in zip(rec["us_per_vehicle_step"]["runs"], rec["loop_s"]["runs"], strict=True):
            assert us == pytest.approx(1e6 * loop_s / (size["steps"] * size["vehicles"]))
        for us, cpu_s in zip(rec["cpu_us_per_vehicle_step"]["runs"], rec["loop_cpu_s"]["runs"], strict=True):
            assert us == pytest.approx(1e6 * cpu_s / (size["steps"] * size["vehicles"]))


def test_ratios_follow_from_the_timings(quick_report):
    doc, _, _ = quick_report
    (size,) = doc["sizes"]
    for clock, key in (("cpu", "cpu_us_per_vehicle_step"), ("wall", "us_per_vehicle_step")):
        med = {m: r[key]["median"] for m, r in size["modes"].items()}
        runs = {m: r[key]["runs"] for m, r in size["modes"].items()}
        for stat in ("median", "min", "paired"):
            assert set(size["ratios"][clock][stat]) == RATIO_KEYS
        ratios = size["ratios"][clock]["median"]
        assert ratios["b_over_a"] == pytest.approx(med["b-hybrid"] / med["a"])
        assert ratios["c_over_a"] == pytest.approx(med["c"] / med["a"])
        assert ratios["law_share_b_minus_c_over_b"] == pytest.approx((med["b-hybrid"] - med["c"]) / med["b-hybrid"])
        assert ratios["b_over_d"] == pytest.approx(med["b-hybrid"] / med["d"])
        # two rounds: the paired ratio is the mean of the two within-round ratios
        pairs = [b / a for b, a in zip(runs["b-hybrid"], runs["a"], strict=True)]
        assert size["ratios"][clock]["paired"]["b_over_a"] == pytest.approx(sum(pairs) / 2)
    assert set(doc["targets"]) == {"b_over_a_at_1000", "law_share_at_1000", "flat_100_to_5000",
                                   "integrator_20x_at_1000"}


def test_no_python_loop_over_vehicles_in_the_step(quick_report):
    """The same number of Python lines per step for 11 and 101 vehicles: the law and the
    engine's step loop loop over vehicles only in C (numpy, map over SWIG built-ins)."""
    doc, _, _ = quick_report
    pl = doc["python_loops"]
    assert set(pl["by_vehicles"]) == {"11", "101"}
    small, large = pl["by_vehicles"]["11"], pl["by_vehicles"]["101"]
    assert small["control_loop_lines_per_step"] == large["control_loop_lines_per_step"] > 0
    assert small["engine_loop_lines_per_step"] == large["engine_loop_lines_per_step"] > 0
    # the counter does see per-vehicle Python loops: the loop's one-off set-up has some
    assert large["engine_loop_setup_lines"] - small["engine_loop_setup_lines"] >= 90
    assert pl["law_lines_independent_of_vehicles"] and pl["engine_lines_independent_of_vehicles"]


def test_sensing_memory_and_postprocessing_sections(quick_report):
    doc, md, _ = quick_report
    patterns = doc["sensing"]["us_per_vehicle_step"]
    assert set(patterns) == {"getters-listcomp", "getters-map", "builtins-map", "builtins-fromiter",
                             "lanepos-map", "subscriptions", "lane-context"}
    for name, rec in patterns.items():
        for key in ("sense", "set", "step", "wall", "total"):
            _check_spread(rec[key], f"{name}.{key}")
    # the adapter's own pattern, once per benchmarked size
    scaling = doc["sensing_scaling"]
    assert [s["vehicles"] for s in scaling] == [v["vehicles"] for v in doc["sizes"]]
    for s in scaling:
        _check_spread(s["us_per_vehicle_step"]["builtins-map"]["total"], "scaling.total")
    assert "### The adapter's coupling" in md
    assert [m["fcd_parquet"] for m in doc["memory"]] == [False, True]
    for m in doc["memory"]:
        assert math.isfinite(m["traced_growth_kb_per_1000_steps"])
        assert math.isfinite(m["rss_growth_mb_per_1000_steps"])
        assert m["tracemalloc_peak_mb"] > 0
    post = doc["postprocessing"]
    assert "moe_error" not in post, post.get("moe_error")
    # 21 vehicles written at t = 0, 0.1, ..., 30 s: 301 rows each
    assert post["fcd_rows"] == 21 * 301
    assert 0 < post["read_fcd_s"] <= post["read_and_moe_s"] + 1.0
    assert doc["meta"]["ru_maxrss_mb"] > 0 and doc["meta"]["sumo"]
    assert "| mode |" in md and "### Ratios, cpu time" in md and "### Post-processing" in md


PATTERN_CHECK = r"""
import sys, tempfile
from pathlib import Path
import numpy as np
from sumo_platoon.sumo.fast_io import SENSE_PATTERNS, SensingAdapter

net = Path(sys.argv[1])
work = Path(tempfile.mkdtemp())
routes = work / "r.rou.xml"
vehicles = "".join(
    f'<vehicle id="v{k}" type="t" route="r" depart="0" departPos="{400 - 20 * k}" '
    f'departSpeed="{10 + k}" departLane="0" insertionChecks="none"/>' for k in range(5))
routes.write_text(
    '<routes><vType id="t" vClass="custom1" length="5" minGap="0" accel="100" decel="9" '
    'emergencyDecel="1000" sigma="0"/><route id="r" edges="short_a short_b"/>' + vehicles + "</routes>")
ad = SensingAdapter()
ad.start(["sumo", "-n", str(net), "-r", str(routes), "--no-step-log", "true",
          "--step-method.ballistic", "true", "--no-warnings", "true"], 0.1)
try:
    ad.step()
    ids = [f"v{k}" for k in range(5)]
    ad.take_control(ids)
    senses = {p: ad.sense_pattern(p, ids, ["short_a_0", "short_b_0"]) for p in SENSE_PATTERNS}
    target = np.array([12.0, 11.5, 13.25, 9.0, 14.0])
    for _ in range(3):
        ad.set_speeds(ids, target)
        ad.step()
    ref_od, ref_sp = np.zeros(5), np.zeros(5)
    ad.sense(ids, ref_od, ref_sp)
    assert np.allclose(ref_sp, target), ref_sp  # setSpeed took effect exactly
    assert np.all(ref_od > 0)
    for p, sense in senses.items():
        od, sp = np.zeros(5), np.zeros(5)
        sense(od, sp)
        assert np.array_equal(sp, ref_sp), (p, sp)
        if p != "lanepos-map":  # the lane position is another quantity than the odometer
            assert np.array_equal(od, ref_od), (p, od)
finally:
    ad.close()
print("ok")
"""


def test_every_sensing_pattern_reads_what_the_adapter_reads():
    """The benchmark's sensing patterns against SumoAdapter.sense, in real SUMO."""
    net = ROOT / "networks" / "short.net.xml"
    proc = subprocess.run([sys.executable, "-c", PATTERN_CHECK, str(net)],
                          capture_output=True, text=True, timeout=60, cwd=ROOT)
    assert proc.returncode == 0 and proc.stdout.strip().endswith("ok"), proc.stderr[-2000:]
