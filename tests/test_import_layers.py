"""The package's imports: no circle between its modules, none up the layers of
docs/architecture.md, and libsumo/traci only in sumo/adapter.py.

The graph is read from the source with ``ast`` (nothing is imported): every ``import`` and
``from ... import`` statement, the ones inside functions included (a lazy import is still
a dependency; it only hides a circle from the interpreter), except those under
``if TYPE_CHECKING:``, which never run. ``from a.b import c`` is an edge to the module
``a.b.c`` when there is one, else to ``a.b``.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[1] / "sumo_platoon"

# The layers, lowest first: a module may import its own layer and the ones below
# (docs/architecture.md, "Layers"). comm/ sits with core/ (core/control reads
# comm/surface's aged look-ups, comm/sim runs the laws of core/laws), stability/ with them
# (section 4 of the paper on the same laws); the run folder (rundir, its files, the
# manifest), the readers (outputs/) and the measures below the engine, which writes them
# and moe.csv; studies/ and plotting/ side by side (the reproduction draws its figures,
# the plots read sweep tables); the notebook API over all of them, the CLI on top.
LAYERS: tuple[tuple[str, ...], ...] = (
    ("errors", "limits", "conventions", "atomic", "signals", "progress", "params",
     "presets", "__init__"),
    ("core", "comm", "stability"),
    ("scenario",),
    ("outputs", "measures", "rundir", "run_files", "manifest"),
    ("sumo", "precheck", "results"),
    ("studies", "plotting"),
    ("api",),
    ("cli", "__main__"),
)
RANK = {name: k for k, names in enumerate(LAYERS) for name in names}

# Imports allowed to break the rules above, each with why it is not fixed here. Kept
# short; every entry must still exist (a stale one fails below).
ALLOWED_UP: dict[tuple[str, str], str] = {
    ("sumo_platoon.scenario.sumocfg", "sumo_platoon.sumo.options"):
        "a user's .sumocfg is a scenario only once SUMO loads it: load_sumocfg asks SUMO "
        "(sumo/options.dry_check_config, SUMO in a child process on the file). The check "
        "belongs to the run layer, but moving it changes when load_sumocfg fails, which "
        "its tests rely on (issue 23, item 5: the scenario checks).",
}
ALLOWED_CIRCLE_EDGES: dict[tuple[str, str], str] = {}

SUMO_BINDINGS = ("libsumo", "traci")
ADAPTER = "sumo_platoon.sumo.adapter"


def _modules() -> dict[str, Path]:
    out = {}
    for path in sorted(PACKAGE.rglob("*.py")):
        parts = list(path.relative_to(PACKAGE.parent).with_suffix("").parts)
        if parts[-1] == "__init__":
            parts.pop()
        out[".".join(parts)] = path
    return out


MODULES = _modules()


def _is_type_checking(test: ast.expr) -> bool:
    return (isinstance(test, ast.Name) and test.id == "TYPE_CHECKING") or (
        isinstance(test, ast.Attribute) and test.attr == "TYPE_CHECKING")


def _import_nodes(tree: ast.AST):
    """Every import statement that can run (not under ``if TYPE_CHECKING:``)."""
    stack = [tree]
    while stack:
        node = stack.pop()
        if isinstance(node, ast.Import | ast.ImportFrom):
            yield node
            continue
        if isinstance(node, ast.If) and _is_type_checking(node.test):
            stack.extend(node.orelse)
            continue
        stack.extend(ast.iter_child_nodes(node))


def _targets(module: str, path: Path, node: ast.Import | ast.ImportFrom) -> list[str]:
    """The names ``node`` imports: package modules where they are ones, else the top name."""
    if isinstance(node, ast.Import):
        names = [a.name for a in node.names]
    else:
        base = node.module or ""
        if node.level:
            here = module.split(".") if path.name == "__init__.py" else module.split(".")[:-1]
            here = here[:len(here) - (node.level - 1)]
            base = ".".join([*here, base] if base else here)
        names = [f"{base}.{a.name}" if f"{base}.{a.name}" in MODULES else base
                 for a in node.names]
    out = []
    for name in names:
        found = name
        while found and found not in MODULES:
            found = found.rpartition(".")[0]
        out.append(found or name)
    return out


def _missing(module: str, path: Path, node: ast.Import | ast.ImportFrom) -> list[str]:
    """The package modules ``node`` names that do not exist (a path left by a move)."""
    if isinstance(node, ast.ImportFrom):
        names = [node.module or ""] if not node.level else []
    else:
        names = [a.name for a in node.names]
    return [n for n in names if n.split(".")[0] == "sumo_platoon" and n not in MODULES]


def _graph() -> tuple[dict[str, set[str]], dict[tuple[str, str], int], dict[str, set[str]]]:
    """(module -> package modules it imports, (importer, imported) -> first line,
    module -> outside names it imports)."""
    edges: dict[str, set[str]] = {m: set() for m in MODULES}
    lines: dict[tuple[str, str], int] = {}
    outside: dict[str, set[str]] = {m: set() for m in MODULES}
    for module, path in MODULES.items():
        for node in _import_nodes(ast.parse(path.read_text(encoding="utf-8"))):
            MISSING.extend(f"{module} (line {node.lineno}) imports {name}"
                           for name in _missing(module, path, node))
            for target in _targets(module, path, node):
                if target in MODULES:
                    if target != module:
                        edges[module].add(target)
                        lines.setdefault((module, target), node.lineno)
                else:
                    outside[module].add(target.split(".")[0])
    return edges, lines, outside


MISSING: list[str] = []
EDGES, LINES, OUTSIDE = _graph()


def _layer(module: str) -> str:
    parts = module.split(".")
    return parts[1] if len(parts) > 1 else "__init__"


def _cycle(edges: dict[str, set[str]]) -> list[str] | None:
    """One import circle of ``edges`` (its modules in order, the first repeated), or None."""
    state: dict[str, int] = {}  # 1: on the current path, 2: done
    path: list[str] = []

    def visit(m: str) -> list[str] | None:
        state[m] = 1
        path.append(m)
        for t in sorted(edges[m]):
            if state.get(t) == 1:
                return [*path[path.index(t):], t]
            if t not in state and (found := visit(t)):
                return found
        path.pop()
        state[m] = 2
        return None

    for m in sorted(edges):
        if m not in state and (found := visit(m)):
            return found
    return None


def _show(cycle: list[str]) -> str:
    return "\n".join(f"  {a} (line {LINES[(a, b)]}) imports {b}"
                     for a, b in zip(cycle, cycle[1:], strict=False))


def test_the_graph_is_read_from_the_source():
    # both kinds of statement, relative or not, lazy or not, are seen: a few known edges
    assert "sumo_platoon.core.history" in EDGES["sumo_platoon.core.control"]
    assert "sumo_platoon.sumo.run_entry" in EDGES["sumo_platoon.cli.run_cmd"]  # inside main()
    assert "libsumo" in OUTSIDE[ADAPTER]
    assert len(MODULES) > 100 and set(map(_layer, MODULES)) <= set(RANK)


def test_every_import_of_the_package_names_one_of_its_modules():
    assert MISSING == []
    node = ast.parse("from sumo_platoon.sumo.option_catalog import option_catalog").body[0]
    assert _missing("sumo_platoon.studies.sweep", PACKAGE / "studies" / "sweep.py", node) == [
        "sumo_platoon.sumo.option_catalog"]  # moved to scenario/


def test_cycle_finder_finds_a_circle_and_says_where():
    edges = {"a": {"b"}, "b": {"c"}, "c": {"a", "d"}, "d": set()}
    assert _cycle(edges) == ["a", "b", "c", "a"]
    assert _cycle({"a": {"b"}, "b": {"c"}, "c": set()}) is None


def test_no_import_circle():
    edges = {m: {t for t in ts if (m, t) not in ALLOWED_CIRCLE_EDGES} for m, ts in EDGES.items()}
    cycle = _cycle(edges)
    assert cycle is None, "an import circle:\n" + _show(cycle)


def test_no_import_up_the_layers():
    up = sorted((LINES[(m, t)], m, t) for m, ts in EDGES.items() for t in ts
                if RANK[_layer(t)] > RANK[_layer(m)] and (m, t) not in ALLOWED_UP)
    assert not up, "imports up the layers of docs/architecture.md:\n" + "\n".join(
        f"  {m} (line {line}) imports {t}" for line, m, t in up)


@pytest.mark.parametrize("allowed", [ALLOWED_UP, ALLOWED_CIRCLE_EDGES])
def test_every_allowed_exception_still_exists(allowed):
    assert [edge for edge in allowed if edge[1] not in EDGES.get(edge[0], ())] == []


def test_core_imports_nothing_of_the_layers_above():
    above = {"scenario", "sumo", "outputs", "measures", "studies", "plotting", "cli", "api",
             "rundir", "run_files", "manifest", "precheck", "results"}
    assert {t for m, ts in EDGES.items() if _layer(m) == "core" for t in ts
            if _layer(t) in above} == set()


def test_only_the_adapter_imports_libsumo_or_traci():
    assert sorted(m for m, names in OUTSIDE.items() if names & set(SUMO_BINDINGS)) == [ADAPTER]
