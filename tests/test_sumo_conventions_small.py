"""The small things a SUMO user trips on (issue 12), each with its check."""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np
import pytest

from sumo_platoon.cli import run_cmd
from sumo_platoon.cli.main import build_parser
from sumo_platoon.cli.main import main as cli
from sumo_platoon.cli.reproduce_cmd import default_out, doc_target
from sumo_platoon.errors import ScenarioError
from sumo_platoon.measures.dampening import dampening_ratio
from sumo_platoon.run_files import RunFiles
from sumo_platoon.scenario import load_scenario
from sumo_platoon.sumo.display import display_problem
from sumo_platoon.sumo.options import plan_sumo_run

ROOT = Path(__file__).resolve().parent.parent
HYBRID = ROOT / "scenarios" / "scenario2-hybrid.toml"


# --- --gui without a display ------------------------------------------------------------------
def test_display_problem_names_the_display(tmp_path):
    assert "DISPLAY is not set" in display_problem({}, "linux", tmp_path)
    assert "DISPLAY=:99 names no running X server" in display_problem({"DISPLAY": ":99"}, "linux", tmp_path)
    (tmp_path / "X99").touch()
    assert display_problem({"DISPLAY": ":99.0"}, "linux", tmp_path) is None
    assert display_problem({"DISPLAY": "remote:0"}, "linux", tmp_path) is None  # cannot tell
    assert display_problem({}, "darwin", tmp_path) is None


def test_gui_without_display_exits_2_at_once_naming_it(tmp_path, monkeypatch, capsys):
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.setattr("sys.platform", "linux")
    t0 = time.monotonic()
    code = cli(["run", str(HYBRID), "--gui", "--out", str(tmp_path / "run"), "--quiet"])
    assert code == 2 and time.monotonic() - t0 < 10  # no minute of TraCI retries
    err = capsys.readouterr().err
    assert "--gui" in err and "DISPLAY is not set" in err and "xvfb-run" in err
    assert not (tmp_path / "run").exists()


# --- exit 2 for every ScenarioError ------------------------------------------------------------
def test_a_run_failed_by_a_scenario_error_exits_2(monkeypatch, tmp_path, capsys):
    from sumo_platoon.sumo import run_entry

    class Result:
        ok, run_dir = False, tmp_path
        manifest = {"reason": "ScenarioError: x.sumocfg: vehicle a: length 4 m, platoon says 5 m",
                    "collisions": []}

    monkeypatch.setattr(run_entry, "run_scenario", lambda *a, **k: Result())
    args = build_parser().parse_args(["run", str(HYBRID), "--quiet", "--out", str(tmp_path)])
    assert run_cmd.main(args) == 2
    Result.manifest = {"reason": "SimulationError: vehicle p0.v0 left", "collisions": []}
    assert run_cmd.main(args) == 1
    assert "FAILED" in capsys.readouterr().err


# --- DR without a disturbance ------------------------------------------------------------------
def test_dr_is_nan_without_a_disturbance_and_a_ratio_with_one():
    rng = np.random.default_rng(1)
    noise0, noise_n = rng.normal(0, 1e-13, 600), rng.normal(0, 1e-13, 600)
    assert np.isnan(dampening_ratio(noise_n, noise0))  # was about 1 from rounding noise
    assert np.isnan(dampening_ratio(noise_n, np.full(600, 1e-6)))  # XML resolution at precision 6
    t = np.arange(600) * 0.1
    a0 = 1e-3 * np.sin(2 * np.pi * t / 20)  # a small disturbance is still one
    assert dampening_ratio(0.5 * a0, a0) == pytest.approx(0.5)


# --- default outputs under results/, REPRODUCTION.md only when asked ----------------------
def test_default_outputs_go_under_a_git_ignored_folder():
    parser = build_parser()
    assert parser.parse_args(["simulate"]).out == Path("results") / "reference.csv"
    assert parser.parse_args(["reproduce"]).out is None  # resolved by default_out
    assert default_out() == Path("results") / "reproduction"
    assert default_out("paper") == Path("results") / "reproduction" / "paper"
    src = (ROOT / "sumo_platoon" / "cli" / "sweep_cmd.py").read_text()
    assert 'Path("results") / "sweeps" / spec.name' in src
    ignore = (ROOT / ".gitignore").read_text().split()
    assert "results/" in ignore or "/results/" in ignore  # the folder, at any depth or the top
    assert not any(line.rstrip("/") in ("reproduction", "/reproduction") for line in ignore)


@pytest.mark.parametrize(("argv", "doc"), [
    (["reproduce"], None),
    (["reproduce", "--out", "elsewhere"], None),
    (["reproduce", "--doc"], Path("REPRODUCTION.md")),
    (["reproduce", "--out", "elsewhere", "--doc", "other.md"], Path("other.md")),
    (["reproduce", "--doc", "--no-doc"], None),
])
def test_the_report_file_is_rewritten_only_when_asked(argv, doc):
    assert doc_target(build_parser().parse_args(argv)) == doc


# --- the seed key --------------------------------------------------------------------------------
def _plan(scenario, tmp_path):
    return plan_sumo_run(scenario, RunFiles(tmp_path / "run"), tmp_path / "r.rou.xml", None)


def test_seed_key_is_used_and_sumo_args_seed_is_honoured_once(tmp_path):
    seeded = load_scenario(HYBRID, ["seed=7"])
    assert seeded.seed == 7
    plan = _plan(seeded, tmp_path)
    assert plan.seed == 7 and plan.command.count("--seed") == 1
    assert plan.command[plan.command.index("--seed") + 1] == "7"
    assert plan.manifest_entries()["seed"] == 7
    by_args = load_scenario(HYBRID, ['sumo_args=["--seed", "9"]'])
    plan = _plan(by_args, tmp_path)
    # was refused by SUMO (two --seed options) after the run folder existed
    assert plan.seed == 9 and plan.command.count("--seed") == 1
    assert _plan(load_scenario(HYBRID), tmp_path).seed == 42
    with pytest.raises(ScenarioError, match="seed"):
        load_scenario(HYBRID, ["seed=-1"])
