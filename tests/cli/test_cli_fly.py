"""`boomsim fly`: JSON on stdout only, plots and table written, bad input is one clear line."""

import json

from typer.testing import CliRunner

from boomsim.cli import app
from boomsim.flight import SUMMARY_KEYS, load_flight

runner = CliRunner()


def test_fly_json_parses_and_has_the_summary_keys(tmp_path):
    result = runner.invoke(app, ["fly", "--json", "--no-plots", "--out", str(tmp_path)])
    assert result.exit_code == 0, result.output
    summary = json.loads(result.stdout)
    assert tuple(summary) == SUMMARY_KEYS
    assert summary["returned"] is True


def test_fly_writes_plots_and_a_loadable_table(tmp_path):
    result = runner.invoke(app, ["fly", "--out", str(tmp_path), "--set", "model.drag=false"])
    assert result.exit_code == 0, result.output
    for name in ("ground_track.png", "theta.png", "speed_spin.png", "chi.png", "flight.csv"):
        assert (tmp_path / name).stat().st_size > 1000
    flight = load_flight(tmp_path / "flight.csv")
    assert flight.config.model.drag is False
    assert flight.summary()["returned"] is True


def test_fly_config_file_and_bad_values(tmp_path):
    path = tmp_path / "c.toml"
    path.write_text("[throw]\nspeed_mps = 400\n")
    result = runner.invoke(app, ["fly", str(path), "--json"])
    assert result.exit_code == 2
    # CliRunner keeps an escaped exception in result.exception, not in the output: check it is
    # the clean exit of the CLI, and that the one line says which key.
    assert isinstance(result.exception, SystemExit)
    assert result.output.strip().splitlines() == [result.output.strip()]
    assert result.output.startswith("error: throw.speed_mps")
    result = runner.invoke(app, ["fly", "--set", "throw.spin_hz"])
    assert result.exit_code == 2 and "dotted.key=value" in result.output


def test_fly_output_folder_that_is_a_file_is_one_clear_error(tmp_path):
    blocker = tmp_path / "out"
    blocker.write_text("not a folder")
    result = runner.invoke(app, ["fly", "--json", "--no-plots", "--out", str(blocker)])
    assert result.exit_code == 2
    assert "error:" in result.output


def test_a_throw_beyond_a_human_thrower_is_noted(tmp_path):
    # Oracle: assess's envelope (15–30 m/s, 5–15 rev/s); the edges themselves are inside it.
    def noted(*sets):
        args = ["fly", "--no-plots", "--out", str(tmp_path)]
        for s in sets:
            args += ["--set", s]
        result = runner.invoke(app, args)
        assert result.exit_code == 0, result.output
        return [line for line in result.stderr.splitlines() if "outside a human" in line]

    assert noted() == []  # the paper's 20 m/s, 10 rev/s
    assert noted("throw.speed_mps=30", "throw.spin_hz=15") == []
    (line,) = noted("throw.speed_mps=31.5", "throw.spin_hz=19.7")
    assert "speed 31.5 m/s (a thrower's 15–30 m/s)" in line
    assert "spin 19.7 rev/s (a thrower's 5–15 rev/s)" in line
    (line,) = noted("throw.spin_hz=4")
    assert "spin 4 rev/s" in line and "speed" not in line


def test_the_title_says_how_the_flight_ended_in_words(tmp_path):
    """The table's title: a catch, a far turn, and any other end in words, not its code (the
    new-user trial: ``boomsim fly: time_limit``); the "how it ended" row keeps the code. Oracle:
    each model's end reasons, every one of which has its words."""
    from boomsim.cli._common import ending
    from boomsim.models.bet.model import MESSAGES as BET
    from boomsim.models.common import END_WORDS
    from boomsim.models.paper.model import MESSAGES as PAPER

    assert set(BET) | set(PAPER) <= set(END_WORDS)  # no end is left as its code
    base = {"end_reason": "returned", "miss_distance_m": 0.26}
    assert ending(base) == "came back to 0.26 m"
    assert ending({**base, "miss_distance_m": 11.3}) == "turned back, 11.3 m from the thrower"
    args = ["fly", "--no-plots", "--out", str(tmp_path), "--set", "solver.max_time_s=0.5"]
    result = runner.invoke(app, args)
    assert result.exit_code == 0, result.output
    assert "boomsim fly: still flying at the time limit (solver.max_time_s)" in result.stdout
    assert "time_limit" in result.stdout  # the row, as the JSON has it
