"""The hand-written sentences of REPRODUCTION.md and docs/measures.md that state a number or
a direction, checked against the generated numbers (the committed reproduction/ folders:
the default and paper comparisons and the ablation's cells.csv and ablation.json).

Each claim is a fragment of the prose with its numbers as placeholders; the test fills
them from the generated files and asserts the filled fragment is in the document. A
changed number (a rerun) or a changed sentence fails here until the two agree again.
Also checked: the ablation's default and ``paper`` columns equal the two committed
blocks' comparisons, the generated blocks equal their generated files, and the quotes
of the ablation are the paper's own words.
"""

from __future__ import annotations

import functools
import json
import re
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

ROOT = Path(__file__).resolve().parents[1]
REPRO = ROOT / "reproduction"
PAPER_FILE = Path("/work/shared/paper/hybrid_platoon_paper.md")
KEYS = ["table", "platoons", "moe", "scenario", "system", "r", "n"]


@functools.cache
def cells() -> pd.DataFrame:
    return pd.read_csv(REPRO / "ablation" / "cells.csv", dtype={"n": str})


@functools.cache
def doc() -> dict:
    return json.loads((REPRO / "ablation" / "ablation.json").read_text())


@functools.cache
def comp(name: str) -> pd.DataFrame:
    path = REPRO / "comparison.csv" if name == "default" else REPRO / name / "comparison.csv"
    out = pd.read_csv(path, dtype={"n": str})
    return out[out["n"] != "average"]


def sel(frame: pd.DataFrame, **k) -> pd.DataFrame:
    for a, b in k.items():
        frame = frame[frame[a] == b]
    assert len(frame), k
    return frame


def rel(frame: pd.DataFrame, col: str, ref: str = "published") -> np.ndarray:
    return ((frame[col] - frame[ref]) / frame[ref].abs()).to_numpy(float)


def pct(x: float, digits: int = 1) -> str:
    return f"{100 * x:.{digits}f} %"


def signed(x: float) -> str:
    return f"{100 * x:+.0f} %"


def med(col: str, table: int, moe: str, scen: str, digits: int = 1) -> str:
    """The median |deviation| of a group under a variant, from ablation.json (computed at
    full precision; cells.csv is rounded), checked against cells.csv to 1e-4."""
    row = next(g for g in doc()["summary"][col]
               if (g["table"], g["moe"], g["scenario"]) == (table, moe, scen))
    again = float(np.median(np.abs(rel(sel(cells(), table=table, moe=moe, scenario=scen), col))))
    assert abs(again - row["median"]) < 1e-4, (col, table, moe, scen)
    return pct(row["median"], digits)


def span(values, fmt: str = ".2f") -> str:
    lo, hi = float(np.min(values)), float(np.max(values))
    return f"{lo:{fmt}}" if f"{lo:{fmt}}" == f"{hi:{fmt}}" else f"{lo:{fmt}} .. {hi:{fmt}}"


def identity(system: str) -> dict:
    return next(i for i in doc()["jmax_identity"] if i["system"] == system)


def q_sens() -> list[float]:
    return [r["table2_median"] for r in doc()["q_sensitivity"]]


def _s1cs(table: int, moe: str, scen: str = "S1") -> pd.DataFrame:
    return sel(cells(), table=table, moe=moe, scenario=scen, system="cs")


VALUES = {
    "ctg_j": lambda: span(sel(cells(), moe="Jmax", scenario="S2", system="ctg")["paper"].tolist()
                          + sel(cells(), moe="Jmax", scenario="S2", system="hybrid")["paper"].tolist(), ".3f"),
    "cs_j": lambda: span(sel(cells(), moe="Jmax", scenario="S2", system="cs")["paper"], ".3f"),
    "lag_on_j": lambda: med("+lag_jerk", 6, "Jmax", "S2"),
    "comm_off_j": lambda: med("-communicated_acceleration", 6, "Jmax", "S2"),
    "q_paper": lambda: med("paper", 2, "Q", "S2", 2),
    "q_keep_delays": lambda: med("-uncompensated_spacing", 2, "Q", "S2"),
    "q_at_2000": lambda: med("-s2_measurement_position", 2, "Q", "S2"),
    "q_best": lambda: pct(min(q_sens()), 2),
    "q_worst": lambda: pct(max(q_sens()), 2),
    "eq_g01": lambda: f"{doc()['delays']['equilibrium_g01']:.2f}",
    "eq_g0": lambda: f"{doc()['delays']['equilibrium_g0']:.2f}",
    "s1_after": lambda: span(_s1cs(2, "Q")["default@S1 3500 m"]),
    "s1_after_zero": lambda: span(_s1cs(2, "Q")["+uncompensated_spacing@S1 3500 m"]),
    "s1_paper": lambda: f"{_s1cs(2, 'Q')['published'].mean():.2f}",
    "dr_default": lambda: med("default", 3, "DR", "S2", 2),
    "dr_paper": lambda: med("paper", 3, "DR", "S2", 2),
    "cs_dr_paper": lambda: span(sel(_s1cs(3, "DR", "S2"), platoons=1)["paper"], ".3f"),
    "cs_dr_off": lambda: span(sel(_s1cs(3, "DR", "S2"), platoons=1)["-cs_vehicle1_leader"], ".3f"),
    "cs_dr_pub": lambda: span(sel(_s1cs(3, "DR", "S2"), platoons=1)["published"]),
    "s1cs_dr_paper": lambda: f"{signed(rel(_s1cs(3, 'DR'), 'paper').min())} .. {signed(rel(_s1cs(3, 'DR'), 'paper').max())}",
    "s1cs_dr_default": lambda: f"{signed(rel(_s1cs(3, 'DR'), 'default').min())} .. {signed(rel(_s1cs(3, 'DR'), 'default').max())}",
    "t7co": lambda: signed(rel(_s1cs(7, "CO"), "paper").max()),
    "t7hc": lambda: signed(rel(_s1cs(7, "HC"), "paper").max()),
    "t7fuel": lambda: signed(rel(_s1cs(7, "Fuel"), "paper").max()),
    "t7co_d": lambda: signed(rel(_s1cs(7, "CO"), "default").max()),
    "t7hc_d": lambda: signed(rel(_s1cs(7, "HC"), "default").max()),
    "t7fuel_d": lambda: signed(rel(_s1cs(7, "Fuel"), "default").max()),
    "t7co_off": lambda: signed(rel(_s1cs(7, "CO"), "-cs_vehicle1_leader").max()),
    "t7tet": lambda: span(_s1cs(7, "TET")["paper"], ".1f"),
    "t7tit": lambda: span(_s1cs(7, "TIT")["paper"], ".1f"),
    "euler_dr": lambda: pct(float(np.median(np.abs(sel(comp("paper-euler"), table=3, moe="DR", scenario="S2")["rel_diff"]))), 2),
    "euler_cs5": lambda: f"{float(sel(comp('paper-euler'), table=3, moe='DR', scenario='S2', system='cs', n='5')['ours'].iloc[0]):.3f}",
    "paper_cs5": lambda: f"{float(sel(comp('paper'), table=3, moe='DR', scenario='S2', system='cs', n='5')['ours'].iloc[0]):.3f}",
    "nox_paper": lambda: pct(float(np.median(np.abs(sel(comp("paper"), table=4, moe="NOx")["rel_diff"]))), 0),
    "tet_pub": lambda: f"{sel(cells(), moe='TET', system='ctg', r=3)['published'].max():.2f}",
    "fuel_med": lambda: pct(max(float(np.median(np.abs(sel(comp(c), table=t, moe=m)["rel_diff"])))
                                for c in ("default", "paper") for t in (4, 7)
                                for m in ("Fuel", "HC", "CO2")), 0),
    "q7_paper": lambda: med("paper", 7, "Q", "S2", 2),
    "q_on": lambda: med("+uncompensated_spacing", 2, "Q", "S2"),
    "q7_on": lambda: med("+uncompensated_spacing", 7, "Q", "S2"),
    "q_def": lambda: med("default", 2, "Q", "S2"),
    "q7_def": lambda: med("default", 7, "Q", "S2"),
    "q7_keep": lambda: med("-uncompensated_spacing", 7, "Q", "S2"),
    "cs_dr_paper_h": lambda: VALUES["cs_dr_paper"]().replace(" .. ", "-"),
    "cs_dr_off_h": lambda: VALUES["cs_dr_off"]().replace(" .. ", "-"),
    "j1_s1": lambda: " / ".join(
        f"{sel(cells(), table=6, scenario='S1', system=sy)['paper'].mean():.2f}"
        for sy in ("hybrid", "ctg", "cs")),
    "q_interp": lambda: span(sel(cells(), table=2, scenario="S2", system="cs")["-stepped_passing"]),
}

R = "REPRODUCTION.md"
M = "docs/measures.md"
CLAIMS = [
    (R, "ours are {ctg_j} and {cs_j} in every cell"),
    (R, "With `lag_jerk` alone the default runs give a median deviation of {lag_on_j}; "
        "without `communicated_acceleration`, {comm_off_j}."),
    (R, "Table 2's Scenario 2 Q is {q_paper} off (median) under `paper`, {q_keep_delays} "
        "with the delays kept, {q_at_2000} read at 2000 m instead of 1001.5 m, and from "
        "{q_best} to {q_worst} over six positions across one step"),
    (R, "a CS platoon at 30 m/s passes at {eq_g01} veh/s with g = 0.1 s and {eq_g0} with g = 0"),
    (R, "our CS cells are {s1_after} with the delays and {s1_after_zero} without, against "
        "the paper's {s1_paper} (mean)"),
    (R, "Table 3's Scenario 2 DR is {dr_default} off (median) by default and {dr_paper} under `paper`"),
    (R, "vehicle 1 as the CS leader: {cs_dr_paper} against {cs_dr_off} without that option, "
        "paper {cs_dr_pub}"),
    (R, "Table 3's Scenario 1 CS DR is {s1cs_dr_paper} under `paper` against "
        "{s1cs_dr_default} by default"),
    (R, "Table 7's Scenario 1 CS CO is up to {t7co} off, HC {t7hc}, fuel {t7fuel} (default: "
        "{t7co_d}, {t7hc_d}, {t7fuel_d}), and its TET and TIT are {t7tet} s and {t7tit} "
        "where the paper has 0"),
    (R, "off alone, Table 7's Scenario 1 CO is at most {t7co_off}"),
    (R, "a Table 3 Scenario 2 DR {euler_dr} off (median)"),
    (R, "(CS {euler_cs5} against {paper_cs5} at n = 5)"),
    (R, "NOx (Table 4 median {nox_paper} off;"),
    (R, "the paper's up to {tet_pub} s"),
    (R, "Fuel, HC and CO2 are within {fuel_med} (median) either way"),
    (M, "Under `paper` S2 Q is within {q_paper} / {q7_paper} (median, Tables 2 and 7); with "
        "this option alone {q_on} / {q7_on}, by default {q_def} / {q7_def}, and `paper` "
        "without it {q_keep_delays} / {q7_keep}. On alone it moves Q and Table 7's S1 HC "
        "(7 cells); no DR, fuel or J_max cell by more than 0.01 %."),
    (M, "Table 3 S2 CS DR: {cs_dr_paper_h} (paper 1.16-1.17) under `paper` against "
        "{cs_dr_off_h} with vehicle 0 as the leader"),
    (M, "Table 7's S1 CS CO up to {t7co}"),
    (M, "this reading gives {ctg_j} / {cs_j} at every n"),
    (M, "(ours {j1_s1}, constant in n)"),
    (M, "(the interpolated reading gives {q_interp} flat)"),
    (M, "the median deviation moves from {q_best} to {q_worst} across one step"),
]


def fill(template: str) -> str:
    return re.sub(r"\{(\w+)\}", lambda m: VALUES[m.group(1)](), template)


def normal(text: str) -> str:
    return " ".join(text.split())


@pytest.mark.parametrize("path,template", CLAIMS, ids=[f"{p}:{t[:40]}" for p, t in CLAIMS])
def test_claim_matches_generated_numbers(path, template):
    assert normal(fill(template)) in normal((ROOT / path).read_text()), fill(template)


def test_no_placeholder_left_and_every_value_used():
    used = {m for _, t in CLAIMS for m in re.findall(r"\{(\w+)\}", t)}
    assert used == set(VALUES)
    for path in (R, M):
        text = (ROOT / path).read_text()
        assert not [k for k in VALUES if "{" + k + "}" in text], path


@pytest.mark.parametrize("path,phrase", [
    (R, "within a few % either way"), (R, "TET and TIT (0 everywhere)"),
    (M, "This is recorded as an open discrepancy of the paper, not fitted"),
    (R, "We kept the shipped position rather than tune it: moving it changes nothing but Q."),
])
def test_contradicted_sentences_are_gone(path, phrase):
    """Sentences the generated tables contradict (issue 26), and the numbers that do."""
    assert normal(phrase) not in normal((ROOT / path).read_text())
    tet = sel(cells(), table=7, moe="TET", scenario="S1", system="cs")
    assert (tet["published"] == 0).all() and tet["paper"].min() > 10  # not "0 everywhere"
    fuel = rel(sel(cells(), table=7, moe="Fuel", scenario="S1", system="cs"), "paper")
    assert fuel.max() > 0.3  # not "within a few %" cell by cell


@pytest.mark.parametrize("name", ["default", "paper"])
def test_ablation_columns_are_the_committed_blocks(name):
    """The ablation's default and paper columns (composed from the options, re-measured
    from the run folders) are the two reproductions' values, cell by cell."""
    m = cells().merge(comp(name)[KEYS + ["ours"]], on=KEYS)
    assert len(m) == len(cells()) == 1120
    np.testing.assert_allclose(m[name], m["ours"], rtol=1e-5, atol=1e-9)


def test_generated_blocks_are_the_generated_files():
    from sumo_platoon.studies.ablation import BEGIN, END, ablation_markdown
    from sumo_platoon.studies.tables import TABLE_MOES

    text = (ROOT / R).read_text()
    block = text.split(BEGIN, 1)[1].split(END, 1)[0]
    md = (REPRO / "ablation" / "ablation.md").read_text()
    assert block.strip() == md.strip()
    assert ablation_markdown(doc()) == md
    default = text.split("<!-- BEGIN GENERATED by `sumo-platoon reproduce`: do not edit by hand -->", 1)[1]
    default = default.split("<!-- END GENERATED -->", 1)[0]
    for t in TABLE_MOES:  # the default block's tables are the committed default tables
        assert (REPRO / "tables" / f"table{t}.md").read_text().strip() in default


@pytest.mark.skipif(not PAPER_FILE.exists(), reason="the paper's text is not on this machine")
def test_quotes_are_the_papers_words():
    from sumo_platoon.studies.ablation import READINGS

    paper = normal(PAPER_FILE.read_text())
    for name, r in READINGS.items():
        for quote in (r.support, r.against):
            if quote and quote != "none":
                assert normal(quote) in paper, (name, quote)


def test_option_directions():
    """Directions the prose states: zero delays alone move Q only (docs/measures.md); the
    readings touch only their own measure; the CTG-based r = 3 TET is 0 in every
    single-platoon cell under both the default and paper (REPRODUCTION.md)."""
    against = doc()["against"]
    moved = {(g["table"], g["moe"], g["scenario"]): g["changed"]
             for g in against["+uncompensated_spacing"] if g["changed"]}
    assert {k[1] for k in moved} == {"Q", "HC"} and moved[(7, "HC", "S1")] == 7
    assert [k for k in moved if k[1] == "HC"] == [(7, "HC", "S1")]
    for name, moe in (("lag_jerk", "Jmax"), ("jmax_leader", "Jmax"), ("stepped_passing", "Q"),
                      ("s2_measurement_position", "Q")):
        for side in "+-":
            assert {g["moe"] for g in against[side + name] if g["changed"]} == {moe}, name
    tet = sel(cells(), moe="TET", system="ctg", r=3, platoons=1)
    assert (tet[["default", "paper"]].to_numpy() == 0).all() and tet["published"].max() > 0
