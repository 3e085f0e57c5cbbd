"""``boomsim advise``: which model answered, one sentence per adjustment, files that parse.

Oracles: the library's answer for the same config (``advise``), the files read back with pandas
and json, and the CLI's one-line error convention (exit status 2).
"""

from __future__ import annotations

import json
from pathlib import Path

import pandas as pd
import pytest
from typer.testing import CliRunner

from boomsim.cli import _common, app
from boomsim.config import load_config, override
from boomsim.studies.advise import advise

runner = CliRunner()
EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "classic-two-blader.toml"
SHORT = ["--set", "solver.max_time_s=1.5"]


@pytest.fixture
def wide(monkeypatch):
    """A wide stdout console, so that each sentence fits its table cell on one line."""
    monkeypatch.setattr(_common.out, "width", 220)


def test_advise_names_the_model_and_prints_one_sentence_per_adjustment(tmp_path, wide):
    args = ["advise", str(EXAMPLE), "--only", "speed,coning", *SHORT, "--out", str(tmp_path)]
    result = runner.invoke(app, [*args, "--no-progress"])
    assert result.exit_code == 0, result.output
    assert "Answered by the 6-DOF blade-element model (bet)." in result.stdout
    assert "As thrown:" in result.stdout
    expected = advise(
        override(load_config(EXAMPLE), {"solver.max_time_s": 1.5}), kinds=("speed", "coning")
    )
    for item in expected.advice:
        assert item.sentence in result.stdout
    table = pd.read_csv(tmp_path / "advice.csv")
    assert list(table["action"]) == [a.action for a in expected.advice]
    assert list(table["rank"]) == list(range(1, len(expected.advice) + 1))
    data = json.loads((tmp_path / "advice.json").read_text())
    assert data["model"] == "bet" and len(data["advice"]) == 6  # 2 speeds + 2 arms x 2
    png = (tmp_path / "advice.png").read_bytes()
    assert png.startswith(b"\x89PNG") and len(png) > 5000


def test_advise_json_is_the_librarys_answer():
    result = runner.invoke(app, ["advise", "--only", "spin", "--symptom", "short-flight", "--json"])
    assert result.exit_code == 0, result.output
    data = json.loads(result.stdout)
    assert data["model"] == "paper" and data["symptom"] == "short-flight"
    assert [row["kind"] for row in data["advice"]] == ["spin", "spin"]
    gains = [row["gain"] for row in data["advice"]]
    assert gains == sorted(gains, reverse=True)


def test_a_planform_is_answered_by_the_6dof_model_unless_asked(wide):
    args = ["advise", "--preset", "triblader-98g", "--only", "speed", "--no-progress", *SHORT]
    result = runner.invoke(app, args)
    assert result.exit_code == 0, result.output
    assert "6-DOF" in result.stdout and "planform" in result.stdout
    paper = runner.invoke(app, [*args, "--model", "paper"])
    assert paper.exit_code == 0, paper.output
    assert "Answered by the paper's model (paper)." in paper.stdout


def test_bad_input_is_one_line_and_exit_2():
    for args, words in (
        (["--symptom", "wobbles"], "error: symptom 'wobbles': unknown (allowed:"),
        (["--only", "wings"], "error: adjustment 'wings': unknown (allowed:"),
        (["--set", "throw.spin_hz=-3"], "error: throw.spin_hz = -3"),
    ):
        result = runner.invoke(app, ["advise", *args])
        assert result.exit_code == 2, result.output
        assert result.output.startswith(words), result.output
        assert len(result.output.strip().splitlines()) == 1


def test_known_throw_advises_from_the_presets_return(tmp_path):
    # The new-user trial: advise had no --known-throw. Oracle: its base flight is the flight of
    # `fly --preset NAME --known-throw`.
    args = ["--preset", "sport-triblader", "--known-throw"]
    result = runner.invoke(app, ["advise", *args, "--only", "spin", "--json"])
    assert result.exit_code == 0, result.output
    base = json.loads(result.stdout)["base"]
    fly = runner.invoke(app, ["fly", *args, "--json", "--no-plots", "--out", str(tmp_path)])
    alone = json.loads(fly.stdout)
    assert base["miss_m"] == alone["miss_distance_m"] and base["time_s"] == alone["flight_time_s"]
    assert base["returned"] is True
