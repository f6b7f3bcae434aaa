"""Scenario 2's J_max under ``paper`` is an identity of the reading (REPRODUCTION.md, the
ablation): real SUMO runs with other gains and sizes give the closed form k_a |Δa_0| / phi
(CS: |Δa_0| / phi), and the same runs read the default way do not."""

from __future__ import annotations

import pytest

from sumo_platoon import api
from sumo_platoon.measures.run import moe_table_for_run
from sumo_platoon.studies.ablation import PAPER, READINGS, closed_form_jmax_mps3, variants
from sumo_platoon.studies.reproduce import scenarios_dir

CASES = [  # (scenario file, overrides, system, k_a)
    ("scenario2-hybrid", ["platoon.n=10", "platoon.ctg.k_s=0.3", "platoon.ctg.k_v=1.5",
                          "platoon.cs.q4=0.2"], "hybrid", 0.84),
    ("scenario2-hybrid", ["platoon.n=4", "platoon.ctg.k_a=0.5"], "hybrid", 0.5),
    ("scenario2-ctg-r3", ["platoon.n=6", "platoon.ctg.k_v=1.2"], "ctg", 0.84),
    ("scenario2-cs", ["platoon.n=7", "platoon.cs.q3=0.5", "platoon.cs.q1=0.6"], "cs", 0.84),
]


@pytest.mark.parametrize("name,overrides,system,k_a", CASES, ids=[c[0] + str(k) for k, c in enumerate(CASES)])
def test_jmax_under_paper_is_the_closed_form(tmp_path, name, overrides, system, k_a):
    res = api.run(scenarios_dir() / f"{name}.toml", tmp_path / "run",
                  overrides=["conventions=paper", "outputs.engine_log=false", *overrides])
    assert res.ok
    closed = closed_form_jmax_mps3(system, k_a, 2.5, 0.5)
    paper = moe_table_for_run(res.run_dir)
    jmax = float(paper[paper["scope"] == "system"]["Jmax_mps3"].iloc[0])
    assert jmax == pytest.approx(closed, rel=5e-4)
    # the reading is what makes it: the same run read the default way is not the closed form
    plain = moe_table_for_run(res.run_dir, jerk_reading="difference", jmax_scope="members")
    other = float(plain[plain["scope"] == "system"]["Jmax_mps3"].iloc[0])
    assert abs(other - closed) / closed > 0.05


def test_every_option_of_the_paper_set_is_classified_and_ablated():
    from sumo_platoon.conventions import CONVENTION_SETS, OPTIONS

    assert set(CONVENTION_SETS["paper"]) < set(PAPER) and set(PAPER) == set(READINGS)
    for name in CONVENTION_SETS["paper"]:  # a reading sets measures only, a physics change keys
        opt = OPTIONS[name]
        assert (READINGS[name].kind == "measurement reading") == bool(opt.measures and not (opt.top or opt.platoon))
    names = {v.name for v in variants()}
    assert names == {"default", "paper"} | {f"{s}{o}" for o in PAPER for s in "+-"}


def test_ablation_refuses_a_convention_set(capsys):
    from sumo_platoon.cli.main import main

    assert main(["reproduce", "--ablation", "--conventions", "paper", "--out", "/nonexistent"]) == 2
    assert "--ablation takes no --conventions" in capsys.readouterr().err
