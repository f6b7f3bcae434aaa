"""The checks both scenario readers share, driven by ``scenario/schema.py``.

``Checker.value`` checks one value against its schema ``Key`` (type, bounds, choices), so a
key's rules are declared once, in the schema, and the TOML loader (``scenario/loader.py``)
and the user-sumocfg reader (``scenario/sumocfg.py``) both walk them; the platoon, the
``[comm]`` table and the delay buffers are checked here for both. Every refusal is a
``ScenarioError`` naming the file, the key path and the reason.
"""

from __future__ import annotations

import dataclasses
import math
import re
from collections.abc import Iterable, Iterator, Mapping
from dataclasses import dataclass
from typing import Any

from sumo_platoon import limits
from sumo_platoon.comm.params import COMM_KEYS, CommParams, comm_params_from_dict
from sumo_platoon.errors import ParameterError, ScenarioError
from sumo_platoon.params import PlatoonParams
from sumo_platoon.presets import PRESETS
from sumo_platoon.scenario.model import OutputSpec, PlatoonSpec
from sumo_platoon.scenario.schema import (
    KEY_OF_PLATOON_FIELD,
    ONLY_IN,
    PLATOON_FIELD_OF_KEY,
    PLATOON_SCHEMA,
    PLATOON_TABLES,
    READERS,
    SCHEMA,
    Key,
    did_you_mean,
)


def _unquote_hint(value: Any) -> str:
    if isinstance(value, str):
        try:
            float(value)
        except ValueError:
            return ""
        return " (write the number without quotes)"
    return ""


def type_name(value: Any) -> str:
    return {bool: "boolean", int: "integer", float: "number", str: "string", dict: "table",
            list: "array"}.get(type(value), type(value).__name__)


class Checker:
    """Type and range checks that raise ScenarioError with the file and the key path."""

    def __init__(self, file: str | None):
        self.file = file

    def fail(self, key: str | None, message: str) -> ScenarioError:
        return ScenarioError(message, file=self.file, key=key)

    def value(self, key: str, spec: Key, value: Any) -> Any:
        """``value`` checked against its schema leaf ``spec``: its type, its minimum, its
        ``maximum`` where the key checks it (``spec.bound``), its choices. An array's
        items are checked one by one (``key[k]``); it comes back as a list."""
        if spec.nullable and value is None:
            return None
        if spec.type == "bool":
            return self.boolean(key, value)
        if spec.type == "str":
            return self.string(key, value, spec.choices or None)
        own_limit = spec.limit if spec.bound == "value" else None
        if spec.type == "int":
            checked: Any = self.integer(key, value, minimum=spec.minimum, maximum=own_limit)
        elif spec.type == "float":
            checked = self.number(key, value, minimum=spec.minimum, strict=spec.strict,
                                  maximum=own_limit)
        else:
            return [item for _key, item in self.items(key, spec, value)]
        if spec.bound == "size":
            limits.check_at_most(key, checked, spec.limit, spec.maximum, self.fail,
                                 what=spec.what, why=spec.why)
        return checked

    def items(self, key: str, spec: Key, value: Any) -> Iterator[tuple[str, Any]]:
        """``(key[k], item)`` of an array key, the array and its length checked first and
        each item as it is reached (so a caller's own check of item k comes before item
        k + 1's type)."""
        items = self.array(key, value)
        if spec.maximum is not None:  # an array's limit is its length (schema.Key)
            limits.check_at_most(key, len(items), spec.limit, spec.maximum, self.fail,
                                 what=spec.what, why=spec.why)
        item = Key(spec.type.removeprefix("list[").removesuffix("]"), minimum=spec.minimum,
                   strict=spec.strict)
        for k, v in enumerate(items):
            yield f"{key}[{k}]", self.value(f"{key}[{k}]", item, v)

    def field(self, table: Mapping[str, Any], name: str, schema: Mapping[str, Any],
              prefix: str = "") -> Any:
        """``table[name]`` checked against ``schema[name]``; its schema default if absent."""
        spec = schema[name]
        if name not in table:
            return spec.default
        return self.value(f"{prefix}.{name}" if prefix else name, spec, table[name])

    def keys(self, key: str, table: Any, schema: Mapping[str, Any]) -> None:
        where = f"in [{key}]" if key else "at the top level"
        if not isinstance(table, dict):
            raise self.fail(key, f"got {limits.show(table)} ({type_name(table)}), expected a table")
        for k in table:
            if k not in schema:
                raise self.fail(
                    f"{key}.{k}" if key else k,
                    f"unknown key {k!r} {where}{did_you_mean(k, schema)} "
                    f"(known keys: {', '.join(schema)})",
                )

    def number(self, key: str, value: Any, *, minimum: float | None = None,
               strict: bool = False, maximum: float | None = None) -> float:
        if isinstance(value, bool) or not isinstance(value, int | float):
            raise self.fail(key, f"got {limits.show(value)} ({type_name(value)}), expected a "
                            f"number{_unquote_hint(value)}")
        if isinstance(value, int):  # before float(), which overflows past 308 digits
            limits.check_integer(key, value, self.fail)
        if not math.isfinite(value):
            raise self.fail(key, f"got {value!r}, expected a finite number")
        if minimum is not None and (value <= minimum if strict else value < minimum):
            raise self.fail(key, f"got {value!r}, expected a number {'>' if strict else '>='} {minimum:g}")
        if maximum is not None and value > maximum:
            raise self.fail(key, f"got {value!r}, expected a number <= {maximum:g}")
        return float(value)

    def integer(self, key: str, value: Any, *, minimum: float | None = None,
                maximum: float | None = None) -> int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise self.fail(key, f"got {limits.show(value)} ({type_name(value)}), expected a "
                            f"whole number{_unquote_hint(value)}")
        limits.check_integer(key, value, self.fail)
        if minimum is not None and value < minimum:
            raise self.fail(key, f"got {value!r}, expected a whole number >= {minimum}")
        if maximum is not None and value > maximum:
            raise self.fail(key, f"got {value!r}, expected a whole number <= {maximum}")
        return value

    def boolean(self, key: str, value: Any) -> bool:
        if not isinstance(value, bool):
            raise self.fail(key, f"got {value!r} ({type_name(value)}), expected true or false")
        return value

    def string(self, key: str, value: Any, choices: Iterable[str] | None = None) -> str:
        if not isinstance(value, str):
            raise self.fail(key, f"got {value!r} ({type_name(value)}), expected a string")
        if choices is not None:
            choices = list(choices)
            if value not in choices:
                raise self.fail(
                    key, f"got {value!r}, expected one of {', '.join(choices)}"
                    f"{did_you_mean(value, choices)}"
                )
        elif not value:
            raise self.fail(key, "got an empty string, expected a non-empty string")
        return value

    def array(self, key: str, value: Any) -> list:
        if not isinstance(value, list):
            raise self.fail(key, f"got {value!r} ({type_name(value)}), expected an array")
        return value


def _params(ck: Checker, key: str, table: Any, base: Any, schema: Mapping[str, Key]) -> Any:
    """A params dataclass: ``base`` with the table's numbers replaced, ParameterError
    rewrapped (the dataclass bounds its own fields: their keys are ``bound = "owner"``)."""
    ck.keys(key, table, schema)
    values = {k: ck.value(f"{key}.{k}", schema[k], v) for k, v in table.items()}
    try:
        return dataclasses.replace(base, **values)
    except ParameterError as exc:
        raise _rewrap(ck, key, exc) from exc


_PARAM_ERROR_RE = re.compile(r"^\w+\.(\w+) = ")


def _rewrap(ck: Checker, key: str, exc: ParameterError) -> ScenarioError:
    """A params dataclass's ParameterError (``CSGains.q3 = ...``) as a ScenarioError naming
    the key: ``key`` is the table whose replace raised it (``platoon[1].cs``, or the
    platoon for PlatoonParams' own fields, whose TOML names may differ: size is n)."""
    match = _PARAM_ERROR_RE.match(str(exc))
    if match:
        key = f"{key}.{KEY_OF_PLATOON_FIELD.get(match.group(1), match.group(1))}"
    return ck.fail(key, str(exc))


@dataclass(frozen=True)
class StepSource:
    """Where a run's step comes from, for the message at a step the laws cannot use:
    ``where`` follows the step's value, ``fix`` says how to choose another (``{step}``
    is the step suggested)."""

    where: str = ""
    fix: str = "--set step_s={step}, or step_s = {step} in the scenario file"


SCENARIO_STEP = StepSource()
# the steps a message suggests, largest first: the first that divides g and is no longer
# than the run's step
_SUGGESTED_STEPS_S = (0.1, 0.05, 0.02, 0.01)


def suggested_step_s(delay_s: float, step_s: float) -> float:
    """The largest of 0.1, 0.05, 0.02, 0.01 s (else the delay itself) that is at most
    ``step_s`` and makes ``delay_s`` a whole number of steps."""
    for s in _SUGGESTED_STEPS_S:
        ratio = delay_s / s
        if s <= step_s + 1e-12 and abs(ratio - round(ratio)) <= 1e-9 * max(1.0, ratio):
            return s
    return delay_s


# the platoon keys that are PlatoonParams fields of their own (system and preset choose the
# base; the sub-tables are params dataclasses)
_PLATOON_SCALARS = ("n", "r", "follower_time_gap_s", "cs_leader", "exogenous_acceleration_known")


def platoon_spec(ck: Checker, key: str, table: Any, step_s: float, interpolate: bool,
                 step_source: StepSource = SCENARIO_STEP) -> PlatoonSpec:
    """One ``[[platoon]]`` table (or a sumocfg vType's ``platoon.*`` params) as a
    PlatoonSpec: a preset or a system, the schema's keys over it, the delays on the step."""
    ck.keys(key, table, PLATOON_SCHEMA)
    preset_name = table.get("preset")
    base = None
    if preset_name is not None:
        preset_name = ck.value(f"{key}.preset", PLATOON_SCHEMA["preset"], preset_name)
        base = PRESETS[preset_name]
    system = table.get("system")
    if system is None and base is None:
        raise ck.fail(key, "a platoon needs a system (hybrid, ctg, cs) or a preset")
    if system is not None:
        system = ck.value(f"{key}.system", PLATOON_SCHEMA["system"], system)
        if base is not None and base.system != system:
            raise ck.fail(
                f"{key}.system",
                f"got {system!r}, but preset {preset_name!r} is a {base.system!r} platoon "
                f"(set system to {base.system!r} or drop it, or choose another preset)",
            )
    if base is None:
        base = PlatoonParams(system=system)  # type: ignore[arg-type]
    changes: dict[str, Any] = {
        sub: _params(ck, f"{key}.{sub}", table[sub], getattr(base, sub), PLATOON_SCHEMA[sub])
        for sub in PLATOON_TABLES if sub in table
    }
    for name in _PLATOON_SCALARS:
        if name in table:
            changes[PLATOON_FIELD_OF_KEY.get(name, name)] = ck.value(
                f"{key}.{name}", PLATOON_SCHEMA[name], table[name])
    try:
        params = dataclasses.replace(base, system=system or base.system, **changes)
    except ParameterError as exc:
        raise _rewrap(ck, key, exc) from exc
    _check_delay_steps(ck, key, params, step_s, interpolate, table, step_source)
    return PlatoonSpec(params=params, preset=preset_name)


def _check_delay_steps(ck: Checker, key: str, params: PlatoonParams, step_s: float,
                       interpolate: bool, table: dict,
                       step_source: StepSource = SCENARIO_STEP) -> None:
    # Every delayed look-up of the compensating laws is at g or sigma_i = (i-1) g, so g is
    # the one delay that must fall on the state history's grid.
    g_s = params.delays.g_s
    steps = g_s / step_s
    if interpolate or abs(steps - round(steps)) <= 1e-9 * max(1.0, steps):
        return
    given = "compensation_delay_s" in table.get("delays", {})
    how = "" if given else (
        f" (g defaults to max(sensor, communication, per-hop delay) = {g_s:g} s)")
    fix = step_source.fix.format(step=f"{suggested_step_s(g_s, step_s):g}")
    raise ck.fail(
        f"{key}.delays.compensation_delay_s",
        f"the compensation delay g = {g_s:g} s is {steps:.4g} steps of {step_s:g} s"
        f"{step_source.where}{how}; the laws look up delayed states on the step grid, so g "
        f"must be a whole number of steps: run at a step that divides it ({fix}), set "
        f"compensation_delay_s to a multiple of the step, or interpolate_delays = true",
    )


_COMM_ERROR_RE = re.compile(r"CommParams\.(\w+) = ")


def comm_from_table(ck: Checker, table: Any, step_s: float,
                    step_source: StepSource = SCENARIO_STEP) -> CommParams | None:
    """The ``[comm]`` table as ``CommParams`` (None without one), checked against the step.

    A table that gives ``loss_probability`` but no ``loss_model`` means independent loss
    (so ``--set comm.loss_probability=0.1`` alone turns it on). The link model's own errors
    (``comm_params_from_dict``, ``CommParams.steps``) come back as ScenarioErrors naming
    ``comm.<key>``: CommParams bounds its fields itself (the schema's ``bound = "owner"``),
    the seed, which it takes as it is, is checked here."""
    if table is None:
        return None
    ck.keys("comm", table, SCHEMA["comm"])
    table = dict(table)
    if "loss_model" not in table and table.get("loss_probability", 0) not in (0, 0.0, "none"):
        table["loss_model"] = "bernoulli"
    ck.field(table, "seed", SCHEMA["comm"], "comm")
    try:
        params = comm_params_from_dict(table)
        params.steps(step_s)
    except ParameterError as exc:
        match = _COMM_ERROR_RE.search(str(exc))
        key = f"comm.{match.group(1)}" if match and match.group(1) in COMM_KEYS else "comm"
        message = str(exc).removeprefix("[comm]: ")
        if key == "comm.beacon_period_s" and "whole number" in message:  # between two steps
            step = suggested_step_s(float(table["beacon_period_s"]), step_s)
            message += (f"; the run's step is {step_s:g} s{step_source.where}: run at a step "
                        f"that divides it ({step_source.fix.format(step=f'{step:g}')})")
        raise ck.fail(key, message) from exc
    return params


FLEET_START_CAPACITY = 64  # core/fleet.py: the slots its history holds before it grows


def check_delay_buffers(ck: Checker, params: list, step_s: float, comm: CommParams | None,
                        vehicles: int) -> None:
    """The state history (every vehicle for the longest delayed look-up, n * g, plus the
    link's timeout) and the link ring (every link for its latency) within
    ``limits.MAX_HISTORY_CELLS``, before either is allocated. The history is not cut to the
    run's length: a look-up older than t = 0 reads the steady state extrapolated back."""
    slots = max(FLEET_START_CAPACITY, int(vehicles))
    worst_s, worst = max(((max(p.size, p.predecessors) * p.delays.g_s, k)
                          for k, p in enumerate(params)), default=(0.0, 0))
    steps = math.ceil(worst_s / step_s - 1e-9) + 2
    extra = 0
    if comm is not None:
        link = comm.steps(step_s)
        extra = link.timeout + 2
        limits.check_history(2 * slots, link.latency_max + 1, "comm.latency_max_s", ck.fail,
                             what="the link model's ring of messages in flight", unit="links")
    key = ("comm.timeout_s" if extra > steps else
           f"platoon[{worst}].delays.compensation_delay_s")
    limits.check_history(slots, steps + extra, key, ck.fail,
                         what=f"the state history (look-ups of up to {worst_s:g} s"
                              + (f" plus the link's timeout, {comm.timeout_s:g} s" if comm else "")
                              + ")")


def outputs_spec(ck: Checker, table: Any) -> OutputSpec:
    """The ``[outputs]`` table, each key as the schema says (both readers write them)."""
    schema = SCHEMA["outputs"]
    ck.keys("outputs", table, schema)
    return OutputSpec(**{name: ck.field(table, name, schema, "outputs") for name in schema})


def refuse_keys_of_the_other_reader(ck: Checker, raw: Mapping[str, Any], reader: str) -> None:
    """The top-level keys ``schema.ONLY_IN`` gives to the other reader, refused with what
    this one does instead (docs/scenarios.md)."""
    for name in raw:
        only = ONLY_IN.get(name)
        if only is not None and only[0] != reader:
            raise ck.fail(name, f"only {READERS[only[0]]} takes it; {only[1]}")
