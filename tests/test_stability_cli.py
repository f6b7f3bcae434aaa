"""The ``sumo-platoon stability`` subcommand and the report's renderings."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from sumo_platoon.cli.main import main
from sumo_platoon.errors import ParameterError
from sumo_platoon.presets import preset
from sumo_platoon.scenario.platoon_overrides import apply_overrides
from sumo_platoon.stability.checks import CheckResult
from sumo_platoon.stability.report import stability_report


def test_json_output_parses(capsys):
    assert main(["stability", "--preset", "unstable-5.1", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    checks = {c["name"]: c for c in data["checks"]}
    assert checks["prop4_ex_head_to_tail"]["status"] == "fails"
    assert checks["prop3_spacing_error"]["status"] == "holds"
    assert data["params"]["cs"]["lam"] == 0.3
    assert data["all_applicable_hold"] is False


def test_set_changes_parameters(capsys):
    argv = ["stability", "--json", "--set", "cs.lam=0.3", "--set", "ctg.k_v=0.7",
            "--set", "delays.compensation_delay_s=0.2", "--n", "4"]
    assert main(argv) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["params"]["cs"]["lam"] == 0.3
    assert data["params"]["delays"]["compensation_delay_s"] == 0.2
    assert data["size"] == 4


def test_plot_two_panels_of_figure2(tmp_path, capsys):
    one, two = tmp_path / "one.png", tmp_path / "two.png"
    assert main(["stability", "--plot", str(one)]) == 0
    assert one.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert main(["stability", "--plot", str(two), "--compare", "unstable-5.1"]) == 0
    import matplotlib.image as mpimg

    assert mpimg.imread(two).shape[1] > 1.8 * mpimg.imread(one).shape[1]  # side by side


def test_unknown_field_exits_2_with_one_line(capsys):
    assert main(["stability", "--set", "cs.nope=1"]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1
    assert "cs.nope" in err and "cs.lam" in err


def test_strict_exit_code(capsys):
    assert main(["stability", "--preset", "unstable-5.1", "--strict"]) == 1
    assert main(["stability", "--preset", "stable-5.1", "--strict",
                 "--checks", "prop1_local_cs,prop2_local_ctg,prop5_hybrid,definition5_exact"]) == 0
    assert main(["stability", "--preset", "unstable-5.1"]) == 0


def test_console_entry_point_runs():
    proc = subprocess.run([sys.executable, "-m", "sumo_platoon", "stability", "--preset", "cs-5.2"],
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0, proc.stderr
    assert "prop4_ex_head_to_tail" in proc.stdout and "n/a" in proc.stdout


def test_override_parsing():
    params = apply_overrides(preset("stable-5.1"), [
        "exogenous_acceleration_known=false", "delays.compensation_delay_s=none", "system=cs",
    ])
    assert params.exogenous_acceleration_known is False and params.system == "cs"
    assert params.delays.compensation_delay_s is None
    with pytest.raises(ParameterError, match="not a valid float"):
        apply_overrides(preset("stable-5.1"), ["cs.lam=abc"])
    with pytest.raises(ParameterError, match="compensation_delay_s"):
        apply_overrides(preset("stable-5.1"), ["delays.compensation_delay_s=0.01"])


def test_report_json_has_no_nan_and_table_lists_every_check():
    for name in ("stable-5.1", "cs-5.2", "ctg-r3-5.2"):
        report = stability_report(preset(name), label=name)
        text = report.to_json()  # allow_nan=False: raises on a NaN or an infinity
        assert len(json.loads(text)["checks"]) == len(report.checks)
        table = report.to_table()
        assert all(c.name in table for c in report.checks)


def test_check_result_refuses_inconsistent_values():
    with pytest.raises(ParameterError):
        CheckResult("x", "Eq. 1", False, True, None, None, "d")
    with pytest.raises(ParameterError):
        CheckResult("x", "Eq. 1", True, True, 1.0, -0.5, "d")
