"""The safety benchmark set (issue 22, item 6): scenarios/safety/ with the plugin and, as
the baseline, the same CAVs on SUMO's CACC (tools/safety_bench.py).

Each scenario's test asserts the issue's targets on real SUMO runs: 0 collisions; no more
emergency warnings than the baseline; every CAV driven >= 95 % of its moving time; platoons
<= n with unique member numbers, on every scenario; the controller authority reported. The
mean CAV trip time within 5 % of the baseline is a test of its own: the scenarios the engine
misses it on are marked xfail (strict=False) with the numbers measured when the mark was
set: remove a mark once its scenario passes. The runs are shared: one
module-scoped fixture runs every selected scenario (two at a time) once.

The measuring functions are also tested by hand on small tables (both sides of each check),
and the baseline itself is checked: plain SUMO with CACC CAVs has 0 collisions everywhere.
"""

from __future__ import annotations

import importlib.util
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import pandas as pd
import pytest
from conftest import ForkedSubprocess

ROOT = Path(__file__).resolve().parent.parent


def _tool(name: str):
    spec = importlib.util.spec_from_file_location(name, ROOT / "tools" / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module  # dataclasses look their module up by name
    spec.loader.exec_module(module)
    return module


bench = _tool("safety_bench")
build_nets = _tool("build_safety_nets")
build_networks = _tool("build_networks")

# The trip-time target, where the engine misses it (measured on this session's engine,
# tools/safety_bench.py; p = plugin, b = baseline, SUMO's CACC). Every other target holds on
# every scenario, unmarked.
# scenarios whose trip-time target is known to fail, with why (none today: busstops holds at
# 1.046, seeds 1-7 and 100 give 1.045-1.0499; its thin margin and cause are in docs/engine.md)
TRIP_TIME_FAILS: dict[str, str] = {}
SAFETY_TARGETS = ("collisions", "emergency", "driven", "platoons")
NAMES = bench.scenario_names()
SHARED_RUN_TESTS = ("test_safety_targets", "test_trip_time_within_5_percent_of_sumos_cacc",
                    "test_the_baseline_is_clean")


def _param(name: str):
    marks = ([pytest.mark.xfail(strict=False, reason=TRIP_TIME_FAILS[name])]
             if name in TRIP_TIME_FAILS else [])
    return pytest.param(name, marks=marks, id=name)


@pytest.fixture(scope="module")
def results(request, tmp_path_factory) -> dict:
    """Every scenario this session selected, run once (two at a time)."""
    wanted = []
    for item in request.session.items:
        callspec = getattr(item, "callspec", None)
        name = callspec.params.get("name") if callspec else None
        if (item.module.__name__ == request.module.__name__ and name not in wanted
                and getattr(item, "originalname", "") in SHARED_RUN_TESTS):
            wanted.append(name)
    work = tmp_path_factory.mktemp("safety")
    # the plugin's runs (tools/safety_bench.py run_plugin: python -m sumo_platoon run) are
    # forked from conftest's warm server rather than started as fresh interpreters
    with pytest.MonkeyPatch.context() as mp, ThreadPoolExecutor(max_workers=2) as pool:
        mp.setattr(bench, "subprocess", ForkedSubprocess())
        return dict(zip(wanted, pool.map(lambda n: bench.bench_scenario(n, work), wanted),
                        strict=True))


def test_the_set_has_the_issues_scenarios():
    assert set(NAMES) >= {"onramp", "closure", "lanedrop", "vss_inline", "vss_file", "busstops",
                          "arterial", "sublane", "roundabout", "ring", "junction_turns",
                          "mixed_trucks"}


@pytest.mark.parametrize("name", build_nets.network_names())
def test_shipped_network_equals_fresh_build(name, tmp_path):
    shipped = bench.SAFETY_DIR / name / f"{name}.net.xml"
    fresh = build_nets.build(name, tmp_path / f"{name}.net.xml")
    assert build_networks.normalised_text(fresh) == build_networks.normalised_text(shipped), (
        f"{shipped} is stale: run python tools/build_safety_nets.py {name}")


@pytest.mark.parametrize("name", NAMES)
def test_every_scenario_has_cavs_a_step_an_end_and_a_tripinfo(name):
    cfg = bench.sumocfg_of(name)
    assert bench.step_length_s(cfg) == 0.1
    assert bench._cfg_value(cfg, "end") is not None
    assert bench._cfg_value(cfg, "tripinfo-output") is not None
    cavs = bench.cav_vtypes(bench.cfg_files(cfg, "route-files"))
    assert cavs and all(1 <= n <= 10 for n in cavs.values())


def _describe(name, r) -> str:
    p, b = r.plugin, r.baseline
    share = p.driven_share
    return (f"{name}: collisions {p.collisions} (b {b.collisions}), emergency "
            f"warnings {p.emergency_warnings} (b {b.emergency_warnings}), lowest driven share "
            f"{share.min() if len(share) else float('nan'):.3f}, largest platoon "
            f"{p.largest_platoon} (excess over n {p.platoon_excess}, duplicate states "
            f"{p.duplicate_members}), trip ratio {r.trip_ratio:.3f} "
            f"({len(p.trip_times_s)} / {len(b.trip_times_s)} CAVs arrived)")


@pytest.mark.parametrize("name", NAMES)
def test_safety_targets(name, results):
    """0 collisions, no more emergency warnings than SUMO's CACC, every CAV driven >= 95 %
    of its moving time, platoons <= n with unique members: on every scenario."""
    r = results[name]
    assert r.plugin is not None, f"{name}: the plugin did not run: {r.error}"
    targets = r.targets()
    failed = [k for k in SAFETY_TARGETS if not targets[k]]
    assert not failed, f"fails {failed}: {_describe(name, r)}"
    authority = r.plugin.authority
    assert authority is not None and 0.85 < authority <= 1.0, _describe(name, r)


@pytest.mark.parametrize("name", [_param(n) for n in NAMES])
def test_trip_time_within_5_percent_of_sumos_cacc(name, results):
    r = results[name]
    assert r.plugin is not None, f"{name}: the plugin did not run: {r.error}"
    assert r.targets()["trip_time"], _describe(name, r)


@pytest.mark.parametrize("name", NAMES)
def test_the_baseline_is_clean(name, results):
    """The reference: SUMO's CACC on the same files has no collision and its CAVs arrive."""
    b = results[name].baseline
    assert b.collisions == 0
    assert len(b.trip_times_s) > 0


# ---- the measures by hand ---------------------------------------------------------------

def _events(rows):
    return pd.DataFrame(rows, columns=["time_s", "vehicle", "platoon", "role", "member", "event"])


def test_platoon_replay_follows_a_join_then_the_old_platoons_dissolve():
    events = _events([
        (0, "a", 0, "free", 1, "form"), (0, "b", 1, "free", 1, "form"),
        (1, "b", 0, "follower", 2, "join"), (1, "b", 1, "none", 0, "dissolve"),
        (2, "a", 0, "leader", 2, "unstable"),  # a finding, not a membership
    ])
    assert bench.platoon_limits(events, {"a": 4, "b": 4}) == (2, -2, 0)


def test_platoon_replay_counts_a_member_number_held_twice_and_a_size_above_n():
    events = _events([
        (0, "a", 0, "leader", 1, "form"), (0, "b", 0, "follower", 2, "join"),
        (0, "c", 0, "follower", 3, "join"),
        (1, "d", 0, "follower", 2, "join"),  # two members 2 from t = 1
        (2, "c", 0, "free", 1, "leave"),
    ])
    largest, excess, duplicates = bench.platoon_limits(events, {"a": 3})
    assert (largest, excess, duplicates) == (4, 1, 2)  # the states at t = 1 and t = 2
    assert bench.platoon_limits(events.iloc[:3], {"a": 3}) == (3, 0, 0)


def test_driven_share_counts_only_moving_steps():
    fcd = pd.DataFrame({"time_s": [0.0, 0.1, 0.2, 0.3, 0.0, 0.1],
                        "vehicle": ["c", "c", "c", "c", "h", "h"],
                        "type": ["cav", "cav@c", "cav", "cav", "human", "human"],
                        "speed_mps": [5.0, 5.0, 0.0, 5.0, 5.0, 5.0]})
    log = pd.DataFrame({"time_s": [0.0, 0.2, 0.3], "vehicle": ["c", "c", "c"]})
    share = bench.driven_shares(log, fcd, {"cav"}, 0.1)
    # moving at 0.0, 0.1 (a clone's type), 0.3; driven at 0.0 and 0.3; the stand at 0.2 is out
    assert share.to_dict() == pytest.approx({"c": 2 / 3})


def test_cacc_copy_changes_only_the_cav_vtypes(tmp_path):
    src = tmp_path / "r.rou.xml"
    src.write_text('<routes><vType id="cav"><param key="platoon.n" value="3"/></vType>'
                   '<vType id="human"/></routes>')
    assert bench.cav_vtypes([src]) == {"cav": 3}
    assert bench.write_cacc_copy(src, tmp_path / "c.xml", {"cav"}) == 1
    text = (tmp_path / "c.xml").read_text()
    assert 'id="cav" carFollowModel="CACC"' in text and 'id="human" />' in text
    assert bench.write_cacc_copy(src, tmp_path / "none.xml", {"other"}) == 0
    assert not (tmp_path / "none.xml").exists()


def test_emergency_warnings_are_warning_lines_only(tmp_path):
    log = tmp_path / "sumo.log"
    log.write_text("Warning: Vehicle 'a' performs emergency braking with decel=9\n"
                   "Warning: Vehicle 'b' performs emergency stop at the end of lane 'x'\n"
                   "Warning: Teleporting vehicle 'c'\n Emergency Stops: 1\n")
    assert bench.emergency_warnings(log) == 2


def test_trip_target_needs_the_same_arrivals_and_5_percent():
    def side(times):
        return bench.Side(0, 0, pd.Series(times, dtype=float))
    base = side({"a": 100.0, "b": 100.0})
    ok = bench.Side(0, 0, pd.Series({"a": 104.0, "b": 104.0}), pd.Series({"a": 1.0}), 2, 0, 0)
    assert bench.Result("x", ok, base, 4).targets() == dict.fromkeys(bench.TARGETS, True)
    slow = bench.Side(0, 0, pd.Series({"a": 106.0, "b": 106.0}), pd.Series({"a": 1.0}), 2, 0, 0)
    assert not bench.Result("x", slow, base, 4).targets()["trip_time"]
    lost = bench.Side(0, 0, pd.Series({"a": 100.0}), pd.Series({"a": 1.0}), 2, 0, 0)
    assert not bench.Result("x", lost, base, 4).targets()["trip_time"]
    assert bench.Result("x", None, base, 4, "refused").targets() == dict.fromkeys(bench.TARGETS,
                                                                                  False)


def test_write_docs_replaces_only_the_marked_section(tmp_path):
    doc = tmp_path / "engine.md"
    doc.write_text(f"before\n{bench.BEGIN_MARK}\nold\n{bench.END_MARK}\nafter\n")
    bench.write_docs("| new |\n", doc)
    assert doc.read_text() == f"before\n{bench.BEGIN_MARK}\n| new |\n{bench.END_MARK}\nafter\n"
    doc.write_text("no markers\n")
    with pytest.raises(ValueError, match="safety-bench:begin"):
        bench.write_docs("| new |\n", doc)
