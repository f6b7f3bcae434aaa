"""Plots that scale: ids read as text, a colour bar past 12 vehicles, spikes clipped and
marked.

The ids: tests/data/formation run with its CAVs renamed "0.1", "0.10" and "0.100" (ids
that read as one number 0.1), and the others numbers too: the engine log, platoons.csv and figure 3's spacing panel
must keep the three apart (before: one column "0.1", the others lost).
"""

from __future__ import annotations

import shutil

import matplotlib
import numpy as np
import pandas as pd
import pytest
from conftest import REPO, run_engine

from sumo_platoon.plotting.colors import (
    LEGEND_MAX,
    OTHER_COLOR,
    colorbar_for,
    styles_for,
)
from sumo_platoon.plotting.scales import apply_robust_scale, robust_limits

matplotlib.use("Agg", force=True)
import matplotlib.pyplot as plt  # noqa: E402

DATA = REPO / "tests" / "data" / "formation"
NAMES = {"c1": "0.1", "c2": "0.10", "c3": "0.100"}
# every id a number, so that nothing in a column tells a reader it holds text
OTHERS = {"c4": "1.0", "c5": "2", "slow": "0.5", "cutter": "3"}


@pytest.fixture(scope="module")
def numeric_ids(tmp_path_factory):
    d = tmp_path_factory.mktemp("ids")
    shutil.copytree(DATA, d / "formation")
    (d / "formation" / "formation.sumocfg").write_text(
        (DATA / "formation.sumocfg").read_text().replace("../../../networks",
                                                         str(REPO / "networks")))
    rou = d / "formation" / "formation.rou.xml"
    text = rou.read_text()
    for old, new in {**NAMES, **OTHERS}.items():
        text = text.replace(f'<vehicle id="{old}"', f'<vehicle id="{new}"')
    rou.write_text(text)
    return run_engine(d / "formation" / "formation.sumocfg", d / "run",
                      overrides=["duration_s=40"])


def test_ids_that_look_like_one_number_stay_three_vehicles(numeric_ids):
    from sumo_platoon.plotting.run_plots import _spacing_error

    run_dir = numeric_ids.run_dir
    wide, label = _spacing_error(run_dir, pd.DataFrame(), [], {})
    assert label == "spacing error (m)"
    assert set(NAMES.values()) <= set(wide.columns)
    for vid in NAMES.values():  # each its own line, not NaN: the panel is not empty
        assert wide[vid].notna().sum() > 300
    log = pd.read_csv(run_dir / "engine_log.csv", dtype={"vehicle": str})
    assert set(NAMES.values()) <= set(log["vehicle"])


def test_the_result_readers_keep_ids_as_text(numeric_ids):
    from sumo_platoon.results import read_engine_log, read_platoons

    log = read_engine_log(numeric_ids.run_dir)
    assert set(NAMES.values()) <= set(log["vehicle"].astype(str))
    events = read_platoons(numeric_ids.run_dir)
    assert set(NAMES.values()) <= set(events["vehicle"].dropna())


def test_plot_run_draws_every_figure_for_numeric_ids(numeric_ids, tmp_path):
    from sumo_platoon.plotting.run_plots import plot_run

    paths = plot_run(numeric_ids.run_dir, tmp_path)
    assert {p.name for p in paths} == {"figure3.png", "speed.png", "trajectory.png",
                                       "timespace.png"}
    assert all(p.stat().st_size > 10_000 for p in paths)


def _vehicles(n_cav: int, n_other: int) -> list[dict]:
    cavs = [{"id": f"cav.{k}", "platoon": k // 5, "member": k % 5 + 1, "kind": "cav"}
            for k in range(n_cav)]
    others = [{"id": f"human.{k}", "platoon": -1, "member": 0, "kind": "other"}
              for k in range(n_other)]
    return cavs + others


def test_a_legend_up_to_12_vehicles_a_colour_bar_past_it():
    styles, collapsed = styles_for(_vehicles(10, 2))
    assert len(styles) == LEGEND_MAX and not collapsed
    styles, collapsed = styles_for(_vehicles(50, 13))
    assert collapsed
    cav = [styles[f"cav.{k}"].color for k in range(50)]
    assert len(set(cav)) == 50  # one colour per CAV, none grey
    assert all(styles[f"human.{k}"].color == OTHER_COLOR for k in range(13))
    fig, (a, b) = plt.subplots(2, 1)
    bar = colorbar_for(fig, [a, b], styles)
    labels = [t.get_text() for t in bar.ax.get_yticklabels()]
    assert labels[0] == "cav.0" and labels[-1] == "cav.49" and len(labels) == 6
    assert "50 CAVs" in bar.ax.get_ylabel()
    legend = a.get_legend()
    assert [t.get_text() for t in legend.get_texts()] == ["13 other vehicles (SUMO's)"]
    plt.close(fig)


def test_one_stop_line_spike_is_clipped_and_marked():
    t = np.arange(0, 100, 0.1)
    rng = np.random.default_rng(1)
    frame = pd.DataFrame({f"v{k}": 2.0 * np.sin(t / 5 + k) + 0.1 * rng.standard_normal(t.size)
                          for k in range(5)}, index=t)
    frame.loc[(t > 40) & (t < 45), "v3"] = 145.0  # 50 samples of 5000: 1 %
    lim = robust_limits(frame.to_numpy())
    assert lim.clipped and lim.high < 5 and lim.data_max == 145.0
    assert lim.share_beyond == pytest.approx(50 / 5000, abs=2e-3)
    fig, ax = plt.subplots()
    ax.plot(frame.index, frame.to_numpy())
    apply_robust_scale(ax, frame, "m")
    assert ax.get_ylim() == pytest.approx((lim.low, lim.high))
    marks = [c for c in ax.collections if len(c.get_offsets())]
    assert marks and all(40 < x < 45 for x, _ in marks[0].get_offsets())
    assert any("max 145 m" in tx.get_text() for tx in ax.texts)
    plt.close(fig)


def test_no_spike_no_clip():
    t = np.arange(0, 100, 0.1)
    frame = pd.DataFrame({"a": np.sin(t), "b": 20 * np.sin(t / 7)}, index=t)
    lim = robust_limits(frame.to_numpy())
    assert not lim.clipped and lim.low < -20 < 20 < lim.high
    assert robust_limits([np.nan, np.nan]) is None
