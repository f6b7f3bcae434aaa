"""The SUMO options of one run: the user's, honoured, or overridden with a warning that says why.

``plan_sumo_run(scenario, files, routes, additional)`` merges, in SUMO's own order of
precedence, the user's .sumocfg (read with SUMO's option list, ``option_catalog``), then
``sumo_args`` (the command line wins over the configuration, as in SUMO), then what the
project needs. It returns a ``SumoRunPlan``: the command to start SUMO with, the warnings
(each names the option, the user's value and why it was changed), notes (what was chosen
where the user said nothing: SUMO's default or the project's), every output redirected into
the run folder, and ``run.sumocfg`` for replaying the run with SUMO's own tools.

Rules (docs/engine.md, "SUMO options"):

- inputs: file options of the sumocfg resolve against the sumocfg's folder, of ``sumo_args``
  against the working directory; the run names them by absolute path;
- ``additional-files``: the user's, then the project's detectors APPENDED (never replaced);
  on the TOML path the same for ``route-files``;
- every output (``*-output``, ``*-dump``, ``log``, ``device.ssm.file``, ...) goes into the run
  folder's staging area under its own file name; the FCD under the project's name
  (``fcd.parquet``/``fcd.xml``, which the measures read) with the user's attributes plus
  the project's;
- ``begin``: the sumocfg's (0 on the TOML path, where the engine inserts at t = 0);
  ``end`` = begin + ``duration_s``; a sumocfg without ``end`` is stated;
- ``step-length`` and ``step-method.ballistic``: the scenario's (a different user value is
  overridden with a warning: the control law's discretisation must match SUMO's);
  a sumocfg that does not set the step method is stated, with what the run uses;
- ``collision.action``, ``collision.mingap-factor``, ``time-to-teleport``, ``precision``,
  ``verbose``, ``no-step-log``: the user's value when given (a note says what it implies),
  else the project's;
- ``seed``: the scenario's ``seed`` key, else the user's (sumocfg or sumo_args), else 42.
"""

from __future__ import annotations

import shutil
import subprocess
import tempfile
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from xml.sax.saxutils import quoteattr

from sumo_platoon.errors import ScenarioError
from sumo_platoon.outputs.fcd import FCD_ATTRIBUTES
from sumo_platoon.run_files import RunFiles
from sumo_platoon.rundir import ENGINE_FILE_NAMES
from sumo_platoon.scenario.model import DEFAULT_DURATION_S, OutputSpec, Scenario
from sumo_platoon.scenario.option_catalog import (
    is_true,
    option_catalog,
    parse_sumo_args,
    read_config_options,
)
from sumo_platoon.sumo.additional_files import (
    CWD_RELATIVE_OUTPUTS,
    file_references,
    resolve_input,
)

REPLAY_CONFIG = "run.sumocfg"
_BARE_ERRORS = frozenset({"Error: Process Error", "Error: Error: Process Error"})
DEFAULT_SEED = 42
# the project's choice where the user says nothing, and why (docs/engine.md)
STATISTICS_FILE = "statistics.xml"
PROJECT_DEFAULTS: dict[str, tuple[str, str]] = {
    "collision.action": ("warn", "a collision is logged and both vehicles stay"),
    "collision.mingap-factor": ("0", "a collision is an overlap of bumpers, not of minGap"),
    "time-to-teleport": ("-1", "no gridlock teleports"),
    "verbose": ("false", "--log alone would echo every message to stdout"),
    "no-step-log": ("true", "no per-step progress lines"),
}
_REMOVES_VEHICLES = {"teleport", "remove"}


@dataclass(frozen=True)
class RedirectedOutput:
    option: str
    name: str  # file name in the run folder
    requested: str | None  # the user's value (None: the project's own output)
    source: str  # "sumocfg", "sumo_args" or "project"

    def as_dict(self) -> dict:
        return {"option": self.option, "file": self.name, "requested": self.requested,
                "source": self.source}


@dataclass(frozen=True)
class SumoRunPlan:
    binary: str
    options: tuple[tuple[str, str], ...]  # final values, staged files by absolute path
    staging: Path
    run_dir: Path
    warnings: tuple[str, ...]
    notes: tuple[str, ...]
    outputs: tuple[RedirectedOutput, ...]
    begin_s: float
    end_s: float
    seed: int | None
    gui_options: tuple[tuple[str, str], ...] = ()
    # user additional files that declare outputs, rewritten so that SUMO writes those into
    # the run folder: (file name in the staging area, XML text)
    copies: tuple[tuple[str, str], ...] = ()

    @property
    def command(self) -> list[str]:
        """What SUMO is started with (libsumo or TraCI): every option spelled out, but
        ``end``: the engine stops SUMO at ``end_s`` itself (and asks the binary for SUMO's
        reason with ``--end 0`` when libsumo refuses the command); run.sumocfg has it."""
        cmd = [self.binary]
        for name, value in (*self.options, *self.gui_options):
            if name != "end":
                cmd += [f"--{name}", value]
        return cmd

    @property
    def final_command(self) -> list[str]:
        """The command that replays the run from its folder (for the manifest)."""
        return [Path(self.binary).name, "-c", str(self.run_dir / REPLAY_CONFIG)]

    def replay_options(self) -> list[tuple[str, str]]:
        """The options with every file of the run folder by its bare name: SUMO resolves
        names in a configuration against the configuration's folder, so run.sumocfg works
        from the staging area (during the run) and from the run folder (after it)."""
        def local(value: str) -> str:
            parts = []
            for part in value.split(","):
                p = Path(part)
                parts.append(p.name if p.is_absolute() and p.parent == self.staging else part)
            return ",".join(parts)

        step = float(dict(self.options).get("step-length", "1"))
        # the engine's FCD holds t = end (its last step); SUMO stops before its end, so the
        # replay runs one step further to write the same last time step
        return [(name, repr(self.end_s + step) if name == "end" else local(value))
                for name, value in self.options]

    def replay_config_xml(self) -> str:
        catalog = option_catalog()
        by_section: dict[str, list[tuple[str, str]]] = {}
        for name, value in self.replay_options():
            by_section.setdefault(catalog.options[name].section, []).append((name, value))
        lines = ['<?xml version="1.0" encoding="UTF-8"?>',
                 "<!-- Written by sumo-platoon: the options this run was started with. Replay with",
                 "     sumo -c run.sumocfg (or sumo-gui). SUMO then drives every vehicle itself (the",
                 "     platoon engine is not in the loop) and writes its outputs over this folder's;",
                 "     the option output-prefix (e.g. replay-) keeps them apart. -->",
                 "<configuration>"]
        for section, opts in by_section.items():
            lines.append(f"    <{section}>")
            lines += [f"        <{n} value={quoteattr(v)}/>" for n, v in opts]
            lines.append(f"    </{section}>")
        lines.append("</configuration>")
        return "\n".join(lines) + "\n"

    def manifest_entries(self) -> dict:
        return {"sumo_command": self.final_command, "sumo_started_with": self.command,
                "sumo_outputs": [o.as_dict() for o in self.outputs],
                "sumo_option_warnings": list(self.warnings), "sumo_option_notes": list(self.notes),
                "seed": self.seed, "begin_s": self.begin_s, "end_s": self.end_s}


@dataclass
class _Merge:
    staging: Path = Path()
    values: dict[str, str] = field(default_factory=dict)
    source: dict[str, str] = field(default_factory=dict)
    warnings: list[str] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)

    def user(self, name: str) -> str | None:
        return self.values.get(name) if self.source.get(name) in ("sumocfg", "sumo_args") else None

    def require(self, name: str, value: str, why: str) -> None:
        """The project's value; a different user value is overridden with a warning."""
        old = self.user(name)
        if old is not None and not _same(old, value):
            self.warnings.append(f"{name} {old!r} ({self.source[name]}) overridden by {value!r}: {why}")
        self.values[name] = value
        self.source[name] = "project" if old is None else self.source[name]

    def default(self, name: str, value: str, why: str) -> None:
        if self.user(name) is None:
            self.values[name] = value
            self.source[name] = "project"


def _same(a: str, b: str) -> bool:
    try:
        return float(a) == float(b)
    except ValueError:
        return a.strip().lower() == b.strip().lower()


def _absolute(value: str, base: Path) -> str:
    return ",".join(str((base / p).resolve()) if p and not Path(p).is_absolute() else p
                    for p in value.split(","))


def _user_options(scenario: Scenario) -> list[tuple[str, str, str]]:
    """(name, value, source) of the sumocfg's options, then of sumo_args; file values absolute."""
    catalog = option_catalog()
    out = []
    if scenario.sumocfg is not None:
        cfg = Path(scenario.sumocfg)
        for name, value in read_config_options(cfg):
            info = catalog.options[name]
            out.append((name, _absolute(value, cfg.parent) if info.is_file else value, "sumocfg"))
    file = str(scenario.source) if scenario.source else None
    for name, value in parse_sumo_args(scenario.sumo_args, file=file):
        info = catalog.options[name]
        out.append((name, _absolute(value, Path.cwd()) if info.is_file else value, "sumo_args"))
    return out


def plan_sumo_run(scenario: Scenario, files, routes: Path | None, additional: Path | None,
                  gui: bool = False) -> SumoRunPlan:
    """The run's SUMO options (module docstring). ``files``: the run's ``RunFiles``."""
    import sumolib

    catalog = option_catalog()
    m = _Merge(staging=files.staging)
    added_lists: dict[str, list[str]] = {}
    for name, value, source in _user_options(scenario):
        if name in ("additional-files", "route-files") and source == "sumo_args" and scenario.sumocfg is None:
            added_lists.setdefault(name, []).append(value)  # TOML path: beside the project's
            continue
        m.values[name], m.source[name] = value, source
    staging, run_dir = files.staging, files.run_dir

    # inputs
    if scenario.sumocfg is None:
        m.require("net-file", str(Path(scenario.network).resolve()), "the scenario's network")
    for name, ours in (("route-files", routes), ("additional-files", additional)):
        theirs = [v for v in [m.values.get(name), *added_lists.get(name, [])] if v]
        if ours is not None:
            m.values[name] = ",".join([*theirs, str(ours)])
            m.source[name] = "project"
            if theirs:
                m.notes.append(f"{name}: yours ({', '.join(theirs)}) then the project's "
                               f"{Path(ours).name}, appended")
        elif theirs:
            m.values[name] = ",".join(theirs)

    # time
    if scenario.sumocfg is None:
        m.require("begin", "0", "the engine inserts the platoons at t = 0")
        begin = 0.0
    else:
        begin = float(m.values.get("begin", "0") or 0)
    end = begin + scenario.duration_s
    if scenario.sumocfg is not None and m.user("end") is None:
        m.notes.append(f"end: the sumocfg sets none (SUMO would run until the last vehicle has "
                       f"arrived); the run ends at begin + duration_s = {end:g} s at the latest")
    m.require("end", repr(end), f"begin + duration_s ({begin:g} + {scenario.duration_s:g} s)")
    m.require("step-length", repr(scenario.step_s), "the scenario's step_s: the control laws "
              "are discretised with it")
    ballistic = "true" if scenario.step_method == "ballistic" else "false"
    if scenario.sumocfg is not None and m.user("step-method.ballistic") is None:
        m.notes.append(
            f"step method: the sumocfg does not set step-method.ballistic (SUMO's default is "
            f"Euler); the run uses {scenario.step_method} (scenario key step_method)")
    if ballistic == "true" or m.user("step-method.ballistic") is not None:  # else SUMO's default
        m.require("step-method.ballistic", ballistic, f"the scenario's step_method = "
                  f"{scenario.step_method}: SUMO's position update must be the one the core assumes")

    # the project's preferences, the user's value honoured
    for name, (value, why) in PROJECT_DEFAULTS.items():
        m.default(name, value, why)
    m.default("precision", str(int(scenario.outputs.precision)), "outputs.precision")
    action = m.values["collision.action"]
    if m.user("collision.action") is not None and action.lower() in _REMOVES_VEHICLES:
        m.notes.append(f"collision.action {action} ({m.source['collision.action']}): honoured; SUMO "
                       "then takes colliding vehicles out, so a platoon member in a collision "
                       "ends the run (the project's default is warn: both stay)")
    elif m.user("collision.action") is not None:
        m.notes.append(f"collision.action {action} ({m.source['collision.action']}): honoured")

    # seed
    seed: int | None
    scenario_seed = getattr(scenario, "seed", None)
    if scenario_seed is not None:
        m.require("seed", str(int(scenario_seed)), "the scenario's seed key")
        seed = int(scenario_seed)
    elif m.user("seed") is not None:
        seed = int(m.values["seed"])
    else:
        m.values["seed"], m.source["seed"] = str(DEFAULT_SEED), "project"
        seed = DEFAULT_SEED
        if scenario.sumocfg is not None:  # SUMO's own default would be 23423
            m.notes.append(f"seed: the sumocfg sets none; the run uses {DEFAULT_SEED} (scenario "
                           "key seed, sweepable)")
    if is_true(m.values.get("random", "false")):
        m.notes.append("random true: SUMO seeds from the clock, the run is not reproducible")

    # outputs: everything into the staging area, each under its own name
    outputs: list[RedirectedOutput] = []
    # names the project writes itself (routes, detectors and their outputs, engine files)
    taken: set[str] = set(ENGINE_FILE_NAMES)
    if additional is not None:
        taken |= {el for el in _declared_files(Path(additional))}
    prefix, suffix = _name_affixes(m, scenario)
    _refuse_output_params(m, scenario)

    def stage(name: str, file_name: str, requested: str | None, source: str, why: str,
              record_only: bool = False, own: bool = False) -> str:
        """``own``: one of the engine's outputs (sumo.log, the FCD, ssm.xml), under its
        reserved name; any other output is renamed off the engine's names."""
        if requested is not None and not own:
            file_name = _affixed(file_name, prefix, suffix)
        if file_name in taken and not own:
            reserved = file_name in ENGINE_FILE_NAMES
            file_name = _free_output_name(name, file_name, taken)
            if reserved:
                why = f"{why}; renamed: the engine writes a file of the name it asked for"
        taken.add(file_name)
        if requested is not None and Path(requested).resolve() != (run_dir / file_name).resolve():
            m.warnings.append(f"{name} {requested!r} ({source}) written as {file_name} in the run "
                              f"folder: {why}")
        if not record_only:
            m.values[name] = str(staging / file_name)
            m.source[name] = "project" if requested is None else source
        outputs.append(RedirectedOutput(name, file_name, requested, source))
        return file_name

    stage("log", "sumo.log", m.user("log"), m.source.get("log", "project"),
          "the project keeps every SUMO message there", own=True)
    if scenario.outputs.fcd:
        fcd_name = "fcd.parquet" if scenario.outputs.fcd_format == "parquet" else "fcd.xml"
        stage("fcd-output", fcd_name, m.user("fcd-output"), m.source.get("fcd-output", "project"),
              "the measures read it under this name (outputs.fcd_format)", own=True)
        theirs = [a for a in (m.user("fcd-output.attributes") or "").split(",") if a]
        m.values["fcd-output.attributes"] = ",".join(dict.fromkeys([*theirs, *FCD_ATTRIBUTES]))
        m.source["fcd-output.attributes"] = "project"
        if theirs:
            m.notes.append(f"fcd-output.attributes: yours ({','.join(theirs)}) and the project's")
    if scenario.outputs.ssm:
        stage("device.ssm.file", "ssm.xml", m.user("device.ssm.file"),
              m.source.get("device.ssm.file", "project"), "the project reads it as ssm.xml",
              own=True)
        why = "SSM logs every following encounter's TTC (outputs.ssm)"
        m.require("device.ssm.measures", "TTC", why)
        m.require("device.ssm.thresholds", "1e6", why)
        m.require("device.ssm.trajectories", "true", why)
        vehicle_map = getattr(scenario, "vehicle_map", ())
        if vehicle_map:
            m.require("device.ssm.explicit", ",".join(b.sumo_id for b in vehicle_map), why)
        elif scenario.sumocfg is not None:  # a user's vTypes carry no device param
            m.require("device.ssm.probability", "1", why + ", for every vehicle of the sumocfg")
    # SUMO's own counts (inserted, arrived, teleports, collisions) for the run's summary
    stage("statistic-output", STATISTICS_FILE, m.user("statistic-output"),
          m.source.get("statistic-output", "project"),
          "the run's summary reads SUMO's own counts from it")
    m.default("duration-log.statistics", "true",
              "statistics.xml then counts the arrived vehicles (vehicleTripStatistics)")
    handled = {"log", "statistic-output"} | ({"fcd-output"} if scenario.outputs.fcd else set()) | (
        {"device.ssm.file"} if scenario.outputs.ssm else set())
    for name in list(m.values):
        info = catalog.options[name]
        if info.is_output and m.source[name] in ("sumocfg", "sumo_args") and name not in handled:
            requested, source = m.values[name], m.source[name]
            parts = [v for v in requested.split(",") if v] if info.is_file else [requested]
            names = [stage(name, Path(v).name, v, source,
                           "every output goes into the run folder and its manifest",
                           record_only=True) for v in parts]
            m.values[name] = ",".join(str(staging / n) for n in names)
    _stage_sumo_defaults(m, scenario, stage)
    for name in ("save-configuration", "save-template", "save-schema"):
        if m.values.pop(name, None) is not None:
            m.warnings.append(f"{name} ({m.source.pop(name)}) dropped: it makes SUMO write a file "
                              "and exit instead of running; run.sumocfg is the run's configuration")
    for name, value in list(m.values.items()):  # inputs named relative to the sumocfg are absolute already
        if value == "" and name not in PROJECT_DEFAULTS:
            del m.values[name]
    copies = _stage_additional_outputs(m, stage, taken)

    gui_options: tuple[tuple[str, str], ...] = ()
    if gui:  # run at once and close at the end: TraCI's close waits for sumo-gui to exit
        gui_options = (("start", "true"), ("quit-on-end", "true"))
    binary = sumolib.checkBinary("sumo-gui") if gui else "sumo"
    order = {name: k for k, name in enumerate(catalog.options)}  # SUMO's own option order
    options = tuple(sorted(m.values.items(), key=lambda kv: order[kv[0]]))
    return SumoRunPlan(binary=binary, options=options, staging=staging, run_dir=run_dir,
                       warnings=tuple(m.warnings), notes=tuple(m.notes), outputs=tuple(outputs),
                       begin_s=begin, end_s=end, seed=seed, gui_options=gui_options,
                       copies=tuple(copies))


_STAMP_FORMAT = "%Y-%m-%d-%H-%M-%S"  # what SUMO puts for TIME in output-prefix/suffix


def _name_affixes(m: _Merge, scenario: Scenario) -> tuple[str, str]:
    """The user's output-prefix and output-suffix, taken out of SUMO's options: SUMO would
    put them in front of every output path (``../../`` sends them all out of the run folder,
    a suffix renames ``fcd.parquet``), so the run applies them itself to the names of the
    user's outputs in the run folder. One holding a folder is refused, naming it."""
    from datetime import datetime

    out = []
    for name in ("output-prefix", "output-suffix"):
        value, source = m.user(name), m.source.get(name)
        m.values.pop(name, None)
        m.source.pop(name, None)
        if not value:
            out.append("")
            continue
        if "/" in value or "\\" in value or value.strip(".") == "":
            file = str(scenario.sumocfg if source == "sumocfg" else scenario.source or "") or None
            raise ScenarioError(
                f"{name} {value!r} ({source}) names a folder: SUMO would write every output "
                f"there, outside the run folder; every output of a run goes into its run folder, "
                f"so give a {name.split('-')[1]} without '/' (the run applies it to the names of "
                f"your outputs there) or none", file=file,
                key=name if source == "sumocfg" else "sumo_args")
        stamped = value.replace("TIME", datetime.now().strftime(_STAMP_FORMAT))
        m.warnings.append(f"{name} {value!r} ({source}) applied by the run to the names of your "
                          f"outputs in the run folder (SUMO is given none); the engine's own "
                          f"files (sumo.log, fcd.parquet, ssm.xml) keep their names")
        out.append(stamped)
    return out[0], out[1]


def _affixed(file_name: str, prefix: str, suffix: str) -> str:
    """SUMO's placement: the prefix before the name, the suffix before its first dot."""
    if suffix:
        stem, dot, ext = file_name.partition(".")
        file_name = f"{stem}{suffix}{dot}{ext}" if dot else f"{file_name}{suffix}"
    return f"{prefix}{file_name}"


def _free_output_name(option: str, file_name: str, taken: set[str]) -> str:
    stem = option.replace(" ", "-").replace("/", "-")
    candidate, k = f"{stem}-{file_name}", 2
    while candidate in taken:
        candidate, k = f"{stem}-{k}-{file_name}", k + 1
    return candidate


def _stage_sumo_defaults(m: _Merge, scenario: Scenario, stage) -> None:
    """Outputs SUMO writes into its working directory unless told otherwise: the states of
    ``save-state.times``/``period`` without ``save-state.files`` (``state_<time>.xml.gz``),
    and the files of SSM devices a vType asks for (``has.ssm.device``: ``ssm_<vehicle>.xml``
    each) when ``device.ssm.file`` is not set."""
    saves = m.user("save-state.times") or m.user("save-state.period")
    if saves and not m.user("save-state.files") and m.user("save-state.prefix") is None:
        stage("save-state.prefix", "state", None, "project", "")
        m.notes.append("save-state: no save-state.files: the states are written as "
                       "state_<time>.xml.gz in the run folder (SUMO's default prefix names the "
                       "working directory)")
    suffix = m.user("save-state.suffix")
    if suffix and ("/" in suffix or "\\" in suffix):
        source = m.source["save-state.suffix"]
        raise ScenarioError(
            f"save-state.suffix {suffix!r} ({source}) names a folder: the states would be "
            f"written outside the run folder; give a suffix without '/'",
            file=str(scenario.sumocfg if source == "sumocfg" else scenario.source or "") or None,
            key="save-state.suffix" if source == "sumocfg" else "sumo_args")
    if m.values.get("device.ssm.file") in (None, ""):
        stage("device.ssm.file", "ssm_devices.xml", None, "project", "")


def _refuse_output_params(m: _Merge, scenario: Scenario) -> None:
    """A ``<param key="device.ssm.file" value="...">`` (any key that is an output option of
    SUMO) on a vType or vehicle of the user's files: SUMO writes that file where it says,
    and the run does not rewrite route files, so it is refused, naming the file and key."""
    from lxml import etree

    catalog = option_catalog()
    keys = {n for n, o in catalog.options.items() if o.is_output}
    files = []
    for name in ("route-files", "additional-files"):
        if m.source.get(name) in ("sumocfg", "sumo_args") or name in m.values:
            files += [Path(v) for v in (m.values.get(name) or "").split(",") if v]
    for path in files:
        if path.parent == m.staging or not path.is_file():
            continue
        try:
            if not _contains(path, b"device."):  # a route file of millions of vehicles
                continue
            root = etree.parse(str(path)).getroot()
        except (OSError, etree.XMLSyntaxError):
            continue  # SUMO says what is wrong with it
        for el in root.iter("param"):
            key = el.get("key") or ""
            if key in keys and el.get("value"):
                owner = el.getparent()
                raise ScenarioError(
                    f"<{owner.tag} id={owner.get('id')!r}> has <param key={key!r} "
                    f"value={el.get('value')!r}>: an output file per vehicle, which SUMO writes "
                    f"where it says, outside the run folder; remove the param and set the "
                    f"option {key} for the whole run (sumo_args or the sumocfg), which the "
                    f"run writes into its run folder", file=str(path), key=key)


def _contains(path: Path, needle: bytes, block: int = 1 << 20) -> bool:
    """Whether the file holds ``needle``, read a block at a time (memory stays flat)."""
    tail = b""
    with open(path, "rb") as fh:
        while chunk := fh.read(block):
            if needle in tail + chunk:
                return True
            tail = chunk[-len(needle):]
    return False


def watched_folders(scenario: Scenario) -> list[Path]:
    """Where SUMO might write if an output escaped the plan: the working directory, the
    folders of the scenario, the sumocfg and every user file it names (includes too).
    Folders the tool made (a marker) are not watched: their files are the tool's."""
    from sumo_platoon import rundir

    folders = [Path.cwd()]
    for path in (scenario.sumocfg, scenario.source):
        if path is not None:
            folders.append(Path(path).resolve().parent)
    try:
        names = [(n, v) for n, v, _ in _user_options(scenario)
                 if n in ("route-files", "additional-files")]
    except (ScenarioError, OSError):
        names = []
    for _, value in names:
        for part in value.split(","):
            if part:
                folders += [f.parent for f in _with_includes(Path(part))]
    out = []
    for folder in dict.fromkeys(f.resolve() for f in folders):
        if not any(rundir.is_marked(folder, mk) for mk in
                   (rundir.RUN_MARKER, rundir.SWEEP_MARKER, rundir.EXPORT_MARKER)):
            out.append(folder)
    return out


def _with_includes(path: Path, depth: int = 0) -> list[Path]:
    from lxml import etree

    out = [path]
    if depth > 8 or not path.is_file():
        return out
    try:
        root = etree.parse(str(path)).getroot()
    except (OSError, etree.XMLSyntaxError):
        return out
    for el in root.iter("include"):
        if el.get("href"):
            out += _with_includes(Path(resolve_input(el.get("href"), path)), depth + 1)
    return out


def _declared_files(path: Path) -> set[str]:
    """The outputs an additional file (the project's detectors) declares."""
    from lxml import etree

    try:
        outputs, _ = file_references(etree.parse(str(path)).getroot())
    except (OSError, etree.XMLSyntaxError):
        return set()
    return {el.get(attr) for el, attr in outputs}


def _stage_additional_outputs(m: _Merge, stage, taken: set[str]) -> list[tuple[str, str]]:
    """A user's additional file that declares outputs (``file="..."`` of a detector,
    edgeData, a calibrator's ``output``, ...: sumo/additional_files.py, from SUMO's XSD) is
    copied into the staging area with each output by its bare name: SUMO resolves those
    against the additional file's folder, so they land in the run folder (and in the
    manifest) instead of beside the user's file. The inputs it names (a variable speed
    sign's steps, a calibrator's definitions, an include) are named by absolute path in
    the copy, as SUMO would have found them from the original; a file that declares no
    output is used as is. The project's own detectors file names its outputs by bare name
    already and is used as is."""

    value = m.values.get("additional-files")
    if not value:
        return []
    copies: list[tuple[str, str]] = []
    paths = []
    for path in value.split(","):
        p = Path(path)
        if not path or not p.is_file() or p.parent == m.staging:
            paths.append(path)
            continue
        copy = _staged_copy(p, m, stage, taken, copies, depth=0)
        paths.append(path if copy is None else copy)
    m.values["additional-files"] = ",".join(paths)
    return copies


def _staged_copy(p: Path, m: _Merge, stage, taken: set[str], copies: list[tuple[str, str]],
                 depth: int) -> str | None:
    """The path SUMO is to load for the additional file ``p``: None (``p`` itself) if
    neither it nor a file it includes declares an output, else a copy in the staging area
    with its outputs by name in the run folder and its includes (copied the same way if
    they declare outputs) and inputs by absolute path."""
    from lxml import etree

    try:
        tree = etree.parse(str(p))
    except (OSError, etree.XMLSyntaxError):
        return None  # SUMO will say what is wrong with it
    outputs, inputs = file_references(tree.getroot())
    changed = bool(outputs)
    for el, attr in outputs:
        requested = str((p.parent / el.get(attr)).resolve())
        name = stage(f"{el.tag} {el.get('id', '')} {attr}".replace("  ", " "),
                     Path(requested).name, requested, f"additional file {p.name}",
                     "every output goes into the run folder and its manifest", record_only=True)
        el.set(attr, str(m.staging.resolve() / name) if (el.tag, attr) in CWD_RELATIVE_OUTPUTS
               else name)
    included = 0
    for el, attr in inputs:  # read by SUMO from where the original file names them
        resolved = resolve_input(el.get(attr), p)
        if el.tag == "include" and depth < 8 and Path(resolved).is_file():
            sub = _staged_copy(Path(resolved), m, stage, taken, copies, depth + 1)
            if sub is not None:  # by name: SUMO resolves it beside the copy including it
                resolved, changed, included = Path(sub).name, True, included + 1
        el.set(attr, resolved)
    if not changed:
        return None
    copy_name = f"user-{p.name}" if f"user-{p.name}" not in taken else f"user-{len(copies)}-{p.name}"
    taken.add(copy_name)
    copies.append((copy_name, etree.tostring(tree, encoding="unicode")))
    m.notes.append(f"additional-files {p.name}: run from a copy ({copy_name}) whose output "
                   f"file names point into the run folder"
                   + (f" and whose {len(inputs) - included} input(s) are named by absolute path"
                      if len(inputs) > included else "")
                   + (f" ({included} included file(s) copied the same way)" if included else ""))
    return str(m.staging.resolve() / copy_name)


def write_run_files(plan: SumoRunPlan) -> Path:
    """Into the staging area (published with the run's other files): the rewritten copies
    of the user's additional files, and run.sumocfg. Call before starting SUMO."""
    from sumo_platoon.atomic import write_text_atomic

    for name, text in plan.copies:
        write_text_atomic(plan.staging / name, text, make_parent=False)
    path = plan.staging / REPLAY_CONFIG
    write_text_atomic(path, plan.replay_config_xml(), make_parent=False)
    return path


def sumo_dry_check(scenario: Scenario, extra: Sequence[Path] = (), timeout_s: float = 60.0) -> str | None:
    """SUMO's own verdict on the run's options, before any run folder exists: the plan is
    built for a throw-away folder, SUMO loads it and runs one step, and
    the folder is removed, so nothing is written anywhere else (outputs of the user's
    sumocfg included). ``extra``: files the project would add (routes, detectors), copied
    in. None if SUMO accepts, else its error lines."""
    tmp = Path(tempfile.mkdtemp(prefix="sumo-platoon-check-"))
    try:
        files = RunFiles(tmp / "run")
        files.staging.mkdir(parents=True)
        routes = additional = None
        for path in extra:
            copy = files.staging / Path(path).name
            shutil.copyfile(path, copy)
            if copy.name.endswith(".rou.xml"):
                routes = copy
            else:
                additional = copy
        plan = plan_sumo_run(scenario, files, routes, additional)
        config = write_run_files(plan)
        from sumo_platoon.sumo.adapter import sumo_one_step

        # one step with the run's own options, its end included: an --end here would change
        # the meaning of a <flow> without an end (it ends at the simulation's end)
        code, text = sumo_one_step(["-c", str(config), "--no-warnings", "true"], timeout_s,
                                   cwd=str(tmp))
    except (OSError, subprocess.TimeoutExpired) as exc:
        return f"could not run sumo to check the options: {exc}"
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    # SUMO reports some bad values (collision.action explode) as an Error and goes on;
    # libsumo adds a bare "Process Error" after SUMO's own message
    errors = [ln.strip() for ln in text.splitlines()
              if ln.startswith("Error") and ln.strip() not in _BARE_ERRORS]
    if code == 0 and not errors:
        return None
    return " / ".join(errors) or f"sumo exited with code {code}"


def dry_check_config(cfg: str | Path, sumo_args: Sequence[str] = (), timeout_s: float = 60.0) -> str | None:
    """``sumo_dry_check`` for a bare .sumocfg (before any Scenario exists, e.g. while the
    sumocfg loader validates the file): SUMO loads the configuration and runs one step
    (its end as the run's: the sumocfg's, else begin + the loader's default duration)
    with every output redirected into a throw-away folder, so that, unlike
    ``sumo -c FILE --end BEGIN``, nothing (myfcd.xml, tripinfo, detector files) appears
    beside the user's files. None if SUMO accepts it, else its error lines."""
    path = Path(cfg)
    try:
        options = dict(read_config_options(path))
    except ScenarioError as exc:
        return str(exc)
    net = options.get("net-file", "")

    begin = float(options.get("begin", "0") or 0)
    # without an end the run lasts the loader's default (the plan's end then bounds the
    # flows without an end of their own, as in the run)
    end = float(options["end"]) if options.get("end") else begin + DEFAULT_DURATION_S
    step = float(options.get("step-length", "1") or 1)
    scenario = Scenario(name=path.stem, source=path, network=(path.parent / net).resolve(),
                        sumocfg=path, step_s=step, duration_s=max(end - begin, step),
                        step_method="ballistic" if is_true(options.get("step-method.ballistic", "false"))
                        else "euler",
                        outputs=OutputSpec(fcd=False, ssm=False), sumo_args=tuple(sumo_args))
    return sumo_dry_check(scenario, timeout_s=timeout_s)


def check_before_run(scenario: Scenario) -> None:
    """Refuse, before the run folder exists, options SUMO would refuse (ScenarioError)."""
    message = sumo_dry_check(scenario)
    if message is not None:
        raise ScenarioError(f"SUMO refuses the run's options: {message}",
                            file=str(scenario.sumocfg or scenario.source or "") or None,
                            key="sumo_args" if scenario.sumo_args else None)


__all__ = ["REPLAY_CONFIG", "RedirectedOutput", "SumoRunPlan", "check_before_run", "dry_check_config",
           "plan_sumo_run", "sumo_dry_check", "write_run_files"]
