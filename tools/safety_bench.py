"""The safety benchmark set (issue 22, item 6): every scenario of ``scenarios/safety/`` run
with the plugin and, as the baseline, with the same CAVs under SUMO's own CACC model.

    python tools/safety_bench.py                    # all scenarios, a markdown table on stdout
    python tools/safety_bench.py onramp ring        # some
    python tools/safety_bench.py --jobs 2 --write-docs   # and the table into docs/engine.md

Per scenario and side: collisions (the plugin's manifest, which lists SUMO's collisions once
each; the baseline's --collision-output, one per collider and victim), SUMO's emergency
warnings (log lines "Warning: ... emergency ..."), the mean trip time of the CAVs that
arrived on both sides (tripinfo), on the plugin side every CAV's driven share of its moving
time (engine_log.csv rows at steps where the FCD speed > 0.1 m/s over the FCD's such rows),
the largest platoon against its head's platoon.n and duplicate member numbers
(platoons.csv), and the controller authority of the manifest ("n/a" when it has none).

Targets: 0 collisions; plugin emergency warnings <= baseline; every CAV driven >= 95 % of
its moving time; platoons <= n with unique member numbers; mean CAV trip time within 5 %
of the baseline's, with no fewer CAVs arrived.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
import xml.etree.ElementTree as ET
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

ROOT = Path(__file__).resolve().parent.parent
SAFETY_DIR = ROOT / "scenarios" / "safety"
DOCS = ROOT / "docs" / "engine.md"
BEGIN_MARK = "<!-- safety-bench:begin -->"
END_MARK = "<!-- safety-bench:end -->"

MOVING_MPS = 0.1  # a CAV standing (queue, stop, red light) is not asked to be driven
DRIVEN_SHARE_MIN = 0.95
TRIP_RATIO_TOL = 0.05
RUN_TIMEOUT_S = 600.0  # each scenario takes seconds; a hang should end the bench, not stall it
DEFAULT_N = 10  # sumo_platoon.scenario.sumocfg.DEFAULT_MAX_SIZE, when a vType has no platoon.n
# the options the plugin starts SUMO with (docs/engine.md "SUMO options"), given to the
# baseline too so that both sides count collisions and teleports alike
BASELINE_OPTIONS = ("--collision.action", "warn", "--collision.mingap-factor", "0",
                    "--time-to-teleport", "-1", "--no-step-log", "true")
TARGETS = ("collisions", "emergency", "driven", "platoons", "trip_time")
NOT_MEMBERSHIP_EVENTS = frozenset({"unstable"})
_EMERGENCY = re.compile(r"^Warning:.*emergency", re.IGNORECASE)


@dataclass(frozen=True)
class Side:
    """What one run (plugin or baseline) of one scenario measured."""

    collisions: int
    emergency_warnings: int
    trip_times_s: pd.Series  # CAV id -> tripinfo duration, arrived CAVs only
    driven_share: pd.Series | None = None  # CAV id -> driven share of its moving time
    largest_platoon: int | None = None
    platoon_excess: int | None = None  # largest (size - head's n) seen, <= 0 is within
    duplicate_members: int | None = None  # (time, platoon) groups with a member number twice
    authority: float | None = None


@dataclass(frozen=True)
class Result:
    name: str
    plugin: Side | None  # None: the plugin refused or failed the run (``error`` says why)
    baseline: Side
    n_max: int  # largest platoon.n among the scenario's CAV vTypes (for the table)
    error: str = ""

    @property
    def common_arrivals(self) -> pd.Index:
        if self.plugin is None:
            return pd.Index([])
        return self.plugin.trip_times_s.index.intersection(self.baseline.trip_times_s.index)

    @property
    def trip_ratio(self) -> float:
        ids = self.common_arrivals
        if len(ids) == 0:
            return float("nan")
        return float(self.plugin.trip_times_s[ids].mean() / self.baseline.trip_times_s[ids].mean())

    def targets(self) -> dict[str, bool]:
        p, b = self.plugin, self.baseline
        if p is None:
            return dict.fromkeys(TARGETS, False)
        share = p.driven_share
        return {
            "collisions": p.collisions == 0,
            "emergency": p.emergency_warnings <= b.emergency_warnings,
            "driven": share is not None and len(share) > 0
                      and bool((share >= DRIVEN_SHARE_MIN).all()),
            "platoons": p.platoon_excess is not None and p.platoon_excess <= 0
                        and p.duplicate_members == 0,
            "trip_time": bool(abs(self.trip_ratio - 1.0) <= TRIP_RATIO_TOL)
                         and len(p.trip_times_s) >= len(b.trip_times_s),
        }


# ---- the scenario's files ---------------------------------------------------------------

def scenario_names() -> list[str]:
    return sorted(p.parent.name for p in SAFETY_DIR.glob("*/*.sumocfg")
                  if p.stem == p.parent.name)


def sumocfg_of(name: str) -> Path:
    path = SAFETY_DIR / name / f"{name}.sumocfg"
    if not path.is_file():
        raise FileNotFoundError(f"{path}: no such scenario (have: {', '.join(scenario_names())})")
    return path


def _cfg_value(cfg: Path, option: str) -> str | None:
    node = ET.parse(cfg).getroot().find(f".//{option}")
    return None if node is None else node.get("value")


def cfg_files(cfg: Path, option: str) -> list[Path]:
    """The files of a sumocfg option (route-files, additional-files), resolved as SUMO does:
    against the configuration's folder."""
    value = _cfg_value(cfg, option)
    if not value:
        return []
    return [(cfg.parent / part).resolve() for part in re.split(r"[,\s]+", value.strip()) if part]


def step_length_s(cfg: Path) -> float:
    value = _cfg_value(cfg, "step-length")
    return float(value) if value else 1.0


def cav_vtypes(files: list[Path]) -> dict[str, int]:
    """vType id -> its platoon.n, for every vType carrying a platoon.* param."""
    out: dict[str, int] = {}
    for path in files:
        for vtype in ET.parse(path).getroot().iter("vType"):
            params = {p.get("key"): p.get("value") for p in vtype.iter("param")}
            if any(str(k).startswith("platoon.") for k in params):
                out[vtype.get("id")] = int(params.get("platoon.n", DEFAULT_N))
    return out


def base_type(vtype: str) -> str:
    """SUMO's clone of a vType (``cav@veh``, after setTau and the like) -> the type written."""
    return vtype.split("@", 1)[0]


def write_cacc_copy(src: Path, dest: Path, cav_types: set[str]) -> int:
    """``src`` with every CAV vType's carFollowModel set to SUMO's CACC, written to ``dest``
    when it has one; how many changed."""
    tree = ET.parse(src)
    changed = 0
    for vtype in tree.getroot().iter("vType"):
        if vtype.get("id") in cav_types:
            vtype.set("carFollowModel", "CACC")
            changed += 1
    if changed:
        tree.write(dest, encoding="utf-8", xml_declaration=True)
    return changed


# ---- running ----------------------------------------------------------------------------

def sumo_binary() -> str:
    import sumolib

    return sumolib.checkBinary("sumo")


def run_baseline(cfg: Path, out: Path) -> Path:
    """The scenario in plain SUMO with its CAV vTypes on CACC (copies of the route and
    additional files in ``out``; everything else read from the scenario's folder)."""
    out.mkdir(parents=True, exist_ok=True)
    routes, additional = cfg_files(cfg, "route-files"), cfg_files(cfg, "additional-files")
    cav_types = set(cav_vtypes(routes + additional))
    args: list[str] = []
    for option, files in (("--route-files", routes), ("--additional-files", additional)):
        if not files:
            continue
        copies = []
        for path in files:
            # only a file that declares a CAV vType is copied: a copy elsewhere would read
            # its own relative file= inputs (a sign's steps) from the wrong folder
            copy = out / f"cacc-{path.name}"
            copies.append(str(copy) if write_cacc_copy(path, copy, cav_types) else str(path))
        args += [option, ",".join(copies)]
    command = [sumo_binary(), "-c", str(cfg), *args, *BASELINE_OPTIONS,
               "--tripinfo-output", str(out / "tripinfo.xml"),
               "--collision-output", str(out / "collisions.xml"),
               "--log", str(out / "sumo.log")]
    proc = subprocess.run(command, capture_output=True, text=True, cwd=out, timeout=RUN_TIMEOUT_S)
    if proc.returncode != 0:
        raise RuntimeError(f"baseline {cfg.name}: sumo exited {proc.returncode}: "
                           f"{proc.stderr.strip()[-2000:]}")
    return out


class PluginRunError(RuntimeError):
    """The plugin refused (exit 2) or failed (exit 1) the run: a result of the bench."""


def _portable(message: str) -> str:
    """A message without this checkout's path or a temporary folder's name, so that the
    table in the docs changes only when a result does."""
    message = message.replace(str(ROOT) + os.sep, "")
    return re.sub(r"/tmp/sumo-platoon-check-[^/]+/", "<pre-check folder>/", message)


def sumo_version() -> str:
    proc = subprocess.run([sumo_binary(), "--version"], capture_output=True, text=True)
    first = proc.stdout.splitlines()[0] if proc.stdout else ""
    return first.rsplit(" ", 1)[-1] if first else "?"


def run_plugin(cfg: Path, out: Path) -> Path:
    """``sumo-platoon run CFG --out OUT`` in its own process (libsumo: one per process),
    with this checkout's package first on the path."""
    command = [sys.executable, "-m", "sumo_platoon", "run", str(cfg), "--out", str(out),
               "--no-moe"]
    env = dict(os.environ)
    env["PYTHONPATH"] = str(ROOT) + (os.pathsep + env["PYTHONPATH"] if env.get("PYTHONPATH") else "")
    proc = subprocess.run(command, capture_output=True, text=True, env=env, cwd=ROOT,
                          timeout=RUN_TIMEOUT_S)
    if proc.returncode != 0:
        errors = [line for line in proc.stderr.splitlines() if line.startswith("error")]
        raise PluginRunError(_portable(f"exit {proc.returncode}: "
                                       + (errors[-1] if errors else proc.stderr.strip()[-500:])))
    return out


# ---- measuring --------------------------------------------------------------------------

def emergency_warnings(log: Path) -> int:
    """SUMO's warnings that name an emergency (braking above decel, a stop at a lane end)."""
    with open(log, encoding="utf-8", errors="replace") as fh:
        return sum(1 for line in fh if _EMERGENCY.match(line))


def collision_pairs(collision_xml: Path) -> int:
    """Distinct (collider, victim) pairs of SUMO's --collision-output."""
    root = ET.parse(collision_xml).getroot()
    return len({(c.get("collider"), c.get("victim")) for c in root.iter("collision")})


def cav_trip_times_s(tripinfo: Path, cav_types: set[str]) -> pd.Series:
    rows = {t.get("id"): float(t.get("duration"))
            for t in ET.parse(tripinfo).getroot().iter("tripinfo")
            if base_type(t.get("vType", "")) in cav_types}
    return pd.Series(rows, dtype=float).sort_index()


def driven_shares(engine_log: pd.DataFrame, fcd: pd.DataFrame, cav_types: set[str],
                  dt_s: float) -> pd.Series:
    """Per CAV (by the FCD's vType): the share of its moving FCD steps (speed > 0.1 m/s)
    at which the engine logged a command for it."""
    types = fcd["type"].astype(str).map(base_type)
    moving = fcd.loc[types.isin(cav_types) & (fcd["speed_mps"] > MOVING_MPS), ["time_s", "vehicle"]]
    moving_keys = pd.DataFrame({"vehicle": moving["vehicle"].astype(str).to_numpy(),
                                "step": np.rint(moving["time_s"].to_numpy() / dt_s).astype(np.int64)})
    driven_keys = pd.DataFrame({"vehicle": engine_log["vehicle"].astype(str).to_numpy(),
                                "step": np.rint(engine_log["time_s"].to_numpy() / dt_s).astype(np.int64)})
    driven_keys = driven_keys.drop_duplicates()
    joined = moving_keys.merge(driven_keys.assign(driven=True), on=["vehicle", "step"], how="left")
    return joined["driven"].fillna(False).astype(bool).groupby(joined["vehicle"]).mean()


def platoon_limits(events: pd.DataFrame, n_of_vehicle: dict[str, int]) -> tuple[int, int, int]:
    """Replays platoons.csv: (largest platoon, largest size minus its head's n, number of
    (time, platoon) states with a member number held twice). A row sets its vehicle's
    platoon and member ("unstable" rows are findings about a platoon, their member column is
    not a membership); role "none" ends its membership of that row's platoon (a dissolve
    row may follow the join into another); a "leave" row ends it altogether. States are
    judged after all rows of a time."""
    state: dict[str, tuple[int, int]] = {}
    largest, excess, duplicates = 0, -(10 ** 9), 0
    for _, group in events.groupby("time_s", sort=True):
        for vehicle, platoon, role, member, event in zip(
                group["vehicle"].astype(str), group["platoon"], group["role"], group["member"],
                group["event"], strict=True):
            if event in NOT_MEMBERSHIP_EVENTS:
                continue
            if event == "leave":
                state.pop(vehicle, None)
            elif role == "none":
                if vehicle in state and state[vehicle][0] == int(platoon):
                    del state[vehicle]
            else:
                state[vehicle] = (int(platoon), int(member))
        members: dict[int, list[tuple[int, str]]] = {}
        for vehicle, (platoon, member) in state.items():
            members.setdefault(platoon, []).append((member, vehicle))
        for rows in members.values():
            numbers = [m for m, _ in rows]
            head = min(rows)[1]
            largest = max(largest, len(rows))
            excess = max(excess, len(rows) - n_of_vehicle.get(head, DEFAULT_N))
            duplicates += len(numbers) != len(set(numbers))
    return largest, excess, duplicates


def authority_of(manifest: dict) -> float | None:
    value = manifest.get("authority")
    if isinstance(value, dict):
        value = value.get("run")
    return None if value is None else float(value)


def measure_plugin(run_dir: Path, cav_types: dict[str, int], dt_s: float) -> Side:
    from sumo_platoon.manifest import MANIFEST_NAME
    from sumo_platoon.outputs.fcd import find_fcd, read_fcd

    manifest = json.loads((run_dir / MANIFEST_NAME).read_text())
    fcd = read_fcd(find_fcd(run_dir), columns=["type", "speed_mps"])
    engine_log = pd.read_csv(run_dir / "engine_log.csv", usecols=["time_s", "vehicle"])
    types = set(cav_types)
    vehicle_type = (fcd.drop_duplicates("vehicle").set_index("vehicle")["type"]
                    .astype(str).map(base_type))
    n_of_vehicle = {str(v): cav_types.get(t, DEFAULT_N) for v, t in vehicle_type.items()}
    largest, excess, duplicates = platoon_limits(pd.read_csv(run_dir / "platoons.csv"),
                                                 n_of_vehicle)
    return Side(collisions=int(manifest["n_collisions"]),
                emergency_warnings=emergency_warnings(run_dir / "sumo.log"),
                trip_times_s=cav_trip_times_s(run_dir / "tripinfo.xml", types),
                driven_share=driven_shares(engine_log, fcd, types, dt_s),
                largest_platoon=largest, platoon_excess=excess, duplicate_members=duplicates,
                authority=authority_of(manifest))


def measure_baseline(out: Path, cav_types: dict[str, int]) -> Side:
    return Side(collisions=collision_pairs(out / "collisions.xml"),
                emergency_warnings=emergency_warnings(out / "sumo.log"),
                trip_times_s=cav_trip_times_s(out / "tripinfo.xml", set(cav_types)))


def bench_scenario(name: str, work: Path) -> Result:
    """Both runs of one scenario under ``work/NAME/`` and what they measured."""
    cfg = sumocfg_of(name)
    cav_types = cav_vtypes(cfg_files(cfg, "route-files") + cfg_files(cfg, "additional-files"))
    if not cav_types:
        raise ValueError(f"{cfg}: no vType with platoon.* params in its route or additional files")
    folder = work / name
    if folder.exists():
        shutil.rmtree(folder)
    baseline = measure_baseline(run_baseline(cfg, folder / "baseline"), cav_types)
    try:
        run_dir = run_plugin(cfg, folder / "plugin")
    except PluginRunError as exc:
        return Result(name, None, baseline, max(cav_types.values()), error=str(exc))
    plugin = measure_plugin(run_dir, cav_types, step_length_s(cfg))
    return Result(name, plugin, baseline, max(cav_types.values()))


# ---- reporting --------------------------------------------------------------------------

def _mark(ok: bool) -> str:
    return "pass" if ok else "**FAIL**"


def table_rows(results: list[Result]) -> list[str]:
    head = ("| scenario | collisions p / b | emergency warnings p / b | driven share, lowest CAV"
            " (CAVs < 95 %) | largest platoon / n, states with a member number twice | mean CAV trip p / b s"
            " (ratio; arrived p / b) | authority | targets |")
    rule = "|" + "---|" * 8
    rows = [head, rule]
    for r in results:
        t, p, b = r.targets(), r.plugin, r.baseline
        if p is None:
            rows.append(f"| {r.name} | plugin run refused or failed: {r.error.replace('|', '/')}"
                        f" (baseline: {b.collisions} collisions, {b.emergency_warnings} emergency"
                        f" warnings) | | | | | | fails: all |")
            continue
        share = p.driven_share
        low = f"{share.min():.1%} ({int((share < DRIVEN_SHARE_MIN).sum())} of {len(share)})" \
            if share is not None and len(share) else "no CAV moved"
        ids = r.common_arrivals
        trip = (f"{p.trip_times_s[ids].mean():.1f} / {b.trip_times_s[ids].mean():.1f}"
                f" ({r.trip_ratio:.3f}; {len(p.trip_times_s)} / {len(b.trip_times_s)})"
                if len(ids) else "no common arrival")
        authority = "n/a" if p.authority is None else f"{p.authority:.1%}"
        failed = [k for k, ok in t.items() if not ok]
        rows.append(
            f"| {r.name} | {p.collisions} / {b.collisions} {_mark(t['collisions'])}"
            f" | {p.emergency_warnings} / {b.emergency_warnings} {_mark(t['emergency'])}"
            f" | {low} {_mark(t['driven'])}"
            f" | {p.largest_platoon} / {r.n_max}, {p.duplicate_members} {_mark(t['platoons'])}"
            f" | {trip} {_mark(t['trip_time'])}"
            f" | {authority}"
            f" | {'all met' if not failed else 'fails: ' + ', '.join(failed)} |")
    return rows


def markdown_table(results: list[Result]) -> str:
    return "\n".join(table_rows(results)) + "\n"


def write_docs(table: str, path: Path = DOCS, stamp: str = "") -> None:
    text = path.read_text()
    begin, end = text.find(BEGIN_MARK), text.find(END_MARK)
    if begin < 0 or end < begin:
        raise ValueError(f"{path}: no {BEGIN_MARK} ... {END_MARK} section to replace")
    body = f"{BEGIN_MARK}\n{stamp}{table}{END_MARK}"
    path.write_text(text[:begin] + body + text[end + len(END_MARK):])


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("names", nargs="*", help="scenario names (default: every one)")
    parser.add_argument("--jobs", type=int, default=1, help="scenarios run at once")
    parser.add_argument("--work", type=Path, default=None,
                        help="keep the runs here (default: a temporary folder)")
    parser.add_argument("--write-docs", action="store_true",
                        help=f"replace the {BEGIN_MARK} section of docs/engine.md")
    args = parser.parse_args(argv)
    names = args.names or scenario_names()
    try:
        for name in names:
            sumocfg_of(name)
    except FileNotFoundError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    work = args.work or Path(tempfile.mkdtemp(prefix="safety-bench-"))

    def one(name: str) -> Result:
        started = time.monotonic()
        result = bench_scenario(name, work)
        failed = [k for k, ok in result.targets().items() if not ok]
        print(f"{name}: {time.monotonic() - started:.1f} s, "
              f"{'all targets met' if not failed else 'fails ' + ', '.join(failed)}",
              file=sys.stderr)
        return result

    with ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        results = list(pool.map(one, names))
    table = markdown_table(results)
    print(table, end="")
    if args.write_docs:
        stamp = (f"Measured by `python tools/safety_bench.py --write-docs` (SUMO "
                 f"{sumo_version()}, {len(results)} scenarios). p = the "
                 f"plugin, b = the baseline (the same CAVs on SUMO's CACC).\n\n")
        write_docs(table, stamp=stamp)
    if args.work is None:
        shutil.rmtree(work, ignore_errors=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
