"""tools/mutate.py's keys for equivalent mutants: where a mutant is, in words that survive
edits elsewhere in the file (function and code text, not line numbers), and stale entries
reported rather than silently matching another mutant or none."""

import importlib.util
import sys
from collections import Counter
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]


def _load_tool():
    spec = importlib.util.spec_from_file_location("mutate_tool", REPO / "tools" / "mutate.py")
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module  # dataclasses look their module up by name
    spec.loader.exec_module(module)
    return module


mutate = _load_tool()

SAMPLE = b'''\
LIMIT_M = 2.0


def gap_m(x, y):
    return x - y


class Fleet:
    @staticmethod
    def close(a, b):
        if a < b:
            return a * 2
        return b


    def step(self, v):
        def inner(u):
            return u + 1
        w = v - 1
        w = v - 1
        return inner(w)
'''


def _entry(module, function, code, mutation):
    return {"module": module, "function": function, "code": code, "mutation": mutation,
            "reason": "a sample"}


def _by_key(source):
    return {m.key: m for m in mutate.mutants(source)}


def test_a_mutant_is_named_by_its_innermost_def_or_class_and_its_lines_stripped_source():
    keys = _by_key(SAMPLE)
    assert keys[("<module>", "LIMIT_M = 2.0", "`2.0` -> `2.02`")].line == 1
    assert keys[("gap_m", "return x - y", "`-` -> `+`")].line == 5
    assert keys[("Fleet.close", "if a < b:", "`<` -> `<=`")].line == 11
    assert keys[("Fleet.close", "return a * 2", "`2` -> `3`")].line == 12
    # a def inside a method: qualified by both
    assert keys[("Fleet.step.inner", "return u + 1", "`+` -> `-`")].line == 18
    assert keys[("Fleet.step", "return inner(w)", "return value -> None")].line == 21


def test_two_lines_that_read_alike_in_one_function_are_numbered_in_source_order():
    keys = _by_key(SAMPLE)
    assert keys[("Fleet.step", "w = v - 1", "`-` -> `+`")].line == 19
    assert keys[("Fleet.step", "w = v - 1", "`-` -> `+` #2")].line == 20
    assert ("Fleet.step", "w = v - 1", "`-` -> `+` #3") not in keys
    every = mutate.mutants(SAMPLE)
    assert len({m.key for m in every}) == len(every)  # each mutant its own key


def test_a_key_still_matches_its_mutant_after_the_lines_above_it_move():
    entries = [_entry("m.py", "Fleet.close", "if a < b:", "`<` -> `<=`"),
               _entry("m.py", "Fleet.step", "w = v - 1", "`-` -> `+` #2")]
    shifted = b"import math\n\n\n" + SAMPLE.replace(b"    def step", b"    # why\n    def step")
    for source, lines in ((SAMPLE, (11, 20)), (shifted, (14, 24))):
        every = mutate.mutants(source)
        assert mutate.stale_entries(entries, "m.py", every) == []
        equivalent = mutate.equivalent_keys(entries, "m.py")
        assert sorted(m.line for m in every if m.key in equivalent) == list(lines)


def test_an_entry_whose_line_was_edited_or_moved_to_another_function_is_stale():
    entries = [_entry("m.py", "Fleet.close", "if a < b:", "`<` -> `<=`"),
               _entry("m.py", "gap_m", "return x - y", "`-` -> `+`"),
               _entry("other.py", "gap_m", "return x + y", "`+` -> `-`")]  # another module's
    edited = SAMPLE.replace(b"if a < b:", b"if a < b - 0.5:")
    stale = mutate.stale_entries(entries, "m.py", mutate.mutants(edited))
    assert stale == [entries[0]]
    moved = SAMPLE.replace(b"def gap_m(x, y)", b"def gap_of_m(x, y)")
    assert mutate.stale_entries(entries, "m.py", mutate.mutants(moved)) == [entries[1]]
    assert mutate.stale_entries(entries, "m.py", mutate.mutants(SAMPLE)) == []
    assert "Fleet.close: `<` -> `<=`: if a < b:" in mutate._stale_lines(stale)[0]
    # a hint to re-key by hand: the edited line's nearest code, the moved line's new function
    hint = mutate._stale_lines(stale, mutate.mutants(edited))
    assert hint[1] == "    nearest today (line 11): Fleet.close: `<` -> `<=`: if a < b - 0.5:"
    hint = mutate._stale_lines([entries[1]], mutate.mutants(moved))
    assert hint[1] == "    nearest today (line 5): gap_of_m: `-` -> `+`: return x - y"
    gone = _entry("m.py", "Fleet.close", "return a - b", "`-` -> `+`")  # no such code left
    assert mutate._stale_lines([gone], mutate.mutants(SAMPLE)) == [
        "stale equivalent entry (no such mutant): m.py: Fleet.close: `-` -> `+`: return a - b"]


def test_an_entry_keyed_by_line_number_is_refused_with_its_module(tmp_path):
    path = tmp_path / "eq.toml"
    path.write_text('[[equivalent]]\nmodule = "m.py"\nline = 11\nmutation = "`<` -> `<=`"\n'
                    'reason = "old form"\n')
    with pytest.raises(SystemExit, match=r"entry 0 \(m.py\) lacks code, function; "
                                         r"has unknown line"):
        mutate.load_equivalents(path)
    path.write_text('[[equivalent]]\nmodule = "m.py"\nfunction = "f"\ncode = "x"\n'
                    'mutation = "`<` -> `<=`"\nreason = "a sample"\n')
    assert mutate.entry_key(mutate.load_equivalents(path)[0]) == ("f", "x", "`<` -> `<=`")


def test_every_entry_of_the_equivalent_file_names_one_mutant_of_todays_code():
    entries = mutate.load_equivalents()
    assert len(entries) >= 150
    assert mutate.check_equivalents(entries) == []
    twice = [k for k, n in Counter((e["module"], *mutate.entry_key(e)) for e in entries).items()
             if n > 1]
    assert twice == []


def test_a_mutant_runs_the_tests_of_its_lines_fastest_first_and_everything_for_an_import_line():
    doc = {"lines": {"": [1, 2], "t.py::slow": [5, 6, 7], "t.py::quick": [6], "t.py::mid": [7, 9]},
           "seconds": {"t.py::slow": 9.0, "t.py::quick": 0.1, "t.py::mid": 1.0}}
    at_import, by_line, rank = mutate.line_index(doc)
    assert at_import == {1, 2}
    assert by_line == {5: ["t.py::slow"], 6: ["t.py::quick", "t.py::slow"],
                       7: ["t.py::mid", "t.py::slow"], 9: ["t.py::mid"]}
    runner = mutate.Runner(["t.py"], [], {}, fork=False, trace_path=Path("unused"))
    runner.at_import, runner.by_line, runner.rank = at_import, by_line, rank
    assert runner.selection(6, 7) == ["t.py::quick", "t.py::mid", "t.py::slow"]
    assert runner.selection(9, 9) == ["t.py::mid"]
    assert runner.selection(2, 5) is None  # a line run at import: every test
    assert runner.selection(11, 12) is None  # run by no test: every test
    # equal times keep the order the tests ran in
    tie = {"lines": {"t.py::b": [3], "t.py::a": [3]}, "seconds": {"t.py::b": 1.0, "t.py::a": 1.0}}
    assert mutate.line_index(tie)[1][3] == ["t.py::b", "t.py::a"]


def test_the_check_names_the_module_a_stale_entrys_code_moved_to(tmp_path):
    package = tmp_path / "sumo_platoon"
    package.mkdir()
    (package / "fleet.py").write_text("def step(v):\n    return v\n")
    (package / "slots.py").write_bytes(SAMPLE)  # Fleet.close moved here
    entries = [_entry("sumo_platoon/fleet.py", "Fleet.close", "if a < b:", "`<` -> `<=`"),
               _entry("sumo_platoon/slots.py", "gap_m", "return x - y", "`-` -> `+`")]
    assert mutate.check_equivalents(entries, tmp_path) == [
        "stale equivalent entry (no such mutant): sumo_platoon/fleet.py: Fleet.close: "
        "`<` -> `<=`: if a < b:",
        "    moved to sumo_platoon/slots.py (line 11): Fleet.close: `<` -> `<=`: if a < b:"]
    assert mutate.check_equivalents(entries[1:], tmp_path) == []


def test_an_entry_from_before_the_rekey_is_rewritten_from_its_line_and_the_rest_kept(tmp_path):
    (tmp_path / "m.py").write_bytes(SAMPLE)
    path = tmp_path / "eq.toml"
    path.write_text(
        "# a comment kept\n\n"
        '[[equivalent]]\nmodule = "m.py"\nline = 20\nmutation = "`-` -> `+`"\nreason = "old"\n\n'
        '[[equivalent]]\nmodule = "m.py"\nfunction = "gap_m"\ncode = "return x - y"\n'
        'mutation = "`-` -> `+`"\nreason = "new"\n')
    done = mutate.rekey_line_entries(path, tmp_path)
    # line 20's own first `-` is the second of two lines that read alike in Fleet.step
    assert done == ["m.py:20: `-` -> `+` -> Fleet.step: `-` -> `+` #2: w = v - 1"]
    entries = mutate.load_equivalents(path)
    assert [mutate.entry_key(e) for e in entries] == [
        ("Fleet.step", "w = v - 1", "`-` -> `+` #2"), ("gap_m", "return x - y", "`-` -> `+`")]
    assert [e["reason"] for e in entries] == ["old", "new"]
    assert path.read_text().startswith("# a comment kept\n")
    assert mutate.rekey_line_entries(path, tmp_path) == []  # nothing left to do
    path.write_text('[[equivalent]]\nmodule = "m.py"\nline = 3\nmutation = "`<` -> `<=`"\n'
                    'reason = "no such mutant on line 3"\n')
    with pytest.raises(SystemExit, match=r"m.py line 3: no mutant '`<` -> `<=`' there"):
        mutate.rekey_line_entries(path, tmp_path)


def test_an_entry_whose_code_moved_to_a_method_of_the_same_name_elsewhere_is_rekeyed(tmp_path):
    package = tmp_path / "sumo_platoon"
    package.mkdir()
    (package / "fleet.py").write_text("def step(v):\n    return v\n")
    (package / "slots.py").write_bytes(SAMPLE.replace(b"class Fleet:", b"class FleetSlots:"))
    path = tmp_path / "eq.toml"
    path.write_text(
        '[[equivalent]]\nmodule = "sumo_platoon/fleet.py"\nfunction = "Fleet.close"\n'
        'code = "if a < b:"\nmutation = "`<` -> `<=`"\nreason = "moved"\n\n'
        # the same code and mutation, but no function of that name: left for a hand re-key
        '[[equivalent]]\nmodule = "sumo_platoon/fleet.py"\nfunction = "Fleet.open"\n'
        'code = "if a < b:"\nmutation = "`<` -> `<=`"\nreason = "renamed"\n')
    done = mutate.rekey_moved(path, tmp_path)
    assert done == ["sumo_platoon/fleet.py: Fleet.close -> sumo_platoon/slots.py: "
                    "FleetSlots.close: `<` -> `<=`: if a < b:"]
    entries = mutate.load_equivalents(path)
    assert [(e["module"], e["function"], e["reason"]) for e in entries] == [
        ("sumo_platoon/slots.py", "FleetSlots.close", "moved"),
        ("sumo_platoon/fleet.py", "Fleet.open", "renamed")]
    assert mutate.rekey_moved(path, tmp_path) == []  # nothing left that it can re-key
