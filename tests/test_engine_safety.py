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
    assert hard["context"].astype(str).str.contains("lane ").all()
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


def test_no_cav_is_faster_than_sumo_allows_under_a_variable_speed_sign(tmp_path):
    """scenarios/safety/vss_inline: the sign lowers 33.33 -> 22.22 m/s at 60 s and -> 13.89
    at 150 s. Every controlled CAV, every step: its speed <= SUMO's own limit for it (the
    sign's limit x its speedFactor, getAllowedSpeed), except just after the sign stepped
    down, when it brakes towards the new limit at its vType's 4.5 m/s^2 (as SUMO's own
    drivers do) and never more slowly."""
    import numpy as np

    from sumo_platoon.scenario.sumocfg import load_sumocfg
    from sumo_platoon.sumo.engine import Engine, RunOptions, StepObserver

    class Excess(StepObserver):
        def __init__(self):
            self.by_vehicle: dict[str, list[tuple[float, float]]] = {}

        def stepped(self, engine, state, step):
            present = set(engine.adapter.vehicle_ids())  # arrivals leave the list next step
            ids = [v for v in state.controlled_ids if v in present]
            if not ids:
                return
            allowed = np.array(engine.adapter.allowed_speeds(ids))
            odometer, speed = np.zeros(len(ids)), np.zeros(len(ids))
            engine.adapter.sense(ids, odometer, speed)
            t = engine.adapter.time_s()
            for vid, excess in zip(ids, speed - allowed, strict=True):
                self.by_vehicle.setdefault(vid, []).append((t, float(excess)))

    root = __import__("pathlib").Path(__file__).resolve().parents[1]
    sc = load_sumocfg(root / "scenarios" / "safety" / "vss_inline" / "vss_inline.sumocfg")
    probe = Excess()
    result = Engine(sc, tmp_path / "run", RunOptions(compute_moe=False), observers=[probe]).run()
    assert result.manifest["status"] == "ok", result.manifest["reason"]
    assert result.manifest["n_collisions"] == 0
    over = 0
    for rows in probe.by_vehicle.values():
        for (t0, e0), (t1, e1) in zip(rows, rows[1:], strict=False):
            if e0 > 1e-6 and abs(t1 - t0 - 0.1) < 1e-6:
                over += 1
                assert e1 <= max(e0 - 4.5 * 0.1 + 1e-6, 1e-6), (t0, e0, e1)
    # the sign stepped down twice under CAVs that had to brake: a few seconds of it, no more
    assert 5 <= over <= 400
    worst = max(e for rows in probe.by_vehicle.values() for _, e in rows)
    assert 5.0 < worst <= 33.33 - 22.22 + 1e-6


def test_a_users_cav_vtypes_are_checked_each_behind_its_own_leader(tmp_path):
    """scenarios/safety/busstops with its bus vType declared before the car: chained one
    behind the other, the pre-check put a car (10 m front-to-front) behind a 12 m bus and
    refused the file (-2 m at standstill); a user's vTypes are classes, not a corridor."""
    import dataclasses
    import re
    import shutil
    from pathlib import Path

    from sumo_platoon.precheck import precheck
    from sumo_platoon.scenario.sumocfg import load_sumocfg

    src = Path(__file__).resolve().parents[1] / "scenarios" / "safety" / "busstops"
    folder = tmp_path / "busstops"
    shutil.copytree(src, folder)
    routes = folder / "busstops.rou.xml"
    text = routes.read_text()
    car, bus = re.findall(r'    <vType id="(?:cav|bus)".*?</vType>\n', text, re.S)
    routes.write_text(text.replace(car, "@CAR@").replace(bus, car).replace("@CAR@", bus))
    sc = load_sumocfg(folder / "busstops.sumocfg", check_with_sumo=False)
    assert [name for name, _ in sc.cav_types] == ["bus", "cav"] and sc.chained is False
    gaps = [f for f in precheck(sc) if "bumper gap" in str(f)]
    assert gaps == []
    chained = [f for f in precheck(dataclasses.replace(sc, chained=True))
               if "bumper gap" in str(f)]
    assert len(chained) == 1 and "-2 m at standstill" in str(chained[0])
