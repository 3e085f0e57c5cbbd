"""``boomsim fit`` speaks like every command (issue 19, part 2, item 7): a bad input is one
``error:`` line and nothing before it; warnings are ``warning:`` lines, never rich markup
printed as text.

Oracle: cli/_common.py's contract (one line, exit 2; user text never markup) and the README.
"""

from __future__ import annotations

from pathlib import Path

from typer.testing import CliRunner

from boomsim.cli import app

EXAMPLE = Path(__file__).parents[2] / "examples" / "tracks" / "paper_ground.csv"


def test_a_bad_free_key_is_the_only_line(tmp_path):
    args = ["fit", str(EXAMPLE), "--free", "throw.heading_deg", "--out", str(tmp_path / "o")]
    result = CliRunner().invoke(app, args)
    assert result.exit_code == 2, result.output
    lines = result.stderr.splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: throw.heading_deg"), result.stderr


def test_warnings_are_plain_warning_lines(tmp_path):
    track = tmp_path / "[b]flat.csv"
    # a straight line (a track that does not move at all is refused before the fit)
    track.write_text("t_s,x_m,y_m\n" + "".join(f"{i / 10},{i},0\n" for i in range(6)))
    args = ["fit", str(track), "--no-plots", "--out", str(tmp_path / "o")]
    result = CliRunner().invoke(app, args)
    assert "[yellow]" not in result.stderr and "\\[" not in result.stderr, result.stderr
    assert any(line.startswith("warning: ") for line in result.stderr.splitlines())
