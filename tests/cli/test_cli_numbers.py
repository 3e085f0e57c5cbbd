"""Huge numbers on the command line (issue 19, part 2, item 3): exit 2 and the key named.

Oracle: the README's exit statuses (2: bad input) and STYLE.md's "a message names the field".
"""

from __future__ import annotations

from typer.testing import CliRunner

from boomsim.cli import app

HUGE = "1" * 5000


def test_a_huge_set_value_exits_2_naming_the_key():
    result = CliRunner().invoke(app, ["fly", "--set", f"throw.speed_mps={HUGE}", "--no-plots"])
    assert result.exit_code == 2, result.output[:300]
    assert "--set throw.speed_mps = " in result.stderr
    assert len(result.stderr) < 400


def test_a_huge_number_in_a_toml_file_exits_2_naming_the_key(tmp_path):
    path = tmp_path / "c.toml"
    path.write_text(f"[throw]\nspeed_mps = {HUGE}\n")
    result = CliRunner().invoke(app, ["fly", str(path), "--no-plots"])
    assert result.exit_code == 2, result.output[:300]
    assert "throw.speed_mps = " in result.stderr
    assert len(result.stderr) < 400


def test_a_huge_sweep_value_names_its_option_and_is_not_echoed_whole():
    result = CliRunner().invoke(app, ["sweep", "--vary", f"throw.speed_mps=18,{HUGE}"])
    assert result.exit_code == 2, result.output[:300]
    assert "--vary throw.speed_mps = " in result.stderr
    assert len(result.stderr) < 400


def test_a_huge_figure_number_is_not_echoed_whole():
    result = CliRunner().invoke(app, ["figures", "--only", HUGE])
    assert result.exit_code == 2
    assert "--only" in result.stderr and len(result.stderr) < 400
