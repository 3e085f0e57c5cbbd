"""Every CLI line of the README runs as printed, in a fresh folder (issue 12, item 7).

Oracle: the README itself — each ``boomsim`` line of its ``sh`` blocks, split as a shell would
(continuation lines joined, comments dropped), exits 0 through the real command line app; a
``--json`` line prints JSON; the known-throw line returns (the preset's documented return).
"""

from __future__ import annotations

import json
import re
import shlex
from pathlib import Path

import pytest
from typer.testing import CliRunner

from boomsim.cli import app

README = Path(__file__).resolve().parents[2] / "README.md"


def readme_cli_lines() -> list[str]:
    """The ``boomsim ...`` commands of the README's ``sh`` blocks, continuations joined."""
    lines = []
    for block in re.findall(r"```sh\n(.*?)```", README.read_text(encoding="utf-8"), flags=re.S):
        for command in block.replace("\\\n", " ").splitlines():
            if command.strip().startswith("boomsim"):
                lines.append(command.strip())
    return lines


def test_the_readme_has_cli_lines_and_no_synopsis_in_sh_blocks():
    lines = readme_cli_lines()
    assert len(lines) >= 10
    for line in lines:  # a synopsis ([--model paper|bet]) is not a command: it belongs in text
        assert "|" not in shlex.split(line, comments=True), line


@pytest.mark.parametrize("line", readme_cli_lines(), ids=lambda line: " ".join(line.split()[:3]))
def test_readme_cli_line_runs_as_printed(line, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "examples").symlink_to(README.parent / "examples")  # paths as from the repo root
    args = shlex.split(line, comments=True)
    assert args[0] == "boomsim"
    result = CliRunner().invoke(app, args[1:])
    # assess exits 1 with its answer when no throw inside the envelope comes back (README,
    # "Command line"): the answer printed, not an error
    answered = args[1] == "assess" and result.exit_code == 1 and "come back" in result.output
    assert result.exit_code == 0 or answered, f"{line}\n{result.output}"
    assert "Traceback" not in result.output
    if "--json" in args:
        data = json.loads(result.stdout)
        if "--known-throw" in args:
            assert data["returned"] is True and data["miss_distance_m"] < 0.5
