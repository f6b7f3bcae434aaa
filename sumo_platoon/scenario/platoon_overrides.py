"""``field=value`` overrides of a PlatoonParams, e.g. ``cs.lam=0.3`` or ``delays.compensation_delay_s=0.2``.

The same mechanism as a scenario's ``--set``: each text goes through the one ``key=value``
parser (``scenario.overrides.parse_assignment``) and the structured values are applied by
``scenario.overrides.apply_overrides`` to the params written as a tree, against the platoon
table of ``scenario/schema.py`` (field names: ``size`` and ``predecessors``; the scenario's
``n`` and ``r`` are accepted for them). What is particular to this command is only the
leniency of its values, kept as it was: ``none`` clears an optional field, ``yes``/``no``/
``on``/``off``/``1``/``0`` are booleans, and a number is accepted for a text field.
The dataclasses then validate the result as usual.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Iterable
from typing import Any

from sumo_platoon.errors import ParameterError, ScenarioError
from sumo_platoon.params import PlatoonParams
from sumo_platoon.scenario.overrides import apply_overrides as apply_tree_overrides
from sumo_platoon.scenario.overrides import parse_assignment
from sumo_platoon.scenario.schema import (
    KEY_OF_PLATOON_FIELD,
    PLATOON_FIELD_OF_KEY,
    PLATOON_SCHEMA,
    PLATOON_TABLES,
    Key,
)

# the platoon table under the dataclass' field names; a preset is the command's --preset
SCHEMA: dict[str, Any] = {PLATOON_FIELD_OF_KEY.get(k, k): v for k, v in PLATOON_SCHEMA.items()
                          if k != "preset"}
_ALIASES = dict(PLATOON_FIELD_OF_KEY)  # n -> size, r -> predecessors
_TRUE, _FALSE = ("true", "1", "yes", "on"), ("false", "0", "no", "off")


def known_fields() -> list[str]:
    """Every settable name, nested ones as ``group.field``."""
    names = []
    for f in dataclasses.fields(PlatoonParams):
        if f.name in PLATOON_TABLES:
            names += [f"{f.name}.{g.name}" for g in dataclasses.fields(PLATOON_TABLES[f.name])]
        else:
            names.append(f.name)
    return names


def _optional(name: str) -> bool:
    group, _, leaf = name.rpartition(".")
    cls = PLATOON_TABLES.get(group, PlatoonParams)
    return "None" in str({f.name: f for f in dataclasses.fields(cls)}[leaf].type)


def _key_of(name: str) -> Key | None:
    node: Any = SCHEMA
    for part in name.split("."):
        node = node.get(part) if isinstance(node, dict) else None
    return node if isinstance(node, Key) else None


def _coerce(name: str, value: Any, text: str) -> Any:
    """The value of ``name=text`` (already parsed) in the field's type, leniently."""
    key = _key_of(name)
    if key is None:  # unknown: apply_overrides names it with a did-you-mean
        return value
    word = text.strip().lower()
    if _optional(name) and word in ("none", "null", ""):
        return None
    ok = True
    if key.type == "bool":
        ok = word in _TRUE + _FALSE
        value = word in _TRUE
    elif key.type == "float":
        ok = isinstance(value, int | float) and not isinstance(value, bool)
        value = float(value) if ok else value
    elif key.type == "int":
        ok = isinstance(value, int) and not isinstance(value, bool)
    elif not isinstance(value, str):
        value = text.strip()
    if not ok:
        kind = key.type + (" | None" if _optional(name) else "")
        raise ParameterError(f"--set {name}={text}: not a valid {kind}")
    return value


def _tree(params: PlatoonParams) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for f in dataclasses.fields(params):
        value = getattr(params, f.name)
        out[f.name] = dataclasses.asdict(value) if f.name in PLATOON_TABLES else value
    return out


def apply_overrides(params: PlatoonParams, assignments: Iterable[str]) -> PlatoonParams:
    """``params`` with each ``name=value`` of ``assignments`` applied in order."""
    values: dict[str, Any] = {}
    written: dict[str, str] = {}
    for item in assignments:
        try:
            name, value = parse_assignment(item, flag="--set")
        except ScenarioError as exc:
            raise ParameterError(str(exc).removeprefix(f"{exc.key}: ")) from None
        head, dot, tail = name.partition(".")
        name = _ALIASES.get(head, head) + dot + tail
        values.pop(name, None)
        values[name] = _coerce(name, value, item.partition("=")[2])
        written[name] = f"--set {item!r}"
    try:
        tree = apply_tree_overrides(_tree(params), values, written=written, schema=SCHEMA,
                                    noun="field")
    except ScenarioError as exc:
        message = str(exc).removeprefix(f"{exc.key}: ")
        if " (known fields: " in message:  # every settable name, dotted, as this command shows
            message = message.split(" (known fields: ")[0] + f"; known fields: {', '.join(known_fields())}"
        raise ParameterError(message) from None
    changes = {name: (dataclasses.replace(getattr(params, name), **tree[name])
                      if name in PLATOON_TABLES else tree[name])
               for name in SCHEMA if tree[name] != _tree(params)[name]}
    return dataclasses.replace(params, **changes)


__all__ = ["KEY_OF_PLATOON_FIELD", "apply_overrides", "known_fields"]
