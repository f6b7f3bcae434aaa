"""Shared fixtures: SUMO runs in subprocesses (libsumo runs one simulation per process).

``run_engine`` runs ``python -m sumo_platoon run FILE --out DIR --quiet`` in a process of
its own (``run_cli``: forked from a server that imported the CLI once) and returns its exit
code, output and the run folder's manifest. Tests then read
the run folder with their own code and compare with independent answers.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
NETWORKS = REPO / "networks"
SCENARIOS = REPO / "scenarios"

# The files that take longest (module set-ups of several SUMO runs, sweeps, Dask clusters),
# longest first (measured: tools/suite_time.py over a whole suite's SUMO_PLATOON_RUN_LOG;
# the files of one shared run side by side, they are one xdist group). They are marked
# ``slow`` (``-m "not slow"`` is the quick loop; the default suite runs them), and under
# xdist they are sent out first, so that none of them starts last and ends the suite alone.
SLOW_FILES = (
    "test_safety_set.py", "test_robustness_escapes.py", "test_studies_dask.py",
    "test_engine_dynamic.py", "test_measures_streaming.py", "test_engine_safety.py",
    "test_robustness_rundir.py", "test_studies_sweep.py", "test_studies_backends.py",
    "test_engine_comm.py", "test_api_notebook.py", "test_robustness_table.py",
    "test_engine_traci.py", "test_comm_sim.py", "test_engine_faults.py",
    "test_stability_timedomain.py", "test_bench_smoke.py", "test_engine_incidents.py",
    "test_robustness_atomic.py", "test_engine_run_status.py",
)


def _distributed(config) -> bool:
    """An xdist run: its controller (-n N), or one of its workers (which xdist gives
    ``dist = "no"``, but ``workerinput``): the workers collect, so they order the items."""
    return hasattr(config, "workerinput") or (
        getattr(config.option, "dist", "no") != "no" and bool(
            getattr(config.option, "numprocesses", None) or getattr(config.option, "tx", None)))


def _loadgroup(config) -> bool:
    return bool(getattr(config.option, "loadgroup", False)) or (
        getattr(config.option, "dist", "no") == "loadgroup")


_WARM = "from sumo_platoon.core.jit import kernels; kernels().warm()"
_WARM_LOCK_ENV = "SUMO_PLATOON_TEST_WARM_LOCK"


def _warm_in_background(config) -> None:
    """The numba warm-up in a child process that holds an flock on a file until it is done;
    the xdist workers (started meanwhile) take the lock before their first test
    (``pytest_collection_finish``), so that they collect while it compiles."""
    import fcntl
    import tempfile

    fd, path = tempfile.mkstemp(prefix="sumo-platoon-warm-")
    fcntl.flock(fd, fcntl.LOCK_EX)  # held from now on by the child's copy of this file
    child = subprocess.Popen(
        [sys.executable, "-c", f"import os; {_WARM}; os.write({fd}, b'ok')"],
        pass_fds=(fd,), env=_env(), cwd=str(REPO))
    os.close(fd)
    os.environ[_WARM_LOCK_ENV] = path  # the workers inherit it
    config.add_cleanup(lambda: (child.wait(), os.unlink(path)))


def pytest_configure(config):
    if not hasattr(config, "workerinput"):
        # the fleet's kernels compiled into numba's on-disk cache once, before any test's
        # process builds a fleet: on a fresh checkout (CI) every process that built a fleet
        # compiled them at once otherwise, ~6 s CPU each, long enough under load that a
        # sweep signalled during its workers' warm-up missed its 30 s exit deadline. Under
        # xdist it compiles (~10 s CPU on a fresh checkout) while the workers collect
        # (~15 s CPU each: imports, assertion rewriting), not before they start.
        if _distributed(config):
            _warm_in_background(config)
        else:
            from sumo_platoon.core.jit import kernels

            kernels().warm()
    if _distributed(config):
        if os.environ.get("SUMO_PLATOON_REGENERATE_DOCS") == "1":
            # three files rewrite parts of docs/robustness.md: one process at a time
            raise pytest.UsageError("SUMO_PLATOON_REGENERATE_DOCS=1: run without -n")
        config.option.loadscopereorder = False  # keep the order below, not xdist's by count


# Files that read one suite-wide run (the session fixtures below) -> the run. Under the
# README's ``--dist loadgroup`` each file is an xdist group of its own (its module fixtures
# stay on one worker, as under loadfile), and the files of one shared run are one group, so
# that the run is made once in the suite, not once on each worker.
SHARED_RUNS = {
    "test_engine_dynamic.py": "flow_corridor_150",
    "test_measures_streaming.py": "flow_corridor_150",
}


def pytest_collection_finish(session):
    """An xdist worker waits here for the controller's numba warm-up (_warm_in_background);
    if that failed, the worker warms up itself (and shows why it fails)."""
    path = os.environ.get(_WARM_LOCK_ENV)
    if not path or not hasattr(session.config, "workerinput"):
        return
    import fcntl

    with open(path, "rb") as f:
        fcntl.flock(f, fcntl.LOCK_SH)
        done = f.read() == b"ok"
    if not done:
        from sumo_platoon.core.jit import kernels

        kernels().warm()


def pytest_collection_modifyitems(config, items):
    rank = {name: k for k, name in enumerate(SLOW_FILES)}
    for item in items:
        if item.path.name in rank:
            item.add_marker(pytest.mark.slow)
        if _loadgroup(config):
            name = item.path.name
            item.add_marker(pytest.mark.xdist_group(SHARED_RUNS.get(name, name)))
    if _distributed(config):
        items.sort(key=lambda item: rank.get(item.path.name, len(rank)))  # stable


@dataclass
class EngineRun:
    returncode: int
    stdout: str
    stderr: str
    run_dir: Path

    @property
    def manifest(self) -> dict:
        return json.loads((self.run_dir / "manifest.json").read_text())


REGENERATE_DOCS = os.environ.get("SUMO_PLATOON_REGENERATE_DOCS") == "1"


def check_doc_block(doc: Path, start: str, end: str, table: str, test_file: str) -> None:
    """The block of ``doc`` between the ``start`` and ``end`` markers is ``table``; with
    SUMO_PLATOON_REGENERATE_DOCS=1 it is written there instead."""
    text = doc.read_text()
    head, rest = text.split(start, 1)
    block, tail = rest.split(end, 1)
    if REGENERATE_DOCS:
        doc.write_text(f"{head}{start}\n{table}\n{end}{tail}")
        return
    assert block.strip() == table, (
        f"docs/{doc.name} is stale: SUMO_PLATOON_REGENERATE_DOCS=1 python -m pytest "
        f"{test_file}")


def built_network(tmp_path: Path, name: str, *netconvert_args: str) -> Path:
    """A copy of tests/data/NAME with NAME.net.xml built there by netconvert from its plain
    XML (NAME.nod.xml, NAME.edg.xml; no turnarounds, plus ``netconvert_args``)."""
    import shutil

    import sumolib

    folder = tmp_path / name
    shutil.copytree(REPO / "tests" / "data" / name, folder)
    subprocess.run([sumolib.checkBinary("netconvert"), "-n", f"{name}.nod.xml", "-e",
                    f"{name}.edg.xml", "-o", f"{name}.net.xml", "--no-turnarounds",
                    *netconvert_args], cwd=folder, check=True, capture_output=True)
    return folder


def _env() -> dict[str, str]:
    env = dict(os.environ)
    env["PYTHONPATH"] = str(REPO) + os.pathsep + env.get("PYTHONPATH", "")
    return env


def engine_command(scenario: Path, run_dir: Path, overrides=(), args=("--no-moe",)) -> list[str]:
    cmd = [sys.executable, "-m", "sumo_platoon", "run", str(scenario), "--out", str(run_dir),
           "--quiet", *args]
    for o in overrides:
        cmd += ["--set", o]
    return cmd


# What a `sumo-platoon run` imports: loaded once in a fork server, so that each run's own
# process (forked from it: libsumo is loaded there but never started) does not pay a fresh
# interpreter's ~0.9 s of imports. The same as studies/zygote.py does for sweep points;
# forkserver_warm, last, also loads what a sweep's worker slot loads (the fleet's kernels).
_CLI_PRELOAD = ("sumo_platoon.cli.main", "sumo_platoon.cli.run_cmd", "sumo_platoon.sumo.engine",
                "sumo_platoon.api", "sumo_platoon.precheck", "sumo_platoon.measures.run",
                "sumo_platoon.outputs.verify", "sumo_platoon.outputs.fcd", "libsumo",
                "pyarrow.parquet", "pandas", "conftest", "forkserver_warm")
_forkserver = None
# SUMO_PLATOON_RUN_LOG=FILE: each run_cli run appends a JSON line (argv, wall and CPU
# seconds, the test that asked): how the suite's SUMO time is spent, and which runs repeat.
RUN_LOG = os.environ.get("SUMO_PLATOON_RUN_LOG")


def _process_cpu_s() -> float:
    import resource

    return sum(u.ru_utime + u.ru_stime for u in (resource.getrusage(resource.RUSAGE_SELF),
                                                 resource.getrusage(resource.RUSAGE_CHILDREN)))


@pytest.hookimpl(wrapper=True)
def pytest_runtest_protocol(item, nextitem):
    """With SUMO_PLATOON_RUN_LOG: each test's own CPU (the pytest process and the processes
    it waited for, not the forked runs: those log their own line) and wall seconds."""
    if not RUN_LOG:
        return (yield)
    cpu_s, wall_s = _process_cpu_s(), time.perf_counter()
    try:
        return (yield)
    finally:
        line = json.dumps({"test": item.nodeid, "cpu_s": round(_process_cpu_s() - cpu_s, 3),
                           "wall_s": round(time.perf_counter() - wall_s, 3),
                           "end": round(time.time(), 3),
                           "worker": os.environ.get("PYTEST_XDIST_WORKER", "")})
        with open(RUN_LOG, "a", encoding="utf-8") as f:
            f.write(line + "\n")


def _log_run(argv: list[str], started_s: float, test: str) -> None:
    cpu = os.times()
    line = json.dumps({"argv": argv, "wall_s": round(time.perf_counter() - started_s, 3),
                       "cpu_s": round(cpu.user + cpu.system + cpu.children_user + cpu.children_system, 3),
                       "test": test, "end": round(time.time(), 3),
                       "worker": os.environ.get("PYTEST_XDIST_WORKER", "")})
    with open(RUN_LOG, "a", encoding="utf-8") as f:
        f.write(line + "\n")


def _cli_in_child(argv: list[str], cwd: str, out: str, err: str, test: str = "") -> None:
    """The body of ``python -m sumo_platoon ARGV`` in a process forked from the server."""
    os.chdir(cwd)
    for fd, path in ((1, out), (2, err)):
        os.dup2(os.open(path, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o644), fd)
    from sumo_platoon.cli.main import main

    started_s = time.perf_counter()
    try:
        code = main(argv)
    except SystemExit as exc:
        code = exc.code if isinstance(exc.code, int) else (0 if exc.code is None else 1)
    sys.stdout.flush()
    sys.stderr.flush()
    if RUN_LOG:
        _log_run(argv, started_s, test)
    os._exit(code)


def _forked(target, args: tuple, timeout_s: float, what: list[str]) -> tuple[int, str, str]:
    """``target(*args, out, err, test)`` in a process forked from the warm server, its
    standard output and error sent to files: (exit code, stdout, stderr)."""
    global _forkserver
    import multiprocessing
    import multiprocessing.forkserver
    import tempfile

    if _forkserver is None:
        if str(REPO) not in sys.path:  # the server imports this checkout, as PYTHONPATH does
            sys.path.insert(0, str(REPO))
        _forkserver = multiprocessing.get_context("forkserver")
        _forkserver.set_forkserver_preload(list(_CLI_PRELOAD))
        # the server imports its preload with '' (its cwd) first on its path: Python 3.11
        # does not give it the sys.path it sends, and skips a module it cannot find
        # silently, so it starts in tests/ to find conftest and forkserver_warm (each run
        # imported conftest, pytest with it, itself; and the kernels were never preloaded)
        here = os.getcwd()
        os.chdir(Path(__file__).resolve().parent)
        try:
            multiprocessing.forkserver.ensure_running()
        finally:
            os.chdir(here)
    with tempfile.TemporaryDirectory(prefix="sumo-platoon-cli-") as tmp:
        out, err = os.path.join(tmp, "stdout"), os.path.join(tmp, "stderr")
        proc = _forkserver.Process(target=target, args=(*args, out, err,
                                                        os.environ.get("PYTEST_CURRENT_TEST", "")))
        proc.start()
        proc.join(timeout_s)
        if proc.exitcode is None:
            proc.kill()
            proc.join()
            raise subprocess.TimeoutExpired(what, timeout_s)
        with open(out, encoding="utf-8", errors="replace") as f_out, \
                open(err, encoding="utf-8", errors="replace") as f_err:
            return proc.exitcode, f_out.read(), f_err.read()


def run_cli(argv: list[str], timeout_s: float = 120.0,
            cwd: Path | str = REPO) -> subprocess.CompletedProcess:
    """``python -m sumo_platoon ARGV`` in ``cwd`` (the repository unless told), in a process
    of its own."""
    code, out, err = _forked(_cli_in_child, (list(argv), str(cwd)), timeout_s,
                             ["sumo-platoon", *argv])
    return subprocess.CompletedProcess(argv, code, out, err)


class ForkedSubprocess:
    """A stand-in for a tool's ``subprocess`` module (``monkeypatch.setattr(tool,
    "subprocess", ForkedSubprocess())``): its ``run`` of ``[sys.executable, "-m",
    "sumo_platoon", *ARGV]`` is ``run_cli(ARGV)`` (the same ``main(ARGV)`` in a process of
    its own, forked from the warm server: no fresh interpreter's ~1.2 s CPU of imports),
    with the command's ``cwd`` and ``timeout`` and the same CompletedProcess; any other
    command, an ``env`` that changes more than PYTHONPATH (the server has this checkout on
    its path already), and everything else is subprocess's own."""

    def __getattr__(self, name):
        return getattr(subprocess, name)

    @staticmethod
    def run(cmd, *args, **kwargs):
        argv = [str(c) for c in cmd]
        env = kwargs.get("env")
        same_env = env is None or ({k: v for k, v in env.items() if k != "PYTHONPATH"}
                                   == {k: v for k, v in os.environ.items() if k != "PYTHONPATH"})
        if (argv[:3] != [sys.executable, "-m", "sumo_platoon"] or args or not same_env
                or set(kwargs) - {"capture_output", "text", "env", "cwd", "timeout"}):
            return subprocess.run(cmd, *args, **kwargs)
        proc = run_cli(argv[3:], timeout_s=kwargs.get("timeout") or 120.0,
                       cwd=kwargs.get("cwd") or REPO)
        return subprocess.CompletedProcess(cmd, proc.returncode, proc.stdout, proc.stderr)


def run_engine(scenario: Path, run_dir: Path, overrides=(), args=("--no-moe",),
               timeout_s: float = 120.0,
               check: bool = True) -> EngineRun:
    """One ``sumo-platoon run`` in its own process; ``check`` wants exit code 0."""
    proc = run_cli(engine_command(scenario, run_dir, overrides, args)[3:], timeout_s=timeout_s)
    result = EngineRun(proc.returncode, proc.stdout, proc.stderr, Path(run_dir))
    if check and proc.returncode != 0:
        raise AssertionError(f"run failed ({proc.returncode}):\n{proc.stderr[-3000:]}")
    return result


@pytest.fixture(scope="session")
def flow_corridor_150(tmp_path_factory) -> EngineRun:
    """scenarios/flow_corridor run for 150 s with the measures: one run for the files that
    only read it (test_engine_dynamic.py, test_measures_streaming.py: one xdist group,
    SHARED_RUNS). Not checked here: each file asserts its exit code itself."""
    return run_engine(SCENARIOS / "flow_corridor" / "flow.sumocfg",
                      tmp_path_factory.mktemp("flow150") / "run", overrides=("duration_s=150",),
                      args=(), timeout_s=600, check=False)


def _code_in_child(code: str, out: str, err: str, test: str = "") -> None:
    """The body of ``python -c CODE`` (in the repository) in a process forked from the
    server: a traceback and exit code 1 for an exception, SystemExit's code for an exit."""
    os.chdir(REPO)
    for fd, path in ((1, out), (2, err)):
        os.dup2(os.open(path, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o644), fd)
    import traceback

    started_s = time.perf_counter()
    try:
        exec(compile(code, "<string>", "exec"), {"__name__": "__main__"})
        status = 0
    except SystemExit as exc:
        status = exc.code if isinstance(exc.code, int) else (0 if exc.code is None else 1)
        if not isinstance(exc.code, int | None):
            print(exc.code, file=sys.stderr)
    except BaseException:
        traceback.print_exc()
        status = 1
    sys.stdout.flush()
    sys.stderr.flush()
    if RUN_LOG:
        _log_run(["-c", code.strip().splitlines()[0] if code.strip() else ""], started_s, test)
    os._exit(status)


def run_python(code: str, timeout_s: float = 120.0) -> subprocess.CompletedProcess:
    """A Python snippet in its own process (for runs that patch something first), in the
    repository, as ``python -c CODE`` would run it; forked from the warm server of
    ``run_cli`` (the package's engine, CLI, numpy, pandas and libsumo imported there, not
    started): what the snippet patches is patched in its process alone, before it runs."""
    status, out, err = _forked(_code_in_child, (code,), timeout_s, [sys.executable, "-c", code])
    return subprocess.CompletedProcess([sys.executable, "-c", code], status, out, err)


def write_scenario(directory: Path, name: str, body: str) -> Path:
    """A TOML scenario file; ``{networks}`` in ``body`` is the shipped networks folder."""
    path = Path(directory) / f"{name}.toml"
    path.write_text(f'name = "{name}"\n' + body.replace("{networks}", NETWORKS.as_posix()))
    return path


@pytest.fixture
def short_net() -> Path:
    """The shipped 1.5 km two-edge test corridor (lane 0: CAVs only)."""
    path = NETWORKS / "short.net.xml"
    assert path.is_file(), "networks/short.net.xml is missing"
    return path


def corridor_offsets_m(net_path: Path) -> dict[str, float]:
    """Lane id -> corridor position of its start, from the network file (sumolib)."""
    import sumolib

    net = sumolib.net.readNet(str(net_path))
    edges = [e for e in net.getEdges() if e.getFunction() != "internal"]
    start = [e for e in edges if not e.getIncoming()]
    assert len(start) == 1
    offsets: dict[str, float] = {}
    edge, total = start[0], 0.0
    while edge is not None:
        for lane in edge.getLanes():
            offsets[lane.getID()] = total
        total += edge.getLength()
        nxt = list(edge.getOutgoing())
        edge = nxt[0] if nxt else None
    return offsets


def fcd_positions(run_dir: Path, net_path: Path, step_s: float):
    """The FCD as a DataFrame with ``k`` (step index) and ``x_m`` (corridor position)."""
    import pandas as pd

    parquet, xml = run_dir / "fcd.parquet", run_dir / "fcd.xml"
    if parquet.exists():
        raw = pd.read_parquet(parquet)
        fcd = pd.DataFrame({"time_s": raw["timestep_time"], "vehicle": raw["vehicle_id"],
                            "lane": raw["vehicle_lane"], "pos_m": raw["vehicle_pos"],
                            "speed_mps": raw["vehicle_speed"]})
    else:
        from lxml import etree

        rows = []
        for _, el in etree.iterparse(str(xml), tag="timestep"):
            t = float(el.get("time"))
            for v in el:
                rows.append((t, v.get("id"), v.get("lane"), float(v.get("pos")),
                             float(v.get("speed"))))
            el.clear()
        fcd = pd.DataFrame(rows, columns=["time_s", "vehicle", "lane", "pos_m", "speed_mps"])
    offsets = corridor_offsets_m(net_path)
    fcd["x_m"] = fcd["lane"].map(offsets) + fcd["pos_m"]
    fcd["k"] = (fcd["time_s"] / step_s).round().astype(int)
    return fcd
