"""SUMO and the reference integrator give the same trajectories, vehicle by vehicle.

Each system runs in SUMO (its own process, libsumo) and in ``core.integrator.simulate`` on
the same scenario: Scenario 2's braking from 30 to 10 m/s on the two-edge short corridor,
so vehicles cross an edge boundary. Positions come from SUMO's own FCD output (lane
position plus the lane's corridor offset, read from the network with sumolib), not from
the engine. The bound of the issue is 1e-3 m; SUMO and the integrator compute the same
floating-point sums, so the difference measured is far below it.
"""

from __future__ import annotations

import numpy as np
import pytest
from conftest import fcd_positions, run_engine, write_scenario

from sumo_platoon.core.integrator import simulate
from sumo_platoon.core.profiles import profile_from_dict
from sumo_platoon.scenario import load_scenario

BOUND_M = 1e-3

PLATOON = """
[[platoon]]
system = "{system}"
preset = "{preset}"
n = 5
"""

BODY = """
network = "{networks}/short.net.xml"
duration_s = 45.0
start_position_m = 300.0
step_method = "{step_method}"
chained = true
{platoons}
[leader]
kind = "profile"

[leader.profile]
name = "scenario2"

[detectors]
positions_m = [1100.0]
"""

CASES = {
    "hybrid": [("hybrid", "hybrid-5.2")],
    "cs": [("cs", "cs-5.2")],
    "ctg-r2": [("ctg", "ctg-r2-5.2")],
    "hybrid+cs chained": [("hybrid", "hybrid-5.2"), ("cs", "cs-5.2")],
}


def _compare(tmp_path, short_net, platoons, step_method):
    body = BODY.replace("{step_method}", step_method).replace(
        "{platoons}",
        "".join(PLATOON.format(system=s, preset=p) for s, p in platoons),
    )
    path = write_scenario(tmp_path, "cmp", body)
    run = run_engine(path, tmp_path / "run")
    assert run.manifest["status"] == "ok"
    assert run.manifest["n_collisions"] == 0
    sc = load_scenario(path)
    ref = simulate(
        [p.params for p in sc.platoons], profile_from_dict(sc.leader.profile), sc.duration_s,
        sc.step_s, sc.lag_method, sc.step_method, sc.chained, sc.start_position_m,
    )
    ref["k"] = (ref["time_s"] / sc.step_s).round().astype(int)
    fcd = fcd_positions(run.run_dir, short_net, sc.step_s)
    both = ref.merge(fcd, on=["k", "vehicle"], suffixes=("_ref", "_sumo"), how="left")
    assert len(both) == len(ref) and both["x_m"].notna().all(), "SUMO misses vehicle-steps"
    assert both["lane"].str.startswith("short_b").any(), "nobody crossed the edge boundary"
    dx = (both["x_m"] - both["position_m"]).abs()
    dv = (both["speed_mps_sumo"] - both["speed_mps_ref"]).abs()
    per_vehicle = dx.groupby(both["vehicle"]).max()
    assert per_vehicle.max() < BOUND_M, per_vehicle.to_dict()
    assert dv.max() < BOUND_M
    # the run really exercised the laws: the platoon braked by 20 m/s
    assert ref["speed_mps"].min() < 10.5
    # the corridor keeps its unchecked laws (speed mode 32): SUMO applied every command,
    # one per member and step (sent at steps 0..N-1, each compared at the next)
    authority = run.manifest["authority"]
    members = [r for r in run.manifest["vehicles"] if r["role"] == "member"]
    steps = round(sc.duration_s / sc.step_s)
    assert authority["commanded_vehicle_steps"] == len(members) * steps
    assert authority["run"] == 1.0 and authority["overruled_vehicle_steps"] == 0
    assert all(r["authority"] == 1.0 and r["commanded_steps"] == steps for r in members)
    assert run.manifest["formation"]["speed_mode"] == 32
    return float(per_vehicle.max()), float(dv.max())


@pytest.mark.parametrize("case", list(CASES))
def test_sumo_matches_integrator_ballistic(tmp_path, short_net, case):
    dx, dv = _compare(tmp_path, short_net, CASES[case], "ballistic")
    print(f"{case}: max |dx| = {dx:.3g} m, max |dv| = {dv:.3g} m/s")


def test_sumo_matches_integrator_euler(tmp_path, short_net):
    """SUMO's default step method (x += v_new dt) against the integrator's euler rule."""
    dx, dv = _compare(tmp_path, short_net, CASES["hybrid"], "euler")
    print(f"euler: max |dx| = {dx:.3g} m, max |dv| = {dv:.3g} m/s")


def test_mismatched_step_methods_do_differ(tmp_path, short_net):
    """The comparison can fail: a SUMO run in Euler against a ballistic integration."""
    path = write_scenario(tmp_path, "mismatch", BODY.replace("{step_method}", "euler").replace(
        "{platoons}", PLATOON.format(system="hybrid", preset="hybrid-5.2")))
    run = run_engine(path, tmp_path / "run")
    sc = load_scenario(path)
    ref = simulate([p.params for p in sc.platoons], profile_from_dict(sc.leader.profile),
                   sc.duration_s, sc.step_s, sc.lag_method, "ballistic", sc.chained,
                   sc.start_position_m)
    ref["k"] = (ref["time_s"] / sc.step_s).round().astype(int)
    fcd = fcd_positions(run.run_dir, short_net, sc.step_s)
    both = ref.merge(fcd, on=["k", "vehicle"])
    assert np.max(np.abs(both["x_m"] - both["position_m"])) > 100 * BOUND_M
