"""The pre-check: violated stability conditions and an unsafe start are named before a run.

Independent answers: the paper's section 5.1 verdicts (lambda 0.3 violates Eq. 18 only),
|B/A| of Eq. 24 written out here on a dense grid, and equilibrium gaps by hand.
"""

from __future__ import annotations

import dataclasses
import json
import textwrap
from pathlib import Path

import numpy as np
import pytest

from sumo_platoon.errors import ScenarioError, SumoPlatoonError
from sumo_platoon.params import CSGains, VehicleParams
from sumo_platoon.precheck import (
    PRECHECKS,
    StabilityPrecheckError,
    check_before_run,
    enforce,
    precheck,
    precheck_messages,
    precheck_platoons,
)
from sumo_platoon.presets import PRESETS
from sumo_platoon.scenario import load_scenario
from sumo_platoon.stability import stability_report

ROOT = Path(__file__).resolve().parent.parent


def test_unstable_instance_violates_eq18_only_as_the_paper_says():
    findings = precheck_platoons([PRESETS["unstable-5.1"]], 20.0)
    assert [f.condition for f in findings] == ["prop4_ex_head_to_tail", "prop5_hybrid"]
    assert findings[0].message == ("platoon 0 (hybrid, n=5): Eq. 18 (Prop. 4, ex-head-to-tail) "
                                   "violated at w = 0.855 rad/s, margin -0.237")
    f = findings[0]
    assert f.platoon == 0 and f.equation == "Eq. 18" and f.severity == "warning"
    assert f.worst_frequency_rad_s == pytest.approx(0.855, abs=5e-4)
    assert f.margin == pytest.approx(-0.237, abs=5e-4)
    assert "binding: Eq. 18" in findings[1].message


@pytest.mark.parametrize("name", sorted(PRESETS))
def test_paper_presets_other_than_the_unstable_one_pass(name):
    findings = precheck_platoons([PRESETS[name]], 25.0)
    assert bool(findings) == (name == "unstable-5.1"), precheck_messages(findings)


def test_definition4_is_not_counted_for_hybrid_although_it_fails():
    # Appendix B: no hybrid platoon is head-to-tail string stable (Definition 4)
    report = stability_report(PRESETS["stable-5.1"])
    assert report.check("definition4_head_to_tail").status == "fails"
    assert "definition4_head_to_tail" not in PRECHECKS["hybrid"]
    assert precheck_platoons([PRESETS["stable-5.1"]], 25.0) == []


def test_cs_eq14_violation_matches_a_hand_written_ratio():
    gains = CSGains(q1=0.4, q3=0.0, q4=0.6, lam=0.1)
    params = PRESETS["cs-5.2"].with_(cs=gains)
    (f,) = precheck_platoons([params], 20.0)
    assert f.condition == "prop3_spacing_error" and f.equation == "Eq. 14"
    # Eq. 24 with phi = 0.5 s: A = (1+q3) z^2 (1 + phi z) + (q1+lam+q4+q3 lam) z + (q1+q4) lam,
    # B = z^2 + (q1+lam) z + q1 lam
    w = np.linspace(0.01, 5.0, 200_001)
    z = 1j * w
    a = z**2 * (1 + 0.5 * z) + (0.4 + 0.1 + 0.6) * z + (0.4 + 0.6) * 0.1
    b = z**2 + 0.5 * z + 0.04
    ratio = np.abs(b / a)
    assert f.margin == pytest.approx(1 - ratio.max(), abs=1e-6)
    assert f.worst_frequency_rad_s == pytest.approx(w[ratio.argmax()], abs=1e-3)
    assert f.message.startswith("platoon 0 (cs, n=5): Eq. 14 (Prop. 3, string stability on "
                                "spacing error) violated at w = ")


def test_ctg_follower_time_gap_too_small_violates_definition5():
    findings = precheck_platoons([PRESETS["ctg-r2-5.2"].with_(follower_time_gap_s=0.0)], 20.0)
    assert [f.condition for f in findings] == ["definition5_exact"]
    assert findings[0].margin < 0 and "Eq. 17" in findings[0].message


def test_local_instability_is_named_without_a_frequency():
    params = PRESETS["stable-5.1"].with_(cs=CSGains(q1=0.4, q3=0.9, q4=0.6, lam=-0.5))
    f = precheck_platoons([params], 20.0)[0]
    assert f.condition == "prop1_local_cs" and f.worst_frequency_rad_s is None
    assert f.message == ("platoon 0 (hybrid, n=5): Eq. 11 (Prop. 1, local stability on spacing "
                         "error) violated, margin -0.5")


def test_second_platoon_is_named_by_its_index():
    findings = precheck_platoons([PRESETS["stable-5.1"], PRESETS["unstable-5.1"].with_(size=4)])
    assert {f.platoon for f in findings} == {1}
    assert findings[0].message.startswith("platoon 1 (hybrid, n=4): Eq. 18")


def test_equilibrium_bumper_gap_by_hand():
    # platoon 0: 12 m vehicles; platoon 1 (chained, CS): 4 m vehicles, standstill gap 0.
    # p1.v1 keeps L + d + v g = 4 + 0 + v 0.1 front to front behind a 12 m vehicle:
    # bumper gap -8 m at 0 m/s, -8 + 2.5 = -5.5 m at 25 m/s, > 0 only above 80 m/s.
    trucks = PRESETS["hybrid-5.2"].with_(vehicle=VehicleParams(length_m=12.0, standstill_gap_m=1.0))
    cars = PRESETS["cs-5.2"].with_(size=3, vehicle=VehicleParams(length_m=4.0, standstill_gap_m=0.0))
    for speed, gap in ((0.0, -8.0), (25.0, -5.5)):
        (f,) = precheck_platoons([trucks, cars], speed)
        assert f.condition == "equilibrium_gap" and f.severity == "error"
        assert f.platoon == 1 and f.margin == pytest.approx(gap)
        assert "p1.v1 behind p0.v5" in f.message and f"{gap:g} m" in f.message
    assert precheck_platoons([trucks, cars], 81.0) == []
    # unchained, each platoon has its own vehicle 0 of its own length: the gap is d + v g >= 0,
    # zero at standstill for d = 0 (flagged), positive once moving
    (f,) = precheck_platoons([trucks, cars], 0.0, chained=False)
    assert f.margin == 0.0 and "p1.v1 behind p1.v0" in f.message
    assert precheck_platoons([trucks, cars], 1.0, chained=False) == []


def test_enforce_warnings_only_with_strict_errors_always():
    warn = precheck_platoons([PRESETS["unstable-5.1"]], 20.0)
    enforce(warn)  # a warning alone does not refuse
    with pytest.raises(StabilityPrecheckError) as info:
        enforce(warn, strict=True)
    assert isinstance(info.value, SumoPlatoonError)
    text = str(info.value)
    assert "\n" not in text and "Eq. 18" in text and "margin -0.237" in text
    assert info.value.findings == tuple(warn)
    gap = precheck_platoons([PRESETS["cs-5.2"].with_(vehicle=VehicleParams(standstill_gap_m=0.0))])
    with pytest.raises(StabilityPrecheckError, match="bumper gap"):
        enforce(gap, strict=False)
    enforce([], strict=True)


def _scenario(tmp_path, body: str):
    path = tmp_path / "s.toml"
    path.write_text(textwrap.dedent(f"""
        name = "pre"
        network = "{ROOT / 'networks' / 'corridor.net.xml'}"
        start_position_m = 800.0
    """) + textwrap.dedent(body))
    return load_scenario(path)


def test_scenario_precheck_uses_the_profile_initial_speed(tmp_path):
    sc = _scenario(tmp_path, """
        [[platoon]]
        preset = "unstable-5.1"
        [[platoon]]
        system = "cs"
        n = 3
        vehicle = { length_m = 4.0, standstill_gap_m = 0.0 }
        [leader]
        kind = "profile"
        profile = { name = "constant", speed = 10.0 }
    """)
    findings = precheck(sc)
    assert [(f.platoon, f.condition) for f in findings] == [
        (0, "prop4_ex_head_to_tail"), (0, "prop5_hybrid"), (1, "equilibrium_gap"),
        (0, "discrete_ex_head_to_tail")]  # the loop as run, after the continuous checks
    # p1.v1 behind the 5 m tail of platoon 0: 4 + 0 + 10 * 0.1 - 5 = 0 m
    assert findings[2].margin == pytest.approx(0.0, abs=1e-12)
    assert "at the initial speed 10 m/s" in findings[2].message
    lines: list[str] = []
    with pytest.raises(StabilityPrecheckError):
        check_before_run(sc, strict=False, warn=lines.append)
    assert len(lines) == 4 and lines[0].startswith("warning: platoon 0 (hybrid, n=5): Eq. 18")
    assert lines[2].startswith("error: platoon 1 (cs, n=3): equilibrium bumper gap")


def test_shipped_scenarios_pass_except_two():
    # unstable-5.1 by design; sumo-leader drops a_0 from the laws (exogenous_acceleration_known
    # = false), and then Eq. 18 fails for the hybrid-5.2 gains (|a_5/a_0| = 1.09, exact)
    warned = {"unstable-5.1", "sumo-leader"}
    # the hybrid-5.2 / stable-5.1 gains as run (0.1 s, ZOH lag) amplify the tail by 0.19 %
    # at 0.57 rad/s (stability/discrete.py; the continuous model peaks at 1.0000)
    sampled = {"background-traffic", "scenario1-hybrid", "scenario2-hybrid", "stable-5.1",
               "two-platoon-hybrid"}
    for path in sorted((ROOT / "scenarios").glob("*.toml")):
        findings = precheck(load_scenario(path))
        expected = {"prop4_ex_head_to_tail", "prop5_hybrid"} if path.stem in warned else set()
        if path.stem in warned | sampled:
            expected = expected | {"discrete_ex_head_to_tail"}
        assert {f.condition for f in findings} == expected, (path.name, precheck_messages(findings))


def test_euler_lag_with_a_step_longer_than_phi_is_an_error(tmp_path):
    body = """
        [[platoon]]
        preset = "hybrid-5.2"
        vehicle = { actuation_lag_s = 0.05 }
    """
    # the loader refuses it at once, naming the key (scenario/loader.py _check_lag) ...
    with pytest.raises(ScenarioError, match=r"platoon\[0\]\.vehicle\.actuation_lag_s: "
                                            r"lag_method 'euler', step_s = 0.1 s, phi = 0.05 s"):
        _scenario(tmp_path, 'lag_method = "euler"\n' + body)
    # ... and the pre-check still catches a Scenario built in code, past the loader
    sc = dataclasses.replace(_scenario(tmp_path, body), lag_method="euler")
    (f,) = precheck(sc)
    # alpha = 1 - dt / phi = 1 - 0.1 / 0.05 = -1: the lag state flips sign every step
    assert f.condition == "euler_lag_step" and f.severity == "error" and f.margin == -1.0
    assert "step_s = 0.1 s > phi = vehicle.actuation_lag_s = 0.05 s" in f.message
    with pytest.raises(StabilityPrecheckError, match="lag_method 'euler'"):
        enforce([f])
    ok = _scenario(tmp_path, """
        lag_method = "euler"
        [[platoon]]
        preset = "hybrid-5.2"
    """)
    assert precheck(ok) == []  # dt = 0.1 s <= phi = 0.5 s


def test_eq18_without_a_bound_is_named_and_serialisable():
    # q3 = 0: |A| < |B| at high frequency, so Eq. 18's bound |C| / (|A| - |B|) does not exist
    params = PRESETS["stable-5.1"].with_(cs=CSGains(q1=0.4, q3=0.0, q4=0.6, lam=0.1))
    by_name = {f.condition: f for f in precheck_platoons([params], 20.0)}
    assert set(by_name) == {"prop3_spacing_error", "prop4_ex_head_to_tail", "prop5_hybrid"}
    f = by_name["prop4_ex_head_to_tail"]
    assert f.margin == float("-inf") and "margin -inf (|A| <= |B|" in f.message
    assert json.loads(json.dumps(f.as_dict(), allow_nan=False))["margin"] == "-inf"


def test_a0_unknown_is_said_in_the_message():
    params = PRESETS["hybrid-5.2"].with_(exogenous_acceleration_known=False)
    f = precheck_platoons([params], 25.0)[0]
    assert f.condition == "prop4_ex_head_to_tail" and "a_0 unknown" in f.message


def test_sumocfg_path_checks_gaps_at_the_declared_leader_speed():
    cfg = ROOT / "scenarios" / "user_sumocfg_example" / "example.sumocfg"
    sc = load_scenario(cfg, ["platoon[1].vehicle.standstill_gap_m=0"])
    # SUMO decides the speeds on a user's configuration: the gaps are judged at standstill,
    # where CS members keep d = 0 m, the vehicles' bumpers touching
    found = precheck(sc)
    (f,) = [x for x in found if x.condition == "equilibrium_gap"]
    assert f.platoon == 1 and f.margin == 0.0 and "at standstill" in f.message
    # the hybrid platoons of 10 as run (0.1 s, ZOH lag) amplify the tail by 3.9 %, which the
    # continuous model (1.0000) does not show (stability/discrete.py)
    assert {x.condition for x in found} - {"equilibrium_gap"} == {"discrete_ex_head_to_tail"}
    (g,) = precheck_platoons([s.params for s in sc.platoons], None, sc.chained)
    assert g.margin == f.margin
