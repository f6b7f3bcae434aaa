"""Overrides: dotted schema keys set to structured values, the one mechanism behind ``--set``,
sweep points and ``sumo-platoon stability --set``.

``apply_overrides(tree, {"platoon.n": 7, "detectors.positions_m": [500.0]})`` returns a
copy of the raw tree with each value put at its key; the values are Python values, already
parsed (a sweep passes those of its TOML file as they are). The command line's
``key=value`` texts go through the one text parser, ``parse_assignments``, first:

- Keys are dotted paths of the schema (``duration_s``, ``leader.profile.name``,
  ``detectors.positions_m``). ``platoon.X`` sets X in every ``[[platoon]]``;
  ``platoon[1].X`` in the second one only (0-based).
- A value text is a TOML literal (``7``, ``0.3``, ``true``, ``"text"``, ``[1000, 2000]``);
  anything that does not parse as one is taken as a bare string, so
  ``leader.profile.name=sinusoid`` works without quotes.

Setting ``leader.profile`` (to a name) or ``leader.profile.name`` to another profile starts
a fresh profile table, because the file's other profile parameters belong to the old one;
those overrides are applied first, so ``leader.profile.X`` overrides given with them apply
to the new profile whatever their order.

Every key is checked against ``scenario/schema.py`` before anything is changed; a refusal is
a ScenarioError naming the key, the value as the user wrote it, and the reason, with a
did-you-mean. Values are bounded (``limits.check_tree``) before they are copied.
"""

from __future__ import annotations

import copy
import re
import tomllib
from collections.abc import Iterable, Mapping
from typing import Any

from sumo_platoon import limits
from sumo_platoon.errors import ScenarioError
from sumo_platoon.scenario.schema import FREE, SCHEMA, did_you_mean, is_array_of_tables

_SEGMENT_RE = re.compile(r"^([A-Za-z_][A-Za-z0-9_\-]*)(?:\[(\d+)\])?$")
_PROFILE_KEYS = ("leader.profile", "leader.profile.name")
Overrides = Mapping[str, Any] | Iterable[str | tuple[str, Any]]


def parse_value(text: str) -> Any:
    """A TOML literal, or the text itself when it is not one (a bare word is a string).
    A value past a limit (digits, nesting, length) raises limits.LimitError."""
    if len(text) > limits.MAX_TEXT_CHARS:
        raise limits.LimitError(f"a value of {len(text):,} characters, above MAX_TEXT_CHARS = "
                                f"{limits.MAX_TEXT_CHARS:,}")
    try:
        value = tomllib.loads(f"v = {text}")["v"]
    except tomllib.TOMLDecodeError:
        return text.strip()
    except RecursionError:
        raise limits.LimitError(f"arrays or tables nested too deep to parse (the limit is "
                                f"MAX_NESTING_DEPTH = {limits.MAX_NESTING_DEPTH})") from None
    except ValueError as exc:  # an integer beyond Python's 4,300-digit limit
        raise limits.LimitError(f"{limits.unreadable(exc)}; the limit here is "
                                f"MAX_INTEGER_DIGITS = {limits.MAX_INTEGER_DIGITS}") from None
    limits.check_tree(value, None)
    return value


def parse_assignment(item: str, *, file: str | None = None, flag: str = "--set") -> tuple[str, Any]:
    """``"key=value"`` -> ``(key, value)``: the one parser of the ``key=value`` text form."""
    if "=" not in item:
        raise ScenarioError(f"{flag} {limits.show(item)}: expected key=value", file=file,
                            key=item if len(item) <= 200 else None)
    key, text = item.split("=", 1)
    try:
        return key.strip(), parse_value(text)
    except limits.LimitError as exc:
        said = repr(item) if len(item) <= 200 else f"'{key.strip()}=<{len(text):,} characters>'"
        raise ScenarioError(f"{flag} {said}: {exc}", file=file, key=key.strip()) from None


def parse_assignments(items: Iterable[str], *, file: str | None = None,
                      flag: str = "--set") -> tuple[dict[str, Any], dict[str, str]]:
    """``key=value`` texts -> (overrides, how each key was written for messages). A key given
    twice keeps its last value, at its last place (as if applied one after the other)."""
    values: dict[str, Any] = {}
    written: dict[str, str] = {}
    for item in items:
        key, value = parse_assignment(item, file=file, flag=flag)
        values.pop(key, None)
        values[key] = value
        written[key] = f"{flag} {item!r}"
    return values, written


def _structured(overrides: Overrides, file: str | None) -> tuple[dict[str, Any], dict[str, str]]:
    """Any accepted form -> (key -> value, key -> how it was written)."""
    if isinstance(overrides, Mapping):
        pairs: list[tuple[str, Any]] = list(overrides.items())
        texts: dict[str, str] = {}
    else:
        pairs, texts = [], {}
        for item in overrides:
            if isinstance(item, str):
                key, value = parse_assignment(item, file=file)
                texts[key] = f"--set {item!r}"
            else:
                key, value = item
            pairs.append((key, value))
    values: dict[str, Any] = {}
    for key, value in pairs:
        values.pop(key, None)
        values[key] = value
    return values, texts


def _segments(key: str, said: str, file: str | None) -> list[tuple[str, int | None]]:
    segments = []
    for part in str(key).strip().split("."):
        match = _SEGMENT_RE.match(part)
        if match is None:
            raise ScenarioError(f"{said}: {part!r} is not a key (expected name or name[index])",
                                file=file, key=str(key).strip())
        segments.append((match.group(1), None if match.group(2) is None else int(match.group(2))))
    return segments


def _apply_one(raw: dict, key: str, value: Any, said: str, file: str | None,
               schema_root: Mapping[str, Any], noun: str) -> None:
    segments = _segments(key, said, file)
    dotted = ".".join(name if index is None else f"{name}[{index}]" for name, index in segments)

    def fail(message: str) -> ScenarioError:
        return ScenarioError(f"{said}: {message}", file=file, key=dotted)

    # walk the schema first, so a typo is reported before anything is changed
    schema: Any = schema_root
    for depth, (name, index) in enumerate(segments):
        if schema == FREE:
            if index is not None:
                raise fail(f"{name!r} takes no index")
            continue
        if not isinstance(schema, dict) or name not in schema:
            where = "in " + ".".join(n for n, _ in segments[:depth]) if depth else "at the top level"
            known = list(schema) if isinstance(schema, dict) else []
            raise fail(f"unknown {noun} {name!r} {where}{did_you_mean(name, known)}"
                       + (f" (known {noun}s: {', '.join(known)})" if known else ""))
        schema = schema[name]
        if is_array_of_tables(schema):
            schema = schema[0]
        elif index is not None:
            raise fail(f"{name!r} is not an array of tables; drop [{index}]")
    if dotted == "leader.profile" and isinstance(value, str):
        value = {"name": value}
    if isinstance(schema, dict) and not isinstance(value, dict):
        example = next(iter(schema))
        is_array = segments[-1][1] is None and is_array_of_tables(schema_root.get(dotted))
        kind = "an array of tables" if is_array else "a table"
        raise fail(f"{dotted!r} is {kind}; set one of its keys, e.g. {dotted}.{example}")
    limits.check_tree(value, None, lambda _key, message: fail(message))
    if dotted == "leader.profile.name":
        profile = raw.setdefault("leader", {}).get("profile")
        if not isinstance(profile, dict) or profile.get("name") != value:
            raw["leader"]["profile"] = {}

    targets: list[dict] = [raw]
    for depth, (name, index) in enumerate(segments[:-1]):
        next_targets = []
        for t in targets:
            child = t.get(name)
            if depth == 0 and is_array_of_tables(schema_root.get(name)):
                if not isinstance(child, list) or not child:
                    raise fail(f"the scenario has no [[{name}]] to apply it to")
                if index is not None:
                    if index >= len(child):
                        raise fail(f"index {index} is out of range: the scenario has "
                                   f"{len(child)} [[{name}]] table(s), numbered from 0")
                    next_targets.append(child[index])
                else:
                    next_targets.extend(child)
                continue
            if child is None:
                child = t[name] = {}
            if not isinstance(child, dict):
                raise fail(f"{name!r} in the scenario is {limits.show(child)}, not a table")
            next_targets.append(child)
        targets = next_targets
    last, last_index = segments[-1]
    for t in targets:
        if last_index is not None:
            raise fail(f"{last!r} takes no index here; set the whole array instead")
        t[last] = copy.deepcopy(value)


def apply_overrides(tree: dict, overrides: Overrides, file: str | None = None, *,
                    written: Mapping[str, str] | None = None,
                    schema: Mapping[str, Any] = SCHEMA, noun: str = "key") -> dict:
    """A copy of ``tree`` with every override applied (profile names first).

    ``overrides``: a mapping of dotted keys to values, or (for the command line and the
    sumocfg reader) an iterable of ``key=value`` texts and ``(key, value)`` pairs.
    ``written``: how each key was written, for messages (default ``key = value``);
    ``schema``: the table the keys are checked against (a platoon's for stability), and
    ``noun`` what its keys are called in messages."""
    values, texts = _structured(overrides, file)
    said = {k: f"{k} = {limits.show(v)}" for k, v in values.items()}
    said.update(texts)
    said.update(written or {})
    limits.check_tree(tree, None, lambda key, message: ScenarioError(message, file=file, key=key))
    out = copy.deepcopy(tree)
    first = [k for k in values if str(k).strip() in _PROFILE_KEYS]
    rest = [k for k in values if k not in first]
    for key in first + rest:
        _apply_one(out, key, values[key], said[key], file, schema, noun)
    return out
