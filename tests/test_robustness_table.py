"""Bad input through the real command line: exit code, no traceback, a message that says where.

Every case runs ``sumo_platoon.cli.main.main(argv)`` in-process (nothing there starts SUMO:
each is refused before), except a few that run ``python -m sumo_platoon`` in a
subprocess (a sumocfg SUMO itself rejects, and two more to show the installed entry behaves
the same). The table in docs/robustness.md is generated from these cases; the test fails
when it is stale. To rewrite it:

    SUMO_PLATOON_REGENERATE_DOCS=1 python -m pytest tests/test_robustness_table.py

A case marked ``bug`` documents a message that is vague or wrong today: its assertions
state what the message should contain, so it fails until the owning module is fixed.
"""

from __future__ import annotations

import contextlib
import io
import json
import os
import shutil
import subprocess
import sys
import traceback
from dataclasses import dataclass, field
from pathlib import Path

import pandas as pd
import pytest
import sumolib
from conftest import check_doc_block, run_cli

from sumo_platoon.cli.main import main

ROOT = Path(__file__).resolve().parent.parent
DOCS = ROOT / "docs" / "robustness.md"
_START, _END = "<!-- robustness-table:start -->", "<!-- robustness-table:end -->"


@dataclass(frozen=True)
class Case:
    what: str
    argv: tuple[str, ...]
    must_name: tuple[str, ...]  # fragments the message must contain (file, key, value, reason)
    code: int = 2
    subprocess: bool = False
    traceback: bool = False  # --debug: a traceback is expected
    bug: str = ""  # what is wrong today (the owner's file and function)
    # the command goes on past a bad file: its message is the stderr lines naming that file
    # (the first fragment of must_name)
    listing: bool = False
    unset_env: tuple[str, ...] = ()  # environment variables removed for the case (DISPLAY)

    @property
    def command(self) -> str:
        return next(a for a in self.argv if not a.startswith("-"))

    @property
    def id(self) -> str:
        return f"{self.command}: {self.what}"


def C(what, argv, must_name, **kw) -> Case:  # noqa: N802 - reads as a table row
    return Case(what, tuple(argv.split()) if isinstance(argv, str) else tuple(argv),
                tuple(must_name), **kw)


CASES: list[Case] = [
    # --- run: the scenario file --------------------------------------------------------
    C("scenario file not UTF-8", "run binary.toml", ["binary.toml", "not UTF-8"]),
    C("scenario path is a folder", "run dir.toml", ["dir.toml", "Is a directory"]),
    C("bad TOML syntax", "run syntax.toml", ["syntax.toml", "not valid TOML", "line 2"],
      subprocess=True),
    C("missing scenario file", "run nowhere.toml", ["nowhere.toml", "cannot read"]),
    C("neither .toml nor .sumocfg", "run good.yaml", ["good.yaml", ".toml", ".sumocfg"]),
    C("unknown key (did-you-mean)", "run typo.toml",
      ["typo.toml", "duraton_s", "did you mean 'duration_s'"]),
    C("unknown key through --set (did-you-mean)", "run good.toml --set platoon.sytem=cs",
      ["good.toml", "sytem", "did you mean 'system'"]),
    C("--set without a value", "run good.toml --set platoon.n", ["platoon.n", "key=value"]),
    C("--set on a platoon that does not exist", "run good.toml --set platoon[3].n=4",
      ["platoon[3]", "out of range", "1 [[platoon]]"]),
    C("wrong type: size as text", "run good.toml --set platoon.n=five",
      ["good.toml", "platoon[0].n", "'five'", "whole number"]),
    C("negative step", "run good.toml --set step_s=-0.1", ["step_s", "-0.1", "> 0"]),
    C("negative traffic flow", "run good.toml --set background.vehicles_per_hour_per_lane=-5",
      ["background.vehicles_per_hour_per_lane", "-5", ">= 0"]),
    C("non-finite duration", "run good.toml --set duration_s=nan", ["duration_s", "nan", "finite"]),
    C("infinite vehicle length", "run good.toml --set platoon.vehicle.length_m=inf",
      ["platoon[0].vehicle.length_m", "inf", "finite"]),
    C("delay g not a whole number of steps",
      "run good.toml --set platoon.delays.compensation_delay_s=0.15",
      ["platoon[0].delays.compensation_delay_s", "1.5 steps of 0.1 s", "interpolate_delays"]),
    C("step that does not divide the default g", "run good.toml --set step_s=0.3",
      ["compensation_delay_s", "0.3333 steps of 0.3 s", "g defaults to"]),
    C("r larger than the platoon allows",
      "run good.toml --set platoon.preset=ctg-r2-5.2 --set platoon.n=2 --set platoon.r=3",
      ["platoon[0].r", "r = 3", "platoon of 2"]),
    C("r on a hybrid platoon", "run good.toml --set platoon.r=3",
      ["platoon[0].r", "leader-predecessor"]),
    C("profile drives the speed negative", ["run", "good.toml", "--set", "duration_s=120",
      "--set", 'leader.profile={name="scenario1", initial_speed=2.0}'],
      ["leader.profile", "negative", "-0.102 m/s", "t = 11.8 s"]),
    C("negative constant profile speed",
      ["run", "good.toml", "--set", 'leader.profile={name="constant", speed=-3}'],
      ["leader.profile", "speed", "-3", ">= 0"]),
    C("detector off the network", "run good.toml --set detectors.positions_m=[9000]",
      ["detectors.positions_m[0]", "9000", "beyond the end of the corridor", "8000 m"]),
    C("CAV lane index on a general lane", "run good.toml --set cav_lane_index=1",
      ["cav_lane_index", "lane 1", "custom1"]),
    C("user network without a CAV lane", "run nocav.toml",
      ["nocav.toml", "network", "nocav.net.xml", "no lane reserved for CAVs"]),
    C("forward-Euler lag with a step longer than phi",
      "run good.toml --set lag_method=euler --set platoon.vehicle.actuation_lag_s=0.05 --out r_euler",
      ["lag_method", "euler", "0.05"], subprocess=True),
    C("--out naming an existing file", "run good.toml --out victim.txt",
      ["victim.txt", "File exists"]),
    C("--out where no folder can be made", "run good.toml --out /proc/nope/run",
      ["/proc/nope", "No such file or directory"]),
    C("unknown SUMO option in sumo_args (refused at load, no run folder)",
      ["run", "good.toml", "--out", "r_opt0", "--set", 'sumo_args=["--no-such-option"]'],
      ["sumo_args[0]", "'--no-such-option' is not a SUMO option"]),
    C("misspelt SUMO option in sumo_args (did-you-mean)",
      ["run", "good.toml", "--out", "r_opt0", "--set", 'sumo_args=["--sed", "7"]'],
      ["sumo_args[0]", "'--sed'", "did you mean '--seed'"]),
    C("SUMO option value of the wrong type",
      ["run", "good.toml", "--out", "r_opt0", "--set", 'sumo_args=["--seed", "seven"]'],
      ["sumo_args[0]", "--seed 'seven'", "expected an integer"]),
    C("SUMO option value only SUMO can judge (SUMO's message passed on)",
      ["run", "good.toml", "--out", "r_opt", "--set",
       'sumo_args=["--default.carfollowmodel", "Nonsense"]'],
      ["SUMO refused to start", "Unknown model 'Nonsense'", "partial outputs kept in r_opt"],
      code=1, subprocess=True),
    C("negative seed", "run good.toml --set seed=-1", ["seed", "-1", ">= 0"]),
    C("--gui without a display (DISPLAY unset)", "run good.toml --gui --out r_gui",
      ["--gui", "DISPLAY is not set", "xvfb-run"], unset_env=("DISPLAY",)),
    # --- run: a user's sumocfg -----------------------------------------------------------
    C("missing sumocfg", "run cfg/missing.sumocfg", ["cfg/missing.sumocfg", "does not exist"]),
    C("vType param naming an unknown system", "run cfg/bad_system.sumocfg",
      ["cfg/bad_system.rou.xml", "vType 'cav_cs'", "platoon.system", "'hybird'",
       "did you mean 'hybrid'"]),
    C("sumocfg that SUMO rejects (SUMO's message passed on)", "run cfg/bad_route.sumocfg",
      ["cfg/bad_route.sumocfg", "SUMO rejects the configuration",
       "Error: The route 'nowhere' for flow 'cars' is not known."], subprocess=True),
    # --- stability -------------------------------------------------------------------------
    C("--set unknown field", "stability --set cs.lamda=0.3",
      ["cs.lamda", "unknown field", "cs.lam"]),
    C("--set value not a number", "stability --set cs.lam=abc", ["cs.lam=abc", "float"]),
    C("bad preset", "stability --preset stable-5.2", ["'stable-5.2'", "stable-5.1"]),
    C("unknown check", "stability --checks prop9", ["prop9", "prop1_local_cs"]),
    C("platoon size zero", "stability --n 0", ["size = 0", ">= 1"]),
    C("negative lowest frequency", "stability --w-min -1", ["w_min_rad_s = -1.0", "> 0"]),
    C("frequency range upside down", "stability --w-min 10 --w-max 1",
      ["w_max_rad_s = 1.0", "> w_min_rad_s"]),
    C("--plot where no file can be written", "stability --plot /proc/nope/f.png",
      ["/proc/nope/f.png", "No such file or directory"]),
    # --- simulate -----------------------------------------------------------------------
    C("unknown profile", "simulate --profile scenario9", ["'scenario9'", "scenario1"]),
    C("misspelt profile parameter", "simulate --profile scenario1 --profile-param initial_sped=3",
      ["'initial_sped'", "initial_speed"]),
    C("profile parameter not a number", "simulate --profile scenario1 --profile-param period_s=abc",
      ["period_s", "'abc'"]),
    C("missing profile CSV", "simulate --profile csv --profile-param path=nowhere.csv",
      ["nowhere.csv", "cannot read", "No such file"]),
    C("profile CSV with text in a number column",
      "simulate --profile csv --profile-param path=bad.csv --duration 5",
      ["bad.csv", "line 3", "speed_mps", "'abc'"]),
    C("profile CSV without the columns",
      "simulate --profile csv --profile-param path=cols.csv --duration 5",
      ["cols.csv", "time_s", "speed_mps", "['time', 'v']"]),
    C("profile CSV driving the speed negative",
      "simulate --profile csv --profile-param path=neg.csv --duration 5",
      ["neg.csv", "line 3", "negative"]),
    C("step that does not divide the delays", "simulate --step 0.15 --duration 5",
      ["0.1 s", "0.15 s", "whole number of steps"]),
    C("no platoon", "simulate --platoons 0", ["--platoons 0", ">= 1"]),
    C("--out where no file can be written", "simulate --duration 5 --out /proc/nope/t.csv",
      ["/proc/nope/t.csv", "No such file or directory"]),
    # --- metrics / plot / export-detectors -------------------------------------------------
    C("missing run folder", "metrics nowhere_dir", ["nowhere_dir/manifest.json", "does not exist"]),
    C("empty FCD", "metrics r_empty", ["r_empty/fcd.parquet", "empty (0 bytes)"]),
    C("truncated Parquet FCD", "metrics r_trunc",
      ["r_trunc/fcd.parquet", "truncated or not Parquet"], subprocess=True),
    C("truncated XML FCD", "metrics r_xmltrunc",
      ["r_xmltrunc/fcd.xml", "truncated XML", "root element is closed"]),
    C("no FCD at all", "metrics r_nofcd", ["r_nofcd", "no FCD output"]),
    C("truncated instantInductionLoop file", "metrics r_inst",
      ["r_inst/instant_600.xml", "truncated XML"]),
    C("manifest not JSON", "metrics r_man", ["r_man/manifest.json", "not valid JSON"]),
    C("manifest without its vehicles", "metrics r_list", ["r_list/manifest.json", "vehicles"]),
    C("manifest with a word for a platoon", "metrics r_pword",
      ["r_pword/manifest.json", "vehicles[0].platoon", "'x'", "expected an integer"]),
    C("Parquet file that is not FCD", "metrics r_schema",
      ["r_schema/fcd.parquet", "not an FCD Parquet file", "found a"]),
    C("missing run folder", "plot nowhere_dir", ["nowhere_dir/manifest.json", "does not exist"]),
    C("empty FCD", "plot r_empty", ["r_empty/fcd.parquet", "empty (0 bytes)"]),
    C("truncated XML FCD", "plot r_xmltrunc", ["r_xmltrunc/fcd.xml", "truncated XML"]),
    C("--out naming an existing file", "plot run_ok --out victim.txt",
      ["victim.txt", "File exists"]),
    C("engine_log.csv that is not the engine's", "plot r_log",
      ["r_log/engine_log.csv", "not an engine log", "spacing_error_m"]),
    C("missing folder", "export-detectors nowhere_dir", ["nowhere_dir", "not a folder"]),
    C("--out naming an existing file", "export-detectors run_ok --out victim.txt",
      ["victim.txt", "File exists"]),
    C("E1 file cut after its first record", "export-detectors r_det3",
      ["e1_600.xml", "NOT exported", "truncated XML"], code=1, listing=True),
    C("E1 file of 0 bytes", "export-detectors r_det0", ["e1_600.xml", "empty"], code=1,
      listing=True),
    C("E1 file cut before its first record (SUMO killed early)", "export-detectors r_det4",
      ["e1_600.xml", "truncated"], code=1, listing=True),
    # --- sweep ------------------------------------------------------------------------------
    C("missing sweep file", "sweep nowhere_sweep.toml --out sw", ["nowhere_sweep.toml", "sweep file"]),
    C("unknown top-level key (did-you-mean)", "sweep sweep_table.toml --out sw",
      ["sweep_table.toml", "'grd'", "did you mean 'grid'"]),
    C("unknown backend (did-you-mean)", "sweep sweep_backend.toml --out sw",
      ["sweep_backend.toml", "'refrence'", "did you mean 'reference'"]),
    C("grid value not an array", "sweep sweep_type.toml --out sw",
      ["sweep_type.toml", "grid.platoon.n", "array"]),
    C("base scenario missing", "sweep sweep_base.toml --out sw",
      ["sweep_base.toml", "base", "nowhere.toml"]),
    C("unknown scenario key in the grid", "sweep sweep_key.toml --out sw",
      ["sweep_key.toml", "grid", "platoon.lamda"]),
    # --- --debug -----------------------------------------------------------------------------
    C("--debug shows the traceback", "--debug run typo.toml", ["duraton_s"], traceback=True),
]


# --- the files the cases read ----------------------------------------------------------------

GOOD = """name = "good"
network = "corridor.net.xml"
start_position_m = 500.0
duration_s = 5.0

[[platoon]]
preset = "hybrid-5.2"

[leader]
kind = "profile"
profile = { name = "scenario2" }

[detectors]
positions_m = [600.0]
"""


def _runs(ws: Path, *argvs: list[str]) -> None:
    """Real runs, each in a process of its own (libsumo: one simulation a process), forked
    from conftest's warm server one after the other (two fresh interpreters at once cost
    about 1 s CPU each of imports more, and the suite is CPU-bound)."""
    for argv in argvs:
        proc = run_cli(argv, cwd=ws)
        assert proc.returncode == 0, proc.stdout + proc.stderr


def _copy_run(ws: Path, src: str, dst: str) -> Path:
    shutil.copytree(ws / src, ws / dst)
    return ws / dst


def build_workspace(ws: Path) -> None:
    shutil.copy(ROOT / "networks" / "corridor.net.xml", ws)
    (ws / "good.toml").write_text(GOOD)
    (ws / "syntax.toml").write_text('name = "x"\n[[platoon]\n')
    (ws / "typo.toml").write_text(GOOD.replace("duration_s", "duraton_s"))
    (ws / "good.yaml").write_text("name: good\n")
    (ws / "victim.txt").write_text("a file the user wants to keep\n")
    (ws / "binary.toml").write_bytes(b'name = "\xff\xfe"\n')
    (ws / "dir.toml").mkdir()
    (ws / "n.nod.xml").write_text(
        '<nodes><node id="a" x="0" y="0"/><node id="b" x="3000" y="0"/></nodes>')
    (ws / "n.edg.xml").write_text(
        '<edges><edge id="e" from="a" to="b" numLanes="2" speed="30"/></edges>')
    subprocess.run([sumolib.checkBinary("netconvert"), "-n", "n.nod.xml", "-e", "n.edg.xml",
                    "-o", "nocav.net.xml"], cwd=ws, check=True, capture_output=True)
    (ws / "nocav.toml").write_text(GOOD.replace("corridor.net.xml", "nocav.net.xml"))
    cfg = ws / "cfg"
    shutil.copytree(ROOT / "scenarios" / "user_sumocfg_example", cfg)
    routes = (cfg / "example.rou.xml").read_text()
    config = (cfg / "example.sumocfg").read_text()
    for name, new_routes in (
        ("bad_system", routes.replace('key="platoon.system" value="cs"',
                                      'key="platoon.system" value="hybird"')),
        ("bad_route", routes.replace('route="east" begin', 'route="nowhere" begin')),
    ):
        assert new_routes != routes
        (cfg / f"{name}.rou.xml").write_text(new_routes)
        (cfg / f"{name}.sumocfg").write_text(config.replace("example.rou.xml", f"{name}.rou.xml"))
    (ws / "bad.csv").write_text("time_s,speed_mps\n0,20\n1,abc\n")
    (ws / "cols.csv").write_text("time,v\n0,20\n1,21\n")
    (ws / "neg.csv").write_text("time_s,speed_mps\n0,20\n1,-21\n")
    sweep = 'name = "s"\nbase = "good.toml"\nbackend = "reference"\n'
    (ws / "sweep_key.toml").write_text(sweep + '[grid]\n"platoon.lamda" = [1, 2]\n')
    (ws / "sweep_base.toml").write_text(
        sweep.replace("good.toml", "nowhere.toml") + '[grid]\n"platoon.n" = [4]\n')
    (ws / "sweep_table.toml").write_text(sweep + '[grd]\n"platoon.n" = [4]\n')
    (ws / "sweep_type.toml").write_text(sweep + '[grid]\n"platoon.n" = 4\n')
    (ws / "sweep_backend.toml").write_text(
        sweep.replace('"reference"', '"refrence"') + '[grid]\n"platoon.n" = [4]\n')
    # two real 5 s runs (SUMO in subprocesses), then damaged copies of them
    _runs(ws, ["run", "good.toml", "--out", "run_ok", "--quiet"],
          ["run", "good.toml", "--out", "run_xml", "--quiet", "--set", "outputs.fcd_format=xml"])
    ok = ws / "run_ok"
    (_copy_run(ws, "run_ok", "r_empty") / "fcd.parquet").write_bytes(b"")
    (_copy_run(ws, "run_ok", "r_trunc") / "fcd.parquet").write_bytes(
        (ok / "fcd.parquet").read_bytes()[:3000])
    fcd_xml = (ws / "run_xml" / "fcd.xml").read_bytes()
    # cut in the middle of the last time step's opening tag: the message then names a
    # line and column that depend on the number of samples, not on how their values print
    # (the header SUMO writes holds varying paths, so the cut is found from the end)
    cut = fcd_xml.rindex(b"<timestep") + len(b"<timestep time")
    (_copy_run(ws, "run_xml", "r_xmltrunc") / "fcd.xml").write_bytes(fcd_xml[:cut])
    (_copy_run(ws, "run_ok", "r_nofcd") / "fcd.parquet").unlink()
    instant = (ok / "instant_600.xml").read_bytes()
    (_copy_run(ws, "run_ok", "r_inst") / "instant_600.xml").write_bytes(instant[:-200])
    (_copy_run(ws, "run_ok", "r_man") / "manifest.json").write_text('{"status": \n')
    (_copy_run(ws, "run_ok", "r_list") / "manifest.json").write_text("[]\n")
    man = json.loads((ok / "manifest.json").read_text())
    man["vehicles"][0]["platoon"] = "x"
    (_copy_run(ws, "run_ok", "r_pword") / "manifest.json").write_text(json.dumps(man))
    pd.DataFrame({"a": [1, 2]}).to_parquet(_copy_run(ws, "run_ok", "r_schema") / "fcd.parquet")
    (_copy_run(ws, "run_ok", "r_log") / "engine_log.csv").write_text("garbage\n1\n")
    e1_lines = (ok / "e1_600.xml").read_text().splitlines(keepends=True)
    root = next(k for k, line in enumerate(e1_lines) if line.startswith("<detector"))
    assert e1_lines[root + 1].lstrip().startswith("<interval")  # one record, then the end tag
    (_copy_run(ws, "run_ok", "r_det3") / "e1_600.xml").write_text("".join(e1_lines[:root + 2]))
    (_copy_run(ws, "run_ok", "r_det4") / "e1_600.xml").write_text("".join(e1_lines[:root + 1]))
    (_copy_run(ws, "run_ok", "r_det0") / "e1_600.xml").write_bytes(b"")


@pytest.fixture(scope="module")
def workspace(tmp_path_factory) -> Path:
    ws = tmp_path_factory.mktemp("robustness")
    build_workspace(ws)
    return ws


@dataclass
class Outcome:
    code: int
    stdout: str
    stderr: str
    extra: dict = field(default_factory=dict)


def start_subprocess(case: Case, ws: Path) -> subprocess.Popen:
    env = {k: v for k, v in os.environ.items() if k not in case.unset_env}
    return subprocess.Popen([sys.executable, "-m", "sumo_platoon", *case.argv], cwd=ws,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)


def finish_subprocess(proc: subprocess.Popen) -> Outcome:
    out, err = proc.communicate(timeout=120)
    return Outcome(proc.returncode, out, err)


def run_in_process(case: Case, ws: Path) -> Outcome:
    out, err = io.StringIO(), io.StringIO()
    cwd = Path.cwd()
    saved = {k: os.environ.pop(k) for k in case.unset_env if k in os.environ}
    os.chdir(ws)
    try:
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            try:
                code = main(list(case.argv))
            except SystemExit as exc:  # argparse
                code = int(exc.code or 0)
            except Exception:  # what python -m sumo_platoon would print, and its exit code
                traceback.print_exc(file=err)
                code = 1
    finally:
        os.chdir(cwd)
        os.environ.update(saved)
    return Outcome(code, out.getvalue(), err.getvalue())


def _clean(text: str, ws: Path) -> str:
    return text.replace(str(ws) + "/", "").replace(str(ROOT) + "/", "<repo>/").strip()


def message_of(case: Case, outcome: Outcome, ws: Path) -> str:
    text = _clean(outcome.stderr, ws)
    lines = text.splitlines()
    if "Traceback" in text:  # its first and last lines stand for it in the table
        return f"{lines[0]} ... {lines[-1]}"
    if case.listing:  # only the lines about the file the case damaged
        lines = [ln for ln in lines if case.must_name[0] in ln]
    return " / ".join(ln.strip() for ln in lines)


def problems(case: Case, outcome: Outcome, ws: Path) -> list[str]:
    found = []
    if outcome.code != case.code:
        found.append(f"exit code {outcome.code}, expected {case.code}")
    has_tb = "Traceback" in outcome.stderr
    if has_tb != case.traceback:
        found.append("a traceback on stderr" if has_tb else "no traceback with --debug")
    message = message_of(case, outcome, ws)
    missing = [m for m in case.must_name if m not in message]
    if missing:
        found.append(f"message lacks {missing}")
    if case.code == 2 and not case.listing and not case.traceback:
        # pre-check warnings (e.g. the sampled loop's, stability/discrete.py) may come first
        lines = [x for x in outcome.stderr.strip().splitlines() if not x.startswith("warning: ")]
        if len(lines) != 1 or not lines[0].startswith(f"sumo-platoon {case.command}: error: "):
            found.append(f"not one 'sumo-platoon {case.command}: error: ...' line: {lines!r}")
    return found


@pytest.fixture(scope="module")
def outcomes(workspace) -> dict[str, Outcome]:
    # the subprocess cases run at once, while the in-process ones go one by one
    procs = {c.id: start_subprocess(c, workspace) for c in CASES if c.subprocess}
    results = {c.id: run_in_process(c, workspace) for c in CASES if not c.subprocess}
    results.update({cid: finish_subprocess(proc) for cid, proc in procs.items()})
    return results


def test_case_ids_are_unique_and_enough():
    assert len({c.id for c in CASES}) == len(CASES)
    assert len(CASES) >= 30
    assert {c.command for c in CASES} >= {"run", "stability", "simulate", "metrics", "plot",
                                         "export-detectors", "sweep"}


@pytest.mark.parametrize("case", CASES, ids=[c.id for c in CASES])
def test_bad_input_gets_a_clear_message(case, outcomes, workspace):
    found = problems(case, outcomes[case.id], workspace)
    where = f" (known bug: {case.bug})" if case.bug else ""
    assert not found, f"{case.id}: {'; '.join(found)}{where}\n{outcomes[case.id].stderr}"


def test_out_naming_a_file_leaves_the_file_alone(outcomes, workspace):
    assert (workspace / "victim.txt").read_text() == "a file the user wants to keep\n"


def render_table(outcomes: dict[str, Outcome], ws: Path) -> str:
    rows = ["| command | bad input | command line | exit | message | verdict |",
            "|---|---|---|---|---|---|"]
    for case in CASES:
        o = outcomes[case.id]
        message = message_of(case, o, ws) or "(nothing)"
        verdict = "ok" if not problems(case, o, ws) else f"**BUG**: {case.bug or 'see test'}"
        line = " ".join(a if " " not in a else f"'{a}'" for a in case.argv)
        how = " (subprocess)" if case.subprocess else ""
        cells = [case.command, case.what + how, f"`sumo-platoon {line}`", str(o.code),
                 f"`{message}`", verdict]
        rows.append("| " + " | ".join(c.replace("|", "\\|") for c in cells) + " |")
    return "\n".join(rows)


def test_docs_table_is_current(outcomes, workspace):
    table = render_table(outcomes, workspace)
    check_doc_block(DOCS, _START, _END, table, "tests/test_robustness_table.py")
