"""SUMO's safety as the floor on a user's network: an on-ramp merge (tests/data/onramp,
built here by netconvert with its connections file: the acceleration lane merge_0 ends
250 m after the ramp joins a two-lane motorway; CAV and human flows on both).

Plain sumo on these files: 0 collisions, 0 emergency warnings. With SUMO's safe speed off
for the CAVs (speed mode 32, the engine's old default where nothing yields) ramp CAVs run
to the lane's end and stand there (over 1,000 emergency-stop warnings); with it kept (25, the default) nobody
collides, SUMO brakes a CAV harder than its vType allows only where overrules.csv says,
CAVs beside the acceleration lane open gaps for the mergers, and platoons stay chains of at
most n with one member of each number."""

from __future__ import annotations

import subprocess

import pandas as pd
import pytest
import sumolib
from conftest import built_network, run_engine

from sumo_platoon.measures.platoons import membership, read_events
from sumo_platoon.outputs.fcd import find_fcd, read_fcd


def _emergency_warnings(log: str) -> int:
    return sum("emergency" in line.lower() for line in log.splitlines())


@pytest.fixture(scope="module")
def onramp(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("onramp")
    folder = built_network(tmp, "onramp", "-x", "onramp.con.xml")
    cfg = folder / "onramp.sumocfg"
    plain = subprocess.run([sumolib.checkBinary("sumo"), "-c", str(cfg), "--no-step-log",
                            "--seed", "42", "--tripinfo-output", str(tmp / "plain.xml")],
                           capture_output=True, text=True, timeout=120)
    safe = run_engine(cfg, tmp / "safe", args=())
    unsafe = run_engine(cfg, tmp / "unsafe", overrides=["speed_mode=32"])
    return plain, safe, unsafe


def test_plain_sumo_is_clean_and_speed_mode_32_is_not(onramp):
    plain, _, unsafe = onramp
    assert plain.returncode == 0
    assert "collision" not in plain.stderr.lower() and _emergency_warnings(plain.stderr) == 0
    # the old default: ramp CAVs run to the end of the acceleration lane and stand there
    # (SUMO's "emergency stop at the end of lane" every step; with the speed factor counted
    # twice it also gave 5 collisions here)
    log = (unsafe.run_dir / "sumo.log").read_text()
    assert _emergency_warnings(log) > 100 and "emergency stop at the end of lane 'merge_0'" in log
    assert any("SUMO's safe speed is off" in w for w in unsafe.manifest["warnings"])


def test_the_merge_is_safe_with_sumos_safe_speed_kept(onramp):
    _, safe, _ = onramp
    m = safe.manifest
    assert m["status"] == "ok" and m["n_collisions"] == 0
    assert m["formation"]["speed_mode"] == 25
    assert _emergency_warnings((safe.run_dir / "sumo.log").read_text()) == 0
    # SUMO lowered some commands (at the lane's end, behind a merger), and said where
    a = m["authority"]
    assert 0.9 < a["run"] < 1.0
    assert a["run"] == pytest.approx(1 - a["overruled_vehicle_steps"] / a["commanded_vehicle_steps"])
    overrules = pd.read_csv(safe.run_dir / "overrules.csv")
    assert len(overrules) == a["overruled_vehicle_steps"]
    hard = overrules[overrules["emergency"] == 1]
    assert len(hard) == a["emergency_vehicle_steps"]
    assert (hard["accel_mps2"] >= -9.0).all()  # within SUMO's emergencyDecel
    assert hard["context"].str.contains("lane ").all()
    cavs = [r for r in m["vehicles"] if r.get("kind") == "cav"]
    assert len(cavs) > 100
    assert sum(r["commanded_steps"] for r in cavs) == a["commanded_vehicle_steps"]
    # CAVs beside the acceleration lane let mergers in
    assert m["gap_opening"]["mergers_helped"] >= 5 and m["gap_opening"]["vehicle_steps"] > 50


def test_every_platoon_is_a_chain_of_at_most_n(onramp):
    _, safe, _ = onramp
    events = read_events(safe.run_dir / "platoons.csv")
    samples = membership(events, read_fcd(find_fcd(safe.run_dir)))
    per = samples.groupby(["time_s", "platoon"])["member"]
    assert per.size().max() <= 10  # platoon.n of hybrid-5.2
    assert (per.nunique() == per.size()).all()  # one member of each number
    assert per.size().max() >= 3  # platoons did form
