"""The only door to SUMO: libsumo headless, or TraCI with sumo-gui for ``--gui``.

The engine talks to SUMO through ``SumoAdapter`` and never imports libsumo itself. Every
libsumo/TraCI exception that crosses this door becomes a ``SimulationError`` that says what
the engine was doing, so a fault mid-run ends with a message, not a SWIG traceback.

Sensing reads plain getters in list comprehensions (odometer and speed per vehicle). Under
libsumo that measured faster than ``getAllSubscriptionResults``: subscriptions also make
every ``simulationStep`` dearer, because SUMO fills the results during the step
(docs/engine.md has the numbers). ``sense_method="subscriptions"`` keeps the other way
available for comparison.

Time convention: after the step that SUMO labels t in its outputs (FCD, logs),
``simulation.getTime()`` already returns t + dt. ``time_s`` here returns the label t, the
time at which the state just read is valid.
"""

from __future__ import annotations

import functools
import math
import os
import signal
import sys
from collections import deque
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Literal

import numpy as np

from sumo_platoon.errors import SimulationError

SenseMethod = Literal["getters", "subscriptions"]
SPEED_MODE_NO_CHECKS = 32  # every safety check of SUMO off: the control law owns the speed
LANE_CHANGE_MODE_NONE = 0  # a CAV never leaves its lane
SPEED_MODE_SUMO_DEFAULT = 31
# lane-change state bits (SUMO's LaneChangeAction, traci.constants)
LCA_LEFT, LCA_RIGHT, LCA_STRATEGIC, LCA_UNKNOWN = 2, 4, 8, 1 << 30
_ERROR_NAMES = ("TraCIException", "FatalTraCIError")


@dataclass(frozen=True)
class Collision:
    time_s: float
    collider: str
    victim: str
    kind: str  # SUMO's collision type: "collision", "frontal", "junction", ...
    lane: str
    position_m: float  # lane position of the collider's front
    collider_speed_mps: float
    victim_speed_mps: float

    def key(self) -> tuple:
        return (self.collider, self.victim, self.kind, self.lane, self.position_m,
                self.collider_speed_mps, self.victim_speed_mps)


def _why_sumo_refuses(command: Sequence[str]) -> str:
    """SUMO's own error lines for ``command``: the binary, asked to do nothing (--end 0).

    libsumo writes the reason to stderr (or to a log SUMO had not opened yet) and raises a
    bare "Process Error", so on that path only the binary is asked again for its message.
    """
    import subprocess

    import sumolib

    args = list(command[1:])
    try:
        binary = sumolib.checkBinary("sumo")  # the eclipse-sumo package's, PATH or not
        proc = subprocess.run([binary, *args, "--end", "0"], capture_output=True, text=True,
                              timeout=60)
    except (OSError, subprocess.TimeoutExpired):
        return ""
    return " / ".join(error_messages(proc.stderr + proc.stdout)[:3])


def error_messages(text: str) -> list[str]:
    """SUMO's "Error: ..." messages in ``text``, each with its indented continuation lines."""
    errors: list[str] = []
    for line in text.splitlines():
        if line.startswith("Error"):
            errors.append(line.strip())
        elif errors and line.startswith(" ") and line.strip():
            errors[-1] += " " + line.strip()
    return errors


def sumo_version() -> str:
    import libsumo

    try:
        return str(libsumo.__version__)
    except AttributeError:  # pragma: no cover - older builds
        return "unknown"


# A child process that starts SUMO with the given options, makes one step and closes it:
# the pre-run check. The simulation's end is left as the options say, because a <flow>
# without an end ends at the simulation's (SUMO's CACC platoon test: begin="1", no end, was
# refused as "ends before its begin time" when the check ran with --end begin + one step).
# A child, because libsumo runs one simulation per process and crashes on some load errors
# (measured: a missing variableSpeedSign file ends it with SIGSEGV after SUMO's message).
_ONE_STEP = """
import sys
import libsumo
try:
    libsumo.start(["sumo", *sys.argv[1:]])
    libsumo.simulationStep()
except Exception as exc:
    print(f"Error: {exc}", file=sys.stderr)
    sys.exit(1)
libsumo.close()
"""
# The child is a fork of this process where that is safe (_fork_is_safe): a fresh
# interpreter spent ~0.58 s CPU on each check, 0.54 s of it importing libsumo, which a fork
# inherits (imported here once a process). macOS keeps the fresh interpreter, as CPython's
# multiprocessing does since 3.8 (its system libraries may run threads a fork does not
# carry over), and Windows has no fork.
_FORK_PLATFORM = hasattr(os, "fork") and sys.platform != "darwin"


def sumo_one_step(args: Sequence[str], timeout_s: float, cwd: str | None = None) -> tuple[int, str]:
    """(exit code, SUMO's messages: its stderr, then its stdout) of SUMO started with
    ``args`` and stepped once, in a child process; the options' own end is kept. A
    signal's death is its negative number (-11: SIGSEGV), as subprocess gives it; past
    ``timeout_s`` the child is killed and ``subprocess.TimeoutExpired`` raised."""
    if _fork_is_safe():
        return _one_step_forked(args, timeout_s, cwd)
    return _one_step_fresh(args, timeout_s, cwd)


def _one_step_fresh(args: Sequence[str], timeout_s: float, cwd: str | None) -> tuple[int, str]:
    import subprocess

    proc = subprocess.run([sys.executable, "-c", _ONE_STEP, *args], capture_output=True,
                          text=True, timeout=timeout_s, cwd=cwd)
    return proc.returncode, proc.stderr + proc.stdout


def _fork_is_safe() -> bool:
    """A fork may run the check: the platform has a safe fork and this process runs no
    simulation of its own (the child would inherit it, and libsumo runs one at a time)."""
    if not _FORK_PLATFORM:
        return False
    import libsumo  # paid once a process; the run that follows the check imports it anyway

    try:
        return not libsumo.simulation.isLoaded()
    except Exception:  # pragma: no cover - a build without isLoaded: do not guess
        return False


@functools.cache
def _libc_fflush():
    """C's fflush, to empty stdio's buffers (SUMO's std::cout writes through them) before
    the fork (the child must not write the parent's pending bytes) and before the child's
    os._exit (which flushes nothing); None where ctypes cannot find it."""
    try:
        import ctypes

        flush = ctypes.CDLL(None).fflush
    except (ImportError, OSError, AttributeError):  # pragma: no cover
        return None
    flush.argtypes = [ctypes.c_void_p]
    return flush


def _one_step_forked(args: Sequence[str], timeout_s: float, cwd: str | None) -> tuple[int, str]:
    import subprocess
    import tempfile
    import time
    import warnings

    import libsumo

    flush = _libc_fflush()
    command = ["sumo", *args]
    with tempfile.TemporaryDirectory(prefix="sumo-platoon-step-") as tmp:
        out_path, err_path = os.path.join(tmp, "stdout"), os.path.join(tmp, "stderr")
        # what this process has buffered is written once, by it, not again by the child
        for stream in (sys.stdout, sys.stderr):
            try:
                stream.flush()
            except (AttributeError, OSError, ValueError):
                pass
        if flush is not None:
            flush(None)
        with warnings.catch_warnings():
            # Python 3.12+ warns of a fork in a process with threads (tqdm, numba, Dask):
            # the child below only calls libsumo and os, no lock another thread may hold
            warnings.simplefilter("ignore", DeprecationWarning)
            pid = os.fork()
        if pid == 0:  # pragma: no cover - the child (its coverage is not collected)
            _one_step_child(libsumo, command, out_path, err_path, cwd, flush)
        status = _wait_or_kill(pid, time.monotonic() + timeout_s)
        texts = []
        for path in (err_path, out_path):
            try:
                with open(path, encoding="utf-8", errors="replace") as f:
                    texts.append(f.read())
            except FileNotFoundError:  # killed before it opened them
                texts.append("")
    if status is None:
        raise subprocess.TimeoutExpired(command, timeout_s, output=texts[1], stderr=texts[0])
    return os.waitstatus_to_exitcode(status), texts[0] + texts[1]


def _one_step_child(libsumo, command: list[str], out_path: str, err_path: str,
                    cwd: str | None, flush) -> None:
    """The forked child: SUMO's messages (written by C++ straight to fds 1 and 2) into the
    files, one step, and os._exit, so that none of the parent's atexit handlers, buffers
    or finally blocks runs here. Only libsumo and os: another thread of the parent may
    have held a lock (a stream's, logging's) at the fork, which no one here would release."""
    code = 1
    try:
        # the parent's Python handlers (the engine's, a sweep's) are not this child's: a
        # Ctrl-C or SIGTERM to the group ends it, and the parent reports it
        for number in (signal.SIGINT, signal.SIGTERM):
            signal.signal(number, signal.SIG_DFL)
        # nor is a faulthandler the parent enabled (pytest's): SUMO's crash is the child's
        # exit status, not a Python traceback on the parent's stderr
        faulthandler = sys.modules.get("faulthandler")
        if faulthandler is not None:
            faulthandler.disable()
        for fd, path in ((1, out_path), (2, err_path)):
            os.dup2(os.open(path, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o600), fd)
        if cwd is not None:
            os.chdir(cwd)
        try:
            libsumo.start(command)
            libsumo.simulationStep()
        except Exception as exc:
            os.write(2, f"Error: {exc}\n".encode("utf-8", "replace"))
        else:
            libsumo.close()
            code = 0
    except BaseException:  # a Ctrl-C, a failed dup2: not the parent's business to go on here
        code = 1
    finally:
        if flush is not None:
            flush(None)
        os._exit(code)


def _wait_or_kill(pid: int, deadline: float) -> int | None:
    """The child's wait status, or None after killing it at ``deadline``; the child is
    reaped whatever happens here (a Ctrl-C while waiting kills it too)."""
    import time

    pause = 0.002
    try:
        while True:
            done, status = os.waitpid(pid, os.WNOHANG)
            if done:
                return status
            left = deadline - time.monotonic()
            if left <= 0:
                break
            time.sleep(min(pause, left))
            pause = min(pause * 2, 0.05)
    except BaseException:
        _kill(pid)
        raise
    _kill(pid)
    return None


def _kill(pid: int) -> None:
    try:
        os.kill(pid, signal.SIGKILL)
    except ProcessLookupError:  # pragma: no cover - gone already
        pass
    os.waitpid(pid, 0)


class SumoAdapter:
    """One SUMO simulation. Not reusable: libsumo runs one simulation per process."""

    def __init__(self, gui: bool = False, sense_method: SenseMethod = "getters"):
        if sense_method not in ("getters", "subscriptions"):
            raise ValueError(f"sense_method {sense_method!r}")
        if gui:
            import traci as sumo_module
        else:
            import libsumo as sumo_module
        self._t = sumo_module
        candidates = [getattr(sumo_module, name, None) for name in _ERROR_NAMES]
        exceptions = getattr(sumo_module, "exceptions", None)
        candidates += [getattr(exceptions, name, None) for name in _ERROR_NAMES]
        self._errors: tuple[type[BaseException], ...] = tuple(
            {e for e in candidates if isinstance(e, type)}
        ) or (Exception,)
        self.gui = gui
        self.sense_method = sense_method
        self.step_s = math.nan
        self._running = False
        self._seen_collisions: set[tuple] = set()
        self._subscribed: set[str] = set()
        self._vars = (sumo_module.constants.VAR_DISTANCE, sumo_module.constants.VAR_SPEED)
        # libsumo's public functions are one-line Python wrappers around its SWIG module;
        # calling the SWIG functions directly saves ~20% of the per-vehicle cost
        raw = getattr(sumo_module, "_libsumo", None)
        v = sumo_module.vehicle
        self._get_distance = getattr(raw, "vehicle_getDistance", v.getDistance)
        self._get_speed = getattr(raw, "vehicle_getSpeed", v.getSpeed)
        self._set_speed = getattr(raw, "vehicle_setSpeed", v.setSpeed)
        self._get_leader = getattr(raw, "vehicle_getLeader", v.getLeader)
        self._get_next_tls = getattr(raw, "vehicle_getNextTLS", v.getNextTLS)
        self._get_allowed_speed = getattr(raw, "vehicle_getAllowedSpeed", v.getAllowedSpeed)
        self._get_lane_id = getattr(raw, "vehicle_getLaneID", v.getLaneID)
        sim = sumo_module.simulation
        self._gone_lists = tuple(getattr(raw, f"simulation_{name}", getattr(sim, name)) for name in (
            "getArrivedIDList", "getStartingTeleportIDList", "getParkingStartingVehiclesIDList"))
        self._came_lists = tuple(getattr(raw, f"simulation_{name}", getattr(sim, name)) for name in (
            "getDepartedIDList", "getEndingTeleportIDList", "getParkingEndingVehiclesIDList"))
        self._gone: tuple[tuple[str, ...], tuple[str, ...], tuple[str, ...]] | None = None
        self._get_collisions = getattr(raw, "simulation_getCollisions", sim.getCollisions)
        # libsumo.simulationStep wraps this with TraCI's step listeners, which the engine
        # does not use (TraCI, for the GUI, keeps its own)
        self._simulation_step = getattr(raw, "simulation_step", sumo_module.simulationStep)
        self._get_stop_ending = getattr(raw, "simulation_getStopEndingVehiclesIDList",
                                        sim.getStopEndingVehiclesIDList)
        self._get_stop_starting = getattr(raw, "simulation_getStopStartingVehiclesIDList",
                                          sim.getStopStartingVehiclesIDList)
        self._lane_change_mode_before: dict[str, int] = {}
        self._tau_before: dict[str, float] = {}
        self._speed_factor_before: dict[str, float] = {}
        # each controlled vehicle's speed factor as SUMO holds it now: only take_control
        # and release_control change it, so the once-a-second limits need not read it
        self._speed_factor_now: dict[str, float] = {}

    # -- life cycle ---------------------------------------------------------------------
    def start(self, command: Sequence[str], step_s: float) -> None:
        self.step_s = float(step_s)
        try:
            self._t.start(list(command))
        except Exception as exc:  # libsumo says only "Process Error"; SUMO's words are elsewhere
            raise SimulationError(f"SUMO refused to start: {_why_sumo_refuses(command) or exc}") from exc
        self._running = True
        self._gone = None

    def close(self) -> None:
        """Close SUMO so it flushes its outputs; safe to call twice or after a failed start."""
        if not self._running:
            return
        self._running = False
        try:
            self._t.close()
        except Exception:  # noqa: BLE001 - closing after a fault must not mask the fault
            pass

    @property
    def running(self) -> bool:
        return self._running

    def step(self) -> None:
        try:
            self._simulation_step(0.0)
        except self._errors as exc:
            raise SimulationError(f"SUMO failed in simulationStep at t = {self.time_s():g} s: {exc}") from exc
        finally:
            self._gone = None  # the lists of the step before are gone with it

    def time_s(self) -> float:
        """The label of the state just read (SUMO's getTime() minus one step)."""
        return self._t.simulation.getTime() - self.step_s

    # -- vehicles -----------------------------------------------------------------------
    def vehicle_ids(self) -> tuple[str, ...]:
        return tuple(self._t.vehicle.getIDList())

    def gone_by_kind(self) -> tuple[tuple[str, ...], tuple[str, ...], tuple[str, ...]]:
        """(arrived, started a teleport, parked) in the last step: ``left_and_entered``'s
        first list by kind. Read from SUMO once a step: the incident watch asks after the
        step, the membership's ``left_and_entered`` before the next one."""
        if self._gone is None:
            arrived, teleported, parked = self._gone_lists
            self._gone = tuple(arrived()), tuple(teleported()), tuple(parked())
        return self._gone

    def emergency_decel_mps2(self, vehicle_id: str) -> float:
        """The emergencyDecel of the vehicle's vType (NaN if SUMO no longer has it)."""
        try:
            return float(self._t.vehicle.getEmergencyDecel(vehicle_id))
        except self._errors:
            return float("nan")

    def vehicles_expected(self) -> int:
        """Vehicles in the network or still to depart (0: SUMO's demand is exhausted)."""
        return int(self._t.simulation.getMinExpectedNumber())

    def left_and_entered(self) -> tuple[tuple[str, ...], tuple[str, ...]]:
        """The vehicles that left the network's driving in the last step (arrived, started
        a teleport, parked) and those that entered it (departed, ended a teleport, left a
        parking place): six ID lists, read through the SWIG built-ins (one per step)."""
        arrived, teleported, parked = self.gone_by_kind()
        departed, reappeared, unparked = self._came_lists
        return arrived + teleported + parked, departed() + reappeared() + unparked()

    def take_control(self, vehicle_ids: Sequence[str],
                     lane_change_mode: int = LANE_CHANGE_MODE_NONE,
                     speed_mode: int = SPEED_MODE_NO_CHECKS, tau_s: float | None = None,
                     speed_factor_scale: float = 1.0) -> None:
        """The given speed mode (32: SUMO moves them only as told), lane change mode and,
        if given, the reaction time SUMO's safe speed assumes and a scale of the speed
        factor (the speed limit SUMO then allows them); both restored on release."""
        v = self._t.vehicle
        try:
            for vid in vehicle_ids:
                self._lane_change_mode_before.setdefault(vid, v.getLaneChangeMode(vid))
                v.setSpeedMode(vid, speed_mode)
                v.setLaneChangeMode(vid, lane_change_mode)
                if tau_s is not None:
                    self._tau_before.setdefault(vid, v.getTau(vid))
                    v.setTau(vid, tau_s)
                if speed_factor_scale != 1.0:
                    factor = self._speed_factor_before.setdefault(vid, v.getSpeedFactor(vid))
                    v.setSpeedFactor(vid, factor * speed_factor_scale)
                    self._speed_factor_now.pop(vid, None)
        except self._errors as exc:
            raise SimulationError(f"cannot take control of a vehicle: {exc}") from exc

    def release_control(self, vehicle_ids: Sequence[str]) -> None:
        """Back to SUMO's own model: speed -1, SUMO's safety checks, its lane changes."""
        v = self._t.vehicle
        try:
            for vid in vehicle_ids:
                v.setSpeed(vid, -1.0)
                v.setSpeedMode(vid, SPEED_MODE_SUMO_DEFAULT)
                v.setLaneChangeMode(vid, self._lane_change_mode_before.pop(vid, 1621))
                if vid in self._tau_before:
                    v.setTau(vid, self._tau_before.pop(vid))
                if vid in self._speed_factor_before:
                    v.setSpeedFactor(vid, self._speed_factor_before.pop(vid))
                self._speed_factor_now.pop(vid, None)
        except self._errors as exc:
            raise SimulationError(f"cannot hand a vehicle back to SUMO: {exc}") from exc

    def forget(self, vehicle_id: str) -> None:
        self._lane_change_mode_before.pop(vehicle_id, None)
        self._tau_before.pop(vehicle_id, None)
        self._speed_factor_before.pop(vehicle_id, None)
        self._speed_factor_now.pop(vehicle_id, None)

    def leaders(self, vehicle_ids: Sequence[str], range_m: float) -> list[tuple[str, float]]:
        """SUMO's leader of each vehicle and the gap to it (bumper to bumper minus the
        follower's minGap), ('', -1) when none within ``range_m``."""
        try:
            found = list(map(self._get_leader, vehicle_ids, [range_m] * len(vehicle_ids)))
        except self._errors as exc:
            raise SimulationError(f"getLeader failed at t = {self.time_s():g} s: {exc}") from exc
        if self.gui:  # TraCI's getLeader says None where libsumo says ('', -1)
            found = [f if f is not None else ("", -1.0) for f in found]
        return found

    def vehicle_geometry(self, vehicle_id: str) -> tuple[float, float, float, float]:
        """(length, minGap, accel, decel) of one vehicle, from its vType."""
        v = self._t.vehicle
        try:
            return (float(v.getLength(vehicle_id)), float(v.getMinGap(vehicle_id)),
                    float(v.getAccel(vehicle_id)), float(v.getDecel(vehicle_id)))
        except self._errors as exc:
            raise SimulationError(f"vehicle {vehicle_id!r} cannot be read: {exc}") from exc

    def free_road_speed(self, vehicle_id: str) -> tuple[float, float, float]:
        """(the lane's limit for it where it is now, its speed factor, its vType's
        maxSpeed): on a free road it drives min(limit x factor, maxSpeed).

        SUMO's getAllowedSpeed is already min(limit x factor, maxSpeed) (its vClass's limit,
        a variable speed sign's); divided by the factor it gives the limit back (or maxSpeed /
        factor, which the minimum turns into maxSpeed again). Taken as the limit itself, the
        factor counted twice: a CAV with speedFactor 1.03 cruised at 1.07 x the limit."""
        v = self._t.vehicle
        try:
            factor = float(v.getSpeedFactor(vehicle_id))
            return (float(v.getAllowedSpeed(vehicle_id)) / factor, factor,
                    float(v.getMaxSpeed(vehicle_id)))
        except self._errors as exc:
            raise SimulationError(f"vehicle {vehicle_id!r} cannot be read: {exc}") from exc

    def speed_limits(self, vehicle_ids: Sequence[str]) -> list[float]:
        """The lane's speed limit for each vehicle where it is now (getAllowedSpeed, divided
        by the speed factor as in ``free_road_speed``; the factor read once a vehicle)."""
        factors = self._speed_factor_now
        try:
            missing = [vid for vid in vehicle_ids if vid not in factors]
            factors.update(zip(missing, map(self._t.vehicle.getSpeedFactor, missing),
                               strict=True))
            return [a / factors[vid] for vid, a in zip(
                vehicle_ids, map(self._get_allowed_speed, vehicle_ids), strict=True)]
        except self._errors as exc:
            raise SimulationError(f"getAllowedSpeed failed at t = {self.time_s():g} s: {exc}") from exc

    def allowed_speeds(self, vehicle_ids: Sequence[str]) -> list[float]:
        """SUMO's own speed limit for each vehicle where it is now: the lane's limit (a
        variable speed sign's, its vClass's) x its speedFactor, capped by its maxSpeed."""
        try:
            return list(map(self._get_allowed_speed, vehicle_ids))
        except self._errors as exc:
            raise SimulationError(f"getAllowedSpeed failed at t = {self.time_s():g} s: {exc}") from exc

    def force_lane_change(self, vehicle_id: str, lane_index: int, duration_s: float = 1.0) -> None:
        """Move a vehicle to another lane now, whatever the gaps (a probe's cut-in)."""
        v = self._t.vehicle
        try:
            v.setLaneChangeMode(vehicle_id, 0)
            v.changeLane(vehicle_id, lane_index, duration_s)
        except self._errors as exc:
            raise SimulationError(f"vehicle {vehicle_id!r} cannot change lane: {exc}") from exc

    def vehicle_parameter(self, vehicle_id: str, key: str) -> str:
        return self._t.vehicle.getParameter(vehicle_id, key)

    def lane_position(self, vehicle_id: str) -> tuple[str, float]:
        """(lane id, position of the front bumper on it) of one vehicle."""
        v = self._t.vehicle
        try:
            return v.getLaneID(vehicle_id), v.getLanePosition(vehicle_id)
        except self._errors as exc:
            raise SimulationError(f"vehicle {vehicle_id!r} cannot be read: {exc}") from exc

    def overrule_context(self, vehicle_id: str, range_m: float = 100.0) -> str:
        """What SUMO's safe speed may have answered to, where a vehicle is now: its leader
        and the gap to it, the distance to its lane's end, its next traffic light."""
        v, lane = self._t.vehicle, self._t.lane
        try:
            lane_id, pos = v.getLaneID(vehicle_id), v.getLanePosition(vehicle_id)
            parts = [f"lane {lane_id} ends in {lane.getLength(lane_id) - pos:.1f} m"]
            leader = v.getLeader(vehicle_id, range_m)
            if leader and leader[0]:
                parts.insert(0, f"leader {leader[0]} at {leader[1]:.2f} m")
            lights = v.getNextTLS(vehicle_id)
            if lights:
                parts.append(f"light {lights[0][0]} {lights[0][3]} in {lights[0][2]:.1f} m")
        except self._errors as exc:
            return f"(not readable: {exc})"
        return "; ".join(parts)

    # -- merging ----------------------------------------------------------------------
    def lane_vehicles(self, lane_id: str) -> tuple[str, ...]:
        """The vehicles on a lane now (upstream first)."""
        try:
            return tuple(self._t.lane.getLastStepVehicleIDs(lane_id))
        except self._errors as exc:
            raise SimulationError(f"lane {lane_id!r} cannot be read: {exc}") from exc

    def position_on_lane_m(self, vehicle_id: str) -> float:
        """Where the vehicle's front bumper is on its lane (one call)."""
        return float(self._t.vehicle.getLanePosition(vehicle_id))

    def lane_length_m(self, lane_id: str) -> float:
        return float(self._t.lane.getLength(lane_id))

    def strategic_wish(self, vehicle_id: str) -> int:
        """+1 (left) or -1 (right) where the vehicle's lane-change model wants a strategic
        change it has not made (its lane ends or closes, its route turns), 0 if none."""
        v = self._t.vehicle
        for direction, bit in ((1, LCA_LEFT), (-1, LCA_RIGHT)):
            state = v.getLaneChangeState(vehicle_id, direction)[0]
            if state != LCA_UNKNOWN and state & LCA_STRATEGIC and state & bit:
                return direction
        return 0

    def follower_beside(self, vehicle_id: str, direction: int) -> tuple[str, float] | None:
        """The nearest vehicle behind ``vehicle_id`` on the lane to its left (+1) or right
        (-1), and the gap from that vehicle's front to its rear (negative while they
        overlap; SUMO's distance plus the follower's minGap), or None."""
        v = self._t.vehicle
        found = (v.getLeftFollowers if direction > 0 else v.getRightFollowers)(vehicle_id)
        if not found:
            return None
        fid, dist = min(found, key=lambda f: f[1])
        return fid, float(dist) + float(v.getMinGap(fid))

    def speed_and_length(self, vehicle_id: str) -> tuple[float, float]:
        v = self._t.vehicle
        return float(v.getSpeed(vehicle_id)), float(v.getLength(vehicle_id))

    def lane_ids(self, vehicle_ids: Sequence[str]) -> list[str]:
        """The lane each vehicle is on (one call each)."""
        try:
            return list(map(self._get_lane_id, vehicle_ids))
        except self._errors as exc:
            raise SimulationError(f"getLaneID failed at t = {self.time_s():g} s: {exc}") from exc

    def vehicle_type(self, vehicle_id: str) -> str:
        return self._t.vehicle.getTypeID(vehicle_id)

    # -- stops ----------------------------------------------------------------------------
    def next_stop(self, vehicle_id: str) -> tuple[str, float, float] | None:
        """(edge, end position, start position in m) of the vehicle's next stop on its
        route, or None (a bus stop's stretch; a plain stop's is SUMO's few cm)."""
        try:
            stops = self._t.vehicle.getStops(vehicle_id, 1)
            if not stops:
                return None
            return (self._t.lane.getEdgeID(stops[0].lane), float(stops[0].endPos),
                    float(stops[0].startPos))
        except self._errors as exc:
            raise SimulationError(f"vehicle {vehicle_id!r}: its stops cannot be read: {exc}") from exc

    def driving_distance_m(self, vehicle_id: str, edge_id: str, position_m: float) -> float | None:
        """Distance along the vehicle's route to ``position_m`` on ``edge_id``; None if the
        route does not reach it (SUMO's INVALID_DOUBLE_VALUE)."""
        try:
            d = float(self._t.vehicle.getDrivingDistance(vehicle_id, edge_id, position_m))
        except self._errors as exc:
            raise SimulationError(f"vehicle {vehicle_id!r}: no driving distance: {exc}") from exc
        return None if d < -1e9 else d

    def next_lights(self, vehicle_ids: Sequence[str]) -> list[tuple]:
        """Each vehicle's traffic lights ahead: ((tls, link, distance m, state), ...)."""
        try:
            return list(map(self._get_next_tls, vehicle_ids))
        except self._errors as exc:
            raise SimulationError(f"getNextTLS failed at t = {self.time_s():g} s: {exc}") from exc

    def stop_starting_ids(self) -> tuple[str, ...]:
        """The vehicles that reached a stop in the last step."""
        return self._get_stop_starting()

    def stop_ending_ids(self) -> tuple[str, ...]:
        """The vehicles whose stop ended in the last step."""
        return self._get_stop_ending()

    def vehicle_length_m(self, vehicle_id: str) -> float:
        return float(self._t.vehicle.getLength(vehicle_id))

    def action_step_s(self, vehicle_id: str) -> float:
        """How often SUMO lets the vehicle change its speed (a vType's actionStepLength)."""
        return float(self._t.vehicle.getActionStepLength(vehicle_id))

    def subscribe(self, vehicle_ids: Sequence[str]) -> None:
        if self.sense_method != "subscriptions":
            return
        for vid in vehicle_ids:
            if vid not in self._subscribed:
                self._t.vehicle.subscribe(vid, self._vars)
                self._subscribed.add(vid)

    def sense(self, vehicle_ids: Sequence[str], odometer_m: np.ndarray, speed_mps: np.ndarray) -> None:
        """Fill ``odometer_m`` (distance driven since departure) and ``speed_mps`` in place."""
        try:
            if self.sense_method == "getters":
                odometer_m[:] = list(map(self._get_distance, vehicle_ids))
                speed_mps[:] = list(map(self._get_speed, vehicle_ids))
            else:
                res = self._t.vehicle.getAllSubscriptionResults()
                dist, spd = self._vars
                odometer_m[:] = [res[vid][dist] for vid in vehicle_ids]
                speed_mps[:] = [res[vid][spd] for vid in vehicle_ids]
        except KeyError as exc:
            raise SimulationError(f"vehicle {exc.args[0]!r} vanished from SUMO at t = {self.time_s():g} s") from exc
        except self._errors as exc:
            raise SimulationError(f"reading the vehicles at t = {self.time_s():g} s failed: {exc}") from exc

    def set_speeds(self, vehicle_ids: Sequence[str], speed_mps: np.ndarray | list[float]) -> None:
        """One setSpeed per vehicle (SUMO has no batch setter); applies in the next step."""
        if len(vehicle_ids) != len(speed_mps):
            raise ValueError("one speed per vehicle")
        if isinstance(speed_mps, np.ndarray):
            speed_mps = speed_mps.tolist()
        try:
            deque(map(self._set_speed, vehicle_ids, speed_mps), maxlen=0)
        except self._errors as exc:
            raise SimulationError(f"setSpeed failed at t = {self.time_s():g} s: {exc}") from exc

    # -- collisions ---------------------------------------------------------------------
    def new_collisions(self) -> list[Collision]:
        """Collisions SUMO detected in the step just done.

        ``simulation.getCollisions()`` keeps returning the last collisions in the steps
        after them (SUMO 1.28, ``--collision.action warn``), so each is reported once,
        at the first step it shows up.
        """
        collisions = self._get_collisions()
        if not collisions:  # the usual step: one call, no clock read
            return []
        found = []
        t = self.time_s()
        for c in collisions:
            col = Collision(t, c.collider, c.victim, c.type, c.lane, float(c.pos),
                            float(c.colliderSpeed), float(c.victimSpeed))
            if col.key() not in self._seen_collisions:
                self._seen_collisions.add(col.key())
                found.append(col)
        return found

    # -- colours (sumo-gui: sumo/gui_colours.py) ------------------------------------------
    def get_color(self, vehicle_id: str) -> tuple[int, int, int, int] | None:
        """The vehicle's colour (r, g, b, a in 0..255), None if SUMO no longer has it."""
        try:
            return tuple(int(c) for c in self._t.vehicle.getColor(vehicle_id))
        except self._errors:
            return None

    def get_type_color(self, vehicle_id: str) -> tuple[int, int, int, int] | None:
        """The colour of the vehicle's vType, None if SUMO no longer has the vehicle."""
        try:
            vtype = self._t.vehicle.getTypeID(vehicle_id)
            return tuple(int(c) for c in self._t.vehicletype.getColor(vtype))
        except self._errors:
            return None

    def set_color(self, vehicle_id: str, rgba: Sequence[int]) -> bool:
        """Paint the vehicle; False if SUMO no longer has it (it arrived in the last step)."""
        try:
            self._t.vehicle.setColor(vehicle_id, tuple(int(c) for c in rgba))
        except self._errors:
            return False
        return True

    def gui_view(self, track: str | None = None, zoom: float | None = None) -> None:
        """sumo-gui's view (``--gui`` only) following vehicle ``track``, at ``zoom`` %."""
        gui = self._t.gui
        try:
            if track is not None:
                gui.trackVehicle("View #0", track)
            if zoom is not None:
                gui.setZoom("View #0", zoom)
        except self._errors as exc:
            raise SimulationError(f"sumo-gui view: {exc}") from exc

    def gui_screenshot(self, path: str, width: int = -1, height: int = -1) -> None:
        """sumo-gui's view saved to ``path`` when it next draws (``--gui`` only; -1: the
        window's size)."""
        try:
            self._t.gui.screenshot("View #0", path, width, height)
        except self._errors as exc:
            raise SimulationError(f"sumo-gui screenshot failed: {exc}") from exc
