"""Faulted runs end with a clear message, keep their outputs and say "failed" and why."""

from __future__ import annotations

import json
import signal
import subprocess
import sys
import time

import pandas as pd
import pytest
from conftest import REPO, SCENARIOS, _env, engine_command, run_engine, run_python, write_scenario

from sumo_platoon.rundir import build_folders

SHORT = """
network = "{networks}/short.net.xml"
duration_s = %(duration)s
start_position_m = 300.0

[[platoon]]
system = "hybrid"
preset = "hybrid-5.2"
n = 4

[leader]
kind = "profile"

[leader.profile]
name = "constant"
speed = 30.0

[detectors]
positions_m = [1000.0]
"""


def _assert_published(run_dir):
    assert not (run_dir / ".incomplete").exists()
    for name in ("fcd.parquet", "engine_log.csv", "sumo.log", "routes.rou.xml",
                 "detectors.add.xml", "manifest.json"):
        assert (run_dir / name).is_file(), name


def test_vehicles_leaving_the_network_are_logged_and_the_run_goes_on(tmp_path):
    """The short corridor ends after 1500 m: at 30 m/s vehicle 0 leaves at about 40 s, the
    members after it; each leave is an event in platoons.csv, never a failure."""
    path = write_scenario(tmp_path, "too_short", SHORT % {"duration": 120.0})
    run = run_engine(path, tmp_path / "run", check=False)
    assert run.returncode == 0, run.stderr
    m = run.manifest
    assert m["status"] == "ok"
    assert m["steps"] == m["steps_planned"] == 1200
    _assert_published(run.run_dir)
    events = pd.read_csv(run.run_dir / "platoons.csv")
    leaves = events[events["event"] == "leave"]
    assert sorted(leaves["vehicle"]) == [f"p0.v{i}" for i in range(1, 5)]
    # p0.v1 is 55 m behind p0.v0 at 30 m/s: it leaves about 1.8 s later, at 40-50 s
    assert 35 < leaves["time_s"].min() < 50 and leaves["time_s"].max() < 60
    assert (events["event"] == "dissolve").sum() == 1
    log = pd.read_csv(run.run_dir / "engine_log.csv")
    assert log["time_s"].max() < leaves["time_s"].max()

def test_nan_in_the_loop_names_vehicle_step_and_quantity(tmp_path):
    path = write_scenario(tmp_path, "nan", SHORT % {"duration": 10.0})
    out = tmp_path / "run"
    code = f"""
import numpy as np
import sumo_platoon.core.control as control
original = control.SlotController.law_inputs
calls = [0]
def poisoned(self):
    *law, out = original(self)
    calls[0] += 1
    if calls[0] > 20:  # from step 20 on, vehicle index 2's law returns NaN
        law[4] = law[4].copy()  # the layout's constants
        law[4][0, 2] = np.nan  # slot 2: p0.v2, the third vehicle to depart
    return (*law, out)
control.SlotController.law_inputs = poisoned
from sumo_platoon.cli.main import main
raise SystemExit(main(["run", {str(path)!r}, "--out", {str(out)!r}, "--quiet", "--no-moe"]))
"""
    proc = run_python(code)
    assert proc.returncode == 1, proc.stderr
    m = json.loads((out / "manifest.json").read_text())
    assert m["status"] == "failed"
    reason = m["reason"]
    assert reason.startswith("NumericsError")
    assert "p0.v2" in reason and "step 20" in reason and "command_mps2" in reason
    _assert_published(out)
    # nothing non-finite reached SUMO: the FCD ends at the last good step, all finite
    fcd = pd.read_parquet(out / "fcd.parquet")
    assert fcd["timestep_time"].max() == pytest.approx(2.0, abs=1e-9)
    assert fcd["vehicle_speed"].notna().all()


def test_an_unknown_sumo_option_is_refused_before_the_run_folder_exists(tmp_path):
    path = write_scenario(tmp_path, "bad_option", '\nsumo_args = ["--no-such-option", "1"]\n'
                          + SHORT % {"duration": 5.0})
    run = run_engine(path, tmp_path / "run", check=False)
    assert run.returncode == 2, run.stderr
    assert "sumo_args[0]: '--no-such-option' is not a SUMO option" in run.stderr
    assert "Traceback" not in run.stderr and not (tmp_path / "run").exists()


def test_sumo_rejecting_an_option_passes_its_message_on(tmp_path):
    # a well-formed value SUMO's option list cannot judge: SUMO refuses it at start
    path = write_scenario(tmp_path, "bad_option",
                          '\nsumo_args = ["--default.carfollowmodel", "Nonsense"]\n'
                          + SHORT % {"duration": 5.0})
    run = run_engine(path, tmp_path / "run", check=False)
    assert run.returncode == 1
    m = run.manifest
    assert m["status"] == "failed"
    assert "Unknown model 'Nonsense'" in m["reason"]


def test_scenario_refused_before_sumo_starts_exits_2(tmp_path):
    path = write_scenario(tmp_path, "typo", SHORT % {"duration": 5.0})
    run = run_engine(path, tmp_path / "run", overrides=["platoon.sise=4"], check=False)
    assert run.returncode == 2
    assert "Traceback" not in run.stderr and "sise" in run.stderr
    assert not (tmp_path / "run").exists()


# 500 s: the leader at 10 m/s from 2,600 m stays on the 8 km corridor, and the loop lasts
# long enough that a SIGINT 1 s in still finds it running (300 s ended first once the
# fleet's step was compiled, on a loaded machine: exit 0, the flag set after the loop)
LONG = """
network = "{networks}/corridor.net.xml"
duration_s = 500.0
start_position_m = 2600.0
%(platoons)s
[leader]
kind = "profile"

[leader.profile]
name = "constant"
speed = 10.0

[detectors]
positions_m = [6000.0]
"""


@pytest.mark.skipif(sys.platform == "win32", reason="SIGINT semantics")
def test_ctrl_c_stops_cleanly(tmp_path):
    platoons = '\n[[platoon]]\nsystem = "hybrid"\npreset = "hybrid-5.2"\nn = 10\n' * 20
    path = write_scenario(tmp_path, "long", LONG % {"platoons": platoons})
    out = tmp_path / "run"
    proc = subprocess.Popen(engine_command(path, out), stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, env=_env(), cwd=str(REPO))
    manifest = out / "manifest.json"
    deadline = time.monotonic() + 60

    def started() -> bool:  # the run is built beside its folder (sumo_platoon/rundir.py)
        return any((b / "manifest.json").exists() for b in build_folders(out))

    while not started() and proc.poll() is None and time.monotonic() < deadline:
        time.sleep(0.05)
    time.sleep(1.0)  # well into the loop
    assert proc.poll() is None, proc.communicate()[1]
    proc.send_signal(signal.SIGINT)
    _, stderr = proc.communicate(timeout=60)
    assert proc.returncode == 130, stderr
    m = json.loads(manifest.read_text())
    assert m["status"] == "failed" and "interrupted" in m["reason"], m["reason"]
    assert m["steps"] < m["steps_planned"]
    _assert_published(out)
    fcd = pd.read_parquet(out / "fcd.parquet")  # closed by SUMO: a valid file
    assert fcd["timestep_time"].max() == pytest.approx(m["simulated_s"], abs=0.11)


def test_adapter_turns_libsumo_errors_into_simulation_errors():
    code = """
import numpy as np
from sumo_platoon.errors import SimulationError
from sumo_platoon.sumo.adapter import SumoAdapter
ad = SumoAdapter()
ad.start(["sumo", "-n", "networks/short.net.xml", "--no-step-log", "true"], 0.1)
ad.step()
for call in (lambda: ad.sense(["ghost"], np.zeros(1), np.zeros(1)),
             lambda: ad.set_speeds(["ghost"], np.zeros(1)),
             lambda: ad.take_control(["ghost"])):
    try:
        call()
    except SimulationError as exc:
        print("ERR", exc)
ad.close()
ad.close()  # twice is fine
print("closed", ad.running)
"""
    proc = run_python(code)
    assert proc.returncode == 0, proc.stderr
    errors = [ln for ln in proc.stdout.splitlines() if ln.startswith("ERR")]
    assert len(errors) == 3 and all("ghost" in e for e in errors), proc.stdout
    assert "closed False" in proc.stdout


def test_stability_precheck_warns_and_strict_refuses(tmp_path):
    """unstable-5.1 violates Eq. 18 (section 5.1): a warning, kept in the manifest; --strict
    refuses to run it at all. The stable instance runs under --strict without a word."""
    unstable = SCENARIOS / "unstable-5.1.toml"
    run = run_engine(unstable, tmp_path / "warn", overrides=["duration_s=5"])
    assert "warning: platoon 0 (hybrid, n=5): Eq. 18 (Prop. 4, ex-head-to-tail) violated" in run.stderr
    assert any("Eq. 18" in w for w in run.manifest["warnings"])
    strict = run_engine(unstable, tmp_path / "strict", overrides=["duration_s=5"],
                        args=("--no-moe", "--strict"), check=False)
    assert strict.returncode == 2 and "pre-check refused the run" in strict.stderr
    assert not (tmp_path / "strict").exists()
    # the stable instance as run with the ZOH lag at 0.1 s amplifies by 0.19 % (the pre-check
    # judges the sampled loop, stability/discrete.py); with the Euler lag it attenuates
    stable = run_engine(SCENARIOS / "stable-5.1.toml", tmp_path / "stable",
                        overrides=["duration_s=5", "lag_method=euler"], args=("--no-moe", "--strict"))
    assert "warning" not in stable.stderr and stable.manifest["warnings"] == []
    zoh = run_engine(SCENARIOS / "stable-5.1.toml", tmp_path / "zoh",
                     overrides=["duration_s=5"], args=("--no-moe",))
    assert "the loop as run (step 0.1 s, lag zoh) amplifies the tail: |a_n/a_0| = 1.0019" in zoh.stderr


def test_interrupt_behind_finds_the_ctrl_c_an_error_was_raised_from_or_during():
    from sumo_platoon.signals import Interrupted, interrupt_behind

    ctrl_c = KeyboardInterrupt()
    try:
        try:
            raise ctrl_c
        except KeyboardInterrupt:
            raise SystemError("returned a result with an exception set")  # noqa: B904
    except SystemError as exc:
        assert interrupt_behind(exc) is ctrl_c  # during: its __context__
    term = Interrupted(signal.SIGTERM)
    assert interrupt_behind(RuntimeError("x").with_traceback(None)) is None
    caused = RuntimeError("wrapped")
    caused.__cause__ = ValueError("inner")
    caused.__cause__.__context__ = term
    assert interrupt_behind(caused) is term  # two links down, from
    assert interrupt_behind(ValueError("a bug")) is None


def test_a_ctrl_c_that_a_c_call_turned_into_an_error_still_ends_the_run_as_interrupted(tmp_path):
    """Ctrl-C landing inside a C extension (numba loading a kernel from its cache did this
    in a loaded test run) can surface as a SystemError: the run is "interrupted", its
    outputs kept, and the interrupt raised again (the CLI's exit code 130), not an
    internal error."""
    from sumo_platoon.scenario import load_scenario
    from sumo_platoon.sumo.engine import Engine, RunOptions, StepObserver

    class CtrlCInC(StepObserver):
        def stepped(self, engine, state, step):
            if step == 20:
                try:
                    raise KeyboardInterrupt
                except KeyboardInterrupt:
                    raise SystemError("<built-in function x> returned a result with an "  # noqa: B904
                                      "exception set")

    path = write_scenario(tmp_path, "short", SHORT % {"duration": 10.0})
    out = tmp_path / "run"
    with pytest.raises(KeyboardInterrupt):
        Engine(load_scenario(path), out, RunOptions(compute_moe=False),
               observers=[CtrlCInC()]).run()
    m = json.loads((out / "manifest.json").read_text())
    assert m["status"] == "failed"
    assert m["reason"] == "interrupted (Ctrl-C) at step 20 (t = 2 s)", m["reason"]
    assert m["steps"] == 20
    fcd = pd.read_parquet(out / "fcd.parquet")  # SUMO closed: its outputs kept
    assert fcd["timestep_time"].max() == pytest.approx(2.1, abs=0.11)
