"""Every size a user can type, bounded before anything is allocated (docs/robustness.md).

Each limit is a named constant; each check raises the caller's error type with the key, the
value and the limit, so ``platoon.n = 10**23`` or ``--duration 1e12`` is one line on stderr
instead of a machine that swaps. The numbers are far above any study the project runs (the
paper's platoons have 5-10 members, its runs 120 s at 0.1 s, the benchmark 5,000 CAVs) and
far below what exhausts a workstation; docs/robustness.md says why each is where it is.

Only the standard library and ``errors`` here: the scenario loader, the CLI and the
readers of CSV, TOML and JSON files all import it, and it imports none of them.
"""

from __future__ import annotations

import csv
import io
import json
import math
import tomllib
from collections.abc import Callable
from pathlib import Path
from typing import Any

from sumo_platoon.errors import SumoPlatoonError

# --- sizes of a simulation -------------------------------------------------------------------
# Steps of one run (duration_s / step_s): 10^7 is 11.6 days at 0.1 s. The profile check and
# the integrator allocate arrays of this length.
MAX_STEPS = 10_000_000
# Controlled vehicles of one platoon (n) and of a whole scenario (every n, plus vehicle 0 of
# each platoon that has one). The benchmark's largest corridor is 500 platoons of 10.
MAX_PLATOON_SIZE = 20_000
MAX_VEHICLES = 20_000
MAX_PLATOONS = 5_000
# r of a CTG platoon: the topology holds a (vehicles x r) table of predecessors.
MAX_PREDECESSORS = 100
# The reference integrator (simulate, backend "reference") keeps every vehicle at every step
# in memory: measured 167 B per vehicle-step at its peak (100 vehicles x 12,001 steps: 200 MB,
# 3.0 s), so 10^7 vehicle-steps is ~1.7 GB and ~25 s.
MAX_REFERENCE_VEHICLE_STEPS = 10_000_000
# The stability report: vehicles x frequency points. Measured at 2,001 points: n = 1,000 in
# 17 s and 150 MB, n = 3,000 in 49 s and 400 MB; 4*10^6 cells is n ~ 2,000 (~35 s).
MAX_STABILITY_CELLS = 4_000_000
MAX_FREQUENCY_POINTS = 1_000_000
# Points of one sweep (the Cartesian product is counted before it is built).
MAX_SWEEP_POINTS = 100_000
# The fastest leader a profile may drive: the CAV vTypes' maxSpeed (sumo/outputs_setup.py
# CAV_MAX_SPEED_MPS, 60 m/s = 216 km/h). SUMO caps every CAV there, so a faster leader would
# leave the platoon behind while the laws believe it follows; far above any road's limit.
MAX_LEADER_SPEED_MPS = 60.0
# A step of more than 10 s is not a time-continuous control law any more.
MAX_STEP_S = 10.0

# --- sizes of what is read ---------------------------------------------------------------------
# A scenario or sweep file (TOML) and a JSON file the tool wrote (manifest, done.json).
MAX_TEXT_FILE_BYTES = 16 * 2**20
MAX_JSON_FILE_BYTES = 64 * 2**20
# A leader profile CSV: 64 MiB is ~3 million rows of "time_s,speed_mps" (a day at 30 ms).
MAX_PROFILE_CSV_BYTES = 64 * 2**20
# One CSV field: a number never needs more than a few dozen characters.
MAX_CSV_FIELD_CHARS = 1_000
# Arrays and tables inside one another (TOML, JSON): the scenario schema needs 3.
MAX_NESTING_DEPTH = 32
# Digits of an integer: 15 digits is every integer a double holds exactly; beyond, a size
# is a typo (and Python refuses to print one of more than 4,300 digits).
MAX_INTEGER_DIGITS = 15
# A --set value or one string of a scenario.
MAX_TEXT_CHARS = 100_000
# Items of one array or table of a TOML or JSON document (a grid's values, sumo_args...).
MAX_ARRAY_ITEMS = 100_000
# Detector positions of one scenario: each is an E1 and an instantInductionLoop in SUMO.
MAX_DETECTORS = 1_000
# a follower's catch-up allowance above its own limit x speedFactor (simpla's is 1.1)
MAX_CATCH_UP_SPEED_FACTOR = 2.0
# SUMO's --seed is a C int: `sumo --seed 2147483648` says "not a valid integer"
MAX_SEED = 2**31 - 1
# SUMO's --precision (decimal places of positions and speeds): SUMO takes more, but a
# double holds 15-17 significant digits, so past 12 places a 1,000 m position prints noise
MAX_OUTPUT_PRECISION = 12

# --- magnitudes of what enters the laws' matrices and sizes their buffers ----------------------
# A gain (k_s, k_v, k_a, q1, q3, q4, lambda; the link's gap rates): it enters the transfer
# functions and the laws' affine maps, where 1e308 overflowed (ValueError "not affine",
# LinAlgError). 10^6 is far above any tuned gain (the paper's are below 1: an unstable
# platoon of k_s = 10^6 is still a study) and far from overflow with states of 10^5 m.
MAX_GAIN = 1e6
# A time constant or delay (the actuation lag phi, time gaps, sensor, communication and
# compensation delays, the link's latency, beacon, timeout, recovery and blend): each is
# step counts (``int(x / step)``: OverflowError at 1e308) and buffer lengths, and phi and h
# enter matrices. An hour is far above any physical one (phi ~ 0.5 s, h ~ 1.4 s).
MAX_TIME_CONSTANT_S = 3_600.0
# A length (vehicle length, standstill and safety gaps, the link's range): 10 km.
MAX_LENGTH_M = 10_000.0
# The state history holds every vehicle for the longest delayed look-up (n * g plus the
# link's timeout) and the link ring every link for its latency: vehicle-steps held, ~48 B
# each in the history (3 quantities, written twice). 2 * 10^7 is ~1 GB; a compensation
# delay of 10^5 s asked for 17 GiB, a latency of 10^5 s for 5.7 GiB.
MAX_HISTORY_CELLS = 20_000_000

LIMITS = {name: value for name, value in dict(globals()).items()
          if name.startswith("MAX_") and isinstance(value, int | float)}


class LimitError(SumoPlatoonError, ValueError):
    """A size past its limit, where the caller passed no error type of its own (``fail``)."""


Fail = Callable[[str | None, str], Exception]


def _default_fail(key: str | None, message: str) -> Exception:
    return LimitError(f"{key}: {message}" if key else message)


def integer_digits(value: int) -> int:
    """Decimal digits of ``value`` without turning it into text (which Python refuses
    beyond 4,300 digits)."""
    bits = abs(value).bit_length()
    if bits <= 64:
        return len(str(abs(value)))
    digits = int(bits * math.log10(2)) + 1  # exact or one too many
    if bits < 100_000 and abs(value) < 10 ** (digits - 1):
        digits -= 1
    return digits


def show(value: Any) -> str:
    """``repr(value)`` for a message, short even for a huge integer or text."""
    if isinstance(value, int) and not isinstance(value, bool) and integer_digits(value) > 30:
        return f"an integer of {integer_digits(value):,} digits"
    if isinstance(value, str) and len(value) > 60:
        return f"a text of {len(value):,} characters"
    if isinstance(value, list | dict) and len(value) > 20:
        return f"an {'array' if isinstance(value, list) else 'table'} of {len(value):,} items"
    try:
        text = repr(value)
    except (ValueError, RecursionError):
        return f"a {type(value).__name__}"
    return text if len(text) <= 200 else text[:200] + "..."


def _digits_text(value: int) -> str:
    text = show(value)
    return text if "digits" in text else f"{text} ({integer_digits(value)} digits)"


def check_integer(key: str | None, value: int, fail: Fail = _default_fail) -> int:
    if integer_digits(value) > MAX_INTEGER_DIGITS:
        raise fail(key, f"got {_digits_text(value)}, more than MAX_INTEGER_DIGITS = "
                   f"{MAX_INTEGER_DIGITS} digits (a size that large is a typo)")
    return value


def check_at_most(key: str | None, value: float, limit: float, name: str,
                  fail: Fail = _default_fail, what: str = "", why: str = "") -> None:
    """``value <= limit``; the message names the key, the value and the limit's constant."""
    if value > limit:
        said = f" {what}" if what else ""
        reason = f": {why}" if why else ""
        raise fail(key, f"got {_number(value)}{said}; expected at most {_number(limit)} "
                   f"(limits.{name}){reason}")


def _number(value: float) -> str:
    if isinstance(value, int) and not isinstance(value, bool):
        return show(value) if integer_digits(value) > 30 else f"{value:,}"
    return f"{value:,.0f}" if float(value).is_integer() and abs(value) < 1e15 else f"{value:g}"


def check_steps(duration_s: float, step_s: float, *, duration_key: str = "duration_s",
                step_key: str = "step_s", fail: Fail = _default_fail) -> int:
    """The number of steps of a run, refused before any array of that length exists."""
    for key, value in ((step_key, step_s), (duration_key, duration_s)):
        if isinstance(value, bool) or not isinstance(value, int | float):
            raise fail(key, f"got {show(value)}, expected a number")
        if not math.isfinite(value) or value <= 0:
            raise fail(key, f"got {value!r}, expected a finite number > 0")
    check_at_most(step_key, step_s, MAX_STEP_S, "MAX_STEP_S", fail)
    if duration_s < step_s:
        raise fail(duration_key, f"got {duration_s:g} s, shorter than one step ({step_s:g} s)")
    steps = duration_s / step_s
    if steps > MAX_STEPS:
        raise fail(duration_key, f"got {duration_s:g} s, {steps:.4g} steps of {step_s:g} s; "
                   f"expected at most {MAX_STEPS:,} steps (limits.MAX_STEPS)")
    return int(round(steps))


def check_reference_size(vehicles: int, steps: int, fail: Fail = _default_fail,
                         key: str | None = "duration_s") -> None:
    """The reference integrator's frame, vehicles x (steps + 1) rows, before it is made."""
    cells = vehicles * (steps + 1)
    if cells > MAX_REFERENCE_VEHICLE_STEPS:
        raise fail(key, f"{vehicles:,} vehicles x {steps + 1:,} steps = {cells:,} vehicle-steps "
                   f"for the reference integrator, which holds them all in memory (~167 B "
                   f"each); expected at most {MAX_REFERENCE_VEHICLE_STEPS:,} "
                   f"(limits.MAX_REFERENCE_VEHICLE_STEPS): shorten the run or the platoons")


def check_tree(tree: Any, where: str | None, fail: Fail = _default_fail, *,
               digits: bool = True) -> None:
    """A parsed TOML or JSON document: nesting depth (containers inside one another, the
    document itself counted), integer digits and text lengths, walked without recursion
    (the document may be deeper than Python's stack). ``where`` None: ``fail`` gets the
    dotted path as its key; else ``where`` (a file) and the path in the message.
    ``digits=False`` leaves integers to the key that reads them: a sweep file's huge value
    fails its own point, not the whole sweep."""
    def refuse(path: str, message: str) -> Exception:
        if where is None:
            return fail(path or None, message)
        return fail(where, f"{path}: {message}" if path else message)

    stack: list[tuple[Any, str, int]] = [(tree, "", 1)]
    while stack:
        node, path, depth = stack.pop()
        if isinstance(node, dict | list):
            if depth > MAX_NESTING_DEPTH:
                raise refuse("", f"{path or 'the document'}: arrays or tables nested more "
                             f"than MAX_NESTING_DEPTH = {MAX_NESTING_DEPTH} deep")
            if len(node) > MAX_ARRAY_ITEMS:
                raise refuse(path, f"{len(node):,} items in one array or table; expected at "
                             f"most {MAX_ARRAY_ITEMS:,} (limits.MAX_ARRAY_ITEMS)")
            if isinstance(node, dict):
                stack.extend((v, f"{path}.{k}" if path else str(k), depth + 1)
                             for k, v in node.items())
            else:
                stack.extend((v, f"{path}[{i}]", depth + 1) for i, v in enumerate(node))
        elif digits and isinstance(node, int) and not isinstance(node, bool):
            if integer_digits(node) > MAX_INTEGER_DIGITS:
                raise refuse(path, f"got {_digits_text(node)}, more than MAX_INTEGER_DIGITS = "
                             f"{MAX_INTEGER_DIGITS} digits")
        elif isinstance(node, str) and len(node) > MAX_TEXT_CHARS:
            raise refuse(path, f"a text of {len(node):,} characters, above MAX_TEXT_CHARS = "
                         f"{MAX_TEXT_CHARS:,}")


def read_bounded(path: Path, limit: int, name: str) -> bytes:
    """At most ``limit`` bytes of ``path``, read in one bounded call so that /dev/zero or a
    file of a gigabyte is refused after reading ``limit`` + 1 bytes, not loaded. OSError
    passes through for the caller to word; too large raises LimitError."""
    with open(path, "rb") as handle:
        data = handle.read(limit + 1)
    if len(data) > limit:
        raise LimitError(f"{path}: larger than {name} = {limit:,} bytes ({limit / 2**20:g} MiB)")
    return data


def unreadable(exc: ValueError) -> str:
    """What a parser's ValueError means to the user (not Python's own advice)."""
    if "integer string conversion" in str(exc):
        return "an integer of more than 4,300 digits, which Python cannot read"
    return f"not a usable value ({exc})"


def parse_toml_text(text: str, where: str | None, fail: Fail = _default_fail, *,
                    digits: bool = True) -> dict:
    """``tomllib.loads`` with its RecursionError and ValueError (an integer beyond
    Python's 4,300-digit limit) turned into ``fail``, then ``check_tree``."""
    try:
        tree = tomllib.loads(text)
    except RecursionError:
        raise fail(where, f"arrays or tables nested too deep to parse (the limit is "
                   f"MAX_NESTING_DEPTH = {MAX_NESTING_DEPTH})") from None
    except tomllib.TOMLDecodeError:
        raise
    except ValueError as exc:  # int("9" * 5000)
        raise fail(where, f"{unreadable(exc)} (the limit is MAX_INTEGER_DIGITS = "
                   f"{MAX_INTEGER_DIGITS})") from None
    check_tree(tree, where, fail, digits=digits)
    return tree


def parse_json_text(text: str, where: str | None, fail: Fail = _default_fail) -> Any:
    """``json.loads`` bounded like ``parse_toml_text``; JSONDecodeError passes through."""
    try:
        tree = json.loads(text)
    except RecursionError:
        raise fail(where, f"arrays or objects nested too deep to parse (the limit is "
                   f"MAX_NESTING_DEPTH = {MAX_NESTING_DEPTH})") from None
    except json.JSONDecodeError:
        raise
    except ValueError as exc:
        raise fail(where, f"{unreadable(exc)} (the limit is MAX_INTEGER_DIGITS = "
                   f"{MAX_INTEGER_DIGITS})") from None
    check_tree(tree, where, fail)
    return tree


def read_json_file(path: Path, fail: Fail = _default_fail) -> Any:
    """A JSON file the tool wrote, bounded in size, depth and digits. OSError and
    JSONDecodeError pass through (the caller words them in its own terms)."""
    try:
        data = read_bounded(path, MAX_JSON_FILE_BYTES, "MAX_JSON_FILE_BYTES")
    except LimitError as exc:
        raise fail(None, str(exc)) from None
    return parse_json_text(data.decode("utf-8"), str(path), fail)


def csv_rows(data: bytes, path: Path, fail: Fail = _default_fail) -> tuple[list[str], list[dict]]:
    """The header and rows of a CSV already read with ``read_bounded``; a field longer than
    MAX_CSV_FIELD_CHARS, a NUL byte or text that is not UTF-8 is refused with its line."""
    if b"\0" in data:
        line = data[: data.index(b"\0")].count(b"\n") + 1
        raise fail(None, f"{path}, line {line}: a NUL byte; not a text CSV")
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise fail(None, f"{path}: not UTF-8 text ({exc.reason})") from None
    reader = csv.DictReader(io.StringIO(text, newline=""))
    previous = csv.field_size_limit(MAX_CSV_FIELD_CHARS)
    try:
        columns = list(reader.fieldnames or [])
        rows = list(reader)
    except csv.Error as exc:
        line = reader.line_num + 1  # the line being read when it failed
        if "field larger than field limit" in str(exc):
            raise fail(None, f"{path}, line {line}: a field longer than MAX_CSV_FIELD_CHARS = "
                       f"{MAX_CSV_FIELD_CHARS:,} characters") from None
        raise fail(None, f"{path}, line {line}: not a valid CSV ({exc})") from None
    finally:
        csv.field_size_limit(previous)
    return columns, rows


def bound_of(name: str) -> str | None:
    """The ``MAX_*`` constant that bounds a parameter named ``name`` (a field of the params
    dataclasses or of ``CommParams``), by what its name says it is; None: unbounded here."""
    if name in ("k_s", "k_v", "k_a", "q1", "q3", "q4", "lam") or name.endswith("_rate"):
        return "MAX_GAIN"
    if name.endswith("_s"):
        return "MAX_TIME_CONSTANT_S"
    if name.endswith("_m"):
        return "MAX_LENGTH_M"
    # accelerations and jerks size nothing and enter no matrix: a jerk of 10^6 is the tests'
    # "a step change" (finite is enough)
    return None


def check_bounded(owner: str, name: str, value: Any) -> str | None:
    """None if ``value`` is within its ``bound_of(name)`` (in magnitude), else the reason."""
    limit = bound_of(name)
    if limit is None or isinstance(value, bool) or not isinstance(value, int | float):
        return None
    if not math.isfinite(value) or abs(value) <= LIMITS[limit]:
        return None
    return (f"{owner}.{name} = {value!r}: expected |{name}| <= {_number(LIMITS[limit])} "
            f"(limits.{limit})")


def check_history(vehicles: int, steps: int, key: str | None, fail: Fail = _default_fail,
                  what: str = "the state history", unit: str = "vehicles") -> None:
    """Vehicles (or links) x steps a delay buffer holds, before it is allocated."""
    cells = int(vehicles) * int(steps)
    if cells > MAX_HISTORY_CELLS:
        raise fail(key, f"{what} would hold {vehicles:,} {unit} x {steps:,} steps = {cells:,} "
                   f"cells in memory; expected at most {MAX_HISTORY_CELLS:,} "
                   f"(limits.MAX_HISTORY_CELLS): a shorter delay or a longer step")
