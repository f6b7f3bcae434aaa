"""Each distinct stability finding is one line, with the platoons (or vTypes) it concerns,
and names the size checked: on a user's sumocfg the CAV vType, at its largest platoon."""

from __future__ import annotations

from conftest import SCENARIOS

from sumo_platoon.precheck import precheck, precheck_messages, precheck_platoons
from sumo_platoon.presets import preset
from sumo_platoon.scenario import load_scenario


def _unstable(n: int):
    return preset("hybrid-5.2").with_(size=n).with_(
        vehicle=preset("hybrid-5.2").vehicle.__class__(
            **{**preset("hybrid-5.2").vehicle.__dict__, "actuation_lag_s": 0.8}))


def test_the_same_finding_of_three_platoons_is_one_line_that_counts_them():
    same = [_unstable(5)] * 3
    findings = precheck_platoons(same, chained=False)
    conditions = {f.condition for f in findings}
    assert len(findings) == 3 * len(conditions) >= 3
    lines = precheck_messages(findings)
    assert len(lines) == len(conditions)
    for line in lines:
        assert line.startswith("warning: platoons 0, 1, 2 (hybrid, n=5): "), line
        assert line.endswith("(the same finding for 3 platoons)"), line


def test_a_platoon_of_another_size_or_a_single_one_keeps_its_own_line():
    findings = precheck_platoons([_unstable(5), _unstable(5), _unstable(3)], chained=False)
    lines = precheck_messages(findings)
    eq18 = [ln for ln in lines if "Eq. 18 (Prop. 4" in ln]
    assert any(ln.startswith("warning: platoons 0, 1 (hybrid, n=5): ") for ln in eq18)
    assert any(ln.startswith("warning: platoon 2 (hybrid, n=3): ") and "same finding" not in ln
               for ln in eq18), eq18
    one = precheck_platoons([_unstable(5)])
    assert precheck_messages(one) == [f"warning: {f.message}" for f in one]


def test_a_sumocfg_finding_names_its_vtype_and_the_size_checked():
    sc = load_scenario(SCENARIOS / "flow_corridor" / "flow.sumocfg")
    lines = precheck_messages(precheck(sc))
    assert lines and not any("platoon 0" in ln or "platoon 1" in ln for ln in lines)
    # the trucks declare no platoon.n: checked at the default largest platoon, and said so
    truck = [ln for ln in lines if ln.startswith("warning: vType 'truck' (hybrid, checked at "
                                                 "n = 10, the largest platoon it heads: "
                                                 "platoon.n, 10 if unset): ")]
    assert any("Eq. 18" in ln for ln in truck), lines
    # the cars declare platoon.n = 6
    assert any(ln.startswith("warning: vType 'cav' (hybrid, checked at n = 6,") for ln in lines)
