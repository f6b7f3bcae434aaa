"""Sweeps on a real Dask scheduler and workers on 127.0.0.1 whose file system is not the
client's: each worker runs in a private mount namespace (``unshare``) with a tmpfs mounted
over the client's folder (base scenario, network, output folder) and from another working
directory. The points must travel packed (studies/bundle.py) and their results come back
to the client. Also: a missing input is reported with its path, two sweeps of one grid on one
cluster both run, and a worker SIGKILLed mid-point has its point re-run by Dask."""

from __future__ import annotations

import json
import os
import shutil
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import numpy as np
import pytest

from sumo_platoon.studies.runner import point_dir, run_points
from sumo_platoon.studies.sweep import SweepPoint

distributed = pytest.importorskip("dask.distributed")

REPO = Path(__file__).resolve().parents[1]
DEADLINE_S = 60.0


def _namespace_prefix(hide: Path) -> list[str] | None:
    """``unshare`` into a private mount namespace with a tmpfs over ``hide``, if this
    machine allows it (root, or unprivileged user namespaces)."""
    if shutil.which("unshare") is None:
        return None
    probe = subprocess.run(["unshare", "--mount", "--map-root-user", "sh", "-c",
                            f"mount -t tmpfs tmpfs {hide} && test ! -e {hide}/probe"],
                           capture_output=True, timeout=10)
    if probe.returncode != 0:
        return None
    return ["unshare", "--mount", "--map-root-user", "sh", "-c",
            f'mount -t tmpfs tmpfs {hide} && exec "$@"', "sh"]


def _wait_for(pred, timeout_s: float, what: str):
    t0 = time.monotonic()
    while time.monotonic() - t0 < timeout_s:
        value = pred()
        if value:
            return value
        time.sleep(0.1)
    raise AssertionError(f"timed out after {timeout_s} s waiting for {what}")


class Cluster:
    """A scheduler and workers as separate processes, every one ended by its own pid."""

    def __init__(self, root: Path, hide: Path):
        self.root = root
        self.hide = hide
        self.procs: list[subprocess.Popen] = []
        self.file = root / "scheduler.json"
        self.prefix = _namespace_prefix(hide)
        self.procs.append(subprocess.Popen(
            [sys.executable, "-m", "distributed.cli.dask_scheduler", "--host", "127.0.0.1",
             "--port", "0", "--no-dashboard", "--scheduler-file", str(self.file)],
            cwd=root, env=self.env(), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
        _wait_for(lambda: self.file.exists() and self.file.stat().st_size > 0, 30, "the scheduler")
        self.address = json.loads(self.file.read_text())["address"]

    @staticmethod
    def env() -> dict[str, str]:
        # this checkout's sumo_platoon: the scheduler unpickles the tasks and the workers run
        # them, so both need the client's version (as on any cluster)
        return {**os.environ, "PYTHONPATH": str(REPO)}

    def add_worker(self, env: dict[str, str] | None = None) -> subprocess.Popen:
        cwd = self.root / f"worker-cwd-{len(self.procs)}"
        cwd.mkdir()
        cmd = [sys.executable, "-m", "distributed.cli.dask_worker", self.address, "--nthreads",
               "1", "--no-nanny", "--no-dashboard", "--local-directory", str(cwd)]
        env = {**self.env(), **(env or {})}
        log = open(self.root / f"worker-{len(self.procs)}.log", "wb")  # noqa: SIM115
        proc = subprocess.Popen((self.prefix or []) + cmd, cwd=cwd, env=env,
                                stdout=log, stderr=subprocess.STDOUT)
        log.close()
        self.procs.append(proc)
        return proc

    def close(self) -> None:
        for proc in reversed(self.procs):
            if proc.poll() is None:
                proc.kill()
            proc.wait(timeout=10)


@pytest.fixture
def client_dir(tmp_path):
    """The client's folder: a scenario and its network, copied so they can be hidden."""
    d = tmp_path / "client"
    (d / "scenarios").mkdir(parents=True)
    (d / "networks").mkdir()
    shutil.copy(REPO / "scenarios" / "scenario2-hybrid.toml", d / "scenarios")
    shutil.copy(REPO / "networks" / "corridor.net.xml", d / "networks")
    return d


@pytest.fixture
def cluster(tmp_path, client_dir):
    root = tmp_path / "cluster"
    root.mkdir()
    c = Cluster(root, client_dir)
    yield c
    c.close()


def _points(client_dir: Path, backend: str, n_values=(4, 5), duration_s: float = 30.0):
    base = client_dir / "scenarios" / "scenario2-hybrid.toml"
    return [SweepPoint(index=k, base=base, values={"n": n}, backend=backend,
                       overrides={"duration_s": duration_s, "platoon.n": n,
                                  "detectors.positions_m": [800.0], "outputs.engine_log": False})
            for k, n in enumerate(n_values)]


def _sweep_in_thread(points, out: Path, address: str, **kw):
    box: dict = {}

    def target():
        box["outcome"] = run_points(points, out, scheduler=address, **kw)

    thread = threading.Thread(target=target, daemon=True)
    thread.start()
    return thread, box


def test_workers_without_the_client_disk_run_real_sumo_points_and_send_the_results_back(
        cluster, client_dir, tmp_path):
    cluster.add_worker()
    cluster.add_worker()
    out = client_dir / "out"
    points = _points(client_dir, "sumo")
    with distributed.Client(cluster.address, timeout=30) as client:
        client.wait_for_workers(2, timeout=30)
        seen = client.run(os.path.exists, str(points[0].base))
        if cluster.prefix is not None:  # the workers really do not see the client's files
            assert not any(seen.values()), seen
        cwds = client.run(os.getcwd)
        assert all(c != os.getcwd() for c in cwds.values())
        fetch = {points[0].point_id}
        outcome = run_points(points, out, dask_client=client,
                             fetch_runs=lambda p: p.point_id in fetch)
    assert outcome.n_ok == 2, outcome.results["error"].tolist()
    # the client wrote what came back: tables and manifest always, the whole folder when asked
    for p in points:
        run = point_dir(out, p) / "run"
        assert (run / "moe.csv").exists() and (run / "moe_paper.csv").exists()
        manifest = json.loads((run / "manifest.json").read_text())
        assert manifest["status"] == "ok"
        done = json.loads((point_dir(out, p) / "done.json").read_text())
        assert done["pid"] in {w.pid for w in cluster.procs[1:]}
    assert (point_dir(out, points[0]) / "run" / "fcd.parquet").exists()
    assert not (point_dir(out, points[1]) / "run" / "fcd.parquet").exists()
    # the same points run locally give the same table, cell for cell
    local = run_points(points, tmp_path / "local", jobs=2)
    for col in ("DR", "Jmax_mps3", "fuel_L", "Q_vehps", "n_members"):
        np.testing.assert_allclose(outcome.results[col].astype(float),
                                   local.results[col].astype(float), rtol=1e-12, err_msg=col)


def test_a_missing_input_is_reported_with_its_path_and_two_sweeps_of_one_grid_both_run(
        cluster, client_dir):
    cluster.add_worker()
    points = _points(client_dir, "reference")
    with distributed.Client(cluster.address, timeout=30) as client:
        client.wait_for_workers(1, timeout=30)
        first = run_points(points, client_dir / "out-a", dask_client=client)
        second = run_points(points, client_dir / "out-b", dask_client=client)
        assert first.n_ok == 2 and second.n_ok == 2, second.results["error"].tolist()
        np.testing.assert_array_equal(first.results["DR"], second.results["DR"])
        if cluster.prefix is None:
            pytest.skip("no private mount namespace here: the workers see the client's disk")
        # told to read the inputs at the client's paths (a shared disk it does not have)
        shared = run_points(points, client_dir / "out-shared", dask_client=client,
                            ship_inputs=False)
    assert shared.n_ok == 0 and shared.n_failed == 2
    net = str((client_dir / "networks" / "corridor.net.xml").resolve())
    for error in shared.results["error"]:
        assert "input missing on worker" in error and f"network: {net}" in error, error
    failed = json.loads((point_dir(client_dir / "out-shared", points[0]) / "failed.json").read_text())
    assert net in failed["error"]


def test_a_worker_killed_mid_point_has_its_point_rerun_elsewhere(cluster, client_dir):
    points = _points(client_dir, "reference", n_values=(4, 5, 6))
    doomed = cluster.add_worker(env={"SUMO_PLATOON_TEST_STALL": f"{points[0].point_id}:120"})
    t0 = time.monotonic()
    with distributed.Client(cluster.address, timeout=30) as client:
        client.wait_for_workers(1, timeout=30)
        thread, box = _sweep_in_thread(points, client_dir / "out", cluster.address)

        def stalled_on_doomed():
            busy = client.processing()
            return any(points[0].point_id in str(k) for keys in busy.values() for k in keys)

        _wait_for(stalled_on_doomed, 30, "point 0 to start on the doomed worker")
        time.sleep(1.0)  # inside the point: its child process is sleeping in the stall hook
        survivor = cluster.add_worker()
        client.wait_for_workers(2, timeout=30)
        os.kill(doomed.pid, signal.SIGKILL)
        thread.join(DEADLINE_S)
    assert not thread.is_alive(), "the sweep did not finish after the worker was killed"
    outcome = box["outcome"]
    assert outcome.n_ok == 3, outcome.results["error"].tolist()
    done = json.loads((point_dir(client_dir / "out", points[0]) / "done.json").read_text())
    assert done["pid"] == survivor.pid  # re-run by the survivor, not left as the doomed one's
    assert time.monotonic() - t0 < DEADLINE_S + 30
