"""Who is ahead from the lanes' vehicle lists (sumo/leaders.py) against SUMO's getLeader.

Every formation of a real run asks both: the lane-list answer, which asks getLeader only
where the vehicle directly ahead on the lane is not the one known, and getLeader for every
CAV. They must name the same leader with the same gap (to rounding), on a shared
three-lane road where humans change lanes in front of CAVs, on a ring whose CAVs follow
each other across edges and junctions, and at a junction where the platoon turns; and the
lane lists must spare most of the getLeader calls, or they are not worth having.
"""

from __future__ import annotations

import json

import pytest
from conftest import REPO, built_network, run_python

from sumo_platoon.core.fleet import LINK_DRIFT_TOLERANCE_M

SPY = r"""
import json, sys
from pathlib import Path
import numpy as np
from sumo_platoon.scenario import load_scenario
from sumo_platoon.sumo import engine as E
from sumo_platoon.sumo.leaders import LaneLeaders

stats = dict(formations=0, cav_checks=0, asked=0, mismatches=[], cut_ins=0, worst_gap_m=0.0)

find = LaneLeaders.find

def spy(self, ad, fleet, ids, slots, range_m):
    asked = []
    real = ad.leaders
    ad.leaders = lambda vids, r: (asked.extend(vids), real(vids, r))[1]
    try:
        got_ids, got_gaps = find(self, ad, fleet, ids, slots, range_m)
    finally:
        ad.leaders = real
    known = fleet.ahead[slots].copy()
    truth = real(ids, range_m)
    stats["formations"] += 1
    stats["cav_checks"] += len(ids)
    stats["asked"] += len(asked)
    for j, (tid, tgap) in enumerate(truth):
        gid, ggap = got_ids[j], float(got_gaps[j])
        none_t = tid == "" or tgap > range_m
        none_g = gid == "" or ggap > range_m
        if none_t and none_g:
            continue
        if tid in fleet.slot_of and known[j] >= 0 and fleet.slot_of[tid] != known[j]:
            stats["cut_ins"] += 1  # a new vehicle ahead of a CAV that had one
        if gid != tid or none_t != none_g:
            stats["mismatches"].append([ids[j], gid, tid, ggap, tgap])
        else:
            stats["worst_gap_m"] = max(stats["worst_gap_m"], abs(ggap - tgap))
    return got_ids, got_gaps

LaneLeaders.find = spy
sc = load_scenario(sys.argv[1], sys.argv[3:])
result = E.Engine(sc, Path(sys.argv[2]), E.RunOptions(compute_moe=False)).run()
stats["status"] = result.manifest["status"]
stats["collisions"] = result.manifest["n_collisions"]
print(json.dumps(stats))
"""


def _spied(cfg, run_dir, *sets) -> dict:
    code = f"import sys; sys.argv = ['spy', {str(cfg)!r}, {str(run_dir)!r}, *{list(sets)!r}]\n" + SPY
    proc = run_python(code, timeout_s=300)
    assert proc.returncode == 0, proc.stderr[-3000:]
    return json.loads(proc.stdout.strip().splitlines()[-1])


def _assert_same_as_getleader(stats: dict, min_spared: float, gap_bound_m: float) -> None:
    assert stats["status"] == "ok"
    assert stats["formations"] > 100 and stats["cav_checks"] > 1000
    assert stats["mismatches"] == [], stats["mismatches"][:5]
    # the gap from the odometers and the link against getLeader's own
    assert stats["worst_gap_m"] < gap_bound_m, stats["worst_gap_m"]
    spared = 1.0 - stats["asked"] / stats["cav_checks"]
    assert spared >= min_spared, (spared, stats)


def test_a_shared_road_with_human_lane_changes(tmp_path):
    stats = _spied(REPO / "scenarios" / "flow_corridor" / "flow.sumocfg", tmp_path / "run",
                   "duration_s=150")
    _assert_same_as_getleader(stats, min_spared=0.7, gap_bound_m=1e-6)  # rounding only
    assert stats["cut_ins"] >= 3  # humans did come between CAVs, and were seen at once
    print(stats["asked"], "of", stats["cav_checks"], "asked;", stats["cut_ins"], "cut-ins")


@pytest.mark.parametrize("name", ["ring", "junction"])
def test_across_edges_and_junctions(tmp_path, name):
    folder = built_network(tmp_path, name)
    stats = _spied(folder / f"{name}.sumocfg", tmp_path / "run", "duration_s=120")
    # first on their lane, CAVs ask SUMO: on short edges that is more of them. Through a
    # junction two internal lanes' paths differ by millimetres; the fleet keeps a link
    # within LINK_DRIFT_TOLERANCE_M of getLeader's (as it did when getLeader was asked
    # every step), and a lane-list gap is that link's
    _assert_same_as_getleader(stats, min_spared=0.3, gap_bound_m=LINK_DRIFT_TOLERANCE_M)
    print(name, stats["asked"], "of", stats["cav_checks"], "asked")
