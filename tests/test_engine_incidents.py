"""Physics as status (issue 25, item 4): a run whose CAVs brake past their vType's
emergencyDecel, leave the network without arriving, or collide completes as "incidents",
with the first event named, in the manifest, the CLI's summary line, RunResult and a
sweep's results; --strict makes it a failure. Real SUMO runs of the paper's Scenario 1
(CTG, r = 2) with gains no vehicle can follow, and the same scenario as it ships (ok)."""

from __future__ import annotations

import json
import shutil
import subprocess
from types import SimpleNamespace

import numpy as np
import pytest
from conftest import SCENARIOS, run_cli, run_engine, run_python, write_scenario
from test_engine_collision import BODY as COLLIDING_CS

from sumo_platoon.sumo.incidents import IncidentWatch, emergency_bound_mps2

CTG = SCENARIOS / "scenario1-ctg-r2.toml"


def _cli(*args: str) -> subprocess.CompletedProcess:
    return run_cli(list(args), timeout_s=300)


@pytest.fixture(scope="module")
def stiff(tmp_path_factory):
    """k_s = 1e6: members go from 30 m/s to 0 in one step, then are told 2.6e6 m/s and SUMO
    takes them off the network as 'arrived' (today: status ok, exit 0)."""
    out = tmp_path_factory.mktemp("stiff") / "run"
    return _cli("run", str(CTG), "--set", "platoon.ctg.k_s=1e6", "--out", str(out)), out


def test_a_member_braking_300_mps2_and_vanishing_is_an_incident(stiff):
    proc, out = stiff
    assert proc.returncode == 0, proc.stderr  # the data are valid: not a failure
    m = json.loads((out / "manifest.json").read_text())
    assert m["status"] == "incidents"
    inc = m["incidents"]
    first = inc["first"]
    assert first["kind"] == "emergency_decel" and first["vehicle"] == "p0.v2"
    assert first["time_s"] == pytest.approx(0.4)
    assert "302.6 m/s^2" in first["what"] and "9 m/s^2" in first["what"]
    # p0.v2..v5 are 'arrived' by SUMO at t = 0.5 s, 3.5 km before the corridor's end
    assert inc["vanished"] == 4 and inc["collision"] >= 1 and inc["emergency_decel"] >= 4
    assert inc["count"] == sum(inc[k] for k in ("emergency_decel", "teleported", "vanished",
                                                "collision"))
    summary = proc.stdout.strip().splitlines()[-1]
    assert summary.startswith("scenario1-ctg-r2: incidents (")
    assert "first at t = 0.4 s, p0.v2: emergency decel" in summary
    # the measures are still computed: an unstable platoon is a legitimate study
    assert (out / "moe.csv").is_file() and m.get("moe") == "moe.json"


def test_five_collisions_are_an_incident(tmp_path):
    run = run_engine(CTG, tmp_path / "run", overrides=("platoon.ctg.k_v=-1",))
    m = run.manifest
    assert run.returncode == 0 and m["status"] == "incidents"
    assert m["n_collisions"] == 5 and m["incidents"]["collision"] == 5
    first_collision = min(c["time_s"] for c in m["collisions"])
    assert m["incidents"]["first"]["time_s"] <= first_collision + 1e-9


@pytest.fixture(scope="module")
def shipped(tmp_path_factory):
    """The scenario as it ships: one run for the tests that read it (or damage a copy)."""
    return run_engine(CTG, tmp_path_factory.mktemp("shipped") / "run")


def test_the_shipped_scenario_stays_plain_ok(shipped):
    m = shipped.manifest
    assert m["status"] == "ok" and "incidents" not in m and m["n_collisions"] == 0


# a CS platoon that passes the pre-check and still collides: the collision test's scenario
UNSAFE = COLLIDING_CS


def test_strict_makes_incidents_a_failure(tmp_path):
    # a CS platoon that passes the pre-check and still collides (tests/test_engine_collision.py)
    path = write_scenario(tmp_path, "unsafe", UNSAFE)
    plain = run_engine(path, tmp_path / "plain")
    assert plain.returncode == 0 and plain.manifest["status"] == "incidents"
    assert plain.manifest["incidents"]["first"]["kind"] == "collision"
    strict = run_engine(path, tmp_path / "strict", args=("--no-moe", "--strict"), check=False)
    assert strict.returncode == 1
    m = strict.manifest
    assert m["status"] == "failed" and m["reason"].startswith("--strict: incidents (")
    assert "p0.v1 ran into p0.v0" in m["reason"]
    assert "FAILED: --strict: incidents" in strict.stderr


def test_run_result_shows_the_status_and_the_first_incident(tmp_path):
    proc = run_python(f"""
import json
from sumo_platoon.api import run
r = run({str(CTG)!r}, {str(tmp_path / 'api')!r}, overrides=["platoon.ctg.k_v=-1"], compute_moe=False)
print(json.dumps([r.ok, r.status, r.incidents["first"]["kind"], r.incidents["collision"]]))
""", timeout_s=300)
    assert proc.returncode == 0, proc.stderr
    ok, status, kind, collisions = json.loads(proc.stdout.strip().splitlines()[-1])
    assert ok is True  # completed, its data valid
    assert status == "incidents" and kind in ("collision", "emergency_decel") and collisions == 5


def test_a_sweep_shows_each_points_run_status(tmp_path):
    spec = tmp_path / "sweep.toml"
    spec.write_text(f'name = "kv"\nbase = "{CTG}"\nbackend = "sumo"\n\n[fixed]\n'
                    f'duration_s = 40.0\n\n[grid]\n"platoon.ctg.k_v" = [-1.0, 0.6]\n')
    proc = _cli("sweep", str(spec), "--out", str(tmp_path / "out"), "--no-plots")
    assert proc.returncode == 0, proc.stderr
    import pandas as pd

    results = pd.read_csv(tmp_path / "out" / "results.csv").sort_values("platoon.ctg.k_v")
    assert list(results["status"]) == ["ok", "ok"]  # both computed
    assert list(results["run_status"]) == ["incidents", "ok"]
    assert results["incidents"].iloc[0].startswith("incidents (")
    assert results["incidents"].fillna("").iloc[1] == ""
    assert "1 point(s) with incidents" in proc.stderr


def test_metrics_on_a_manifest_with_a_word_for_a_platoon_is_one_line(shipped, tmp_path):
    run_dir = tmp_path / "run"
    shutil.copytree(shipped.run_dir, run_dir)  # the shared run stays whole
    manifest = json.loads((run_dir / "manifest.json").read_text())
    manifest["vehicles"][0]["platoon"] = "x"
    (run_dir / "manifest.json").write_text(json.dumps(manifest))
    proc = _cli("metrics", str(run_dir))
    assert proc.returncode == 2
    assert "Traceback" not in proc.stderr and len(proc.stderr.strip().splitlines()) == 1
    assert "vehicles[0].platoon = 'x': expected an integer" in proc.stderr


# -- the watch on its own: both sides of each bound --------------------------------------

def _state(ids, speeds):
    fleet = SimpleNamespace(speed_mps=np.asarray(speeds, dtype=float))
    return SimpleNamespace(cav_ids=ids, cav_slots=np.arange(len(ids)), fleet=fleet,
                           start_time_s=0.0, steps_done=0)


def test_the_bound_is_the_vtype_emergency_decel_or_9_for_the_engines_placeholder():
    assert emergency_bound_mps2(7.5) == 7.5
    assert emergency_bound_mps2(1000.0) == 9.0  # outputs_setup.CAV_EMERGENCY_DECEL_MPS2
    assert emergency_bound_mps2(float("nan")) == 9.0


def test_braking_just_past_the_bound_is_noted_just_below_is_not():
    adapter = SimpleNamespace(emergency_decel_mps2=lambda vid: 9.0)
    engine = SimpleNamespace(adapter=adapter)
    watch = IncidentWatch()
    ids = ["a", "b"]
    watch._sense(engine, _state(ids, [30.0, 30.0]), 0.0)
    watch._sense(engine, _state(ids, [30.0 - 0.89, 30.0 - 0.91]), 0.1)  # 8.9 and 9.1 m/s^2
    assert watch.counts["emergency_decel"] == 1 and watch.first["vehicle"] == "b"
    assert watch.first["time_s"] == pytest.approx(0.1)
