"""Mutation testing of one module: do its tests catch a wrong answer?

    python tools/mutate.py sumo_platoon/core/laws.py            # the mapped tests
    python tools/mutate.py core/vehicle.py --tests tests/test_core_laws.py tests/x.py::test_y
    python tools/mutate.py measures/ttc.py --list                # the mutants only, no runs
    python tools/mutate.py measures/ttc.py --line 40 -- -k closing   # after --: pytest args
    python tools/mutate.py --check-equivalents                   # stale equivalent entries
    python tools/mutate.py --rekey-line-entries                  # entries still keyed by line
    python tools/mutate.py --rekey-moved                         # entries whose code moved module

Each mutant changes one thing in the module's source (see ``OPERATORS`` and ``_sites``):
an arithmetic operator (+ - * /, also in +=), a comparison (< <= > >= == !=), a number
(0 -> 1, 1 -> 0 and 1 -> 2, n -> n + 1, x -> x * 1.01 for floats), a returned value
(-> None), ``and``/``or``, or a unary minus removed. The module's tests then run in a
fresh ``python -m pytest -x`` with a per-mutant timeout: a failing run kills the mutant,
a passing one lets it survive, a run over time is a timeout (counted as killed, reported
apart).

The file on disk is never written. The mutated source goes to a temporary directory
together with a ``sitecustomize.py`` that, in the pytest process and in every Python
process it starts (the engine tests run SUMO in subprocesses), serves the mutant in place
of the module on import. So no mutated file can be left behind, whatever stops the run
(Ctrl-C included), and the module's own __pycache__ is not touched either; the file's
hash is checked after every run anyway. The runs set ``NUMBA_DISABLE_JIT=1``: the fleet's
compiled stages run as the Python they are written in, the mutant's.

Equivalent mutants (no test can tell them from the original) are listed in
``tools/mutate_equivalent.toml`` as [[equivalent]] tables with ``module``, ``function``
(the qualified name of the innermost def or class around the change, "<module>" outside
any), ``code`` (the changed line's stripped source), ``mutation`` (all three as printed by
``--list``) and ``reason``, and are left out of the score. The key holds while lines
above it move; an entry that matches no mutant (its line edited, or moved to another
function) is reported as stale, by every run, by ``--list`` and by
``--check-equivalents`` (every module at once; tests/test_mutate_tool.py runs it).
"""

from __future__ import annotations

import argparse
import ast
import bisect
import difflib
import hashlib
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import tomllib
from dataclasses import dataclass, replace
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
EQUIVALENT_FILE = REPO / "tools" / "mutate_equivalent.toml"

# the tests that guard each module: fast ones (no SUMO) unless a module has no other guard
TESTS: dict[str, list[str]] = {
    "sumo_platoon/core/laws.py": ["tests/test_core_laws.py"],
    "sumo_platoon/core/vehicle.py": ["tests/test_core_vehicle.py", "tests/test_core_laws.py"],
    "sumo_platoon/core/control.py": ["tests/test_core_control.py", "tests/test_core_laws.py",
                                     "tests/test_core_equilibrium.py", "tests/test_core_fleet.py"],
    "sumo_platoon/core/affine.py": ["tests/test_core_affine.py", "tests/test_core_control.py",
                                    "tests/test_core_laws.py", "tests/test_core_equilibrium.py",
                                    "tests/test_core_fleet.py"],
    "sumo_platoon/stability/checks.py": ["tests/test_stability_checks.py",
                                         "tests/test_stability_section51.py",
                                         "tests/test_stability_transfer.py",
                                         "tests/test_stability_local.py"],
    "sumo_platoon/stability/transfer.py": ["tests/test_stability_transfer.py",
                                           "tests/test_core_transfer.py",
                                           "tests/test_stability_section51.py",
                                           "tests/test_stability_checks.py"],
    "sumo_platoon/measures/dampening.py": ["tests/test_measures_dampening.py",
                                           "tests/test_measures_properties.py"],
    "sumo_platoon/measures/jerk.py": ["tests/test_measures_jerk.py",
                                      "tests/test_measures_properties.py"],
    "sumo_platoon/measures/outflow.py": ["tests/test_measures_outflow.py",
                                         "tests/test_measures_properties.py"],
    "sumo_platoon/measures/ttc.py": ["tests/test_measures_ttc.py",
                                     "tests/test_measures_properties.py"],
    "sumo_platoon/measures/vtmicro.py": ["tests/test_measures_vtmicro.py",
                                         "tests/test_measures_properties.py"],
    "sumo_platoon/measures/moe.py": ["tests/test_measures_moe.py", "tests/test_measures_fast.py"],
    "sumo_platoon/measures/run.py": ["tests/test_measures_run.py", "tests/test_measures_moe.py"],
    "sumo_platoon/core/transition.py": ["tests/test_core_transition.py",
                                        "tests/test_core_fleet.py"],
    "sumo_platoon/core/formation.py": ["tests/test_core_formation.py",
                                       "tests/test_core_formation_merge.py"],
    "sumo_platoon/measures/platoons.py": ["tests/test_measures_platoons.py"],
    "sumo_platoon/measures/route_position.py": ["tests/test_measures_route_position.py"],
    "sumo_platoon/sumo/plan.py": ["tests/test_sumo_plan.py", "tests/test_scenario_junctions.py"],
    "sumo_platoon/comm/links.py": ["tests/test_comm_links.py"],
    "sumo_platoon/comm/surface.py": ["tests/test_comm_surface.py"],
    "sumo_platoon/comm/fallback.py": ["tests/test_comm_fallback.py", "tests/test_comm_sim.py",
                                      "tests/test_comm_fleet.py"],
    "sumo_platoon/comm/fleet_links.py": ["tests/test_comm_fleet_links.py",
                                         "tests/test_comm_fleet.py", "tests/test_core_fleet.py"],
    "sumo_platoon/comm/degrade.py": ["tests/test_comm_degrade.py", "tests/test_comm_sim.py",
                                     "tests/test_comm_fleet.py"],
    "sumo_platoon/comm/params.py": ["tests/test_comm_params.py", "tests/test_comm_links.py"],
    "sumo_platoon/comm/sim.py": ["tests/test_comm_sim.py"],
    "sumo_platoon/scenario/junctions.py": ["tests/test_scenario_junctions.py"],
    "sumo_platoon/scenario/corridor.py": ["tests/test_scenario_corridor.py"],
    "sumo_platoon/core/history.py": ["tests/test_core_history.py", "tests/test_core_control.py"],
    "sumo_platoon/core/fleet.py": ["tests/test_core_fleet.py",
                                   "tests/test_core_fleet_closing_plan.py",
                                   "tests/test_fleet_handovers.py",
                                   "tests/test_comm_fleet.py"],
    # the fleet's mixins (its slots, observation, roles, links, safety): the fleet's tests
    **{f"sumo_platoon/core/fleet_{part}.py": ["tests/test_core_fleet.py",
                                              "tests/test_core_fleet_closing_plan.py",
                                              "tests/test_fleet_handovers.py",
                                              "tests/test_core_authority_merging.py",
                                              "tests/test_core_formation_merge.py",
                                              "tests/test_comm_fleet.py"]
       for part in ("slots", "formation", "roles", "comm", "safety")},
    "sumo_platoon/sumo/membership.py": ["tests/test_sumo_membership.py"],
    "sumo_platoon/sumo/road_rules.py": ["tests/test_sumo_road_rules.py",
                                        "tests/test_engine_stops.py", "tests/test_engine_lights.py",
                                        "tests/test_engine_limits.py"],
    "sumo_platoon/core/roles.py": ["tests/test_core_roles.py", "tests/test_core_control.py",
                                   "tests/test_comm_surface.py", "tests/test_core_fleet.py"],
    # the fleet's step, compiled: the stages' own tests and the fleet's and transitions'
    "sumo_platoon/core/step_kernels.py": ["tests/test_core_step_kernels.py",
                                          "tests/test_incidents_kernel.py",
                                          "tests/test_core_formation_kernels.py",
                                          "tests/test_core_control.py",
                                          "tests/test_core_transition.py",
                                          "tests/test_core_history.py",
                                          "tests/test_core_fleet.py",
                                          "tests/test_core_fleet_closing_plan.py",
                                          "tests/test_core_authority_merging.py"],
    # the incident watch on stand-ins (test_engine_incidents' other tests run SUMO)
    "sumo_platoon/sumo/incidents.py": [
        "tests/test_incidents_kernel.py",
        "tests/test_engine_incidents.py::"
        "test_the_bound_is_the_vtype_emergency_decel_or_9_for_the_engines_placeholder",
        "tests/test_engine_incidents.py::"
        "test_braking_just_past_the_bound_is_noted_just_below_is_not"],
    # the checks both scenario readers share: the schema's rules walked, then the readers'
    "sumo_platoon/scenario/checks.py": ["tests/test_scenario_schema_checks.py",
                                        "tests/test_scenario_loader.py",
                                        "tests/test_scenario_overrides.py",
                                        "tests/test_scenario_sumocfg.py",
                                        "tests/test_scenario_errors.py",
                                        "tests/test_robustness_limits.py"],
    # the run's manifest summary and its entry: hand-made states and stand-ins, no SUMO
    "sumo_platoon/sumo/run_summary.py": ["tests/test_sumo_run_summary.py"],
    "sumo_platoon/sumo/run_entry.py": ["tests/test_sumo_run_entry.py",
                                       "tests/test_sumo_conventions_small.py"],
    # the atomic writes and their deferred fsync (no SUMO: temporary files, a patched fsync)
    "sumo_platoon/atomic.py": ["tests/test_atomic_deferred.py", "tests/test_robustness_atomic.py"],
    # the detector readers: the committed small output files under tests/data
    "sumo_platoon/outputs/detectors.py": ["tests/test_outputs_instant_passing.py",
                                          "tests/test_outputs_readers.py"],
    # the streamed MOE: both read the flow corridor's 150 s SUMO run (conftest), no fast test
    "sumo_platoon/measures/moe_stream.py": ["tests/test_measures_shared_pass.py",
                                            "tests/test_measures_streaming.py"],
    # the sweep's scheduler and the figures' processes: stand-in workers, forked painters
    "sumo_platoon/studies/runner.py": ["tests/test_studies_overlap.py",
                                       "tests/test_studies_slots.py"],
    "sumo_platoon/studies/parallel.py": ["tests/test_studies_overlap.py"],
}

# (AST operator class, its text, the class it becomes)
OPERATORS = {
    ast.Add: ("+", ast.Sub), ast.Sub: ("-", ast.Add),
    ast.Mult: ("*", ast.Div), ast.Div: ("/", ast.Mult),
}
OPERATOR_TEXT = {ast.Add: "+", ast.Sub: "-", ast.Mult: "*", ast.Div: "/"}
COMPARISONS = {
    ast.Lt: ("<", "<="), ast.LtE: ("<=", "<"), ast.Gt: (">", ">="), ast.GtE: (">=", ">"),
    ast.Eq: ("==", "!="), ast.NotEq: ("!=", "=="),
}
_COMMENT = re.compile(rb"#[^\n]*")


@dataclass(frozen=True)
class Mutant:
    line: int
    end_line: int
    mutation: str  # e.g. "`<` -> `<=`", what --list and the equivalent file name
    start: int  # byte offsets into the source of the text replaced
    end: int
    replacement: bytes
    # where it is, in words that survive edits elsewhere in the file (the equivalent
    # file's key with ``mutation``): the qualified name of the innermost def or class
    # around the changed text ("<module>" outside any) and its line's stripped source
    function: str = "<module>"
    code: str = ""

    def apply(self, source: bytes) -> bytes:
        return source[:self.start] + self.replacement + source[self.end:]

    @property
    def key(self) -> tuple[str, str, str]:
        return (self.function, self.code, self.mutation)


class _Offsets:
    """(line, col in UTF-8 bytes) of the AST -> offset into the source bytes."""

    def __init__(self, source: bytes) -> None:
        self.starts = [0]
        for k, byte in enumerate(source):
            if byte == 0x0A:
                self.starts.append(k + 1)

    def __call__(self, line: int, col: int) -> int:
        return self.starts[line - 1] + col

    def start(self, node: ast.AST) -> int:
        return self(node.lineno, node.col_offset)

    def end(self, node: ast.AST) -> int:
        return self(node.end_lineno, node.end_col_offset)

    def line_of(self, offset: int) -> int:
        return bisect.bisect_right(self.starts, offset)


def _docstring_nodes(tree: ast.AST) -> set[int]:
    out = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Module | ast.ClassDef | ast.FunctionDef | ast.AsyncFunctionDef):
            body = node.body
            if body and isinstance(body[0], ast.Expr) and isinstance(body[0].value, ast.Constant):
                out.add(id(body[0].value))
    return out


def _token_between(source: bytes, lo: int, hi: int, token: bytes) -> int | None:
    """Offset of ``token`` in source[lo:hi] (comments blanked), as a whole operator."""
    region = _COMMENT.sub(lambda m: b" " * len(m.group()), source[lo:hi])
    pattern = re.escape(token)
    if token.isalpha():
        pattern = rb"\b" + pattern + rb"\b"
    else:  # '<' is not the start of '<=' and '*' not part of '**'
        pattern = rb"(?<![<>=!*/])" + pattern + rb"(?![<>=*/])"
    found = [m.start() for m in re.finditer(pattern, region)]
    return lo + found[0] if len(found) == 1 else None


def _number_mutations(value) -> list[tuple[str, object]]:
    if isinstance(value, bool) or not isinstance(value, int | float):
        return []
    if isinstance(value, int):
        if value == 0:
            return [("1", 1)]
        if value == 1:
            return [("0", 0), ("2", 2)]
        return [(repr(value + 1), value + 1)]
    if value == 0.0:
        return [("1.0", 1.0)]
    if value == 1.0:
        return [("0.0", 0.0), ("2.0", 2.0)]
    return [(repr(value * 1.01), value * 1.01)]


def mutants(source: bytes) -> list[Mutant]:
    """Every mutant of ``source``, in source order."""
    tree = ast.parse(source)
    at = _Offsets(source)
    docstrings = _docstring_nodes(tree)
    negated = _negated_constants(tree)
    # before 3.12 the positions of nodes inside f-strings are not reliable: leave them
    in_fstring = {id(n) for f in ast.walk(tree) if isinstance(f, ast.JoinedStr)
                  for n in ast.walk(f)}
    out: list[Mutant] = []

    def add(node, mutation, start, end, replacement: bytes):
        out.append(Mutant(node.lineno, node.end_lineno, mutation, start, end, replacement))

    def swap_token(node, lo, hi, old: str, new: str):
        k = _token_between(source, lo, hi, old.encode())
        if k is not None:
            add(node, f"`{old}` -> `{new}`", k, k + len(old.encode()), new.encode())

    for node in ast.walk(tree):
        if id(node) in in_fstring:
            continue
        if isinstance(node, ast.BinOp) and type(node.op) in OPERATORS:
            old, new_cls = OPERATORS[type(node.op)]
            swap_token(node, at.end(node.left), at.start(node.right), old, OPERATOR_TEXT[new_cls])
        elif isinstance(node, ast.AugAssign) and type(node.op) in OPERATORS:
            old, new_cls = OPERATORS[type(node.op)]
            swap_token(node, at.end(node.target), at.start(node.value), old + "=",
                       OPERATOR_TEXT[new_cls] + "=")
        elif isinstance(node, ast.Compare):
            left = node.left
            for op, right in zip(node.ops, node.comparators, strict=True):
                if type(op) in COMPARISONS:
                    old, new = COMPARISONS[type(op)]
                    swap_token(node, at.end(left), at.start(right), old, new)
                left = right
        elif isinstance(node, ast.BoolOp):
            old, new = ("and", "or") if isinstance(node.op, ast.And) else ("or", "and")
            for left, right in zip(node.values, node.values[1:], strict=False):
                swap_token(node, at.end(left), at.start(right), old, new)
        elif isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.USub):
            value = node.operand.value if isinstance(node.operand, ast.Constant) else None
            if isinstance(value, int | float) and not isinstance(value, bool):
                # -1.5 is one number to a reader: nudge it, and drop its sign
                for text, _ in _number_mutations(-value):
                    add(node, f"`{ast.unparse(node)}` -> `{text}`", at.start(node), at.end(node),
                        text.encode())
            k = _token_between(source, at.start(node), at.start(node.operand), b"-")
            if k is not None:
                add(node, "unary `-` removed", k, k + 1, b"")
        elif isinstance(node, ast.Constant) and id(node) not in docstrings:
            if id(node) in negated:
                continue
            for text, _ in _number_mutations(node.value):
                # the literal as written (the AST's offsets are UTF-8 bytes); not
                # ast.get_source_segment, which splits the whole file again for each
                add(node, f"`{source[at.start(node):at.end(node)].decode()}` -> `{text}`",
                    at.start(node), at.end(node), text.encode())
        elif isinstance(node, ast.Return) and node.value is not None:
            if not (isinstance(node.value, ast.Constant) and node.value.value is None):
                add(node, "return value -> None", at.start(node.value), at.end(node.value), b"None")
    out.sort(key=lambda m: (m.start, m.mutation))
    scopes = _scopes(tree)
    lines = source.decode().splitlines()
    # the same mutation twice on one line of code in one function (the same line, or two
    # lines that read alike): number them in source order, so that each has its own key
    seen: dict[tuple[str, str, str], int] = {}
    named = []
    for m in out:
        line = at.line_of(m.start)
        site = replace(m, function=_scope_at(scopes, line), code=lines[line - 1].strip())
        k = seen[site.key] = seen.get(site.key, 0) + 1
        named.append(site if k == 1 else replace(site, mutation=f"{m.mutation} #{k}"))
    return named


def _scopes(tree: ast.AST) -> list[tuple[int, int, str]]:
    """(first line, last line, qualified name) of every def and class, outer ones first."""
    out: list[tuple[int, int, str]] = []

    def visit(node: ast.AST, prefix: str) -> None:
        for child in ast.iter_child_nodes(node):
            if isinstance(child, ast.FunctionDef | ast.AsyncFunctionDef | ast.ClassDef):
                name = f"{prefix}{child.name}"
                out.append((child.lineno, child.end_lineno, name))
                visit(child, name + ".")
            else:
                visit(child, prefix)

    visit(tree, "")
    return out


def _scope_at(scopes: list[tuple[int, int, str]], line: int) -> str:
    """The innermost def or class holding ``line`` (its decorators are outside it)."""
    name = "<module>"
    for first, last, qualified in scopes:  # outer before inner: the last hit is innermost
        if first <= line <= last:
            name = qualified
    return name


def _negated_constants(tree: ast.AST) -> set[int]:
    """The constants that are the operand of a unary minus (mutated there as one number).
    Computed per tree: a cache keyed by id(tree) handed a freed tree's set to the next
    tree given its id, when one process listed the mutants of several modules."""
    return {id(n.operand) for n in ast.walk(tree)
            if isinstance(n, ast.UnaryOp) and isinstance(n.op, ast.USub)
            and isinstance(n.operand, ast.Constant)}


def unified_diff(path: str, source: bytes, mutant: Mutant) -> str:
    old = source.decode().splitlines(keepends=True)
    new = mutant.apply(source).decode().splitlines(keepends=True)
    return "".join(difflib.unified_diff(old, new, f"a/{path}", f"b/{path}", n=1))


# --- running the tests against a mutant -------------------------------------------------

SITECUSTOMIZE = '''\
"""Written by tools/mutate.py: serve a mutant in place of one module on import."""
import importlib.abc
import importlib.util
import os
import sys

_NAME = os.environ["MUTATE_MODULE"]
_ORIGIN = os.environ["MUTATE_ORIGIN"]
_SOURCE = os.environ["MUTATE_SOURCE"]


class _MutantLoader(importlib.abc.Loader):
    def create_module(self, spec):
        return None

    def exec_module(self, module):
        with open(_SOURCE, "rb") as f:
            code = compile(f.read(), _ORIGIN, "exec")  # tracebacks name the real file
        exec(code, module.__dict__)


class _MutantFinder(importlib.abc.MetaPathFinder):
    def find_spec(self, fullname, path=None, target=None):
        if fullname != _NAME:
            return None
        return importlib.util.spec_from_file_location(fullname, _ORIGIN, loader=_MutantLoader())


sys.meta_path.insert(0, _MutantFinder())
'''


def _digest(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


PYTEST_ARGS = ["-x", "-q", "-p", "no:cacheprovider", "--no-header", "-o", "addopts="]
# imported once by the fork server, so that each mutant's run starts without their import
# time (about half of a small test file's run); never a sumo_platoon module
PRELOAD = ("numpy", "pandas", "pytest", "pyarrow.parquet", "lxml.etree")


def _trace_plugin(target: str, out_path: str):
    """A pytest plugin recording, per test, the lines of ``target`` it runs (settrace, only
    in ``target``'s frames; lines run outside any test, the import, go under "") and its
    time."""
    import threading

    import pytest

    lines: dict[str, set[int]] = {}
    current = [""]

    def local(frame, event, arg):
        if event == "line":
            lines.setdefault(current[0], set()).add(frame.f_lineno)
        return local

    def calls(frame, event, arg):
        if frame.f_code.co_filename != target:
            return None
        lines.setdefault(current[0], set()).add(frame.f_lineno)
        return local

    sys.settrace(calls)
    threading.settrace(calls)

    seconds: dict[str, float] = {}

    class Trace:
        @pytest.hookimpl(hookwrapper=True)
        def pytest_runtest_protocol(self, item, nextitem):
            current[0] = item.nodeid
            t0 = time.perf_counter()
            yield
            seconds[item.nodeid] = time.perf_counter() - t0
            current[0] = ""

        def pytest_sessionfinish(self, session):
            sys.settrace(None)
            with open(out_path, "w") as f:
                json.dump({"lines": {k: sorted(v) for k, v in lines.items()},
                           "seconds": seconds}, f)

    return Trace()


def _zygote() -> None:
    """The fork server: preload, then per JSON line {"timeout", "args", "trace"} on stdin
    fork a fresh pytest run (in its own session, so a timeout takes SUMO down too) and
    answer "status seconds"."""
    import importlib

    for name in PRELOAD:
        try:
            importlib.import_module(name)
        except ImportError:
            pass
    out = sys.stdout
    for line in sys.stdin:
        request = json.loads(line)
        t0 = time.perf_counter()
        pid = os.fork()
        if pid == 0:  # the child: one pytest run, its output thrown away
            os.setsid()
            devnull = os.open(os.devnull, os.O_WRONLY)
            os.dup2(devnull, 1)
            os.dup2(devnull, 2)
            import pytest

            try:
                plugins = []
                if request.get("trace"):
                    plugins.append(_trace_plugin(os.environ["MUTATE_ORIGIN"], request["trace"]))
                code = pytest.main(request["args"], plugins=plugins)
            except BaseException:
                code = 3
            os._exit(int(code))
        status = "timeout"
        while time.perf_counter() - t0 < request["timeout"]:
            done, code = os.waitpid(pid, os.WNOHANG)
            if done:
                status = "passed" if os.waitstatus_to_exitcode(code) == 0 else "failed"
                break
            time.sleep(0.02)
        else:
            os.killpg(pid, signal.SIGKILL)
            os.waitpid(pid, 0)
        out.write(f"{status} {time.perf_counter() - t0}\n")
        out.flush()


def line_index(doc: dict) -> tuple[set[int], dict[int, list[str]], dict[str, tuple]]:
    """From the trace of the unmutated run: the lines run at import, the tests that run
    each line, and each test's rank, fastest first (so that -x stops a killed mutant early
    wherever a test sits in its file; a module's hand-computed tests may follow its longer
    runs), ties in the order they ran."""
    lines_of, seconds = doc["lines"], doc["seconds"]
    run = {node: k for k, node in enumerate(lines_of)}
    rank = {node: (seconds.get(node, 0.0), run[node]) for node in lines_of}
    by_line: dict[int, list[str]] = {}
    for node, lines in lines_of.items():
        if node:
            for ln in lines:
                by_line.setdefault(ln, []).append(node)
    return set(lines_of.get("", [])), {ln: sorted(nodes, key=rank.get)
                                       for ln, nodes in by_line.items()}, rank


class Runner:
    """Runs the tests against whatever ``MUTATE_SOURCE`` holds: through the fork server
    (default), or one ``python -m pytest`` per run (``fork=False``, or where fork is missing).

    With the fork server the unmutated run also records which tests run which lines of
    the module, and how long each takes; a mutant then runs only the tests that run its
    lines, fastest first (all of them, in file order, for a line run at import or by no
    test), and a survivor is confirmed on all the tests."""

    def __init__(self, tests: list[str], extra: list[str], env: dict[str, str], fork: bool,
                 trace_path: Path) -> None:
        self.args = [*PYTEST_ARGS, *tests, *extra]
        self.env = env
        self.server = None
        self.trace_path = trace_path
        self.by_line: dict[int, list[str]] | None = None
        if fork and hasattr(os, "fork"):
            self.server = subprocess.Popen([sys.executable, __file__, "--_zygote"], cwd=REPO,
                                           env=env, stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                                           text=True, start_new_session=True)

    def baseline(self) -> tuple[str, float]:
        """The unmutated run (recording the lines each test runs, with the fork server)."""
        if self.server is None:
            return self._subprocess(self.args, 3600)
        status, secs = self._ask(self.args, 3600, trace=str(self.trace_path))
        if status == "passed" and self.trace_path.exists():
            self.at_import, self.by_line, self.rank = line_index(
                json.loads(self.trace_path.read_text()))
        return status, secs

    def selection(self, first: int, last: int) -> list[str] | None:
        """Node ids that run lines first..last, or None (run everything)."""
        if self.by_line is None:
            return None
        lines = range(first, last + 1)
        if any(ln in self.at_import for ln in lines):
            return None
        nodes = {n for ln in lines for n in self.by_line.get(ln, [])}
        return sorted(nodes, key=self.rank.get) or None

    def run(self, timeout_s: float, nodes: list[str] | None = None) -> tuple[str, float]:
        args = self.args if nodes is None else [*PYTEST_ARGS, *nodes]
        if self.server is not None:
            status, secs = self._ask(args, timeout_s)
            if status == "passed" and nodes is not None:  # a survivor: confirm on every test
                status, more = self._ask(self.args, timeout_s)
                secs += more
            return status, secs
        return self._subprocess(args, timeout_s)

    def _ask(self, args: list[str], timeout_s: float, trace: str | None = None) -> tuple[str, float]:
        self.server.stdin.write(json.dumps({"timeout": timeout_s, "args": args, "trace": trace}) + "\n")
        self.server.stdin.flush()
        answer = self.server.stdout.readline().split()
        if not answer:
            raise SystemExit("mutate: the fork server died")
        return answer[0], float(answer[1])

    def _subprocess(self, args: list[str], timeout_s: float) -> tuple[str, float]:
        t0 = time.perf_counter()
        proc = subprocess.Popen([sys.executable, "-m", "pytest", *args], cwd=REPO,
                                env=self.env, stdout=subprocess.DEVNULL,
                                stderr=subprocess.DEVNULL, start_new_session=True)
        try:
            code = proc.wait(timeout=timeout_s)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()
            return "timeout", time.perf_counter() - t0
        except BaseException:  # Ctrl-C: take the test run (and SUMO under it) down too
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()
            raise
        return ("passed" if code == 0 else "failed"), time.perf_counter() - t0

    def close(self) -> None:
        if self.server is not None:
            # its whole session: the server and any pytest run it forked
            try:
                os.killpg(self.server.pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
            self.server.wait()


def _tail(tests: list[str], extra: list[str], env: dict[str, str]) -> str:
    """The failing output of the unmutated run, to show why it failed."""
    proc = subprocess.run([sys.executable, "-m", "pytest", *PYTEST_ARGS, *tests, *extra], cwd=REPO,
                          env=env, capture_output=True, text=True)
    return (proc.stdout + proc.stderr)[-3000:]


def _module_path(name: str) -> Path:
    """sumo_platoon/core/laws.py, core/laws.py, core.laws or sumo_platoon.core.laws."""
    candidates = [Path(name)]
    if not name.endswith(".py"):
        candidates.append(Path(name.replace(".", "/") + ".py"))
    for c in list(candidates):
        candidates.append(Path("sumo_platoon") / c)
    for c in candidates:
        p = c if c.is_absolute() else REPO / c
        if p.is_file():
            return p.resolve()
    raise SystemExit(f"mutate: module {name!r}: no such file (tried {', '.join(map(str, candidates))})")


KEY_FIELDS = ("module", "function", "code", "mutation")


def load_equivalents(path: Path = EQUIVALENT_FILE) -> list[dict]:
    """The [[equivalent]] entries of ``path``, each checked to have its key and reason."""
    if not path.exists():
        return []
    try:
        doc = tomllib.loads(path.read_text())
    except tomllib.TOMLDecodeError as exc:
        raise SystemExit(f"mutate: {path}: not valid TOML ({exc})") from None
    entries = doc.get("equivalent", [])
    for k, e in enumerate(entries):
        missing = {*KEY_FIELDS, "reason"} - set(e)
        unknown = set(e) - {*KEY_FIELDS, "reason"}
        if missing or unknown:
            what = "; ".join(filter(None, [
                missing and f"lacks {', '.join(sorted(missing))}",
                # a line number does not say which mutant once the file is edited
                unknown and f"has unknown {', '.join(sorted(unknown))}"]))
            raise SystemExit(f"mutate: {path}: equivalent entry {k} ({e.get('module', '?')}) {what}"
                             f" (keys: {', '.join(KEY_FIELDS)}, reason)")
    return entries


def entry_key(entry: dict) -> tuple[str, str, str]:
    return (str(entry["function"]), str(entry["code"]), str(entry["mutation"]))


def equivalent_keys(entries: list[dict], rel: str) -> dict[tuple[str, str, str], str]:
    """(function, code, mutation) -> reason, for the entries of module ``rel``."""
    return {entry_key(e): str(e["reason"]) for e in entries if e["module"] == rel}


def stale_entries(entries: list[dict], rel: str, every: list[Mutant]) -> list[dict]:
    """The entries of module ``rel`` that name no mutant of its source (``every``: all of
    them, not a --line selection)."""
    keys = {m.key for m in every}
    return [e for e in entries if e["module"] == rel and entry_key(e) not in keys]


def nearest_site(entry: dict, every: list[Mutant]) -> Mutant | None:
    """The mutant a stale entry most likely meant, to re-key it by hand (never used to
    score): the same mutation on the same code in another function (a move or a rename),
    else the closest code with that mutation in the same function (an edited line)."""
    same = [m for m in every if m.mutation == entry["mutation"]]
    moved = [m for m in same if m.code == entry["code"]]
    if moved:
        return moved[0]
    near = difflib.get_close_matches(entry["code"], [m.code for m in same
                                                     if m.function == entry["function"]],
                                     n=1, cutoff=0.6)
    return next(m for m in same if m.function == entry["function"] and m.code == near[0]) \
        if near else None


def _stale_lines(stale: list[dict], every: list[Mutant] | None = None) -> list[str]:
    out = []
    for e in stale:
        out.append(f"stale equivalent entry (no such mutant): {e['module']}: {e['function']}: "
                   f"{e['mutation']}: {e['code']}")
        m = nearest_site(e, every or [])
        if m is not None:
            out.append(f"    nearest today (line {m.line}): {m.function}: {m.mutation}: {m.code}")
    return out


def check_equivalents(entries: list[dict], root: Path = REPO) -> list[str]:
    """The stale entries of every module the file names (a missing module: all of its),
    each with the nearest site in its module, or else the module it moved to (the same
    code and mutation elsewhere in the package)."""
    out: list[str] = []
    package: dict[str, list[Mutant]] | None = None
    for rel in sorted({e["module"] for e in entries}):
        path = root / rel
        every = mutants(path.read_bytes()) if path.is_file() else []
        for e in stale_entries(entries, rel, every):
            out += _stale_lines([e], every)
            if nearest_site(e, every) is not None:
                continue
            if package is None:  # parsed only once something is stale
                package = {p.relative_to(root).as_posix(): mutants(p.read_bytes())
                           for p in sorted((root / "sumo_platoon").rglob("*.py"))}
            for other, its in package.items():
                m = next((m for m in its if (m.code, m.mutation) == (e["code"], e["mutation"])),
                         None)
                if other != rel and m is not None:
                    out.append(f"    moved to {other} (line {m.line}): {m.function}: "
                               f"{m.mutation}: {m.code}")
                    break
    return out


def _old_names(every: list[Mutant]) -> dict[tuple[int, str], Mutant]:
    """(line, mutation) -> mutant, the mutations numbered per line (the equivalent file's
    key before issue 23), to convert an entry still keyed by line number."""
    out: dict[tuple[int, str], Mutant] = {}
    seen: dict[tuple[int, str], int] = {}
    for m in every:
        base = re.sub(r" #\d+$", "", m.mutation)
        k = seen[(m.line, base)] = seen.get((m.line, base), 0) + 1
        out[(m.line, base if k == 1 else f"{base} #{k}")] = m
    return out


def rekey_line_entries(path: Path = EQUIVALENT_FILE, root: Path = REPO) -> list[str]:
    """Rewrite the entries of ``path`` still keyed by ``line`` (a branch written before
    the re-key) to function and code, read from today's source of their module, which
    must be the source their line numbers were written for. Returns what it did."""
    text = path.read_text()
    entries = tomllib.loads(text).get("equivalent", [])
    blocks = re.split(r"(?m)^(?=\[\[equivalent\]\]\s*$)", text)
    if len(blocks) - 1 != len(entries):
        raise SystemExit(f"mutate: {path}: cannot pair its [[equivalent]] headers with its entries")
    done: list[str] = []
    for k, (block, e) in enumerate(zip(blocks[1:], entries, strict=True), start=1):
        if "line" not in e:
            continue
        source = root / e["module"]
        m = _old_names(mutants(source.read_bytes())).get((int(e["line"]), e["mutation"])) \
            if source.is_file() else None
        if m is None:
            raise SystemExit(f"mutate: {path}: {e['module']} line {e['line']}: no mutant "
                             f"{e['mutation']!r} there; convert this entry by hand")
        keyed = (f"function = {json.dumps(m.function, ensure_ascii=False)}\n"
                 f"code = {json.dumps(m.code, ensure_ascii=False)}\n")
        named = f"mutation = {json.dumps(m.mutation, ensure_ascii=False)}"
        # (functions, not replacement strings: code may hold backslashes)
        block = re.sub(r"(?m)^line = \d+\n", lambda _, text=keyed: text, block, count=1)
        block = re.sub(r"(?m)^mutation = .*$", lambda _, text=named: text, block, count=1)
        blocks[k] = block
        done.append(f"{e['module']}:{e['line']}: {e['mutation']} -> {m.function}: "
                    f"{m.mutation}: {m.code}")
    if done:
        path.write_text("".join(blocks))
    return done


def rekey_moved(path: Path = EQUIVALENT_FILE, root: Path = REPO) -> list[str]:
    """Re-key the stale entries whose code moved to another module unchanged (a file split
    at its seams): the one mutant of the package with the same code and mutation in a
    function of the same name (``Fleet._resize`` -> ``FleetSlots._resize``). Any other
    stale entry stays for a hand re-key. Returns what it did."""
    text = path.read_text()
    entries = tomllib.loads(text).get("equivalent", [])
    blocks = re.split(r"(?m)^(?=\[\[equivalent\]\]\s*$)", text)
    if len(blocks) - 1 != len(entries):
        raise SystemExit(f"mutate: {path}: cannot pair its [[equivalent]] headers with its entries")
    package = {p.relative_to(root).as_posix(): mutants(p.read_bytes())
               for p in sorted((root / "sumo_platoon").rglob("*.py"))}
    done: list[str] = []
    for k, (block, e) in enumerate(zip(blocks[1:], entries, strict=True), start=1):
        if entry_key(e) in {m.key for m in package.get(e["module"], [])}:
            continue
        name = str(e["function"]).rsplit(".", 1)[-1]
        found = [(rel, m) for rel, its in package.items() for m in its
                 if (m.code, m.mutation) == (e["code"], e["mutation"])
                 and m.function.rsplit(".", 1)[-1] == name]
        if len(found) != 1:
            continue
        rel, m = found[0]
        module_line = f"module = {json.dumps(rel)}"
        function_line = f"function = {json.dumps(m.function)}"
        block = re.sub(r"(?m)^module = .*$", lambda _, t=module_line: t, block, count=1)
        block = re.sub(r"(?m)^function = .*$", lambda _, t=function_line: t, block, count=1)
        blocks[k] = block
        done.append(f"{e['module']}: {e['function']} -> {rel}: {m.function}: {m.mutation}: {m.code}")
    if done:
        path.write_text("".join(blocks))
    return done


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    extra: list[str] = []
    if "--" in argv:
        k = argv.index("--")
        argv, extra = argv[:k], argv[k + 1:]
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("module", nargs="?", help="path or dotted name, e.g. core/laws.py or core.laws")
    ap.add_argument("--tests", nargs="+", help="test files or node ids (default: the mapping in TESTS)")
    ap.add_argument("--timeout", type=float, help="per-mutant timeout in s "
                    "(default: 3 x the unmutated run + 10 s)")
    ap.add_argument("--line", type=int, nargs="+", help="only the mutants on these lines")
    ap.add_argument("--list", action="store_true", help="list the mutants and stop")
    ap.add_argument("--check-equivalents", action="store_true",
                    help="report the equivalent file's stale entries (all modules) and stop")
    ap.add_argument("--rekey-line-entries", action="store_true",
                    help="rewrite equivalent entries still keyed by line number (from a branch "
                    "written before the re-key) to function and code, from today's source")
    ap.add_argument("--rekey-moved", action="store_true",
                    help="re-key stale equivalent entries whose code moved unchanged to a "
                    "function of the same name in another module")
    ap.add_argument("-v", "--verbose", action="store_true", help="the diff of every mutant, killed too")
    ap.add_argument("--no-fork", action="store_true",
                    help="one python -m pytest per mutant instead of the fork server")
    args = ap.parse_args(argv)

    if args.rekey_line_entries:
        done = rekey_line_entries()
        print("\n".join(done) if done else "no entry keyed by line number")
        return 0
    if args.rekey_moved:
        done = rekey_moved()
        print("\n".join(done) if done else "no stale entry moved unchanged")
        return 0
    entries = load_equivalents()
    if args.check_equivalents:
        stale = check_equivalents(entries)
        print("\n".join(stale) if stale else f"{EQUIVALENT_FILE.name}: {len(entries)} entries, none stale")
        return 1 if stale else 0
    if args.module is None:
        ap.error("a module is needed (or --check-equivalents)")
    path = _module_path(args.module)
    rel = path.relative_to(REPO).as_posix()
    dotted = rel[:-3].replace("/", ".")
    tests = args.tests or TESTS.get(rel)
    if not tests and not args.list:
        print(f"mutate: no tests mapped to {rel}; pass --tests", file=sys.stderr)
        return 2
    if not args.tests:
        tests = [t for t in tests or [] if (REPO / t.split("::")[0]).exists()]
    source = path.read_bytes()
    everywhere = mutants(source)
    every = [m for m in everywhere if m.line in set(args.line)] if args.line else everywhere
    equivalent = equivalent_keys(entries, rel)
    stale = stale_entries(entries, rel, everywhere)
    if args.list:
        for m in every:
            tag = "  [equivalent]" if m.key in equivalent else ""
            print(f"{rel}:{m.line}: {m.function}: {m.mutation}{tag}\n    {m.code}")
        print(f"{len(every)} mutants", *_stale_lines(stale, everywhere), sep="\n")
        return 0

    digest = _digest(path)

    def _stop(signum, frame):  # kill PID stops a run as Ctrl-C does (and cleans up the same)
        raise KeyboardInterrupt

    signal.signal(signal.SIGTERM, _stop)
    if signal.getsignal(signal.SIGINT) is signal.SIG_IGN:  # started with & from a script
        signal.signal(signal.SIGINT, _stop)
    tmp = Path(tempfile.mkdtemp(prefix="mutate-"))
    results: list[tuple[Mutant, str, float]] = []
    runner = None
    try:
        (tmp / "sitecustomize.py").write_text(SITECUSTOMIZE)
        mutant_file = tmp / "mutant.py"
        env = dict(os.environ, MUTATE_MODULE=dotted, MUTATE_ORIGIN=str(path),
                   MUTATE_SOURCE=str(mutant_file), PYTHONDONTWRITEBYTECODE="1",
                   # the compiled step as plain Python: numba's on-disk cache is keyed by
                   # the module file's stamp, which a mutant served in its place shares,
                   # so a compiled run would execute the unmutated kernels
                   NUMBA_DISABLE_JIT="1",
                   PYTHONPATH=os.pathsep.join([str(tmp), str(REPO), os.environ.get("PYTHONPATH", "")]))
        mutant_file.write_bytes(source)  # the unmutated run goes through the same loader
        runner = Runner(tests, extra, env, fork=not args.no_fork, trace_path=tmp / "lines.json")
        status, base_s = runner.baseline()
        if status != "passed":
            print(f"mutate: the tests fail on the unmutated {rel}:\n{_tail(tests, extra, env)}",
                  file=sys.stderr)
            return 2
        timeout_s = args.timeout or 3 * base_s + 10
        print(f"{rel}: {len(every)} mutants; tests {' '.join(tests)} {' '.join(extra)}: "
              f"{base_s:.1f} s unmutated, timeout {timeout_s:.0f} s", flush=True)
        for k, m in enumerate(every, 1):
            if m.key in equivalent:
                results.append((m, "equivalent", 0.0))
                continue
            mutated = m.apply(source)
            try:
                compile(mutated, str(path), "exec")
            except SyntaxError:
                results.append((m, "invalid", 0.0))
                continue
            mutant_file.write_bytes(mutated)
            nodes = runner.selection(m.line, m.end_line)
            status, secs = runner.run(timeout_s, nodes)
            if _digest(path) != digest:
                raise SystemExit(f"mutate: {rel} changed on disk during the run; stopping")
            verdict = {"failed": "killed", "passed": "survived", "timeout": "timeout"}[status]
            results.append((m, verdict, secs))
            ran = "all tests" if nodes is None else f"{len(nodes)} tests"
            print(f"[{k}/{len(every)}] {verdict:8s} {rel}:{m.line}: {m.mutation} ({ran}, {secs:.1f} s)",
                  flush=True)
            if args.verbose or verdict == "survived":
                print(unified_diff(rel, source, m), flush=True)
    except KeyboardInterrupt:
        print("\nmutate: interrupted; the score below covers the mutants run so far", file=sys.stderr)
    finally:
        if runner is not None:
            runner.close()
        shutil.rmtree(tmp, ignore_errors=True)
        assert _digest(path) == digest, f"{rel} changed on disk"

    _report(rel, source, results, _stale_lines(stale, everywhere))
    return 0


def _report(rel, source, results, stale) -> None:
    count = {v: sum(1 for _, r, _ in results if r == v)
             for v in ("killed", "survived", "timeout", "equivalent", "invalid")}
    survivors = [m for m, r, _ in results if r == "survived"]
    if survivors:
        print(f"\n=== {len(survivors)} survivors ===")
        for m in survivors:
            print(f"--- {rel}:{m.line}: {m.function}: {m.mutation}")
            print(unified_diff(rel, source, m))
    for line in stale:
        print(line)
    scored = count["killed"] + count["timeout"] + count["survived"]
    score = 100.0 * (count["killed"] + count["timeout"]) / scored if scored else float("nan")
    print(f"\n{rel}: killed {count['killed']}, timeout {count['timeout']}, "
          f"survived {count['survived']}, equivalent {count['equivalent']} (not scored), "
          f"invalid {count['invalid']}; score {score:.1f} % of {scored} non-equivalent mutants")


if __name__ == "__main__":
    if sys.argv[1:] == ["--_zygote"]:
        _zygote()
    else:
        sys.exit(main())
