"""The pre-run check's child (sumo/adapter.py, ``sumo_one_step``): SUMO started with the
options and stepped once in a process of its own, forked from this one where that is safe,
a fresh interpreter (the fallback: macOS, Windows, a process running a simulation) else.

Both paths must give the same (exit code, messages) on SUMO's refusals, its crash
(a variableSpeedSign whose file is missing: SIGSEGV after SUMO's message), and a timeout;
the fork must not run the parent's atexit handlers or write its buffered output again.
"""

from __future__ import annotations

import shutil
import subprocess
import threading
import time
from dataclasses import replace
from pathlib import Path

import pytest
from conftest import NETWORKS, REPO, run_python

from sumo_platoon.scenario.model import OutputSpec, Scenario
from sumo_platoon.sumo import adapter
from sumo_platoon.sumo.options import dry_check_config, sumo_dry_check

DATA = REPO / "tests" / "data"


@pytest.fixture(params=["fork", "fresh"])
def path(request, monkeypatch) -> str:
    """A test on both paths (``fork``: the fork path only; a fresh interpreter costs about
    0.5 s CPU a check), each made sure of: the fork path may not start a fresh
    interpreter, the fresh one may not fork."""
    if request.param == "fork":
        assert adapter._fork_is_safe()  # Linux, no simulation in this process

        def no_fresh(*args, **kwargs):
            raise AssertionError("the fork path started a fresh interpreter")
        monkeypatch.setattr(adapter, "_one_step_fresh", no_fresh)
    else:
        monkeypatch.setattr(adapter, "_FORK_PLATFORM", False)

        def no_fork(*args, **kwargs):
            raise AssertionError("the fresh path forked")
        monkeypatch.setattr(adapter, "_one_step_forked", no_fork)
    return request.param


@pytest.fixture()
def fork(monkeypatch) -> str:
    assert adapter._fork_is_safe()

    def no_fresh(*args, **kwargs):
        raise AssertionError("the fork path started a fresh interpreter")
    monkeypatch.setattr(adapter, "_one_step_fresh", no_fresh)
    return "fork"


@pytest.fixture()
def folders(tmp_path) -> dict[str, Path]:
    """The shipped test configurations, the net by absolute path: as given, with a route
    that does not exist, and with the variable speed sign's file missing."""
    out = {}
    for name, source, cfg in (("opts", "sumocfg_options", "user.sumocfg"),
                              ("vss", "vss_file", "vss.sumocfg")):
        folder = tmp_path / name
        shutil.copytree(DATA / source, folder)
        text = (folder / cfg).read_text().replace("../../../networks", str(NETWORKS))
        (folder / cfg).write_text(text)
        out[name] = folder / cfg
    bad = tmp_path / "badroute"
    shutil.copytree(tmp_path / "opts", bad)
    rou = bad / "user.rou.xml"
    rou.write_text(rou.read_text().replace('route="routeRight"', 'route="nowhere"'))
    out["badroute"] = bad / "user.sumocfg"
    missing = tmp_path / "vss_missing"
    shutil.copytree(tmp_path / "vss", missing)
    shutil.rmtree(missing / "defs")
    out["vss_missing"] = missing / "vss.sumocfg"
    return out


def test_sumo_accepts_a_good_configuration(fork, folders, tmp_path):
    code, text = adapter.sumo_one_step(["-c", str(folders["opts"]), "--no-warnings", "true",
                                        "--fcd-output", str(tmp_path / "x.xml")], 60)
    assert (code, text) == (0, "")
    assert (tmp_path / "x.xml").is_file()  # SUMO ran and closed its output
    # what SUMO writes to its stdout comes after its stderr
    code, text = adapter.sumo_one_step(["-c", str(folders["opts"]), "--verbose", "true",
                                        "--collision.action", "explode"], 60)
    assert code == 0 and text.startswith("Error: Invalid collision.action 'explode'.\n")
    assert f"Loading net-file from '{NETWORKS / 'short.net.xml'}' ... done" in text


def test_an_error_sumo_reports_and_goes_on_from(path, folders):
    code, text = adapter.sumo_one_step(["-c", str(folders["opts"]), "--no-warnings", "true",
                                        "--collision.action", "explode"], 60)
    assert (code, text) == (0, "Error: Invalid collision.action 'explode'.\n")


def test_a_load_error_exits_1_with_sumos_message(path, folders):
    code, text = adapter.sumo_one_step(["-c", str(folders["badroute"]), "--no-warnings", "true"], 60)
    assert (code, text) == (1, "Error: The route 'nowhere' for flow 'f' is not known.\n")


def test_bad_options_give_every_line_of_sumos_message_and_the_cwd_is_the_childs(fork, tmp_path):
    (tmp_path / "here.net.xml").write_text("")
    code, text = adapter.sumo_one_step(["-n", "here.net.xml"], 60, cwd=str(tmp_path))
    assert code == 1 and "here.net.xml" in text and "not accessible" not in text  # found in cwd
    code, text = adapter.sumo_one_step(["--no-such-option", "1"], 60)
    assert (code, text) == (1, "Error: On processing option '--no-such-option':\n"
                            " No option with the name 'no-such-option' exists.\n"
                            "Error: The parameter '1' is not allowed in this context.\n"
                            " Switch or parameter name expected.\n"
                            "Error: Could not parse commandline options.\n")


def test_sumos_crash_is_a_signal_death_with_its_message(path, folders):
    # SUMO prints its message, then libsumo ends the process with SIGSEGV
    cfg = folders["vss_missing"]
    code, text = adapter.sumo_one_step(["-c", str(cfg), "--no-warnings", "true"], 60,
                                       cwd=str(cfg.parent))
    assert code == -11
    assert text == f"Error: Cannot read file '{cfg.parent / 'defs/vss.def.xml'}'!\nError: Process Error\n"


def test_the_dry_check_keeps_sumos_lines(fork, folders):
    cfg = folders["opts"]
    scenario = Scenario(name="u", source=cfg, network=NETWORKS / "short.net.xml", sumocfg=cfg,
                        duration_s=20.0, outputs=OutputSpec(fcd=False))
    assert sumo_dry_check(scenario) is None
    message = sumo_dry_check(replace(scenario, sumo_args=("--collision.action", "explode")))
    assert message == "Error: Invalid collision.action 'explode'."
    # SUMO's crash: the callers keep SUMO's line and drop the bare "Process Error"
    message = dry_check_config(folders["vss_missing"])
    assert message is not None and message.startswith("Error: Cannot read file '")
    assert message.endswith("defs/vss.def.xml'!") and "Process Error" not in message
    assert dry_check_config(folders["vss"]) is None  # the file there: accepted


def test_a_check_past_its_timeout_is_killed_and_said(path, folders, monkeypatch):
    if path == "fork":
        import libsumo

        # the fork inherits this process's libsumo, patched: its one step never ends
        monkeypatch.setattr(libsumo, "simulationStep", lambda: time.sleep(60))
    else:
        monkeypatch.setattr(adapter, "_ONE_STEP", "import time; time.sleep(60)")
    started = time.monotonic()
    with pytest.raises(subprocess.TimeoutExpired) as err:
        adapter.sumo_one_step(["-c", str(folders["opts"])], 1.0)
    assert 1.0 <= time.monotonic() - started < 10
    assert err.value.timeout == 1.0
    started = time.monotonic()
    message = dry_check_config(folders["opts"], timeout_s=0.5)
    assert 0.5 <= time.monotonic() - started < 10
    assert message.startswith("could not run sumo to check the options: Command '")
    assert message.endswith("' timed out after 0.5 seconds")


def test_the_fork_runs_no_atexit_handler_and_writes_no_buffered_output_twice(tmp_path):
    # in a process of its own (forked from conftest's server): its stdout is a file, so
    # Python's and C's buffers hold what was printed until a flush; its atexit handlers run
    # once, when it calls them at its end (run_python's process leaves with os._exit)
    ran = tmp_path / "atexit.txt"
    snippet = f"""
import atexit, ctypes
from sumo_platoon.sumo import adapter
atexit.register(lambda: open({str(ran)!r}, "a").write("atexit ran\\n"))
libc = ctypes.CDLL(None)
stdout = ctypes.c_void_p.in_dll(libc, "stdout")
# C's stdout fully buffered, in a buffer of its own (PYTHONUNBUFFERED made it unbuffered)
buffer = ctypes.create_string_buffer(4096)
libc.setvbuf.argtypes = [ctypes.c_void_p, ctypes.c_char_p, ctypes.c_int, ctypes.c_size_t]
libc.setvbuf(stdout, buffer, 0, 4096)  # 0: _IOFBF
libc.fputs.argtypes = [ctypes.c_char_p, ctypes.c_void_p]
print("python line", end="")
libc.fputs(b"C line|", stdout)
code, text = adapter.sumo_one_step(["--no-such-option", "1"], 60)
assert adapter._fork_is_safe()
print("|", code, "C line" in text or "python line" in text)
atexit._run_exitfuncs()
"""
    proc = run_python(snippet)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout == "python lineC line|| 1 False\n"
    assert ran.read_text() == "atexit ran\n"


def test_a_process_running_a_simulation_checks_in_a_fresh_interpreter():
    snippet = f"""
import libsumo
from sumo_platoon.sumo import adapter
assert adapter._fork_is_safe()
libsumo.start(["sumo", "-n", {str(NETWORKS / "short.net.xml")!r}, "--end", "5"])
assert not adapter._fork_is_safe()
calls = []
fresh = adapter._one_step_fresh
adapter._one_step_fresh = lambda *a: calls.append(a) or fresh(*a)
code, text = adapter.sumo_one_step(["--no-such-option", "1"], 60)
libsumo.simulationStep()  # this process's own simulation goes on
print(code, len(calls), libsumo.simulation.getTime())
libsumo.close()
assert adapter._fork_is_safe()
"""
    proc = run_python(snippet)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout == "1 1 1.0\n"


def test_a_thread_writing_all_the_time_does_not_hold_up_the_forked_child(folders):
    # the child touches no Python stream: a lock a writing thread held at the fork is not
    # waited for (the check used to print to sys.stderr in its own interpreter)
    stop = threading.Event()

    def chatter():
        import sys

        while not stop.is_set():
            sys.stderr.write(".")
    thread = threading.Thread(target=chatter, daemon=True)
    thread.start()
    try:
        results = [adapter.sumo_one_step(["-c", str(folders["badroute"])], 20) for _ in range(5)]
    finally:
        stop.set()
        thread.join()
    assert results == [(1, "Error: The route 'nowhere' for flow 'f' is not known.\n")] * 5


def test_the_fork_is_refused_off_a_fork_platform_and_where_libsumo_cannot_tell(monkeypatch):
    import libsumo

    assert adapter._fork_is_safe() is True
    monkeypatch.setattr(adapter, "_FORK_PLATFORM", False)
    assert adapter._fork_is_safe() is False  # macOS, Windows: the fresh interpreter
    monkeypatch.setattr(adapter, "_FORK_PLATFORM", True)

    def unknown():
        raise RuntimeError("a build without isLoaded")
    monkeypatch.setattr(libsumo.simulation, "isLoaded", unknown)
    assert adapter._fork_is_safe() is False  # do not guess


def test_the_messages_are_sumos_stderr_then_its_stdout(path):
    code, text = adapter.sumo_one_step(["-n", str(NETWORKS / "short.net.xml"), "-r",
                                        "no-such.rou.xml", "--verbose"], 60)
    assert code == 1
    error = "Error: The route file 'no-such.rou.xml' is not accessible.\n"
    assert text.startswith(error) and text.count(error) == 1  # stderr, once
    assert text[len(error):].startswith("Loading net-file from ")  # then stdout, once
    assert text.count("Loading net-file from ") == 1


def test_a_child_that_cannot_open_its_message_files_exits_with_1(tmp_path):
    import os

    import libsumo

    missing = tmp_path / "no-such-folder"
    pid = os.fork()
    if pid == 0:  # the child: os._exit whatever happens
        adapter._one_step_child(libsumo, ["sumo"], str(missing / "out"), str(missing / "err"),
                                None, None)
    _, status = os.waitpid(pid, 0)
    assert os.waitstatus_to_exitcode(status) == 1  # not 0 (a pass), not another code


def test_a_child_past_its_deadline_is_killed_and_reaped():
    import os

    pid = os.fork()
    if pid == 0:  # a child that would take 30 s
        try:
            time.sleep(30.0)
        finally:
            os._exit(0)
    t0 = time.monotonic()
    assert adapter._wait_or_kill(pid, t0 + 0.3) is None
    assert 0.3 <= time.monotonic() - t0 < 5.0
    with pytest.raises(ChildProcessError):  # reaped: no zombie left behind
        os.waitpid(pid, os.WNOHANG)


def test_a_timed_out_fork_gives_what_sumo_wrote_as_the_errors_output_and_stderr(
        fork, monkeypatch):
    import os

    import libsumo

    def start(command):  # SUMO writing to both streams, then never ending its step
        os.write(1, b"on stdout\n")
        os.write(2, b"on stderr\n")
        time.sleep(60)
    monkeypatch.setattr(libsumo, "start", start)
    with pytest.raises(subprocess.TimeoutExpired) as err:
        adapter.sumo_one_step(["--end", "1"], 1.0)
    assert err.value.output == "on stdout\n"
    assert err.value.stderr == "on stderr\n"
