"""``sumo-platoon stability --comm``."""

import json

import pytest

from sumo_platoon.cli.main import main


def test_comm_report_table(capsys):
    assert main(["stability", "--preset", "stable-5.1", "--comm"]) == 0
    out = capsys.readouterr().out
    assert "smallest string-stable time gap 2.2628 s" in out
    assert "prop5_hybrid: 0.0116 s" in out and "definition5_exact: 0.0587 s" in out


def test_comm_report_json(capsys):
    assert main(["stability", "--preset", "ctg-r2-5.2", "--comm", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["stability"]["system"] == "ctg"
    comm = data["communication"]
    assert comm["smallest_degraded_gap_s"] == pytest.approx(1.06767, abs=1e-4)
    (margin,) = comm["delay_margins"]
    assert margin["condition"] == "definition5_exact" and margin["margin_s"] == pytest.approx(0.3074, abs=1e-3)


def test_comm_report_names_a_margin_that_fails_at_once(capsys):
    assert main(["stability", "--preset", "unstable-5.1", "--comm"]) == 0
    assert "prop4_ex_head_to_tail: fails already at the nominal delays" in capsys.readouterr().out


@pytest.mark.parametrize("argv, match", [
    (["--set", "timout_s=1"], "did you mean 'timeout_s'"),
    (["--losses", "0,abc"], "comma-separated list of numbers"),
    (["--systems", "hybrid-9"], "unknown preset 'hybrid-9'"),
    (["--bursts", "0.5"], "burst length is >= 1"),
])
def test_comm_sweep_refuses_bad_input(tmp_path, capsys, argv, match):
    assert main(["comm-sweep", "--out", str(tmp_path), *argv]) == 2
    assert match in capsys.readouterr().err


def test_comm_sweep_writes_its_files(tmp_path, capsys):
    argv = ["comm-sweep", "--out", str(tmp_path), "--systems", "ctg-r2-5.2", "--losses", "0,0.3",
            "--bursts", "5", "--seeds", "1"]
    assert main(argv) == 0
    assert "2 runs" in capsys.readouterr().out
    assert {p.name for p in tmp_path.iterdir()} == {"comm_sweep.csv", "comm_sweep_summary.csv", "comm_sweep.png"}
