"""The paper's Tables 2 to 7, this project's value beside the paper's in every cell.

``sumo_platoon/data/paper_tables.csv`` holds the published values (columns table,
platoons, moe, scenario, system, r, n, value; n is 4..10 or "average"). Our values come
from a sweep's ``results.csv`` (one row per run, with the swept ``scenario``, ``system``,
``r``, ``n``, ``platoons`` and the system-scope measures). The paper's "Average" column is
the mean over n = 4..10; ours is the same mean of our values.
"""

from __future__ import annotations

from collections.abc import Mapping
from importlib import resources
from io import StringIO
from typing import Any

import numpy as np
import pandas as pd

from sumo_platoon.errors import ParameterError

KEYS = ["table", "platoons", "moe", "scenario", "system", "r", "n"]
TABLE_MOES: dict[int, tuple[str, ...]] = {
    2: ("Q",), 3: ("DR",), 4: ("Fuel", "HC", "CO", "NOx", "CO2"), 5: ("TET", "TIT"),
    6: ("Jmax",), 7: ("Q", "DR", "Fuel", "HC", "CO", "NOx", "CO2", "TET", "TIT", "Jmax"),
}
TABLE_TITLES = {
    2: "Table 2. Traffic outflow Q (veh/s)",
    3: "Table 3. Dampening ratio DR",
    4: "Table 4. Fuel and emissions",
    5: "Table 5. Surrogate safety measures TET (s) and TIT",
    6: "Table 6. Maximum jerk J_max (m/s^3)",
    7: "Table 7. MOEs of two-platoon systems",
}
SYSTEM_ORDER = (("cs", 2), ("ctg", 2), ("ctg", 3), ("hybrid", 2))
SYSTEM_NAMES = {"cs": "CS-based", "ctg": "CTG-based", "hybrid": "Hybrid"}
SCENARIO_NAMES = {"S1": "Scenario 1", "S2": "Scenario 2"}
N_COLUMNS = ("4", "5", "6", "7", "8", "9", "10", "average")
HIGHER_IS_BETTER = {"Q"}
PAPER_N_TEXT = N_COLUMNS[:-1]


def moe_columns(vtmicro: str = "paper", tit_form: str = "paper") -> dict[str, str]:
    """results.csv column of each of the paper's measures (system scope)."""
    species = {"Fuel": "fuel", "HC": "HC", "CO": "CO", "NOx": "NOx", "CO2": "CO2"}
    if vtmicro == "paper":
        fuel = {k: f"{v}_paper" for k, v in species.items()}
    elif vtmicro == "physical":
        fuel = {k: f"{v}_{'L' if v == 'fuel' else 'g'}" for k, v in species.items()}
    else:
        raise ParameterError(f"VT-Micro convention {vtmicro!r}: must be 'paper' or 'physical'")
    return {"Q": "Q_vehps", "DR": "DR", **fuel, "TET": "TET_s",
            "TIT": "TIT" if tit_form == "paper" else "TIT_s2", "Jmax": "Jmax_mps3"}


def load_paper_tables() -> pd.DataFrame:
    text = resources.files("sumo_platoon.data").joinpath("paper_tables.csv").read_text()
    paper = pd.read_csv(StringIO(text), dtype={"n": str})
    paper["r"] = paper["r"].astype(int)
    paper["platoons"] = paper["platoons"].astype(int)
    return paper


MULTI_DR_READINGS = ("platoon-mean", "system")


def multi_platoon_dr(rec: dict, reading: str = "platoon-mean") -> float:
    """DR of a multi-platoon run: the mean of each platoon's DR (a_n / a_0 within the
    platoon, its vehicle 0 being the tail of the platoon ahead), or the whole corridor's
    (the corridor's last vehicle over its first). Table 7 fits the first (REPRODUCTION.md)."""
    if reading == "system":
        return float(rec.get("DR", np.nan))
    if reading != "platoon-mean":
        raise ParameterError(f"multi-platoon DR reading {reading!r}: one of {MULTI_DR_READINGS}")
    values = [float(v) for k, v in rec.items() if k.startswith("p") and k.endswith(".DR")
              and k[1:-3].isdigit() and v == v]
    return float(np.mean(values)) if values else float("nan")


def ours_long(results: pd.DataFrame, vtmicro: str = "paper",
              multi_dr: str = "platoon-mean") -> pd.DataFrame:
    """Our values in the paper's long format (no ``table`` column), averages added."""
    ok = results[results["status"] == "ok"]
    cols = moe_columns(vtmicro)
    rows = []
    for rec in ok.to_dict("records"):
        for moe, col in cols.items():
            value = float(rec.get(col, np.nan))
            if moe == "DR" and int(rec["platoons"]) > 1:
                value = multi_platoon_dr(rec, multi_dr)
            rows.append({"platoons": int(rec["platoons"]), "moe": moe, "scenario": rec["scenario"],
                         "system": rec["system"], "r": int(rec["r"]), "n": str(int(rec["n"])),
                         "ours": value})
    long = pd.DataFrame(rows, columns=["platoons", "moe", "scenario", "system", "r", "n", "ours"])
    if long.empty:
        return long
    # The average is the paper's "Average" column only when every n = 4..10 was run; for a
    # subset it would be a different quantity, so it is left out (n/a) rather than compared.
    group = ["platoons", "moe", "scenario", "system", "r"]
    full = long.groupby(group)["n"].transform(lambda s: set(PAPER_N_TEXT) <= set(s))
    avg = long[full].groupby(group, as_index=False)["ours"].mean()
    avg["n"] = "average"
    return pd.concat([long, avg[long.columns]], ignore_index=True)


def comparison(results: pd.DataFrame, paper: pd.DataFrame | None = None,
               vtmicro: str = "paper", multi_dr: str = "platoon-mean") -> pd.DataFrame:
    """Every paper cell with our value beside it: columns KEYS + paper, ours, diff, rel_diff.

    A paper cell we did not compute (a subset run) has ours = NaN; the paper's values are
    always those of the CSV, never retyped.
    """
    paper = load_paper_tables() if paper is None else paper
    ours = ours_long(results, vtmicro, multi_dr)
    merged = paper.rename(columns={"value": "paper"}).merge(
        ours, on=["platoons", "moe", "scenario", "system", "r", "n"], how="left")
    merged["diff"] = merged["ours"] - merged["paper"]
    with np.errstate(divide="ignore", invalid="ignore"):
        merged["rel_diff"] = np.where(merged["paper"] != 0, merged["diff"] / merged["paper"].abs(),
                                      np.nan)
    return merged[KEYS + ["paper", "ours", "diff", "rel_diff"]]


def _digits(moe: str) -> int:
    return 0 if moe == "CO2" else 2


def _fmt(value: float, moe: str) -> str:
    if value is None or not np.isfinite(value):
        return "n/a"
    d = _digits(moe)
    return f"{value:,.{d}f}" if d == 0 else f"{value:.{d}f}"


def _dev(row: Mapping[str, Any]) -> str:
    if not np.isfinite(row["ours"]):
        return ""
    if np.isfinite(row["rel_diff"]):
        return f"{100 * row['rel_diff']:+.0f}%"
    return f"{row['diff']:+.2f}"


def cell_text(row: Mapping[str, Any]) -> str:
    """``ours / paper (deviation)``: relative deviation, absolute where the paper has 0."""
    ours = _fmt(row["ours"], row["moe"])
    paper = _fmt(row["paper"], row["moe"])
    dev = _dev(row)
    return f"{ours} / {paper}" + (f" ({dev})" if dev else "")


def _table_rows(comp: pd.DataFrame, table: int):
    """(scenario, MOE, system, r, {n: cell}) for each row of the paper's layout that has
    cells, in the paper's order; a cell is a dict of the comparison's columns. (One
    grouping, not a boolean mask and a Series per cell: 1.2 s for the six tables.)"""
    sub = comp[comp["table"] == table]
    groups: dict[tuple, list[dict[str, Any]]] = {}
    for rec in sub.to_dict("records"):
        groups.setdefault((rec["scenario"], rec["moe"], rec["system"], rec["r"]), []).append(rec)
    for scenario in ("S1", "S2"):
        for moe in TABLE_MOES[table]:
            for system, r in SYSTEM_ORDER:
                records = groups.get((scenario, moe, system, r))
                if records:
                    cells: dict[Any, dict[str, Any]] = {}
                    for rec in records:
                        cells.setdefault(rec["n"], rec)
                    yield scenario, moe, system, r, cells


def table_frame(comp: pd.DataFrame, table: int) -> pd.DataFrame:
    """Table ``table`` in the paper's layout: rows (Scenario, MOE, System, r), and for each
    n and the average three columns: ours, paper, deviation."""
    rows = []
    for scenario, moe, system, r, cells in _table_rows(comp, table):
        row = {"Scenario": SCENARIO_NAMES[scenario], "MOE": moe,
               "System": SYSTEM_NAMES[system], "r": r}
        for n in N_COLUMNS:
            label = "Average" if n == "average" else f"n={n}"
            c = cells.get(n)
            row[f"{label} ours"] = None if c is None else c["ours"]
            row[f"{label} paper"] = None if c is None else c["paper"]
            row[f"{label} dev"] = None if c is None else (
                c["rel_diff"] if np.isfinite(c["rel_diff"]) else c["diff"])
        rows.append(row)
    return pd.DataFrame(rows)


def table_markdown(comp: pd.DataFrame, table: int) -> str:
    header = ["Scenario", "MOE", "System", "r"] + [
        "Average" if n == "average" else f"n={n}" for n in N_COLUMNS]
    lines = [f"**{TABLE_TITLES[table]}** — each cell: ours / paper (deviation)", "",
             "| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for scenario, moe, system, r, cells in _table_rows(comp, table):
        texts = [cell_text(cells[n]) if n in cells else "" for n in N_COLUMNS]
        lines.append("| " + " | ".join(
            [SCENARIO_NAMES[scenario], moe, SYSTEM_NAMES[system], str(r)] + texts) + " |")
    return "\n".join(lines) + "\n"
