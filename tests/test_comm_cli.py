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
