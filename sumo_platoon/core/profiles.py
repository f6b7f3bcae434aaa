"""Speed profiles of the exogenous leader (vehicle 0), as functions of time.

Each profile gives the speed at any time (vectorised) and the acceleration it implies,
right-continuous: at a corner of the speed, ``accel_mps2(t)`` is the slope the leader is
about to drive (what it knows of itself at t and can broadcast, the "communicated
acceleration" of the ``paper`` conventions, docs/measures.md). A profile that would drive the speed negative within the run is
refused with ``ProfileError`` (``check``), since SUMO cannot drive backwards on a lane.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, fields
from pathlib import Path
from types import UnionType
from typing import Any, Literal, Union, get_args, get_origin, get_type_hints

import numpy as np

from sumo_platoon import limits
from sumo_platoon.errors import ProfileError


class _Profile:
    name = "profile"

    def speed_mps(self, t_s: np.ndarray) -> np.ndarray:  # pragma: no cover - abstract
        raise NotImplementedError

    @property
    def initial_speed_mps(self) -> float:
        return float(self.speed_mps(np.array([0.0]))[0])

    def accel_mps2(self, t_s: np.ndarray, step_s: float = 1e-6) -> np.ndarray:
        """Right-continuous acceleration: by default a forward difference over ``step_s``
        (exact for piecewise-linear speed, corners included); profiles with a closed form
        override it."""
        t = np.asarray(t_s, dtype=float)
        return (self.speed_mps(t + step_s) - self.speed_mps(t)) / step_s

    def check(self, duration_s: float, step_s: float) -> None:
        t = np.arange(0.0, duration_s + step_s / 2, step_s)
        v = self.speed_mps(t)
        if not np.all(np.isfinite(v)):
            raise ProfileError(f"profile {self.name!r} gives a non-finite speed")
        if np.any(v < 0):
            k = int(np.argmax(v < 0))
            raise ProfileError(
                f"profile {self.name!r} drives the speed negative: {v[k]:.3f} m/s at t = {t[k]:g} s"
            )
        if np.any(v > limits.MAX_LEADER_SPEED_MPS):
            k = int(np.argmax(v > limits.MAX_LEADER_SPEED_MPS))
            raise ProfileError(
                f"profile {self.name!r} drives the leader to {v[k]:.3f} m/s at t = {t[k]:g} s "
                f"(peak {float(v.max()):.1f} m/s), above limits.MAX_LEADER_SPEED_MPS = "
                f"{limits.MAX_LEADER_SPEED_MPS:g} m/s: the CAVs' vType maxSpeed, where SUMO "
                f"caps every follower, so the platoon could not follow"
            )

    def describe(self) -> dict[str, Any]:
        out: dict[str, Any] = {"name": self.name}
        for f in fields(self):  # type: ignore[arg-type]
            value = getattr(self, f.name)
            out[f.name] = str(value) if isinstance(value, Path) else value
        return out


def _positive(name: str, value: float, owner: str, allow_zero: bool = False) -> None:
    ok = math.isfinite(value) and (value >= 0 if allow_zero else value > 0)
    if not ok:
        bound = ">= 0" if allow_zero else "> 0"
        raise ProfileError(f"{owner}.{name} = {value!r}: must be finite and {bound}")


@dataclass(frozen=True)
class ConstantSpeed(_Profile):
    speed: float = 30.0  # m/s
    name = "constant"

    def __post_init__(self) -> None:
        _positive("speed", self.speed, "constant", allow_zero=True)

    def speed_mps(self, t_s):
        return np.full(np.shape(t_s), float(self.speed))

    def accel_mps2(self, t_s, step_s: float = 1e-6):  # noqa: ARG002 - closed form
        return np.zeros(np.shape(t_s))


@dataclass(frozen=True)
class Sinusoid(_Profile):
    """Acceleration A sin(w (t - start)) from ``start_s`` on; speed v0 + A/w (1 - cos)."""

    amplitude_mps2: float = 0.5
    angular_frequency_rad_s: float = 0.5
    initial_speed: float = 25.0  # m/s
    start_s: float = 0.0
    name = "sinusoid"

    def __post_init__(self) -> None:
        _positive("amplitude_mps2", self.amplitude_mps2, "sinusoid", allow_zero=True)
        _positive("angular_frequency_rad_s", self.angular_frequency_rad_s, "sinusoid")
        _positive("initial_speed", self.initial_speed, "sinusoid", allow_zero=True)
        _positive("start_s", self.start_s, "sinusoid", allow_zero=True)

    def speed_mps(self, t_s):
        tau = np.maximum(np.asarray(t_s, dtype=float) - self.start_s, 0.0)
        w = self.angular_frequency_rad_s
        return self.initial_speed + self.amplitude_mps2 / w * (1.0 - np.cos(w * tau))

    def accel_mps2(self, t_s, step_s: float = 1e-6):  # noqa: ARG002 - closed form
        t = np.asarray(t_s, dtype=float)
        tau = t - self.start_s
        a = self.amplitude_mps2 * np.sin(self.angular_frequency_rad_s * tau)
        return np.where(tau >= 0, a, 0.0)


@dataclass(frozen=True)
class PeriodicFluctuation(_Profile):
    """Scenario 1: periodic acceleration and deceleration of +/- amplitude for a duration.

    The paper gives the amplitude (2.3 m/s^2) and the duration (80 s) only; the period, the
    initial speed, the start and the waveform are parameters. The default starts with a
    deceleration (``first = "decelerate"``), so that the speed dips below the cruise speed
    and comes back, and the duration is a whole number of periods, so the leader ends at
    its initial speed.
    """

    amplitude_mps2: float = 2.3
    period_s: float = 10.0
    duration_s: float = 80.0
    initial_speed: float = 30.0  # m/s
    start_s: float = 10.0
    waveform: Literal["sine", "square"] = "sine"
    first: Literal["decelerate", "accelerate"] = "decelerate"
    name = "scenario1"

    def __post_init__(self) -> None:
        for attr in ("amplitude_mps2", "period_s", "duration_s"):
            _positive(attr, getattr(self, attr), "scenario1")
        _positive("initial_speed", self.initial_speed, "scenario1", allow_zero=True)
        _positive("start_s", self.start_s, "scenario1", allow_zero=True)
        if self.waveform not in ("sine", "square"):
            raise ProfileError(f"scenario1.waveform = {self.waveform!r}: must be 'sine' or 'square'")
        if self.first not in ("decelerate", "accelerate"):
            raise ProfileError(
                f"scenario1.first = {self.first!r}: must be 'decelerate' or 'accelerate'"
            )

    def speed_mps(self, t_s):
        t = np.asarray(t_s, dtype=float)
        tau = np.clip(t - self.start_s, 0.0, self.duration_s)
        sign = -1.0 if self.first == "decelerate" else 1.0
        amp, period = self.amplitude_mps2, self.period_s
        if self.waveform == "sine":
            w = 2 * math.pi / period
            dv = amp / w * (1.0 - np.cos(w * tau))
        else:  # triangle speed: +amp for half a period, -amp for the other half
            phase = np.mod(tau, period)
            half = period / 2
            dv = np.where(phase < half, amp * phase, amp * (period - phase))
        return self.initial_speed + sign * dv

    def accel_mps2(self, t_s, step_s: float = 1e-6):  # noqa: ARG002 - closed form
        t = np.asarray(t_s, dtype=float)
        tau = t - self.start_s
        inside = (tau >= 0) & (tau < self.duration_s)
        sign = -1.0 if self.first == "decelerate" else 1.0
        if self.waveform == "sine":
            a = self.amplitude_mps2 * np.sin(2 * math.pi / self.period_s * tau)
        else:
            a = np.where(np.mod(tau, self.period_s) < self.period_s / 2,
                         self.amplitude_mps2, -self.amplitude_mps2)
        return np.where(inside, sign * a, 0.0)


@dataclass(frozen=True)
class LargeDecelAccel(_Profile):
    """Scenario 2, as the paper states it: cruise, brake, hold, accelerate back, cruise."""

    cruise_speed: float = 30.0  # m/s
    low_speed: float = 10.0  # m/s
    cruise_s: float = 30.0
    braking_mps2: float = 2.5  # magnitude of the deceleration
    hold_s: float = 30.0
    recovery_mps2: float = 2.5
    name = "scenario2"

    def __post_init__(self) -> None:
        for attr in ("cruise_speed", "cruise_s", "braking_mps2", "hold_s", "recovery_mps2"):
            _positive(attr, getattr(self, attr), "scenario2")
        _positive("low_speed", self.low_speed, "scenario2", allow_zero=True)
        if self.low_speed > self.cruise_speed:
            raise ProfileError(
                f"scenario2.low_speed = {self.low_speed!r}: must not exceed cruise_speed "
                f"{self.cruise_speed!r}"
            )

    def speed_mps(self, t_s):
        t = np.asarray(t_s, dtype=float)
        drop = self.cruise_speed - self.low_speed
        t1 = self.cruise_s
        t2 = t1 + drop / self.braking_mps2
        t3 = t2 + self.hold_s
        t4 = t3 + drop / self.recovery_mps2
        return np.interp(
            t, [t1, t2, t3, t4], [self.cruise_speed, self.low_speed, self.low_speed, self.cruise_speed]
        )

    def accel_mps2(self, t_s, step_s: float = 1e-6):  # noqa: ARG002 - closed form
        t = np.asarray(t_s, dtype=float)
        drop = self.cruise_speed - self.low_speed
        t1 = self.cruise_s
        t2 = t1 + drop / self.braking_mps2
        t3 = t2 + self.hold_s
        t4 = t3 + drop / self.recovery_mps2
        if drop == 0:
            return np.zeros(t.shape)
        return np.select([(t >= t1) & (t < t2), (t >= t3) & (t < t4)],
                         [-self.braking_mps2, self.recovery_mps2], 0.0)


@dataclass(frozen=True)
class CsvProfile(_Profile):
    """A user's CSV of time and speed (or acceleration): ``time_s`` and ``speed_mps`` or
    ``accel_mps2`` columns. Speed is interpolated linearly; an acceleration column is
    integrated (trapezoid) from ``initial_speed``. Before the first row the first speed
    holds, after the last row the last."""

    path: Path = Path("profile.csv")
    initial_speed: float | None = None  # m/s; needed with an accel_mps2 column
    name = "csv"

    def __post_init__(self) -> None:
        object.__setattr__(self, "path", Path(self.path))
        times, speeds = _read_profile_csv(self.path, self.initial_speed)
        object.__setattr__(self, "_times", times)
        object.__setattr__(self, "_speeds", speeds)

    def speed_mps(self, t_s):
        return np.interp(np.asarray(t_s, dtype=float), self._times, self._speeds)  # type: ignore[attr-defined]


def _read_profile_csv(path: Path, initial_speed: float | None) -> tuple[np.ndarray, np.ndarray]:
    # bounded before anything is parsed: /dev/zero or a file of a gigabyte is refused after
    # MAX_PROFILE_CSV_BYTES + 1 bytes, a 200 kB field by the csv module's field limit
    try:
        data = limits.read_bounded(path, limits.MAX_PROFILE_CSV_BYTES, "MAX_PROFILE_CSV_BYTES")
    except OSError as exc:
        raise ProfileError(f"{path}: cannot read the profile CSV ({exc.strerror})") from exc
    except limits.LimitError as exc:
        raise ProfileError(f"{exc}: not read as a leader profile") from None
    columns, rows = limits.csv_rows(data, path, lambda _key, message: ProfileError(message))
    if "time_s" not in columns or not ({"speed_mps", "accel_mps2"} & set(columns)):
        raise ProfileError(
            f"{path}: a profile CSV needs a 'time_s' column and a 'speed_mps' or 'accel_mps2' "
            f"column; found {columns}"
        )
    value_column = "speed_mps" if "speed_mps" in columns else "accel_mps2"
    if len(rows) < 2:
        raise ProfileError(f"{path}: a profile CSV needs at least two rows")
    times = np.empty(len(rows))
    values = np.empty(len(rows))
    for line, row in enumerate(rows, start=2):
        for column, target in (("time_s", times), (value_column, values)):
            try:
                target[line - 2] = float(row[column])
            except (TypeError, ValueError):
                raise ProfileError(
                    f"{path}, line {line}, column {column}: {row[column]!r} is not a number"
                ) from None
            if not math.isfinite(target[line - 2]):
                raise ProfileError(f"{path}, line {line}, column {column}: must be finite")
    if np.any(np.diff(times) <= 0):
        line = int(np.argmax(np.diff(times) <= 0)) + 3
        raise ProfileError(f"{path}, line {line}, column time_s: times must increase strictly")
    if value_column == "speed_mps":
        speeds = values
    else:
        if initial_speed is None:
            raise ProfileError(f"{path}: an accel_mps2 profile needs leader.profile.initial_speed")
        steps = np.diff(times) * 0.5 * (values[1:] + values[:-1])
        speeds = initial_speed + np.concatenate([[0.0], np.cumsum(steps)])
    if np.any(speeds < 0):
        k = int(np.argmax(speeds < 0))
        raise ProfileError(
            f"{path}, line {k + 2}: the profile drives the speed negative ({speeds[k]:.3f} m/s "
            f"at t = {times[k]:g} s)"
        )
    return times, speeds


PROFILES: dict[str, Callable[..., _Profile]] = {
    "constant": ConstantSpeed,
    "sinusoid": Sinusoid,
    "scenario1": PeriodicFluctuation,
    "scenario2": LargeDecelAccel,
    "csv": CsvProfile,
}

Profile = _Profile


_TYPE_WORDS = {float: "a real number", int: "a whole number", str: "text", Path: "a file path",
               type(None): "none"}


def _accepts(kind: Any, value: Any) -> bool:
    if kind is Any:
        return True
    if get_origin(kind) is Literal:
        return value in get_args(kind)
    if get_origin(kind) in (Union, UnionType):
        return any(_accepts(k, value) for k in get_args(kind))
    if kind is float:  # an int is a real number here; True is not
        return isinstance(value, int | float) and not isinstance(value, bool)
    if kind is int:
        return isinstance(value, int) and not isinstance(value, bool)
    if kind is Path:
        return isinstance(value, str | Path)
    return isinstance(value, kind) if isinstance(kind, type) else True


def _describe(kind: Any) -> str:
    if get_origin(kind) is Literal:
        return "one of " + ", ".join(repr(a) for a in get_args(kind))
    if get_origin(kind) in (Union, UnionType):
        return " or ".join(_describe(k) for k in get_args(kind))
    return _TYPE_WORDS.get(kind, getattr(kind, "__name__", str(kind)))


def _check_parameter_type(name: str, factory: type, key: str, value: Any) -> None:
    """Before the profile is built: its own checks would otherwise fail on a text with a
    TypeError that names neither the parameter nor the value."""
    kind = get_type_hints(factory).get(key, Any)
    if not _accepts(kind, value):
        raise ProfileError(
            f"profile {name!r}: parameter {key} = {value!r} must be {_describe(kind)}, "
            f"not {type(value).__name__}")


def profile_from_dict(spec: dict[str, Any], base_dir: Path | None = None) -> _Profile:
    """Build a profile from ``{"name": ..., <parameters>}``; a relative CSV path is taken
    from ``base_dir``."""
    if not isinstance(spec, dict) or "name" not in spec:
        raise ProfileError(f"a profile needs a 'name', one of {', '.join(PROFILES)}")
    params = dict(spec)
    name = params.pop("name")
    if name not in PROFILES:
        raise ProfileError(f"unknown profile {name!r}; known profiles: {', '.join(PROFILES)}")
    factory = PROFILES[name]
    known = {f.name for f in fields(factory)}  # type: ignore[arg-type]
    unknown = sorted(set(params) - known)
    if unknown:
        raise ProfileError(
            f"profile {name!r} has no parameter {unknown[0]!r}; its parameters: "
            f"{', '.join(sorted(known))}"
        )
    for key, value in params.items():
        _check_parameter_type(name, factory, key, value)
    if name == "csv" and "path" in params:
        path = Path(params["path"])
        params["path"] = path if path.is_absolute() or base_dir is None else base_dir / path
    try:
        return factory(**params)
    except TypeError as exc:
        raise ProfileError(f"profile {name!r}: {exc}") from exc
