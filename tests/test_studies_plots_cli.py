"""Vehicle styles (pure), the study plots of a sweep, and the global -q / -v of the CLI."""

from __future__ import annotations

import logging
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from sumo_platoon.cli.main import build_parser, main
from sumo_platoon.plotting.colors import LEADER_COLOR, vehicle_styles
from sumo_platoon.plotting.sweep_plots import _independent, plot_sweep, size_key

REPO = Path(__file__).resolve().parents[1]


def _vehicles(platoons: int, n: int) -> list[dict]:
    out = [{"id": "p0.v0", "platoon": 0, "member": 0}]
    for k in range(platoons):
        out += [{"id": f"p{k}.v{m}", "platoon": k, "member": m} for m in range(1, n + 1)]
    return out


def test_every_vehicle_has_its_own_look_the_leader_black():
    # eleven members: the old ten-colour cycle gave the leader and member 10 the same blue
    styles = vehicle_styles(_vehicles(1, 11))
    assert styles["p0.v0"].color == LEADER_COLOR
    colors = [s.color for s in styles.values()]
    assert len(set(colors)) == len(colors) == 12
    # the member order is visible: viridis darkens towards the head (lower luminance)
    lum = [0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2]
           for c in (styles[f"p0.v{m}"].color for m in range(1, 12))]
    assert np.all(np.diff(lum) > 0)
    assert vehicle_styles(_vehicles(1, 11)) == styles  # the same in every panel and call


def test_platoons_are_told_apart_by_hue_and_line_style():
    styles = vehicle_styles(_vehicles(2, 4))
    p0 = [styles[f"p0.v{m}"] for m in range(1, 5)]
    p1 = [styles[f"p1.v{m}"] for m in range(1, 5)]
    assert {s.linestyle for s in p0} == {"-"} and {s.linestyle for s in p1} == {"--"}
    assert all(s.color[2] > s.color[0] for s in p0)  # blues
    assert all(s.color[0] > s.color[2] for s in p1)  # oranges
    assert len({s.color for s in p0 + p1}) == 8


def test_size_key_and_redundant_keys():
    t = pd.DataFrame({"label": ["a", "a", "b", "b"], "platoon.preset": ["x", "x", "y", "y"],
                      "platoons": [1, 2, 1, 2], "platoon.n": [4, 4, 4, 4]})
    assert _independent(["label", "platoon.preset", "platoons"], t) == ["label", "platoons"]
    assert size_key(t.assign(**{"platoon.cs.lam": [0.1, 0.2, 0.1, 0.2]}),
                    ["label", "platoon.cs.lam"]) == "platoon.cs.lam"
    assert size_key(t, ["label", "platoon.n"]) == "platoon.n"


def _sweep_file(tmp_path: Path) -> Path:
    path = tmp_path / "tiny.toml"
    path.write_text(f'base = "{REPO / "scenarios" / "scenario2-hybrid.toml"}"\n'
                    'backend = "reference"\n[fixed]\nduration_s = 40.0\n'
                    '"detectors.positions_m" = [900.0]\n'
                    '[grid]\n"platoon.n" = [3, 5]\nplatoons = [1, 2]\n')
    return path


def test_cli_sweep_writes_its_study_plot_and_honours_q_and_v(tmp_path, capsys):
    path = _sweep_file(tmp_path)
    assert main(["-v", "sweep", str(path), "--out", str(tmp_path / "a"), "--jobs", "2"]) == 0
    err = capsys.readouterr().err
    assert "sweep tiny: 4 ok" in err  # the summary line
    assert "4 points: 0 completed before, 4 to run" in err  # the library's INFO with -v
    png = tmp_path / "a" / "plots" / "moe_vs_platoon_n.png"
    assert png.stat().st_size > 10_000
    # -q after the subcommand: nothing but warnings; the sweep is complete (resumed)
    assert main(["sweep", str(path), "--out", str(tmp_path / "a"), "-q", "--no-plots"]) == 0
    assert capsys.readouterr().err == ""
    # default: the summary line, not the library's INFO
    assert main(["sweep", str(path), "--out", str(tmp_path / "a"), "--no-plots"]) == 0
    err = capsys.readouterr().err
    assert "4 ok (4 from before)" in err and "to run" not in err
    # plot SWEEP_DIR draws the same figure
    png.unlink()
    assert main(["-q", "plot", str(tmp_path / "a")]) == 0
    assert png.exists()
    logging.getLogger("sumo_platoon").handlers.clear()


def test_every_command_takes_q_and_v_before_or_after():
    parser = build_parser()
    sub = next(a for a in parser._actions if a.dest == "command")
    for name in sub.choices:
        assert parser.parse_args(["-q", name] + _required(name)).quiet is True
        after = parser.parse_args([name] + _required(name) + ["-vv"])
        assert after.verbose == 2 and after.quiet is False


def _required(name: str) -> list[str]:
    # positional arguments of each command, whatever they are (parse only, nothing runs)
    return {"run": ["x.toml"], "metrics": ["d"], "export-detectors": ["d"], "plot": ["d"],
            "sweep": ["s.toml"], "comm-sweep": ["--out", "d"]}.get(name, [])


def test_plot_sweep_refuses_a_folder_without_results(tmp_path):
    from sumo_platoon.errors import OutputReadError

    with pytest.raises(OutputReadError, match="results.csv"):
        plot_sweep(tmp_path)
