"""`boomsim sweep | montecarlo | tune`: results on stdout, files written, bad input exit 2."""

import json

import pandas as pd
import pytest
from typer.testing import CliRunner

from boomsim import SUMMARY_KEYS
from boomsim.cli import app

runner = CliRunner()


def test_sweep_writes_the_grid_and_a_plot(tmp_path):
    out = tmp_path / "r.parquet"
    args = ["sweep", "--vary", "throw.speed_mps=18:22:3", "--vary", "throw.launch_angle_deg=70,75"]
    result = runner.invoke(app, [*args, "--out", str(out), "--plot", "miss_distance_m", "--json"])
    assert result.exit_code == 0, result.output
    info = json.loads(result.stdout)
    assert info["cases"] == 6 and info["computed"] == 6 and info["errors"] == 0
    table = pd.read_parquet(out)
    assert table["throw.speed_mps"].tolist() == [18.0, 18.0, 20.0, 20.0, 22.0, 22.0]
    assert table["throw.launch_angle_deg"].tolist() == [70, 75] * 3
    assert set(SUMMARY_KEYS) <= set(table.columns)
    assert (tmp_path / "r_miss_distance_m.png").stat().st_size > 5000
    again = runner.invoke(app, [*args, "--out", str(out), "--json"])
    assert json.loads(again.stdout)["resumed"] == 6
    plain = runner.invoke(app, [*args, "--out", str(out)])  # files named on stderr only
    assert plain.exit_code == 0 and str(out) not in plain.stdout
    summary = f"6 cases (0 computed, 6 resumed): {info['returned']} returned, 0 failed"
    assert plain.stdout.strip() == summary  # the --json run's own count
    assert f"wrote: {out}" in plain.stderr


def test_montecarlo_table_json_and_plot(tmp_path):
    out = tmp_path / "mc.csv"
    args = ["montecarlo", "--disperse", "throw.speed_mps=normal(20,1)", "--n", "24"]
    args += ["--disperse", "throw.spin_hz=uniform(9,11)", "--seed", "1", "--out", str(out)]
    result = runner.invoke(app, [*args, "--json"])
    assert result.exit_code == 0, result.output
    data = json.loads(result.stdout)
    assert data["n"] == 24 and data["ellipse"]["n_points"] == data["n_returned"]
    assert set(data["percentiles"]["miss_distance_m"]) >= {"p5", "p50", "p95"}
    assert len(pd.read_csv(out)) == 24
    assert (tmp_path / "mc_catch.png").stat().st_size > 5000
    table = runner.invoke(app, [*args, "--no-progress"])
    assert table.exit_code == 0 and "miss_distance_m" in table.stdout and "p95" in table.stdout
    # the counts are a result, on stdout as sweep's (the new-user trial: stderr here)
    assert "24 throws (0 computed, 24 resumed): 24 returned" in table.stdout  # the --json run's


def test_one_throw_is_counted_as_one(tmp_path):
    """The counts as a sentence writes them ("1 throws": a new user's trial)."""
    args = ["montecarlo", "--disperse", "throw.speed_mps=normal(20,1)", "--n", "1"]
    result = runner.invoke(app, [*args, "--out", str(tmp_path / "mc.csv"), "--no-progress"])
    assert result.exit_code == 0, result.output
    assert "boomsim montecarlo: 1 throw, seed 0" in result.stdout
    assert "1 throw (1 computed, 0 resumed)" in result.stdout and "throws" not in result.stdout


def test_tune_json_has_the_summary_and_the_tuned_values():
    result = runner.invoke(
        app, ["tune", "--set", "throw.speed_mps=30", "--set", "throw.spin_hz=20", "--json"]
    )
    assert result.exit_code == 0, result.output
    data = json.loads(result.stdout)
    assert list(data)[: len(SUMMARY_KEYS)] == list(SUMMARY_KEYS)
    assert data["returned"] is True and data["miss_distance_m"] < 0.5
    assert 10 <= data["throw.speed_mps"] <= 35 and 45 <= data["throw.launch_angle_deg"] < 90
    assert data["success"] is True and data["flights"] > 0 and data["message"]


def test_tune_json_says_when_it_found_no_throw():
    """The verdict is in the JSON too (the new-user trial: ``tune --json`` exited 1 with a
    summary of ``"returned": true`` and nothing saying the target was missed)."""
    args = ["tune", "--free", "throw.spin_hz", "--bounds", "throw.spin_hz=5:6"]
    result = runner.invoke(app, [*args, "--set", "throw.speed_mps=35", "--json"])
    assert result.exit_code == 1, result.output
    data = json.loads(result.stdout)
    assert data["success"] is False
    assert "not below the 0.5 m target" in data["message"], data["message"]


@pytest.mark.parametrize(
    ("args", "needle"),
    [
        (["sweep", "--vary", "throw.speed_mps=18:22"], "start:stop:n"),
        (["sweep", "--vary", "throw.sped=1,2"], "throw.sped"),
        (["sweep", "--vary", "throw.speed_mps"], "key=start:stop:n"),
        (["sweep", "--vary", "throw.speed_mps=1:2:x"], "whole count"),
        (["sweep", "--vary", "throw.speed_mps=1,2", "--out", "r.txt"], ".parquet or .csv"),
        (["sweep", "--vary", "throw.speed_mps=1,2", "--plot", "nope"], "nope"),
        (["montecarlo", "--disperse", "throw.speed_mps=gauss(1,2)"], "gauss"),
        (["montecarlo", "--disperse", "throw.speed_mps=normal(1,-2)"], "sd"),
        (["montecarlo", "--disperse", "throw.spin=normal(1,2)"], "throw.spin"),
        (["sweep", "--vary", "throw.spin_hz=9,10", "--vary", "throw.spin_hz=11"], "given twice"),
        (
            [
                "montecarlo",
                "--disperse",
                "throw.spin_hz=normal(10,1)",
                "--disperse",
                "throw.spin_hz=uniform(9,11)",
            ],
            "given twice",
        ),
        (["tune", "--free", "throw.elevation_deg"], "no bounds"),
        (["tune", "--bounds", "throw.speed_mps=10"], "low:high"),
    ],
)
def test_bad_input_is_one_line_and_exit_2(args, needle, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    result = runner.invoke(app, args)
    assert result.exit_code == 2, result.output
    assert needle in result.stderr and isinstance(result.exception, SystemExit)
    assert result.stdout == ""
