"""SUMO's own list of options (``sumo --save-template``): names, synonyms, types, defaults.

Read once per process from the installed binary, so the project never keeps a copy that a
SUMO upgrade would make stale. Used to read a user's .sumocfg and ``sumo_args`` the way
SUMO does (synonyms such as ``-n``/``--net`` for ``net-file``, booleans without a value) and
to refuse an unknown option or a malformed value before a run folder exists.
"""

from __future__ import annotations

import difflib
import subprocess
from collections.abc import Sequence
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

from lxml import etree

from sumo_platoon.errors import ScenarioError, SimulationError

OUTPUT_EXTRA = frozenset({
    "log", "message-log", "error-log", "save-state.files", "save-state.prefix",
    "device.ssm.file", "device.toc.file", "device.rerouting.output",
})
# outputs whose value is not a file to move (inputs named "-output" by SUMO)
NOT_OUTPUTS = frozenset({"fcd-output.filter-edges.input-file", "device.ssm.filter-edges.input-file"})
# options that make SUMO do something other than simulate: refused in sumo_args
NOT_A_RUN = frozenset({"configuration-file", "save-configuration", "save-template",
                       "save-schema", "save-commented", "help", "version", "remote-port"})


@dataclass(frozen=True)
class OptionInfo:
    name: str
    type: str  # SUMO's: BOOL, INT, FLOAT, TIME, STR, STR[], FILE, INT[], FLOAT[]
    default: str
    section: str

    @property
    def is_file(self) -> bool:
        return self.type.startswith("FILE")

    @property
    def is_output(self) -> bool:
        if self.name in NOT_OUTPUTS:
            return False
        return self.name in OUTPUT_EXTRA or (self.is_file and (
            self.name.endswith("-output") or self.name.endswith("-dump")
            or self.name.endswith(".output")))


@dataclass(frozen=True)
class OptionCatalog:
    options: dict[str, OptionInfo]
    synonyms: dict[str, str]  # synonym (no dashes) -> canonical name

    def canonical(self, token: str) -> str | None:
        """``--net``, ``-n``, ``net-file`` -> ``net-file``; None if SUMO has no such option."""
        name = token.lstrip("-")
        if name in self.options:
            return name
        return self.synonyms.get(name)


def _sumo_binary() -> str:
    import sumolib

    return sumolib.checkBinary("sumo")


@lru_cache(maxsize=1)
def option_catalog() -> OptionCatalog:
    # read from SUMO's stdout: no file is written (a file-size limit or a full disk must not
    # keep the catalog from loading, and the run folder gets nothing of it)
    try:
        proc = subprocess.run([_sumo_binary(), "--save-template", "stdout"], check=True,
                              capture_output=True, timeout=60)
        root = etree.fromstring(proc.stdout, etree.XMLParser(resolve_entities=False))
    except (OSError, subprocess.SubprocessError, etree.XMLSyntaxError) as exc:
        raise SimulationError(f"cannot read SUMO's option list (sumo --save-template): "
                              f"{exc}") from exc
    options: dict[str, OptionInfo] = {}
    synonyms: dict[str, str] = {}
    for section in root:
        if not isinstance(section.tag, str):
            continue
        for opt in section:
            if not isinstance(opt.tag, str):
                continue
            options[opt.tag] = OptionInfo(opt.tag, opt.get("type", "STR"), opt.get("value", ""),
                                          section.tag)
            for syn in (opt.get("synonymes") or "").split():
                synonyms.setdefault(syn, opt.tag)
    return OptionCatalog(options, synonyms)


def did_you_mean(word: str, candidates: Sequence[str]) -> str:
    close = difflib.get_close_matches(str(word), list(candidates), n=1, cutoff=0.6)
    return f"; did you mean {close[0]!r}?" if close else ""


_TRUE = {"true", "on", "yes", "1", "x"}
_FALSE = {"false", "off", "no", "0", "-"}


def check_value(info: OptionInfo, value: str, where: str, file: str | None = None) -> None:
    """Refuse a value SUMO would refuse for the option's type (numbers, booleans)."""
    def fail(expected: str) -> ScenarioError:
        return ScenarioError(f"--{info.name} {value!r}: expected {expected}", file=file, key=where)

    if info.type == "BOOL" and value.lower() not in _TRUE | _FALSE:
        raise fail("true or false")
    if info.type in ("INT", "FLOAT", "TIME"):
        try:
            int(value) if info.type == "INT" else float(value)
        except ValueError:
            if info.type == "TIME" and value.count(":") in (1, 2, 3):
                return  # SUMO also reads h:m:s
            raise fail({"INT": "an integer", "FLOAT": "a number",
                        "TIME": "a time in seconds"}[info.type]) from None


def parse_sumo_args(args: Sequence[str], file: str | None = None,
                    key: str = "sumo_args") -> list[tuple[str, str]]:
    """(canonical name, value) of each option in ``args``, as SUMO's command line reads them:
    ``--name value``, ``--name=value``, a boolean without a value (``--no-step-log``)
    meaning true. A ScenarioError names the entry for an unknown option, a missing value, a
    value of the wrong type, or an option that would stop SUMO from simulating."""
    catalog = option_catalog()
    out: list[tuple[str, str]] = []
    k = 0
    while k < len(args):
        token = str(args[k])
        where = f"{key}[{k}]"
        if not token.startswith("-") or token in ("-", "--"):
            raise ScenarioError(f"got {token!r}: expected an option (--name value)", file=file, key=where)
        name_part, eq, inline = token.partition("=")
        name = catalog.canonical(name_part)
        if name is None:
            known = [f"--{n}" for n in catalog.options]
            raise ScenarioError(f"{name_part!r} is not a SUMO option{did_you_mean(name_part, known)}",
                                file=file, key=where)
        if name in NOT_A_RUN:
            raise ScenarioError(f"{name_part}: makes SUMO do something else than this run "
                                "(give a sumocfg as the scenario instead of -c)", file=file, key=where)
        info = catalog.options[name]
        if eq:
            value = inline
        elif info.type == "BOOL" and (k + 1 >= len(args) or str(args[k + 1]).lower() not in _TRUE | _FALSE):
            value = "true"
        elif k + 1 < len(args) and not str(args[k + 1]).startswith("--"):
            k += 1
            value = str(args[k])
        else:
            raise ScenarioError(f"{name_part}: no value given (expected {info.type.lower()})",
                                file=file, key=where)
        check_value(info, value, where, file)
        out.append((name, value))
        k += 1
    return out


def read_config_options(cfg: str | Path) -> list[tuple[str, str]]:
    """(canonical name, value as written) of every option of a .sumocfg, in file order.

    SUMO's configuration is any root element whose grandchildren carry ``value``; an
    element it does not know is an error here as in SUMO."""
    path = Path(cfg)
    try:
        root = etree.parse(str(path)).getroot()
    except (OSError, etree.XMLSyntaxError) as exc:
        raise ScenarioError(f"not readable as XML: {exc}", file=str(path)) from None
    catalog = option_catalog()
    out = []
    for section in root:
        if not isinstance(section.tag, str):
            continue
        for opt in section:
            if not isinstance(opt.tag, str):
                continue
            name = catalog.canonical(opt.tag)
            if name is None:
                raise ScenarioError(f"<{opt.tag}> is not a SUMO option"
                                    f"{did_you_mean(opt.tag, list(catalog.options))}",
                                    file=str(path), key=f"{section.tag}/{opt.tag}")
            value = opt.get("value")
            if value is None:
                raise ScenarioError(f"<{opt.tag}> has no value attribute", file=str(path),
                                    key=f"{section.tag}/{opt.tag}")
            check_value(catalog.options[name], value, f"{section.tag}/{opt.tag}", str(path))
            out.append((name, value))
    return out


def is_true(value: str) -> bool:
    return value.lower() in _TRUE
